/* The study engine's infill rounds (step 4; docs/sfdopt-study.md, "Infill"):
 * on a function 12 designs cannot fit, rounds are run until the objectives'
 * largest validation error is at most the target or the budget is spent,
 * each round's errors kept; the rounds' designs are training designs, inside
 * the bounds, apart from every other design; none is run where the target
 * is met from the start, or with a budget of 0; a failed infill design is
 * counted and left out; a stop in a round keeps what was done. */
#include <string.h>

#include "test_sfdopt_study_util.h"

/* A narrow peak (objective) and a plane (monitor) on [0, 1]^2: the plane is
 * fitted exactly, the peak is not from 12 designs. Both stay > 0. */
static void peak(const double *x, double *y, double *c) {
  (void)c;
  const double a = x[0] - 0.3, b = x[1] - 0.7;
  y[0] = 1 + 4 * exp(-(a * a + b * b) / (2 * 0.12 * 0.12));
  y[1] = 1 + x[0] + 2 * x[1];
}

/* The phases the callback was given, in order. */
typedef struct phase_log {
  study_test_sim sim;
  int phase[64];
  size_t rows[64], n;
} phase_log;

static int logged_eval(void *ud, int phase, size_t n, const double *x, double *y, double *c,
                       int *status, char *why, size_t why_size) {
  phase_log *l = ud;
  if (l->n < 64) l->phase[l->n] = phase, l->rows[l->n++] = n;
  return study_test_eval(&l->sim, phase, n, x, y, c, status, why, why_size);
}

static sfdopt_study *peak_study(phase_log *l, double budget, double batch, double target) {
  memset(l, 0, sizeof *l);
  l->sim = (study_test_sim){peak, NULL, 2, 2, 0, 0, 0, 0, 0, 0, NULL, 0};
  sfdopt_study *h = study_test_make(&l->sim);
  assert_int_equal(sfdopt_study_set_evaluator(h, logged_eval, l), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set_output(h, 1, "plane", SFDOPT_STUDY_MONITOR, 0, 1, 0),
                   SFDOPT_OK);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_SAMPLES, 12), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_VALIDATION, 10), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_INFILL_BUDGET, budget), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_INFILL_BATCH, batch), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_INFILL_TARGET, target), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_SENSITIVITY_POINTS, 0), SFDOPT_OK);
  return h;
}

static double result(const sfdopt_study *h, sfdopt_study_result_id id) {
  double v = NAN;
  assert_int_equal(sfdopt_study_result(h, id, &v), SFDOPT_OK);
  return v;
}

static void defaults(void **state) {
  (void)state;
  sfdopt_study *h;
  assert_int_equal(sfdopt_study_create(&h, 1, 1), SFDOPT_OK);
  double v, lo, hi;
  assert_int_equal(sfdopt_study_get(h, SFDOPT_STUDY_INFILL_BUDGET, &v), SFDOPT_OK);
  assert_true(v == 80);
  assert_int_equal(sfdopt_study_get(h, SFDOPT_STUDY_INFILL_TARGET, &v), SFDOPT_OK);
  assert_true(v == 0.1);
  assert_int_equal(sfdopt_study_get(h, SFDOPT_STUDY_INFILL_BATCH, &v), SFDOPT_OK);
  assert_true(v == 10);
  assert_int_equal(sfdopt_study_get(h, SFDOPT_STUDY_INFILL_CRITERION, &v), SFDOPT_OK);
  assert_true(v == SFDOPT_STUDY_INFILL_EPE);
  assert_int_equal(sfdopt_study_param_bounds(SFDOPT_STUDY_INFILL_BATCH, &lo, &hi), SFDOPT_OK);
  assert_true(lo == 1 && hi == 1e6);
  static const struct { sfdopt_study_param p; double v; } BAD[] = {
      {SFDOPT_STUDY_INFILL_BUDGET, -1}, {SFDOPT_STUDY_INFILL_BUDGET, 2.5},
      {SFDOPT_STUDY_INFILL_TARGET, -0.1}, {SFDOPT_STUDY_INFILL_TARGET, NAN},
      {SFDOPT_STUDY_INFILL_BATCH, 0},    {SFDOPT_STUDY_INFILL_CRITERION, 2},
      {SFDOPT_STUDY_INFILL_CRITERION, -1}};
  for (size_t i = 0; i < sizeof BAD / sizeof BAD[0]; ++i) {
    assert_int_equal(sfdopt_study_set(h, BAD[i].p, BAD[i].v), SFDOPT_EINVAL);
    assert_contains(sfdopt_study_errmsg(h), "SFDOPT_STUDY_INFILL_");
  }
  assert_int_equal(sfdopt_study_round_count(h), 0);
  assert_int_equal(sfdopt_study_round(h, 0, NULL, NULL, NULL), SFDOPT_EINVAL);
  assert_string_equal(sfdopt_study_infill_end(h), "");
  assert_string_equal(sfdopt_study_infill_end(NULL), "");
  assert_int_equal(sfdopt_study_result(h, SFDOPT_STUDY_RESULT_INFILL_DESIGNS, &v), SFDOPT_EINVAL);
  sfdopt_study_destroy(h);
}

/* The rounds with each criterion (the state: an sfdopt_study_infill_criterion). */
static void rounds_until_target_or_budget(void **state) {
  const int criterion = *(const int *)*state;
  phase_log l;
  sfdopt_study *h = peak_study(&l, 60, 6, 0.02);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_INFILL_CRITERION, criterion), SFDOPT_OK);
  assert_int_equal(sfdopt_study_run(h), SFDOPT_OK);
  const size_t added = (size_t)result(h, SFDOPT_STUDY_RESULT_INFILL_DESIGNS);
  const size_t rounds = (size_t)result(h, SFDOPT_STUDY_RESULT_INFILL_ROUNDS);
  const int met = (int)result(h, SFDOPT_STUDY_RESULT_INFILL_TARGET_MET);
  assert_true(rounds >= 1);
  assert_int_equal(added, 6 * rounds);
  assert_int_equal(sfdopt_study_design_count(h, SFDOPT_STUDY_PHASE_DESIGNS), 12 + added);
  assert_true(result(h, SFDOPT_STUDY_RESULT_EVALUATIONS) >= 12 + 10 + added);
  /* the callback saw the rounds as phase INFILL between validation and
   * verification */
  assert_int_equal(l.phase[0], SFDOPT_STUDY_PHASE_DESIGNS);
  assert_int_equal(l.phase[1], SFDOPT_STUDY_PHASE_VALIDATION);
  for (size_t r = 0; r < rounds; ++r) {
    assert_int_equal(l.phase[2 + r], SFDOPT_STUDY_PHASE_INFILL);
    assert_int_equal(l.rows[2 + r], 6);
  }
  assert_int_equal(l.phase[2 + rounds], SFDOPT_STUDY_PHASE_VERIFICATION);
  /* a round per infill batch plus the first; the last one's errors are the
   * surrogates' own */
  assert_int_equal(sfdopt_study_round_count(h), 1 + rounds);
  double first[2], last[2], mean[2], v;
  size_t n;
  assert_int_equal(sfdopt_study_round(h, 0, &n, NULL, first), SFDOPT_OK);
  assert_int_equal(n, 12);
  assert_true(first[0] > 0.02); /* the peak is missed at first */
  assert_int_equal(sfdopt_study_round(h, rounds, &n, mean, last), SFDOPT_OK);
  assert_int_equal(n, 12 + added);
  assert_int_equal(sfdopt_study_surrogate_get(h, 0, SFDOPT_STUDY_SURROGATE_VALIDATION_MAX, &v),
                   SFDOPT_OK);
  assert_true(v == last[0]);
  assert_int_equal(sfdopt_study_surrogate_get(h, 0, SFDOPT_STUDY_SURROGATE_VALIDATION_MEAN, &v),
                   SFDOPT_OK);
  assert_true(v == mean[0]);
  /* the stop rule: met with the last error <= target, else the budget spent */
  if (met) {
    assert_true(last[0] <= 0.02);
    assert_string_equal(sfdopt_study_infill_end(h), "the target is met");
  } else {
    assert_true(last[0] > 0.02);
    assert_int_equal(added, 60);
    assert_string_equal(sfdopt_study_infill_end(h), "the budget is spent");
  }
  assert_string_equal(sfdopt_study_errmsg(h), ""); /* nothing failed */
  /* the rounds before the last were all over the target */
  for (size_t r = 0; r < rounds; ++r) {
    double e[2];
    assert_int_equal(sfdopt_study_round(h, r, NULL, NULL, e), SFDOPT_OK);
    assert_true(e[0] > 0.02);
  }
  /* infill worked: the peak's largest error (41% on the 12 designs) fell by
   * at least half; with the expected prediction error the target is met
   * (after 36 designs: the variance alone spends the 60 to 2.7%) */
  assert_true(last[0] < 0.5 * first[0]);
  if (criterion == SFDOPT_STUDY_INFILL_EPE) assert_true(met);
  /* the designs: inside the bounds, each at least 1e-6 from every other */
  double x[2 * 72];
  for (size_t i = 0; i < 12 + added; ++i) {
    int st = 1;
    assert_int_equal(sfdopt_study_design(h, SFDOPT_STUDY_PHASE_DESIGNS, i, &x[2 * i], NULL, NULL,
                                         &st), SFDOPT_OK);
    assert_int_equal(st, 0);
    assert_true(x[2 * i] >= 0 && x[2 * i] <= 1 && x[2 * i + 1] >= 0 && x[2 * i + 1] <= 1);
    for (size_t j = 0; j < i; ++j)
      assert_true(fmax(fabs(x[2 * i] - x[2 * j]), fabs(x[2 * i + 1] - x[2 * j + 1])) > 1e-6);
  }
  sfdopt_study_destroy(h);
}

/* The plane alone as the objective: every surrogate fits it, no round. */
static void no_round_when_met(void **state) {
  (void)state;
  phase_log l;
  sfdopt_study *h = peak_study(&l, 60, 6, 0.02);
  assert_int_equal(sfdopt_study_set_output(h, 0, "peak", SFDOPT_STUDY_MONITOR, 0, 1, 0),
                   SFDOPT_OK);
  assert_int_equal(sfdopt_study_set_output(h, 1, "plane", SFDOPT_STUDY_OBJECTIVE, 0, 1, 0),
                   SFDOPT_OK);
  assert_int_equal(sfdopt_study_run(h), SFDOPT_OK);
  assert_true(result(h, SFDOPT_STUDY_RESULT_INFILL_TARGET_MET) == 1);
  assert_true(result(h, SFDOPT_STUDY_RESULT_INFILL_ROUNDS) == 0);
  assert_int_equal(sfdopt_study_round_count(h), 1);
  assert_int_equal(sfdopt_study_design_count(h, SFDOPT_STUDY_PHASE_DESIGNS), 12);
  assert_string_equal(sfdopt_study_infill_end(h), "the target is met");
  /* the peak, a monitor, may miss by far: it is not the stop rule's */
  double e[2];
  assert_int_equal(sfdopt_study_round(h, 0, NULL, NULL, e), SFDOPT_OK);
  assert_true(e[1] <= 0.02);
  sfdopt_study_destroy(h);
}

/* Budget 0, or no validation designs: no round, the target not met. */
static void off(void **state) {
  (void)state;
  for (int t = 0; t < 2; ++t) {
    phase_log l;
    sfdopt_study *h = peak_study(&l, t == 0 ? 0 : 60, 6, 0.02);
    if (t == 1) assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_VALIDATION, 0), SFDOPT_OK);
    assert_int_equal(sfdopt_study_run(h), SFDOPT_OK);
    assert_true(result(h, SFDOPT_STUDY_RESULT_INFILL_ROUNDS) == 0);
    assert_true(result(h, SFDOPT_STUDY_RESULT_INFILL_TARGET_MET) == 0);
    assert_int_equal(sfdopt_study_design_count(h, SFDOPT_STUDY_PHASE_DESIGNS), 12);
    assert_int_equal(sfdopt_study_round_count(h), 1);
    double e[2];
    assert_int_equal(sfdopt_study_round(h, 0, NULL, NULL, e), SFDOPT_OK);
    assert_true(t == 0 ? e[0] > 0.02 : isnan(e[0])); /* nothing validated without designs */
    assert_string_equal(sfdopt_study_infill_end(h), t == 0
                                                        ? "infill is off (SFDOPT_STUDY_INFILL_BUDGET 0)"
                                                        : "no validation designs");
    sfdopt_study_destroy(h);
  }
}

/* A budget that is not a multiple of the batch: the last round is short. */
static void short_last_round(void **state) {
  (void)state;
  phase_log l;
  sfdopt_study *h = peak_study(&l, 7, 5, 0); /* a target of 0 is never met */
  assert_int_equal(sfdopt_study_run(h), SFDOPT_OK);
  assert_true(result(h, SFDOPT_STUDY_RESULT_INFILL_ROUNDS) == 2);
  assert_true(result(h, SFDOPT_STUDY_RESULT_INFILL_DESIGNS) == 7);
  assert_int_equal(l.rows[2], 5);
  assert_int_equal(l.rows[3], 2);
  sfdopt_study_destroy(h);
}

static int fails_right(const double *x) { return x[0] > 0.8; }

/* Failed infill designs are counted with the training designs' and left out. */
static void failed_infill_designs(void **state) {
  (void)state;
  phase_log l;
  sfdopt_study *h = peak_study(&l, 30, 10, 0);
  l.sim.fails = fails_right;
  assert_int_equal(sfdopt_study_run(h), SFDOPT_OK);
  const size_t n = sfdopt_study_design_count(h, SFDOPT_STUDY_PHASE_DESIGNS);
  assert_int_equal(n, 42);
  size_t failed = 0;
  for (size_t i = 0; i < n; ++i) {
    int st;
    double x[2], pred[2];
    assert_int_equal(sfdopt_study_design(h, SFDOPT_STUDY_PHASE_DESIGNS, i, x, NULL, pred, &st),
                     SFDOPT_OK);
    assert_int_equal(st != 0, x[0] > 0.8);
    assert_int_equal(isnan(pred[0]), st != 0); /* leave-one-out values for the others */
    failed += st != 0;
  }
  assert_true(failed > 0);
  assert_true(result(h, SFDOPT_STUDY_RESULT_FAILED_DESIGNS) == (double)failed);
  sfdopt_study_destroy(h);
}

/* A stop asked for inside an infill batch: the batch kept, ECANCELLED, the
 * validation step not done. */
static void stop_in_a_round(void **state) {
  (void)state;
  phase_log l;
  sfdopt_study *h = peak_study(&l, 60, 6, 0);
  l.sim.stop_in_batch = h;
  l.sim.stop_phase = SFDOPT_STUDY_PHASE_INFILL;
  assert_int_equal(sfdopt_study_run(h), SFDOPT_ECANCELLED);
  assert_contains(sfdopt_study_errmsg(h), "validation");
  assert_true(result(h, SFDOPT_STUDY_RESULT_STEP) == SFDOPT_STUDY_STEP_SURROGATES);
  assert_int_equal(sfdopt_study_design_count(h, SFDOPT_STUDY_PHASE_DESIGNS), 18);
  int st = 1;
  assert_int_equal(sfdopt_study_design(h, SFDOPT_STUDY_PHASE_DESIGNS, 17, NULL, NULL, NULL, &st),
                   SFDOPT_OK);
  assert_int_equal(st, 0);
  assert_int_equal(sfdopt_study_round_count(h), 0); /* step 4 not done */
  sfdopt_study_destroy(h);
}

/* Positive on every hypercube design (x0 >= 1/24), not near x0 = 0. */
static void ramp(const double *x, double *y, double *c) {
  (void)c;
  y[0] = x[0] - 0.04 + 0.01 * x[1];
  y[1] = 1 + x[1];
}

/* A round whose designs no surrogate form fits (ln of a value <= 0, the
 * logarithm forced): the run fails, naming it, and the surrogates, their
 * leave-one-out values and the rounds before stay as they were. */
static void failed_refit_keeps_surrogates(void **state) {
  (void)state;
  phase_log l;
  sfdopt_study *h = peak_study(&l, 12, 6, 0);
  l.sim.f = ramp;
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_OUTPUT_TRANSFORM, SFDOPT_STUDY_FIT_LOG),
                   SFDOPT_OK);
  const int rc = sfdopt_study_run(h);
  size_t below = 0, n = sfdopt_study_design_count(h, SFDOPT_STUDY_PHASE_DESIGNS);
  for (size_t i = 12; i < n; ++i) {
    double y[2];
    assert_int_equal(sfdopt_study_design(h, SFDOPT_STUDY_PHASE_DESIGNS, i, NULL, y, NULL, NULL),
                     SFDOPT_OK);
    below += y[0] <= 0;
  }
  assert_true(below > 0); /* the variance is largest at the edge x0 = 0 */
  assert_int_equal(rc, SFDOPT_EINVAL);
  assert_contains(sfdopt_study_errmsg(h), "no candidate could be fitted");
  assert_true(result(h, SFDOPT_STUDY_RESULT_STEP) == SFDOPT_STUDY_STEP_SURROGATES);
  double v, x[2] = {0.5, 0.5}, p[2];
  assert_int_equal(sfdopt_study_surrogate_get(h, 0, SFDOPT_STUDY_SURROGATE_TRANSFORM, &v),
                   SFDOPT_OK);
  assert_true(v == SFDOPT_STUDY_FIT_LOG);
  assert_int_equal(sfdopt_study_predict(h, x, p), SFDOPT_OK);
  assert_true(fabs(p[0] - 0.465) < 0.05);
  for (size_t i = 0; i < 12; ++i) { /* the first designs' leave-one-out values kept */
    double pred[2];
    assert_int_equal(sfdopt_study_design(h, SFDOPT_STUDY_PHASE_DESIGNS, i, NULL, NULL, pred, NULL),
                     SFDOPT_OK);
    assert_true(isfinite(pred[0]));
  }
  sfdopt_study_destroy(h);
}

/* Branin's function (Jones et al. 1998), 0.398 to 308 on [-5, 10] x [0, 15]. */
static void branin(const double *x, double *y, double *c) {
  (void)c;
  const double pi = 3.14159265358979323846, b = 5.1 / (4 * pi * pi), cc = 5 / pi;
  const double u = x[1] - b * x[0] * x[0] + cc * x[0] - 6;
  y[0] = u * u + 10 * (1 - 1 / (8 * pi)) * cos(x[0]) + 10;
  y[1] = 1;
}

/* On 12 designs leave-one-out takes a GP of ln y for Branin's function,
 * whose refits stay far off (above 40% on the validation designs up to 72
 * designs); chosen again as the designs grow (at 18, then 30) it becomes a
 * GP of y, within the 2% target on 36. With 5 infill designs (17 < 1.5 x 12)
 * the form stays. */
static void chosen_again_as_designs_grow(void **state) {
  (void)state;
  for (int t = 0; t < 2; ++t) {
    phase_log l;
    sfdopt_study *h = peak_study(&l, t == 0 ? 60 : 5, t == 0 ? 6 : 5, 0.02);
    l.sim.f = branin;
    assert_int_equal(sfdopt_study_set_variable(h, 0, NULL, -5, 10, SFDOPT_STUDY_LINEAR),
                     SFDOPT_OK);
    assert_int_equal(sfdopt_study_set_variable(h, 1, NULL, 0, 15, SFDOPT_STUDY_LINEAR),
                     SFDOPT_OK);
    assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_VALIDATION, 20), SFDOPT_OK);
    assert_int_equal(sfdopt_study_set_seed(h, 1000), SFDOPT_OK);
    assert_int_equal(sfdopt_study_run(h), SFDOPT_OK);
    double tr, e0[2], e[2];
    assert_int_equal(sfdopt_study_surrogate_get(h, 0, SFDOPT_STUDY_SURROGATE_TRANSFORM, &tr),
                     SFDOPT_OK);
    assert_int_equal(sfdopt_study_round(h, 0, NULL, NULL, e0), SFDOPT_OK);
    assert_int_equal(sfdopt_study_round(h, sfdopt_study_round_count(h) - 1, NULL, NULL, e),
                     SFDOPT_OK);
    assert_true(e0[0] > 1); /* the first fit misses by over 100% */
    if (t == 0) {
      assert_true(tr == SFDOPT_STUDY_FIT_LINEAR);
      assert_true(result(h, SFDOPT_STUDY_RESULT_INFILL_TARGET_MET) == 1);
      assert_true(e[0] <= 0.02);
      assert_true(result(h, SFDOPT_STUDY_RESULT_INFILL_DESIGNS) <= 36);
    } else {
      assert_true(tr == SFDOPT_STUDY_FIT_LOG); /* refitted in the form of 12 designs */
      assert_int_equal(sfdopt_study_design_count(h, SFDOPT_STUDY_PHASE_DESIGNS), 17);
    }
    sfdopt_study_destroy(h);
  }
}

/* The same settings and seed give the same designs. */
static void deterministic(void **state) {
  (void)state;
  phase_log l1, l2;
  sfdopt_study *a = peak_study(&l1, 24, 6, 0), *b = peak_study(&l2, 24, 6, 0);
  assert_int_equal(sfdopt_study_run(a), SFDOPT_OK);
  assert_int_equal(sfdopt_study_run(b), SFDOPT_OK);
  for (size_t i = 0; i < 36; ++i) {
    double xa[2], xb[2];
    assert_int_equal(sfdopt_study_design(a, SFDOPT_STUDY_PHASE_DESIGNS, i, xa, NULL, NULL, NULL),
                     SFDOPT_OK);
    assert_int_equal(sfdopt_study_design(b, SFDOPT_STUDY_PHASE_DESIGNS, i, xb, NULL, NULL, NULL),
                     SFDOPT_OK);
    assert_memory_equal(xa, xb, sizeof xa);
  }
  sfdopt_study_destroy(a);
  sfdopt_study_destroy(b);
}

int main(void) {
  static int EPE = SFDOPT_STUDY_INFILL_EPE, VARIANCE = SFDOPT_STUDY_INFILL_VARIANCE;
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(defaults),
      cmocka_unit_test_prestate(rounds_until_target_or_budget, &EPE),
      cmocka_unit_test_prestate(rounds_until_target_or_budget, &VARIANCE),
      cmocka_unit_test(no_round_when_met), cmocka_unit_test(off),
      cmocka_unit_test(short_last_round),  cmocka_unit_test(failed_infill_designs),
      cmocka_unit_test(stop_in_a_round),   cmocka_unit_test(deterministic),
      cmocka_unit_test(failed_refit_keeps_surrogates), cmocka_unit_test(chosen_again_as_designs_grow),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
