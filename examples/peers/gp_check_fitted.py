#!/usr/bin/python3
"""scikit-learn's log marginal likelihood at libsfdopt's fitted hyperparameters.

    rm -f /tmp/gp_fitted.txt
    GP_FITTED_OUT=/tmp/gp_fitted.txt build/tests/test_sfdopt_gp_sklearn
    /usr/bin/python3 examples/peers/gp_check_fitted.py /tmp/gp_fitted.txt

The test writes, for each "fitted" case of tests/fixtures/gp_sklearn_reference.txt,
the optimum of libsfdopt's own search ("set kernel fit_nugget tau s2 n2 lnL l_1 .. l_d");
this script rebuilds scikit-learn's model there (the mapping of
examples/peers/gp_make_reference.py, optimizer=None) and prints both values, their
relative difference and cond(K)."""
import sys

import numpy as np
from sklearn.gaussian_process import GaussianProcessRegressor
from sklearn.gaussian_process.kernels import RBF, ConstantKernel, Matern, WhiteKernel

FIXTURE = "tests/fixtures/gp_sklearn_reference.txt"


def datasets():
    words = [w for line in open(FIXTURE) if not line.startswith("#") for w in line.split()]
    sets, i = [], 0
    while i < len(words):
        if words[i] != "dataset":
            i += 1
            continue
        d, n, nt = int(words[i + 2]), int(words[i + 3]), int(words[i + 4])
        v = np.array(words[i + 5:i + 5 + 2 * d + n * d + n], float)
        lo, hi = v[:d], v[d:2 * d]
        x = v[2 * d:2 * d + n * d].reshape(n, d)
        y = v[2 * d + n * d:]
        sets.append(((x - lo) / (hi - lo), y))
        i += 5 + 2 * d + n * d + n + nt * d
    return sets


def main(path):
    sets = datasets()
    worst = 0.0
    for line in open(path):
        f = line.split()
        k, kid, nug = int(f[0]), int(f[1]), int(f[2])
        tau, s2, n2, ll = map(float, f[3:7])
        ell = np.array(f[7:], float)
        u, y = sets[k]
        base = (RBF(ell, "fixed") if kid == 1 else
                Matern(ell, "fixed", nu=1.5 if kid == 2 else 2.5))
        kern = ConstantKernel(s2, "fixed") * base
        if nug:
            kern = kern + WhiteKernel(n2, "fixed")
        g = GaussianProcessRegressor(kern, alpha=tau, optimizer=None, normalize_y=True).fit(u, y)
        sk = g.log_marginal_likelihood_value_
        K = g.kernel_(u) + tau * np.eye(len(u))
        rel = abs(sk - ll) / max(abs(sk), 1.0)
        worst = max(worst, rel)
        print("set %d kernel %d nugget %d: libsfdopt %.12g, scikit-learn %.12g, rel %.2g, "
              "cond %.2g" % (k, kid, nug, ll, sk, rel, np.linalg.cond(K)))
    print("worst relative difference %.3g" % worst)


if __name__ == "__main__":
    main(sys.argv[1])
