/* libsfdopt — design of experiments, surrogates and optimisers, independent of
 * the rotor models (it knows nothing of rotors). Umbrella header: include it,
 * or only the parts you use. */
#ifndef ROTORSFD_SFDOPT_H
#define ROTORSFD_SFDOPT_H

#include "rotorsfd/sfdopt_version.h"
#include "rotorsfd/sfdopt_status.h"
#include "rotorsfd/sfdopt_lhs.h"    /* random and optimal Latin hypercubes */
#include "rotorsfd/sfdopt_rbf.h"    /* radial basis function surrogates */
#include "rotorsfd/sfdopt_pareto.h" /* non-dominated sorting, hypervolume, IGD */
#include "rotorsfd/sfdopt_nsga2.h"  /* NSGA-II */
#include "rotorsfd/sfdopt_sqp.h"    /* sequential quadratic programming */

#endif /* ROTORSFD_SFDOPT_H */
