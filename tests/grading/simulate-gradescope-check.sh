#!/usr/bin/env bash
# The whole autograder under a temporary root: writes the zip with `texel release --gradescope`,
# then simulate-gradescope.sh runs setup.sh (a full build) and run_autograder on the reference
# and stub submissions; the reference must earn every point and the stubs none.
# usage: simulate-gradescope-check.sh TEXEL WORKDIR MAKE_SUBMISSIONS SOURCE_DIR
set -euo pipefail
texel="$1"
work="$2"
make_submissions="$3"
source_dir="$4"
here="$(cd "$(dirname "$0")" && pwd)"
rm -rf "$work"
mkdir -p "$work"
"$texel" release --gradescope "$work/autograder.zip"
bash "$make_submissions" "$source_dir" "$work/submissions" > /dev/null
bash "$here/simulate-gradescope.sh" "$work/autograder.zip" "$work/root" \
  "$work/submissions/reference" "$work/submissions/stub" | tee "$work/scores.log"
reference="$(grep 'simulate-gradescope.sh: reference:' "$work/scores.log" | sed 's/.*: //')"
stub="$(grep 'simulate-gradescope.sh: stub:' "$work/scores.log" | sed 's/.*: //')"
full="$(echo "$reference" | awk '{print $3}')"
test "$(echo "$reference" | awk '{print $1}')" = "$full"   # score = max score
test "$(echo "$stub" | awk '{print $1}')" = "0.0"
echo "simulate-gradescope-check.sh: reference $reference, stubs $stub"
