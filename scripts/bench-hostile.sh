#!/usr/bin/env bash
# Prints what hostile inputs cost: time (s) and peak resident memory (MB) of each reading command
# on decompression bombs under -Xmx256m, of `replay --from` near the end of a trace of ~300 MB
# (scripts/bench-seek.sh), of an input script declaring 50 000 001 updates, and of refusing scenes
# of about a million bodies (scripts/bench-million-scene.sh). Figures only: nothing here passes or fails.
#
# Usage: scripts/bench-hostile.sh   (needs python3 with zstandard and lz4; the seek trace is recorded
# once, a minute or two, and kept in target/bench-seek/)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
# SPACETOW_JAR runs another build of the CLI (to compare two commits) instead of building this one.
if [ -z "${SPACETOW_JAR:-}" ]; then ./spacetow --version >/dev/null; fi
jar="${SPACETOW_JAR:-$root/recorder/cli/target/spacetow.jar}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# measure LABEL JVM-OPTIONS ARGS...: one line: label, exit code, seconds, peak RSS in MB.
measure() {
  local label="$1" opts="$2"
  shift 2
  local code=0
  # shellcheck disable=SC2086
  /usr/bin/time -f "%e %M" -o "$work/time" java $opts -jar "$jar" "$@" >/dev/null 2>"$work/err" || code=$?
  read -r seconds kb < <(tail -1 "$work/time")
  printf '%-44s exit %s  %6.2f s  %6d MB  %s\n' "$label" "$code" "$seconds" $((kb / 1024)) \
    "$(grep -v '^Command exited' "$work/err" | head -1 | cut -c1-90)"
}

echo "== decompression bombs (each chunk really expands to 2.1 GB), -Xmx256m"
python3 - "$work" <<'PY'
import struct, sys, zstandard, lz4.frame
MAGIC = b"\x89MCAP0\r\n"
def record(op, body): return bytes([op]) + struct.pack("<Q", len(body)) + body
def string(s): return struct.pack("<I", len(s)) + s
def bomb(compress, stated):
    body = struct.pack("<QQQI", 0, 0, stated, 0) + string(compress[0]) + struct.pack("<Q", len(compress[1])) + compress[1]
    return MAGIC + record(1, string(b"hostile") + string(b"")) + record(6, body) + record(0x0F, struct.pack("<I", 0)) \
        + record(2, struct.pack("<QQI", 0, 0, 0)) + MAGIC
def zeros(writer):
    piece = bytes(1 << 20)
    for _ in range(2_100_000_000 // len(piece)):
        writer.write(piece)
    writer.write(bytes(2_100_000_000 % len(piece)))
import io
z = io.BytesIO(); w = zstandard.ZstdCompressor(level=1).stream_writer(z, closefd=False); zeros(w); w.close()
l = io.BytesIO(); w = lz4.frame.LZ4FrameCompressor(); l.write(w.begin())
piece = bytes(1 << 20)
for _ in range(2_100_000_000 // len(piece)): l.write(w.compress(piece))
l.write(w.compress(bytes(2_100_000_000 % len(piece)))); l.write(w.flush())
for name, data in (("zstd", (b"zstd", z.getvalue())), ("lz4", (b"lz4", l.getvalue()))):
    open(sys.argv[1] + "/bomb-" + name + ".mcap", "wb").write(bomb(data, 2_100_000_000))
    open(sys.argv[1] + "/bomb-" + name + "-lying.mcap", "wb").write(bomb(data, 1 << 20))
PY
for bomb in bomb-zstd bomb-lz4 bomb-zstd-lying bomb-lz4-lying; do
  size=$(stat -c %s "$work/$bomb.mcap")
  for command in "replay" "info" "mcap doctor" "mcap cat" "mcap info"; do
    # shellcheck disable=SC2086
    measure "$bomb ($((size / 1024)) KB): $command" "-Xmx256m" $command "$work/$bomb.mcap"
  done
  measure "$bomb ($((size / 1024)) KB): mcap recover" "-Xmx256m" mcap recover "$work/$bomb.mcap" "$work/out.mcap"
done

echo "== seeking: replay --from near the end, against reading the whole trace (scripts/bench-seek.sh)"
"$root/scripts/bench-seek.sh"

echo "== limits before allocating"
python3 - "$work" <<'PY'
import sys
head = '{"format":"crappy-scene","version":1,"name":"big","world":{"gravity":[0,-9.81],"deltaT":0.02},"bodies":[\n'
with open(sys.argv[1] + "/values.json", "w") as f:
    f.write(head + '{"type":"static","shape":{"kind":"polygon","vertices":[' + "[0,0]," * 600000 + "[0,0]]}}]}")
open(sys.argv[1] + "/long.txt", "w").write("10000000 up\n" * 5 + "1 up\n" + "#" * 11 + "\n")
PY
measure "scene of 1.2*10^6 values ($(($(stat -c %s "$work/values.json") / 1048576)) MB)" "" sim "$work/values.json" --updates 1 --out "$work/x.mcap"
measure "77-byte script of 50 000 001 updates" "" record --level 1 --input "$work/long.txt" --out "$work/x.mcap"
measure "(JVM start: --version)" "" --version

echo "== scenes of about a million bodies (scripts/bench-million-scene.sh)"
"$root/scripts/bench-million-scene.sh"
