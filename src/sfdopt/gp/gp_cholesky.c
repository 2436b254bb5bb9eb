/* The one Cholesky factor of a GP's covariance, its inverse (for the
 * likelihood's gradient and Dubrule's LOO) and the solves with it. Up to
 * SFDOPT_GP_UNTHREADED_N points the unblocked LAPACK routines, which give
 * the same bits on any OpenBLAS thread count; beyond, the blocked ones
 * (gp_internal.h says why). Every argument is valid by construction, so the
 * _work entry points skip LAPACKE's NaN scan. */
#include <cblas.h>
#include <lapacke.h>

#include "common/lapack_aux.h"
#include "gp_internal.h"

long sfdopt_gp_cholesky(double *A, size_t n) {
  lapack_int N = (lapack_int)n, info = 0;
  if (n <= SFDOPT_GP_UNTHREADED_N)
    LAPACK_dpotf2("L", &N, A, &N, &info);
  else
    info = LAPACKE_dpotrf_work(LAPACK_COL_MAJOR, 'L', N, A, N);
  return (long)info;
}

long sfdopt_gp_cholesky_inverse(double *A, size_t n) {
  lapack_int N = (lapack_int)n, info = 0;
  if (n > SFDOPT_GP_UNTHREADED_N) return (long)LAPACKE_dpotri_work(LAPACK_COL_MAJOR, 'L', N, A, N);
  /* dpotri's two steps, unblocked: L^-1, then L^-T L^-1. */
  sfdopt_lapack_dtrti2("L", "N", &N, A, &N, &info);
  if (info == 0) sfdopt_lapack_dlauu2("L", &N, A, &N, &info);
  return (long)info;
}

void sfdopt_gp_cholesky_solve(const double *L, size_t n, double *B, size_t nrhs) {
  /* dpotrs: two dtrsm, thread-independent up to SFDOPT_GP_UNTHREADED_N rows
   * and 16 columns as measured (docs/sfdopt-gp.md). */
  LAPACKE_dpotrs_work(LAPACK_COL_MAJOR, 'L', (lapack_int)n, (lapack_int)nrhs, L,
                      (lapack_int)n, B, (lapack_int)n);
}

void sfdopt_gp_forward(const double *L, size_t n, double *b) {
  cblas_dtrsv(CblasColMajor, CblasLower, CblasNoTrans, CblasNonUnit, (int)n, L, (int)n, b, 1);
}

void sfdopt_gp_backward(const double *L, size_t n, double *b) {
  cblas_dtrsv(CblasColMajor, CblasLower, CblasTrans, CblasNonUnit, (int)n, L, (int)n, b, 1);
}
