#!/usr/bin/env bash
# The reference engines on this project's standard scenes, for the comparison in docs/accuracy.md:
# JBox2D 2.2.1.1 on the pyramid and dyn4j 5.0.2 on rain, each with its default resting-body
# optimisation on and off. Fetches the two jars from Maven Central into the local repository; not
# part of the build or the tests.
set -euo pipefail
cd "$(dirname "$0")"
repo="${MAVEN_REPO:-$HOME/.m2/repository}"
jbox2d="$repo/org/jbox2d/jbox2d-library/2.2.1.1/jbox2d-library-2.2.1.1.jar"
dyn4j="$repo/org/dyn4j/dyn4j/5.0.2/dyn4j-5.0.2.jar"
[ -f "$jbox2d" ] || mvn -q dependency:get -Dartifact=org.jbox2d:jbox2d-library:2.2.1.1
[ -f "$dyn4j" ] || mvn -q dependency:get -Dartifact=org.dyn4j:dyn4j:5.0.2
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
javac -d "$out" -cp "$jbox2d" JBox2dPyramid.java
javac -d "$out" -cp "$dyn4j" Dyn4jRain.java
for sleep in true false; do java -cp "$out:$jbox2d" JBox2dPyramid "$sleep"; done
for rest in true false; do java -cp "$out:$dyn4j" Dyn4jRain "$rest"; done
