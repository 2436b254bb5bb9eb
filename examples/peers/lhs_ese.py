#!/usr/bin/python3
"""Peer for the sfdopt LHS benchmark: a straightforward numpy ESE (Jin, Chen &
Sudjianto 2005) written independently of sfdopt's C code from the paper:
centred points, phi_p (p = 50) minimised by column-wise element exchanges, J
candidates per inner iteration evaluated together through the O(n) update of
eq. 5.2, threshold acceptance, the outer-loop threshold control of sect. 4.2,
and the design of largest minimum distance kept. J, M and Th0 by Jin's rules.
80 x 3 and 1000 x 10, seeds 1..5; minimum distance and phi_50 in the unit
cube, wall time. JSON on stdout.

    /usr/bin/python3 examples/peers/lhs_ese.py [seeds] [outer_iterations]
"""
import sys

import numpy as np
from scipy.spatial.distance import pdist, squareform

from lhs_common import run


def ese(n, d, seed, outer=20, p=50.0):
    rng = np.random.default_rng(seed)
    x = np.column_stack([rng.permutation(n) + 0.5 for _ in range(d)])  # stratum units
    D = squareform(pdist(x, "sqeuclidean"))
    s2 = D[D > 0].min()
    off = ~np.eye(n, dtype=bool)
    T = np.zeros_like(D)
    T[off] = (s2 / D[off]) ** (p / 2)
    S = T[np.triu_indices(n, 1)].sum()

    def phi(S):
        return max(S, 0.0) ** (1 / p) / np.sqrt(s2)

    ne = n * (n - 1) // 2
    J = max(1, min(ne // 5, 50))
    M = max(1, min(2 * ne * d // J, 100))
    f = phi(S)
    th = 0.005 * f
    best_x, best_m, best_f = x.copy(), s2, f
    f_best = f
    up = False
    col = 0
    for _ in range(outer):
        f_old = f_best
        n_acc = n_imp = 0
        for _ in range(M):
            c = col % d
            col += 1
            i1 = rng.integers(0, n, J)
            i2 = (i1 + rng.integers(1, n, J)) % n
            a, b = x[i1, c], x[i2, c]
            g = (b - a)[:, None] * ((a + b)[:, None] - 2 * x[None, :, c])  # J x n
            n1 = D[i1] + g
            n2 = D[i2] - g
            mask = np.ones((J, n), dtype=bool)
            mask[np.arange(J), i1] = False
            mask[np.arange(J), i2] = False
            with np.errstate(divide="ignore"):
                t1 = np.where(mask, (s2 / n1) ** (p / 2), 0.0)
                t2 = np.where(mask, (s2 / n2) ** (p / 2), 0.0)
            delta = (t1 - T[i1] * mask).sum(1) + (t2 - T[i2] * mask).sum(1)
            j = int(np.argmin(delta))
            f_try = phi(S + delta[j])
            if f_try - f > th * rng.random():
                continue
            r1, r2 = i1[j], i2[j]
            x[r1, c], x[r2, c] = x[r2, c], x[r1, c]
            for r in (r1, r2):
                D[r] = D[:, r] = ((x - x[r]) ** 2).sum(1)
                t = np.zeros(n)
                o = np.arange(n) != r
                t[o] = (s2 / D[r, o]) ** (p / 2)
                T[r] = T[:, r] = t
            S = T[np.triu_indices(n, 1)].sum() if n <= 100 else S + delta[j]
            f = phi(S)
            n_acc += 1
            if f < f_best:
                f_best = f
                n_imp += 1
            m = D[off].min()
            if m > best_m or (m == best_m and f < best_f):
                best_x, best_m, best_f = x.copy(), m, f
        ratio = n_acc / M
        if f_old - f_best > 1e-6 * f_old:
            if ratio >= 0.1 and n_imp < n_acc:
                th *= 0.8
            elif not (ratio >= 0.1 and n_imp == n_acc):
                th /= 0.8
        else:
            if ratio < 0.1:
                up = True
            if ratio > 0.8:
                up = False
            th = th / 0.7 if up else th * 0.9
        S = T[np.triu_indices(n, 1)].sum()
        f = phi(S)
    return best_x / n


if __name__ == "__main__":
    seeds = int(sys.argv[1]) if len(sys.argv) > 1 else 5
    outer = int(sys.argv[2]) if len(sys.argv) > 2 else 20
    run("numpy " + np.__version__ + " (examples/peers/lhs_ese.py)",
        "ESE maximin, p = 50, centred", lambda n, d, s: ese(n, d, s, outer), seeds,
        {"outer_iterations": outer})
