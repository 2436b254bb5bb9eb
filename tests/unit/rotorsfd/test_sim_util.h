/* What the simulation tests share: a run's counters and harmonics read with
 * their status checked, and the Jeffcott rotor (one station of mass 1 kg
 * on a spring k = wn^2 and a dashpot c = 2 zeta wn to ground, an unbalance
 * of 1 kg x 1e-5 m) whose closed forms they are checked against. */
#ifndef RSFD_TEST_SIM_UTIL_H
#define RSFD_TEST_SIM_UTIL_H

#include <math.h>

#include "rotorsfd/sim.h"
#include "rotorsfd/status.h"
#include "test_util.h"

static inline double sim_stat(const rsfd_sim *s, rsfd_sim_stat what) {
  double v = NAN;
  assert_int_equal(rsfd_sim_get_stat(s, what, &v), RSFD_OK);
  return v;
}

static inline double sim_harmonic(const rsfd_sim *s, double order) {
  double a = NAN;
  assert_int_equal(rsfd_sim_harmonic(s, order, RSFD_WINDOW_RECTANGULAR, &a), RSFD_OK);
  return a;
}

/* The Jeffcott rotor's simulation (the model's default speed). */
static inline rsfd_sim *sim_jeffcott(double wn, double zeta) {
  rsfd_model *m;
  assert_int_equal(rsfd_model_create(&m), RSFD_OK);
  assert_int_equal(rsfd_model_add_station(m, 1.0, 2 * zeta * wn, NULL), RSFD_OK);
  assert_int_equal(rsfd_model_add_spring(m, 0, RSFD_GROUND, wn * wn, 0, NULL), RSFD_OK);
  assert_int_equal(rsfd_model_add_unbalance(m, 0, 1.0, 1e-5, 0.0, NULL), RSFD_OK);
  rsfd_sim *s;
  assert_int_equal(rsfd_sim_create(&s, m), RSFD_OK);
  rsfd_model_destroy(m);
  return s;
}

#endif
