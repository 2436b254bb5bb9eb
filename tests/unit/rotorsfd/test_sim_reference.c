/* The reference model (docs/model.md) in motion: fixed-step RK4 against an
 * adaptive high-order integration, the varying-compliance line of the ball
 * bearings, and the orientation figures of an independent implementation of the same
 * reading (docs/simulation.md, "Figures against an independent implementation"). */
#include <stdlib.h>

#include "rotorsfd/reference.h"
#include "rotorsfd/sim.h"
#include "rotorsfd/status.h"
#include "test_util.h"

static rsfd_sim *reference_run(rsfd_reference_state st, int integrator) {
  rsfd_model *m;
  assert_int_equal(rsfd_reference_create(&m, st, NULL), RSFD_OK);
  rsfd_sim *s;
  assert_int_equal(rsfd_sim_create(&s, m), RSFD_OK);
  rsfd_model_destroy(m);
  rsfd_sim_set(s, RSFD_SIM_INTEGRATOR, integrator);
  if (integrator != RSFD_INTEGRATOR_RK4) {
    rsfd_sim_set(s, RSFD_SIM_RTOL, 1e-10);
    rsfd_sim_set(s, RSFD_SIM_ATOL, 1e-15);
  }
  int rc = rsfd_sim_run(s);
  if (rc != RSFD_OK) fail_msg("%s: %s", rsfd_reference_state_name(st), rsfd_sim_errmsg(s));
  return s;
}

/* RK4 at the default 256 steps per revolution agrees with Prince–Dormand
 * 8(9) at rtol 1e-10 on the 1X, 2X and 3X amplitudes to 1e-5, in every fault
 * state (the project's accuracy requirement; measured worst case 7e-6, the normal
 * state's 3X, see docs/simulation.md). */
static void rk4_agrees_with_adaptive(void **state) {
  (void)state;
  for (int st = RSFD_STATE_NORMAL; st <= RSFD_STATE_MISALIGNMENT_RUBBING; ++st) {
    rsfd_sim *a = reference_run((rsfd_reference_state)st, RSFD_INTEGRATOR_RK4);
    rsfd_sim *b = reference_run((rsfd_reference_state)st, RSFD_INTEGRATOR_RK8PD);
    for (int k = 1; k <= 3; ++k) {
      double ha, hb;
      assert_int_equal(rsfd_sim_harmonic(a, k, RSFD_WINDOW_RECTANGULAR, &ha), RSFD_OK);
      assert_int_equal(rsfd_sim_harmonic(b, k, RSFD_WINDOW_RECTANGULAR, &hb), RSFD_OK);
      print_message("%-20s %dX: rk4 %.10e rk8pd %.10e (%.1e)\n",
                    rsfd_reference_state_name((rsfd_reference_state)st), k, ha, hb,
                    fabs(ha - hb) / hb);
      assert_close(ha, hb, 1e-5, 0);
    }
    rsfd_sim_destroy(a);
    rsfd_sim_destroy(b);
  }
}

/* The normal state: gravity loads the bearings, and the balls passing under
 * the load make the stiffness vary at n w_cage = 7 * 0.4 w = 2.8 w. The
 * record of 200 revolutions puts 2.8X on bin 560; the line must stand far
 * above the spectrum's floor around it (the bins within +-0.1X, 1X/2X/3X and
 * their combinations excluded, all of which lie on multiples of 0.2X). */
static void vc_line_in_normal_state(void **state) {
  (void)state;
  rsfd_sim *s = reference_run(RSFD_STATE_NORMAL, RSFD_INTEGRATOR_RK4);
  rsfd_model *m = rsfd_sim_model(s);
  double order = 0;
  assert_int_equal(rsfd_bearing_get_vc_frequency(rsfd_model_bearing(m, 0), 1.0, &order), RSFD_OK);
  assert_close(order, 2.8, 1e-15, 0);
  double vc, floor = 0;
  assert_int_equal(rsfd_sim_harmonic(s, order, RSFD_WINDOW_HANN, &vc), RSFD_OK);
  for (int j = -20; j <= 20; ++j) {
    if (j == 0 || abs(j) == 1) continue; /* the line and Hann's two neighbours */
    const double o = order + j * 0.005;
    if (fabs(o * 5 - round(o * 5)) < 1e-9) continue; /* multiples of 0.2X */
    double a;
    assert_int_equal(rsfd_sim_harmonic(s, o, RSFD_WINDOW_HANN, &a), RSFD_OK);
    if (a > floor) floor = a;
  }
  print_message("VC line %.3e m at %.2fX, largest nearby bin %.3e m\n", vc, order, floor);
  assert_true(vc > 1e-10);
  assert_true(vc > 100 * floor);
  rsfd_sim_destroy(s);
}

/* The independent implementation's figures for orientation: disk 1 y, normal state, initial design:
 * 1X about 1.16e-5 m, 2X and 3X about 3e-9 m, dampers below eps = 0.19.
 * Checked loosely (an independent implementation's rounded figures), to
 * catch a model that has drifted from the page, not to tune it. */
static void normal_state_orientation(void **state) {
  (void)state;
  rsfd_sim *s = reference_run(RSFD_STATE_NORMAL, RSFD_INTEGRATOR_RK4);
  double a1, a2, a3, e1, e2;
  rsfd_sim_harmonic(s, 1, RSFD_WINDOW_RECTANGULAR, &a1);
  rsfd_sim_harmonic(s, 2, RSFD_WINDOW_RECTANGULAR, &a2);
  rsfd_sim_harmonic(s, 3, RSFD_WINDOW_RECTANGULAR, &a3);
  assert_close(a1, 1.16e-5, 0.01, 0);
  assert_true(a2 > 1.5e-9 && a2 < 6e-9);
  assert_true(a3 > 1.5e-9 && a3 < 6e-9);
  assert_int_equal(rsfd_sim_max_eccentricity(s, 2, &e1), RSFD_OK);
  assert_int_equal(rsfd_sim_max_eccentricity(s, 3, &e2), RSFD_OK);
  assert_true(e1 > 0 && e1 < 0.19 && e2 > 0 && e2 < 0.19);
  /* the response record is disk 1 (station 1), 200 revolutions of 256 */
  int st;
  rsfd_sim_record_station(s, 0, &st);
  assert_int_equal(st, 1);
  const double *y;
  size_t n;
  rsfd_sim_record_data(s, 0, RSFD_CHANNEL_Y, &y, &n);
  assert_true(n == 51200);
  rsfd_sim_destroy(s);
}

/* Misalignment adds 2X (docs/model.md rev 3: the floating sleeve's forward 2X
 * force), rubbing raises 1X: the paper's qualitative findings, which follow
 * from the model rather than being put in, at the magnitudes the independent implementation's
 * independent implementation gives. */
static void faults_change_the_spectrum(void **state) {
  (void)state;
  double h[3][3];
  for (int st = 0; st < 3; ++st) {
    rsfd_sim *s = reference_run((rsfd_reference_state)st, RSFD_INTEGRATOR_RK4);
    for (int k = 0; k < 3; ++k) rsfd_sim_harmonic(s, k + 1, RSFD_WINDOW_RECTANGULAR, &h[st][k]);
    rsfd_sim_destroy(s);
  }
  /* The independent implementation (model reading rev 3, the floating sleeve): in the
   * misalignment state 1X stays within 1% of the normal state's, 2X rises about
   * 150-fold to roughly 0.04 of 1X, 3X stays near 3e-9 m */
  print_message("misalignment / normal: 1X %.4f, 2X %.1f (2X/1X %.4f), 3X %.3g m\n",
                h[1][0] / h[0][0], h[1][1] / h[0][1], h[1][1] / h[1][0], h[1][2]);
  assert_true(fabs(h[1][0] / h[0][0] - 1) < 0.01);
  assert_true(h[1][1] > 75 * h[0][1] && h[1][1] < 300 * h[0][1]);
  assert_true(h[1][1] > 0.02 * h[1][0] && h[1][1] < 0.08 * h[1][0]);
  assert_true(h[1][2] > 1.5e-9 && h[1][2] < 6e-9);
  assert_true(h[2][0] > h[1][0]); /* rubbing raises 1X */
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(rk4_agrees_with_adaptive),
      cmocka_unit_test(vc_line_in_normal_state),
      cmocka_unit_test(normal_state_orientation),
      cmocka_unit_test(faults_change_the_spectrum),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
