#!/bin/sh
# The RBF surrogate's benchmark beside scipy's RBFInterpolator on identical
# data, with OpenBLAS on 1 and on 2 threads; prints one JSON document.
#   sh examples/peers/rbf-compare.sh [BUILD_DIR]      (default: build-rbf)
# Needs Debian's /usr/bin/python3 with scipy (python3-scipy).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
build=${1:-$src/build-rbf}
cmake --build "$build" --target sfdopt_bench_rbf >/dev/null
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for t in 1 2; do
  mkdir -p "$tmp/data$t"
  OPENBLAS_NUM_THREADS=$t "$build/examples/sfdopt_bench_rbf" --data "$tmp/data$t" >"$tmp/ours$t.json"
  OPENBLAS_NUM_THREADS=$t /usr/bin/python3 "$here/rbf_scipy.py" "$tmp/ours$t.json" "$tmp/data$t" \
    >"$tmp/scipy$t.json"
done
/usr/bin/python3 - "$tmp" <<'PY'
import json, platform, subprocess, sys
tmp = sys.argv[1]
model = [l.split(":", 1)[1].strip() for l in subprocess.run(
    ["lscpu"], capture_output=True, text=True).stdout.splitlines() if l.startswith("Model name")]
out = {"machine": (model[0] if model else platform.machine()), "runs": []}
for t in (1, 2):
    ours = json.load(open("%s/ours%d.json" % (tmp, t)))
    peer = json.load(open("%s/scipy%d.json" % (tmp, t)))
    run = {"openblas_num_threads": t, "sfdopt": ours["library"], "peer": peer["library"],
           "accuracy": [], "timing": []}
    for a, b in zip(ours["accuracy"], peer["accuracy"]):
        run["accuracy"].append(dict(problem=a["problem"], n=a["n"], kernel=a["kernel"],
                                    epsilon=a["epsilon"], nrmse_sfdopt=a["nrmse"],
                                    nrmse_scipy=b["nrmse"],
                                    nrmse_rel_diff=abs(a["nrmse"] - b["nrmse"]) / b["nrmse"]))
    for a, b in zip(ours["timing"], peer["timing"]):
        run["timing"].append(dict(n=a["n"], d=a["d"], kernel=a["kernel"],
                                  fit_sfdopt=a["fit_seconds"], fit_scipy=b["fit_seconds"],
                                  fit_ratio_scipy_over_sfdopt=b["fit_seconds"] / a["fit_seconds"],
                                  predict_1000_sfdopt=a["predict_seconds"],
                                  predict_1000_scipy=b["predict_seconds"],
                                  loo_sfdopt=a["loo_seconds"],
                                  nrmse_sfdopt=a["nrmse"], nrmse_scipy=b["nrmse"]))
    out["runs"].append(run)
print(json.dumps(out, indent=1))
PY
