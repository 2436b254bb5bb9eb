/* The infill handle: creation, copies, options, the box, the reference
 * point, the seed and the objective. The criteria are in infill_criteria.c,
 * the selection in infill_select.c, the loop in infill_run.c. */
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "infill_internal.h"

static const sfdopt_param_spec infill_params[] = {
    {SFDOPT_INFILL_CRITERION, "SFDOPT_INFILL_CRITERION", "criterion, 1..4 (sfdopt_infill_criterion)",
     1, 4, 1},
    {SFDOPT_INFILL_KAPPA, "SFDOPT_INFILL_KAPPA", "kappa of the lower confidence bound", 0, 1e3, 0},
    {SFDOPT_INFILL_BATCH, "SFDOPT_INFILL_BATCH", "batch strategy, 0..3 (sfdopt_infill_batch)", 0,
     3, 1},
    {SFDOPT_INFILL_OUTPUT, "SFDOPT_INFILL_OUTPUT", "the objective's GP output", 0,
     (double)(INT_MAX / 2), 1},
    {SFDOPT_INFILL_CANDIDATES, "SFDOPT_INFILL_CANDIDATES", "candidates per point, 0: 100 n_dims",
     0, 1e7, 1},
    {SFDOPT_INFILL_STARTS, "SFDOPT_INFILL_STARTS", "candidates refined by compass search", 0,
     1000, 1},
    {SFDOPT_INFILL_TOLERANCE, "SFDOPT_INFILL_TOLERANCE",
     "last compass step / box width", 1e-12, 0.5, 0},
    {SFDOPT_INFILL_INITIAL_POINTS, "SFDOPT_INFILL_INITIAL_POINTS",
     "initial LHS points, 0: 10 n_dims", 0, 1e6, 1},
    {SFDOPT_INFILL_BATCH_SIZE, "SFDOPT_INFILL_BATCH_SIZE", "points per batch", 1, 1e6, 1},
    {SFDOPT_INFILL_TARGET, "SFDOPT_INFILL_TARGET", "objective value that stops the run",
     -DBL_MAX, DBL_MAX, 0},
    {SFDOPT_INFILL_TARGET_HYPERVOLUME, "SFDOPT_INFILL_TARGET_HYPERVOLUME",
     "hypervolume that stops the run", 0, DBL_MAX, 0},
};
#define INFILL_NPARAMS (sizeof infill_params / sizeof infill_params[0])

int sfdopt_infill_create(sfdopt_infill **out, size_t n_dims) {
  if (!out) return SFDOPT_EINVAL;
  *out = NULL;
  if (n_dims == 0 || n_dims > (size_t)INT_MAX / 2) return SFDOPT_EINVAL;
  sfdopt_infill *h = calloc(1, sizeof *h);
  double *b = malloc(2 * n_dims * sizeof(double));
  if (!h || !b) {
    free(h);
    free(b);
    return SFDOPT_ENOMEM;
  }
  h->d = n_dims;
  h->lo = b;
  h->hi = b + n_dims;
  for (size_t k = 0; k < n_dims; ++k) {
    h->lo[k] = 0.0;
    h->hi[k] = 1.0;
  }
  h->criterion = SFDOPT_INFILL_EI;
  h->batch = SFDOPT_INFILL_BELIEVER;
  h->kappa = 2.0;
  h->starts = 4;
  h->tol = 1e-4;
  h->batch_size = 1;
  h->target = -DBL_MAX;
  h->target_hv = DBL_MAX;
  *out = h;
  return SFDOPT_OK;
}

void sfdopt_infill_destroy(sfdopt_infill *h) {
  if (!h) return;
  free(h->lo); /* hi shares the block */
  free(h);
}

int sfdopt_infill_clone(const sfdopt_infill *h, sfdopt_infill **out) {
  if (!h || !out) return SFDOPT_EINVAL;
  *out = NULL;
  sfdopt_infill *c = malloc(sizeof *c);
  double *b = sfdopt_memdup(h->lo, 2 * h->d * sizeof(double));
  if (!c || !b) {
    free(c);
    free(b);
    return SFDOPT_ENOMEM;
  }
  *c = *h;
  c->lo = b;
  c->hi = b + h->d;
  *out = c;
  return SFDOPT_OK;
}

int sfdopt_infill_set(sfdopt_infill *h, sfdopt_infill_param p, double value) {
  if (!h) return SFDOPT_EINVAL;
  int st = sfdopt_param_check(infill_params, INFILL_NPARAMS, (int)p, value, "sfdopt_infill_set",
                              h->errmsg);
  if (st != SFDOPT_OK) return st;
  switch (p) {
    case SFDOPT_INFILL_CRITERION: h->criterion = (int)value; break;
    case SFDOPT_INFILL_KAPPA: h->kappa = value; break;
    case SFDOPT_INFILL_BATCH: h->batch = (int)value; break;
    case SFDOPT_INFILL_OUTPUT: h->output = (size_t)value; break;
    case SFDOPT_INFILL_CANDIDATES: h->candidates = (size_t)value; break;
    case SFDOPT_INFILL_STARTS: h->starts = (int)value; break;
    case SFDOPT_INFILL_TOLERANCE: h->tol = value; break;
    case SFDOPT_INFILL_INITIAL_POINTS: h->initial = (size_t)value; break;
    case SFDOPT_INFILL_BATCH_SIZE: h->batch_size = (size_t)value; break;
    case SFDOPT_INFILL_TARGET: h->target = value; break;
    case SFDOPT_INFILL_TARGET_HYPERVOLUME: h->target_hv = value; break;
  }
  return SFDOPT_OK;
}

int sfdopt_infill_get(const sfdopt_infill *h, sfdopt_infill_param p, double *value) {
  if (!h || !value) return SFDOPT_EINVAL;
  switch (p) {
    case SFDOPT_INFILL_CRITERION: *value = h->criterion; break;
    case SFDOPT_INFILL_KAPPA: *value = h->kappa; break;
    case SFDOPT_INFILL_BATCH: *value = h->batch; break;
    case SFDOPT_INFILL_OUTPUT: *value = (double)h->output; break;
    case SFDOPT_INFILL_CANDIDATES: *value = (double)h->candidates; break;
    case SFDOPT_INFILL_STARTS: *value = h->starts; break;
    case SFDOPT_INFILL_TOLERANCE: *value = h->tol; break;
    case SFDOPT_INFILL_INITIAL_POINTS: *value = (double)h->initial; break;
    case SFDOPT_INFILL_BATCH_SIZE: *value = (double)h->batch_size; break;
    case SFDOPT_INFILL_TARGET: *value = h->target; break;
    case SFDOPT_INFILL_TARGET_HYPERVOLUME: *value = h->target_hv; break;
    default: return SFDOPT_EINVAL;
  }
  return SFDOPT_OK;
}

int sfdopt_infill_param_bounds(sfdopt_infill_param p, double *lo, double *hi) {
  return sfdopt_param_bounds(infill_params, INFILL_NPARAMS, (int)p, lo, hi);
}

const char *sfdopt_infill_errmsg(const sfdopt_infill *h) { return h ? h->errmsg : ""; }

int sfdopt_infill_set_bounds(sfdopt_infill *h, const double *lo, const double *hi) {
  if (!h) return SFDOPT_EINVAL;
  if (!lo || !hi) {
    sfdopt_errmsg_set(h->errmsg, "sfdopt_infill_set_bounds: lo or hi is NULL");
    return SFDOPT_EINVAL;
  }
  for (size_t k = 0; k < h->d; ++k)
    if (!(isfinite(lo[k]) && isfinite(hi[k]) && lo[k] < hi[k]) || !isfinite(hi[k] - lo[k])) {
      sfdopt_errmsg_set(h->errmsg,
                        "sfdopt_infill_set_bounds: bounds of variable %zu, [%g, %g], are not a "
                        "finite interval with lo < hi",
                        k, lo[k], hi[k]);
      return SFDOPT_EINVAL;
    }
  memcpy(h->lo, lo, h->d * sizeof(double));
  memcpy(h->hi, hi, h->d * sizeof(double));
  return SFDOPT_OK;
}

int sfdopt_infill_set_reference(sfdopt_infill *h, const double *ref) {
  if (!h) return SFDOPT_EINVAL;
  if (!ref) {
    h->has_ref = 0;
    return SFDOPT_OK;
  }
  if (!isfinite(ref[0]) || !isfinite(ref[1])) {
    sfdopt_errmsg_set(h->errmsg, "sfdopt_infill_set_reference: reference point (%g, %g) is not "
                      "finite", ref[0], ref[1]);
    return SFDOPT_EINVAL;
  }
  h->ref[0] = ref[0];
  h->ref[1] = ref[1];
  h->has_ref = 1;
  return SFDOPT_OK;
}

int sfdopt_infill_set_seed(sfdopt_infill *h, uint64_t seed) {
  if (!h) return SFDOPT_EINVAL;
  h->seed = seed;
  return SFDOPT_OK;
}

int sfdopt_infill_get_seed(const sfdopt_infill *h, uint64_t *seed) {
  if (!h || !seed) return SFDOPT_EINVAL;
  *seed = h->seed;
  return SFDOPT_OK;
}

int sfdopt_infill_set_objective(sfdopt_infill *h, sfdopt_infill_fn fn, void *userdata) {
  if (!h) return SFDOPT_EINVAL;
  h->fn = fn;
  h->userdata = userdata;
  return SFDOPT_OK;
}
