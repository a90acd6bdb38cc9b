#!/usr/bin/env bash
# The window tests (DesktopTest: the scripted flight and the viewer), run again and again as CI
# runs them: CI=true and no DISPLAY, so each run starts an Xvfb of its own, in a clone of the
# current commit; every FRESH-th run starts from a new clean clone (nothing built). Prints one
# line per run (exit code, the test counts, each window test's seconds, how often AWT's window
# position disagreed with the screen's, the driver's slowest step, seconds, load) and the pass
# count at the end; keeps each run's screenshots and driver logs under the work folder.
#
# Usage: scripts/desktop-test-loop.sh [RUNS [FRESH]]   (defaults: 10 runs, a clean clone every 3rd;
# DESKTOP_LOOP_DIR=DIR keeps the clones and artifacts there, default a new temporary folder;
# DESKTOP_LOOP_BUSY=N keeps N busy loops running during the runs, to load the machine as a
# crowded CI host would)
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
runs="${1:-10}"
fresh="${2:-3}"
busy="${DESKTOP_LOOP_BUSY:-0}"
work="${DESKTOP_LOOP_DIR:-$(mktemp -d)}"
commit="$(git -C "$root" rev-parse HEAD)"
clone="$work/clone"
passed=0
busy_pids=()
stop_busy() {
  for pid in "${busy_pids[@]}"; do
    kill "$pid" 2>/dev/null
  done
}
trap stop_busy EXIT
for _ in $(seq 1 "$busy"); do
  (while :; do :; done) &
  busy_pids+=("$!")
done
echo "desktop-test-loop: $runs runs of DesktopTest at ${commit:0:12}, a clean clone every $fresh," \
    "$busy busy loops, in $work"
for i in $(seq 1 "$runs"); do
  if [ ! -d "$clone" ] || [ $(( (i - 1) % fresh )) -eq 0 ]; then
    rm -rf "$clone"
    git clone -q "$root" "$clone" && git -C "$clone" checkout -q "$commit" || exit 1
    # The MCAP conformance vectors live beside the repository, as in a CI checkout.
    [ -e "$work/shared" ] || ln -s "$root/../shared" "$work/shared"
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
  reports="$clone/recorder/cli/target/surefire-reports"
  counts="$(sed -n 4p "$reports/spacetow.desktop.DesktopTest.txt" 2>/dev/null | sed 's/, Time elapsed.*//')"
  times="$(grep -o 'testcase name="[a-zA-Z]*" classname="spacetow.desktop.DesktopTest" time="[0-9.]*"' \
      "$reports/TEST-spacetow.desktop.DesktopTest.xml" 2>/dev/null \
      | sed 's/testcase name="\([a-zA-Z]*\)".*time="\([0-9.]*\)"/\1 \2 s/' | paste -sd, -)"
  stale="$(cat "$work/run$i"/*-driver.log 2>/dev/null | grep -c 'note: the screen shows')"
  # Driver log lines read "ELAPSED s +STEP s  what": the line with the largest step time.
  slowest="$(awk '$3 ~ /^\+[0-9.]+$/ { t = substr($3, 2) + 0; if (t > max) { max = t; line = $0 } } END { print line }' \
      "$work/run$i/play-driver.log" 2>/dev/null | sed 's/^ *//')"
  [ "$code" -eq 0 ] && passed=$((passed + 1))
  echo "run $i ($kind): exit $code; ${counts:-no test report}; ${times:-no times}; AWT position stale $stale times;" \
      "slowest play step: ${slowest:-none}; $(( $(date +%s) - start )) s; load $(cut -d' ' -f1 /proc/loadavg)"
done
echo "desktop-test-loop: $passed of $runs runs passed"
[ "$passed" -eq "$runs" ]
