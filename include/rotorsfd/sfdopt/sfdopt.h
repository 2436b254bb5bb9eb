/* libsfdopt — design of experiments, surrogates and optimisers, independent of
 * the rotor models (it knows nothing of rotors). Umbrella header: include it,
 * or only the parts you use. */
#ifndef SFDOPT_H
#define SFDOPT_H

#include "rotorsfd/sfdopt/version.h"
#include "rotorsfd/sfdopt/status.h"
#include "rotorsfd/sfdopt/lhs.h"    /* random and optimal Latin hypercubes */
#include "rotorsfd/sfdopt/rbf.h"    /* radial basis function surrogates */
#include "rotorsfd/sfdopt/gp.h"     /* Gaussian-process regression (kriging) */
#include "rotorsfd/sfdopt/infill.h" /* adaptive infill: EI, LCB, variance, EHVI, batches */
#include "rotorsfd/sfdopt/pareto.h" /* non-dominated sorting, hypervolume, IGD */
#include "rotorsfd/sfdopt/nsga2.h"  /* NSGA-II */
#include "rotorsfd/sfdopt/sqp.h"    /* sequential quadratic programming */
#include "rotorsfd/sfdopt/study.h"  /* the surrogate-based design study as one engine */

#endif /* SFDOPT_H */
