/* The GP gives the same bits on any OpenBLAS thread count up to
 * SFDOPT_GP_UNTHREADED_N points (docs/sfdopt-gp.md, "Threads and
 * reproducibility"): the test runs itself with 1 and with 4 threads and
 * compares the children's dumps of every kernel's fitted hyperparameters,
 * log-likelihoods, LOO errors, predictions, variances and gradients, as
 * hexadecimal bits; 80 points in 3-D (the study's size) and 160 (with its
 * infill budget spent). */
#define _POSIX_C_SOURCE 200809L /* fork, pipe, execl, setenv, waitpid */
#include "gp/gp_internal.h"
#include "test_rerun.h"

enum { D = 3, M = 2, PROBES = 8 };

static const char *self;

static void point(int i, double *x) {
  static const double alpha[D] = {0.7548776662466927, 0.5698402909980532, 0.4142135623730950};
  for (int k = 0; k < D; ++k) x[k] = fmod(0.5 + (i + 1) * alpha[k], 1.0);
}

static void dump_one(FILE *f, int n, int kernel, int starts) {
  double *x = malloc((size_t)n * D * sizeof(double)), *y = malloc((size_t)n * M * sizeof(double));
  double *e = malloc((size_t)n * M * sizeof(double));
  assert_non_null(x);
  assert_non_null(y);
  assert_non_null(e);
  for (int i = 0; i < n; ++i) {
    double *xi = x + i * D;
    point(i, xi);
    y[i * M] = log(1e-5 / (0.05 + (xi[0] - 0.4) * (xi[0] - 0.4)) + xi[1] * xi[2]);
    y[i * M + 1] = atan2(xi[0] - 0.3, 0.1 + xi[1]) + 0.2 * xi[2];
  }
  sfdopt_gp *h;
  assert_int_equal(sfdopt_gp_create(&h, D, M), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set(h, SFDOPT_GP_KERNEL, kernel), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set(h, SFDOPT_GP_STARTS, starts), SFDOPT_OK);
  int st = sfdopt_gp_fit(h, (size_t)n, x, y);
  fprintf(f, "n %d kernel %d status %d\n", n, kernel, st);
  if (st == SFDOPT_OK) {
    for (size_t j = 0; j < M; ++j) {
      double l[D], v[3];
      assert_int_equal(sfdopt_gp_get_hyperparameters(h, j, l, &v[0], &v[1]), SFDOPT_OK);
      assert_int_equal(sfdopt_gp_get_log_likelihood(h, j, &v[2]), SFDOPT_OK);
      test_print_bits(f, l, D);
      test_print_bits(f, v, 3);
    }
    assert_int_equal(sfdopt_gp_loo_errors(h, e), SFDOPT_OK);
    test_print_bits(f, e, (size_t)n * M);
    for (int i = 0; i < PROBES; ++i) {
      double p[D], mv[M], vv[M], gm[D * M], gv[D * M];
      point(n + 7 * i, p);
      assert_int_equal(sfdopt_gp_predict(h, p, mv, vv), SFDOPT_OK);
      assert_int_equal(sfdopt_gp_gradient(h, p, gm, gv), SFDOPT_OK);
      test_print_bits(f, mv, M);
      test_print_bits(f, vv, M);
      test_print_bits(f, gm, D * M);
      test_print_bits(f, gv, D * M);
    }
  }
  sfdopt_gp_destroy(h);
  free(x);
  free(y);
  free(e);
}

static void dump(FILE *f) {
  for (int kernel = 1; kernel <= 3; ++kernel) dump_one(f, 80, kernel, 4);
  dump_one(f, 160, SFDOPT_GP_MATERN52, 2);
}

static void same_bits_on_1_and_4_threads(void **state) {
  (void)state;
  char *one, *four;
  test_rerun(self, "OPENBLAS_NUM_THREADS", "1", &one);
  test_rerun(self, "OPENBLAS_NUM_THREADS", "4", &four);
  for (int kernel = 1; kernel <= 3; ++kernel) {
    char line[48];
    snprintf(line, sizeof line, "n 80 kernel %d status 0\n", kernel);
    assert_non_null(strstr(one, line));
  }
  assert_non_null(strstr(one, "n 160 kernel 3 status 0\n"));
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
