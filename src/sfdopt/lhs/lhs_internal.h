/* Internal to libsfdopt: the optimal-LHS search (lhs_ese.c) as called by the
 * handle (lhs.c). */
#ifndef SFDOPT_LHS_INTERNAL_H
#define SFDOPT_LHS_INTERNAL_H

#include <signal.h>
#include <stddef.h>

#include "common/internal.h"
#include "rotorsfd/sfdopt/lhs.h"

/* What one search does; inner and candidates 0 select Jin et al.'s rules. */
typedef struct sfdopt_lhs_search {
  size_t n, d;
  int keep_maximin; /* 1: keep the design of largest d_min met; 0: of smallest phi_p */
  double p;
  size_t outer, inner, candidates;
  double threshold_init, alpha1, alpha2, alpha3, tol, time_limit;
  sfdopt_lhs_progress_fn progress;
  void *userdata;
  const volatile sig_atomic_t *stop;
} sfdopt_lhs_search;

typedef struct sfdopt_lhs_search_stats {
  size_t outer_done;
  double tried;
} sfdopt_lhs_search_stats;

/* Jin, Chen & Sudjianto (2005), sect. 4: J = min(ne / 5, 50) (at least 1)
 * and M = min(2 ne d / J, 100), ne = n (n - 1) / 2; a requested J is capped
 * at ne. */
void sfdopt_lhs_ese_sizes(size_t n, size_t d, size_t want_inner, size_t want_candidates,
                          size_t *inner, size_t *candidates);

/* ESE on cols: d columns of n coordinates in units of one stratum (a point
 * in stratum i has its coordinate in [i, i + 1)). Exchanges within a column
 * keep every column's set of values, so the Latin property. On SFDOPT_OK and
 * SFDOPT_ECANCELLED cols holds the design kept; on SFDOPT_ENOMEM it is
 * unchanged. Needs n >= 2. */
int sfdopt_lhs_ese(const sfdopt_lhs_search *s, sfdopt_rng *rng, double *cols,
                   sfdopt_lhs_search_stats *stats);

#endif /* SFDOPT_LHS_INTERNAL_H */
