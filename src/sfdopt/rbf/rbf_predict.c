/* Evaluating a fitted RBF surrogate and its gradient. The gradient follows
 * from the chain rule through r = eps |u - u_i| and u = (x - xlo) / xw:
 *     d phi / d x_k = eps^2 psi(r^2) (u_k - u_ik) / xw_k,  psi = phi'(r) / r,
 * plus the tail's b_(1+k) / (pscale_k xw_k).
 *
 * Finite inputs can still overflow far outside the data (a cubic kernel at
 * |x| = 1e150 gives inf - inf), so every result is computed into scratch and
 * checked before it is copied out: SFDOPT_ENONFINITE leaves the output as it
 * was. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "rbf_internal.h"

/* Scratch doubles on the stack: enough for the mapped point, the tail and the
 * result of one prediction or gradient in the usual dimensions. */
#define RBF_STACK_DOUBLES 256

typedef struct eval_scratch {
  double buf[RBF_STACK_DOUBLES];
  double *u, *p, *out; /* d, 1 + d and len doubles */
} eval_scratch;

static int scratch_get(eval_scratch *s, size_t d, size_t len) {
  /* d <= INT_MAX (sfdopt_rbf_create), len * sizeof(double) fits (callers). */
  const size_t head = 2 * d + 1;
  if (len > SIZE_MAX / sizeof(double) - head) return SFDOPT_ENOMEM;
  double *b = s->buf;
  if (head + len > RBF_STACK_DOUBLES && !(b = malloc((head + len) * sizeof(double))))
    return SFDOPT_ENOMEM;
  s->u = b;
  s->p = b + d;
  s->out = b + head;
  return SFDOPT_OK;
}

static void scratch_release(eval_scratch *s) {
  if (s->u != s->buf) free(s->u);
}

/* The result in s->out[0 .. len) to dst, unless it holds a non-finite value. */
static int release_checked(eval_scratch *s, size_t len, double *dst) {
  int st = SFDOPT_ENONFINITE;
  if (sfdopt_first_nonfinite(s->out, len) == len) {
    memcpy(dst, s->out, len * sizeof(double));
    st = SFDOPT_OK;
  }
  scratch_release(s);
  return st;
}

/* y[m] at the mapped point u (p: scratch of q). */
static void eval_value(const rbf_model *mo, size_t d, size_t m, const double *u, double *p,
                       double *y) {
  const double e2 = mo->eps * mo->eps;
  memset(y, 0, m * sizeof(double));
  for (size_t i = 0; i < mo->n; ++i) {
    double v = sfdopt_rbf_phi(mo->kernel, e2 * sfdopt_dist2(u, mo->centres + i * d, d));
    const double *c = mo->coef + i * m;
    for (size_t j = 0; j < m; ++j) y[j] += v * c[j];
  }
  sfdopt_rbf_poly(mo, u, d, p);
  for (size_t l = 0; l < mo->q; ++l) {
    const double *b = mo->coef + (mo->n + l) * m;
    for (size_t j = 0; j < m; ++j) y[j] += p[l] * b[j];
  }
}

/* NULLs, no model, and n_x points of x that are not all finite (the caller's
 * input: SFDOPT_EINVAL). *len = n_x * n_per_point when that fits. */
static int check_call(const sfdopt_rbf *h, size_t n_x, const double *x, const double *out,
                      size_t n_per_point, size_t *len) {
  size_t nx_d;
  if (!h || !x || !out || h->model.n == 0) return SFDOPT_EINVAL;
  if (!sfdopt_mul_ok(n_x, h->d, &nx_d) || sfdopt_bytes(n_x, n_per_point, sizeof(double)) == 0)
    return n_x == 0 ? SFDOPT_OK : SFDOPT_EINVAL;
  if (sfdopt_first_nonfinite(x, nx_d) != nx_d) return SFDOPT_EINVAL;
  *len = n_x * n_per_point;
  return SFDOPT_OK;
}

int sfdopt_rbf_predict_many(const sfdopt_rbf *h, size_t n, const double *x, double *y) {
  size_t len = 0;
  int st = check_call(h, n, x, y, h ? h->m : 0, &len);
  if (st != SFDOPT_OK || n == 0) return st;
  const size_t d = h->d, m = h->m;
  eval_scratch s;
  if ((st = scratch_get(&s, d, len)) != SFDOPT_OK) return st;
  for (size_t t = 0; t < n; ++t) {
    sfdopt_rbf_map(&h->model, x + t * d, d, s.u);
    eval_value(&h->model, d, m, s.u, s.p, s.out + t * m);
  }
  return release_checked(&s, len, y);
}

int sfdopt_rbf_predict(const sfdopt_rbf *h, const double *x, double *y) {
  return sfdopt_rbf_predict_many(h, 1, x, y);
}

int sfdopt_rbf_gradient(const sfdopt_rbf *h, const double *x, double *g) {
  size_t len = 0;
  int st = check_call(h, 1, x, g, h ? h->d * h->m : 0, &len);
  if (st != SFDOPT_OK) return st;
  const size_t d = h->d, m = h->m;
  const rbf_model *mo = &h->model;
  eval_scratch s;
  if ((st = scratch_get(&s, d, len)) != SFDOPT_OK) return st;
  const double e2 = mo->eps * mo->eps;
  double *u = s.u, *gs = s.out;
  sfdopt_rbf_map(mo, x, d, u);
  memset(gs, 0, len * sizeof(double));
  for (size_t i = 0; i < mo->n; ++i) {
    const double *ui = mo->centres + i * d;
    double w = e2 * sfdopt_rbf_psi(mo->kernel, e2 * sfdopt_dist2(u, ui, d));
    const double *c = mo->coef + i * m;
    for (size_t k = 0; k < d; ++k) {
      double f = w * (u[k] - ui[k]);
      for (size_t j = 0; j < m; ++j) gs[k * m + j] += f * c[j];
    }
  }
  for (size_t k = 0; k < d; ++k) {
    if (mo->q > 1) {
      const double *b = mo->coef + (mo->n + 1 + k) * m;
      for (size_t j = 0; j < m; ++j) gs[k * m + j] += b[j] / mo->pscale[k];
    }
    for (size_t j = 0; j < m; ++j) gs[k * m + j] /= mo->xw[k];
  }
  return release_checked(&s, len, g);
}
