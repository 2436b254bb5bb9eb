/* Leave-one-out errors without refits: Rippa (1999), "An algorithm for
 * selecting a good value for the parameter c in radial basis function
 * interpolation", Adv. Comput. Math. 11, 193-210: e_i = c_i / (A^-1)_ii,
 * here for the augmented matrix M of rbf_fit.c (tail and smoothing included).
 *
 * Why it holds for M: let [c'; b'] be the fit without point i, padded with
 * c'_i = 0. For rows j != i it satisfies the full system, and its row i reads
 * (A c' + P b')_i + lambda c'_i = s^(-i)(x_i). So
 *     M [c'; b'] = [y; 0] - e_i u_i,   e_i = y_i - s^(-i)(x_i),
 * with u_i the i-th unit vector, hence [c'; b'] = [c; b] - e_i M^-1 u_i, and
 * its i-th component, 0 = c_i - e_i (M^-1)_ii, is the formula. The smoothing
 * term vanishes because c'_i = 0; the tail only enlarges M. The kernel and
 * the input scaling are those of the fit (a refit scaled by the data's
 * min/max without an extreme point would rescale the inputs).
 *
 * The diagonal of M^-1 comes from the kept factor M = P L D L^T P^T
 * (dsytrf_rk, rbf_fit.c: P a permutation, L unit lower triangular, D block
 * diagonal with 1 x 1 and 2 x 2 blocks): M^-1 = P X^T D^-1 X P^T with
 * X = L^-1, so (M^-1)_(pi(r), pi(r)) = x_r^T D^-1 x_r for column x_r of X,
 * an O(n^2) sum once X is known. X is LAPACK dtrtri (n^3/3 flops, blocked
 * and threaded in OpenBLAS) on a copy of L. LAPACK's dsytri, used before,
 * takes as many flops but runs them as BLAS-2: the LOO errors took 6x as
 * long for n = 2,000 and 10x for 5,000 with it.
 *
 * Up to SFDOPT_RBF_UNTHREADED_N rows X is dtrti2, the unblocked inversion:
 * OpenBLAS's dtrtri on more than one thread takes another blocking (and so
 * other roundings) from 64 rows on, whatever the size, while its dtrti2 runs
 * on one thread and is what its one-thread dtrtri calls below its block size
 * (GEMM_Q, 256 on the x86-64 kernels), so the bits are a one-thread run's. */
#include <stdlib.h>
#include <string.h>

#include "common/lapack_aux.h"
#include "rbf_internal.h"

/* The diagonal of M^-1 for the first n rows (the data points), into dinv. */
static int inverse_diagonal(const rbf_model *mo, double *dinv) {
  const size_t n = mo->n, N = n + mo->q;
  double *X = sfdopt_rbf_big_alloc(N * N * sizeof(double));
  double *gh = malloc(2 * N * sizeof(double));
  size_t *perm = malloc(N * sizeof(size_t));
  int st = SFDOPT_ENOMEM;
  if (!X || !gh || !perm) goto done;
  /* The lower triangle only (dtrtri with diag 'U' reads L's strict lower
   * triangle; the diagonal holds D). */
  for (size_t j = 0; j < N; ++j)
    memcpy(X + j * N + j, mo->factor + j * N + j, (N - j) * sizeof(double));
  st = SFDOPT_ELINALG;
  const lapack_int LN = (lapack_int)N;
  lapack_int info;
  if (N <= SFDOPT_RBF_UNTHREADED_N)
    sfdopt_lapack_dtrti2("L", "U", &LN, X, &LN, &info);
  else
    info = LAPACKE_dtrtri_work(LAPACK_COL_MAJOR, 'L', 'U', LN, X, LN);
  if (info != 0) goto done;
  double *g = gh, *h = gh + N;
  sfdopt_rbf_ldlt_dinv(mo->factor, N, mo->dsub, mo->ipiv, g, h);
  /* P^T applies the interchanges k <-> |ipiv_k| in order (as dsytrs_3): row
   * r of P^T v is v_perm[r]. */
  for (size_t k = 0; k < N; ++k) perm[k] = k;
  for (size_t k = 0; k < N; ++k) {
    size_t kp = sfdopt_rbf_ldlt_swap(mo->ipiv, k), t = perm[k];
    perm[k] = perm[kp];
    perm[kp] = t;
  }
  for (size_t r = 0; r < N; ++r) {
    if (perm[r] >= n) continue;
    /* x_r = e_r + the column below the diagonal (x_(r-1) = 0 makes the
     * coupling of a block whose second row is r vanish). */
    const double *x = X + r * N;
    double f = g[r], c = 0.0;
    if (r + 1 < N) c = h[r] * x[r + 1];
    for (size_t k = r + 1; k < N; ++k) f += g[k] * x[k] * x[k];
    for (size_t k = r + 1; k + 1 < N; ++k) c += h[k] * x[k] * x[k + 1];
    dinv[perm[r]] = f + 2.0 * c;
  }
  st = SFDOPT_OK;
done:
  free(X);
  free(gh);
  free(perm);
  return st;
}

int sfdopt_rbf_model_loo(const rbf_model *mo, size_t m, double *e) {
  const size_t n = mo->n;
  double *dinv = malloc(n * sizeof(double));
  int st = dinv ? inverse_diagonal(mo, dinv) : SFDOPT_ENOMEM;
  for (size_t i = 0; st == SFDOPT_OK && i < n; ++i) {
    double dii = dinv[i];
    if (!(dii != 0.0 && isfinite(dii))) st = SFDOPT_ELINALG;
    for (size_t j = 0; j < m; ++j) e[i * m + j] = mo->coef[i * m + j] / dii;
  }
  free(dinv);
  return st;
}

int sfdopt_rbf_loo_errors(const sfdopt_rbf *h, double *e) {
  if (!h || !e || h->model.n == 0) return SFDOPT_EINVAL;
  double *tmp = malloc(h->model.n * h->m * sizeof(double));
  if (!tmp) return SFDOPT_ENOMEM;
  /* Into a temporary, so that e is untouched on failure. */
  int st = sfdopt_rbf_model_loo(&h->model, h->m, tmp);
  if (st == SFDOPT_OK) memcpy(e, tmp, h->model.n * h->m * sizeof(double));
  free(tmp);
  return st;
}

int sfdopt_rbf_model_loo_rms(const rbf_model *mo, size_t m, double *rms) {
  size_t len = mo->n * m;
  double *e = malloc(len * sizeof(double));
  if (!e) return SFDOPT_ENOMEM;
  int st = sfdopt_rbf_model_loo(mo, m, e);
  if (st == SFDOPT_OK) {
    double s = 0.0;
    for (size_t i = 0; i < len; ++i) s += e[i] * e[i];
    *rms = sqrt(s / (double)len);
  }
  free(e);
  return st;
}

int sfdopt_rbf_loo_rms(const sfdopt_rbf *h, double *rms) {
  if (!h || !rms || h->model.n == 0) return SFDOPT_EINVAL;
  return sfdopt_rbf_model_loo_rms(&h->model, h->m, rms);
}
