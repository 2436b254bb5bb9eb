/* The RBF surrogate gives the same bits on any OpenBLAS thread count for the
 * study's size (80 points in 3-D, a linear tail: 84 rows, below
 * SFDOPT_RBF_UNTHREADED_N; docs/sfdopt-rbf.md, "Threads and
 * reproducibility"). OpenBLAS reads OPENBLAS_NUM_THREADS when it is loaded,
 * so the test runs itself twice, with 1 and with 4 threads, and compares the
 * children's dumps of every kernel's epsilon, coefficients, leave-one-out
 * errors, predictions and gradients, as hexadecimal bits. */
#define _POSIX_C_SOURCE 200809L /* fork, pipe, execl, setenv, waitpid */
#include "rbf/rbf_internal.h"
#include "test_rerun.h"

enum { N = 80, D = 3, M = 2, PROBES = 16 };

static const char *self;

/* Weyl sequence points in the unit cube, a mode-like peak and a smooth phase. */
static void point(int i, double *x) {
  static const double alpha[D] = {0.7548776662466927, 0.5698402909980532, 0.4142135623730950};
  for (int k = 0; k < D; ++k) x[k] = fmod(0.5 + (i + 1) * alpha[k], 1.0);
}

static void dump(FILE *f) {
  static const double lo[D] = {0, 0, 0}, hi[D] = {1, 1, 1};
  double x[N * D], y[N * M], e[N * M], p[D], v[M], g[M * D];
  for (int i = 0; i < N; ++i) {
    double *xi = x + i * D;
    point(i, xi);
    y[i * M] = log(1e-5 / (0.05 + (xi[0] - 0.4) * (xi[0] - 0.4)) + xi[1] * xi[2]);
    y[i * M + 1] = atan2(xi[0] - 0.3, 0.1 + xi[1]) + 0.2 * xi[2];
  }
  for (int kernel = 1; kernel <= 6; ++kernel) {
    sfdopt_rbf *h;
    double eps = 0;
    assert_int_equal(sfdopt_rbf_create(&h, D, M), SFDOPT_OK);
    assert_int_equal(sfdopt_rbf_set(h, SFDOPT_RBF_KERNEL, kernel), SFDOPT_OK);
    assert_int_equal(sfdopt_rbf_set(h, SFDOPT_RBF_DEGREE, 1), SFDOPT_OK);
    assert_int_equal(sfdopt_rbf_set_bounds(h, lo, hi), SFDOPT_OK);
    int st = sfdopt_rbf_select_epsilon(h, N, x, y, &eps, NULL);
    fprintf(f, "kernel %d status %d\n", kernel, st);
    if (st == SFDOPT_OK) {
      assert_int_equal(h->model.n + h->model.q, N + 1 + D);
      test_print_bits(f, &eps, 1);
      test_print_bits(f, h->model.coef, (N + 1 + D) * M);
      assert_int_equal(sfdopt_rbf_loo_errors(h, e), SFDOPT_OK);
      test_print_bits(f, e, N * M);
      for (int i = 0; i < PROBES; ++i) {
        point(N + 7 * i, p);
        assert_int_equal(sfdopt_rbf_predict(h, p, v), SFDOPT_OK);
        assert_int_equal(sfdopt_rbf_gradient(h, p, g), SFDOPT_OK);
        test_print_bits(f, v, M);
        test_print_bits(f, g, M * D);
      }
    }
    sfdopt_rbf_destroy(h);
  }
}

static void same_bits_on_1_and_4_threads(void **state) {
  (void)state;
  char *one, *four;
  test_rerun(self, "OPENBLAS_NUM_THREADS", "1", &one);
  test_rerun(self, "OPENBLAS_NUM_THREADS", "4", &four);
  /* every kernel fitted: the comparison covers all six */
  for (int kernel = 1; kernel <= 6; ++kernel) {
    char line[32];
    snprintf(line, sizeof line, "kernel %d status 0\n", kernel);
    assert_non_null(strstr(one, line));
  }
  test_rerun_same(one, four, "OpenBLAS on 1 and on 4 threads");
  free(one);
  free(four);
}

int main(int argc, char **argv) {
  const int dumped = test_rerun_dump_mode(argc, argv, dump);
  if (dumped >= 0) return dumped;
  self = argv[0];
  const struct CMUnitTest tests[] = {cmocka_unit_test(same_bits_on_1_and_4_threads)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
