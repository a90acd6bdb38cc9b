#!/usr/bin/env bash
# Box2D v3 on this project's standard scenes (spacetow bench scene rain|pyramid|cave), for the
# comparison in docs/accuracy.md: every scene with Box2D's sleeping on and off, 1/60 s steps,
# 4 substeps, one thread. Not part of the build or the tests.
#
#   box2d.sh [--csv FILE] [BOX2D_SOURCE_DIR]
#                                   (or BOX2D_SOURCE=...; default: a clone of github.com/erincatto/box2d
#                                    at $BOX2D_COMMIT, 617d32a unless set, in box2d/source)
#
# --csv FILE also writes the results as the CSV `spacetow bench frontier` reads (its committed copy
# is docs/accuracy/box2d-scenes.csv), with a comment line saying where and how they were measured.
#
# Builds the Box2D library (Release, AVX2, no samples, tests or benchmarks) into $BOX2D_BUILD
# (default box2d/build; CMake rebuilds only what changed) and
# the driver box2d/driver.c against it. The scenes are converted from the worlds CRAPPY's own scene
# classes build (reference/Box2dScene.java, the package the JBox2D/dyn4j comparison uses, compiled
# against recorder/cli/target/spacetow.jar, which the launcher builds when missing or stale); the
# driver times the runs itself (CPU time of its thread, median of 5 after three runs, as
# SceneBenchmark) and writes every pose of its first run, which the scene's own quality probe then
# reads through the CRAPPY world.
# Prints, per run, a check line (body counts, total dynamic mass against CRAPPY's) and
#   engine=box2d scene=<name> rest=<on|off> us_per_update=<median> quality=<value> asleep_at=<update|-1>
set -euo pipefail
csv=""
if [ "${1:-}" = "--csv" ]; then
  [ -n "${2:-}" ] || { echo "box2d.sh: --csv needs a file name" >&2; exit 2; }
  csv="$(cd "$(dirname "$2")" && pwd)/$(basename "$2")"
  shift 2
fi
cd "$(dirname "$0")"
here="$(pwd)"
commit="${BOX2D_COMMIT:-617d32a}"
source="${1:-${BOX2D_SOURCE:-}}"
if [ -z "$source" ]; then
  source="$here/box2d/source"
  if [ ! -d "$source/.git" ]; then
    git clone --quiet https://github.com/erincatto/box2d.git "$source"
  fi
  git -C "$source" checkout --quiet "$commit"
fi
if [ ! -f "$source/include/box2d/box2d.h" ]; then
  echo "box2d.sh: $source is not a Box2D source directory (no include/box2d/box2d.h)" >&2
  exit 2
fi
source="$(cd "$source" && pwd)"
build="${BOX2D_BUILD:-$here/box2d/build}"
cmake -S "$source" -B "$build" -DCMAKE_BUILD_TYPE=Release -DBOX2D_SAMPLES=OFF -DBOX2D_UNIT_TESTS=OFF \
  -DBOX2D_BENCHMARKS=OFF -DBOX2D_VALIDATE=OFF -DBOX2D_AVX2=ON >/dev/null
cmake --build "$build" --target box2d -j 2 >/dev/null
library="$(find "$build" -name 'libbox2d*.a' | head -n 1)"
gcc -O2 -std=c17 -I "$source/include" -o "$build/box2d-driver" box2d/driver.c "$library" -lm -lpthread
spacetow="../../recorder/cli/target/spacetow.jar"
../../spacetow --version >/dev/null # the launcher builds the jar when missing or older than the sources
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
classpath="$out:$spacetow"
javac -d "$out" -cp "$classpath" -sourcepath . reference/Box2dScene.java
declare -A quality_name=([rain]=max_overlap [pyramid]=top_drift [cave]=max_penetration)
rows=""
for scene in rain pyramid cave; do
  java -cp "$classpath" reference.Box2dScene export "$scene" "$out/$scene.txt"
  for rest in on off; do
    line="$("$build/box2d-driver" "$out/$scene.txt" "$rest" "$out/$scene-$rest.bin")"
    micros="$(sed -n 's/.* us_per_update=\([^ ]*\).*/\1/p' <<<"$line")"
    asleep="$(sed -n 's/.* asleep_at=\([^ ]*\).*/\1/p' <<<"$line")"
    result="$(java -cp "$classpath" reference.Box2dScene probe "$scene" "$rest" "$out/$scene-$rest.bin" "$micros" "$asleep")"
    echo "$result"
    quality="$(sed -n 's/^engine=box2d .* quality=\([^ ]*\).*/\1/p' <<<"$result")"
    rows+="box2d,$scene,$rest,$micros,${quality_name[$scene]},$quality,$asleep"$'\n'
    rm -f "$out/$scene-$rest.bin"
  done
done
if [ -n "$csv" ]; then
  {
    revision="$(git -C "$source" rev-parse --short HEAD 2>/dev/null || grep -m2 -o 'VERSION [0-9.]*' "$source/CMakeLists.txt" | tail -n1)"
    echo "# Box2D v3 ($revision), one thread, AVX2, 4 substeps, 1/60 s; CPU us per update, median of 5 after three runs; $(date -u +%Y-%m-%d), load average $(cut -d' ' -f1-3 /proc/loadavg), $(nproc) cores"
    echo "engine,scene,rest,us_per_update,quality_name,quality,asleep_at"
    printf '%s' "$rows"
  } > "$csv.tmp"
  mv "$csv.tmp" "$csv"
fi
