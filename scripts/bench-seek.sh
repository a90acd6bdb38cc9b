#!/usr/bin/env bash
# Prints what seeking costs: `replay --from` early, in the middle, near the end and by time on a
# trace of about 300 MB, as run and in a 256 MB heap; `trace upgrade` of a format-1 trace; what
# the commands that read a whole trace cost on it (`info`, `verify`, `diff`, `mcap cat`,
# `mcap doctor`), against starting the JVM (`--version`): wall seconds, CPU seconds (user + system,
# which a loaded machine disturbs far less) and peak resident memory; then what the viewer's
# opening and seeking and `render` cost on a game trace of the same size.
# Figures only: nothing here passes or fails. The load average is printed with them.
#
# The trace is a plain scene of 200 bodies in free flight (no gravity, far apart, each with its own
# velocity and spin, so every value changes every update), 25 000 updates, a keyframe every 500,
# uncompressed so that the file is ~300 MB; recorded once and kept in target/bench-seek/. The
# format-1 trace is the same scene for 5 000 updates (~340 MB of JSON), also kept there.
#
# Usage: scripts/bench-seek.sh [--viewer]   (--viewer: only the viewer's and render's lines; needs
# python3, javac and GNU time at /usr/bin/time)
#        SPACETOW_JAR=other/spacetow.jar scripts/bench-seek.sh   (another build, e.g. to compare before/after)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
# SPACETOW_JAR runs another build of the CLI (to compare two commits) instead of building this one.
if [ -z "${SPACETOW_JAR:-}" ]; then ./spacetow --version >/dev/null; fi
jar="${SPACETOW_JAR:-$root/recorder/cli/target/spacetow.jar}"
cache="$root/target/bench-seek"
mkdir -p "$cache"
updates=25000
only_viewer=false
[ "${1:-}" = "--viewer" ] && only_viewer=true

# measure LABEL ARGS...: one line: label, exit code, wall and CPU seconds, peak RSS in MB.
measure() {
  local label="$1"
  shift
  local code=0
  # shellcheck disable=SC2086
  /usr/bin/time -f "%e %U %S %M" -o "$cache/time" java ${heap:-} -jar "$jar" "$@" >/dev/null 2>"$cache/err" || code=$?
  read -r wall user sys kb < <(tail -1 "$cache/time")
  printf '%-34s exit %s  %6.2f s wall  %6.2f s cpu  %5d MB peak RSS  %s\n' "$label" "$code" "$wall" \
    "$(echo "$user + $sys" | bc)" $((kb / 1024)) "$(grep -v '^Command exited' "$cache/err" | head -1 | cut -c1-80)"
}

if ! "$only_viewer" && [ ! -f "$cache/seek.mcap" ]; then
  python3 - "$cache/seek.json" <<'PY'
import json, sys
bodies = []
for i in range(200):
    bodies.append({"name": "b%d" % i, "type": "dynamic", "position": [(i % 20) * 10.0, (i // 20) * 10.0],
                   "velocity": [0.1 + 0.01 * i, -0.2 + 0.003 * i], "angularVelocity": 0.5 + 0.01 * i,
                   "shape": {"kind": "box", "halfWidth": 0.4, "halfHeight": 0.3}})
json.dump({"format": "crappy-scene", "version": 1, "name": "seek bench",
           "world": {"gravity": [0, 0], "deltaT": 0.02, "iterations": 1, "substeps": 1}, "bodies": bodies},
          open(sys.argv[1], "w"))
PY
  java -jar "$jar" sim "$cache/seek.json" --updates "$updates" --compression none --out "$cache/seek.mcap" -f >/dev/null
fi
if ! "$only_viewer" && [ ! -f "$cache/seek-v1.mcap" ]; then
  java -jar "$jar" sim "$cache/seek.json" --updates 5000 --compression none --format-version 1 \
    --out "$cache/seek-v1.mcap" -f >/dev/null
fi
if ! "$only_viewer"; then
  echo "trace: $(($(stat -c %s "$cache/seek.mcap") / 1048576)) MB, $updates updates of 200 bodies, a keyframe every 500;" \
    "format 1: $(($(stat -c %s "$cache/seek-v1.mcap") / 1048576)) MB; load average $(cut -d' ' -f1-3 /proc/loadavg)"
  # Seeking: early, in the middle, near the end (one update after a keyframe: the most to simulate
  # after it), and by time (the middle), each as run and in a 256 MB heap.
  for heap in "" "-Xmx256m"; do
    measure "replay --from 600 ${heap}" replay "$cache/seek.mcap" --from 600
    measure "replay --from $((updates / 2 + 1)) ${heap}" replay "$cache/seek.mcap" --from $((updates / 2 + 1))
    measure "replay --from $((updates - 50)) ${heap}" replay "$cache/seek.mcap" --from $((updates - 50))
    measure "replay --from $((updates / 100))s ${heap}" replay "$cache/seek.mcap" --from "$((updates / 100))s"
    measure "trace upgrade (format 1) ${heap}" trace upgrade "$cache/seek-v1.mcap" "$cache/upgraded.mcap" -f
  done
  # The whole-file readers twice: as run (the peak includes heap the JVM grows into when it makes
  # garbage fast), then in a 256 MB heap, where a reader whose memory grows with the file fails.
  for heap in "" "-Xmx256m"; do
    measure "info ${heap}" info "$cache/seek.mcap"
    measure "verify ${heap}" verify "$cache/seek.mcap"
    measure "diff (the trace against itself) ${heap}" diff "$cache/seek.mcap" "$cache/seek.mcap"
    measure "mcap cat ${heap}" mcap cat "$cache/seek.mcap"
    measure "mcap doctor ${heap}" mcap doctor "$cache/seek.mcap"
  done
  heap=""
  measure "(JVM start: --version)" --version
fi

# The viewer (and render) on a game trace of the same make: level 1 with the same 200 boxes in free
# flight (no gravity) far from the cave, the ship idle, 25 000 updates, uncompressed; once with a
# keyframe every 500, once with none. ViewerSeekBench (a test class, compiled here against the jar
# measured, so SPACETOW_JAR can be an older build) opens a trace as `spacetow view` does, seeks and
# prints each step's seconds and chunks read, then its peak RSS; /usr/bin/time's line follows.
if [ ! -f "$cache/view.mcap" ] || [ ! -f "$cache/view-no-keyframes.mcap" ]; then
  python3 - "$root/game/src/main/resources/spacetow/levels/level1.json" "$cache/view-level.json" <<'PY2'
import json, sys
level = json.load(open(sys.argv[1]))
level["name"] = "seek bench level"
level["world"] = {"gravity": [0, 0]}
level["bodies"] = [{"name": "b%d" % i, "type": "dynamic", "position": [100 + (i % 20) * 10.0, 100 + (i // 20) * 10.0],
                    "velocity": [0.1 + 0.01 * i, -0.2 + 0.003 * i], "angularVelocity": 0.5 + 0.01 * i,
                    "shape": {"kind": "box", "halfWidth": 0.4, "halfHeight": 0.3}} for i in range(200)]
json.dump(level, open(sys.argv[2], "w"), indent=1)
PY2
  echo "$updates none" > "$cache/view-inputs.txt"
  for every in 500 0; do
    out="$cache/view.mcap"
    [ "$every" = 0 ] && out="$cache/view-no-keyframes.mcap"
    java -jar "$jar" record --level-file "$cache/view-level.json" --input "$cache/view-inputs.txt" \
      --keyframe-every "$every" --compression none --out "$out" -f >/dev/null
  done
fi
mkdir -p "$cache/viewer-bench"
javac -nowarn -d "$cache/viewer-bench" -cp "$jar" "$root/recorder/desktop/src/test/java/spacetow/desktop/ViewerSeekBench.java"
# viewer LABEL TRACE [UPDATE...]: ViewerSeekBench's lines, then wall and CPU seconds and peak RSS.
viewer() {
  local label="$1"
  shift
  local code=0
  echo "$label:"
  # shellcheck disable=SC2086
  /usr/bin/time -f "%e %U %S %M" -o "$cache/time" java ${heap:-} -Djava.awt.headless=true \
    -cp "$cache/viewer-bench:$jar" spacetow.desktop.ViewerSeekBench "$@" 2>"$cache/err" | sed 's/^/  /' || code=$?
  read -r wall user sys kb < <(tail -1 "$cache/time")
  printf '  exit %s  %6.2f s wall  %6.2f s cpu  %5d MB peak RSS  %s\n' "$code" "$wall" "$(echo "$user + $sys" | bc)" \
    $((kb / 1024)) "$(grep -v '^Command exited' "$cache/err" | head -1 | cut -c1-80)"
}
echo "game trace: $(($(stat -c %s "$cache/view.mcap") / 1048576)) MB with a keyframe every 500," \
  "$(($(stat -c %s "$cache/view-no-keyframes.mcap") / 1048576)) MB without; load average $(cut -d' ' -f1-3 /proc/loadavg)"
for heap in "" "-Xmx256m"; do
  viewer "view: open, seek to the middle, near the end, the start ${heap}" "$cache/view.mcap"
  # Without keyframes every seek forward re-simulates from where playback is: only the opening and a short seek.
  viewer "view, no keyframes: open, seek to update 100 ${heap}" "$cache/view-no-keyframes.mcap" 100
done
heap=""
measure "render --update $((updates - 50))" render "$cache/view.mcap" --update $((updates - 50)) -o "$cache/frame.png" -f
