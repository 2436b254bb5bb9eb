/* The study engine stopped: from the progress callback as each step begins
 * and ends, from inside a callback batch, and from a signal handler while
 * NSGA-II runs and while the surrogates are fitted; the results of the
 * steps done stay readable. */
#define _POSIX_C_SOURCE 200809L /* setitimer, sigaction */
#include <signal.h>
#include <sys/time.h>

#include "test_sfdopt_study_util.h"

static void two(const double *x, double *y, double *c) {
  (void)c;
  y[0] = x[0] * x[0] + x[1] * x[1];
  y[1] = (x[0] - 1) * (x[0] - 1) + x[1] * x[1];
}

typedef struct progress_log {
  int stop_step, stop_done; /* answer non-zero at (step, done) */
  int calls[9][2];
  int order_ok, last;       /* begin/end alternate through the steps in order */
} progress_log;

static int progress(void *ud, int step, int done) {
  progress_log *p = ud;
  ++p->calls[step][done];
  const int expect = done ? p->last : p->last + 1; /* a step ends after it begins */
  if (step != expect) p->order_ok = 0;
  p->last = step;
  return step == p->stop_step && done == p->stop_done;
}

static sfdopt_study *make(study_test_sim *sim, progress_log *log) {
  sfdopt_study *h = study_test_make(sim);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_SAMPLES, 16), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_VALIDATION, 4), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_GENERATIONS, 20), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_SENSITIVITY_POINTS, 5), SFDOPT_OK);
  if (log) assert_int_equal(sfdopt_study_set_progress_callback(h, progress, log), SFDOPT_OK);
  return h;
}

/* What a run that has done the steps up to `done` shows. */
static void check_done(const sfdopt_study *h, int done) {
  double v;
  assert_int_equal(sfdopt_study_result(h, SFDOPT_STUDY_RESULT_STEP, &v), SFDOPT_OK);
  assert_int_equal((int)v, done);
  assert_int_equal(sfdopt_study_result(h, SFDOPT_STUDY_RESULT_LHS_MIN_DISTANCE, &v),
                   done >= SFDOPT_STUDY_STEP_LHS ? SFDOPT_OK : SFDOPT_EINVAL);
  assert_int_equal(sfdopt_study_design_count(h, SFDOPT_STUDY_PHASE_DESIGNS),
                   done >= SFDOPT_STUDY_STEP_LHS ? 16 : 0);
  assert_int_equal(sfdopt_study_result(h, SFDOPT_STUDY_RESULT_FAILED_DESIGNS, &v),
                   done >= SFDOPT_STUDY_STEP_EVALUATION ? SFDOPT_OK : SFDOPT_EINVAL);
  if (done >= SFDOPT_STUDY_STEP_EVALUATION) {
    int st;
    double y[2];
    assert_int_equal(sfdopt_study_design(h, SFDOPT_STUDY_PHASE_DESIGNS, 5, NULL, y, NULL, &st),
                     SFDOPT_OK);
    assert_true(st == 0 && isfinite(y[0]));
  }
  assert_int_equal(sfdopt_study_surrogate_get(h, 1, SFDOPT_STUDY_SURROGATE_LOO_MEAN, &v),
                   done >= SFDOPT_STUDY_STEP_SURROGATES ? SFDOPT_OK : SFDOPT_EINVAL);
  if (done >= SFDOPT_STUDY_STEP_SURROGATES) {
    assert_int_equal(sfdopt_study_surrogate_get(h, 1, SFDOPT_STUDY_SURROGATE_VALIDATION_MEAN, &v),
                     SFDOPT_OK);
    assert_true(done >= SFDOPT_STUDY_STEP_VALIDATION ? isfinite(v) : isnan(v));
  }
  assert_int_equal(sfdopt_study_result(h, SFDOPT_STUDY_RESULT_ITERATIONS, &v),
                   done >= SFDOPT_STUDY_STEP_OPTIMISATION ? SFDOPT_OK : SFDOPT_EINVAL);
  assert_true((sfdopt_study_front_count(h) > 0) == (done >= SFDOPT_STUDY_STEP_OPTIMISATION));
  assert_true((sfdopt_study_rule_count(h) == 4) == (done >= SFDOPT_STUDY_STEP_CHOICE));
  /* (a stop inside the verification's batch keeps its rows, step 6 the last done) */
  const size_t rows = sfdopt_study_design_count(h, SFDOPT_STUDY_PHASE_VERIFICATION);
  if (done >= SFDOPT_STUDY_STEP_VERIFICATION) assert_true(rows >= 2);
  if (done < SFDOPT_STUDY_STEP_CHOICE) assert_int_equal(rows, 0);
  size_t n;
  const double *d;
  assert_int_equal(sfdopt_study_sensitivity(h, 1, &n, &d),
                   done >= SFDOPT_STUDY_STEP_SENSITIVITY ? SFDOPT_OK : SFDOPT_EINVAL);
}

static void stop_as_each_step_begins(void **state) {
  (void)state;
  for (int s = SFDOPT_STUDY_STEP_LHS; s <= SFDOPT_STUDY_STEP_SENSITIVITY; ++s) {
    study_test_sim sim = {two, NULL, 2, 2, 0, 0, 0, 0, 0, 0, NULL, 0};
    progress_log log = {s, 0, {{0}}, 1, 0};
    sfdopt_study *h = make(&sim, &log);
    assert_int_equal(sfdopt_study_run(h), SFDOPT_ECANCELLED);
    assert_contains(sfdopt_study_errmsg(h), sfdopt_study_step_name(s));
    assert_true(log.order_ok);
    assert_int_equal(log.calls[s][0], 1);
    assert_int_equal(log.calls[s][1], 0);
    check_done(h, s - 1);
    if (s - 1 == SFDOPT_STUDY_STEP_CHOICE)
      assert_int_equal(sfdopt_study_design_count(h, SFDOPT_STUDY_PHASE_VERIFICATION), 0);
    sfdopt_study_destroy(h);
  }
}

static void stop_as_each_step_ends(void **state) {
  (void)state;
  for (int s = SFDOPT_STUDY_STEP_LHS; s <= SFDOPT_STUDY_STEP_SENSITIVITY; ++s) {
    study_test_sim sim = {two, NULL, 2, 2, 0, 0, 0, 0, 0, 0, NULL, 0};
    progress_log log = {s, 1, {{0}}, 1, 0};
    sfdopt_study *h = make(&sim, &log);
    /* after the last step there is nothing left to stop */
    assert_int_equal(sfdopt_study_run(h),
                     s == SFDOPT_STUDY_STEP_SENSITIVITY ? SFDOPT_OK : SFDOPT_ECANCELLED);
    assert_true(log.order_ok);
    assert_int_equal(log.calls[s][1], 1);
    if (s < SFDOPT_STUDY_STEP_SENSITIVITY) assert_int_equal(log.calls[s + 1][0], 0);
    check_done(h, s);
    sfdopt_study_destroy(h);
  }
}

static void stop_inside_a_batch(void **state) {
  (void)state;
  static const int done[] = {0, SFDOPT_STUDY_STEP_LHS, SFDOPT_STUDY_STEP_SURROGATES,
                             SFDOPT_STUDY_STEP_CHOICE};
  for (int phase = SFDOPT_STUDY_PHASE_DESIGNS; phase <= SFDOPT_STUDY_PHASE_VERIFICATION; ++phase) {
    study_test_sim sim = {two, NULL, 2, 2, 0, 0, 0, 0, 0, 0, NULL, 0};
    sfdopt_study *h = make(&sim, NULL);
    sim.stop_in_batch = h;
    sim.stop_phase = phase;
    assert_int_equal(sfdopt_study_run(h), SFDOPT_ECANCELLED);
    assert_contains(sfdopt_study_errmsg(h), "its batch was kept");
    check_done(h, done[phase]);
    /* the batch's results are kept: the caller's rows as it wrote them */
    const size_t n = sfdopt_study_design_count(h, (sfdopt_study_phase)phase);
    assert_true(n > 0);
    for (size_t i = 0; i < n; ++i) {
      double x[2], y[2], t[2];
      int st;
      assert_int_equal(sfdopt_study_design(h, (sfdopt_study_phase)phase, i, x, y, NULL, &st),
                       SFDOPT_OK);
      two(x, t, NULL);
      assert_int_equal(st, 0);
      assert_true(y[0] == t[0] && y[1] == t[1]);
    }
    /* a new run starts with the request cleared */
    sim.stop_in_batch = NULL;
    assert_int_equal(sfdopt_study_force_stop(h), SFDOPT_OK);
    assert_int_equal(sfdopt_study_run(h), SFDOPT_OK);
    check_done(h, SFDOPT_STUDY_STEP_SENSITIVITY);
    sfdopt_study_destroy(h);
  }
}

/* A signal handler's force stop while NSGA-II runs (1e9 generations: only
 * the stop ends it). */
static sfdopt_study *g_study;
static void on_alarm(int sig) {
  (void)sig;
  sfdopt_study_force_stop(g_study);
}
/* SIGALRM force-stops h. */
static void stop_on_alarm(sfdopt_study *h) {
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_alarm;
  sigemptyset(&sa.sa_mask);
  g_study = h;
  assert_int_equal(sigaction(SIGALRM, &sa, NULL), 0);
}
static int arm_timer(void *ud, int step, int done) {
  (void)ud;
  if (step == SFDOPT_STUDY_STEP_OPTIMISATION && !done) {
    struct itimerval t = {{0, 0}, {0, 100000}}; /* 0.1 s */
    setitimer(ITIMER_REAL, &t, NULL);
  }
  return 0;
}

static void stop_inside_nsga2(void **state) {
  (void)state;
  study_test_sim sim = {two, NULL, 2, 2, 0, 0, 0, 0, 0, 0, NULL, 0};
  sfdopt_study *h = make(&sim, NULL);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_GENERATIONS, 1e9), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set_progress_callback(h, arm_timer, NULL), SFDOPT_OK);
  stop_on_alarm(h);
  assert_int_equal(sfdopt_study_run(h), SFDOPT_ECANCELLED);
  assert_contains(sfdopt_study_errmsg(h), "optimisation: stopped (NSGA-II)");
  check_done(h, SFDOPT_STUDY_STEP_VALIDATION);
  sfdopt_study_destroy(h);
}

/* A signal handler's force stop while the surrogates are fitted (kriging
 * candidates on 60 designs: each GP's ten-start likelihood search takes far
 * longer than the 20 ms the timer waits): seen between two candidates' fits,
 * the step ends there, and no surrogate is kept. */
static int arm_timer_surrogates(void *ud, int step, int done) {
  (void)ud;
  if (step == SFDOPT_STUDY_STEP_SURROGATES && !done) {
    struct itimerval t = {{0, 0}, {0, 20000}}; /* 20 ms */
    setitimer(ITIMER_REAL, &t, NULL);
  }
  return 0;
}

static void stop_inside_the_surrogates(void **state) {
  (void)state;
  study_test_sim sim = {two, NULL, 2, 2, 0, 0, 0, 0, 0, 0, NULL, 0};
  sfdopt_study *h = study_test_make(&sim);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_SAMPLES, 60), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_SURROGATE_FAMILIES,
                                    SFDOPT_STUDY_FAMILY_RBF | SFDOPT_STUDY_FAMILY_GP),
                   SFDOPT_OK);
  assert_int_equal(sfdopt_study_set_progress_callback(h, arm_timer_surrogates, NULL), SFDOPT_OK);
  stop_on_alarm(h);
  assert_int_equal(sfdopt_study_run(h), SFDOPT_ECANCELLED);
  assert_contains(sfdopt_study_errmsg(h), "stopped while the surrogates were fitted");
  double v;
  assert_int_equal(sfdopt_study_result(h, SFDOPT_STUDY_RESULT_STEP, &v), SFDOPT_OK);
  assert_int_equal((int)v, SFDOPT_STUDY_STEP_EVALUATION);
  assert_int_equal(sfdopt_study_surrogate_get(h, 0, SFDOPT_STUDY_SURROGATE_LOO_MEAN, &v),
                   SFDOPT_EINVAL);
  sfdopt_study_destroy(h);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(stop_as_each_step_begins), cmocka_unit_test(stop_as_each_step_ends),
      cmocka_unit_test(stop_inside_a_batch), cmocka_unit_test(stop_inside_nsga2),
      cmocka_unit_test(stop_inside_the_surrogates)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
