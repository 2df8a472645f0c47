#!/usr/bin/env bash
# Gradescope runs this once, as root, when it builds the autograder's image: it installs the
# Debian packages and builds the instructors' tree (the judge and the runner kit) in place.
# TEXEL_AUTOGRADER_ROOT replaces /autograder (to try the autograder out on another machine).
set -euo pipefail
root="${TEXEL_AUTOGRADER_ROOT:-/autograder}"
tree="$root/source/texel"
"$tree/scripts/install-deps.sh" --no-slides  # no decks are built here
cmake -S "$tree" -B "$tree/build/grade" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DTEXEL_BUILD_VIEWER=OFF -DTEXEL_BUILD_BENCH=OFF -DTEXEL_BUILD_TESTS=OFF
cmake --build "$tree/build/grade" --target texel_judge texel_runner_kit
echo "setup.sh: the autograder is built in $tree/build/grade"
