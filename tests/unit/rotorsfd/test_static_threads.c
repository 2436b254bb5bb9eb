/* The static solve gives the same bits on any OpenBLAS thread count
 * (static_solve.c, lu_solve: OpenBLAS 0.3.21's dgesv split even a 20 x 20
 * solve between threads). OpenBLAS reads OPENBLAS_NUM_THREADS when it is
 * loaded, so the test runs itself with 1 and with 4 threads and compares the
 * equilibria of a dense 32-dof model and of the three reference states, as
 * hexadecimal bits. */
#define _POSIX_C_SOURCE 200809L /* fork, pipe, execl, setenv, waitpid */
#include <math.h>

#include "rotorsfd/model.h"
#include "rotorsfd/reference.h"
#include "rotorsfd/status.h"
#include "test_rerun.h"

static const char *self;

/* 16 stations, a spring of its own stiffness between every two of them and
 * the first and last to ground: a dense 32 x 32 stiffness (the threaded and
 * the one-thread LU round a sparse one alike: its products are mostly 0). */
static void dense(FILE *f) {
  enum { S = 16 };
  rsfd_model *m;
  double q[2 * S];
  assert_int_equal(rsfd_model_create(&m), RSFD_OK);
  assert_int_equal(rsfd_model_set(m, RSFD_MODEL_GRAVITY, 9.81), RSFD_OK);
  for (int i = 0; i < S; ++i) {
    assert_int_equal(rsfd_model_add_station(m, 1.0 + 0.37 * i, 0.0, NULL), RSFD_OK);
    assert_int_equal(rsfd_model_add_force(m, i, 3.0 * sin(i + 1.0), 0.0), RSFD_OK);
  }
  assert_int_equal(rsfd_model_add_spring(m, 0, RSFD_GROUND, 3.3e6, 0.0, NULL), RSFD_OK);
  assert_int_equal(rsfd_model_add_spring(m, S - 1, RSFD_GROUND, 1.7e6, 0.0, NULL), RSFD_OK);
  for (int i = 1; i < S; ++i)
    for (int j = 0; j < i; ++j)
      assert_int_equal(
          rsfd_model_add_spring(m, i, j, 1e6 * (1.0 + 0.61 * ((i * 7 + j) % 5)), 0.0, NULL),
          RSFD_OK);
  assert_int_equal(rsfd_model_solve_static(m), RSFD_OK);
  assert_int_equal(rsfd_model_get_static(m, q, 2 * S), RSFD_OK);
  test_print_bits(f, q, 2 * S);
  rsfd_model_destroy(m);
}

static void dump(FILE *f) {
  dense(f);
  static const rsfd_reference_state states[] = {
      RSFD_STATE_NORMAL, RSFD_STATE_MISALIGNMENT, RSFD_STATE_MISALIGNMENT_RUBBING};
  for (size_t s = 0; s < sizeof states / sizeof states[0]; ++s) {
    rsfd_model *m;
    double q[20], p[4];
    assert_int_equal(rsfd_reference_create(&m, states[s], NULL), RSFD_OK);
    assert_int_equal(rsfd_model_solve_static(m), RSFD_OK);
    assert_int_equal(rsfd_model_get_static(m, q, 20), RSFD_OK);
    rsfd_model_get_preload(m, 8, p);
    rsfd_model_get_preload(m, 9, p + 2);
    test_print_bits(f, q, 20);
    test_print_bits(f, p, 4);
    rsfd_model_destroy(m);
  }
}

static void same_bits_on_1_and_4_threads(void **state) {
  (void)state;
  char *one, *four;
  test_rerun(self, "OPENBLAS_NUM_THREADS", "1", &one);
  test_rerun(self, "OPENBLAS_NUM_THREADS", "4", &four);
  assert_true(strlen(one) > (32 + 3 * 24) * 16);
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
