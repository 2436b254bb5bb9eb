/* The Goldfarb–Idnani QP solver of the SQP (src/sfdopt/sqp/sqp_qp.c) alone:
 * closed-form solutions, the published example of R's quadprog, degenerate
 * and duplicated active constraints, infeasible and dependent systems, and
 * random QPs checked against the KKT conditions (which characterise the
 * optimum of a strictly convex QP). */
#include <lapacke.h>

#include "sqp/sqp_internal.h"
#include "rotorsfd/sfdopt/status.h"
#include "test_util.h"

/* LAPACKE's high-level row-major entry points allocate a transposed copy and
 * fail with LAPACK_TRANSPOSE_MEMORY_ERROR when that allocation fails; the
 * solver must factor in place through the _work variants. These stand-ins
 * take the high-level functions' place at link time (the executable's
 * definitions win over liblapacke's) and fail as LAPACKE does out of
 * memory, so every solve below fails if the solver calls them. */
static int high_level_calls;
lapack_int LAPACKE_dpotrf(int matrix_layout, char uplo, lapack_int n, double *a,
                          lapack_int lda) {
  (void)matrix_layout, (void)uplo, (void)n, (void)a, (void)lda;
  ++high_level_calls;
  return LAPACK_TRANSPOSE_MEMORY_ERROR;
}
lapack_int LAPACKE_dtrtri(int matrix_layout, char uplo, char diag, lapack_int n, double *a,
                          lapack_int lda) {
  (void)matrix_layout, (void)uplo, (void)diag, (void)n, (void)a, (void)lda;
  ++high_level_calls;
  return LAPACK_TRANSPOSE_MEMORY_ERROR;
}

static sfdopt_qp *q;

static int setup(void **state) {
  (void)state;
  q = sfdopt_qp_create(8, 40);
  return q ? 0 : -1;
}
static int teardown(void **state) {
  (void)state;
  sfdopt_qp_destroy(q);
  return high_level_calls == 0 ? 0 : -1;
}

/* G = diag(2, 4), g = (-2, -8): x = -G^-1 g = (1, 2). */
static void unconstrained(void **state) {
  (void)state;
  const double G[4] = {2, 0, 0, 4}, g[2] = {-2, -8};
  double x[2];
  assert_int_equal(sfdopt_qp_solve(q, 2, G, g, 0, 0, NULL, NULL, x, NULL), SFDOPT_OK);
  assert_close(x[0], 1, 1e-14, 1);
  assert_close(x[1], 2, 1e-14, 1);
}

/* min x'x s.t. x1 + x2 - 1 = 0: x = (1/2, 1/2), 2x = u (1, 1) so u = 1. */
static void equality(void **state) {
  (void)state;
  const double G[4] = {2, 0, 0, 2}, g[2] = {0, 0}, A[2] = {1, 1}, b[1] = {-1};
  double x[2], u[1];
  assert_int_equal(sfdopt_qp_solve(q, 2, G, g, 1, 0, A, b, x, u), SFDOPT_OK);
  assert_close(x[0], 0.5, 1e-14, 1);
  assert_close(x[1], 0.5, 1e-14, 1);
  assert_close(u[0], 1, 1e-14, 1);
}

/* The example of R's quadprog::solve.QP (Turlach & Weingessel, after
 * Goldfarb & Idnani): min -(0,5,0)'x + x'x/2 s.t. A'x >= b0 with
 * A = [-4 2 0; -3 1 -2; 0 0 1], b0 = (-8, 2, 0). Published solution
 * (0.4761905, 1.0476190, 2.0952381), multipliers (0, 0.2380952, 2.0952381):
 * exactly (10/21, 22/21, 44/21) and (0, 5/21, 44/21). */
static void quadprog_example(void **state) {
  (void)state;
  const double G[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, g[3] = {0, -5, 0};
  const double A[9] = {-4, -3, 0, 2, 1, 0, 0, -2, 1}, b[3] = {8, -2, 0};
  double x[3], u[3];
  assert_int_equal(sfdopt_qp_solve(q, 3, G, g, 0, 3, A, b, x, u), SFDOPT_OK);
  const double xs[3] = {10.0 / 21, 22.0 / 21, 44.0 / 21}, us[3] = {0, 5.0 / 21, 44.0 / 21};
  for (int i = 0; i < 3; ++i) {
    assert_close(x[i], xs[i], 1e-13, 1);
    assert_close(u[i], us[i], 1e-13, 1);
  }
}

/* min (x1-1)^2 + (x2-1)^2 with x1 <= 0, x2 <= 0, x1 + x2 <= 0, 2x1 + x2 <= 0
 * and x1 <= 0 repeated: four distinct constraints and a duplicate active at
 * the solution (0, 0) of a 2-D problem, the case where primal active-set
 * methods can cycle. The multipliers are not unique; check the KKT
 * conditions instead: G x + g = sum u_i a_i, u >= 0. */
static void degenerate_vertex(void **state) {
  (void)state;
  const double G[4] = {2, 0, 0, 2}, g[2] = {-2, -2};
  const double A[10] = {-1, 0, 0, -1, -1, -1, -2, -1, -1, 0}, b[5] = {0, 0, 0, 0, 0};
  double x[2], u[5];
  assert_int_equal(sfdopt_qp_solve(q, 2, G, g, 0, 5, A, b, x, u), SFDOPT_OK);
  assert_true(fabs(x[0]) < 1e-14 && fabs(x[1]) < 1e-14);
  double r[2] = {G[0] * x[0] + g[0], G[3] * x[1] + g[1]};
  for (int i = 0; i < 5; ++i) {
    assert_true(u[i] >= 0);
    r[0] -= u[i] * A[2 * i];
    r[1] -= u[i] * A[2 * i + 1];
  }
  assert_true(fabs(r[0]) < 1e-13 && fabs(r[1]) < 1e-13);
}

/* A full G = [4 2 1; 2 5 3; 1 3 6] (positive definite) and g = -G (1, 2, 3)':
 * x = (1, 2, 3) exactly, through the in-place column-major factor (whose
 * triangle lies transposed in the row-major array); no allocating LAPACKE
 * call is made. */
static void full_hessian_in_place(void **state) {
  (void)state;
  const double G[9] = {4, 2, 1, 2, 5, 3, 1, 3, 6};
  const double g[3] = {-(4 + 4 + 3), -(2 + 10 + 9), -(1 + 6 + 18)};
  double x[3];
  high_level_calls = 0;
  assert_int_equal(sfdopt_qp_solve(q, 3, G, g, 0, 0, NULL, NULL, x, NULL), SFDOPT_OK);
  assert_int_equal(high_level_calls, 0);
  for (int i = 0; i < 3; ++i) assert_close(x[i], i + 1, 1e-14, 1);
}

/* Scale invariance: min 1e150 x^2 / 2 s.t. x - 1 = 0 (then x - 1 >= 0) is
 * x = 1 with u = 1e150 (G x + g = u a), although the normal's part in the
 * metric of G, |z| = 1e-75, is below any absolute tolerance: with nothing
 * active yet, only the relative dependence test may apply. */
static void tiny_normal_in_metric(void **state) {
  (void)state;
  const double G[1] = {1e150}, g[1] = {0}, A[1] = {1}, b[1] = {-1};
  double x[1], u[1];
  for (size_t n_eq = 0; n_eq < 2; ++n_eq) { /* as an inequality, then an equality */
    assert_int_equal(sfdopt_qp_solve(q, 1, G, g, n_eq, 1 - n_eq, A, b, x, u), SFDOPT_OK);
    assert_close(x[0], 1, 1e-15, 1);
    assert_close(u[0], 1e150, 1e-15, 1);
  }
}

static void infeasible(void **state) {
  (void)state;
  const double G[1] = {1}, g[1] = {0};
  /* x - 1 >= 0 and -x >= 0 */
  const double A[2] = {1, -1}, b[2] = {-1, 0};
  double x[1], u[2];
  assert_int_equal(sfdopt_qp_solve(q, 1, G, g, 0, 2, A, b, x, u), SFDOPT_EINFEASIBLE);
  /* x1 + x2 = 1 and x1 + x2 = 2 */
  const double G2[4] = {1, 0, 0, 1}, g2[2] = {0, 0}, A2[4] = {1, 1, 1, 1}, b2[2] = {-1, -2};
  double x2[2], u2[2];
  assert_int_equal(sfdopt_qp_solve(q, 2, G2, g2, 2, 0, A2, b2, x2, u2), SFDOPT_EINFEASIBLE);
}

/* x1 + x2 = 1 given twice (the second scaled by 2): redundant, consistent. */
static void dependent_equalities(void **state) {
  (void)state;
  const double G[4] = {2, 0, 0, 2}, g[2] = {0, 0}, A[4] = {1, 1, 2, 2}, b[2] = {-1, -2};
  double x[2], u[2];
  assert_int_equal(sfdopt_qp_solve(q, 2, G, g, 2, 0, A, b, x, u), SFDOPT_OK);
  assert_close(x[0], 0.5, 1e-14, 1);
  assert_close(x[1], 0.5, 1e-14, 1);
  /* stationarity: 2 x = u0 (1,1) + u1 (2,2) */
  assert_close(u[0] + 2 * u[1], 1, 1e-14, 1);
}

static void bad_input(void **state) {
  (void)state;
  const double G[4] = {1, 2, 2, 1}, g[2] = {0, 0}; /* indefinite */
  double x[2] = {7, 7};
  assert_int_equal(sfdopt_qp_solve(q, 2, G, g, 0, 0, NULL, NULL, x, NULL), SFDOPT_ELINALG);
  const double Gn[4] = {1, 0, 0, NAN};
  assert_int_equal(sfdopt_qp_solve(q, 2, Gn, g, 0, 0, NULL, NULL, x, NULL), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_qp_solve(q, 9, Gn, g, 0, 0, NULL, NULL, x, NULL), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_qp_solve(q, 0, Gn, g, 0, 0, NULL, NULL, x, NULL), SFDOPT_EINVAL);
}

/* Random strictly convex QPs (n = 6, 2 equalities, 12 inequalities with a
 * known feasible point): the solution must satisfy the KKT conditions. */
static void random_kkt(void **state) {
  (void)state;
  enum { N = 6, ME = 2, MI = 12, M = ME + MI };
  sfdopt_rng r;
  sfdopt_rng_seed(&r, 2024);
  for (int trial = 0; trial < 200; ++trial) {
    double F[N * N], G[N * N], g[N], A[M * N], b[M], x0[N], x[N], u[M];
    for (int i = 0; i < N * N; ++i) F[i] = sfdopt_rng_normal(&r);
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) {
        double s = i == j ? 0.1 : 0;
        for (int k = 0; k < N; ++k) s += F[k * N + i] * F[k * N + j];
        G[i * N + j] = s;
      }
    for (int i = 0; i < N; ++i) {
      g[i] = 3 * sfdopt_rng_normal(&r);
      x0[i] = sfdopt_rng_normal(&r);
    }
    for (int i = 0; i < M; ++i) {
      double ax = 0;
      for (int j = 0; j < N; ++j) ax += (A[i * N + j] = sfdopt_rng_normal(&r)) * x0[j];
      /* x0 satisfies the equalities and the inequalities with slack */
      b[i] = -ax + (i < ME ? 0 : sfdopt_rng_uniform(&r));
    }
    assert_int_equal(sfdopt_qp_solve(q, N, G, g, ME, MI, A, b, x, u), SFDOPT_OK);
    double res[N];
    for (int i = 0; i < N; ++i) {
      res[i] = g[i];
      for (int j = 0; j < N; ++j) res[i] += G[i * N + j] * x[j];
    }
    for (int i = 0; i < M; ++i) {
      double c = b[i];
      for (int j = 0; j < N; ++j) c += A[i * N + j] * x[j];
      if (i < ME) {
        assert_true(fabs(c) < 1e-10);
      } else {
        assert_true(c > -1e-10);       /* primal feasible */
        assert_true(u[i] >= 0);        /* dual feasible */
        assert_true(fabs(u[i] * c) < 1e-9); /* complementary */
      }
      for (int j = 0; j < N; ++j) res[j] -= u[i] * A[i * N + j];
    }
    for (int j = 0; j < N; ++j) assert_true(fabs(res[j]) < 1e-9); /* stationary */
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(unconstrained),        cmocka_unit_test(equality),
      cmocka_unit_test(quadprog_example),     cmocka_unit_test(degenerate_vertex),
      cmocka_unit_test(infeasible),           cmocka_unit_test(dependent_equalities),
      cmocka_unit_test(bad_input),            cmocka_unit_test(random_kkt),
      cmocka_unit_test(full_hessian_in_place), cmocka_unit_test(tiny_normal_in_metric),
  };
  return cmocka_run_group_tests_name("sfdopt_sqp_qp", tests, setup, teardown);
}
