/* Coulomb rub-impact (eqs. 3–4) against hand values. */
#include "rotorsfd/rub.h"
#include "rotorsfd/status.h"
#include "test_util.h"

static int setup(void **state) {
  rsfd_rub *r;
  assert_int_equal(rsfd_rub_create(&r), RSFD_OK);
  *state = r;
  return 0;
}
static int teardown(void **state) {
  rsfd_rub_destroy(*state);
  return 0;
}

static void zero_inside_gap(void **state) {
  rsfd_rub *r = *state;
  double f[2];
  for (double a = 0; a < 7; a += 0.3) {
    assert_int_equal(rsfd_rub_force(r, 0.999e-5 * cos(a), 0.999e-5 * sin(a), f), RSFD_OK);
    assert_true(f[0] == 0 && f[1] == 0);
  }
  assert_int_equal(rsfd_rub_force(r, 0, 0, f), RSFD_OK);
  assert_true(f[0] == 0 && f[1] == 0);
}

/* At e = delta the force is zero and grows linearly beyond: continuous. */
static void continuous_at_contact(void **state) {
  rsfd_rub *r = *state;
  double f[2];
  const double a = 0.9, delta = 1e-5;
  assert_int_equal(rsfd_rub_force(r, delta * cos(a), delta * sin(a), f), RSFD_OK);
  assert_true(fabs(f[0]) < 1e-9 && fabs(f[1]) < 1e-9);
  const double h = 1e-12 * delta;
  assert_int_equal(rsfd_rub_force(r, (delta + h) * cos(a), (delta + h) * sin(a), f), RSFD_OK);
  assert_true(hypot(f[0], f[1]) < 5e7 * h * 1.01 + 1e-9);
}

/* e = 2e-5 on +x: FN = ks (e - delta) = 500 N towards the centre, friction
 * f FN = 50 N along -y (against the counter-clockwise surface speed). */
static void hand_value(void **state) {
  rsfd_rub *r = *state;
  double f[2];
  assert_int_equal(rsfd_rub_force(r, 2e-5, 0, f), RSFD_OK);
  assert_close(f[0], -500.0, 1e-12, 0);
  assert_close(f[1], -50.0, 1e-12, 0);
  /* on +y: normal along -y, friction along +x */
  assert_int_equal(rsfd_rub_force(r, 0, 3e-5, f), RSFD_OK);
  assert_close(f[0], 100.0, 1e-12, 0);
  assert_close(f[1], -1000.0, 1e-12, 0);
}

static void bad_parameters_rejected(void **state) {
  rsfd_rub *r = *state;
  assert_int_equal(rsfd_rub_set(r, RSFD_RUB_STIFFNESS, -1), RSFD_EINVAL);
  assert_contains(rsfd_rub_errmsg(r), "RSFD_RUB_STIFFNESS");
  assert_contains(rsfd_rub_errmsg(r), "= -1, must be >= 0");
  assert_int_equal(rsfd_rub_set(r, RSFD_RUB_GAP, 0), RSFD_EINVAL);
  assert_contains(rsfd_rub_errmsg(r), "RSFD_RUB_GAP");
  assert_int_equal(rsfd_rub_set(r, RSFD_RUB_FRICTION, NAN), RSFD_EINVAL);
  assert_contains(rsfd_rub_errmsg(r), "RSFD_RUB_FRICTION");
  double ks;
  rsfd_rub_get(r, RSFD_RUB_STIFFNESS, &ks);
  assert_true(ks == 5e7);
  double f[2] = {3, 4};
  assert_int_equal(rsfd_rub_force(r, INFINITY, 0, f), RSFD_ENONFINITE);
  assert_true(f[0] == 3 && f[1] == 4);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test_setup_teardown(zero_inside_gap, setup, teardown),
      cmocka_unit_test_setup_teardown(continuous_at_contact, setup, teardown),
      cmocka_unit_test_setup_teardown(hand_value, setup, teardown),
      cmocka_unit_test_setup_teardown(bad_parameters_rejected, setup, teardown),
  };
  return cmocka_run_group_tests_name("rub", tests, NULL, NULL);
}
