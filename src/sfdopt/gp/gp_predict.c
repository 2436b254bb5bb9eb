/* Predictions of a fitted GP: the kriging mean and variance with the trend
 * estimated by GLS (Santner, Williams & Notz 2003, The Design and Analysis
 * of Computer Experiments, eqs. 3.2.7 and 3.2.9 with a known correlation;
 * Rasmussen & Williams 2006, eqs. 2.25-2.26 and 2.42), in standardised
 * units, for output j with k = (s2 k(u, u_i))_i and f = f(u):
 *     mean = f^T beta + k^T alpha,
 *     var  = s2 - |L^-1 k|^2 + r^T A^-1 r,   r = H^T k - f,
 * the last term being the variance the trend's estimate adds. Gradients by
 * the chain rule through dk_i/du_k = -s2 eta(s_i) (u_k - u_ik) / l_k^2:
 *     d mean = dk^T alpha + df^T beta,
 *     d var  = -2 (K^-1 k)^T dk + 2 (A^-1 r)^T (H^T dk - df),
 * then through u = (x - xlo) / xw to the caller's units. Every result is
 * computed into scratch and copied out only when all are finite. */
#include <stdlib.h>
#include <string.h>

#include "gp_internal.h"

typedef struct pred_scratch {
  double *u, *k, *v, *w, *f, *r, *z, *dk;
} pred_scratch;

static double *scratch_alloc(pred_scratch *s, size_t n, size_t d, size_t q) {
  double *b = malloc((2 * d + 4 * n + 3 * q + 3) * sizeof(double));
  if (!b) return NULL;
  s->u = b;
  s->k = s->u + d;
  s->v = s->k + n;
  s->w = s->v + n;
  s->dk = s->w + n;
  s->f = s->dk + n;
  s->r = s->f + q + 1;
  s->z = s->r + q + 1;
  return b;
}

/* z := L_A^-1 r (forward), returns |z|^2; then, if back, z := L_A^-T z. */
static double small_solve(const double *A, size_t q, const double *r, double *z, int back) {
  double s = 0.0;
  for (size_t l = 0; l < q; ++l) {
    double t = r[l];
    for (size_t c = 0; c < l; ++c) t -= A[c * q + l] * z[c];
    z[l] = t / A[l * q + l];
    s += z[l] * z[l];
  }
  for (size_t l = q; back && l-- > 0;) {
    double t = z[l];
    for (size_t c = l + 1; c < q; ++c) t -= A[l * q + c] * z[c];
    z[l] = t / A[l * q + l];
  }
  return s;
}

/* Output o at the mapped point in s->u: mean and variance (standardised),
 * s->k, s->f and (if want_var) s->v = L^-1 k, s->r filled. */
static void predict_one(const gp_model *mo, const gp_output *o, size_t d, pred_scratch *s,
                        int want_var, double *mean, double *var) {
  const size_t n = mo->n, q = mo->q;
  for (size_t i = 0; i < n; ++i)
    s->k[i] = o->sf2 * sfdopt_gp_corr(mo->kernel, sfdopt_gp_dist2(s->u, mo->centres + i * d, o->ell, d));
  sfdopt_gp_basis(mo, s->u, d, s->f);
  double mu = sfdopt_dot(s->k, o->alpha, n);
  for (size_t l = 0; l < q; ++l) mu += s->f[l] * o->beta[l];
  *mean = mu;
  if (!want_var) return;
  memcpy(s->v, s->k, n * sizeof(double));
  sfdopt_gp_forward(o->L, n, s->v);
  double v = o->sf2 - sfdopt_dot(s->v, s->v, n);
  for (size_t l = 0; l < q; ++l) s->r[l] = sfdopt_dot(o->H + l * n, s->k, n) - s->f[l];
  if (q > 0) v += small_solve(o->A, q, s->r, s->z, 0);
  *var = v > 0.0 ? v : 0.0;
}

static void map_point(const gp_model *mo, const double *x, size_t d, double *u) {
  for (size_t k = 0; k < d; ++k) u[k] = (x[k] - mo->xlo[k]) / mo->xw[k];
}

int sfdopt_gp_predict_many(const sfdopt_gp *h, size_t n_x, const double *x, double *mean,
                           double *variance, double *stddev) {
  if (!h || !x || (!mean && !variance && !stddev) || h->model.n == 0) return SFDOPT_EINVAL;
  const size_t d = h->d, m = h->m;
  size_t nxd, len;
  if (!sfdopt_mul_ok(n_x, d, &nxd) || !sfdopt_mul_ok(n_x, m, &len) ||
      sfdopt_bytes(len, 3, sizeof(double)) == 0)
    return n_x == 0 ? SFDOPT_OK : SFDOPT_EINVAL;
  if (n_x == 0) return SFDOPT_OK;
  if (sfdopt_first_nonfinite(x, nxd) != nxd) return SFDOPT_EINVAL;
  const gp_model *mo = &h->model;
  pred_scratch s;
  double *buf = scratch_alloc(&s, mo->n, d, mo->q);
  double *out = malloc(3 * len * sizeof(double));
  if (!buf || !out) {
    free(buf);
    free(out);
    return SFDOPT_ENOMEM;
  }
  const int want_var = variance || stddev;
  double *om = out, *ov = out + len, *os = out + 2 * len;
  for (size_t t = 0; t < n_x; ++t) {
    map_point(mo, x + t * d, d, s.u);
    for (size_t j = 0; j < m; ++j) {
      const gp_output *o = &mo->out[j];
      double mu, var = 0.0;
      predict_one(mo, o, d, &s, want_var, &mu, &var);
      om[t * m + j] = o->ymean + o->ystd * mu;
      ov[t * m + j] = var * o->ystd * o->ystd;
      os[t * m + j] = sqrt(var) * o->ystd;
    }
  }
  int st = sfdopt_first_nonfinite(out, (want_var ? 3 : 1) * len) == (want_var ? 3 : 1) * len
               ? SFDOPT_OK
               : SFDOPT_ENONFINITE;
  if (st == SFDOPT_OK) {
    if (mean) memcpy(mean, om, len * sizeof(double));
    if (variance) memcpy(variance, ov, len * sizeof(double));
    if (stddev) memcpy(stddev, os, len * sizeof(double));
  }
  free(buf);
  free(out);
  return st;
}

int sfdopt_gp_predict(const sfdopt_gp *h, const double *x, double *mean, double *variance) {
  return sfdopt_gp_predict_many(h, 1, x, mean, variance, NULL);
}

int sfdopt_gp_gradient(const sfdopt_gp *h, const double *x, double *dmean, double *dvariance) {
  if (!h || !x || !dmean || h->model.n == 0) return SFDOPT_EINVAL;
  const size_t d = h->d, m = h->m;
  if (sfdopt_first_nonfinite(x, d) != d) return SFDOPT_EINVAL;
  const gp_model *mo = &h->model;
  const size_t n = mo->n, q = mo->q;
  pred_scratch s;
  double *buf = scratch_alloc(&s, n, d, q);
  double *out = malloc(2 * d * m * sizeof(double));
  if (!buf || !out) {
    free(buf);
    free(out);
    return SFDOPT_ENOMEM;
  }
  double *gm = out, *gv = out + d * m;
  map_point(mo, x, d, s.u);
  for (size_t j = 0; j < m; ++j) {
    const gp_output *o = &mo->out[j];
    double mu, var;
    predict_one(mo, o, d, &s, dvariance != NULL, &mu, &var);
    if (dvariance) { /* w = K^-1 k, z = A^-1 r */
      memcpy(s.w, s.v, n * sizeof(double));
      sfdopt_gp_backward(o->L, n, s.w);
      if (q > 0) small_solve(o->A, q, s.r, s.z, 1);
    }
    for (size_t k = 0; k < d; ++k) {
      const double l2 = o->ell[k] * o->ell[k];
      for (size_t i = 0; i < n; ++i) {
        const double *ui = mo->centres + i * d;
        s.dk[i] = -o->sf2 * sfdopt_gp_eta(mo->kernel, sfdopt_gp_dist2(s.u, ui, o->ell, d)) *
                  (s.u[k] - ui[k]) / l2;
      }
      /* df_l / du_k: only the linear trend's term 1 + k */
      const double dfk = q > 1 ? 1.0 / mo->pscale[k] : 0.0;
      double g = sfdopt_dot(s.dk, o->alpha, n) + (q > 1 ? o->beta[1 + k] * dfk : 0.0);
      gm[k * m + j] = g * o->ystd / mo->xw[k];
      if (dvariance) {
        double gvar = -2.0 * sfdopt_dot(s.w, s.dk, n);
        for (size_t l = 0; l < q; ++l) {
          double t = sfdopt_dot(o->H + l * n, s.dk, n) - (l == 1 + k ? dfk : 0.0);
          gvar += 2.0 * s.z[l] * t;
        }
        gv[k * m + j] = gvar * o->ystd * o->ystd / mo->xw[k];
      }
    }
  }
  const size_t len = (dvariance ? 2 : 1) * d * m;
  int st = sfdopt_first_nonfinite(out, len) == len ? SFDOPT_OK : SFDOPT_ENONFINITE;
  if (st == SFDOPT_OK) {
    memcpy(dmean, gm, d * m * sizeof(double));
    if (dvariance) memcpy(dvariance, gv, d * m * sizeof(double));
  }
  free(buf);
  free(out);
  return st;
}
