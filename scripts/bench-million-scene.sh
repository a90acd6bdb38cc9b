#!/usr/bin/env bash
# Prints what validating a scene of a million bodies costs: wall and CPU seconds and peak resident
# memory of `sim` on scenes of 1 000 000 bodies that the reader must refuse, with the load average.
# Figures only: nothing here passes or fails (the bound the reader is held to, 5 s and 1.5 GB, is in
# docs/reliability.md; the behaviour is tested by MillionBodySceneTest).
#
# Every body is the smallest the scene format accepts, {"shape":{"kind":"circle","radius":0.4}}:
# four JSON values, so that a million of them stay under the reader's limit of 5 000 000 values
# and the whole file is parsed and walked body by body (a body with a position has seven values, and
# a million of those are refused by the counting pass alone, which `values over the limit` shows).
#   duplicate at body 4        bodies 1 and 4 are both named "twin": refused at body 4
#   duplicate at body 999999   bodies 999 998 and 999 999 are both named "twin": refused at the last body
#   values over the limit      every body with a position (7 000 000 values): refused by the counting pass
# The scenes are generated once (about 41 MB each) and kept in target/bench-million-scene/.
#
# Usage: scripts/bench-million-scene.sh   (needs python3 and GNU time at /usr/bin/time)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
./spacetow --version >/dev/null
jar="$root/recorder/cli/target/spacetow.jar"
cache="$root/target/bench-million-scene"
mkdir -p "$cache"

# measure LABEL SCENE: one line: label, exit code, wall and CPU seconds, peak RSS in MB, the first error line.
measure() {
  local label="$1" scene="$2"
  local code=0
  rm -f "$cache/out.mcap"
  /usr/bin/time -f "%e %U %S %M" -o "$cache/time" java -jar "$jar" sim "$scene" --updates 1 --quiet \
    --out "$cache/out.mcap" >/dev/null 2>"$cache/err" || code=$?
  read -r wall user sys kb < <(tail -1 "$cache/time")
  printf '%-28s exit %s  %6.2f s wall  %6.2f s cpu  %5d MB peak RSS  %s\n' "$label" "$code" "$wall" \
    "$(echo "$user + $sys" | bc)" $((kb / 1024)) "$(grep -v '^Command exited' "$cache/err" | head -1 | cut -c1-110)"
}

if [ ! -f "$cache/late.json" ]; then
  python3 - "$cache" <<'PY'
import sys
N = 1_000_000
head = '{"format":"crappy-scene","version":1,"name":"a million bodies","world":{"gravity":[0,-9.81],"deltaT":0.02},"bodies":[\n'
plain = '{"shape":{"kind":"circle","radius":0.4}}'
named = '{"name":"twin","shape":{"kind":"circle","radius":0.4}}'
def scene(path, twins, body):
    with open(path, "w") as f:
        f.write(head)
        f.write(",\n".join(named if i in twins else body(i) for i in range(N)))
        f.write("]}\n")
scene(sys.argv[1] + "/early.json", {1, 4}, lambda i: plain)
scene(sys.argv[1] + "/late.json", {N - 2, N - 1}, lambda i: plain)
scene(sys.argv[1] + "/values.json", set(),
      lambda i: '{"position":[%d,%d],"shape":{"kind":"circle","radius":0.4}}' % (i % 1000, i // 1000))
PY
fi
echo "scenes of 1 000 000 bodies ($(($(stat -c %s "$cache/late.json") / 1048576)) MB each);" \
  "load average $(cut -d' ' -f1-3 /proc/loadavg)"
measure "duplicate at body 4" "$cache/early.json"
measure "duplicate at body 999999" "$cache/late.json"
measure "values over the limit" "$cache/values.json"
