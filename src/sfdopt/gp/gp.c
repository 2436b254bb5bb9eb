/* The Gaussian-process surrogate's handle: creation, copies, options, the
 * scaling box, the starting length scales, the seed and the fitted model's
 * getters. The fit is in gp_fit.c, the likelihood in gp_likelihood.c and its
 * search in gp_search.c, predictions in gp_predict.c, LOO errors in gp_loo.c. */
#include <float.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>

#include "gp_internal.h"
#include "common/input_map.h"

static const sfdopt_param_spec gp_params[] = {
    {SFDOPT_GP_KERNEL, "SFDOPT_GP_KERNEL", "kernel, 1..3 (sfdopt_gp_kernel)", 1, 3, 1},
    {SFDOPT_GP_TREND, "SFDOPT_GP_TREND", "trend, 0..2 (sfdopt_gp_trend)", 0, 2, 1},
    {SFDOPT_GP_NORMALIZE_Y, "SFDOPT_GP_NORMALIZE_Y", "standardise the targets, 0/1", 0, 1, 1},
    {SFDOPT_GP_UNIT_SCALING, "SFDOPT_GP_UNIT_SCALING", "map inputs to the unit cube, 0/1", 0,
     1, 1},
    {SFDOPT_GP_OPTIMIZE, "SFDOPT_GP_OPTIMIZE", "maximum-likelihood hyperparameters, 0/1", 0, 1,
     1},
    {SFDOPT_GP_SIGNAL_VARIANCE, "SFDOPT_GP_SIGNAL_VARIANCE", "signal variance", DBL_MIN,
     DBL_MAX, 0},
    {SFDOPT_GP_NUGGET, "SFDOPT_GP_NUGGET", "nugget (noise variance)", 0, DBL_MAX, 0},
    {SFDOPT_GP_FIT_NUGGET, "SFDOPT_GP_FIT_NUGGET", "fit the nugget, 0/1", 0, 1, 1},
    {SFDOPT_GP_LENGTH_SCALE_MIN, "SFDOPT_GP_LENGTH_SCALE_MIN", "lower bound of length scales",
     DBL_MIN, DBL_MAX, 0},
    {SFDOPT_GP_LENGTH_SCALE_MAX, "SFDOPT_GP_LENGTH_SCALE_MAX", "upper bound of length scales",
     DBL_MIN, DBL_MAX, 0},
    {SFDOPT_GP_SIGNAL_VARIANCE_MIN, "SFDOPT_GP_SIGNAL_VARIANCE_MIN",
     "lower bound of the signal variance", DBL_MIN, DBL_MAX, 0},
    {SFDOPT_GP_SIGNAL_VARIANCE_MAX, "SFDOPT_GP_SIGNAL_VARIANCE_MAX",
     "upper bound of the signal variance", DBL_MIN, DBL_MAX, 0},
    {SFDOPT_GP_NUGGET_MIN, "SFDOPT_GP_NUGGET_MIN", "lower bound of the nugget", DBL_MIN,
     DBL_MAX, 0},
    {SFDOPT_GP_NUGGET_MAX, "SFDOPT_GP_NUGGET_MAX", "upper bound of the nugget", DBL_MIN,
     DBL_MAX, 0},
    {SFDOPT_GP_STARTS, "SFDOPT_GP_STARTS", "starts of the likelihood search", 1, 10000, 1},
    {SFDOPT_GP_MAX_ITERATIONS, "SFDOPT_GP_MAX_ITERATIONS", "iterations per start", 1, 100000,
     1},
    {SFDOPT_GP_TOLERANCE, "SFDOPT_GP_TOLERANCE", "relative stop on the likelihood", 1e-15,
     1e-1, 0},
    {SFDOPT_GP_JITTER, "SFDOPT_GP_JITTER", "jitter added to the diagonal", 0, 1,
     0},
};
#define GP_NPARAMS (sizeof gp_params / sizeof gp_params[0])

#define GP_MAX_COUNT ((size_t)INT_MAX / 2) /* of n_dims and of n_outputs */

size_t sfdopt_gp_trend_terms(int trend, size_t d) {
  return trend == SFDOPT_GP_TREND_ZERO ? 0 : trend == SFDOPT_GP_TREND_CONSTANT ? 1 : 1 + d;
}

void sfdopt_gp_model_init(gp_model *mo) { memset(mo, 0, sizeof *mo); }

static void output_free(gp_output *o) {
  free(o->ell);
  free(o->L);
  free(o->alpha);
  free(o->beta);
  free(o->H);
  free(o->A);
  free(o->kinv_diag);
}

void sfdopt_gp_model_free(gp_model *mo, size_t m) {
  free(mo->xlo);
  free(mo->xw);
  free(mo->pmid);
  free(mo->pscale);
  free(mo->centres);
  if (mo->out)
    for (size_t j = 0; j < m; ++j) output_free(&mo->out[j]);
  free(mo->out);
  sfdopt_gp_model_init(mo);
}

int sfdopt_gp_model_copy(gp_model *dst, const gp_model *src, size_t d, size_t m) {
  sfdopt_gp_model_init(dst);
  if (src->n == 0) return SFDOPT_OK;
  const size_t n = src->n, q = src->q, D = d * sizeof(double);
  *dst = *src;
  dst->xlo = sfdopt_memdup(src->xlo, D);
  dst->xw = sfdopt_memdup(src->xw, D);
  dst->pmid = sfdopt_memdup(src->pmid, D);
  dst->pscale = sfdopt_memdup(src->pscale, D);
  dst->centres = sfdopt_memdup(src->centres, n * D);
  dst->out = calloc(m, sizeof *dst->out);
  int ok = dst->xlo && dst->xw && dst->pmid && dst->pscale && dst->centres && dst->out;
  for (size_t j = 0; ok && j < m; ++j) {
    const gp_output *s = &src->out[j];
    gp_output *o = &dst->out[j];
    *o = *s;
    o->ell = sfdopt_memdup(s->ell, D);
    o->L = sfdopt_memdup(s->L, n * n * sizeof(double));
    o->alpha = sfdopt_memdup(s->alpha, n * sizeof(double));
    o->kinv_diag = sfdopt_memdup(s->kinv_diag, n * sizeof(double));
    o->beta = q ? sfdopt_memdup(s->beta, q * sizeof(double)) : NULL;
    o->H = q ? sfdopt_memdup(s->H, n * q * sizeof(double)) : NULL;
    o->A = q ? sfdopt_memdup(s->A, q * q * sizeof(double)) : NULL;
    ok = o->ell && o->L && o->alpha && o->kinv_diag && (q == 0 || (o->beta && o->H && o->A));
  }
  if (!ok) {
    if (!dst->out) dst->n = 0;
    sfdopt_gp_model_free(dst, dst->out ? m : 0);
    return SFDOPT_ENOMEM;
  }
  return SFDOPT_OK;
}

int sfdopt_gp_create(sfdopt_gp **out, size_t n_dims, size_t n_outputs) {
  if (!out) return SFDOPT_EINVAL;
  *out = NULL;
  if (n_dims == 0 || n_outputs == 0 || n_dims > GP_MAX_COUNT || n_outputs > GP_MAX_COUNT ||
      sfdopt_bytes(n_dims, n_outputs, sizeof(double)) == 0)
    return SFDOPT_EINVAL;
  sfdopt_gp *h = calloc(1, sizeof *h);
  if (!h) return SFDOPT_ENOMEM;
  h->ell0 = malloc(n_dims * sizeof(double));
  if (!h->ell0) {
    free(h);
    return SFDOPT_ENOMEM;
  }
  for (size_t k = 0; k < n_dims; ++k) h->ell0[k] = 1.0;
  h->d = n_dims;
  h->m = n_outputs;
  h->kernel = SFDOPT_GP_MATERN52;
  h->trend = SFDOPT_GP_TREND_CONSTANT;
  h->normalize_y = 1;
  h->unit_scaling = 1;
  h->optimize = 1;
  h->sf2 = 1.0;
  h->sn2 = 1e-6;
  h->fit_nugget = 1;
  h->ell_min = 1e-2;
  h->ell_max = 1e2;
  h->sf2_min = 1e-4;
  h->sf2_max = 1e4;
  h->sn2_min = 1e-10;
  h->sn2_max = 1.0;
  h->starts = 10;
  h->max_iter = 200;
  h->tol = 1e-9;
  h->jitter = 1e-10;
  sfdopt_gp_model_init(&h->model);
  *out = h;
  return SFDOPT_OK;
}

void sfdopt_gp_destroy(sfdopt_gp *h) {
  if (!h) return;
  free(h->ell0);
  free(h->lo);
  free(h->hi);
  sfdopt_gp_model_free(&h->model, h->m);
  free(h);
}

int sfdopt_gp_clone(const sfdopt_gp *h, sfdopt_gp **out) {
  if (!out) return SFDOPT_EINVAL;
  *out = NULL;
  if (!h) return SFDOPT_EINVAL;
  sfdopt_gp *c = sfdopt_memdup(h, sizeof *h);
  if (!c) return SFDOPT_ENOMEM;
  c->lo = c->hi = NULL;
  c->ell0 = sfdopt_memdup(h->ell0, h->d * sizeof(double));
  sfdopt_gp_model_init(&c->model);
  if (h->lo) {
    c->lo = sfdopt_memdup(h->lo, h->d * sizeof(double));
    c->hi = sfdopt_memdup(h->hi, h->d * sizeof(double));
  }
  if (!c->ell0 || (h->lo && (!c->lo || !c->hi)) ||
      sfdopt_gp_model_copy(&c->model, &h->model, h->d, h->m) != SFDOPT_OK) {
    sfdopt_gp_destroy(c);
    return SFDOPT_ENOMEM;
  }
  *out = c;
  return SFDOPT_OK;
}

int sfdopt_gp_param_bounds(sfdopt_gp_param p, double *lo, double *hi) {
  return sfdopt_param_bounds(gp_params, GP_NPARAMS, (int)p, lo, hi);
}

/* The three search ranges (_MIN, _MAX pairs): the other end of p's, or NULL. */
static const double *range_partner(const sfdopt_gp *h, sfdopt_gp_param p, int *is_min) {
  *is_min = p == SFDOPT_GP_LENGTH_SCALE_MIN || p == SFDOPT_GP_SIGNAL_VARIANCE_MIN ||
            p == SFDOPT_GP_NUGGET_MIN;
  switch (p) {
    case SFDOPT_GP_LENGTH_SCALE_MIN: return &h->ell_max;
    case SFDOPT_GP_LENGTH_SCALE_MAX: return &h->ell_min;
    case SFDOPT_GP_SIGNAL_VARIANCE_MIN: return &h->sf2_max;
    case SFDOPT_GP_SIGNAL_VARIANCE_MAX: return &h->sf2_min;
    case SFDOPT_GP_NUGGET_MIN: return &h->sn2_max;
    case SFDOPT_GP_NUGGET_MAX: return &h->sn2_min;
    default: return NULL;
  }
}

int sfdopt_gp_set(sfdopt_gp *h, sfdopt_gp_param p, double value) {
  if (!h) return SFDOPT_EINVAL;
  int st = sfdopt_param_check(gp_params, GP_NPARAMS, (int)p, value, "sfdopt_gp_set", h->errmsg);
  if (st != SFDOPT_OK) return st;
  int is_min;
  const double *other = range_partner(h, p, &is_min);
  if (other && (is_min ? value >= *other : value <= *other)) {
    const sfdopt_param_spec *s = sfdopt_param_find(gp_params, GP_NPARAMS, (int)p);
    sfdopt_errmsg_set(h->errmsg, "sfdopt_gp_set: %s (%s) = %g must be %s the other end, %g",
                      s->name, s->what, value, is_min ? "below" : "above", *other);
    return SFDOPT_EINVAL;
  }
  switch (p) {
    case SFDOPT_GP_KERNEL: h->kernel = (int)value; break;
    case SFDOPT_GP_TREND: h->trend = (int)value; break;
    case SFDOPT_GP_NORMALIZE_Y: h->normalize_y = (int)value; break;
    case SFDOPT_GP_UNIT_SCALING: h->unit_scaling = (int)value; break;
    case SFDOPT_GP_OPTIMIZE: h->optimize = (int)value; break;
    case SFDOPT_GP_SIGNAL_VARIANCE: h->sf2 = value; break;
    case SFDOPT_GP_NUGGET: h->sn2 = value; break;
    case SFDOPT_GP_FIT_NUGGET: h->fit_nugget = (int)value; break;
    case SFDOPT_GP_LENGTH_SCALE_MIN: h->ell_min = value; break;
    case SFDOPT_GP_LENGTH_SCALE_MAX: h->ell_max = value; break;
    case SFDOPT_GP_SIGNAL_VARIANCE_MIN: h->sf2_min = value; break;
    case SFDOPT_GP_SIGNAL_VARIANCE_MAX: h->sf2_max = value; break;
    case SFDOPT_GP_NUGGET_MIN: h->sn2_min = value; break;
    case SFDOPT_GP_NUGGET_MAX: h->sn2_max = value; break;
    case SFDOPT_GP_STARTS: h->starts = (int)value; break;
    case SFDOPT_GP_MAX_ITERATIONS: h->max_iter = (int)value; break;
    case SFDOPT_GP_TOLERANCE: h->tol = value; break;
    case SFDOPT_GP_JITTER: h->jitter = value; break;
  }
  return SFDOPT_OK;
}

int sfdopt_gp_get(const sfdopt_gp *h, sfdopt_gp_param p, double *value) {
  if (!h || !value) return SFDOPT_EINVAL;
  switch (p) {
    case SFDOPT_GP_KERNEL: *value = h->kernel; return SFDOPT_OK;
    case SFDOPT_GP_TREND: *value = h->trend; return SFDOPT_OK;
    case SFDOPT_GP_NORMALIZE_Y: *value = h->normalize_y; return SFDOPT_OK;
    case SFDOPT_GP_UNIT_SCALING: *value = h->unit_scaling; return SFDOPT_OK;
    case SFDOPT_GP_OPTIMIZE: *value = h->optimize; return SFDOPT_OK;
    case SFDOPT_GP_SIGNAL_VARIANCE: *value = h->sf2; return SFDOPT_OK;
    case SFDOPT_GP_NUGGET: *value = h->sn2; return SFDOPT_OK;
    case SFDOPT_GP_FIT_NUGGET: *value = h->fit_nugget; return SFDOPT_OK;
    case SFDOPT_GP_LENGTH_SCALE_MIN: *value = h->ell_min; return SFDOPT_OK;
    case SFDOPT_GP_LENGTH_SCALE_MAX: *value = h->ell_max; return SFDOPT_OK;
    case SFDOPT_GP_SIGNAL_VARIANCE_MIN: *value = h->sf2_min; return SFDOPT_OK;
    case SFDOPT_GP_SIGNAL_VARIANCE_MAX: *value = h->sf2_max; return SFDOPT_OK;
    case SFDOPT_GP_NUGGET_MIN: *value = h->sn2_min; return SFDOPT_OK;
    case SFDOPT_GP_NUGGET_MAX: *value = h->sn2_max; return SFDOPT_OK;
    case SFDOPT_GP_STARTS: *value = h->starts; return SFDOPT_OK;
    case SFDOPT_GP_MAX_ITERATIONS: *value = h->max_iter; return SFDOPT_OK;
    case SFDOPT_GP_TOLERANCE: *value = h->tol; return SFDOPT_OK;
    case SFDOPT_GP_JITTER: *value = h->jitter; return SFDOPT_OK;
  }
  return SFDOPT_EINVAL;
}

const char *sfdopt_gp_errmsg(const sfdopt_gp *h) { return h ? h->errmsg : ""; }

int sfdopt_gp_set_bounds(sfdopt_gp *h, const double *lo, const double *hi) {
  if (!h) return SFDOPT_EINVAL;
  return sfdopt_input_box_set("sfdopt_gp_set_bounds", h->errmsg, h->d, lo, hi, &h->lo, &h->hi);
}

int sfdopt_gp_set_length_scales(sfdopt_gp *h, const double *length_scales) {
  if (!h) return SFDOPT_EINVAL;
  for (size_t k = 0; length_scales && k < h->d; ++k) {
    if (!(isfinite(length_scales[k]) && length_scales[k] > 0.0)) {
      sfdopt_errmsg_set(h->errmsg,
                        "sfdopt_gp_set_length_scales: length scale %zu = %g, must be > 0 and "
                        "finite",
                        k, length_scales[k]);
      return SFDOPT_EINVAL;
    }
  }
  for (size_t k = 0; k < h->d; ++k) h->ell0[k] = length_scales ? length_scales[k] : 1.0;
  return SFDOPT_OK;
}

int sfdopt_gp_set_seed(sfdopt_gp *h, uint64_t seed) {
  if (!h) return SFDOPT_EINVAL;
  h->seed = seed;
  return SFDOPT_OK;
}

int sfdopt_gp_get_seed(const sfdopt_gp *h, uint64_t *seed) {
  if (!h || !seed) return SFDOPT_EINVAL;
  *seed = h->seed;
  return SFDOPT_OK;
}

size_t sfdopt_gp_point_count(const sfdopt_gp *h) { return h ? h->model.n : 0; }

int sfdopt_gp_get_hyperparameters(const sfdopt_gp *h, size_t output, double *length_scales,
                                  double *signal_variance, double *nugget) {
  if (!h || h->model.n == 0 || output >= h->m) return SFDOPT_EINVAL;
  const gp_output *o = &h->model.out[output];
  if (length_scales) memcpy(length_scales, o->ell, h->d * sizeof(double));
  if (signal_variance) *signal_variance = o->sf2;
  if (nugget) *nugget = o->sn2;
  return SFDOPT_OK;
}

int sfdopt_gp_get_log_likelihood(const sfdopt_gp *h, size_t output, double *ll) {
  if (!h || !ll || h->model.n == 0 || output >= h->m) return SFDOPT_EINVAL;
  *ll = h->model.out[output].ll;
  return SFDOPT_OK;
}
