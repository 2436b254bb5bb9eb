#!/usr/bin/python3
"""Reference predictions of scipy.interpolate.RBFInterpolator for the RBF
surrogate's agreement test (tests/unit/sfdopt/test_sfdopt_rbf_scipy.c).

Run with Debian's Python (the one that sees scipy):
    /usr/bin/python3 examples/peers/rbf_make_reference.py > tests/fixtures/rbf_scipy_reference.txt

Every kernel, tail degrees -1/0/1, smoothing 0 and 1e-3, in 2-D (two outputs)
and 5-D (one output). Inputs are mapped to the unit cube here exactly as
libsfdopt maps them, u = (x - lo) / (hi - lo), because scipy works on raw
inputs: 'box' uses the given bounds, 'data' the training data's min/max,
'none' feeds scipy the raw inputs (libsfdopt with unit scaling off).
"""
import sys

import numpy as np
import scipy
from scipy.interpolate import RBFInterpolator

KERNELS = [  # (scipy name, sfdopt_rbf_kernel value, epsilon used)
    ("gaussian", 1, 2.0),
    ("multiquadric", 2, 1.5),
    ("inverse_multiquadric", 3, 2.0),
    ("thin_plate_spline", 4, 1.0),  # shape-free: libsfdopt ignores epsilon
    ("cubic", 5, 1.0),
    ("linear", 6, 1.0),
]


def dataset(rng, d, n, m, ntest, lo, hi):
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    x = lo + (hi - lo) * rng.random((n, d))
    u = (x - lo) / (hi - lo)
    cols = [np.sin(3 * u[:, 0]) + np.sum(u[:, 1:] ** 2, axis=1)]
    if m > 1:
        cols.append(np.exp(-u[:, 0]) * np.cos(2 * np.sum(u, axis=1)))
    y = np.stack(cols, axis=1)
    # test points: inside the box, and a few 10 % beyond it
    t = lo + (hi - lo) * (1.2 * rng.random((ntest, d)) - 0.1)
    return dict(d=d, n=n, m=m, lo=lo, hi=hi, x=x, y=y, t=t)


def mapped(ds, scaling, pts):
    if scaling == "box":
        return (pts - ds["lo"]) / (ds["hi"] - ds["lo"])
    if scaling == "data":
        mn, mx = ds["x"].min(axis=0), ds["x"].max(axis=0)
        return (pts - mn) / (mx - mn)
    return pts


def rows(out, a):
    for r in np.atleast_2d(a):
        out.write(" ".join("%.17g" % v for v in r) + "\n")


def main(out):
    rng = np.random.default_rng(20240601)
    sets = [dataset(rng, 2, 30, 2, 12, [-2.0, 10.0], [3.0, 20.0]),
            dataset(rng, 5, 60, 1, 12, [-1.0] * 5, [1.0] * 5)]
    out.write("# scipy.interpolate.RBFInterpolator reference, scipy %s, numpy %s\n"
              % (scipy.__version__, np.__version__))
    out.write("# made by: /usr/bin/python3 examples/peers/rbf_make_reference.py"
              " > tests/fixtures/rbf_scipy_reference.txt\n")
    out.write("# dataset id d n m ntest / lo / hi / x (n rows) / y (n rows) / test (ntest rows)\n")
    out.write("# case dataset kernel_name kernel_id epsilon degree smoothing scaling / "
              "predictions (ntest rows)\n")
    for k, ds in enumerate(sets):
        out.write("dataset %d %d %d %d %d\n" % (k, ds["d"], ds["n"], ds["m"], len(ds["t"])))
        rows(out, ds["lo"])
        rows(out, ds["hi"])
        rows(out, ds["x"])
        rows(out, ds["y"])
        rows(out, ds["t"])
    ncase = 0
    for k, ds in enumerate(sets):
        for name, kid, eps in KERNELS:
            for degree in (-1, 0, 1):
                for smoothing in (0.0, 1e-3):
                    for scaling in ("box", "data") if k == 0 else ("box",):
                        write_case(out, k, ds, name, kid, eps, degree, smoothing, scaling)
                        ncase += 1
    # unit scaling off: scipy on the raw inputs (2-D set; epsilon for its units)
    for name, kid, eps in [("gaussian", 1, 0.4), ("multiquadric", 2, 0.3),
                           ("cubic", 5, 1.0), ("thin_plate_spline", 4, 1.0)]:
        write_case(out, 0, sets[0], name, kid, eps, 1, 0.0, "none")
        ncase += 1
    out.write("end %d\n" % ncase)


def write_case(out, k, ds, name, kid, eps, degree, smoothing, scaling):
    import warnings
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # degree below a kernel's minimum warns
        f = RBFInterpolator(mapped(ds, scaling, ds["x"]), ds["y"], kernel=name,
                            epsilon=eps, degree=degree, smoothing=smoothing)
    p = f(mapped(ds, scaling, ds["t"]))
    out.write("case %d %s %d %.17g %d %.17g %s\n" % (k, name, kid, eps, degree, smoothing,
                                                     scaling))
    rows(out, p)


if __name__ == "__main__":
    main(sys.stdout)
