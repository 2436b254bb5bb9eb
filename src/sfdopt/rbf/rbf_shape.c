/* Shape-parameter selection: minimise the leave-one-out RMS (Rippa 1999's
 * cost function, computed as in rbf_loo.c) over t = ln(epsilon). The LOO
 * curve is often multimodal and infinite where the system is numerically
 * singular (small epsilon), so a log-spaced grid brackets the best region and
 * Brent's method (Brent 1973, Algorithms for Minimization without
 * Derivatives, ch. 5: golden section with parabolic steps) refines it within
 * the two neighbouring grid intervals. The best model seen is kept, so the
 * reported LOO RMS is exactly that of the fitted model. */
#include <float.h>
#include <math.h>
#include <string.h>

#include "rbf_internal.h"

typedef struct shape_search {
  const sfdopt_rbf *h;
  size_t n;
  const double *x, *y;
  rbf_work *work;  /* the handle's buffers, shared by every fit of the search */
  rbf_model best;  /* best fit so far (n == 0: none) */
  double best_t, best_f;
} shape_search;

/* LOO RMS at t = ln(epsilon), +inf where the fit fails as singular; keeps
 * the model if it is the best so far. Returns SFDOPT_ENOMEM or SFDOPT_OK. */
static int cost(shape_search *s, double t, double *f) {
  char msg[SFDOPT_ERRMSG_LEN];
  rbf_model mo;
  *f = HUGE_VAL;
  int st = sfdopt_rbf_fit_model(s->h, exp(t), s->n, s->x, s->y, s->work, &mo, "", msg);
  if (st == SFDOPT_ENOMEM) return st;
  if (st != SFDOPT_OK) return SFDOPT_OK;
  double rms;
  st = sfdopt_rbf_model_loo_rms(&mo, s->h->m, &rms);
  if (st == SFDOPT_OK && isfinite(rms)) *f = rms;
  if (*f < s->best_f) {
    sfdopt_rbf_model_retire(&s->best, s->work);
    s->best = mo;
    s->best_t = t;
    s->best_f = *f;
  } else {
    sfdopt_rbf_model_retire(&mo, s->work);
  }
  return st == SFDOPT_ENOMEM ? st : SFDOPT_OK;
}

/* Brent's localmin on [a, b] from the point x (with value fx), absolute
 * tolerance tol; every evaluation goes through cost(), which keeps the best. */
static int brent(shape_search *s, double a, double b, double x, double fx, double tol) {
  const double cgold = 0.3819660112501051; /* (3 - sqrt 5) / 2 */
  double w = x, v = x, fw = fx, fv = fx, d = 0.0, e = 0.0;
  for (int it = 0; it < 100; ++it) {
    double xm = 0.5 * (a + b), tol1 = DBL_EPSILON * fabs(x) + tol / 3.0, tol2 = 2.0 * tol1;
    if (fabs(x - xm) <= tol2 - 0.5 * (b - a)) break;
    int golden = 1;
    if (fabs(e) > tol1) { /* parabola through x, w, v (NaN with an infinite value: golden) */
      double r = (x - w) * (fx - fv), q = (x - v) * (fx - fw), p = (x - v) * q - (x - w) * r;
      q = 2.0 * (q - r);
      if (q > 0.0) p = -p;
      q = fabs(q);
      double etemp = e;
      e = d;
      if (fabs(p) < fabs(0.5 * q * etemp) && p > q * (a - x) && p < q * (b - x)) {
        d = p / q;
        double u = x + d;
        if (u - a < tol2 || b - u < tol2) d = x < xm ? tol1 : -tol1;
        golden = 0;
      }
    }
    if (golden) {
      e = (x < xm ? b : a) - x;
      d = cgold * e;
    }
    double u = x + (fabs(d) >= tol1 ? d : d > 0.0 ? tol1 : -tol1), fu;
    int st = cost(s, u, &fu);
    if (st != SFDOPT_OK) return st;
    if (fu <= fx) {
      if (u < x) b = x; else a = x;
      v = w, fv = fw, w = x, fw = fx, x = u, fx = fu;
    } else {
      if (u < x) a = u; else b = u;
      if (fu <= fw || w == x) {
        v = w, fv = fw, w = u, fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u, fv = fu;
      }
    }
  }
  return SFDOPT_OK;
}

int sfdopt_rbf_select_epsilon(sfdopt_rbf *h, size_t n, const double *x, const double *y,
                              double *epsilon, double *loo_rms) {
  static const char func[] = "sfdopt_rbf_select_epsilon";
  if (!h) return SFDOPT_EINVAL;
  int st = sfdopt_rbf_check_data(h, n, x, y, func);
  if (st != SFDOPT_OK) return st;
  shape_search s = {h, n, x, y, &h->work, {0}, 0.0, HUGE_VAL};
  sfdopt_rbf_model_init(&s.best);

  double ft;
  if (sfdopt_rbf_kernel_shape_free(h->kernel)) {
    /* Nothing to search: one fit, its LOO RMS. */
    st = sfdopt_rbf_fit_model(h, 1.0, n, x, y, &h->work, &s.best, func, h->errmsg);
    if (st == SFDOPT_OK && (st = sfdopt_rbf_model_loo_rms(&s.best, h->m, &s.best_f)) != 0)
      sfdopt_errmsg_set(h->errmsg, "%s: leave-one-out errors failed: %s", func,
                        sfdopt_strerror(st));
    if (st != SFDOPT_OK) {
      sfdopt_rbf_model_free(&s.best);
      return st;
    }
    s.best_t = 0.0;
  } else {
    const double t0 = log(h->eps_min), t1 = log(h->eps_max);
    const int g = h->eps_grid;
    int kb = -1;
    double fb = HUGE_VAL;
    for (int k = 0; k < g; ++k) {
      st = cost(&s, t0 + (t1 - t0) * k / (g - 1), &ft);
      if (st != SFDOPT_OK) break;
      if (ft < fb) fb = ft, kb = k;
    }
    if (st == SFDOPT_OK && kb < 0) {
      sfdopt_errmsg_set(h->errmsg,
                        "%s: the system is singular for every epsilon tried in [%g, %g]", func,
                        h->eps_min, h->eps_max);
      st = SFDOPT_ELINALG;
    }
    if (st == SFDOPT_OK) {
      double a = t0 + (t1 - t0) * (kb > 0 ? kb - 1 : 0) / (g - 1);
      double b = t0 + (t1 - t0) * (kb < g - 1 ? kb + 1 : g - 1) / (g - 1);
      st = brent(&s, a, b, s.best_t, s.best_f, h->eps_tol);
    }
    if (st != SFDOPT_OK) {
      if (st == SFDOPT_ENOMEM)
        sfdopt_errmsg_set(h->errmsg, "%s: out of memory (fits of %zu points in %zu dimensions)",
                          func, n, h->d);
      sfdopt_rbf_model_free(&s.best);
      return st;
    }
    h->eps = exp(s.best_t);
  }
  sfdopt_rbf_model_retire(&h->model, &h->work);
  h->model = s.best;
  if (epsilon) *epsilon = exp(s.best_t);
  if (loo_rms) *loo_rms = s.best_f;
  return SFDOPT_OK;
}
