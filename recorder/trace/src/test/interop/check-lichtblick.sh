#!/usr/bin/env bash
# Checks that the Lichtblick viewer's own loading code opens our traces: records format-2 traces with
# every channel (--foxglove --contacts; level 1 and a plain scene with joints) and takes the stored
# goldens (written without indexes), then runs check_lichtblick.ts on them: Lichtblick's parseChannel
# and decompression handlers (packages/mcap-support of a Lichtblick checkout, used unchanged, not
# copied) parse every channel and decode every message, before and after emulated seeks.
#
# The checkout's mcap-support is not published on npm, so it is read from LICHTBLICK; its npm
# dependencies are installed from npm at the versions its package.json pins, except
# flatbuffers_reflection (that version is not on npm; only flatbuffer channels use it, so a stand-in
# with its names is bundled). Bundled with esbuild into a temporary folder, removed afterwards.
#
# Usage: LICHTBLICK=/path/to/lichtblick recorder/trace/src/test/interop/check-lichtblick.sh [TRACE...]
#        (needs node >= 20 and npm; extra TRACE arguments are checked too)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../../../.." && pwd)"
here="$root/recorder/trace/src/test/interop"
lichtblick="${LICHTBLICK:?set LICHTBLICK to a checkout of github.com/lichtblick-suite/lichtblick}"
support="$lichtblick/packages/mcap-support"
[[ -f "$support/src/parseChannel.ts" ]] || { echo "check-lichtblick: $support/src/parseChannel.ts not found" >&2; exit 2; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

node -e '
const pkg = require(process.argv[1]);
const deps = Object.assign({}, pkg.dependencies, {esbuild: "0.25.0"});
delete deps["flatbuffers_reflection"];
require("fs").writeFileSync(process.argv[2], JSON.stringify({name: "check-lichtblick", private: true, dependencies: deps}));
' "$support/package.json" "$work/package.json"
(cd "$work" && npm install --silent --no-audit --no-fund >/dev/null)
echo 'module.exports = { BaseType: {}, Schema: class {}, SchemaT: class {}, FieldT: class {}, Parser: class {}, Table: class {}, Type: {} };' \
  > "$work/flatbuffers-reflection-stand-in.js"
sed "s#\"LICHTBLICK/#\"$lichtblick/#" "$here/check_lichtblick.ts" > "$work/check_lichtblick.ts"
echo '{}' > "$work/tsconfig.json"
# The decompressors are Emscripten builds that load their .wasm from beside the running script.
find "$work/node_modules/@lichtblick" -name '*.wasm' -path '*wasm-*' -exec cp {} "$work" \;
(cd "$work" && NODE_PATH="$work/node_modules" npx esbuild check_lichtblick.ts --bundle --platform=node --log-level=warning --tsconfig=tsconfig.json \
  --alias:flatbuffers_reflection=./flatbuffers-reflection-stand-in.js --loader:.wasm=binary \
  --outfile=check_lichtblick.js)

"$root/spacetow" record --level 1 --input "$root/fixtures/inputs/level1-complete.txt" --out "$work/level1.mcap" \
  --foxglove --contacts >/dev/null
"$root/spacetow" sim "$root/fixtures/scenes/joints.json" --updates 300 --out "$work/joints.mcap" \
  --foxglove --contacts >/dev/null
node "$work/check_lichtblick.js" "$work/level1.mcap" "$work/joints.mcap" "$root"/golden/*.mcap "$@"
