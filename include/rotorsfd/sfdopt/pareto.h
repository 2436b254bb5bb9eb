/* libsfdopt — Pareto-front utilities: non-dominated filtering and sorting,
 * crowding distance, exact hypervolume and IGD.
 *
 * Every objective is minimised. A set of n points in m objectives is an
 * n x m row-major array F (point i is F[i*m .. i*m+m)). Point a dominates b
 * when a_k <= b_k for every k and a_k < b_k for at least one k; equal points
 * do not dominate each other. All functions are pure (no state, no globals);
 * those that need scratch memory allocate it and return SFDOPT_ENOMEM when
 * that fails. Non-finite coordinates, NULL arrays or m == 0 give
 * SFDOPT_EINVAL; on any failure the outputs are left untouched. Finite
 * coordinates far apart (+-1e308) are computed scaled where a difference or
 * a product would overflow: the hypervolume and IGD are returned when they
 * are finite themselves, SFDOPT_ENONFINITE when they exceed DBL_MAX. */
#ifndef SFDOPT_PARETO_H
#define SFDOPT_PARETO_H

#include <stddef.h>

#include "rotorsfd/sfdopt/export.h"
#include "rotorsfd/sfdopt/status.h"

SFDOPT_EXTERN_C_BEGIN

/* Indices (ascending) of the points of F that no other point dominates, into
 * idx[0 .. *count) (idx must hold n entries). O(n^2 m), no allocation. */
SFDOPT_API int sfdopt_pareto_nondominated(const double *F, size_t n, size_t m, size_t *idx,
                                          size_t *count);

/* Fast non-dominated sorting (Deb et al. 2002, Sec. III-A): rank[i] = 0 for
 * the first front, 1 for the next, ... With cv != NULL, cv[i] >= 0 is point
 * i's total constraint violation (0 = feasible) and Deb's constrained
 * domination is used (Deb et al. 2002, Sec. IV-B): a feasible point
 * dominates an infeasible one, of two infeasible points the one with the
 * smaller violation dominates, two feasible points compare by Pareto
 * dominance. Computed by the efficient non-dominated sort of Zhang et al.
 * (2015, ENS-SS): the same fronts, O(n^2 m) time at worst, O(n) memory. */
SFDOPT_API int sfdopt_pareto_rank(const double *F, size_t n, size_t m, const double *cv,
                                  int *rank);

/* Crowding distance (Deb et al. 2002, Sec. III-B) of every point within its
 * front (the points sharing its rank): per objective, the two extreme points
 * get +infinity and the others the normalised distance between their two
 * neighbours, summed over objectives. Fronts of one or two points are all
 * +infinity; an objective that is constant over a front adds nothing.
 * Ranks must lie in [0, n). */
SFDOPT_API int sfdopt_pareto_crowding(const double *F, size_t n, size_t m, const int *rank,
                                      double *crowding);

/* Exact hypervolume of the region dominated by F and bounded by the
 * reference point ref[0 .. m): the Lebesgue measure of the union of the
 * boxes [F_i, ref]. Points that do not strictly dominate ref contribute
 * nothing; n == 0 gives 0. m = 1, 2: sort and sweep, O(n log n); m = 3: the
 * dimension sweep of Beume et al. (2009) with a sorted-array front,
 * O(n^2) worst case; m >= 4: slicing along the last objective down to the
 * 3-D case (exact, but O(n^(m-2)) — meant for small sets). */
SFDOPT_API int sfdopt_pareto_hypervolume(const double *F, size_t n, size_t m, const double *ref,
                                         double *hv);

/* Inverted generational distance: the mean over the nr reference points R
 * (nr x m) of the Euclidean distance to the nearest point of F
 * (Coello & Reyes Sierra 2004). n, nr >= 1. */
SFDOPT_API int sfdopt_pareto_igd(const double *F, size_t n, const double *R, size_t nr, size_t m,
                                 double *igd);

SFDOPT_EXTERN_C_END

#endif /* SFDOPT_PARETO_H */
