/* The SQP's evaluations: the user's callbacks with their error, NaN, stop
 * and budget checks, and finite differences where the callbacks give no
 * derivatives (forward or central, h_j = step max(1, |x_j|), turned inward at
 * a bound so that no point outside the bounds is ever evaluated). */
#include <float.h>
#include <math.h>
#include <string.h>

#include "rotorsfd/sfdopt_status.h"
#include "sqp_internal.h"

static size_t m_of(const sfdopt_sqp *s) { return s->n_eq + s->n_ineq; }

static int fail(sfdopt_sqp *s, sfdopt_sqp_reason why, int status) {
  s->reason = why;
  return status;
}

static int first_nonfinite(size_t n, const double *v) {
  for (size_t i = 0; i < n; ++i)
    if (!isfinite(v[i])) return (int)i;
  return -1;
}

/* SFDOPT_STOPPED if sfdopt_sqp_force_stop was called. */
static int check_stop(sfdopt_sqp *s) {
  if (!s->stop) return SFDOPT_OK;
  sfdopt_errmsg_set(s->errmsg, "sfdopt_sqp_run: stopped by sfdopt_sqp_force_stop");
  return fail(s, SFDOPT_SQP_STOPPED, SFDOPT_STOPPED);
}

/* One objective call (grad may be NULL). */
static int call_objective(sfdopt_sqp *s, const double *x, double *f, double *grad) {
  if (check_stop(s)) return SFDOPT_STOPPED;
  const double max_eval = s->opt[SFDOPT_SQP_MAX_EVAL];
  if (max_eval > 0 && (double)s->nfev >= max_eval) {
    sfdopt_errmsg_set(s->errmsg, "sfdopt_sqp_run: SFDOPT_SQP_MAX_EVAL = %g evaluations reached",
                      max_eval);
    return fail(s, SFDOPT_SQP_MAX_EVALUATIONS, SFDOPT_ENOCONVERGE);
  }
  ++s->nfev;
  if (grad) ++s->ngev;
  if (s->obj(s->obj_ud, x, f, grad) != 0) {
    sfdopt_errmsg_set(s->errmsg, "sfdopt_sqp_run: the objective callback returned an error");
    return fail(s, SFDOPT_SQP_CALLBACK_ERROR, SFDOPT_ECALLBACK);
  }
  if (!isfinite(*f)) {
    sfdopt_errmsg_set(s->errmsg, "sfdopt_sqp_run: the objective returned %g (evaluation %zu)",
                      *f, s->nfev);
    return fail(s, SFDOPT_SQP_NONFINITE, SFDOPT_ENONFINITE);
  }
  const int j = grad ? first_nonfinite(s->n, grad) : -1;
  if (j >= 0) {
    sfdopt_errmsg_set(s->errmsg, "sfdopt_sqp_run: gradient component %d of the objective is %g",
                      j, grad[j]);
    return fail(s, SFDOPT_SQP_NONFINITE, SFDOPT_ENONFINITE);
  }
  return SFDOPT_OK;
}

/* One constraint call (jac may be NULL). */
static int call_constraints(sfdopt_sqp *s, const double *x, double *c, double *jac) {
  const size_t m = m_of(s), n = s->n;
  if (check_stop(s)) return SFDOPT_STOPPED;
  if (s->con(s->con_ud, x, c, jac) != 0) {
    sfdopt_errmsg_set(s->errmsg, "sfdopt_sqp_run: the constraint callback returned an error");
    return fail(s, SFDOPT_SQP_CALLBACK_ERROR, SFDOPT_ECALLBACK);
  }
  int i = first_nonfinite(m, c);
  if (i >= 0) {
    sfdopt_errmsg_set(s->errmsg, "sfdopt_sqp_run: constraint %d returned %g", i, c[i]);
    return fail(s, SFDOPT_SQP_NONFINITE, SFDOPT_ENONFINITE);
  }
  i = jac ? first_nonfinite(m * n, jac) : -1;
  if (i >= 0) {
    sfdopt_errmsg_set(s->errmsg, "sfdopt_sqp_run: Jacobian entry (%zu, %zu) is %g",
                      (size_t)i / n, (size_t)i % n, jac[i]);
    return fail(s, SFDOPT_SQP_NONFINITE, SFDOPT_ENONFINITE);
  }
  return SFDOPT_OK;
}

int sfdopt_sqp_evaluate(sfdopt_sqp_eval *e, sfdopt_sqp_point *p) {
  sfdopt_sqp *s = e->s;
  p->has_g = s->obj_grad;
  p->has_J = s->con_jac;
  int st = call_objective(s, p->x, &p->f, p->has_g ? p->g : NULL);
  if (!st && m_of(s)) st = call_constraints(s, p->x, p->c, p->has_J ? p->J : NULL);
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
      int st = want_g ? call_objective(s, xt, &fp, NULL) : 0;
      if (!st && want_J) st = call_constraints(s, xt, cp, NULL);
      if (!st && sides == 2) {
        xt[j] = p->x[j] - h;
        if (want_g) st = call_objective(s, xt, &fm, NULL);
        if (!st && want_J) st = call_constraints(s, xt, cm, NULL);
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
  if (want_g) ++s->ngev;
  return SFDOPT_OK;
}

int sfdopt_sqp_derivatives(sfdopt_sqp_eval *e, sfdopt_sqp_point *p) {
  sfdopt_sqp *s = e->s;
  const size_t m = m_of(s);
  int st = SFDOPT_OK;
  if (!p->has_g && s->obj_grad) {
    double f;
    st = call_objective(s, p->x, &f, p->g);
    p->has_g = !st;
  }
  if (!st && m && !p->has_J && s->con_jac) {
    st = call_constraints(s, p->x, e->c_plus, p->J);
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
