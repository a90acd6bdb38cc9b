#!/usr/bin/env bash
# The window tests (DesktopTest: the scripted flight and the viewer), run again and again as CI
# runs them: CI=true and no DISPLAY, so each run starts an Xvfb of its own, in a clone of the
# current commit; every FRESH-th run starts from a new clean clone (nothing built). Prints one
# line per run (exit code, the test counts, how often AWT's window position disagreed with the
# screen's, seconds, load) and the pass count at the end; keeps each run's screenshots and driver
# logs under the work folder.
#
# Usage: scripts/desktop-test-loop.sh [RUNS [FRESH]]   (defaults: 10 runs, a clean clone every 3rd;
# DESKTOP_LOOP_DIR=DIR keeps the clones and artifacts there, default a new temporary folder)
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
runs="${1:-10}"
fresh="${2:-3}"
work="${DESKTOP_LOOP_DIR:-$(mktemp -d)}"
commit="$(git -C "$root" rev-parse HEAD)"
clone="$work/clone"
passed=0
echo "desktop-test-loop: $runs runs of DesktopTest at ${commit:0:12}, a clean clone every $fresh, in $work"
for i in $(seq 1 "$runs"); do
  if [ ! -d "$clone" ] || [ $(( (i - 1) % fresh )) -eq 0 ]; then
    rm -rf "$clone"
    git clone -q "$root" "$clone" && git -C "$clone" checkout -q "$commit" || exit 1
    kind="clean clone"
  else
    kind="same clone"
  fi
  start=$(date +%s)
  (cd "$clone" && env -u DISPLAY CI=true mvn -o -q verify -pl recorder/cli -am -Dtest=DesktopTest \
      -Dsurefire.failIfNoSpecifiedTests=false) > "$work/run$i.log" 2>&1
  code=$?
  artifacts="$clone/recorder/cli/target/desktop-test"
  mkdir -p "$work/run$i"
  cp "$artifacts"/*.log "$artifacts"/*.png "$work/run$i/" 2>/dev/null
  report="$clone/recorder/cli/target/surefire-reports/spacetow.desktop.DesktopTest.txt"
  counts="$(sed -n 4p "$report" 2>/dev/null | sed 's/, Time elapsed.*//')"
  stale="$(cat "$work/run$i"/*-driver.log 2>/dev/null | grep -c '^note: the screen shows')"
  [ "$code" -eq 0 ] && passed=$((passed + 1))
  echo "run $i ($kind): exit $code; ${counts:-no test report}; AWT position stale $stale times;" \
      "$(( $(date +%s) - start )) s; load $(cut -d' ' -f1 /proc/loadavg)"
done
echo "desktop-test-loop: $passed of $runs runs passed"
[ "$passed" -eq "$runs" ]
