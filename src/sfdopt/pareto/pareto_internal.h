/* Internal to libsfdopt: small helpers shared by the Pareto utilities and
 * NSGA-II. */
#ifndef SFDOPT_PARETO_INTERNAL_H
#define SFDOPT_PARETO_INTERNAL_H

#include <stddef.h>

/* Sorts idx[0 .. n) so that key[idx[k] * stride] ascends; equal keys keep
 * their order (C99 has no qsort_r, and a stable sort keeps results
 * independent of the C library). tmp is scratch of n entries. No NaN keys. */
void sfdopt_pareto_argsort(size_t *idx, size_t n, const double *key, size_t stride, size_t *tmp);

/* order[0 .. n) = 0 .. n-1 grouped by ascending rank (stable, by index
 * within a rank; a counting sort). Ranks in [0, n). count: n+1 entries of
 * scratch. */
void sfdopt_pareto_group_by_rank(const int *rank, size_t n, size_t *order, size_t *count);

/* Crowding distance (Deb et al. 2002, Sec. III-B) of the front
 * idx[0 .. len) of F (m objectives) into crowding[idx[k]]; idx is reordered.
 * tmp: len entries of scratch. */
void sfdopt_pareto_front_crowding(const double *F, size_t m, size_t *idx, size_t len,
                                  double *crowding, size_t *tmp);

/* Crowding distance of every point of F (n x m) within its front, as
 * sfdopt_pareto_crowding, in caller-provided scratch so it cannot fail:
 * ranks in [0, n), order n entries, tmp n+1 entries. */
void sfdopt_pareto_crowding_work(const double *F, size_t n, size_t m, const int *rank,
                                 double *crowding, size_t *order, size_t *tmp);

#endif /* SFDOPT_PARETO_INTERNAL_H */
