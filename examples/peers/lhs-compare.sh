#!/bin/sh
# Builds and runs sfdopt's LHS benchmark and its peers (scipy random-cd, R
# lhs::maximinLHS, the numpy ESE of lhs_ese.py) in one go and prints one JSON
# object with all of them, so that the figures come from the same run.
#
#   sh examples/peers/lhs-compare.sh [build-dir (build-lhs)] [seeds (5)]
# A missing peer is reported as {"skipped": "..."}.
set -e
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${1:-$root/build-lhs}
seeds=${2:-5}
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" --target sfdopt_bench_lhs -j2 >/dev/null
py=/usr/bin/python3

peer() { # name, command...
  name=$1; shift
  if out=$("$@" 2>/dev/null); then printf '"%s": %s' "$name" "$out"
  else printf '"%s": {"skipped": "peer not installed or failed"}' "$name"; fi
}

printf '{"machine": "%s", "command": "sh examples/peers/lhs-compare.sh %s %s",\n' \
  "$(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cpus" "$(basename "$build")" "$seeds"
printf '"sfdopt": %s,\n' "$("$build/examples/sfdopt_bench_lhs" "$seeds")"
peer scipy "$py" "$here/lhs_scipy.py" "$seeds"; printf ',\n'
if command -v Rscript >/dev/null; then peer R_lhs Rscript "$here/lhs_maximinlhs.R" "$seeds"
else printf '"R_lhs": {"skipped": "Rscript not installed"}'; fi; printf ',\n'
peer python_ese "$py" "$here/lhs_ese.py" "$seeds"; printf '\n}\n'
