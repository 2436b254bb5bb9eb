#!/usr/bin/python3
"""Reference values for the GP surrogate's agreement test
(tests/unit/sfdopt/test_sfdopt_gp_sklearn.c), from scikit-learn's
GaussianProcessRegressor and, for the trends scikit-learn does not have, from
the kriging equations written out in numpy.

Run with Debian's Python (the one that sees scikit-learn):
    /usr/bin/python3 examples/peers/gp_make_reference.py > tests/fixtures/gp_sklearn_reference.txt

Inputs are mapped to the unit cube here exactly as libsfdopt maps them
(u = (x - lo) / (hi - lo) over the given box), because scikit-learn works on
raw inputs. The mapping of libsfdopt's covariance
    K = s2 R + (n2 + tau) I        (R the correlation, tau the jitter)
onto scikit-learn's:
    kernel = ConstantKernel(s2) * RBF/Matern(l),  alpha = n2 + tau
(then scikit-learn's variance is libsfdopt's, the latent function's), or
    kernel = ConstantKernel(s2) * RBF/Matern(l) + WhiteKernel(n2),  alpha = tau
(then scikit-learn's variance is libsfdopt's plus n2, times std(y)^2 under
normalize_y). SFDOPT_GP_NORMALIZE_Y is normalize_y, SFDOPT_GP_TREND_ZERO is
scikit-learn's zero-mean GP.

Cases:
  fixed   scikit-learn, hyperparameters given (optimizer=None): mean, variance
  white   the same with the nugget as a WhiteKernel: mean, variance + nugget
  fitted  scikit-learn's maximum likelihood (L-BFGS-B, 10 starts) on the same
          bounds: its hyperparameters and log-likelihood, and cond(K) there
  trend   ordinary / universal kriging in numpy (GLS trend): mean, variance,
          profile log-likelihood and leave-one-out errors by brute-force refits
"""
import sys
import warnings

import numpy as np
import scipy
import sklearn
from sklearn.gaussian_process import GaussianProcessRegressor
from sklearn.gaussian_process.kernels import RBF, ConstantKernel, Matern, WhiteKernel

KERNELS = [(1, "se"), (2, "matern32"), (3, "matern52")]


def base_kernel(kid, ell, bounds="fixed"):
    if kid == 1:
        return RBF(length_scale=ell, length_scale_bounds=bounds)
    return Matern(length_scale=ell, length_scale_bounds=bounds, nu=1.5 if kid == 2 else 2.5)


def dataset(rng, d, n, ntest, lo, hi, noise):
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    x = lo + (hi - lo) * rng.random((n, d))
    u = (x - lo) / (hi - lo)
    y = np.sin(4 * u[:, 0]) + 0.5 * np.sum(u[:, 1:] ** 2, axis=1) + 3.0
    y = y + noise * rng.standard_normal(n)
    t = lo + (hi - lo) * (1.2 * rng.random((ntest, d)) - 0.1)
    return dict(d=d, n=n, lo=lo, hi=hi, x=x, y=y, t=t, u=u, ut=(t - lo) / (hi - lo))


def rows(out, a):
    for r in np.atleast_2d(a):
        out.write(" ".join("%.17g" % v for v in r) + "\n")


def corr(kid, ua, ub, ell):
    r2 = (((ua[:, None, :] - ub[None, :, :]) / ell) ** 2).sum(-1)
    if kid == 1:
        return np.exp(-0.5 * r2)
    r = np.sqrt((3.0 if kid == 2 else 5.0) * r2)
    if kid == 2:
        return (1 + r) * np.exp(-r)
    return (1 + r + r * r / 3) * np.exp(-r)


def kriging(kid, u, y, ut, ell, s2, n2, tau, trend):
    """Mean, latent variance and profile log-likelihood of the GLS-trend GP."""
    n, d = u.shape
    mid, half = (u.max(0) + u.min(0)) / 2, (u.max(0) - u.min(0)) / 2

    def basis(v):
        if trend == 1:
            return np.ones((len(v), 1))
        return np.hstack([np.ones((len(v), 1)), (v - mid) / half])

    K = s2 * corr(kid, u, u, ell) + (n2 + tau) * np.eye(n)
    F = basis(u)
    Ki = np.linalg.inv(K)
    A = F.T @ Ki @ F
    beta = np.linalg.solve(A, F.T @ Ki @ y)
    alpha = Ki @ (y - F @ beta)
    k = s2 * corr(kid, ut, u, ell)
    f = basis(ut)
    mean = f @ beta + k @ alpha
    r = k @ Ki @ F - f
    var = s2 - np.einsum("ij,jk,ik->i", k, Ki, k) + np.einsum("ij,jk,ik->i", r, np.linalg.inv(A), r)
    sign, logdet = np.linalg.slogdet(K)
    ll = -0.5 * (y - F @ beta) @ alpha - 0.5 * logdet - 0.5 * n * np.log(2 * np.pi)
    return mean, np.maximum(var, 0.0), ll


def main(out):
    rng = np.random.default_rng(20261217)
    sets = [dataset(rng, 1, 8, 10, [0.0], [2.0], 0.0),
            dataset(rng, 2, 20, 10, [-2.0, 10.0], [3.0, 20.0], 0.01),
            dataset(rng, 5, 40, 10, [-1.0] * 5, [1.0] * 5, 0.02)]
    out.write("# scikit-learn GaussianProcessRegressor reference, scikit-learn %s, scipy %s, "
              "numpy %s\n" % (sklearn.__version__, scipy.__version__, np.__version__))
    out.write("# made by: /usr/bin/python3 examples/peers/gp_make_reference.py"
              " > tests/fixtures/gp_sklearn_reference.txt\n")
    out.write("# dataset id d n ntest / lo / hi / x (n rows) / y (n) / test (ntest rows)\n")
    out.write("# fixed|white set kernel normalize s2 n2 tau / l (d) / mean (ntest) / var (ntest)\n")
    out.write("# fitted set kernel fit_nugget l_min l_max s2_min s2_max n2_min n2_max tau / "
              "l (d) / s2 n2 ll / cond(K)\n")
    out.write("# trend set kernel trend normalize s2 n2 tau / l (d) / mean / var / ll / loo (n)\n")
    for k, ds in enumerate(sets):
        out.write("dataset %d %d %d %d\n" % (k, ds["d"], ds["n"], len(ds["t"])))
        rows(out, ds["lo"])
        rows(out, ds["hi"])
        rows(out, ds["x"])
        rows(out, ds["y"])
        rows(out, ds["t"])
    ncase = 0
    for k, ds in enumerate(sets):
        d, u, y, ut = ds["d"], ds["u"], ds["y"], ds["ut"]
        ell = np.linspace(0.3, 0.8, d)
        for kid, _ in KERNELS:
            for normalize in (0, 1):
                for s2, n2, tau in ((1.5, 0.0, 1e-6), (0.7, 1e-3, 1e-10)):
                    for white in (0, 1):
                        if white and n2 == 0.0:
                            continue
                        kern = ConstantKernel(s2, "fixed") * base_kernel(kid, ell)
                        alpha = tau + (0.0 if white else n2)
                        if white:
                            kern = kern + WhiteKernel(n2, "fixed")
                        g = GaussianProcessRegressor(kern, alpha=alpha, optimizer=None,
                                                     normalize_y=bool(normalize))
                        g.fit(u, y)
                        mean, std = g.predict(ut, return_std=True)
                        out.write("%s %d %d %d %.17g %.17g %.17g\n"
                                  % ("white" if white else "fixed", k, kid, normalize, s2, n2, tau))
                        rows(out, ell)
                        rows(out, mean)
                        rows(out, std ** 2)
                        ncase += 1
        # maximum likelihood, normalised targets, the default-like bounds
        bounds = (1e-2, 1e2, 1e-4, 1e4, 1e-10, 1.0)
        for kid, _ in KERNELS:
            for fit_nugget in (0, 1):
                kern = ConstantKernel(1.0, bounds[2:4]) * base_kernel(kid, np.ones(d), bounds[0:2])
                tau = alpha = 0.0 if fit_nugget else 1e-8
                if fit_nugget:
                    kern = kern + WhiteKernel(1e-6, bounds[4:6])
                g = GaussianProcessRegressor(kern, alpha=alpha, normalize_y=True,
                                             n_restarts_optimizer=9, random_state=0)
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore")
                    g.fit(u, y)
                th = np.exp(g.kernel_.theta)
                s2, lf = th[0], th[1:1 + d]
                n2 = th[-1] if fit_nugget else 0.0
                out.write("fitted %d %d %d %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n"
                          % ((k, kid, fit_nugget) + bounds + (tau,)))
                rows(out, lf)
                rows(out, [s2, n2, g.log_marginal_likelihood_value_])
                rows(out, [condition(kid, u, lf, s2, n2 + tau)])
                ncase += 1
        # ordinary and universal kriging (numpy), fixed hyperparameters
        for kid, _ in KERNELS:
            for trend in (1, 2):
                for normalize in (0, 1):
                    s2, n2, tau = 1.2, 1e-4, 1e-10
                    m0, sd = (y.mean(), y.std()) if normalize else (0.0, 1.0)
                    yn = (y - m0) / sd
                    mean, var, ll = kriging(kid, u, yn, ut, ell, s2, n2, tau, trend)
                    loo = []
                    for i in range(ds["n"]):
                        keep = np.arange(ds["n"]) != i
                        # the fit's input map and trend coordinates stay those of all points
                        mi, _, _ = kriging_fixed_map(kid, u, yn, keep, i, ell, s2, n2, tau, trend)
                        loo.append(sd * (yn[i] - mi))
                    out.write("trend %d %d %d %d %.17g %.17g %.17g\n"
                              % (k, kid, trend, normalize, s2, n2, tau))
                    rows(out, ell)
                    rows(out, m0 + sd * mean)
                    rows(out, sd * sd * var)
                    rows(out, [ll])
                    rows(out, loo)
                    ncase += 1
    out.write("end %d\n" % ncase)


def condition(kid, u, ell, s2, diag):
    """cond(K) at the given hyperparameters: a relative rounding of eps in K or
    y moves ln L by up to about cond(K) eps, so that two correct codes agree
    only to that (the test's bar where it exceeds 1e-9)."""
    K = s2 * corr(kid, u, u, ell) + diag * np.eye(len(u))
    return np.linalg.cond(K)


def kriging_fixed_map(kid, u, y, keep, i, ell, s2, n2, tau, trend):
    """The model without point i, its trend coordinates those of all points."""
    mid, half = (u.max(0) + u.min(0)) / 2, (u.max(0) - u.min(0)) / 2
    uk, yk = u[keep], y[keep]
    n = len(uk)

    def basis(v):
        if trend == 1:
            return np.ones((len(v), 1))
        return np.hstack([np.ones((len(v), 1)), (v - mid) / half])

    K = s2 * corr(kid, uk, uk, ell) + (n2 + tau) * np.eye(n)
    F = basis(uk)
    Ki = np.linalg.inv(K)
    beta = np.linalg.solve(F.T @ Ki @ F, F.T @ Ki @ yk)
    alpha = Ki @ (yk - F @ beta)
    k = s2 * corr(kid, u[i:i + 1], uk, ell)
    return (basis(u[i:i + 1]) @ beta + k @ alpha)[0], None, None


if __name__ == "__main__":
    main(sys.stdout)
