/* Optimal Latin hypercubes against the peers' figures and their random
 * starts (the 2-D optima: test_sfdopt_lhs_optimal_2d.c). */
#include <stdlib.h>

#include "rotorsfd/sfdopt/lhs.h"
#include "test_util.h"

static double median3(const double *v) {
  double lo = fmin(v[0], fmin(v[1], v[2])), hi = fmax(v[0], fmax(v[1], v[2]));
  return v[0] + v[1] + v[2] - lo - hi;
}

/* 80 x 3, the project's small case: the median over 3 seeds (the benchmark
 * takes 5; 3 keep the sanitizer build fast) of d_min clears
 * the project's bar 0.18 (docs/sfdopt-lhs.md) and the best peer measured in the same setting
 * (R lhs::maximinLHS 0.127, scipy random-cd 0.081, a Python ESE 0.182;
 * examples/peers/lhs-compare.sh), and every search improves on its start in
 * both criteria. */
static void issue_case_80x3(void **state) {
  (void)state;
  const size_t n = 80, d = 3;
  double *x = malloc(n * d * sizeof *x), dm[3];
  sfdopt_lhs *h;
  assert_int_equal(sfdopt_lhs_create(&h, n, d), SFDOPT_OK);
  for (int s = 0; s < 3; ++s) {
    sfdopt_lhs_set_seed(h, (uint64_t)s + 1);
    assert_int_equal(sfdopt_lhs_generate(h, x), SFDOPT_OK);
    double d0, p0, p1;
    sfdopt_lhs_result(h, SFDOPT_LHS_RESULT_MIN_DISTANCE, &dm[s]);
    sfdopt_lhs_result(h, SFDOPT_LHS_RESULT_START_MIN_DISTANCE, &d0);
    sfdopt_lhs_result(h, SFDOPT_LHS_RESULT_PHI_P, &p1);
    sfdopt_lhs_result(h, SFDOPT_LHS_RESULT_START_PHI_P, &p0);
    assert_true(dm[s] > d0);
    assert_true(p1 < p0);
  }
  double med = median3(dm);
  if (!(med >= 0.182)) fail_msg("median d_min %.4f < 0.182", med);
  sfdopt_lhs_destroy(h);
  free(x);
}

/* The phi_p criterion reaches a phi_p no worse than the maximin run's design
 * (it keeps the design of smallest phi_p met, the maximin run keeps another
 * of the same search); the maximin run's d_min is no worse than phi_p's. */
static void criteria_keep_what_they_say(void **state) {
  (void)state;
  const size_t n = 20, d = 3;
  double x[20 * 3], dmin[2], phi[2];
  for (int k = 0; k < 2; ++k) {
    sfdopt_lhs *h;
    assert_int_equal(sfdopt_lhs_create(&h, n, d), SFDOPT_OK);
    assert_int_equal(sfdopt_lhs_set(h, SFDOPT_LHS_CRITERION,
                                    k ? SFDOPT_LHS_CRITERION_PHI_P : SFDOPT_LHS_CRITERION_MAXIMIN),
                     SFDOPT_OK);
    assert_int_equal(sfdopt_lhs_set(h, SFDOPT_LHS_OUTER_ITERATIONS, 10), SFDOPT_OK);
    assert_int_equal(sfdopt_lhs_generate(h, x), SFDOPT_OK);
    sfdopt_lhs_result(h, SFDOPT_LHS_RESULT_MIN_DISTANCE, &dmin[k]);
    sfdopt_lhs_result(h, SFDOPT_LHS_RESULT_PHI_P, &phi[k]);
    sfdopt_lhs_destroy(h);
  }
  assert_true(phi[1] <= phi[0]);
  assert_true(dmin[0] >= dmin[1]);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(issue_case_80x3),
      cmocka_unit_test(criteria_keep_what_they_say),
  };
  return cmocka_run_group_tests_name("sfdopt_lhs_optimal", tests, NULL, NULL);
}
