/* Evaluating a fitted RBF surrogate and its gradient. The gradient follows
 * from the chain rule through r = eps |u - u_i| and u = (x - xlo) / xw:
 *     d phi / d x_k = eps^2 psi(r^2) (u_k - u_ik) / xw_k,  psi = phi'(r) / r,
 * plus the tail's b_(1+k) / (pscale_k xw_k). */
#include <stdlib.h>
#include <string.h>

#include "rbf_internal.h"

/* Scratch for the mapped point and the tail, on the stack for the usual
 * dimensions. */
#define RBF_STACK_DIMS 32

typedef struct eval_scratch {
  double buf[2 * RBF_STACK_DIMS + 1];
  double *u, *p;
} eval_scratch;

static int scratch_get(eval_scratch *s, size_t d) {
  double *b = s->buf;
  if (d > RBF_STACK_DIMS && !(b = malloc((2 * d + 1) * sizeof(double)))) return SFDOPT_ENOMEM;
  s->u = b;
  s->p = b + d;
  return SFDOPT_OK;
}

static void scratch_release(eval_scratch *s) {
  if (s->u != s->buf) free(s->u);
}

static int all_finite(const double *x, size_t n) {
  for (size_t i = 0; i < n; ++i)
    if (!isfinite(x[i])) return 0;
  return 1;
}

/* y[m] at the mapped point u (p: scratch of q). */
static void eval_value(const rbf_model *mo, size_t d, size_t m, const double *u, double *p,
                       double *y) {
  const double e2 = mo->eps * mo->eps;
  memset(y, 0, m * sizeof(double));
  for (size_t i = 0; i < mo->n; ++i) {
    double v = sfdopt_rbf_phi(mo->kernel, e2 * sfdopt_rbf_dist2(u, mo->centres + i * d, d));
    const double *c = mo->coef + i * m;
    for (size_t j = 0; j < m; ++j) y[j] += v * c[j];
  }
  sfdopt_rbf_poly(mo, u, d, p);
  for (size_t l = 0; l < mo->q; ++l) {
    const double *b = mo->coef + (mo->n + l) * m;
    for (size_t j = 0; j < m; ++j) y[j] += p[l] * b[j];
  }
}

static int check_model(const sfdopt_rbf *h, const double *x, const double *y) {
  if (!h || !x || !y || h->model.n == 0) return SFDOPT_EINVAL;
  return SFDOPT_OK;
}

int sfdopt_rbf_predict_many(const sfdopt_rbf *h, size_t n, const double *x, double *y) {
  int st = check_model(h, x, y);
  if (st != SFDOPT_OK) return st;
  const size_t d = h->d, m = h->m;
  if (!all_finite(x, n * d)) return SFDOPT_ENONFINITE;
  eval_scratch s;
  if ((st = scratch_get(&s, d)) != SFDOPT_OK) return st;
  for (size_t t = 0; t < n; ++t) {
    sfdopt_rbf_map(&h->model, x + t * d, d, s.u);
    eval_value(&h->model, d, m, s.u, s.p, y + t * m);
  }
  scratch_release(&s);
  return SFDOPT_OK;
}

int sfdopt_rbf_predict(const sfdopt_rbf *h, const double *x, double *y) {
  return sfdopt_rbf_predict_many(h, 1, x, y);
}

int sfdopt_rbf_gradient(const sfdopt_rbf *h, const double *x, double *g) {
  int st = check_model(h, x, g);
  if (st != SFDOPT_OK) return st;
  const size_t d = h->d, m = h->m;
  const rbf_model *mo = &h->model;
  if (!all_finite(x, d)) return SFDOPT_ENONFINITE;
  eval_scratch s;
  if ((st = scratch_get(&s, d)) != SFDOPT_OK) return st;
  const double e2 = mo->eps * mo->eps;
  double *u = s.u;
  sfdopt_rbf_map(mo, x, d, u);
  memset(g, 0, d * m * sizeof(double));
  for (size_t i = 0; i < mo->n; ++i) {
    const double *ui = mo->centres + i * d;
    double w = e2 * sfdopt_rbf_psi(mo->kernel, e2 * sfdopt_rbf_dist2(u, ui, d));
    const double *c = mo->coef + i * m;
    for (size_t k = 0; k < d; ++k) {
      double f = w * (u[k] - ui[k]);
      for (size_t j = 0; j < m; ++j) g[k * m + j] += f * c[j];
    }
  }
  for (size_t k = 0; k < d; ++k) {
    if (mo->q > 1) {
      const double *b = mo->coef + (mo->n + 1 + k) * m;
      for (size_t j = 0; j < m; ++j) g[k * m + j] += b[j] / mo->pscale[k];
    }
    for (size_t j = 0; j < m; ++j) g[k * m + j] /= mo->xw[k];
  }
  scratch_release(&s);
  return SFDOPT_OK;
}
