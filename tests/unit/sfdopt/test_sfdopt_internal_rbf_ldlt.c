/* The RBF fit's own condition estimate and block-diagonal inverse on the
 * LAPACK dsytrf_rk factor (src/sfdopt/rbf/rbf_ldlt.c), against LAPACK's dsycon_3
 * (the same Higham estimator through dsytrs_3), against the exact condition
 * number of diagonal matrices, and D D^-1 = I block by block. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>

#include <cmocka.h>
#include <lapacke.h>

#include "common/internal.h"
#include "rbf/rbf_internal.h"

#define NMAX 64

typedef struct factor {
  size_t n;
  double a[NMAX * NMAX], f[NMAX * NMAX], e[NMAX];
  lapack_int ipiv[NMAX];
  double anorm;
} factor;

/* Factor the symmetric a (column-major, lower triangle used) with dsytrf_rk. */
static void factorise(factor *F) {
  const size_t n = F->n;
  F->anorm = 0;
  for (size_t j = 0; j < n; ++j) { /* 1-norm of the symmetric matrix */
    double s = 0;
    for (size_t i = 0; i < n; ++i) s += fabs(i >= j ? F->a[j * n + i] : F->a[i * n + j]);
    if (s > F->anorm) F->anorm = s;
  }
  for (size_t k = 0; k < n * n; ++k) F->f[k] = F->a[k];
  lapack_int info =
      LAPACKE_dsytrf_rk(LAPACK_COL_MAJOR, 'L', (lapack_int)n, F->f, (lapack_int)n, F->e, F->ipiv);
  assert_int_equal(info, 0);
}

static double our_rcond(const factor *F) {
  double work[4 * NMAX];
  lapack_int iwork[NMAX];
  return sfdopt_rbf_ldlt_rcond(F->f, F->n, F->e, F->ipiv, F->anorm, work, iwork);
}

static double lapack_rcond(const factor *F) {
  double rc = -1;
  lapack_int info = LAPACKE_dsycon_3(LAPACK_COL_MAJOR, 'L', (lapack_int)F->n, F->f,
                                     (lapack_int)F->n, F->e, F->ipiv, F->anorm, &rc);
  assert_int_equal(info, 0);
  return rc;
}

/* Random symmetric indefinite matrices; zero_diag forces 2 x 2 pivots. */
static void random_symmetric(factor *F, size_t n, sfdopt_rng *r, int zero_diag) {
  F->n = n;
  for (size_t j = 0; j < n; ++j)
    for (size_t i = j; i < n; ++i) {
      double v = 2 * sfdopt_rng_uniform(r) - 1;
      if (i == j && zero_diag) v = 0;
      F->a[j * n + i] = F->a[i * n + j] = v;
    }
}

static void rcond_matches_dsycon_3(void **state) {
  (void)state;
  sfdopt_rng r;
  sfdopt_rng_seed(&r, 11);
  static factor F;
  int two_by_two = 0;
  for (int trial = 0; trial < 40; ++trial) {
    size_t n = 2 + (size_t)sfdopt_rng_below(&r, NMAX - 1);
    random_symmetric(&F, n, &r, trial % 2);
    factorise(&F);
    for (size_t k = 0; k < n; ++k) two_by_two += F.ipiv[k] < 0;
    double ours = our_rcond(&F), ref = lapack_rcond(&F);
    assert_true(ref > 0);
    assert_true(fabs(ours - ref) <= 1e-12 * ref);
  }
  assert_true(two_by_two > 0); /* the 2 x 2 pivot path was exercised */
}

static void rcond_exact_for_diagonal(void **state) {
  (void)state;
  static factor F;
  const size_t n = 9;
  F.n = n;
  for (size_t k = 0; k < n * n; ++k) F.a[k] = 0;
  /* |d| from 0.25 to 8 with mixed signs: kappa_1 = 8 / 0.25 = 32 */
  const double d[9] = {1, -2, 0.25, 4, -8, 0.5, -1, 3, 2};
  for (size_t k = 0; k < n; ++k) F.a[k * n + k] = d[k];
  factorise(&F);
  assert_true(fabs(our_rcond(&F) - 1.0 / 32) <= 1e-15);
}

static void block_inverse_is_inverse(void **state) {
  (void)state;
  sfdopt_rng r;
  sfdopt_rng_seed(&r, 5);
  static factor F;
  random_symmetric(&F, 40, &r, 1);
  factorise(&F);
  double g[NMAX], h[NMAX];
  sfdopt_rbf_ldlt_dinv(F.f, F.n, F.e, F.ipiv, g, h);
  const size_t n = F.n;
  for (size_t k = 0; k < n;) {
    const double a = F.f[k * n + k];
    if (F.ipiv[k] > 0) {
      assert_true(fabs(a * g[k] - 1) <= 1e-13);
      ++k;
    } else { /* D block [a t; t c] times [g_k h_k; h_k g_k+1] = I */
      const double t = F.e[k], c = F.f[(k + 1) * n + k + 1];
      assert_true(fabs(a * g[k] + t * h[k] - 1) <= 1e-12);
      assert_true(fabs(a * h[k] + t * g[k + 1]) <= 1e-12);
      assert_true(fabs(t * g[k] + c * h[k]) <= 1e-12);
      assert_true(fabs(t * h[k] + c * g[k + 1] - 1) <= 1e-12);
      assert_true(h[k + 1] == 0);
      k += 2;
    }
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(rcond_matches_dsycon_3),
      cmocka_unit_test(rcond_exact_for_diagonal),
      cmocka_unit_test(block_inverse_is_inverse),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
