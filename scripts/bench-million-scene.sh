#!/usr/bin/env bash
# Prints what validating a scene of a million bodies costs: wall and CPU seconds and peak resident
# memory of `sim` on scenes of about 1 000 000 bodies that the reader must refuse, and of `check` on
# one it must accept, with the load average. Figures only: nothing here passes or fails (the bound
# the reader is held to, 5 s and 1.5 GB, is in docs/reliability.md; the behaviour is tested by
# LargeSceneRefusalTest and StreamedBodiesTest).
#
# Every body is the smallest the scene format accepts, {"type":"dynamic","shape":{"kind":"circle",
# "radius":0.4}}: five JSON values, so that 999 990 of them are the most that stay under the reader's
# limit of 5 000 000 values. The bodies are read one by one as the file is parsed:
#   999990, twin at body 4       bodies 1 and 4 are both named "twin": refused at body 4
#   999990, twin at last body    bodies 999 988 and 999 989 are both named "twin": refused at the last body
#   1000000, twins at 4, 999999  the same twins at bodies 4 and 999 999 in a million bodies: refused by the
#                                value count (5 000 014 values), which stops the building at the first value over
#   999990, valid (check)        no twins: accepted by `check`, which reads and checks without simulating
#                                (a million bodies at one point would take `sim` forever)
# The scenes are generated once (about 56 MB each) and kept in target/bench-million-scene/.
#
# Usage: scripts/bench-million-scene.sh   (needs python3 and GNU time at /usr/bin/time)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
# SPACETOW_JAR runs another build of the CLI (to compare two commits) instead of building this one.
if [ -z "${SPACETOW_JAR:-}" ]; then ./spacetow --version >/dev/null; fi
jar="${SPACETOW_JAR:-$root/recorder/cli/target/spacetow.jar}"
cache="$root/target/bench-million-scene"
mkdir -p "$cache"

# measure LABEL ARGS...: one line: label, exit code, wall and CPU seconds, peak RSS in MB, the first
# line of the error (or of the output, when there is no error).
measure() {
  local label="$1"
  shift
  local code=0
  rm -f "$cache/out.mcap"
  /usr/bin/time -f "%e %U %S %M" -o "$cache/time" java -jar "$jar" "$@" --quiet >"$cache/out" 2>"$cache/err" || code=$?
  if ! grep -qv '^Command exited' "$cache/err"; then cut -c1-110 "$cache/out" >"$cache/err"; fi
  read -r wall user sys kb < <(tail -1 "$cache/time")
  printf '%-30s exit %s  %6.2f s wall  %6.2f s cpu  %5d MB peak RSS  %s\n' "$label" "$code" "$wall" \
    "$(echo "$user + $sys" | bc)" $((kb / 1024)) "$(grep -v '^Command exited' "$cache/err" | head -1 | cut -c1-110)"
}

if [ ! -f "$cache/valid.json" ]; then
  python3 - "$cache" <<'PY'
import sys
head = '{"format":"crappy-scene","version":1,"name":"a million bodies","world":{"gravity":[0,-9.81],"deltaT":0.02},"bodies":[\n'
plain = '{"type":"dynamic","shape":{"kind":"circle","radius":0.4}}'
twin = '{"name":"twin","type":"dynamic","shape":{"kind":"circle","radius":0.4}}'
def scene(name, count, twins):
    with open(sys.argv[1] + "/" + name, "w") as f:
        f.write(head + ",\n".join(twin if i in twins else plain for i in range(count)) + "]}\n")
scene("early.json", 999_990, {1, 4})
scene("late.json", 999_990, {999_988, 999_989})
scene("million.json", 1_000_000, {1, 4, 999_998, 999_999})
scene("valid.json", 999_990, set())
PY
fi
echo "scenes of about a million bodies ($(($(stat -c %s "$cache/million.json") / 1048576)) MB each);" \
  "load average $(cut -d' ' -f1-3 /proc/loadavg)"
for case in "999990, twin at body 4:early" "999990, twin at last body:late" "1000000, twins at 4, 999999:million"; do
  measure "${case%:*}" sim "$cache/${case##*:}.json" --updates 1 --out "$cache/out.mcap"
done
measure "999990, valid (check)" check "$cache/valid.json"
