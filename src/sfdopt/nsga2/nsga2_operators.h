/* Internal to libsfdopt: NSGA-II's variation operators on real variables,
 * in the bounded forms of Deb's reference NSGA-II code (also pagmo's). */
#ifndef SFDOPT_NSGA2_OPERATORS_H
#define SFDOPT_NSGA2_OPERATORS_H

#include <stddef.h>

#include "common/internal.h"

/* Simulated binary crossover (Deb & Agrawal 1995), bounded: with
 * probability pc the pair is crossed, then each variable with probability
 * 1/2, the spread factor drawn from the SBX density truncated so that
 * children stay in [lo, hi]; children are copies of the parents otherwise. */
void sfdopt_nsga2_sbx(sfdopt_rng *r, size_t n, const double *lo, const double *hi, double pc,
                      double eta, const double *p1, const double *p2, double *c1, double *c2);

/* Polynomial mutation, the bounded "highly disruptive" form (Deb & Deb
 * 2014, eqs. 8-9): each variable with probability pm. */
void sfdopt_nsga2_mutate(sfdopt_rng *r, size_t n, const double *lo, const double *hi, double pm,
                         double eta, double *x);

#endif /* SFDOPT_NSGA2_OPERATORS_H */
