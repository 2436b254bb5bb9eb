/* Latin hypercube designs: the handle, its options, the random start, the
 * scaling to the variables' bounds. The search is lhs_ese.c, the criteria
 * lhs_criteria.c. */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "lhs_internal.h"

typedef struct lhs_var {
  double lo, hi;
  int log_scale;
} lhs_var;

/* The results of the last generate. */
typedef struct lhs_results {
  int valid;
  double dmin, phi, dmin0, phi0, outer_done, tried;
} lhs_results;

struct sfdopt_lhs {
  size_t n, d;
  double opt[SFDOPT_LHS_TIME_LIMIT + 1]; /* indexed by sfdopt_lhs_param */
  uint64_t seed;
  lhs_var *var;
  sfdopt_lhs_progress_fn progress;
  void *userdata;
  volatile sig_atomic_t stop;
  lhs_results res;
  char errmsg[SFDOPT_ERRMSG_LEN];
};

static const sfdopt_param_spec lhs_params[] = {
    {SFDOPT_LHS_CRITERION, "SFDOPT_LHS_CRITERION", "0 none, 1 maximin, 2 phi_p", 0, 2, 1},
    {SFDOPT_LHS_P, "SFDOPT_LHS_P", "exponent p of phi_p", 1, 1000, 0},
    {SFDOPT_LHS_PLACEMENT, "SFDOPT_LHS_PLACEMENT", "0 centred, 1 random in the stratum", 0, 1,
     1},
    {SFDOPT_LHS_OUTER_ITERATIONS, "SFDOPT_LHS_OUTER_ITERATIONS", "ESE outer iterations", 1,
     1e9, 1},
    {SFDOPT_LHS_INNER_ITERATIONS, "SFDOPT_LHS_INNER_ITERATIONS",
     "ESE inner iterations M, 0 for Jin et al.'s rule", 0, 1e9, 1},
    {SFDOPT_LHS_CANDIDATES, "SFDOPT_LHS_CANDIDATES",
     "ESE exchanges J per inner iteration, 0 for Jin et al.'s rule", 0, 1e6, 1},
    {SFDOPT_LHS_THRESHOLD_INIT, "SFDOPT_LHS_THRESHOLD_INIT",
     "initial threshold relative to the start's phi_p", 0, 1, 0},
    {SFDOPT_LHS_ALPHA1, "SFDOPT_LHS_ALPHA1", "threshold factor while improving", 0.01, 0.99, 0},
    {SFDOPT_LHS_ALPHA2, "SFDOPT_LHS_ALPHA2", "threshold decrease while exploring", 0.01, 0.99,
     0},
    {SFDOPT_LHS_ALPHA3, "SFDOPT_LHS_ALPHA3", "threshold increase while exploring", 0.01, 0.99,
     0},
    {SFDOPT_LHS_TOLERANCE, "SFDOPT_LHS_TOLERANCE",
     "relative phi_p decrease counted as an improvement", 0, 1, 0},
    {SFDOPT_LHS_TIME_LIMIT, "SFDOPT_LHS_TIME_LIMIT",
     "CPU time limit of the calling thread (s), 0 for none", 0, 1e9, 0},
};
#define N_PARAMS (sizeof lhs_params / sizeof lhs_params[0])

static void set_defaults(sfdopt_lhs *h) {
  double *o = h->opt;
  o[SFDOPT_LHS_CRITERION] = SFDOPT_LHS_CRITERION_MAXIMIN;
  o[SFDOPT_LHS_P] = 50; /* Morris & Mitchell (1995); Jin et al. (2005) */
  o[SFDOPT_LHS_PLACEMENT] = SFDOPT_LHS_PLACEMENT_CENTRED;
  o[SFDOPT_LHS_OUTER_ITERATIONS] = 20;
  o[SFDOPT_LHS_INNER_ITERATIONS] = 0;
  o[SFDOPT_LHS_CANDIDATES] = 0;
  o[SFDOPT_LHS_THRESHOLD_INIT] = 0.005; /* Jin et al. (2005), sect. 4.2 */
  o[SFDOPT_LHS_ALPHA1] = 0.8;
  o[SFDOPT_LHS_ALPHA2] = 0.9;
  o[SFDOPT_LHS_ALPHA3] = 0.7;
  o[SFDOPT_LHS_TOLERANCE] = 1e-6;
  o[SFDOPT_LHS_TIME_LIMIT] = 0;
  h->seed = 1;
}

int sfdopt_lhs_create(sfdopt_lhs **out, size_t n_points, size_t n_dims) {
  if (!out) return SFDOPT_EINVAL;
  *out = NULL;
  /* A design is n_points x n_dims doubles. */
  if (n_points == 0 || n_dims == 0 || sfdopt_bytes(n_dims, 1, sizeof(lhs_var)) == 0 ||
      sfdopt_bytes(n_points, n_dims, sizeof(double)) == 0)
    return SFDOPT_EINVAL;
  sfdopt_lhs *h = calloc(1, sizeof *h);
  if (!h) return SFDOPT_ENOMEM;
  h->var = malloc(n_dims * sizeof *h->var);
  if (!h->var) {
    free(h);
    return SFDOPT_ENOMEM;
  }
  h->n = n_points;
  h->d = n_dims;
  for (size_t j = 0; j < n_dims; ++j) h->var[j] = (lhs_var){0.0, 1.0, 0};
  set_defaults(h);
  *out = h;
  return SFDOPT_OK;
}

void sfdopt_lhs_destroy(sfdopt_lhs *h) {
  if (!h) return;
  free(h->var);
  free(h);
}

int sfdopt_lhs_clone(const sfdopt_lhs *h, sfdopt_lhs **out) {
  if (!out) return SFDOPT_EINVAL;
  *out = NULL;
  if (!h) return SFDOPT_EINVAL;
  sfdopt_lhs *c = sfdopt_memdup(h, sizeof *h);
  if (!c) return SFDOPT_ENOMEM;
  c->var = sfdopt_memdup(h->var, h->d * sizeof *h->var);
  if (!c->var) {
    free(c);
    return SFDOPT_ENOMEM;
  }
  *out = c;
  return SFDOPT_OK;
}

size_t sfdopt_lhs_point_count(const sfdopt_lhs *h) { return h ? h->n : 0; }
size_t sfdopt_lhs_dim_count(const sfdopt_lhs *h) { return h ? h->d : 0; }

int sfdopt_lhs_set(sfdopt_lhs *h, sfdopt_lhs_param p, double value) {
  if (!h) return SFDOPT_EINVAL;
  int st = sfdopt_param_check(lhs_params, N_PARAMS, (int)p, value, "sfdopt_lhs_set", h->errmsg);
  if (st) return st;
  h->opt[p] = value;
  return SFDOPT_OK;
}

int sfdopt_lhs_get(const sfdopt_lhs *h, sfdopt_lhs_param p, double *value) {
  if (!h || !value || !sfdopt_param_find(lhs_params, N_PARAMS, (int)p)) return SFDOPT_EINVAL;
  *value = h->opt[p];
  return SFDOPT_OK;
}

int sfdopt_lhs_param_bounds(sfdopt_lhs_param p, double *lo, double *hi) {
  return sfdopt_param_bounds(lhs_params, N_PARAMS, (int)p, lo, hi);
}

const char *sfdopt_lhs_errmsg(const sfdopt_lhs *h) { return h ? h->errmsg : ""; }

int sfdopt_lhs_set_seed(sfdopt_lhs *h, uint64_t seed) {
  if (!h) return SFDOPT_EINVAL;
  h->seed = seed;
  return SFDOPT_OK;
}

int sfdopt_lhs_get_seed(const sfdopt_lhs *h, uint64_t *seed) {
  if (!h || !seed) return SFDOPT_EINVAL;
  *seed = h->seed;
  return SFDOPT_OK;
}

int sfdopt_lhs_set_bounds(sfdopt_lhs *h, size_t j, double lo, double hi, int log_scale) {
  static const char *fn = "sfdopt_lhs_set_bounds";
  if (!h) return SFDOPT_EINVAL;
  if (j >= h->d) {
    sfdopt_errmsg_set(h->errmsg, "%s: variable %zu does not exist (the design has %zu)", fn, j,
                      h->d);
    return SFDOPT_EINVAL;
  }
  if (!isfinite(lo) || !isfinite(hi)) {
    sfdopt_errmsg_set(h->errmsg, "%s: variable %zu: bounds [%g, %g] are not finite", fn, j, lo,
                      hi);
    return SFDOPT_EINVAL;
  }
  if (lo > hi) {
    sfdopt_errmsg_set(h->errmsg, "%s: variable %zu: bounds crossed, lo = %g > hi = %g", fn, j,
                      lo, hi);
    return SFDOPT_EINVAL;
  }
  if (log_scale && !(lo > 0)) {
    sfdopt_errmsg_set(h->errmsg, "%s: variable %zu: log scale needs lo > 0, lo = %g", fn, j, lo);
    return SFDOPT_EINVAL;
  }
  h->var[j] = (lhs_var){lo, hi, log_scale != 0};
  return SFDOPT_OK;
}

int sfdopt_lhs_get_bounds(const sfdopt_lhs *h, size_t j, double *lo, double *hi,
                          int *log_scale) {
  if (!h || j >= h->d) return SFDOPT_EINVAL;
  if (lo) *lo = h->var[j].lo;
  if (hi) *hi = h->var[j].hi;
  if (log_scale) *log_scale = h->var[j].log_scale;
  return SFDOPT_OK;
}

int sfdopt_lhs_set_progress_callback(sfdopt_lhs *h, sfdopt_lhs_progress_fn fn, void *userdata) {
  if (!h) return SFDOPT_EINVAL;
  h->progress = fn;
  h->userdata = fn ? userdata : NULL;
  return SFDOPT_OK;
}

int sfdopt_lhs_force_stop(sfdopt_lhs *h) {
  if (!h) return SFDOPT_EINVAL;
  h->stop = 1;
  return SFDOPT_OK;
}

/* A random Latin hypercube in stratum units (d columns of n): column c holds
 * a random permutation of the strata, at their midpoints or at a uniform
 * position inside (McKay, Beckman & Conover 1979). */
static int random_start(const sfdopt_lhs *h, sfdopt_rng *rng, double *cols) {
  size_t *perm = malloc(h->n * sizeof *perm);
  if (!perm) return SFDOPT_ENOMEM;
  const int centred = h->opt[SFDOPT_LHS_PLACEMENT] == SFDOPT_LHS_PLACEMENT_CENTRED;
  for (size_t c = 0; c < h->d; ++c) {
    for (size_t i = 0; i < h->n; ++i) perm[i] = i;
    sfdopt_rng_shuffle(rng, perm, h->n);
    for (size_t i = 0; i < h->n; ++i)
      cols[c * h->n + i] = (double)perm[i] + (centred ? 0.5 : sfdopt_rng_uniform(rng));
  }
  free(perm);
  return SFDOPT_OK;
}

/* Stratum units (columns) to the unit cube (rows). */
static void cols_to_unit(size_t n, size_t d, const double *cols, double *unit) {
  for (size_t i = 0; i < n; ++i)
    for (size_t c = 0; c < d; ++c) unit[i * d + c] = cols[c * n + i] / (double)n;
}

static int record_criteria(sfdopt_lhs *h, const double *unit, double *dmin, double *phi) {
  if (sfdopt_lhs_min_distance(h->n, h->d, unit, dmin) ||
      sfdopt_lhs_phi_p(h->n, h->d, unit, h->opt[SFDOPT_LHS_P], phi))
    return SFDOPT_EINVAL; /* not reached: the design is finite */
  return SFDOPT_OK;
}

static sfdopt_lhs_search search_of(const sfdopt_lhs *h) {
  const double *o = h->opt;
  sfdopt_lhs_search s = {
      h->n, h->d, o[SFDOPT_LHS_CRITERION] == SFDOPT_LHS_CRITERION_MAXIMIN, o[SFDOPT_LHS_P],
      (size_t)o[SFDOPT_LHS_OUTER_ITERATIONS], (size_t)o[SFDOPT_LHS_INNER_ITERATIONS],
      (size_t)o[SFDOPT_LHS_CANDIDATES], o[SFDOPT_LHS_THRESHOLD_INIT], o[SFDOPT_LHS_ALPHA1],
      o[SFDOPT_LHS_ALPHA2], o[SFDOPT_LHS_ALPHA3], o[SFDOPT_LHS_TOLERANCE],
      o[SFDOPT_LHS_TIME_LIMIT], h->progress, h->userdata, &h->stop};
  return s;
}

int sfdopt_lhs_generate(sfdopt_lhs *h, double *unit) {
  if (!h) return SFDOPT_EINVAL;
  if (!unit) {
    sfdopt_errmsg_set(h->errmsg, "sfdopt_lhs_generate: unit (the output design) is NULL");
    return SFDOPT_EINVAL;
  }
  const size_t bytes = sfdopt_bytes(h->n, h->d, sizeof(double)); /* fits: create checked */
  double *cols = malloc(bytes), *start = malloc(bytes);
  if (!cols || !start) {
    free(cols);
    free(start);
    sfdopt_errmsg_set(h->errmsg, "sfdopt_lhs_generate: out of memory for %zu x %zu", h->n, h->d);
    return SFDOPT_ENOMEM;
  }
  h->stop = 0;
  sfdopt_rng rng;
  sfdopt_rng_seed(&rng, h->seed);
  lhs_results r = {1, 0, 0, 0, 0, 0, 0};
  int st = random_start(h, &rng, cols);
  if (!st) {
    cols_to_unit(h->n, h->d, cols, start);
    st = record_criteria(h, start, &r.dmin0, &r.phi0);
  }
  if (!st && h->n >= 2 && h->opt[SFDOPT_LHS_CRITERION] != SFDOPT_LHS_CRITERION_NONE) {
    const sfdopt_lhs_search s = search_of(h);
    sfdopt_lhs_search_stats stats;
    st = sfdopt_lhs_ese(&s, &rng, cols, &stats);
    r.outer_done = (double)stats.outer_done;
    r.tried = stats.tried;
  }
  if (st == SFDOPT_OK || st == SFDOPT_ECANCELLED) {
    cols_to_unit(h->n, h->d, cols, unit);
    int cst = record_criteria(h, unit, &r.dmin, &r.phi);
    if (cst) st = cst;
  }
  if (st == SFDOPT_OK || st == SFDOPT_ECANCELLED) h->res = r;
  if (st == SFDOPT_ECANCELLED)
    sfdopt_errmsg_set(h->errmsg, "sfdopt_lhs_generate: stopped after %.0f outer iterations",
                      r.outer_done);
  else if (st == SFDOPT_ENOMEM)
    sfdopt_errmsg_set(h->errmsg, "sfdopt_lhs_generate: out of memory for the %zu x %zu "
                      "distance matrices", h->n, h->n);
  else if (st != SFDOPT_OK) /* not reached: the criteria of a finite design */
    sfdopt_errmsg_set(h->errmsg, "sfdopt_lhs_generate: %s", sfdopt_strerror(st));
  free(cols);
  free(start);
  return st;
}

/* u in [0, 1] to variable v; both ends land on the bounds exactly. Linear:
 * (1 - u) lo + u hi. Logarithmic: exp((1 - u) log lo + u log hi), equal
 * ratios for equal steps in u. */
static double scale_one(const lhs_var *v, double u) {
  if (!v->log_scale) return (1.0 - u) * v->lo + u * v->hi;
  if (u == 0.0) return v->lo;
  if (u == 1.0) return v->hi;
  return fmin(fmax(exp((1.0 - u) * log(v->lo) + u * log(v->hi)), v->lo), v->hi);
}

int sfdopt_lhs_scale(sfdopt_lhs *h, size_t n_rows, const double *unit, double *x) {
  static const char *fn = "sfdopt_lhs_scale";
  if (!h) return SFDOPT_EINVAL;
  if (!unit || !x) {
    sfdopt_errmsg_set(h->errmsg, "%s: %s is NULL", fn, !unit ? "unit" : "x");
    return SFDOPT_EINVAL;
  }
  const size_t d = h->d;
  size_t len; /* n_rows x d doubles, which must be addressable */
  if (!sfdopt_mul_ok(n_rows, d, &len) || len > SIZE_MAX / sizeof(double)) {
    sfdopt_errmsg_set(h->errmsg, "%s: n_rows = %zu rows of %zu variables overflow a size", fn,
                      n_rows, d);
    return SFDOPT_EINVAL;
  }
  for (size_t i = 0; i < len; ++i)
    if (!(unit[i] >= 0.0 && unit[i] <= 1.0)) {
      sfdopt_errmsg_set(h->errmsg, "%s: unit[%zu][%zu] = %g is outside [0, 1]", fn, i / d,
                        i % d, unit[i]);
      return SFDOPT_EINVAL;
    }
  for (size_t i = 0; i < len; ++i) x[i] = scale_one(&h->var[i % d], unit[i]);
  return SFDOPT_OK;
}

int sfdopt_lhs_result(const sfdopt_lhs *h, sfdopt_lhs_result_id what, double *value) {
  if (!h || !value || !h->res.valid) return SFDOPT_EINVAL;
  const lhs_results *r = &h->res;
  switch (what) {
    case SFDOPT_LHS_RESULT_MIN_DISTANCE: *value = r->dmin; break;
    case SFDOPT_LHS_RESULT_PHI_P: *value = r->phi; break;
    case SFDOPT_LHS_RESULT_START_MIN_DISTANCE: *value = r->dmin0; break;
    case SFDOPT_LHS_RESULT_START_PHI_P: *value = r->phi0; break;
    case SFDOPT_LHS_RESULT_OUTER_ITERATIONS: *value = r->outer_done; break;
    case SFDOPT_LHS_RESULT_EXCHANGES_TRIED: *value = r->tried; break;
    default: return SFDOPT_EINVAL;
  }
  return SFDOPT_OK;
}
