/* The SQP's evaluations: the user's callbacks with their error, NaN, stop
 * and budget checks, and finite differences where the callbacks give no
 * derivatives (forward or central, h_j = step max(1, |x_j|), turned inward at
 * a bound so that no point outside the bounds is ever evaluated). */
#include <float.h>
#include <math.h>
#include <string.h>

#include "rotorsfd/sfdopt/status.h"
#include "sqp_internal.h"

static size_t m_of(const sfdopt_sqp *s) { return s->n_eq + s->n_ineq; }

static int fail(sfdopt_sqp_eval *e, sfdopt_sqp_reason why, int status) {
  e->reason = why;
  return status;
}

/* SFDOPT_ECANCELLED if sfdopt_sqp_force_stop was called. */
static int check_stop(sfdopt_sqp_eval *e) {
  if (!e->s->stop) return SFDOPT_OK;
  sfdopt_errmsg_set(e->s->errmsg, "sfdopt_sqp_run: stopped by sfdopt_sqp_force_stop");
  return fail(e, SFDOPT_SQP_CANCELLED, SFDOPT_ECANCELLED);
}

/* One objective call (grad may be NULL). */
static int call_objective(sfdopt_sqp_eval *e, const double *x, double *f, double *grad) {
  sfdopt_sqp *s = e->s;
  if (check_stop(e)) return SFDOPT_ECANCELLED;
  const double max_eval = s->opt[SFDOPT_SQP_MAX_EVAL];
  if (max_eval > 0 && (double)e->nfev >= max_eval) {
    sfdopt_errmsg_set(s->errmsg, "sfdopt_sqp_run: SFDOPT_SQP_MAX_EVAL = %g evaluations reached",
                      max_eval);
    return fail(e, SFDOPT_SQP_MAX_EVALUATIONS, SFDOPT_ENOCONVERGE);
  }
  ++e->nfev;
  if (grad) ++e->ngev;
  if (s->obj(s->obj_ud, x, f, grad) != 0) {
    sfdopt_errmsg_set(s->errmsg, "sfdopt_sqp_run: the objective callback returned an error");
    return fail(e, SFDOPT_SQP_CALLBACK_ERROR, SFDOPT_ECALLBACK);
  }
  if (!isfinite(*f)) {
    sfdopt_errmsg_set(s->errmsg, "sfdopt_sqp_run: the objective returned %g (evaluation %zu)",
                      *f, e->nfev);
    return fail(e, SFDOPT_SQP_NONFINITE, SFDOPT_ENONFINITE);
  }
  const size_t j = grad ? sfdopt_first_nonfinite(grad, s->n) : s->n;
  if (j < s->n) {
    sfdopt_errmsg_set(s->errmsg,
                      "sfdopt_sqp_run: gradient component %zu of the objective is %g", j,
                      grad[j]);
    return fail(e, SFDOPT_SQP_NONFINITE, SFDOPT_ENONFINITE);
  }
  return SFDOPT_OK;
}

/* One constraint call (jac may be NULL). */
static int call_constraints(sfdopt_sqp_eval *e, const double *x, double *c, double *jac) {
  sfdopt_sqp *s = e->s;
  const size_t m = m_of(s), n = s->n;
  if (check_stop(e)) return SFDOPT_ECANCELLED;
  if (s->con(s->con_ud, x, c, jac) != 0) {
    sfdopt_errmsg_set(s->errmsg, "sfdopt_sqp_run: the constraint callback returned an error");
    return fail(e, SFDOPT_SQP_CALLBACK_ERROR, SFDOPT_ECALLBACK);
  }
  const size_t i = sfdopt_first_nonfinite(c, m);
  if (i < m) {
    sfdopt_errmsg_set(s->errmsg, "sfdopt_sqp_run: constraint %zu returned %g", i, c[i]);
    return fail(e, SFDOPT_SQP_NONFINITE, SFDOPT_ENONFINITE);
  }
  /* m x n fits in size_t (sfdopt_sqp_create checked it) */
  const size_t k = jac ? sfdopt_first_nonfinite(jac, m * n) : m * n;
  if (k < m * n) {
    sfdopt_errmsg_set(s->errmsg, "sfdopt_sqp_run: Jacobian entry (%zu, %zu) is %g", k / n,
                      k % n, jac[k]);
    return fail(e, SFDOPT_SQP_NONFINITE, SFDOPT_ENONFINITE);
  }
  return SFDOPT_OK;
}

int sfdopt_sqp_evaluate(sfdopt_sqp_eval *e, sfdopt_sqp_point *p) {
  sfdopt_sqp *s = e->s;
  p->has_g = s->obj_grad;
  p->has_J = s->con_jac;
  int st = call_objective(e, p->x, &p->f, p->has_g ? p->g : NULL);
  if (!st && m_of(s)) st = call_constraints(e, p->x, p->c, p->has_J ? p->J : NULL);
  return st;
}

/* The signed step for coordinate j: h = step max(1, |x_j|), reversed or
 * shortened when x_j + h would leave the bounds; central differences use
 * both sides only when both fit. Returns the number of sides (1 or 2), or 0
 * when lo_j == hi_j (nothing to differentiate). */
static int fd_step(const sfdopt_sqp *s, size_t j, double xj, double *h) {
  const int central = s->opt[SFDOPT_SQP_FD_METHOD] != 0;
  double rel = s->opt[SFDOPT_SQP_FD_STEP];
  if (rel == 0) rel = central ? cbrt(DBL_EPSILON) : sqrt(DBL_EPSILON);
  double step = rel * fmax(1, fabs(xj));
  const double up = s->hi[j] - xj, down = xj - s->lo[j];
  if (central && up >= step && down >= step) {
    *h = step;
    return 2;
  }
  if (up <= 0 && down <= 0) return 0;
  if (up >= step) *h = step;
  else if (down >= step) *h = -step;
  else *h = up >= down ? up : -down;
  return 1;
}

/* Finite-difference gradient of f (want_g) and Jacobian of c (want_J) at p,
 * one perturbed point per coordinate and side, shared by both. */
static int finite_differences(sfdopt_sqp_eval *e, sfdopt_sqp_point *p, int want_g, int want_J) {
  sfdopt_sqp *s = e->s;
  const size_t n = s->n, m = m_of(s);
  double *xt = e->xt;
  memcpy(xt, p->x, n * sizeof *xt);
  for (size_t j = 0; j < n; ++j) {
    double h;
    const int sides = fd_step(s, j, p->x[j], &h);
    double fp = p->f, fm = p->f;
    double *cp = e->c_plus, *cm = e->c_minus;
    if (sides == 0) {
      h = 1;
      if (want_J) {
        memcpy(cp, p->c, m * sizeof *cp);
        memcpy(cm, p->c, m * sizeof *cm);
      }
    } else {
      /* the step actually taken, exactly representable */
      xt[j] = p->x[j] + h;
      h = xt[j] - p->x[j];
      int st = want_g ? call_objective(e, xt, &fp, NULL) : 0;
      if (!st && want_J) st = call_constraints(e, xt, cp, NULL);
      if (!st && sides == 2) {
        xt[j] = p->x[j] - h;
        if (want_g) st = call_objective(e, xt, &fm, NULL);
        if (!st && want_J) st = call_constraints(e, xt, cm, NULL);
      } else if (want_J) {
        memcpy(cm, p->c, m * sizeof *cm);
      }
      xt[j] = p->x[j];
      if (st) return st;
    }
    const double div = sides == 2 ? 2 * h : h;
    if (want_g) p->g[j] = (fp - fm) / div;
    if (want_J)
      for (size_t i = 0; i < m; ++i) p->J[i * n + j] = (cp[i] - cm[i]) / div;
  }
  if (want_g) ++e->ngev;
  return SFDOPT_OK;
}

int sfdopt_sqp_derivatives(sfdopt_sqp_eval *e, sfdopt_sqp_point *p) {
  sfdopt_sqp *s = e->s;
  const size_t m = m_of(s);
  int st = SFDOPT_OK;
  if (!p->has_g && s->obj_grad) {
    double f;
    st = call_objective(e, p->x, &f, p->g);
    p->has_g = !st;
  }
  if (!st && m && !p->has_J && s->con_jac) {
    st = call_constraints(e, p->x, e->c_plus, p->J);
    p->has_J = !st;
  }
  if (st) return st;
  const int fd_g = !p->has_g, fd_J = m && !p->has_J;
  if (fd_g || fd_J) st = finite_differences(e, p, fd_g, fd_J);
  if (!st) p->has_g = p->has_J = 1;
  return st;
}

double sfdopt_sqp_violation_of(const sfdopt_sqp *s, const double *c) {
  double v = 0;
  for (size_t i = 0; i < s->n_eq; ++i) v = fmax(v, fabs(c[i]));
  for (size_t i = s->n_eq; i < m_of(s); ++i) v = fmax(v, -c[i]);
  return v;
}
