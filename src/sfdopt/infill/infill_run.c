/* The infill loop: a maximin Latin hypercube, then batches chosen by the
 * criterion and evaluated by the caller's function, until the budget or the
 * target (docs/sfdopt-infill.md). */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gp/gp_internal.h"
#include "infill_internal.h"
#include "rotorsfd/sfdopt/lhs.h"
#include "rotorsfd/sfdopt/pareto.h"

/* The caller's function on rows [from, from + k) of x into y; the rows are
 * kept only when it succeeds with finite values. */
static int evaluate(sfdopt_infill *h, size_t m, size_t from, size_t k, const double *x,
                    double *y) {
  int rc = h->fn(h->userdata, k, x + from * h->d, y + from * m);
  if (rc != 0) {
    sfdopt_errmsg_set(h->errmsg, "sfdopt_infill_run: the objective returned %d for points "
                      "%zu..%zu", rc, from, from + k - 1);
    return SFDOPT_ECALLBACK;
  }
  size_t bad = sfdopt_first_nonfinite(y + from * m, k * m);
  if (bad < k * m) {
    sfdopt_errmsg_set(h->errmsg, "sfdopt_infill_run: the objective gave y[%zu][%zu] = %g",
                      from + bad / m, bad % m, y[from * m + bad]);
    return SFDOPT_ENONFINITE;
  }
  return SFDOPT_OK;
}

/* 1 when the n points reach the target. */
static int target_reached(const sfdopt_infill *h, size_t n, size_t m, const double *y,
                          int *st) {
  const size_t j = h->output;
  *st = SFDOPT_OK;
  if (h->criterion != SFDOPT_INFILL_EHVI) {
    for (size_t i = 0; i < n; ++i)
      if (y[i * m + j] <= h->target) return 1;
    return 0;
  }
  if (h->target_hv == DBL_MAX) return 0;
  double *F = malloc(2 * n * sizeof(double)), hv = 0.0;
  if (!F) {
    *st = SFDOPT_ENOMEM;
    return 0;
  }
  for (size_t i = 0; i < n; ++i) {
    F[2 * i] = y[i * m + j];
    F[2 * i + 1] = y[i * m + j + 1];
  }
  *st = sfdopt_pareto_hypervolume(F, n, 2, h->ref, &hv);
  free(F);
  return *st == SFDOPT_OK && hv >= h->target_hv;
}

static int fit(sfdopt_infill *h, sfdopt_gp *gp, size_t n, const double *x, const double *y) {
  int st = sfdopt_gp_fit(gp, n, x, y);
  if (st != SFDOPT_OK)
    sfdopt_errmsg_set(h->errmsg, "sfdopt_infill_run: fit to %zu points: %s", n,
                      sfdopt_gp_errmsg(gp));
  return st;
}

static int initial_design(sfdopt_infill *h, size_t n0, double *x) {
  sfdopt_lhs *l = NULL;
  int st = sfdopt_lhs_create(&l, n0, h->d);
  if (st == SFDOPT_OK) st = sfdopt_lhs_set_seed(l, h->seed);
  for (size_t k = 0; k < h->d && st == SFDOPT_OK; ++k)
    st = sfdopt_lhs_set_bounds(l, k, h->lo[k], h->hi[k], 0);
  if (st == SFDOPT_OK) st = sfdopt_lhs_generate(l, x);
  if (st == SFDOPT_OK) st = sfdopt_lhs_scale(l, n0, x, x);
  if (st != SFDOPT_OK)
    sfdopt_errmsg_set(h->errmsg, "sfdopt_infill_run: initial design of %zu points: %s", n0,
                      l ? sfdopt_lhs_errmsg(l) : "out of memory");
  sfdopt_lhs_destroy(l);
  return st;
}

int sfdopt_infill_run(sfdopt_infill *h, sfdopt_gp *gp, size_t budget, double *x, double *y,
                      size_t *count) {
  if (!h) return SFDOPT_EINVAL;
  if (!gp || !x || !y || !count) {
    sfdopt_errmsg_set(h->errmsg, "sfdopt_infill_run: gp, x, y or count is NULL");
    return SFDOPT_EINVAL;
  }
  if (!h->fn) {
    sfdopt_errmsg_set(h->errmsg, "sfdopt_infill_run: no objective (sfdopt_infill_set_objective)");
    return SFDOPT_EINVAL;
  }
  const size_t d = h->d, m = gp->m;
  if (gp->d != d || m < h->output + sfdopt_infill_objective_count(h)) {
    sfdopt_errmsg_set(h->errmsg, "sfdopt_infill_run: the GP has %zu inputs and %zu outputs; the "
                      "handle has %zu inputs and its criterion needs output %zu%s",
                      gp->d, m, d, h->output,
                      h->criterion == SFDOPT_INFILL_EHVI ? " and the next" : "");
    return SFDOPT_EINVAL;
  }
  if (budget == 0 || !sfdopt_bytes(budget, d, sizeof(double)) ||
      !sfdopt_bytes(budget, m, sizeof(double))) {
    sfdopt_errmsg_set(h->errmsg, "sfdopt_infill_run: budget = %zu evaluations is %s", budget,
                      budget ? "too many" : "not >= 1");
    return SFDOPT_EINVAL;
  }
  if (h->criterion == SFDOPT_INFILL_EHVI && h->target_hv < DBL_MAX && !h->has_ref) {
    sfdopt_errmsg_set(h->errmsg, "sfdopt_infill_run: SFDOPT_INFILL_TARGET_HYPERVOLUME needs a "
                      "reference point (sfdopt_infill_set_reference)");
    return SFDOPT_EINVAL;
  }
  *count = 0;
  size_t n0 = h->initial ? h->initial : 10 * d;
  if (n0 > budget) n0 = budget;
  int st = initial_design(h, n0, x);
  if (st == SFDOPT_OK && (st = evaluate(h, m, 0, n0, x, y)) == SFDOPT_OK) *count = n0;
  int done = 0;
  if (st == SFDOPT_OK) done = target_reached(h, *count, m, y, &st);
  while (st == SFDOPT_OK && !done && *count < budget) {
    const size_t n = *count, q = budget - n < h->batch_size ? budget - n : h->batch_size;
    if ((st = fit(h, gp, n, x, y)) != SFDOPT_OK) break;
    if ((st = sfdopt_infill_select_stream(h, gp, n, x, y, q, x + n * d, (uint64_t)n)) !=
        SFDOPT_OK)
      break;
    if ((st = evaluate(h, m, n, q, x, y)) != SFDOPT_OK) break;
    *count = n + q;
    done = target_reached(h, *count, m, y, &st);
  }
  if (*count > 0 && sfdopt_gp_point_count(gp) != *count) {
    int fst = fit(h, gp, *count, x, y);
    if (st == SFDOPT_OK) st = fst;
  }
  return st;
}
