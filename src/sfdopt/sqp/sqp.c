/* The SQP handle: creation, copies, options, bounds, callbacks and the
 * results of the last run. The iteration itself is in sqp_run.c. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "rotorsfd/sfdopt/status.h"
#include "sqp_internal.h"

static const sfdopt_param_spec PARAMS[] = {
    {SFDOPT_SQP_MAX_ITER, "SFDOPT_SQP_MAX_ITER", "maximum major iterations", 1, 1e9, 1},
    {SFDOPT_SQP_MAX_EVAL, "SFDOPT_SQP_MAX_EVAL", "maximum objective evaluations, 0 = none", 0,
     1e15, 1},
    {SFDOPT_SQP_KKT_TOL, "SFDOPT_SQP_KKT_TOL", "relative KKT tolerance", 0, 1, 0},
    {SFDOPT_SQP_FTOL, "SFDOPT_SQP_FTOL", "relative change of f", 0, 1, 0},
    {SFDOPT_SQP_XTOL, "SFDOPT_SQP_XTOL", "relative change of x", 0, 1, 0},
    {SFDOPT_SQP_CTOL, "SFDOPT_SQP_CTOL", "constraint violation tolerance", 0, 1e300, 0},
    {SFDOPT_SQP_FD_METHOD, "SFDOPT_SQP_FD_METHOD", "0 forward, 1 central differences", 0, 1, 1},
    {SFDOPT_SQP_FD_STEP, "SFDOPT_SQP_FD_STEP", "relative finite-difference step, 0 = auto", 0,
     0.1, 0},
    {SFDOPT_SQP_BFGS_DAMPING, "SFDOPT_SQP_BFGS_DAMPING", "Powell's BFGS damping threshold", 0,
     0.99, 0},
};
#define N_PARAMS (sizeof PARAMS / sizeof PARAMS[0])

static void set_defaults(double *opt) {
  opt[SFDOPT_SQP_MAX_ITER] = 100;
  opt[SFDOPT_SQP_MAX_EVAL] = 0;
  opt[SFDOPT_SQP_KKT_TOL] = 1e-10;
  opt[SFDOPT_SQP_FTOL] = 0;
  opt[SFDOPT_SQP_XTOL] = 0;
  opt[SFDOPT_SQP_CTOL] = 1e-9;
  opt[SFDOPT_SQP_FD_METHOD] = 0;
  opt[SFDOPT_SQP_FD_STEP] = 0;
  opt[SFDOPT_SQP_BFGS_DAMPING] = 0.2;
}

void sfdopt_sqp_destroy(sfdopt_sqp *s) {
  if (!s) return;
  free(s->lo);
  free(s->hi);
  free(s->lambda);
  free(s->mu_lo);
  free(s->mu_hi);
  free(s);
}

/* The arrays of a handle with n variables and m constraints; 0 or ENOMEM. */
static int alloc_arrays(sfdopt_sqp *s, size_t n, size_t m) {
  s->lo = malloc(n * sizeof *s->lo);
  s->hi = malloc(n * sizeof *s->hi);
  s->lambda = calloc(m ? m : 1, sizeof *s->lambda);
  s->mu_lo = calloc(n, sizeof *s->mu_lo);
  s->mu_hi = calloc(n, sizeof *s->mu_hi);
  return s->lo && s->hi && s->lambda && s->mu_lo && s->mu_hi ? SFDOPT_OK : SFDOPT_ENOMEM;
}

int sfdopt_sqp_create(sfdopt_sqp **out, size_t n_vars, size_t n_eq, size_t n_ineq) {
  if (!out) return SFDOPT_EINVAL;
  *out = NULL;
  /* the QP works on n + 1 variables and m + 2n + 2 rows: keep those in range */
  if (n_vars == 0 || n_vars > 100000 || n_eq > 100000 || n_ineq > 100000) return SFDOPT_EINVAL;
  /* every n x m array of a run fits in size_t (only in question where
   * size_t has 32 bits): checked before anything is allocated */
  size_t nv, rows;
  if (!sfdopt_sqp_sub_size(n_vars, n_eq + n_ineq, &nv, &rows)) return SFDOPT_ENOMEM;
  sfdopt_sqp *s = calloc(1, sizeof *s);
  if (!s) return SFDOPT_ENOMEM;
  if (alloc_arrays(s, n_vars, n_eq + n_ineq)) {
    sfdopt_sqp_destroy(s);
    return SFDOPT_ENOMEM;
  }
  s->n = n_vars;
  s->n_eq = n_eq;
  s->n_ineq = n_ineq;
  for (size_t j = 0; j < n_vars; ++j) {
    s->lo[j] = -HUGE_VAL;
    s->hi[j] = HUGE_VAL;
  }
  set_defaults(s->opt);
  s->viol = NAN;
  *out = s;
  return SFDOPT_OK;
}

int sfdopt_sqp_clone(const sfdopt_sqp *s, sfdopt_sqp **out) {
  if (!out) return SFDOPT_EINVAL;
  *out = NULL;
  if (!s) return SFDOPT_EINVAL;
  sfdopt_sqp *c = malloc(sizeof *c);
  if (!c) return SFDOPT_ENOMEM;
  *c = *s;
  c->lo = c->hi = c->lambda = c->mu_lo = c->mu_hi = NULL;
  const size_t n = s->n, m = s->n_eq + s->n_ineq;
  if (alloc_arrays(c, n, m)) {
    sfdopt_sqp_destroy(c);
    return SFDOPT_ENOMEM;
  }
  memcpy(c->lo, s->lo, n * sizeof *c->lo);
  memcpy(c->hi, s->hi, n * sizeof *c->hi);
  memcpy(c->lambda, s->lambda, m * sizeof *c->lambda);
  memcpy(c->mu_lo, s->mu_lo, n * sizeof *c->mu_lo);
  memcpy(c->mu_hi, s->mu_hi, n * sizeof *c->mu_hi);
  c->stop = 0;
  *out = c;
  return SFDOPT_OK;
}

int sfdopt_sqp_set(sfdopt_sqp *s, sfdopt_sqp_param p, double value) {
  if (!s) return SFDOPT_EINVAL;
  int st = sfdopt_param_check(PARAMS, N_PARAMS, (int)p, value, "sfdopt_sqp_set", s->errmsg);
  if (st) return st;
  s->opt[p] = value;
  return SFDOPT_OK;
}

int sfdopt_sqp_get(const sfdopt_sqp *s, sfdopt_sqp_param p, double *value) {
  if (!s || !value || !sfdopt_param_find(PARAMS, N_PARAMS, (int)p)) return SFDOPT_EINVAL;
  *value = s->opt[p];
  return SFDOPT_OK;
}

int sfdopt_sqp_param_bounds(sfdopt_sqp_param p, double *lo, double *hi) {
  return sfdopt_param_bounds(PARAMS, N_PARAMS, (int)p, lo, hi);
}

const char *sfdopt_sqp_errmsg(const sfdopt_sqp *s) { return s ? s->errmsg : ""; }

int sfdopt_sqp_set_bounds(sfdopt_sqp *s, const double *lo, const double *hi) {
  if (!s) return SFDOPT_EINVAL;
  for (size_t j = 0; j < s->n; ++j) {
    const double l = lo ? lo[j] : -HUGE_VAL, h = hi ? hi[j] : HUGE_VAL;
    if (isnan(l) || isnan(h) || l > h || l == HUGE_VAL || h == -HUGE_VAL) {
      sfdopt_errmsg_set(s->errmsg,
                        "sfdopt_sqp_set_bounds: bounds of variable %zu, [%g, %g], are empty "
                        "or NaN",
                        j, l, h);
      return SFDOPT_EINVAL;
    }
  }
  for (size_t j = 0; j < s->n; ++j) {
    s->lo[j] = lo ? lo[j] : -HUGE_VAL;
    s->hi[j] = hi ? hi[j] : HUGE_VAL;
  }
  return SFDOPT_OK;
}

/* f == NULL clears the objective (as NSGA-II's and LHS's setters do). */
int sfdopt_sqp_set_objective(sfdopt_sqp *s, sfdopt_sqp_objective_fn f, int has_gradient,
                             void *userdata) {
  if (!s) return SFDOPT_EINVAL;
  s->obj = f;
  s->obj_grad = f && has_gradient != 0;
  s->obj_ud = f ? userdata : NULL;
  return SFDOPT_OK;
}

int sfdopt_sqp_set_constraints(sfdopt_sqp *s, sfdopt_sqp_constraints_fn c, int has_jacobian,
                               void *userdata) {
  if (!s) return SFDOPT_EINVAL;
  s->con = c;
  s->con_jac = c && has_jacobian != 0;
  s->con_ud = c ? userdata : NULL;
  return SFDOPT_OK;
}

int sfdopt_sqp_force_stop(sfdopt_sqp *s) {
  if (!s) return SFDOPT_EINVAL;
  s->stop = 1;
  return SFDOPT_OK;
}

sfdopt_sqp_reason sfdopt_sqp_termination(const sfdopt_sqp *s) {
  return s ? s->reason : SFDOPT_SQP_NOT_RUN;
}

const char *sfdopt_sqp_reason_to_string(sfdopt_sqp_reason r) {
  switch (r) {
    case SFDOPT_SQP_NOT_RUN: return "not run";
    case SFDOPT_SQP_CONVERGED_KKT: return "converged (KKT tolerance)";
    case SFDOPT_SQP_CONVERGED_FTOL: return "converged (change of f below FTOL)";
    case SFDOPT_SQP_CONVERGED_XTOL: return "converged (change of x below XTOL)";
    case SFDOPT_SQP_MAX_ITERATIONS: return "maximum iterations reached";
    case SFDOPT_SQP_MAX_EVALUATIONS: return "maximum evaluations reached";
    case SFDOPT_SQP_LINESEARCH_FAILED: return "line search failed";
    case SFDOPT_SQP_QP_INFEASIBLE: return "QP subproblem infeasible (locally infeasible problem)";
    case SFDOPT_SQP_QP_FAILED: return "QP subproblem failed";
    case SFDOPT_SQP_CANCELLED: return "stopped by the user";
    case SFDOPT_SQP_CALLBACK_ERROR: return "a callback returned an error";
    case SFDOPT_SQP_NONFINITE: return "a callback returned a non-finite value";
    case SFDOPT_SQP_STALLED: return "stalled (stopping test met away from a KKT point)";
  }
  return "unknown reason";
}

size_t sfdopt_sqp_iteration_count(const sfdopt_sqp *s) { return s ? s->iters : 0; }
size_t sfdopt_sqp_evaluation_count(const sfdopt_sqp *s) { return s ? s->nfev : 0; }
size_t sfdopt_sqp_gradient_evaluation_count(const sfdopt_sqp *s) { return s ? s->ngev : 0; }
double sfdopt_sqp_violation(const sfdopt_sqp *s) { return s ? s->viol : NAN; }

int sfdopt_sqp_multipliers(const sfdopt_sqp *s, double *lambda) {
  const size_t m = s ? s->n_eq + s->n_ineq : 0;
  if (!s || (m && !lambda)) return SFDOPT_EINVAL;
  if (m) memcpy(lambda, s->lambda, m * sizeof *lambda);
  return SFDOPT_OK;
}

int sfdopt_sqp_bound_multipliers(const sfdopt_sqp *s, double *mu_lo, double *mu_hi) {
  if (!s) return SFDOPT_EINVAL;
  if (mu_lo) memcpy(mu_lo, s->mu_lo, s->n * sizeof *mu_lo);
  if (mu_hi) memcpy(mu_hi, s->mu_hi, s->n * sizeof *mu_hi);
  return SFDOPT_OK;
}
