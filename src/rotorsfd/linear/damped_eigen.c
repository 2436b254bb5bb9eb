/* The damped eigenvalues (damped_eigen.h): M^-1 [K D] by one LU solve
 * (dgesv), the first-order matrix in column-major order for dgeev, then the
 * eigenvalues of positive imaginary part in increasing order. */
#include "linear/damped_eigen.h"

#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "rotorsfd/status.h"

/* The pairs (re, im) sorted by im, re to break ties (a stable order for a
 * deterministic result). */
static int by_im(const void *a, const void *b) {
  const double *x = a, *y = b;
  if (x[1] != y[1]) return x[1] < y[1] ? -1 : 1;
  return (x[0] > y[0]) - (x[0] < y[0]);
}

int rsfd_damped_eigenvalues(size_t n, const double *M, const double *D, const double *K,
                            double *re, double *im, size_t *count) {
  if (!n || !M || !D || !K || !re || !im || !count) return RSFD_EINVAL;
  *count = 0;
  const size_t N = 2 * n;
  double *lu = malloc(n * n * sizeof *lu), *rhs = malloc(n * 2 * n * sizeof *rhs);
  double *A = calloc(N * N, sizeof *A), *wr = malloc(N * sizeof *wr), *wi = malloc(N * sizeof *wi);
  double *pairs = malloc(2 * N * sizeof *pairs);
  lapack_int *ipiv = malloc(n * sizeof *ipiv);
  int rc = lu && rhs && A && wr && wi && pairs && ipiv ? RSFD_OK : RSFD_ENOMEM;
  if (rc == RSFD_OK) {
    /* M, K and D are row major: their column-major copies for LAPACK, the
     * right-hand sides [K D] side by side */
    for (size_t i = 0; i < n; ++i)
      for (size_t j = 0; j < n; ++j) {
        lu[j * n + i] = M[i * n + j];
        rhs[j * n + i] = K[i * n + j];
        rhs[(n + j) * n + i] = D[i * n + j];
      }
    const lapack_int info = LAPACKE_dgesv(LAPACK_COL_MAJOR, (lapack_int)n, (lapack_int)(2 * n),
                                          lu, (lapack_int)n, ipiv, rhs, (lapack_int)n);
    if (info != 0) rc = info > 0 ? RSFD_ESINGULAR : RSFD_EINVAL;
  }
  if (rc == RSFD_OK) {
    /* A (column major, N x N): the top right I, the bottom -M^-1 K, -M^-1 D */
    for (size_t i = 0; i < n; ++i) A[(n + i) * N + i] = 1.0;
    for (size_t j = 0; j < n; ++j)
      for (size_t i = 0; i < n; ++i) {
        A[j * N + n + i] = -rhs[j * n + i];
        A[(n + j) * N + n + i] = -rhs[(n + j) * n + i];
      }
    double dummy = 0;
    const lapack_int info = LAPACKE_dgeev(LAPACK_COL_MAJOR, 'N', 'N', (lapack_int)N, A,
                                          (lapack_int)N, wr, wi, &dummy, 1, &dummy, 1);
    if (info != 0) rc = info > 0 ? RSFD_ENOCONVERGE : RSFD_EINVAL;
  }
  if (rc == RSFD_OK) {
    size_t c = 0;
    for (size_t i = 0; i < N; ++i)
      if (wi[i] > 0) {
        pairs[2 * c] = wr[i];
        pairs[2 * c + 1] = wi[i];
        ++c;
      }
    qsort(pairs, c, 2 * sizeof *pairs, by_im);
    for (size_t i = 0; i < c; ++i) {
      re[i] = pairs[2 * i];
      im[i] = pairs[2 * i + 1];
    }
    *count = c;
  }
  free(lu);
  free(rhs);
  free(A);
  free(wr);
  free(wi);
  free(pairs);
  free(ipiv);
  return rc;
}
