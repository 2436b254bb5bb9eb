#!/usr/bin/python3
"""Peer for the sfdopt LHS benchmark: scipy.stats.qmc.LatinHypercube with
optimization="random-cd" (centred, scramble=False, as sfdopt's default),
80 x 3 and 1000 x 10, seeds 1..5; the minimum pairwise Euclidean distance and
phi_50 in the unit cube, and the wall time. JSON on stdout.

    /usr/bin/python3 examples/peers/lhs_scipy.py [seeds]
"""
import sys

import scipy
from scipy.stats import qmc

from lhs_common import run


def generate(n, d, seed):
    return qmc.LatinHypercube(d=d, scramble=False, optimization="random-cd", seed=seed).random(n)


if __name__ == "__main__":
    run("scipy " + scipy.__version__,
        "qmc.LatinHypercube(scramble=False, optimization='random-cd')", generate,
        int(sys.argv[1]) if len(sys.argv) > 1 else 5)
