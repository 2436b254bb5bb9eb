/* Kinematic 2X misalignment force against hand values. */
#include "rotorsfd/misalign2x.h"
#include "rotorsfd/status.h"
#include "test_util.h"

static void hand_values(void **state) {
  (void)state;
  rsfd_misalign2x *m;
  assert_int_equal(rsfd_misalign2x_create(&m), RSFD_OK);
  /* dE = dY / 2 = 1.5e-4 m; 2 m dE omega^2 = 300 N at 1000 rad/s */
  double de = 0;
  assert_int_equal(rsfd_misalign2x_get_radius(m, &de), RSFD_OK);
  assert_close(de, 1.5e-4, 1e-15, 0);
  double f[2];
  assert_int_equal(rsfd_misalign2x_force(m, TEST_PI / 4, 1000.0, f), RSFD_OK);
  assert_close(f[0], -300.0, 1e-14, 0);
  assert_true(fabs(f[1]) < 1e-12);
  assert_int_equal(rsfd_misalign2x_force(m, 0.0, 1000.0, f), RSFD_OK);
  assert_true(f[0] == 0);
  assert_close(f[1], -300.0, 1e-14, 0);
  /* the force repeats every half revolution: a pure 2X excitation */
  double g[2];
  rsfd_misalign2x_force(m, 0.3 + TEST_PI, 1000.0, g);
  rsfd_misalign2x_force(m, 0.3, 1000.0, f);
  assert_close(g[0], f[0], 1e-12, 0);
  assert_close(g[1], f[1], 1e-12, 0);
  /* angular part: dE = dY/2 + (dL/2) tan(da/2) */
  assert_int_equal(rsfd_misalign2x_set(m, RSFD_MISALIGN2X_ANGULAR, 0.01), RSFD_OK);
  assert_int_equal(rsfd_misalign2x_get_radius(m, &de), RSFD_OK);
  assert_close(de, 1.5e-4 + 0.05 * tan(0.005), 1e-15, 0);
  assert_int_equal(rsfd_misalign2x_set(m, RSFD_MISALIGN2X_MASS, -1), RSFD_EINVAL);
  assert_contains(rsfd_misalign2x_errmsg(m), "RSFD_MISALIGN2X_MASS");
  assert_int_equal(rsfd_misalign2x_set(m, RSFD_MISALIGN2X_ANGULAR, 2.0), RSFD_EINVAL);
  assert_contains(rsfd_misalign2x_errmsg(m), "RSFD_MISALIGN2X_ANGULAR");
  assert_int_equal(rsfd_misalign2x_force(m, NAN, 1000.0, f), RSFD_ENONFINITE);
  rsfd_misalign2x_destroy(m);
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(hand_values)};
  return cmocka_run_group_tests_name("misalign2x", tests, NULL, NULL);
}
