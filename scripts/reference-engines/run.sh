#!/usr/bin/env bash
# The reference engines on this project's standard scenes (spacetow bench scene rain|pyramid|cave),
# for the comparison in docs/accuracy.md: every scene in JBox2D 2.2.1.1 and dyn4j 5.0.2, each with
# its resting-body optimisation (JBox2D sleeping, dyn4j at-rest detection) on and off. The reference
# worlds are converted from the worlds CRAPPY's own scene classes build (reference/*.java here, a
# package of its own using the public spacetow.bench.SceneBenchmark.scene, BenchScene and
# QualityProbe and crappy.dynamics.Body.def, compiled against recorder/cli/target/spacetow.jar,
# which the launcher builds when missing or stale). Fetches the two engines' jars from Maven
# Central into the local repository; not part of the build or the tests.
#   run.sh [SCENE...]      (default: rain pyramid cave)
# Prints, per run, a check line (body counts, total dynamic mass against CRAPPY's) and
#   engine=<jbox2d|dyn4j> scene=<name> rest=<on|off> us_per_update=<median> quality=<value>
set -euo pipefail
cd "$(dirname "$0")"
repo="${MAVEN_REPO:-$HOME/.m2/repository}"
jbox2d="$repo/org/jbox2d/jbox2d-library/2.2.1.1/jbox2d-library-2.2.1.1.jar"
dyn4j="$repo/org/dyn4j/dyn4j/5.0.2/dyn4j-5.0.2.jar"
spacetow="../../recorder/cli/target/spacetow.jar"
[ -f "$jbox2d" ] || mvn -q dependency:get -Dartifact=org.jbox2d:jbox2d-library:2.2.1.1
[ -f "$dyn4j" ] || mvn -q dependency:get -Dartifact=org.dyn4j:dyn4j:5.0.2
../../spacetow --version >/dev/null # the launcher builds the jar when missing or older than the sources
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
classpath="$out:$spacetow:$jbox2d:$dyn4j"
javac -d "$out" -cp "$classpath" reference/*.java
scenes=("$@")
[ ${#scenes[@]} -gt 0 ] || scenes=(rain pyramid cave)
for scene in "${scenes[@]}"; do
  case "$scene" in rain|pyramid|cave) ;; *) echo "run.sh: scene must be one of rain, pyramid, cave but was $scene" >&2; exit 2 ;; esac
  for engine in jbox2d dyn4j; do
    for rest in on off; do
      java -cp "$classpath" reference.ReferenceBenchmark "$engine" "$scene" "$rest"
    done
  done
done
