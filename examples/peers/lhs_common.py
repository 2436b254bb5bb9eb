"""Shared by the Python peers of the sfdopt LHS benchmark: the criteria in
the unit cube and the JSON of the two cases (80 x 3, 1000 x 10) over seeds."""
import json
import sys
import time

import numpy as np
from scipy.spatial.distance import pdist

CASES = ((80, 3), (1000, 10))


def criteria(x, p=50.0):
    """Minimum pairwise Euclidean distance and phi_p (relative to it)."""
    d = pdist(x)
    m = d.min()
    return float(m), float(((m / d) ** p).sum() ** (1.0 / p) / m)


def run(library, method, generate, seeds, extra=None):
    """generate(n, d, seed) -> n x d unit-cube design; prints the JSON."""
    cases = []
    for n, d in CASES:
        runs = []
        for s in range(1, seeds + 1):
            t0 = time.perf_counter()
            x = generate(n, d, s)
            sec = time.perf_counter() - t0
            dmin, phi = criteria(x)
            runs.append({"seed": s, "min_distance": dmin, "phi_p": phi, "seconds": sec})
        case = {"n": n, "d": d, **(extra or {}), "runs": runs}
        for key in ("min_distance", "phi_p", "seconds"):
            case["median_" + key] = float(np.median([r[key] for r in runs]))
        cases.append(case)
    json.dump({"library": library, "method": method, "cases": cases}, sys.stdout, indent=1)
    print()
