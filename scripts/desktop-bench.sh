#!/usr/bin/env bash
# Desktop benchmark: CPU used by a paused viewer and by the play window when idle (title screen,
# ship waiting at its start, paused), as % of one core over SECONDS (default 30), then the
# paint-to-paint interval and paint time (p50, p99, max) while level 1 is flown and recorded from
# fixtures/inputs/level1-complete.txt on the real clock for SECONDS, and the time quitting takes. The window runs on DISPLAY,
# or on a virtual X server (Xvfb) started here when DISPLAY is unset.
#
# With --long-flight, only the flight and quitting, after a long flight: level 1 crashed twenty
# times (twenty times "1 up", "420 none", "1 any", "30 none": 9 040 updates, 181 s on the real
# clock, every debris piece kept in every state), so quitting shows what completing a recording of
# a long, heavy play costs.
#
# Usage: scripts/desktop-bench.sh [SECONDS]
#        scripts/desktop-bench.sh --long-flight
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
mode="all"
if [ "${1:-}" = "--long-flight" ]; then
  mode="long-flight"
  shift
fi
seconds="${1:-30}"
trace="golden/level1-complete.mcap"
script="fixtures/inputs/level1-complete.txt"
work="$(mktemp -d)"
xvfb_pid=""
cleanup() {
  if [ -n "$xvfb_pid" ]; then kill "$xvfb_pid" 2>/dev/null || true; fi
  rm -rf "$work"
}
trap cleanup EXIT

# The shaded CLI jar holds the window and everything it needs; the bench itself is a test class.
mvn -o -q -DskipTests package -pl recorder/cli -am >&2
cp="recorder/desktop/target/test-classes:recorder/cli/target/spacetow.jar"

if [ -z "${DISPLAY:-}" ]; then
  command -v Xvfb >/dev/null || { echo "desktop-bench: no DISPLAY and no Xvfb (apt-get install -y xvfb)" >&2; exit 2; }
  exec 3<> "$work/display"
  Xvfb -displayfd 3 -screen 0 1600x1000x24 -nolisten tcp 2>/dev/null &
  xvfb_pid=$!
  for _ in $(seq 100); do [ -s "$work/display" ] && break; sleep 0.1; done
  export DISPLAY=":$(head -1 "$work/display" | tr -d '[:space:]')"
fi
export XDG_CONFIG_HOME="$work/config"
if [ "$mode" = "long-flight" ]; then
  script="$work/long-flight.txt"
  for _ in $(seq 20); do printf '1 up\n420 none\n1 any\n30 none\n'; done > "$script"
  # The script's 9 040 updates take 180.8 s; a little more lets the last one run.
  java ${JAVA_OPTS:-} -cp "$cp" spacetow.desktop.DesktopIdleBench --flight-only "$script" 185
  exit 0
fi
java ${JAVA_OPTS:-} -cp "$cp" spacetow.desktop.DesktopIdleBench "$trace" "$script" "$seconds"
