#!/usr/bin/env bash
# Desktop benchmark: CPU used by a paused viewer and by the play window when idle (title screen,
# ship waiting at its start, paused), as % of one core over SECONDS (default 30), then the
# paint-to-paint interval and paint time (p50, p99, max) while level 1 is flown and recorded from
# fixtures/inputs/level1-complete.txt on the real clock for SECONDS, and the time quitting takes. The window runs on DISPLAY,
# or on a virtual X server (Xvfb) started here when DISPLAY is unset.
#
# Usage: scripts/desktop-bench.sh [SECONDS]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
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
java ${JAVA_OPTS:-} -cp "$cp" spacetow.desktop.DesktopIdleBench "$trace" "$script" "$seconds"
