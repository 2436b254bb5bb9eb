/* Leave-one-out errors without refits (Dubrule 1983, "Cross validation of
 * kriging in a unique neighborhood", Math. Geol. 15, 687-699): for the
 * kriging system
 *     M = [K  F; F^T  0],   M [alpha; beta] = [y; 0],
 * the error at point i of the model without it (same hyperparameters, the
 * trend re-estimated) is e_i = alpha_i / (M^-1)_ii, by the argument of
 * rbf_loo.c (Rippa's formula is the same identity). M^-1's upper-left block
 * is Q = K^-1 - H A^-1 H^T with H = K^-1 F, A = F^T K^-1 F, so its diagonal
 * is K^-1's less |L_A^-1 h_i|^2, h_i the i-th row of H, O(n q^2). With a
 * nugget the error is that of the noisy observation's mean: the noise is
 * independent of the other points. */
#include <stdlib.h>
#include <string.h>

#include "gp_internal.h"

int sfdopt_gp_loo_diagonal(const gp_model *mo, gp_output *o, const double *Kinv) {
  const size_t n = mo->n, q = mo->q;
  double z[130], *zp = q <= 130 ? z : malloc(q * sizeof(double));
  if (!zp) return SFDOPT_ENOMEM; /* without it the trend's share would be left out */
  for (size_t i = 0; i < n; ++i) {
    double s = 0.0;
    for (size_t l = 0; l < q; ++l) { /* z = L_A^-1 h_i */
      double t = o->H[l * n + i];
      for (size_t c = 0; c < l; ++c) t -= o->A[c * q + l] * zp[c];
      zp[l] = t / o->A[l * q + l];
      s += zp[l] * zp[l];
    }
    o->kinv_diag[i] = Kinv[i * n + i] - s;
  }
  if (zp != z) free(zp);
  return SFDOPT_OK;
}

int sfdopt_gp_loo_errors(const sfdopt_gp *h, double *e) {
  if (!h || !e || h->model.n == 0) return SFDOPT_EINVAL;
  const size_t n = h->model.n, m = h->m;
  double *tmp = malloc(n * m * sizeof(double));
  if (!tmp) return SFDOPT_ENOMEM;
  int st = SFDOPT_OK;
  for (size_t j = 0; j < m; ++j) {
    const gp_output *o = &h->model.out[j];
    for (size_t i = 0; i < n; ++i) {
      tmp[i * m + j] = o->ystd * o->alpha[i] / o->kinv_diag[i];
      if (!isfinite(tmp[i * m + j])) st = SFDOPT_ENONFINITE;
    }
  }
  if (st == SFDOPT_OK) memcpy(e, tmp, n * m * sizeof(double));
  free(tmp);
  return st;
}

int sfdopt_gp_loo_rms(const sfdopt_gp *h, double *rms) {
  if (!h || !rms || h->model.n == 0) return SFDOPT_EINVAL;
  const size_t len = h->model.n * h->m;
  double *e = malloc(len * sizeof(double));
  if (!e) return SFDOPT_ENOMEM;
  int st = sfdopt_gp_loo_errors(h, e);
  if (st == SFDOPT_OK) {
    double s = 0.0;
    for (size_t i = 0; i < len; ++i) s += e[i] * e[i];
    *rms = sqrt(s / (double)len);
  }
  free(e);
  return st;
}
