/* Internal to the infill module: the handle (infill.c), shared by the
 * selection (infill_select.c) and the loop (infill_run.c). */
#ifndef SFDOPT_INFILL_INTERNAL_H
#define SFDOPT_INFILL_INTERNAL_H

#include <stddef.h>
#include <stdint.h>

#include "common/internal.h"
#include "rotorsfd/sfdopt/infill.h"

/* A selected point is at least this many box widths (max norm) from every
 * data point and every point chosen before it, so refits stay positive
 * definite without a nugget and a batch has q distinct points. */
#define SFDOPT_INFILL_SEPARATION 1e-6

struct sfdopt_infill {
  size_t d;
  int criterion, batch, starts;
  size_t output, candidates, initial, batch_size;
  double kappa, tol, target, target_hv;
  double *lo, *hi; /* d each */
  double ref[2];
  int has_ref;
  uint64_t seed;
  sfdopt_infill_fn fn;
  void *userdata;
  char errmsg[SFDOPT_ERRMSG_LEN];
};

/* Outputs the criterion needs (1, or 2 for EHVI). */
static inline size_t sfdopt_infill_objective_count(const sfdopt_infill *h) {
  return h->criterion == SFDOPT_INFILL_EHVI ? 2 : 1;
}

/* sfdopt_infill_select with the candidates of sub-streams stream, stream +
 * 1, ... of the seed (the loop passes its evaluation count, so that every
 * selection draws new candidates). */
int sfdopt_infill_select_stream(sfdopt_infill *h, const sfdopt_gp *gp, size_t n,
                                const double *x, const double *y, size_t q, double *xnew,
                                uint64_t stream);

#endif /* SFDOPT_INFILL_INTERNAL_H */
