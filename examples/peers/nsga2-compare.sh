#!/bin/sh
# Builds and runs examples/bench/sfdopt_bench_nsga2.c and its pagmo2 peer
# (nsga2_pagmo.cpp) on the same settings, one after the other in the same
# session, and prints both JSON reports side by side:
#   {"machine": ..., "sfdopt": {...}, "pagmo": {...}}
# Usage: sh examples/peers/nsga2-compare.sh [build-dir] [seeds [generations]]
set -e
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${1:-$root/build-nsga2}
if [ $# -gt 0 ]; then shift; fi
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" --target sfdopt_bench_nsga2 >/dev/null
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
if g++ -O2 "$here/nsga2_pagmo.cpp" -I/usr/include/eigen3 -lpagmo -ltbb -lboost_serialization \
     -pthread -o "$tmp/nsga2_pagmo" 2>"$tmp/gxx.log"; then
  peer=1
else
  peer=0
fi
machine=$(lscpu | sed -n 's/^Model name: *//p' | head -n 1)
printf '{"machine": "%s, %s cores",\n "sfdopt": ' "$machine" "$(nproc)"
"$build/examples/sfdopt_bench_nsga2" "$@"
printf ',\n "pagmo": '
if [ "$peer" = 1 ]; then "$tmp/nsga2_pagmo" "$@"; else printf '"pagmo not installed, skipped"\n'; fi
printf '}\n'
