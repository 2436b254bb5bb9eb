/* The space-filling criteria (sfdopt_lhs_min_distance, sfdopt_lhs_phi_p)
 * against hand-computed values (Morris & Mitchell 1995, eq. 4). */
#include <float.h>

#include "rotorsfd/sfdopt/lhs.h"
#include "test_util.h"

/* (0,0), (1,0), (0,2): distances 1, 2, sqrt 5. */
static const double tri[] = {0, 0, 1, 0, 0, 2};

static void hand_values(void **state) {
  (void)state;
  double v;
  assert_int_equal(sfdopt_lhs_min_distance(3, 2, tri, &v), SFDOPT_OK);
  assert_true(v == 1.0);
  assert_int_equal(sfdopt_lhs_phi_p(3, 2, tri, 1, &v), SFDOPT_OK);
  assert_close(v, 1.0 + 0.5 + 1.0 / sqrt(5.0), 1e-15, 0);
  assert_int_equal(sfdopt_lhs_phi_p(3, 2, tri, 2, &v), SFDOPT_OK);
  assert_close(v, sqrt(1.0 + 0.25 + 0.2), 1e-15, 0);
  /* p = 50: 1 + 2^-50 + 5^-25 to the power 1/50 */
  assert_int_equal(sfdopt_lhs_phi_p(3, 2, tri, 50, &v), SFDOPT_OK);
  assert_close(v, pow(1.0 + pow(2.0, -50) + pow(5.0, -25), 0.02), 1e-15, 0);
  /* A 4-point centred LHS in 2-D, strata (0,1), (1,3), (2,0), (3,2); squared
   * distances in units of 1/16, by pair: (0,1) 1+4 = 5, (0,2) 4+1 = 5,
   * (0,3) 9+1 = 10, (1,2) 1+9 = 10, (1,3) 4+1 = 5, (2,3) 1+4 = 5: d_min =
   * sqrt(5)/4, phi_2 = sqrt(4 * 16/5 + 2 * 16/10) = 4. */
  const double lhs4[] = {0.125, 0.375, 0.375, 0.875, 0.625, 0.125, 0.875, 0.625};
  assert_int_equal(sfdopt_lhs_min_distance(4, 2, lhs4, &v), SFDOPT_OK);
  assert_close(v, sqrt(5.0) / 4, 1e-15, 0);
  assert_int_equal(sfdopt_lhs_phi_p(4, 2, lhs4, 2, &v), SFDOPT_OK);
  assert_close(v, 4.0, 1e-15, 0);
}

/* Scaling the design by s scales phi_p by 1/s: with s = 1e-100 and p = 50
 * the plain sum would overflow (1e5000), with s = 1e100 underflow. */
static void no_overflow_at_large_p(void **state) {
  (void)state;
  const double want = pow(1.0 + pow(2.0, -50) + pow(5.0, -25), 0.02);
  for (int e = -1; e <= 1; e += 2) {
    double x[6], v;
    const double s = pow(10.0, 100.0 * e);
    for (int i = 0; i < 6; ++i) x[i] = tri[i] * s;
    assert_int_equal(sfdopt_lhs_phi_p(3, 2, x, 50, &v), SFDOPT_OK);
    assert_close(v, want / s, 1e-14, 0);
    assert_int_equal(sfdopt_lhs_phi_p(3, 2, x, 1000, &v), SFDOPT_OK);
    assert_close(v, 1.0 / s, 1e-14, 0);
  }
}

static void degenerate_designs(void **state) {
  (void)state;
  double v;
  const double one[] = {0.3, 0.7};
  assert_int_equal(sfdopt_lhs_min_distance(1, 2, one, &v), SFDOPT_OK);
  assert_true(isinf(v) && v > 0);
  assert_int_equal(sfdopt_lhs_phi_p(1, 2, one, 50, &v), SFDOPT_OK);
  assert_true(v == 0);
  const double same[] = {0.3, 0.7, 0.1, 0.1, 0.3, 0.7};
  assert_int_equal(sfdopt_lhs_min_distance(3, 2, same, &v), SFDOPT_OK);
  assert_true(v == 0);
  assert_int_equal(sfdopt_lhs_phi_p(3, 2, same, 50, &v), SFDOPT_OK);
  assert_true(isinf(v));
}

static void bad_input(void **state) {
  (void)state;
  double v = 42;
  assert_int_equal(sfdopt_lhs_min_distance(0, 2, tri, &v), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_lhs_min_distance(3, 0, tri, &v), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_lhs_min_distance(3, 2, NULL, &v), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_lhs_min_distance(3, 2, tri, NULL), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_lhs_phi_p(3, 2, tri, 0, &v), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_lhs_phi_p(3, 2, tri, -1, &v), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_lhs_phi_p(3, 2, tri, NAN, &v), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_lhs_phi_p(3, 2, tri, INFINITY, &v), SFDOPT_EINVAL);
  const double nan_x[] = {0, 0, NAN, 0, 0, 2}, inf_x[] = {0, 0, 1, INFINITY, 0, 2};
  assert_int_equal(sfdopt_lhs_min_distance(3, 2, nan_x, &v), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_lhs_phi_p(3, 2, inf_x, 2, &v), SFDOPT_EINVAL);
  /* n x d wrapping around to 0 */
  assert_int_equal(sfdopt_lhs_min_distance(SIZE_MAX / 2 + 1, 2, tri, &v), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_lhs_phi_p(SIZE_MAX / 2 + 1, 2, tri, 2, &v), SFDOPT_EINVAL);
  /* finite points whose every squared distance overflows (4e400): neither
   * "one point" (+inf, 0) nor a number */
  const double far[] = {-1e200, 1e200};
  assert_int_equal(sfdopt_lhs_min_distance(2, 1, far, &v), SFDOPT_ENONFINITE);
  assert_int_equal(sfdopt_lhs_phi_p(2, 1, far, 50, &v), SFDOPT_ENONFINITE);
  assert_true(v == 42); /* untouched on failure */
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(hand_values),
      cmocka_unit_test(no_overflow_at_large_p),
      cmocka_unit_test(degenerate_designs),
      cmocka_unit_test(bad_input),
  };
  return cmocka_run_group_tests_name("sfdopt_lhs_criteria", tests, NULL, NULL);
}
