/* Fitting the RBF surrogate: the augmented (saddle-point) system
 *     M = [A + lambda I  P; P^T  0],  M [c; b] = [y; 0]
 * (Fasshauer 2007, Meshfree Approximation Methods with MATLAB, eqs. 6.3 and
 * 19.3 with smoothing as in Wahba 1990), built as scipy's RBFInterpolator
 * builds it, so that the two agree to rounding. M is symmetric and, with a
 * tail or a conditionally positive definite kernel, indefinite, so it is
 * factored as P L D L^T P^T by bounded Bunch-Kaufman (LAPACK dsytrf_rk; Ashcraft,
 * Grimes & Lewis 1998, SIAM J. Matrix Anal. Appl. 20, 513-561): about n^3/3
 * flops, half of scipy's LU, and measured here as fast as OpenBLAS's own
 * threaded dgetrf on 2 threads and 1.5x faster on 1. Its factor, with L
 * explicit and unit lower triangular, is kept for Rippa's leave-one-out
 * errors (rbf_loo.c). Only the lower triangle is built, column by column
 * (contiguous stores), in the handle's buffers (rbf_buffer.c). */
#include <float.h>
#include <limits.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "common/input_map.h"
#include "rbf_internal.h"

/* phi(e2 r2) in place over v[0..len), the switch hoisted out of the loop so
 * that each case's loop is straight-line code. */
static void phi_in_place(int kernel, double e2, double *v, size_t len) {
#define RBF_PHI_LOOP(K) \
  for (size_t i = 0; i < len; ++i) v[i] = sfdopt_rbf_phi(K, e2 * v[i]); \
  break
  switch (kernel) {
    case SFDOPT_RBF_GAUSSIAN: RBF_PHI_LOOP(SFDOPT_RBF_GAUSSIAN);
    case SFDOPT_RBF_MULTIQUADRIC: RBF_PHI_LOOP(SFDOPT_RBF_MULTIQUADRIC);
    case SFDOPT_RBF_INVERSE_MULTIQUADRIC: RBF_PHI_LOOP(SFDOPT_RBF_INVERSE_MULTIQUADRIC);
    case SFDOPT_RBF_THIN_PLATE_SPLINE: RBF_PHI_LOOP(SFDOPT_RBF_THIN_PLATE_SPLINE);
    case SFDOPT_RBF_CUBIC: RBF_PHI_LOOP(SFDOPT_RBF_CUBIC);
    default: RBF_PHI_LOOP(SFDOPT_RBF_LINEAR);
  }
#undef RBF_PHI_LOOP
}

/* Lower triangle of M (column-major, leading dimension N = n + q). ut holds
 * the centres transposed (d x n), so that the squared distances of column j
 * accumulate one coordinate at a time over contiguous memory (vectorised; the
 * same order of additions as sfdopt_dist2, so the same bits). p is a
 * scratch of q doubles, colsum of N. *anorm is M's 1-norm (what dlansy would
 * compute, for the condition estimate, without reading M again). Returns 0,
 * or 1 + the index of a column holding a non-finite kernel value; *dup_j > 0
 * on return names a pair (*dup_i, *dup_j) of coincident centres. */
static size_t build_lower(const rbf_model *mo, size_t d, double smoothing, const double *ut,
                          double *M, double *p, double *colsum, double *anorm, size_t *dup_i,
                          size_t *dup_j) {
  const size_t n = mo->n, q = mo->q, N = n + q;
  size_t bad = 0;
  *dup_i = *dup_j = 0;
  for (size_t i = 0; i < N; ++i) colsum[i] = 0.0;
  for (size_t j = 0; j < n; ++j) {
    double *col = M + j * N;
    for (size_t i = j + 1; i < n; ++i) { /* d >= 1; 0 + t^2 is t^2 */
      double t = ut[i] - ut[j];
      col[i] = t * t;
    }
    for (size_t k = 1; k < d; ++k) {
      const double *row = ut + k * n, ujk = row[j];
      for (size_t i = j + 1; i < n; ++i) {
        double t = row[i] - ujk;
        col[i] += t * t;
      }
    }
    for (size_t i = j + 1; i < n && *dup_j == 0; ++i)
      if (col[i] == 0.0) *dup_i = j, *dup_j = i;
    phi_in_place(mo->kernel, mo->eps * mo->eps, col + j + 1, n - j - 1);
    col[j] = sfdopt_rbf_phi(mo->kernel, 0.0) + smoothing;
    sfdopt_rbf_poly(mo, mo->centres + j * d, d, p);
    for (size_t l = 0; l < q; ++l) col[n + l] = p[l];
    /* Column j's part below the diagonal is row j's part right of it. */
    int finite = 1;
    double s = fabs(col[j]);
    for (size_t i = j + 1; i < N; ++i) {
      double a = fabs(col[i]);
      finite &= isfinite(a);
      s += a;
      colsum[i] += a;
    }
    colsum[j] += s;
    if (!finite && !bad) bad = j + 1;
  }
  for (size_t j = n; j < N; ++j)
    for (size_t i = j; i < N; ++i) M[j * N + i] = 0.0;
  *anorm = 0.0;
  for (size_t i = 0; i < N; ++i) *anorm = colsum[i] > *anorm ? colsum[i] : *anorm;
  return bad;
}

int sfdopt_rbf_check_data(sfdopt_rbf *h, size_t n, const double *x, const double *y,
                          const char *func) {
  if (!x || !y) {
    sfdopt_errmsg_set(h->errmsg, "%s: x or y is NULL", func);
    return SFDOPT_EINVAL;
  }
  const size_t q = sfdopt_rbf_poly_terms(h->degree, h->d);
  if (n == 0 || n < q) {
    sfdopt_errmsg_set(h->errmsg,
                      "%s: n = %zu points, but the polynomial tail of degree %d in %zu "
                      "dimensions has %zu terms (and n must be >= 1)",
                      func, n, h->degree, h->d, q);
    return SFDOPT_EINVAL;
  }
  /* Every size a fit forms from n: N = n + q rows for LAPACK's int, the
   * N x N matrix, the n x d centres and the N x m coefficients (and the
   * scratch, at most the largest of these plus N). */
  const size_t N = n + q;
  size_t nd, nm;
  if (n > (size_t)INT_MAX - q || sfdopt_bytes(N, N, sizeof(double)) == 0 ||
      sfdopt_bytes(N, h->m, sizeof(double)) == 0 || !sfdopt_mul_ok(n, h->d, &nd) ||
      !sfdopt_mul_ok(n, h->m, &nm) || nd > SIZE_MAX / sizeof(double) - N) {
    sfdopt_errmsg_set(h->errmsg, "%s: n = %zu points is too many for one system", func, n);
    return SFDOPT_EINVAL;
  }
  size_t bad = sfdopt_first_nonfinite(x, nd);
  if (bad < nd) {
    sfdopt_errmsg_set(h->errmsg, "%s: x[%zu][%zu] = %g is not finite", func, bad / h->d,
                      bad % h->d, x[bad]);
    return SFDOPT_EINVAL;
  }
  if ((bad = sfdopt_first_nonfinite(y, nm)) < nm) {
    sfdopt_errmsg_set(h->errmsg, "%s: y[%zu][%zu] = %g is not finite", func, bad / h->m,
                      bad % h->m, y[bad]);
    return SFDOPT_EINVAL;
  }
  return SFDOPT_OK;
}

/* Scratch doubles of a fit: the transposed centres (n d) and the column
 * sums (N) while building, then LAPACK's workspace (dsytrf_rk's optimum),
 * the condition estimate's 4N and the right-hand sides (N m). */
static size_t scratch_len(size_t n, size_t d, size_t m, size_t N) {
  double wq = 0.0, a = 0.0, e = 0.0; /* a, e, ipiv: not read by the query */
  lapack_int ipiv = 0;
  LAPACKE_dsytrf_rk_work(LAPACK_COL_MAJOR, 'L', (lapack_int)N, &a, (lapack_int)N, &e, &ipiv,
                         &wq, -1);
  size_t len = (size_t)wq > 4 * N ? (size_t)wq : 4 * N;
  len = len > N * m ? len : N * m;
  return len > n * d + N ? len : n * d + N;
}

/* Factor M (1-norm anorm) in place and solve for the coefficients
 * (row-major into coef); work: scratch_len() doubles. */
static int factor_and_solve(rbf_model *mo, size_t m, const double *y, double *M, double anorm,
                            double *work, size_t lwork, const char *func,
                            char msg[SFDOPT_ERRMSG_LEN]) {
  const size_t n = mo->n, N = n + mo->q;
  const lapack_int LN = (lapack_int)N, LM = (lapack_int)m;
  const lapack_int LW = lwork < (size_t)INT_MAX ? (lapack_int)lwork : (lapack_int)INT_MAX;
  double rcond = 0.0;
  lapack_int *iwork = malloc(N * sizeof(lapack_int));
  if (!iwork) {
    sfdopt_errmsg_set(msg, "%s: out of memory (%zu bytes of pivots)", func, N * sizeof(lapack_int));
    return SFDOPT_ENOMEM;
  }
  int st = SFDOPT_ELINALG;
  lapack_int info = LAPACKE_dsytrf_rk_work(LAPACK_COL_MAJOR, 'L', LN, M, LN, mo->dsub,
                                           mo->ipiv, work, LW);
  if (info == 0) rcond = sfdopt_rbf_ldlt_rcond(M, N, mo->dsub, mo->ipiv, anorm, work, iwork);
  free(iwork);
  /* rcond below the rounding unit: the solution would be noise. */
  if (info != 0 || !(rcond >= DBL_EPSILON)) {
    sfdopt_errmsg_set(msg,
                      "%s: the system is singular (reciprocal condition number %.3g < %.3g): "
                      "coincident or (with degree 1) collinear points, or epsilon too "
                      "small; add smoothing or change epsilon",
                      func, info != 0 ? 0.0 : rcond, DBL_EPSILON);
    return st;
  }
  double *B = work;
  for (size_t j = 0; j < m; ++j) {
    for (size_t i = 0; i < n; ++i) B[j * N + i] = y[i * m + j];
    for (size_t i = n; i < N; ++i) B[j * N + i] = 0.0;
  }
  if (LAPACKE_dsytrs_3_work(LAPACK_COL_MAJOR, 'L', LN, LM, M, LN, mo->dsub, mo->ipiv, B,
                            LN) != 0) {
    sfdopt_errmsg_set(msg, "%s: LAPACK dsytrs_3 rejected the factored system", func);
    return st;
  }
  for (size_t i = 0; i < N; ++i)
    for (size_t j = 0; j < m; ++j) {
      mo->coef[i * m + j] = B[j * N + i];
      if (!isfinite(B[j * N + i])) {
        sfdopt_errmsg_set(msg, "%s: the solution overflowed; add smoothing", func);
        return st;
      }
    }
  return SFDOPT_OK;
}

int sfdopt_rbf_fit_model(const sfdopt_rbf *h, double eps, size_t n, const double *x,
                         const double *y, rbf_work *w, rbf_model *out, const char *func,
                         char msg[SFDOPT_ERRMSG_LEN]) {
  const size_t d = h->d, m = h->m, q = sfdopt_rbf_poly_terms(h->degree, d), N = n + q;
  const size_t lwork = scratch_len(n, d, m, N);
  rbf_model mo;
  sfdopt_rbf_model_init(&mo);
  mo.n = n;
  mo.q = q;
  mo.kernel = h->kernel;
  mo.eps = sfdopt_rbf_kernel_shape_free(h->kernel) ? 1.0 : eps;
  mo.xlo = malloc(d * sizeof(double));
  mo.xw = malloc(d * sizeof(double));
  mo.pmid = malloc(d * sizeof(double));
  mo.pscale = malloc(d * sizeof(double));
  mo.centres = malloc(n * d * sizeof(double));
  mo.coef = malloc(N * m * sizeof(double));
  mo.dsub = malloc(N * sizeof(double));
  mo.ipiv = malloc(N * sizeof(lapack_int));
  if (!mo.xlo || !mo.xw || !mo.pmid || !mo.pscale || !mo.centres || !mo.coef || !mo.dsub ||
      !mo.ipiv || sfdopt_rbf_reserve(&w->matrix, &w->matrix_len, N * N) != SFDOPT_OK ||
      sfdopt_rbf_reserve(&w->scratch, &w->scratch_len, lwork) != SFDOPT_OK) {
    sfdopt_rbf_model_free(&mo);
    sfdopt_errmsg_set(msg, "%s: out of memory for %zu points", func, n);
    return SFDOPT_ENOMEM;
  }
  sfdopt_input_map(h->unit_scaling, h->lo, h->hi, n, d, x, mo.xlo, mo.xw);
  for (size_t i = 0; i < n; ++i) sfdopt_rbf_map(&mo, x + i * d, d, mo.centres + i * d);
  sfdopt_centre_map(n, d, mo.centres, mo.pmid, mo.pscale);

  double *ut = w->scratch;
  for (size_t i = 0; i < n; ++i)
    for (size_t k = 0; k < d; ++k) ut[k * n + i] = mo.centres[i * d + k];
  /* mo.coef doubles as the tail's scratch until the solve fills it. */
  double anorm;
  size_t di, dj, bad = build_lower(&mo, d, h->smoothing, ut, w->matrix, mo.coef, ut + n * d,
                                   &anorm, &di, &dj);
  int st;
  if (bad) {
    sfdopt_errmsg_set(msg, "%s: kernel value not finite at centre %zu (inputs too large for "
                           "epsilon; enable unit scaling)", func, bad - 1);
    st = SFDOPT_ELINALG;
  } else if (dj > 0 && h->smoothing == 0.0) {
    sfdopt_errmsg_set(msg, "%s: points %zu and %zu coincide and smoothing is 0: the system "
                           "is singular", func, di, dj);
    st = SFDOPT_ELINALG;
  } else {
    st = factor_and_solve(&mo, m, y, w->matrix, anorm, w->scratch, lwork, func, msg);
  }
  if (st != SFDOPT_OK) {
    sfdopt_rbf_model_free(&mo);
    return st;
  }
  mo.factor = w->matrix;
  mo.factor_len = w->matrix_len;
  w->matrix = NULL;
  w->matrix_len = 0;
  *out = mo;
  return SFDOPT_OK;
}

int sfdopt_rbf_fit(sfdopt_rbf *h, size_t n, const double *x, const double *y) {
  if (!h) return SFDOPT_EINVAL;
  int st = sfdopt_rbf_check_data(h, n, x, y, "sfdopt_rbf_fit");
  if (st != SFDOPT_OK) return st;
  rbf_model mo;
  st = sfdopt_rbf_fit_model(h, h->eps, n, x, y, &h->work, &mo, "sfdopt_rbf_fit", h->errmsg);
  if (st != SFDOPT_OK) return st;
  sfdopt_rbf_model_retire(&h->model, &h->work);
  h->model = mo;
  return SFDOPT_OK;
}
