#!/usr/bin/env bash
# What the broad phase (findPairs) and the narrow phase (collide, with the contact set it fills)
# cost on a bench scene's real state, apart from the rest of the update: the scene is run to an
# update, frozen there, and the two stages are called again and again on that state
# (collision-costs/CollisionCosts.java, compiled against recorder/cli/target/spacetow.jar, which
# the launcher builds when missing or stale). Not part of the build or the tests.
#   collision-costs.sh [SCENE [UPDATE [SETTING]]]    (default: pyramid and rain, update 300, soft/1/4/1/3/relax)
# Prints one line per scene:
#   scene=<name> update=<n> setting=<s> contact_points=<n> findPairs_us=<least>/<median> collide_us=<least>/<median>
set -euo pipefail
cd "$(dirname "$0")"
../spacetow --version >/dev/null # the launcher builds the jar when missing or older than the sources
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
classpath="$out:../recorder/cli/target/spacetow.jar"
javac -d "$out" -cp "$classpath" collision-costs/CollisionCosts.java
scenes=(pyramid rain)
[ $# -eq 0 ] || scenes=("$1")
for scene in "${scenes[@]}"; do
  case "$scene" in rain|pyramid|cave) ;; *) echo "collision-costs.sh: scene must be one of rain, pyramid, cave but was $scene" >&2; exit 2 ;; esac
  java -cp "$classpath" collisioncosts.CollisionCosts "$scene" "${2:-300}" "${3:-soft/1/4/1/3/relax}"
done
