#!/usr/bin/python3
"""scipy.interpolate.RBFInterpolator on the data sets examples/sfdopt_bench_rbf
wrote with --data DIR: the same kernels, epsilons (the ones libsfdopt chose),
tail degree and unit-cube scaling, so that the NRMSE must agree and the times
compare like for like.

    /usr/bin/python3 examples/peers/rbf_scipy.py OURS.json DIR > scipy.json
"""
import json
import os
import sys
import time

import numpy as np
import scipy
from scipy.interpolate import RBFInterpolator


def load(path):
    with open(path) as f:
        n, d, nt = (int(v) for v in f.readline().split())
        lo = np.array(f.readline().split(), float)
        hi = np.array(f.readline().split(), float)
        a = np.loadtxt(f)
    # the same map as libsfdopt's sfdopt_rbf_set_bounds: u = (x - lo) / (hi - lo)
    u = (a[:, :d] - lo) / (hi - lo)
    return u[:n], a[:n, d], u[n:], a[n:, d]


def nrmse(pred, yt):
    return float(np.sqrt(np.sum((pred - yt) ** 2) / np.sum((yt - yt.mean()) ** 2)))


def main(ours_path, data_dir):
    with open(ours_path) as f:
        ours = json.load(f)
    out = {"library": "scipy %s (numpy %s)" % (scipy.__version__, np.__version__),
           "openblas_num_threads": os.environ.get("OPENBLAS_NUM_THREADS", "unset (all cores)"),
           "accuracy": [], "timing": []}
    for e in ours["accuracy"]:
        x, y, xt, yt = load(os.path.join(data_dir, e["data"] + ".txt"))
        t0 = time.perf_counter()
        f = RBFInterpolator(x, y, kernel=e["kernel"], epsilon=e["epsilon"], degree=e["degree"])
        t1 = time.perf_counter()
        out["accuracy"].append(dict(data=e["data"], kernel=e["kernel"], epsilon=e["epsilon"],
                                    nrmse=nrmse(f(xt), yt), fit_seconds=t1 - t0))
    for e in ours["timing"]:
        x, y, xt, yt = load(os.path.join(data_dir, e["data"] + ".txt"))
        fit = pred = float("inf")
        for _ in range(e["repeats"]):
            t0 = time.perf_counter()
            f = RBFInterpolator(x, y, kernel=e["kernel"], degree=e["degree"])
            t1 = time.perf_counter()
            p = f(xt)
            t2 = time.perf_counter()
            fit, pred = min(fit, t1 - t0), min(pred, t2 - t1)
        out["timing"].append(dict(data=e["data"], n=e["n"], fit_seconds=fit,
                                  predict_seconds=pred, nrmse=nrmse(p, yt)))
    json.dump(out, sys.stdout, indent=1)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
