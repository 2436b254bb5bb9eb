/* The budget of a run (RSFD_SIM_MAX_STEPS, RSFD_SIM_TIME_LIMIT) and the
 * progress callback between grid points: a stiff model whose adaptive steps
 * shrink until a revolution never ends is stopped, or cancelled, inside the
 * step loop. Every budget here is a step count or a time limit no run can
 * meet slowly, so that nothing depends on the machine's speed. */
#include <float.h>

#include "rotorsfd/reference.h"
#include "rotorsfd/sfd.h"
#include "rotorsfd/sim.h"
#include "rotorsfd/status.h"
#include "test_util.h"

/* The reference model with damper 1 5.011 m long: its film is so stiff that
 * RKF45's step falls to about 1e-11 s (6e8 steps a revolution). */
static rsfd_sim *stiff(int integrator, double record_revs, double steps_per_rev) {
  rsfd_model *m;
  assert_int_equal(rsfd_reference_create(&m, RSFD_STATE_NORMAL, NULL), RSFD_OK);
  const int el = rsfd_model_find(m, RSFD_ITEM_ELEMENT, "sfd1");
  assert_true(el >= 0);
  assert_int_equal(rsfd_sfd_set(rsfd_model_sfd(m, el), RSFD_SFD_LENGTH, 5.011), RSFD_OK);
  rsfd_sim *s;
  assert_int_equal(rsfd_sim_create(&s, m), RSFD_OK);
  rsfd_model_destroy(m);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_INTEGRATOR, integrator), RSFD_OK);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_TRANSIENT_REVS, 0), RSFD_OK);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_RECORD_REVS, record_revs), RSFD_OK);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_STEPS_PER_REV, steps_per_rev), RSFD_OK);
  return s;
}

static double stat(const rsfd_sim *s, rsfd_sim_stat k) {
  double v = NAN;
  assert_int_equal(rsfd_sim_get_stat(s, k, &v), RSFD_OK);
  return v;
}

/* The run ended by its budget: RSFD_ELIMIT as the status and the stat, an end
 * time inside the first `revs` revolutions (6.28e-3 s each at 1000 rad/s), and
 * a message naming the limit. */
static void assert_limited_within(rsfd_sim *s, int rc, const char *limit, double revs) {
  assert_int_equal(rc, RSFD_ELIMIT);
  assert_true(stat(s, RSFD_SIM_STAT_STATUS) == RSFD_ELIMIT);
  const double t = stat(s, RSFD_SIM_STAT_END_TIME);
  assert_true(t > 0 && t < revs * 2 * TEST_PI / 1000);
  assert_contains(rsfd_sim_errmsg(s), limit);
  assert_contains(rsfd_sim_errmsg(s), "ran out");
  assert_contains(rsfd_sim_errmsg(s), "at t = ");
}

static void assert_limited(rsfd_sim *s, int rc, const char *limit) {
  assert_limited_within(s, rc, limit, 1);
}

static void bounds_and_defaults(void **state) {
  (void)state;
  double lo, hi, v;
  assert_int_equal(rsfd_sim_param_bounds(RSFD_SIM_MAX_STEPS, &lo, &hi), RSFD_OK);
  assert_true(lo == 0 && hi == 9007199254740992.0);
  assert_int_equal(rsfd_sim_param_bounds(RSFD_SIM_TIME_LIMIT, &lo, &hi), RSFD_OK);
  assert_true(lo == 0 && hi == 1e9);
  assert_int_equal((int)RSFD_SIM_MAX_STEPS, 9);
  assert_int_equal((int)RSFD_SIM_TIME_LIMIT, 10);
  assert_int_equal((int)RSFD_ELIMIT, -12);
  rsfd_sim *s = stiff(RSFD_INTEGRATOR_RKF45, 1, 16);
  assert_int_equal(rsfd_sim_get(s, RSFD_SIM_MAX_STEPS, &v), RSFD_OK);
  assert_true(v == 0);
  assert_int_equal(rsfd_sim_get(s, RSFD_SIM_TIME_LIMIT, &v), RSFD_OK);
  assert_true(v == 0);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_MAX_STEPS, 2.5), RSFD_EINVAL);
  assert_contains(rsfd_sim_errmsg(s), "RSFD_SIM_MAX_STEPS");
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_MAX_STEPS, -1), RSFD_EINVAL);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_TIME_LIMIT, NAN), RSFD_EINVAL);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_TIME_LIMIT, -1), RSFD_EINVAL);
  assert_contains(rsfd_sim_errmsg(s), "RSFD_SIM_TIME_LIMIT");
  rsfd_sim_destroy(s);
  assert_string_equal(rsfd_strerror(RSFD_ELIMIT), "a step or time budget of the run ran out");
}

/* The default budget, 1000 steps per grid point: 16 grid points, 16000 steps
 * (GSL takes a step's rejected trials in one call, so a few more). */
static void automatic_step_budget(void **state) {
  (void)state;
  const int kinds[2] = {RSFD_INTEGRATOR_RKF45, RSFD_INTEGRATOR_RK8PD};
  for (int i = 0; i < 2; ++i) {
    rsfd_sim *s = stiff(kinds[i], 1, 16);
    assert_limited(s, rsfd_sim_run(s), "RSFD_SIM_MAX_STEPS = 0: 1000 per grid point");
    assert_contains(rsfd_sim_errmsg(s), "16000 steps");
    const double n = stat(s, RSFD_SIM_STAT_STEPS) + stat(s, RSFD_SIM_STAT_REJECTED_STEPS);
    assert_true(n >= 16000 && n < 16000 + 200);
    rsfd_sim_destroy(s);
  }
}

/* An explicit budget, and RK4, whose one step per grid point meets it
 * exactly (the run then ends at that grid point). */
static void explicit_step_budget(void **state) {
  (void)state;
  rsfd_sim *s = stiff(RSFD_INTEGRATOR_RKF45, 1, 256);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_MAX_STEPS, 5000), RSFD_OK);
  assert_limited(s, rsfd_sim_run(s), "RSFD_SIM_MAX_STEPS)");
  assert_contains(rsfd_sim_errmsg(s), "5000 steps");
  rsfd_sim_destroy(s);

  rsfd_model *m;
  assert_int_equal(rsfd_reference_create(&m, RSFD_STATE_NORMAL, NULL), RSFD_OK);
  assert_int_equal(rsfd_sim_create(&s, m), RSFD_OK);
  rsfd_model_destroy(m);
  rsfd_sim_set(s, RSFD_SIM_TRANSIENT_REVS, 0);
  rsfd_sim_set(s, RSFD_SIM_RECORD_REVS, 1);
  rsfd_sim_set(s, RSFD_SIM_MAX_STEPS, 100);
  assert_limited(s, rsfd_sim_run(s), "100 steps");
  assert_true(stat(s, RSFD_SIM_STAT_STEPS) == 100);
  assert_close(stat(s, RSFD_SIM_STAT_END_TIME), 100 * 2 * TEST_PI / 1000 / 256, 1e-14, 0);
  const double *x;
  size_t n;
  assert_int_equal(rsfd_sim_record_data(s, 0, RSFD_CHANNEL_X, &x, &n), RSFD_OK);
  assert_true(n == 101); /* the grid points up to the one where it ran out */
  /* exactly the run's steps: the budget is not met */
  rsfd_sim_set(s, RSFD_SIM_MAX_STEPS, 256);
  assert_int_equal(rsfd_sim_run(s), RSFD_OK);
  rsfd_sim_destroy(s);
}

/* The time limit, looked at every 1024 steps by both integrators: 1e-9 s has
 * passed by the first look (1024 steps take microseconds at least). */
static void time_limit(void **state) {
  (void)state;
  rsfd_sim *s = stiff(RSFD_INTEGRATOR_RKF45, 1, 256);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_TIME_LIMIT, 1e-9), RSFD_OK);
  assert_limited(s, rsfd_sim_run(s), "RSFD_SIM_TIME_LIMIT = 1e-09 s");
  const double n = stat(s, RSFD_SIM_STAT_STEPS) + stat(s, RSFD_SIM_STAT_REJECTED_STEPS);
  assert_true(n >= 1024 && n < 1024 + 200);
  rsfd_sim_destroy(s);

  rsfd_model *m;
  assert_int_equal(rsfd_reference_create(&m, RSFD_STATE_NORMAL, NULL), RSFD_OK);
  assert_int_equal(rsfd_sim_create(&s, m), RSFD_OK);
  rsfd_model_destroy(m);
  rsfd_sim_set(s, RSFD_SIM_TRANSIENT_REVS, 0);
  rsfd_sim_set(s, RSFD_SIM_RECORD_REVS, 5);
  rsfd_sim_set(s, RSFD_SIM_TIME_LIMIT, 1e-9);
  assert_limited_within(s, rsfd_sim_run(s), "RSFD_SIM_TIME_LIMIT", 5);
  assert_true(stat(s, RSFD_SIM_STAT_STEPS) == 1024);
  assert_close(stat(s, RSFD_SIM_STAT_END_TIME), 1024 * 2 * TEST_PI / 1000 / 256, 1e-14, 0);
  rsfd_sim_set(s, RSFD_SIM_TIME_LIMIT, 0);
  assert_int_equal(rsfd_sim_run(s), RSFD_OK);
  rsfd_sim_destroy(s);
}

typedef struct progress {
  long calls, cancel_at; /* cancel_at 0: never */
  double last;
} progress;

static int on_progress(void *ud, double fraction) {
  progress *p = ud;
  assert_true(fraction > 0 && fraction < 1);
  if (p->calls > 0) assert_true(fraction >= p->last);
  p->last = fraction;
  return ++p->calls == p->cancel_at;
}

/* A stiff adaptive run calls the progress callback every 1024 steps, long
 * before its first revolution, so the callback can cancel it. */
static void progress_cancels_stiff_run(void **state) {
  (void)state;
  const int kinds[2] = {RSFD_INTEGRATOR_RKF45, RSFD_INTEGRATOR_RK8PD};
  for (int i = 0; i < 2; ++i) {
    rsfd_sim *s = stiff(kinds[i], 200, 256);
    progress p = {0, 3, 0};
    rsfd_sim_set_progress_callback(s, on_progress, &p);
    assert_int_equal(rsfd_sim_run(s), RSFD_ECANCELLED);
    assert_int_equal(p.calls, 3);
    assert_true(stat(s, RSFD_SIM_STAT_STATUS) == RSFD_ECANCELLED);
    assert_contains(rsfd_sim_errmsg(s), "cancelled by the progress callback");
    const double t = stat(s, RSFD_SIM_STAT_END_TIME);
    assert_true(t > 0 && t < 2 * TEST_PI / 1000);
    const double n = stat(s, RSFD_SIM_STAT_STEPS) + stat(s, RSFD_SIM_STAT_REJECTED_STEPS);
    assert_true(n >= 3 * 1024 && n < 3 * 1024 + 200);
    /* a callback that goes on is called the same way until the budget ends it */
    p = (progress){0, 0, 0};
    rsfd_sim_set(s, RSFD_SIM_MAX_STEPS, 5000);
    assert_limited(s, rsfd_sim_run(s), "5000 steps");
    assert_int_equal(p.calls, 4);
    rsfd_sim_destroy(s);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(bounds_and_defaults),
      cmocka_unit_test(automatic_step_budget),
      cmocka_unit_test(explicit_step_budget),
      cmocka_unit_test(time_limit),
      cmocka_unit_test(progress_cancels_stiff_run),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
