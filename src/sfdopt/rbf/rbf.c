/* The RBF surrogate's handle: creation, copies, options and the scaling box.
 * The fit is in rbf_fit.c, evaluation in rbf_predict.c, leave-one-out errors
 * in rbf_loo.c and the shape-parameter search in rbf_shape.c. */
#include <float.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>

#include "rbf_internal.h"
#include "common/input_map.h"

static const sfdopt_param_spec rbf_params[] = {
    {SFDOPT_RBF_KERNEL, "SFDOPT_RBF_KERNEL", "kernel, 1..6 (sfdopt_rbf_kernel)", 1, 6, 1},
    {SFDOPT_RBF_EPSILON, "SFDOPT_RBF_EPSILON", "shape parameter", DBL_MIN, DBL_MAX, 0},
    {SFDOPT_RBF_DEGREE, "SFDOPT_RBF_DEGREE", "polynomial tail degree, -1 none", -1, 1, 1},
    {SFDOPT_RBF_SMOOTHING, "SFDOPT_RBF_SMOOTHING", "smoothing added to the diagonal", 0,
     DBL_MAX, 0},
    {SFDOPT_RBF_UNIT_SCALING, "SFDOPT_RBF_UNIT_SCALING", "map inputs to the unit cube, 0/1",
     0, 1, 1},
    {SFDOPT_RBF_EPSILON_MIN, "SFDOPT_RBF_EPSILON_MIN", "lower end of the epsilon search",
     DBL_MIN, DBL_MAX, 0},
    {SFDOPT_RBF_EPSILON_MAX, "SFDOPT_RBF_EPSILON_MAX", "upper end of the epsilon search",
     DBL_MIN, DBL_MAX, 0},
    {SFDOPT_RBF_EPSILON_GRID, "SFDOPT_RBF_EPSILON_GRID", "epsilon search grid points", 3,
     1000, 1},
    {SFDOPT_RBF_EPSILON_TOL, "SFDOPT_RBF_EPSILON_TOL", "Brent tolerance on ln(epsilon)",
     1e-10, 1, 0},
};
#define RBF_NPARAMS (sizeof rbf_params / sizeof rbf_params[0])

#define RBF_MAX_COUNT ((size_t)INT_MAX / 2) /* of n_dims and of n_outputs */

int sfdopt_rbf_kernel_shape_free(int kernel) {
  return kernel == SFDOPT_RBF_THIN_PLATE_SPLINE || kernel == SFDOPT_RBF_CUBIC ||
         kernel == SFDOPT_RBF_LINEAR;
}

size_t sfdopt_rbf_poly_terms(int degree, size_t d) {
  return degree < 0 ? 0 : degree == 0 ? 1 : 1 + d;
}

void sfdopt_rbf_model_init(rbf_model *mo) { memset(mo, 0, sizeof *mo); }

void sfdopt_rbf_model_free(rbf_model *mo) {
  free(mo->xlo);
  free(mo->xw);
  free(mo->pmid);
  free(mo->pscale);
  free(mo->centres);
  free(mo->coef);
  free(mo->factor);
  free(mo->dsub);
  free(mo->ipiv);
  sfdopt_rbf_model_init(mo);
}

int sfdopt_rbf_model_copy(rbf_model *dst, const rbf_model *src, size_t d, size_t m) {
  sfdopt_rbf_model_init(dst);
  if (src->n == 0) return SFDOPT_OK;
  size_t nn = src->n + src->q;
  *dst = *src;
  dst->xlo = sfdopt_memdup(src->xlo, d * sizeof(double));
  dst->xw = sfdopt_memdup(src->xw, d * sizeof(double));
  dst->pmid = sfdopt_memdup(src->pmid, d * sizeof(double));
  dst->pscale = sfdopt_memdup(src->pscale, d * sizeof(double));
  dst->centres = sfdopt_memdup(src->centres, src->n * d * sizeof(double));
  dst->coef = sfdopt_memdup(src->coef, nn * m * sizeof(double));
  dst->factor = sfdopt_rbf_big_alloc(nn * nn * sizeof(double));
  dst->factor_len = nn * nn;
  dst->dsub = sfdopt_memdup(src->dsub, nn * sizeof(double));
  dst->ipiv = sfdopt_memdup(src->ipiv, nn * sizeof(lapack_int));
  if (!dst->xlo || !dst->xw || !dst->pmid || !dst->pscale || !dst->centres || !dst->coef ||
      !dst->factor || !dst->dsub || !dst->ipiv) {
    sfdopt_rbf_model_free(dst);
    return SFDOPT_ENOMEM;
  }
  memcpy(dst->factor, src->factor, nn * nn * sizeof(double));
  return SFDOPT_OK;
}

int sfdopt_rbf_create(sfdopt_rbf **out, size_t n_dims, size_t n_outputs) {
  if (!out) return SFDOPT_EINVAL;
  *out = NULL;
  /* LAPACK counts rows (n + 1 + n_dims) and right-hand sides (n_outputs) in
   * int, and a gradient holds n_dims x n_outputs doubles. */
  if (n_dims == 0 || n_outputs == 0 || n_dims > RBF_MAX_COUNT || n_outputs > RBF_MAX_COUNT ||
      sfdopt_bytes(n_dims, n_outputs, sizeof(double)) == 0)
    return SFDOPT_EINVAL;
  sfdopt_rbf *h = calloc(1, sizeof *h);
  if (!h) return SFDOPT_ENOMEM;
  h->d = n_dims;
  h->m = n_outputs;
  h->kernel = SFDOPT_RBF_THIN_PLATE_SPLINE; /* scipy's default, with degree 1 */
  h->degree = 1;
  h->unit_scaling = 1;
  h->eps = 1.0;
  h->smoothing = 0.0;
  h->eps_min = 1e-2;
  h->eps_max = 1e2;
  h->eps_grid = 13;
  h->eps_tol = 1e-3;
  sfdopt_rbf_model_init(&h->model);
  sfdopt_rbf_work_init(&h->work);
  *out = h;
  return SFDOPT_OK;
}

void sfdopt_rbf_destroy(sfdopt_rbf *h) {
  if (!h) return;
  free(h->lo);
  free(h->hi);
  sfdopt_rbf_model_free(&h->model);
  sfdopt_rbf_work_free(&h->work);
  free(h);
}

int sfdopt_rbf_clone(const sfdopt_rbf *h, sfdopt_rbf **out) {
  if (!out) return SFDOPT_EINVAL;
  *out = NULL;
  if (!h) return SFDOPT_EINVAL;
  sfdopt_rbf *c = sfdopt_memdup(h, sizeof *h);
  if (!c) return SFDOPT_ENOMEM;
  c->lo = c->hi = NULL;
  sfdopt_rbf_model_init(&c->model);
  sfdopt_rbf_work_init(&c->work); /* scratch: the clone grows its own */
  if (h->lo) {
    c->lo = sfdopt_memdup(h->lo, h->d * sizeof(double));
    c->hi = sfdopt_memdup(h->hi, h->d * sizeof(double));
  }
  if ((h->lo && (!c->lo || !c->hi)) ||
      sfdopt_rbf_model_copy(&c->model, &h->model, h->d, h->m) != SFDOPT_OK) {
    sfdopt_rbf_destroy(c);
    return SFDOPT_ENOMEM;
  }
  *out = c;
  return SFDOPT_OK;
}

int sfdopt_rbf_param_bounds(sfdopt_rbf_param p, double *lo, double *hi) {
  return sfdopt_param_bounds(rbf_params, RBF_NPARAMS, (int)p, lo, hi);
}

int sfdopt_rbf_set(sfdopt_rbf *h, sfdopt_rbf_param p, double value) {
  if (!h) return SFDOPT_EINVAL;
  int st = sfdopt_param_check(rbf_params, RBF_NPARAMS, (int)p, value, "sfdopt_rbf_set",
                              h->errmsg);
  if (st != SFDOPT_OK) return st;
  /* The search range must stay a range. */
  if ((p == SFDOPT_RBF_EPSILON_MIN && value >= h->eps_max) ||
      (p == SFDOPT_RBF_EPSILON_MAX && value <= h->eps_min)) {
    sfdopt_errmsg_set(h->errmsg,
                      "sfdopt_rbf_set: %s = %g would cross the epsilon search range [%g, %g]",
                      p == SFDOPT_RBF_EPSILON_MIN ? "SFDOPT_RBF_EPSILON_MIN"
                                                  : "SFDOPT_RBF_EPSILON_MAX",
                      value, h->eps_min, h->eps_max);
    return SFDOPT_EINVAL;
  }
  switch (p) {
    case SFDOPT_RBF_KERNEL: h->kernel = (int)value; break;
    case SFDOPT_RBF_EPSILON: h->eps = value; break;
    case SFDOPT_RBF_DEGREE: h->degree = (int)value; break;
    case SFDOPT_RBF_SMOOTHING: h->smoothing = value; break;
    case SFDOPT_RBF_UNIT_SCALING: h->unit_scaling = (int)value; break;
    case SFDOPT_RBF_EPSILON_MIN: h->eps_min = value; break;
    case SFDOPT_RBF_EPSILON_MAX: h->eps_max = value; break;
    case SFDOPT_RBF_EPSILON_GRID: h->eps_grid = (int)value; break;
    case SFDOPT_RBF_EPSILON_TOL: h->eps_tol = value; break;
  }
  return SFDOPT_OK;
}

int sfdopt_rbf_get(const sfdopt_rbf *h, sfdopt_rbf_param p, double *value) {
  if (!h || !value) return SFDOPT_EINVAL;
  switch (p) {
    case SFDOPT_RBF_KERNEL: *value = h->kernel; return SFDOPT_OK;
    case SFDOPT_RBF_EPSILON: *value = h->eps; return SFDOPT_OK;
    case SFDOPT_RBF_DEGREE: *value = h->degree; return SFDOPT_OK;
    case SFDOPT_RBF_SMOOTHING: *value = h->smoothing; return SFDOPT_OK;
    case SFDOPT_RBF_UNIT_SCALING: *value = h->unit_scaling; return SFDOPT_OK;
    case SFDOPT_RBF_EPSILON_MIN: *value = h->eps_min; return SFDOPT_OK;
    case SFDOPT_RBF_EPSILON_MAX: *value = h->eps_max; return SFDOPT_OK;
    case SFDOPT_RBF_EPSILON_GRID: *value = h->eps_grid; return SFDOPT_OK;
    case SFDOPT_RBF_EPSILON_TOL: *value = h->eps_tol; return SFDOPT_OK;
  }
  return SFDOPT_EINVAL;
}

const char *sfdopt_rbf_errmsg(const sfdopt_rbf *h) { return h ? h->errmsg : ""; }

int sfdopt_rbf_set_bounds(sfdopt_rbf *h, const double *lo, const double *hi) {
  if (!h) return SFDOPT_EINVAL;
  return sfdopt_input_box_set("sfdopt_rbf_set_bounds", h->errmsg, h->d, lo, hi, &h->lo, &h->hi);
}

size_t sfdopt_rbf_point_count(const sfdopt_rbf *h) { return h ? h->model.n : 0; }
