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

/* 1 when v[0 .. n) are all finite. */
int sfdopt_pareto_all_finite(const double *v, size_t n);

/* *out = a * b and 1, or 0 when that overflows size_t. */
int sfdopt_pareto_mul_ok(size_t a, size_t b, size_t *out);

#endif /* SFDOPT_PARETO_INTERNAL_H */
