#!/usr/bin/env bash
# The JMH micro-benchmarks of the engine's stages (recorder/bench/src/jmh/java, docs/bench.md):
# builds recorder/bench/target/jmh/benchmarks.jar with the jmh profile (offline; the first build needs
# the network once for JMH 1.37) and runs it, passing every argument to JMH, e.g.
#   scripts/jmh.sh                      all of them, JMH's defaults
#   scripts/jmh.sh -f 1 -wi 3 -i 5 StateHash
#   scripts/jmh.sh -l                   list them
# Not part of the normal build or the tests.
set -euo pipefail
cd "$(dirname "$0")/.."
mvn -q ${MAVEN_OFFLINE--o} -Pjmh -DskipTests package -pl recorder/bench -am >&2
exec java -jar recorder/bench/target/jmh/benchmarks.jar "$@"
