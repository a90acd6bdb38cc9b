#!/usr/bin/env bash
# Records format-1 traces of every level and of a plain scene with the Foxglove channels on, fetches the
# published Foxglove schemas (npm @foxglove/schemas 2.1.0), and checks the traces with the official
# Python MCAP reader (mcap 1.6.0, CRCs on) and python jsonschema. See check_traces.py.
# Usage: recorder/trace/src/test/interop/check-traces.sh   (from anywhere; needs node/npm, python3, mcap, jsonschema)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../../../.." && pwd)"
here="$root/recorder/trace/src/test/interop"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

(cd "$work" && npm pack --silent @foxglove/schemas@2.1.0 >/dev/null)
tar xzf "$work"/foxglove-schemas-2.1.0.tgz -C "$work"
mkdir -p "$work/published"
node -e '
const schemas = require(process.argv[1] + "/package/jsonschema.js");
const fs = require("fs");
for (const name of ["SceneUpdate", "Log"]) {
  fs.writeFileSync(process.argv[1] + "/published/" + name + ".json", JSON.stringify(schemas[name], null, 2));
}' "$work"

traces=()
for level in 1 2 3; do
  "$root/spacetow" record --level "$level" --input "$root/fixtures/inputs/level$level-crash.txt" \
    --out "$work/level$level.mcap" --foxglove --keyframe-every 100 --format-version 1 >/dev/null
  traces+=("$work/level$level.mcap")
done
"$root/spacetow" record --level 1 --input "$root/fixtures/inputs/level1-lose.txt" \
  --out "$work/level1-lose.mcap" --foxglove --compression lz4 --format-version 1 >/dev/null
traces+=("$work/level1-lose.mcap")
"$root/spacetow" sim "$root/fixtures/scenes/pendulum.json" --updates 600 --out "$work/pendulum.mcap" \
  --foxglove --compression none --format-version 1 >/dev/null
traces+=("$work/pendulum.mcap")

python3 "$here/check_traces.py" "$work/published" "$root/recorder/trace/src/main/resources/spacetow/trace/foxglove" "${traces[@]}"
