#!/bin/sh
# The study example gives the same output, byte for byte, on one thread and
# on several: each design's simulation is its own, and results are kept by
# design index.   study_threads.sh STUDY_EXAMPLE
set -eu
exe=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$exe" 8 3 7 1 > "$dir/one"
"$exe" 8 3 7 3 > "$dir/three"
test -s "$dir/one"
grep -q "misalignment-rubbing" "$dir/one"
if ! cmp "$dir/one" "$dir/three"; then
  diff "$dir/one" "$dir/three" || true
  exit 1
fi
echo "study_example: 1 and 3 threads agree ($(wc -l < "$dir/one") lines)"
