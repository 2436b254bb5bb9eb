#!/usr/bin/python3
"""Peers of libsfdopt's SQP benchmark: scipy.optimize.minimize(method="SLSQP")
and NLopt's LD_SLSQP on the Hock-Schittkowski problems of tests/fixtures/hs_problems.h,
through ctypes on sqp_hs_shim.so (the same C functions, analytic gradients,
bounds and starting points as examples/bench/sfdopt_bench_sqp.c; starting points are
clipped into the bounds as libsfdopt does). Prints JSON on stdout in the
benchmark's format.

  /usr/bin/python3 sqp_peers.py path/to/sqp_hs_shim.so

"Function evaluations" (nfev): calls of the objective, each at one point
(scipy's nfev; for NLopt, calls of the objective function, which always
returns the gradient too). Run with Debian's /usr/bin/python3 (python3-scipy,
python3-nlopt)."""
import ctypes
import json
import math
import sys

import numpy as np
import scipy
import scipy.optimize as so

try:
    import nlopt
except ImportError:  # the scipy half still runs
    nlopt = None

TOL_F, TOL_V = 1e-6, 1e-8
lib = ctypes.CDLL(sys.argv[1] if len(sys.argv) > 1 else "./sqp_hs_shim.so")
dp = ctypes.POINTER(ctypes.c_double)
lib.hs_name.restype = ctypes.c_char_p
lib.hs_fstar.restype = ctypes.c_double
for fn in (lib.hs_obj, lib.hs_con):
    fn.argtypes = [ctypes.c_int, dp, dp, dp]


def ptr(a):
    return a.ctypes.data_as(dp)


class Problem:
    def __init__(self, k):
        self.k = k
        self.name = lib.hs_name(k).decode()
        dims = (ctypes.c_int * 3)()
        lib.hs_dims(k, dims)
        self.n, self.neq, self.nineq = dims
        self.m = self.neq + self.nineq
        self.x0, self.lo, self.hi = (np.zeros(self.n) for _ in range(3))
        lib.hs_start(k, ptr(self.x0), ptr(self.lo), ptr(self.hi))
        self.x0 = np.clip(self.x0, self.lo, self.hi)
        self.fstar = lib.hs_fstar(k)
        self.nfev = self.ngev = 0
        self.last_x = self.x0

    def f(self, x, grad=None):
        x = np.ascontiguousarray(x, dtype=float)
        f = ctypes.c_double()
        lib.hs_obj(self.k, ptr(x), ctypes.byref(f), ptr(grad) if grad is not None else None)
        return f.value

    def c(self, x, jac=None):
        x = np.ascontiguousarray(x, dtype=float)
        c = np.zeros(self.m)
        lib.hs_con(self.k, ptr(x), ptr(c), ptr(jac) if jac is not None else None)
        return c

    def jac(self, x):
        J = np.zeros(self.m * self.n)
        self.c(x, J)
        return J.reshape(self.m, self.n)

    def violation(self, x):
        v = max(0.0, float(np.max(self.lo - x)), float(np.max(x - self.hi)))
        if self.m:
            c = self.c(x)
            if self.neq:
                v = max(v, float(np.max(np.abs(c[: self.neq]))))
            if self.nineq:
                v = max(v, float(np.max(-c[self.neq:])))
        return v

    def record(self, x, nit, status):
        f = self.f(x)
        err, viol = abs(f - self.fstar), self.violation(x)
        return {"name": self.name, "n": self.n, "f": f, "fstar": self.fstar, "abs_err": err,
                "violation": viol, "iterations": nit, "nfev": self.nfev, "ngev": self.ngev,
                "status": status, "solved": bool(err <= TOL_F and viol <= TOL_V)}


def run_scipy(p):
    def fun(x):
        p.nfev += 1
        return p.f(x)

    def grad(x):
        p.ngev += 1
        g = np.zeros(p.n)
        p.f(x, g)
        return g

    cons = []
    if p.neq:
        cons.append({"type": "eq", "fun": lambda x: p.c(x)[: p.neq],
                     "jac": lambda x: p.jac(x)[: p.neq]})
    if p.nineq:
        cons.append({"type": "ineq", "fun": lambda x: p.c(x)[p.neq:],
                     "jac": lambda x: p.jac(x)[p.neq:]})
    bounds = [(None if math.isinf(l) else l, None if math.isinf(h) else h)
              for l, h in zip(p.lo, p.hi)]
    r = so.minimize(fun, p.x0, jac=grad, method="SLSQP", bounds=bounds, constraints=cons,
                    options={"ftol": 1e-12, "maxiter": 1000})
    return p.record(r.x, int(r.nit), r.message)


def run_nlopt(p):
    o = nlopt.opt(nlopt.LD_SLSQP, p.n)

    def fun(x, grad):
        p.nfev += 1
        p.last_x = np.array(x)
        if grad.size:
            p.ngev += 1
            g = np.zeros(p.n)
            f = p.f(x, g)
            grad[:] = g
            return f
        return p.f(x)

    def eqs(result, x, grad):
        J = np.zeros(p.m * p.n)
        c = p.c(x, J)
        result[:] = c[: p.neq]
        if grad.size:
            grad[:] = J.reshape(p.m, p.n)[: p.neq]

    def ineqs(result, x, grad):  # NLopt's convention is h(x) <= 0: pass -c
        J = np.zeros(p.m * p.n)
        c = p.c(x, J)
        result[:] = -c[p.neq:]
        if grad.size:
            grad[:] = -J.reshape(p.m, p.n)[p.neq:]

    o.set_min_objective(fun)
    o.set_lower_bounds(p.lo)
    o.set_upper_bounds(p.hi)
    if p.neq:
        o.add_equality_mconstraint(eqs, [1e-10] * p.neq)
    if p.nineq:
        o.add_inequality_mconstraint(ineqs, [1e-10] * p.nineq)
    o.set_ftol_rel(1e-12)
    o.set_xtol_rel(1e-12)
    o.set_maxeval(2000)
    try:
        x = o.optimize(p.x0)
        status = {1: "success", 2: "stopval", 3: "ftol", 4: "xtol", 5: "maxeval",
                  6: "maxtime"}.get(o.last_optimize_result(), str(o.last_optimize_result()))
    except Exception as e:  # NLopt raises on roundoff-limited or failure: report the last point
        x, status = p.last_x, type(e).__name__
    return p.record(np.asarray(x), None, status)


def summary(solver, version, rows):
    nf = sorted(r["nfev"] for r in rows)
    k = len(nf)
    med = nf[k // 2] if k % 2 else 0.5 * (nf[k // 2 - 1] + nf[k // 2])
    return {"solver": solver, "version": version, "gradients": "analytic", "problems": rows,
            "count": k, "solved": sum(r["solved"] for r in rows), "median_nfev": med}


def main():
    count = lib.hs_count()
    out = [summary("scipy SLSQP", scipy.__version__, [run_scipy(Problem(k)) for k in range(count)])]
    if nlopt is not None:
        ver = "%d.%d.%d" % (nlopt.version_major(), nlopt.version_minor(), nlopt.version_bugfix())
        out.append(summary("NLopt LD_SLSQP", ver, [run_nlopt(Problem(k)) for k in range(count)]))
    json.dump(out, sys.stdout, indent=1)
    print()


if __name__ == "__main__":
    main()
