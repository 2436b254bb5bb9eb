#!/bin/sh
# libsfdopt's SQP beside scipy's and NLopt's SLSQP on the same Hock–Schittkowski
# problems (tests/fixtures/hs_problems.h), same starting points, analytic gradients.
# Builds the benchmark (in BUILD, default build-sqp) and the problems' shim
# for the peers, runs all three and prints one JSON document: per problem
# the three results side by side, then each solver's count of problems solved
# (|f - f*| <= 1e-6, violation <= 1e-8) and median objective evaluations.
#
#   sh examples/peers/sqp-compare.sh [BUILD]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${1:-$root/build-sqp}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" --target sfdopt_bench_sqp -j2 >/dev/null
cc -O2 -shared -fPIC -o "$tmp/sqp_hs_shim.so" "$here/sqp_hs_shim.c" -lm

"$build/examples/sfdopt_bench_sqp" > "$tmp/ours.json"
/usr/bin/python3 "$here/sqp_peers.py" "$tmp/sqp_hs_shim.so" > "$tmp/peers.json"

/usr/bin/python3 - "$tmp/ours.json" "$tmp/peers.json" <<'PY'
import json, sys
ours = json.load(open(sys.argv[1]))
runs = [ours] + json.load(open(sys.argv[2]))
keys = ("f", "abs_err", "violation", "iterations", "nfev", "ngev", "status", "solved")
table = []
for i, p in enumerate(ours["problems"]):
    row = {"name": p["name"], "n": p["n"], "fstar": p["fstar"]}
    for r in runs:
        q = r["problems"][i]
        assert q["name"] == p["name"]
        row[r["solver"]] = {k: q[k] for k in keys}
    table.append(row)
# the quality bar: solved by us wherever a peer solves it, plus HS007 and HS100
peer_solved = {row["name"] for row in table
               if any(row[r["solver"]]["solved"] for r in runs[1:])}
must = sorted(peer_solved | {"HS007", "HS100"})
missed = [n for n in must if not next(r for r in table if r["name"] == n)[ours["solver"]]["solved"]]
summary = {r["solver"]: {"version": r.get("version", "this tree"), "solved": r["solved"],
                         "count": r["count"], "median_nfev": r["median_nfev"]} for r in runs}
json.dump({"problems": table, "summary": summary,
           "bar": {"required": must, "missed_by_sfdopt": missed}}, sys.stdout, indent=1)
print()
PY
