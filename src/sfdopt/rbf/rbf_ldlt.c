/* The factor M = P L D L^T P^T a fit keeps (LAPACK dsytrf_rk, lower, see
 * rbf_fit.c): D^-1, solves with one right-hand side, and the reciprocal
 * condition number.
 *
 * Why not LAPACK's dsycon_3: it estimates ||M^-1||_1 with about five calls
 * of dsytrs_3, whose triangular solves are dtrsm calls that OpenBLAS runs
 * 3x slower for one right-hand side than its dtrsv (n = 2,000: 2.9 vs 1.0
 * ms), so the estimate cost 15 % of a fit. The same estimator (Higham 1988,
 * ACM TOMS 14, 381-396, LAPACK dlacn2) with dtrsv solves costs a third. */
#include <cblas.h>

#include "rbf_internal.h"

void sfdopt_rbf_ldlt_dinv(const double *F, size_t N, const double *dsub,
                          const lapack_int *ipiv, double *g, double *h) {
  for (size_t k = 0; k < N;) {
    if (ipiv[k] > 0) {
      g[k] = 1.0 / F[k * N + k];
      h[k++] = 0.0;
    } else { /* 2 x 2 block [a t; t c], scaled by t as LAPACK's dsytri_3x does */
      double t = dsub[k], ak = F[k * N + k] / t, akp1 = F[(k + 1) * N + k + 1] / t;
      double det = t * (ak * akp1 - 1.0);
      g[k] = akp1 / det;
      g[k + 1] = ak / det;
      h[k] = -1.0 / det;
      h[k + 1] = 0.0;
      k += 2;
    }
  }
}

/* b := M^-1 b, the steps of dsytrs_3 with dtrsv; g, h from _ldlt_dinv. */
static void solve1(const double *F, size_t N, const lapack_int *ipiv, const double *g,
                   const double *h, double *b) {
  const int LN = (int)N;
  for (size_t k = 0; k < N; ++k) { /* P^T b */
    size_t kp = sfdopt_rbf_ldlt_swap(ipiv, k);
    double t = b[k];
    b[k] = b[kp];
    b[kp] = t;
  }
  cblas_dtrsv(CblasColMajor, CblasLower, CblasNoTrans, CblasUnit, LN, F, LN, b, 1);
  for (size_t k = 0; k < N; ++k) {
    if (h[k] != 0.0) {
      double b0 = b[k], b1 = b[k + 1];
      b[k] = g[k] * b0 + h[k] * b1;
      b[k + 1] = h[k] * b0 + g[k + 1] * b1;
      ++k;
    } else {
      b[k] *= g[k];
    }
  }
  cblas_dtrsv(CblasColMajor, CblasLower, CblasTrans, CblasUnit, LN, F, LN, b, 1);
  for (size_t k = N; k-- > 0;) { /* P b */
    size_t kp = sfdopt_rbf_ldlt_swap(ipiv, k);
    double t = b[k];
    b[k] = b[kp];
    b[kp] = t;
  }
}

double sfdopt_rbf_ldlt_rcond(const double *F, size_t N, const double *dsub,
                             const lapack_int *ipiv, double anorm, double *work,
                             lapack_int *iwork) {
  if (!(anorm > 0.0)) return 0.0;
  double *g = work, *h = work + N, *v = work + 2 * N, *x = work + 3 * N, est = 0.0;
  sfdopt_rbf_ldlt_dinv(F, N, dsub, ipiv, g, h);
  const lapack_int LN = (lapack_int)N;
  lapack_int kase = 0, isave[3];
  /* Reverse communication: x := M^-1 x or M^-T x, the same for symmetric M. */
  for (;;) {
    LAPACK_dlacn2(&LN, v, x, iwork, &est, &kase, isave);
    if (kase == 0) break;
    solve1(F, N, ipiv, g, h, x);
  }
  return est > 0.0 ? 1.0 / est / anorm : 0.0;
}
