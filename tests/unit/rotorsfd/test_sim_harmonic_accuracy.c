/* RSFD_SIM_HARMONIC_TOL (docs/simulation.md, "Step and record from the
 * accuracy wanted") against closed forms and converged runs:
 *   - a Jeffcott rotor (one station of mass M on a spring k and a dashpot c
 *     to ground, an unbalance F0 = m e w^2: steady 1X amplitude
 *     |F0 / (k - M w^2 + i c w)|) from rest: the step is refined from 8 steps
 *     per revolution until the estimate meets the tolerance, and the 1X line
 *     is then within it of the closed form, the estimate the size of the
 *     true error;
 *   - the same rotor undamped with a free motion at 0.618X (quasi-periodic):
 *     the record doubles until the leakage (the rectangular window's lines
 *     against the Hann window's) is within the tolerance, or says it is not
 *     at its bound;
 *   - the reference model: records on the VC line's bins (2.8X: a multiple
 *     of 10 revolutions), the lines within the tolerance of a converged
 *     fixed run; a heavy film whose coarse steps touch restarts finer;
 *   - the options, their errors, the progress and the step's bound. */
#include <complex.h>
#include <math.h>
#include <string.h>

#include "rotorsfd/reference.h"
#include "rotorsfd/sim.h"
#include "rotorsfd/status.h"
#include "test_sim_util.h"

#define W 1000.0   /* the model's default speed, rad/s */
#define FORCE 10.0 /* 1 kg x 1e-5 m x W^2 */

/* A Jeffcott rotor of natural frequency wn and damping ratio zeta; its
 * steady 1X amplitude in *z. */
static rsfd_sim *jeffcott(double wn, double zeta, double *z) {
  *z = cabs(FORCE / (wn * wn - W * W + I * 2 * zeta * wn * W));
  return sim_jeffcott(wn, zeta);
}

static void set(rsfd_sim *s, rsfd_sim_param p, double v) {
  assert_int_equal(rsfd_sim_set(s, p, v), RSFD_OK);
}

static void options(void **state) {
  (void)state;
  double z, v, lo, hi;
  rsfd_sim *s = jeffcott(600, 0.05, &z);
  assert_int_equal(rsfd_sim_get(s, RSFD_SIM_HARMONIC_TOL, &v), RSFD_OK);
  assert_true(v == 0);
  assert_int_equal(rsfd_sim_get(s, RSFD_SIM_HARMONIC_FLOOR, &v), RSFD_OK);
  assert_true(v == 1e-11);
  assert_int_equal(rsfd_sim_get(s, RSFD_SIM_HARMONIC_MAX_REVS, &v), RSFD_OK);
  assert_true(v == 200);
  assert_int_equal(rsfd_sim_param_bounds(RSFD_SIM_HARMONIC_TOL, &lo, &hi), RSFD_OK);
  assert_true(lo == 0 && hi == 0.1);
  static const struct { rsfd_sim_param p; double v; const char *name; } BAD[] = {
      {RSFD_SIM_HARMONIC_TOL, -1e-3, "RSFD_SIM_HARMONIC_TOL"},
      {RSFD_SIM_HARMONIC_TOL, 0.2, "RSFD_SIM_HARMONIC_TOL"},
      {RSFD_SIM_HARMONIC_TOL, NAN, "RSFD_SIM_HARMONIC_TOL"},
      {RSFD_SIM_HARMONIC_FLOOR, -1, "RSFD_SIM_HARMONIC_FLOOR"},
      {RSFD_SIM_HARMONIC_MAX_REVS, 1, "RSFD_SIM_HARMONIC_MAX_REVS"},
      {RSFD_SIM_HARMONIC_MAX_REVS, 10.5, "RSFD_SIM_HARMONIC_MAX_REVS"}};
  for (size_t i = 0; i < sizeof BAD / sizeof BAD[0]; ++i) {
    assert_int_equal(rsfd_sim_set(s, BAD[i].p, BAD[i].v), RSFD_EINVAL);
    assert_contains(rsfd_sim_errmsg(s), BAD[i].name);
  }
  /* off: one stage of the settings, no estimate */
  set(s, RSFD_SIM_TRANSIENT_REVS, 7);
  set(s, RSFD_SIM_RECORD_REVS, 3);
  set(s, RSFD_SIM_STEPS_PER_REV, 64);
  assert_int_equal(rsfd_sim_run(s), RSFD_OK);
  print_message("%g stages, %g revolutions, estimate %g\n", sim_stat(s, RSFD_SIM_STAT_STAGES),
                sim_stat(s, RSFD_SIM_STAT_RECORD_REVS_USED), sim_stat(s, RSFD_SIM_STAT_HARMONIC_ERROR));
  assert_true(sim_stat(s, RSFD_SIM_STAT_STAGES) == 1);
  assert_true(sim_stat(s, RSFD_SIM_STAT_STEPS_PER_REV_USED) == 64);
  assert_true(sim_stat(s, RSFD_SIM_STAT_RECORD_REVS_USED) == 3);
  assert_true(sim_stat(s, RSFD_SIM_STAT_HARMONIC_ERROR) == -1);
  /* an adaptive integrator controls its own error: refused, named */
  set(s, RSFD_SIM_HARMONIC_TOL, 1e-4);
  set(s, RSFD_SIM_INTEGRATOR, RSFD_INTEGRATOR_RKF45);
  assert_int_equal(rsfd_sim_run(s), RSFD_EINVAL);
  assert_contains(rsfd_sim_errmsg(s), "RSFD_SIM_HARMONIC_TOL");
  assert_contains(rsfd_sim_errmsg(s), "RSFD_SIM_RTOL");
  /* with RK4 it runs, and leaves RSFD_SIM_TRANSIENT_AUTO as the user set it */
  set(s, RSFD_SIM_INTEGRATOR, RSFD_INTEGRATOR_RK4);
  assert_int_equal(rsfd_sim_run(s), RSFD_OK);
  assert_int_equal(rsfd_sim_get(s, RSFD_SIM_TRANSIENT_AUTO, &v), RSFD_OK);
  assert_true(v == 0);
  rsfd_sim_destroy(s);
}

/* From rest at 8 steps per revolution (far too coarse for 1e-6): refined
 * until the estimate is met; the 1X line then within 1e-6 of |Z|, and the
 * estimate within a factor 3 of the true error of the step count used. The
 * steady tolerance is tight so that the step's error is what is left. */
static void step_from_the_error_estimate(void **state) {
  (void)state;
  const double tol = 1e-6;
  double z;
  rsfd_sim *s = jeffcott(600, 0.05, &z);
  set(s, RSFD_SIM_START, RSFD_START_REST);
  set(s, RSFD_SIM_STEADY_TOL, 1e-10);
  set(s, RSFD_SIM_HARMONIC_TOL, tol);
  set(s, RSFD_SIM_HARMONIC_FLOOR, tol * z); /* 2X and 3X are zero */
  set(s, RSFD_SIM_STEPS_PER_REV, 8);
  set(s, RSFD_SIM_RECORD_REVS, 2);
  assert_int_equal(rsfd_sim_run(s), RSFD_OK);
  const double spr = sim_stat(s, RSFD_SIM_STAT_STEPS_PER_REV_USED);
  const double est = sim_stat(s, RSFD_SIM_STAT_HARMONIC_ERROR);
  const double err = fabs(sim_harmonic(s, 1) - z) / (tol * z);
  print_message("%g steps per revolution, %g stages, estimate %.3g, error %.3g of the "
                "tolerance, %g evaluations\n",
                spr, sim_stat(s, RSFD_SIM_STAT_STAGES), est, err,
                sim_stat(s, RSFD_SIM_STAT_RHS_EVALUATIONS));
  assert_true(spr > 8 && est <= 1 && err <= 1);
  assert_true(est <= 3 * err && err <= 3 * est);
  assert_true(sim_stat(s, RSFD_SIM_STAT_RECORD_REVS_USED) == 2); /* periodic: 2 are enough */
  /* a fixed run at a quarter of the step count misses the tolerance: the
   * step is not much finer than it needs to be */
  set(s, RSFD_SIM_HARMONIC_TOL, 0);
  set(s, RSFD_SIM_TRANSIENT_AUTO, 1);
  set(s, RSFD_SIM_STEPS_PER_REV, spr / 4);
  assert_int_equal(rsfd_sim_run(s), RSFD_OK);
  assert_true(fabs(sim_harmonic(s, 1) - z) > tol * z);
  rsfd_sim_destroy(s);
}

/* Undamped, wn / W = 0.618 (irrational): a free motion of 10% of |Z| never
 * decays and leaks into the 1X bin of any record; the record doubles until
 * its rectangular and Hann lines agree to the tolerance, and the 1X line
 * (along x, where the free motion is) is then within it. At a bound of 8
 * revolutions it cannot: the estimate says so, status OK. */
static void record_doubles_for_quasi_periodic_motion(void **state) {
  (void)state;
  const double tol = 1e-3, wn = W * (sqrt(5.0) - 1) / 2;
  for (int bounded = 0; bounded <= 1; ++bounded) {
    double z;
    rsfd_sim *s = jeffcott(wn, 0.0, &z);
    const double complex Z = FORCE / (wn * wn - W * W); /* the steady phasor */
    const double complex z0 = Z * 1.1, v0 = I * W * Z;    /* the free motion 10% of it */
    const double q[2] = {creal(z0), cimag(z0)}, v[2] = {creal(v0), cimag(v0)};
    assert_int_equal(rsfd_sim_set_initial_state(s, q, v, 2), RSFD_OK);
    set(s, RSFD_SIM_START, RSFD_START_GIVEN);
    set(s, RSFD_SIM_TRANSIENT_REVS, 30);
    set(s, RSFD_SIM_STEADY_TOL, 1e-3);
    set(s, RSFD_SIM_HARMONIC_TOL, tol);
    set(s, RSFD_SIM_HARMONIC_FLOOR, tol * z);
    set(s, RSFD_SIM_STEPS_PER_REV, 64);
    set(s, RSFD_SIM_RECORD_REVS, 2);
    if (bounded) set(s, RSFD_SIM_HARMONIC_MAX_REVS, 8);
    /* the free motion 0.1 Z cos(wn t) is along x: 1X's error read there */
    assert_int_equal(rsfd_model_set(rsfd_sim_model(s), RSFD_MODEL_RESPONSE_DIRECTION, 0), RSFD_OK);
    assert_int_equal(rsfd_sim_run(s), RSFD_OK);
    const double revs = sim_stat(s, RSFD_SIM_STAT_RECORD_REVS_USED);
    const double est = sim_stat(s, RSFD_SIM_STAT_HARMONIC_ERROR);
    const double err = fabs(sim_harmonic(s, 1) - z) / (tol * z);
    print_message("bound %s: %g revolutions recorded, estimate %.3g, error %.3g of the "
                  "tolerance\n",
                  bounded ? "8" : "200", revs, est, err);
    if (bounded) {
      assert_true(revs == 8 && est > 1);
    } else {
      assert_true(revs >= 16 && est <= 1 && err <= 1);
    }
    rsfd_sim_destroy(s);
  }
}

/* The reference model (VC at 2.8X): records of a multiple of 10
 * revolutions (5 per half), at least RSFD_SIM_RECORD_REVS; in every state
 * the lines within the tolerance (or the floor) of a fixed run at 1024
 * steps per revolution and 200 + 200 revolutions, at a small fraction of
 * the paper's fixed work. */
static void reference_model(void **state) {
  (void)state;
  const double tol = 1e-4, floor = 1e-11, orders[4] = {1, 2, 3, 2.8};
  for (int st = RSFD_STATE_NORMAL; st <= RSFD_STATE_MISALIGNMENT_RUBBING; ++st) {
    rsfd_model *m;
    assert_int_equal(rsfd_reference_create(&m, (rsfd_reference_state)st, NULL), RSFD_OK);
    rsfd_sim *a, *f;
    assert_int_equal(rsfd_sim_create(&a, m), RSFD_OK);
    assert_int_equal(rsfd_sim_create(&f, m), RSFD_OK);
    rsfd_model_destroy(m);
    set(a, RSFD_SIM_HARMONIC_TOL, tol);
    set(a, RSFD_SIM_STEPS_PER_REV, 32);
    set(a, RSFD_SIM_RECORD_REVS, st == RSFD_STATE_NORMAL ? 11 : 2);
    set(f, RSFD_SIM_STEPS_PER_REV, 1024);
    assert_int_equal(rsfd_sim_run(a), RSFD_OK);
    assert_int_equal(rsfd_sim_run(f), RSFD_OK);
    const double revs = sim_stat(a, RSFD_SIM_STAT_RECORD_REVS_USED);
    print_message("state %d: %g steps per revolution, %g revolutions, %g stages, estimate "
                  "%.3g, %.0f evaluations (fixed 1024: %.0f)\n",
                  st, sim_stat(a, RSFD_SIM_STAT_STEPS_PER_REV_USED), revs,
                  sim_stat(a, RSFD_SIM_STAT_STAGES), sim_stat(a, RSFD_SIM_STAT_HARMONIC_ERROR),
                  sim_stat(a, RSFD_SIM_STAT_RHS_EVALUATIONS), sim_stat(f, RSFD_SIM_STAT_RHS_EVALUATIONS));
    assert_true(fmod(revs, 10) == 0);
    if (st == RSFD_STATE_NORMAL) assert_true(revs >= 20);
    assert_true(sim_stat(a, RSFD_SIM_STAT_HARMONIC_ERROR) <= 1);
    for (int k = 0; k < 4; ++k) {
      const double x = sim_harmonic(a, orders[k]), r = sim_harmonic(f, orders[k]);
      assert_true(fabs(x - r) <= fmax(tol * r, floor));
    }
    /* the paper's fixed work is 409,600 evaluations */
    assert_true(sim_stat(a, RSFD_SIM_STAT_RHS_EVALUATIONS) < 409600 / 10);
    rsfd_sim_destroy(a);
    rsfd_sim_destroy(f);
  }
}

/* A heavy film (CS 4e-5 m, mu_s 0.05 Pa s): 32 steps per revolution make
 * the damper touch (the step check puts it down to the step and suggests
 * 150), and coarse steps settle on a wrong orbit (at 64 the damper's
 * eccentricity is far from the converged one): the run starts again with
 * the steps suggested and ends at the converged lines of a fixed 1024-step
 * run. */
static void heavy_film_refines(void **state) {
  (void)state;
  const double tol = 1e-4, floor = 1e-11, orders[4] = {1, 2, 3, 2.8};
  rsfd_model *m;
  assert_int_equal(rsfd_reference_create(&m, RSFD_STATE_NORMAL, NULL), RSFD_OK);
  const rsfd_reference_design d = {4e-5, 3e6, 0.05};
  assert_int_equal(rsfd_reference_set_design(m, &d), RSFD_OK);
  rsfd_sim *a, *f;
  assert_int_equal(rsfd_sim_create(&a, m), RSFD_OK);
  assert_int_equal(rsfd_sim_create(&f, m), RSFD_OK);
  rsfd_model_destroy(m);
  set(a, RSFD_SIM_HARMONIC_TOL, tol);
  set(a, RSFD_SIM_STEPS_PER_REV, 32);
  set(a, RSFD_SIM_RECORD_REVS, 2);
  set(f, RSFD_SIM_STEPS_PER_REV, 1024);
  assert_int_equal(rsfd_sim_run(a), RSFD_OK);
  assert_int_equal(rsfd_sim_run(f), RSFD_OK);
  print_message("%g steps per revolution, %g stages\n",
                sim_stat(a, RSFD_SIM_STAT_STEPS_PER_REV_USED), sim_stat(a, RSFD_SIM_STAT_STAGES));
  assert_true(sim_stat(a, RSFD_SIM_STAT_STEPS_PER_REV_USED) >= 256);
  assert_true(sim_stat(a, RSFD_SIM_STAT_STAGES) >= 3);
  /* the run succeeded: no suggestion, and the failed stage's message gone */
  assert_true(sim_stat(a, RSFD_SIM_STAT_SUGGESTED_STEPS_PER_REV) == 0);
  assert_string_equal(rsfd_sim_errmsg(a), "");
  for (int k = 0; k < 4; ++k) {
    const double x = sim_harmonic(a, orders[k]), r = sim_harmonic(f, orders[k]);
    assert_true(fabs(x - r) <= fmax(tol * r, floor));
  }
  rsfd_sim_destroy(a);
  rsfd_sim_destroy(f);
}

typedef struct progress_log {
  double last;
  int calls, back;
} progress_log;

static int log_progress(void *ud, double f) {
  progress_log *p = ud;
  if (f < p->last || !(f > 0 && f <= 1)) p->back = 1;
  p->last = f;
  p->calls++;
  return 0;
}

/* The fraction never goes back over the stages and ends at 1. */
static void progress_over_stages(void **state) {
  (void)state;
  double z;
  rsfd_sim *s = jeffcott(600, 0.05, &z);
  progress_log p = {0, 0, 0};
  assert_int_equal(rsfd_sim_set_progress_callback(s, log_progress, &p), RSFD_OK);
  set(s, RSFD_SIM_START, RSFD_START_REST);
  set(s, RSFD_SIM_HARMONIC_TOL, 1e-6);
  set(s, RSFD_SIM_HARMONIC_FLOOR, 1e-6 * z);
  set(s, RSFD_SIM_STEPS_PER_REV, 8);
  set(s, RSFD_SIM_RECORD_REVS, 2);
  assert_int_equal(rsfd_sim_run(s), RSFD_OK);
  assert_true(sim_stat(s, RSFD_SIM_STAT_STAGES) >= 3);
  assert_true(p.calls > 0 && !p.back && p.last == 1.0);
  rsfd_sim_destroy(s);
}

/* Started at the bounds of the step (65536 per revolution) and of the
 * record (2 revolutions): one stage, no
 * finer one to compare with, so no estimate of the step's error: reported
 * as not met (infinite), status OK. */
static void step_bound_reports_unmet(void **state) {
  (void)state;
  double z;
  rsfd_sim *s = jeffcott(600, 0.05, &z);
  set(s, RSFD_SIM_HARMONIC_TOL, 1e-4);
  set(s, RSFD_SIM_STEPS_PER_REV, 65536);
  set(s, RSFD_SIM_TRANSIENT_REVS, 3);
  set(s, RSFD_SIM_RECORD_REVS, 2);
  set(s, RSFD_SIM_HARMONIC_MAX_REVS, 2); /* no longer record either */
  assert_int_equal(rsfd_sim_run(s), RSFD_OK);
  print_message("%g stages, %g revolutions, estimate %g\n", sim_stat(s, RSFD_SIM_STAT_STAGES),
                sim_stat(s, RSFD_SIM_STAT_RECORD_REVS_USED), sim_stat(s, RSFD_SIM_STAT_HARMONIC_ERROR));
  assert_true(sim_stat(s, RSFD_SIM_STAT_STAGES) == 1);
  assert_true(sim_stat(s, RSFD_SIM_STAT_HARMONIC_ERROR) > 1);
  rsfd_sim_destroy(s);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(options),
      cmocka_unit_test(step_from_the_error_estimate),
      cmocka_unit_test(record_doubles_for_quasi_periodic_motion),
      cmocka_unit_test(reference_model),
      cmocka_unit_test(heavy_film_refines),
      cmocka_unit_test(progress_over_stages),
      cmocka_unit_test(step_bound_reports_unmet),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
