#!/usr/bin/python3
"""scikit-learn's GaussianProcessRegressor on the data of
examples/bench/sfdopt_bench_gp.c (the same splitmix64 stream, so the same
points bit for bit): Friedman's function in 5-D, Matern nu = 2.5 with one
length scale per input, a fitted constant and WhiteKernel nugget, the bounds
of libsfdopt's defaults, normalize_y, 10 starts (n_restarts_optimizer = 9).
libsfdopt's counterpart is `sfdopt_bench_gp --zero-trend`. Prints JSON.

    /usr/bin/python3 examples/peers/gp_sklearn_bench.py [--quick]
"""
import json
import sys
import time
import warnings

import numpy as np
import sklearn
from sklearn.gaussian_process import GaussianProcessRegressor
from sklearn.gaussian_process.kernels import ConstantKernel, Matern, WhiteKernel

MASK = (1 << 64) - 1


class SplitMix:
    def __init__(self, seed):
        self.s = seed

    def uniform(self):
        self.s = (self.s + 0x9E3779B97F4A7C15) & MASK
        z = self.s
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK
        return ((z ^ (z >> 31)) >> 11) * 2.0 ** -53


def friedman(x):
    return (10 * np.sin(np.pi * x[:, 0] * x[:, 1]) + 20 * (x[:, 2] - 0.5) ** 2 + 10 * x[:, 3]
            + 5 * x[:, 4])


def sample(rng, n):
    x = np.array([[rng.uniform() for _ in range(5)] for _ in range(n)])
    return x, friedman(x)


def main():
    quick = "--quick" in sys.argv
    xt, yt = sample(SplitMix(2026), 1000)
    runs = []
    for n in (20, 50, 100, 200) if quick else (20, 50, 100, 200, 400):
        x, y = sample(SplitMix(100 + n), n)
        kern = (ConstantKernel(1.0, (1e-4, 1e4)) * Matern(np.ones(5), (1e-2, 1e2), nu=2.5)
                + WhiteKernel(1e-6, (1e-10, 1.0)))
        g = GaussianProcessRegressor(kern, alpha=1e-10, normalize_y=True,
                                     n_restarts_optimizer=9, random_state=0)
        t0 = time.perf_counter()
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            g.fit(x, y)
        t1 = time.perf_counter()
        m, sd = g.predict(xt, return_std=True)
        t2 = time.perf_counter()
        runs.append(dict(n=n, fit_s=t1 - t0, predict_us_per_point=1e6 * (t2 - t1) / len(xt),
                         nrmse=float(np.sqrt(np.mean((m - yt) ** 2)) / np.std(yt)),
                         log_likelihood=float(g.log_marginal_likelihood_value_)))
    print(json.dumps(dict(library="scikit-learn " + sklearn.__version__, problem="friedman5",
                          runs=runs), indent=2))


if __name__ == "__main__":
    main()
