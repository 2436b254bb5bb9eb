/* The step check of a failed RK4 run (RSFD_SIM_STAT_SUGGESTED_STEPS_PER_REV,
 * docs/simulation.md "When a fixed-step run fails"): the reference model at
 * too coarse a step, a linear oscillator whose RK4 stability limit is derived
 * here by hand, a physical failure that must not be put down to the step,
 * and what the check must leave alone: results, counters, callbacks, the
 * message's bound, and a run whose allocations fail.
 *
 * This executable defines malloc and calloc (test_alloc_failure.h), which
 * fail only when a test arms them. */
#include <complex.h>
#include <stdlib.h>

#include "rotorsfd/reference.h"
#include "rotorsfd/sim.h"
#include "rotorsfd/status.h"
#include "test_alloc_failure.h"
#include "test_util.h"

/* ---- helpers -------------------------------------------------------------- */

#define W 1000.0 /* the models' shaft speed, rad/s */

static rsfd_sim *sim_of(rsfd_model *m, int spr, int transient, int record) {
  rsfd_sim *s;
  assert_int_equal(rsfd_sim_create(&s, m), RSFD_OK);
  rsfd_model_destroy(m);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_STEPS_PER_REV, spr), RSFD_OK);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_TRANSIENT_REVS, transient), RSFD_OK);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_RECORD_REVS, record), RSFD_OK);
  return s;
}

static rsfd_model *reference(rsfd_reference_state st) {
  rsfd_model *m;
  assert_int_equal(rsfd_reference_create(&m, st, NULL), RSFD_OK);
  return m;
}

static double stat(const rsfd_sim *s, rsfd_sim_stat k) {
  double v = NAN;
  assert_int_equal(rsfd_sim_get_stat(s, k, &v), RSFD_OK);
  return v;
}

static int set_steps(rsfd_sim *s, double spr) {
  return rsfd_sim_set(s, RSFD_SIM_STEPS_PER_REV, spr);
}

/* The message names the step as the cause, with the suggestion n. */
static void assert_coarse_message(const rsfd_sim *s, double n) {
  char want[96];
  snprintf(want, sizeof want,
           "try RSFD_SIM_STEPS_PER_REV = %.0f or more, or an adaptive integrator)", n);
  const char *msg = rsfd_sim_errmsg(s);
  assert_contains(msg, "rsfd_sim_run: ");
  assert_contains(msg, "; the step is too coarse for this model (");
  assert_contains(msg, want);
  assert_true(strlen(msg) < 256);
}

typedef struct counts {
  long samples, progress;
} counts;

static int count_sample(void *ud, double t, const double *q, const double *v, int ndof) {
  (void)t, (void)q, (void)v, (void)ndof;
  ((counts *)ud)->samples++;
  return 0;
}
static int stop_at_third(void *ud, double t, const double *q, const double *v, int ndof) {
  count_sample(ud, t, q, v, ndof);
  return ((counts *)ud)->samples == 3;
}
static int count_progress(void *ud, double fraction) {
  (void)fraction;
  ((counts *)ud)->progress++;
  return 0;
}

/* ---- the reference model -------------------------------------------------- */

/* 16 steps per revolution: a damper touches in the first revolution (the
 * fastest mode, ~9.4e3 rad/s, is outside RK4's stability region at that
 * step); the check says so and suggests a count at which the run succeeds.
 * What the failed run left stays: status, end time, element, records, the
 * right-hand-side count (4 per step, plus those of the failing step), and
 * the callbacks saw only the run's own grid points. */
static void reference_at_16_steps(void **state) {
  (void)state;
  rsfd_sim *s = sim_of(reference(RSFD_STATE_NORMAL), 16, 0, 20);
  counts c = {0, 0};
  rsfd_sim_set_sample_callback(s, count_sample, &c);
  rsfd_sim_set_progress_callback(s, count_progress, &c);
  const int rc = rsfd_sim_run(s);
  assert_true(rc == RSFD_ETOUCH || rc == RSFD_EDIVERGED);
  assert_true(stat(s, RSFD_SIM_STAT_STATUS) == rc);
  const double n = stat(s, RSFD_SIM_STAT_SUGGESTED_STEPS_PER_REV);
  assert_true(n > 16 && n <= 65536 && n == floor(n));
  assert_coarse_message(s, n);
  assert_contains(rsfd_sim_errmsg(s), "(RK4 is unstable for a ");
  /* the failure as the run met it: sfd1 at the end of the ninth step */
  const double h = 2 * TEST_PI / W / 16, steps = stat(s, RSFD_SIM_STAT_STEPS);
  assert_true(stat(s, RSFD_SIM_STAT_FAILED_ELEMENT) == 2);
  assert_contains(rsfd_sim_errmsg(s), "element 2 \"sfd1\" touches its housing at t = ");
  assert_close(stat(s, RSFD_SIM_STAT_END_TIME), (steps + 1) * h, 1e-12, 0);
  const double rhs = stat(s, RSFD_SIM_STAT_RHS_EVALUATIONS);
  assert_true(rhs > 4 * steps && rhs <= 4 * steps + 4);
  assert_true(c.samples == steps + 1 && c.progress == 0);
  const double *x;
  size_t len;
  assert_int_equal(rsfd_sim_record_data(s, 0, RSFD_CHANNEL_Y, &x, &len), RSFD_OK);
  assert_true(len == (size_t)steps + 1);
  /* at the suggestion the run succeeds, and the stat is 0 again */
  rsfd_sim_set_sample_callback(s, NULL, NULL);
  rsfd_sim_set_progress_callback(s, NULL, NULL);
  assert_int_equal(set_steps(s, n), RSFD_OK);
  assert_int_equal(rsfd_sim_run(s), RSFD_OK);
  assert_true(stat(s, RSFD_SIM_STAT_SUGGESTED_STEPS_PER_REV) == 0);
  /* the message stays the failed run's: a call that succeeds leaves it */
  assert_contains(rsfd_sim_errmsg(s), "element 2 \"sfd1\" touches its housing at t = ");
  rsfd_sim_destroy(s);
}

/* A run that succeeds has the stat 0, and a failed, checked run between two
 * successful ones changes nothing of the second: its records are the
 * first's, bit for bit. */
static void success_unchanged(void **state) {
  (void)state;
  rsfd_sim *s = sim_of(reference(RSFD_STATE_MISALIGNMENT_RUBBING), 256, 5, 5);
  assert_int_equal(rsfd_sim_run(s), RSFD_OK);
  assert_true(stat(s, RSFD_SIM_STAT_SUGGESTED_STEPS_PER_REV) == 0);
  const double rhs = stat(s, RSFD_SIM_STAT_RHS_EVALUATIONS);
  assert_true(rhs == 4.0 * 10 * 256);
  const double *x;
  size_t len;
  assert_int_equal(rsfd_sim_record_data(s, 0, RSFD_CHANNEL_X, &x, &len), RSFD_OK);
  double *first = malloc(len * sizeof *first);
  assert_non_null(first);
  memcpy(first, x, len * sizeof *first);
  assert_int_equal(set_steps(s, 16), RSFD_OK);
  assert_int_not_equal(rsfd_sim_run(s), RSFD_OK);
  assert_true(stat(s, RSFD_SIM_STAT_SUGGESTED_STEPS_PER_REV) > 0);
  assert_int_equal(set_steps(s, 256), RSFD_OK);
  assert_int_equal(rsfd_sim_run(s), RSFD_OK);
  assert_true(stat(s, RSFD_SIM_STAT_SUGGESTED_STEPS_PER_REV) == 0);
  assert_true(stat(s, RSFD_SIM_STAT_RHS_EVALUATIONS) == rhs);
  size_t len2;
  assert_int_equal(rsfd_sim_record_data(s, 0, RSFD_CHANNEL_X, &x, &len2), RSFD_OK);
  assert_true(len2 == len && memcmp(x, first, len * sizeof *first) == 0);
  free(first);
  rsfd_sim_destroy(s);
}

/* An unbalance of 15 kg x 15 mm at disk 1 throws the rotor out of its
 * dampers whatever the step: at 512 steps per revolution a damper touches
 * within the first revolution, at 1024 and 2048 disk 1 passes the 1 cm
 * divergence bound at the same time (0.00207 s). Neither check blames the
 * step, and the message is the run's own. */
static void physical_failure(void **state) {
  (void)state;
  const int steps[3] = {512, 1024, 2048};
  double tend[3];
  for (int i = 0; i < 3; ++i) {
    rsfd_model *m = reference(RSFD_STATE_NORMAL);
    assert_int_equal(rsfd_model_set_unbalance(m, 0, 15.0, 1.5e-2, 0.0), RSFD_OK);
    rsfd_sim *s = sim_of(m, steps[i], 20, 20);
    const int rc = rsfd_sim_run(s);
    assert_true(rc == RSFD_ETOUCH || rc == RSFD_EDIVERGED);
    assert_true(stat(s, RSFD_SIM_STAT_SUGGESTED_STEPS_PER_REV) == 0);
    assert_null(strstr(rsfd_sim_errmsg(s), "too coarse"));
    assert_contains(rsfd_sim_errmsg(s), rc == RSFD_ETOUCH ? "squeeze film damper touches"
                                                          : "exceeds RSFD_SIM_MAX_DISPLACEMENT");
    tend[i] = stat(s, RSFD_SIM_STAT_END_TIME);
    assert_true(tend[i] < 2 * TEST_PI / W);
    rsfd_sim_destroy(s);
  }
  assert_close(tend[2], tend[1], 1e-6, 0);
}

/* ---- a linear oscillator, by hand -------------------------------------------
 * One station of mass m on a spring k and dashpot c to ground, unbalanced,
 * gravity off: lambda = -c/2m +- i sqrt(k/m - c^2/4m^2). RK4 at the step h
 * is stable while |R(h lambda)| <= 1, R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24;
 * for c = 0 (lambda = +- i wn) that is h wn <= 2 sqrt 2, so the least stable
 * number of steps per revolution is 2 pi wn / (2 sqrt 2 w). */

static rsfd_model *oscillator(double mass, double k, double c) {
  rsfd_model *m;
  assert_int_equal(rsfd_model_create(&m), RSFD_OK);
  assert_int_equal(rsfd_model_add_station(m, mass, 0.0, NULL), RSFD_OK);
  assert_int_equal(rsfd_model_add_spring(m, 0, RSFD_GROUND, k, c, NULL), RSFD_OK);
  assert_int_equal(rsfd_model_add_unbalance(m, 0, mass, 1e-5, 0.0, NULL), RSFD_OK);
  return m;
}

/* Just below the limit the run diverges and the suggestion is at least the
 * limit; just above it the run succeeds, and so does one at the suggestion. */
static void check_limit(double mass, double k, double c, double wn, double limit) {
  const int below = (int)floor(limit), above = below + 1;
  rsfd_sim *s = sim_of(oscillator(mass, k, c), below, 20, 20);
  assert_int_equal(rsfd_sim_run(s), RSFD_EDIVERGED);
  const double n = stat(s, RSFD_SIM_STAT_SUGGESTED_STEPS_PER_REV);
  assert_true(n >= limit);
  assert_coarse_message(s, n);
  char mode[48];
  snprintf(mode, sizeof mode, "(RK4 is unstable for a %.3g rad/s mode; ", wn);
  assert_contains(rsfd_sim_errmsg(s), mode);
  assert_int_equal(set_steps(s, above), RSFD_OK);
  assert_int_equal(rsfd_sim_run(s), RSFD_OK);
  assert_int_equal(set_steps(s, n), RSFD_OK);
  assert_int_equal(rsfd_sim_run(s), RSFD_OK);
  rsfd_sim_destroy(s);
}

/* Undamped: wn chosen for a limit of 20.5 steps per revolution. */
static void oscillator_undamped(void **state) {
  (void)state;
  const double limit = 20.5, wn = limit * W * 2 * sqrt(2.0) / (2 * TEST_PI), mass = 1.0;
  assert_close(2 * TEST_PI / (W * limit) * wn, 2 * sqrt(2.0), 1e-15, 0);
  check_limit(mass, mass * wn * wn, 0.0, wn, limit);
}

static double rk4_amplification(double complex z) {
  return cabs(1 + z + z * z / 2 + z * z * z / 6 + z * z * z * z / 24);
}

/* Damping ratio 0.1: the limit h* solves |R(h* lambda)| = 1 on lambda's ray
 * (bisection: inside the region below it, outside above), then
 * N = 2 pi / (w h*); wn is chosen so that N is 30.5. */
static void oscillator_damped(void **state) {
  (void)state;
  const double zeta = 0.1, mass = 2.0;
  const double complex dir = -zeta + I * sqrt(1 - zeta * zeta); /* lambda / wn */
  double lo = 1.0, hi = 4.0;                                   /* h wn */
  assert_true(rk4_amplification(lo * dir) < 1 && rk4_amplification(hi * dir) > 1);
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (rk4_amplification(mid * dir) <= 1)
      lo = mid;
    else
      hi = mid;
  }
  const double hwn = lo; /* 2.85 or so: a little beyond 2 sqrt 2 with damping */
  assert_true(hwn > 2 * sqrt(2.0) && hwn < 3.0);
  const double limit = 30.5, wn = hwn * limit * W / (2 * TEST_PI);
  check_limit(mass, mass * wn * wn, 2 * zeta * wn * mass, wn, limit);
}

/* ---- what the check leaves alone ---------------------------------------------- */

/* The adaptive integrators are not checked; neither is an RK4 run whose
 * failure is not a touch or a divergence. */
static void adaptive_and_other_failures(void **state) {
  (void)state;
  rsfd_sim *s = sim_of(oscillator(1.0, 1e6, 10.0), 256, 2, 2);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_MAX_DISPLACEMENT, 1e-9), RSFD_OK);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_INTEGRATOR, RSFD_INTEGRATOR_RKF45), RSFD_OK);
  assert_int_equal(rsfd_sim_run(s), RSFD_EDIVERGED);
  assert_true(stat(s, RSFD_SIM_STAT_SUGGESTED_STEPS_PER_REV) == 0);
  /* RK4, the bound below the motion: physical, not the step's */
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_INTEGRATOR, RSFD_INTEGRATOR_RK4), RSFD_OK);
  assert_int_equal(rsfd_sim_run(s), RSFD_EDIVERGED);
  assert_true(stat(s, RSFD_SIM_STAT_SUGGESTED_STEPS_PER_REV) == 0);
  assert_contains(rsfd_sim_errmsg(s), "station 0 x = ");
  assert_null(strstr(rsfd_sim_errmsg(s), "too coarse"));
  rsfd_sim_destroy(s);
  /* a sample callback that stops the run at 16 steps: not checked */
  s = sim_of(reference(RSFD_STATE_NORMAL), 16, 0, 20);
  counts c = {0, 0};
  rsfd_sim_set_sample_callback(s, stop_at_third, &c);
  assert_int_equal(rsfd_sim_run(s), RSFD_ECALLBACK);
  assert_true(stat(s, RSFD_SIM_STAT_SUGGESTED_STEPS_PER_REV) == 0);
  assert_contains(rsfd_sim_errmsg(s), "the sample callback failed");
  rsfd_sim_destroy(s);
}

/* The message stays within RSFD_ERRMSG_LEN (256) with the longest name an
 * element can have (31 characters), with either check's wording; and where
 * the whole would not fit (that name on element 10, a failure time printed
 * with an exponent, a five-digit suggestion: a damper of 4 um clearance,
 * whose film damping makes a 2e7 1/s mode) the check that found it is left
 * out. */
static void message_bound(void **state) {
  (void)state;
  static const char LONG[] = "front_squeeze_film_damper_no_01",
                    LONG2[] = "rear_squeeze_film_damper_no_002";
  assert_true(strlen(LONG) == 31 && strlen(LONG2) == 31);
  for (int k = 0; k < 3; ++k) {
    rsfd_model *m = reference(RSFD_STATE_NORMAL);
    /* k = 0: the stability check at 16 steps; k = 1: an unbalance of 15 kg x
     * 4 mm at 512 steps, which only the half-step rerun finds; k = 2: the
     * 4 um damper at 256 steps */
    if (k == 1) assert_int_equal(rsfd_model_set_unbalance(m, 0, 15.0, 4e-3, 0.0), RSFD_OK);
    if (k == 2) {
      rsfd_reference_design d = rsfd_reference_initial_design();
      d.clearance = 4e-6;
      assert_int_equal(rsfd_reference_set_design(m, &d), RSFD_OK);
    }
    int e = rsfd_model_find(m, RSFD_ITEM_ELEMENT, "sfd1");
    if (k == 2) {
      /* sfd1 and sfd2 replaced by copies numbered 10 and 11, after four
       * disabled ones, with names of 31 characters */
      const int e2 = rsfd_model_find(m, RSFD_ITEM_ELEMENT, "sfd2");
      for (int j = 0; j < 6; ++j) {
        int idx;
        assert_int_equal(rsfd_model_add_sfd(m, rsfd_model_sfd(m, j < 5 ? e : e2), j < 5 ? 8 : 9,
                                            RSFD_GROUND, &idx),
                         RSFD_OK);
        assert_int_equal(idx, 6 + j);
        if (j < 4) assert_int_equal(rsfd_model_set_element_enabled(m, idx, 0), RSFD_OK);
      }
      assert_int_equal(rsfd_model_set_element_enabled(m, e, 0), RSFD_OK);
      assert_int_equal(rsfd_model_set_element_enabled(m, e2, 0), RSFD_OK);
      assert_int_equal(rsfd_model_set_name(m, RSFD_ITEM_ELEMENT, 11, LONG2), RSFD_OK);
      e = 10;
    }
    assert_int_equal(rsfd_model_set_name(m, RSFD_ITEM_ELEMENT, e, LONG), RSFD_OK);
    rsfd_sim *s = sim_of(m, k == 0 ? 16 : k == 1 ? 512 : 256, 20, 20);
    assert_int_equal(rsfd_sim_run(s), RSFD_ETOUCH);
    const double n = stat(s, RSFD_SIM_STAT_SUGGESTED_STEPS_PER_REV);
    assert_true(k == 0 ? n > 16 : k == 1 ? n == 1024 : n >= 10000);
    assert_coarse_message(s, n);
    const char *msg = rsfd_sim_errmsg(s);
    assert_true(strstr(msg, LONG) || (k == 2 && strstr(msg, LONG2)));
    assert_contains(msg, k == 0   ? "(RK4 is unstable for a "
                         : k == 1 ? "(a half-step rerun passes t = "
                                  : "this model (try RSFD_SIM_STEPS_PER_REV = ");
    rsfd_sim_destroy(s);
  }
}

/* Every allocation of a failing run in turn fails: the run either reports
 * RSFD_ENOMEM (one of its own) or fails as it does with memory (status, end
 * time, element), the check then having found the step's fault or, when
 * it lost its memory, found nothing (or, with the stability check's memory
 * lost, the rerun's verdict at twice the steps). */
static void allocation_failures(void **state) {
  (void)state;
  SKIP_WITHOUT_INJECTION();
  rsfd_sim *s = sim_of(reference(RSFD_STATE_NORMAL), 16, 0, 20);
  assert_int_equal(rsfd_sim_run(s), RSFD_ETOUCH); /* LAPACK and OpenBLAS set up */
  const double n = stat(s, RSFD_SIM_STAT_SUGGESTED_STEPS_PER_REV);
  const double tend = stat(s, RSFD_SIM_STAT_END_TIME);
  int nomem = 0, undiagnosed = 0;
  for (long k = 1;; ++k) {
    arm(k);
    const int rc = rsfd_sim_run(s);
    const long made = disarm();
    if (made < k) {
      assert_int_equal(rc, RSFD_ETOUCH);
      break;
    }
    if (rc == RSFD_ENOMEM) { /* one of the run's own allocations */
      ++nomem;
      continue;
    }
    assert_int_equal(rc, RSFD_ETOUCH);
    assert_true(stat(s, RSFD_SIM_STAT_END_TIME) == tend);
    assert_true(stat(s, RSFD_SIM_STAT_FAILED_ELEMENT) == 2);
    const double got = stat(s, RSFD_SIM_STAT_SUGGESTED_STEPS_PER_REV);
    assert_true(got == 0 || got == n || got == 32);
    if (got > 0) {
      assert_coarse_message(s, got);
    } else {
      assert_contains(rsfd_sim_errmsg(s), "squeeze film damper touches its housing");
      ++undiagnosed;
    }
  }
  assert_true(nomem > 0 && undiagnosed > 0);
  rsfd_sim_destroy(s);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(reference_at_16_steps),
      cmocka_unit_test(success_unchanged),
      cmocka_unit_test(physical_failure),
      cmocka_unit_test(oscillator_undamped),
      cmocka_unit_test(oscillator_damped),
      cmocka_unit_test(adaptive_and_other_failures),
      cmocka_unit_test(message_bound),
      cmocka_unit_test(allocation_failures),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
