/* Hertzian ball bearing (eq. 15) against hand-derived values. */
#include "rotorsfd/bearing.h"
#include "rotorsfd/status.h"
#include "test_util.h"

static int setup(void **state) {
  rsfd_bearing *b;
  assert_int_equal(rsfd_bearing_create(&b), RSFD_OK);
  *state = b;
  return 0;
}
static int teardown(void **state) {
  rsfd_bearing_destroy(*state);
  return 0;
}

/* One ball at theta = 0 pressed by d beyond the clearance carries Cb d^1.5,
 * pushing the inner ring back. */
static void single_ball_hertz(void **state) {
  rsfd_bearing *b = *state;
  assert_int_equal(rsfd_bearing_set(b, RSFD_BEARING_BALLS, 1), RSFD_OK);
  const double cb = 5e9, gamma = 3e-6;
  const double d[] = {1e-9, 1e-7, 2.5e-6, 1e-5};
  for (int i = 0; i < 4; ++i) {
    /* the deflection of the double x actually passed (x - gamma is exact
     * near gamma by Sterbenz's lemma, rounded once beyond) */
    double f[2], x = gamma + d[i], delta = x - gamma;
    assert_int_equal(rsfd_bearing_force(b, x, 0, 0, f), RSFD_OK);
    assert_close(f[0], -cb * pow(delta, 1.5), 1e-14, 0);
    assert_close(f[0], -cb * pow(d[i], 1.5), 1e-6, 0);
    assert_true(f[1] == 0);
  }
  /* the ball turns with the cage: at cage angle pi/2 it presses along +y */
  double ratio = 0, f[2];
  assert_int_equal(rsfd_bearing_get_cage_ratio(b, &ratio), RSFD_OK);
  assert_int_equal(rsfd_bearing_force(b, 0, gamma + 1e-6, (TEST_PI / 2) / ratio, f), RSFD_OK);
  assert_close(f[1], -cb * pow(1e-6, 1.5), 1e-12, 0);
  assert_true(fabs(f[0]) < 1e-12 * fabs(f[1]));
  /* contact angle: delta = x cos(alpha) - gamma */
  assert_int_equal(rsfd_bearing_set(b, RSFD_BEARING_CONTACT_ANGLE, 0.3), RSFD_OK);
  assert_int_equal(rsfd_bearing_force(b, 1e-5, 0, 0, f), RSFD_OK);
  assert_close(f[0], -cb * pow(1e-5 * cos(0.3) - gamma, 1.5), 1e-13, 0);
}

/* Inside the clearance no ball is loaded; with zero clearance and four balls
 * a push along x loads only the ball at 0 (the balls at +-90 deg have
 * delta = 0 exactly). */
static void clearance_and_four_balls(void **state) {
  rsfd_bearing *b = *state;
  double f[2];
  assert_int_equal(rsfd_bearing_force(b, 2e-6, -1e-6, 0.7, f), RSFD_OK);
  assert_true(f[0] == 0 && f[1] == 0);
  assert_int_equal(rsfd_bearing_set(b, RSFD_BEARING_BALLS, 4), RSFD_OK);
  assert_int_equal(rsfd_bearing_set(b, RSFD_BEARING_CLEARANCE, 0), RSFD_OK);
  assert_int_equal(rsfd_bearing_force(b, 4e-6, 0, 0, f), RSFD_OK);
  assert_close(f[0], -5e9 * pow(4e-6, 1.5), 1e-12, 0);
  assert_true(fabs(f[1]) < 1e-12 * fabs(f[0]));
  /* a push along the diagonal between two balls loads both equally:
   * delta = d cos 45 for each, F = 2 Cb delta^1.5 cos 45 along the push */
  const double d = 4e-6, h = sqrt(0.5);
  assert_int_equal(rsfd_bearing_force(b, d * h, d * h, 0, f), RSFD_OK);
  double fmag = 2 * 5e9 * pow(d * h, 1.5) * h;
  assert_close(f[0], -fmag * h, 1e-12, 0);
  assert_close(f[1], -fmag * h, 1e-12, 0);
}

/* The ball pattern repeats when the cage has turned by 2 pi / n: the force is
 * periodic at the VC frequency n omega Ri / (Ri + Ro), and not at half of it. */
static void periodic_at_vc_frequency(void **state) {
  rsfd_bearing *b = *state;
  const double omega = 1000.0;
  double fvc = 0;
  assert_int_equal(rsfd_bearing_get_vc_frequency(b, omega, &fvc), RSFD_OK);
  assert_close(fvc, 2.8 * omega, 1e-15, 0);
  const double tvc = 2 * TEST_PI / fvc;
  const double x = 8e-6, y = -5e-6;
  double dmax = 0, fscale = 0;
  for (double t = 0; t < 3 * tvc; t += tvc / 17) {
    double f0[2], f1[2], fh[2];
    rsfd_bearing_force(b, x, y, omega * t, f0);
    rsfd_bearing_force(b, x, y, omega * (t + tvc), f1);
    rsfd_bearing_force(b, x, y, omega * (t + 0.5 * tvc), fh);
    assert_close(f1[0], f0[0], 1e-11, fabs(f0[1]));
    assert_close(f1[1], f0[1], 1e-11, fabs(f0[0]));
    dmax = fmax(dmax, fabs(fh[0] - f0[0]) + fabs(fh[1] - f0[1]));
    fscale = fmax(fscale, fabs(f0[0]) + fabs(f0[1]));
  }
  assert_true(dmax > 1e-3 * fscale); /* the force does vary within a VC period */
}

/* The Jacobian agrees with central differences of the force. */
static void jacobian_matches_differences(void **state) {
  rsfd_bearing *b = *state;
  const double x = 9e-6, y = 4e-6, ang = 0.37, h = 1e-10;
  double f[2], j[4], fp[2], fm[2];
  assert_int_equal(rsfd_bearing_force_jacobian(b, x, y, ang, f, j), RSFD_OK);
  rsfd_bearing_force(b, x + h, y, ang, fp);
  rsfd_bearing_force(b, x - h, y, ang, fm);
  assert_close(j[0], (fp[0] - fm[0]) / (2 * h), 1e-5, 0);
  assert_close(j[2], (fp[1] - fm[1]) / (2 * h), 1e-5, fabs(j[0]));
  rsfd_bearing_force(b, x, y + h, ang, fp);
  rsfd_bearing_force(b, x, y - h, ang, fm);
  assert_close(j[1], (fp[0] - fm[0]) / (2 * h), 1e-5, fabs(j[0]));
  assert_close(j[3], (fp[1] - fm[1]) / (2 * h), 1e-5, 0);
  assert_true(j[1] == j[2]);
}

static void bad_parameters_rejected(void **state) {
  rsfd_bearing *b = *state;
  assert_int_equal(rsfd_bearing_set(b, RSFD_BEARING_BALLS, 0), RSFD_EINVAL);
  assert_contains(rsfd_bearing_errmsg(b), "RSFD_BEARING_BALLS");
  assert_int_equal(rsfd_bearing_set(b, RSFD_BEARING_BALLS, 7.5), RSFD_EINVAL);
  assert_contains(rsfd_bearing_errmsg(b), "not an integer");
  assert_int_equal(rsfd_bearing_set(b, RSFD_BEARING_CB, -5e9), RSFD_EINVAL);
  assert_contains(rsfd_bearing_errmsg(b), "RSFD_BEARING_CB");
  assert_int_equal(rsfd_bearing_set(b, RSFD_BEARING_CLEARANCE, NAN), RSFD_EINVAL);
  assert_contains(rsfd_bearing_errmsg(b), "RSFD_BEARING_CLEARANCE");
  assert_int_equal(rsfd_bearing_set(b, RSFD_BEARING_R_INNER, 0), RSFD_EINVAL);
  assert_contains(rsfd_bearing_errmsg(b), "RSFD_BEARING_R_INNER");
  double n;
  assert_int_equal(rsfd_bearing_get(b, RSFD_BEARING_BALLS, &n), RSFD_OK);
  assert_true(n == 7);
  double f[2] = {1, 2};
  assert_int_equal(rsfd_bearing_force(b, NAN, 0, 0, f), RSFD_ENONFINITE);
  assert_true(f[0] == 1 && f[1] == 2);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test_setup_teardown(single_ball_hertz, setup, teardown),
      cmocka_unit_test_setup_teardown(clearance_and_four_balls, setup, teardown),
      cmocka_unit_test_setup_teardown(periodic_at_vc_frequency, setup, teardown),
      cmocka_unit_test_setup_teardown(jacobian_matches_differences, setup, teardown),
      cmocka_unit_test_setup_teardown(bad_parameters_rejected, setup, teardown),
  };
  return cmocka_run_group_tests_name("bearing", tests, NULL, NULL);
}
