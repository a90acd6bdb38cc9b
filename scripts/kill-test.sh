#!/usr/bin/env bash
# Kill test: `spacetow record` is killed with SIGKILL at seeded random moments. For each kill,
# `spacetow mcap recover` must get back every chunk completed before it (checked against the
# partial file's own record framing), the recovered file must pass `spacetow mcap doctor` and the
# official Python reader with CRC validation (pip install mcap==1.6.0), and `spacetow verify` must
# replay it with every recovered update's state verified.
#
# Usage: scripts/kill-test.sh [KILLS [SEED]]     (defaults: 20 kills, seed 11; KILL_TEST_LEVEL=N
# records level N, default 1; KILL_TEST_JAVA_OPTS gives the recorder's JVM options, default -Xint)
#
# The recorder runs interpreted (-Xint) by default: a compiled level-1 recording can finish in
# half a second, before the first once-per-second chunk closes, so no kill could find an update
# on disk. Interpreted, the same run writes for several seconds on any machine and the kills land
# across several chunk closes. The bytes written are the same either way (same bits under every
# JVM mode).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
kills="${1:-20}"
seed="${2:-11}"
level="${KILL_TEST_LEVEL:-1}"
recorder_jvm="${KILL_TEST_JAVA_OPTS--Xint}"
script="fixtures/inputs/level$level-complete.txt"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
# A class-data archive (made by the first run) cuts each JVM's start-up work; short commands
# (recover, doctor) also start faster with the client compiler alone.
cds="-XX:SharedArchiveFile=$work/classes.jsa -Xlog:cds=off -Xlog:cds+dynamic=off"
quick="$cds -XX:TieredStopAtLevel=1 -XX:+UseSerialGC"

fail() {
  echo "kill-test: FAILED: $*" >&2
  exit 1
}

# The partial file of a recording to $1 (OUT.<unique>.partial), or nothing while there is none.
partial_of() {
  local f
  for f in "$1".*.partial; do
    [ -e "$f" ] && { echo "$f"; return; }
  done
}

# Starts a recording in the background; sets $pid once its .partial file exists.
start_recording() {
  local out="$1"
  JAVA_OPTS="$recorder_jvm ${record_opts:-$cds}" ./spacetow record --level "$level" --input "$script" --out "$out" >"$out.log" 2>&1 &
  pid=$!
  while [ -z "$(partial_of "$out")" ] && [ ! -e "$out" ] && kill -0 "$pid" 2>/dev/null; do
    sleep 0.01
  done
}

./spacetow --version >/dev/null   # builds on first use, outside the timed runs

# A full recording first: the time from its .partial file appearing to the finished file gives the
# span the kill moments are drawn from (start-up excluded); it also writes the class-data archive.
record_opts="-XX:ArchiveClassesAtExit=$work/classes.jsa -Xlog:cds=off -Xlog:cds+dynamic=off"
start_recording "$work/full.mcap"
began=$(date +%s.%N)
while [ ! -e "$work/full.mcap" ] && kill -0 "$pid" 2>/dev/null; do
  sleep 0.01
done
took=$(python3 -c "print('%.3f' % ($(date +%s.%N) - $began))")
wait "$pid" || fail "the uninterrupted recording failed: $(cat "$work/full.mcap.log")"
record_opts=""
moments=$(python3 -c "
import random
r = random.Random($seed)
print(' '.join('%.3f' % r.random() for _ in range($kills)))")
echo "kill-test: $kills kills, seed $seed, level $level ($script), recorder JVM options '$recorder_jvm';" \
  "an uninterrupted recording writes for $took s"

recovered=()
nothing=0
setup=0
i=0
for moment in $moments; do
  i=$((i + 1))
  out="$work/kill$i.mcap"
  # Retried at half the delay when the recording finished first (the machine was faster than
  # the reference run); the fraction stays the seeded one.
  delay=$(python3 -c "print('%.3f' % ($moment * $took))")
  while :; do
    start_recording "$out"
    sleep "$delay"
    kill -KILL "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
    [ -e "$out" ] || break
    rm -f "$out" "$out".*.partial
    delay=$(python3 -c "print('%.3f' % ($delay / 2))")
  done
  partial=$(partial_of "$out")
  [ -n "$partial" ] || fail "kill $i: no partial file"
  size=$(stat -c %s "$partial")
  set +e
  JAVA_OPTS="$quick" ./spacetow mcap recover "$partial" "$out.rec" >"$out.recover.log" 2>&1
  rc=$?
  set -e
  case $rc in
    0|3) ;;
    2)
      # Nothing recovered: only right if no chunk was complete yet.
      chunks=$(python3 -c "
import sys; sys.path.insert(0, 'scripts'); import kill_check
print(kill_check.completed('$partial')[0])")
      [ "$chunks" = 0 ] || fail "kill $i: nothing recovered from $size bytes holding $chunks completed chunks"
      echo "kill $i at $delay s: $size bytes, no completed chunk yet, nothing to recover (exit 2)"
      nothing=$((nothing + 1))
      continue ;;
    *) fail "kill $i: mcap recover exited $rc: $(cat "$out.recover.log")" ;;
  esac
  JAVA_OPTS="$quick" ./spacetow mcap doctor "$out.rec" >"$out.doctor.log" 2>&1 \
    || fail "kill $i: mcap doctor rejects the recovered file: $(cat "$out.doctor.log")"
  read -r chunks in_chunks messages states < <(python3 scripts/kill_check.py "$partial" "$out.rec") \
    || fail "kill $i: the official reader check failed"
  if [ "$states" = 0 ]; then
    # Killed before the first update reached the file: format 2 has already flushed the header,
    # schemas, channels and the scene attachment, which come back, but there is no update to replay.
    # Chunks close at least once per second, so a run killed well past that must have updates back.
    python3 -c "import sys; sys.exit(0 if $delay < 2.5 else 1)" \
      || fail "kill $i at $delay s: no update recovered although chunks close once per second"
    echo "kill $i at $delay s: $size bytes, $chunks completed chunks ($in_chunks messages), the run's setup recovered, no update yet"
    setup=$((setup + 1))
    continue
  fi
  echo "kill $i at $delay s: $size bytes, $chunks completed chunks ($in_chunks messages), recovered $messages messages, $states states"
  recovered+=("$out.rec")
  echo "$out.rec $states" >>"$work/expected"
done

[ ${#recovered[@]} -gt 0 ] || fail "no kill left anything to recover"
set +e
JAVA_OPTS="$cds" ./spacetow verify "${recovered[@]}" >"$work/verify.log" 2>&1
rc=$?
set -e
[ $rc = 0 ] || fail "spacetow verify exited $rc: $(cat "$work/verify.log")"
# Every recovered update verified: the replayed length is the number of recovered /state messages.
while read -r file states; do
  grep -Eq "^$file +level$level +$states +ok\$" "$work/verify.log" \
    || fail "$file: expected $states verified updates: $(grep "$file" "$work/verify.log")"
done <"$work/expected"
echo "kill-test: OK: $kills kills, ${#recovered[@]} recovered and verified (every completed chunk back, doctor and" \
  "the official reader accept them, every recovered update replayed), $setup with the setup only, $nothing before the first chunk"
