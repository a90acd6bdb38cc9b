#!/usr/bin/env bash
# Every file the official Python MCAP writer (mcap 1.6.0) produces must read back exactly: writes
# the matrix of official_matrix.py (zstd, lz4 with linked and independent blocks, with and without
# checksums, no compression; chunks of 1 KiB to 8 MiB; unchunked), then for each file checks that
# `spacetow mcap doctor` finds no problem and that `spacetow mcap cat --json` gives back every
# message as written.
# Usage: recorder/mcap/src/test/interop/check-official-writer.sh   (from anywhere; needs python3, mcap, lz4)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../../../.." && pwd)"
here="$root/recorder/mcap/src/test/interop"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

"$root/spacetow" --version >/dev/null
python3 "$here/official_matrix.py" write "$work" > "$work/files.txt"
pairs=()
while read -r file; do
  "$root/spacetow" mcap doctor "$file" > "$work/doctor.txt" || { cat "$work/doctor.txt"; exit 1; }
  "$root/spacetow" mcap cat "$file" --json > "$file.jsonl"
  pairs+=("$file" "$file.jsonl")
done < "$work/files.txt"
python3 "$here/official_matrix.py" check "${pairs[@]}"
