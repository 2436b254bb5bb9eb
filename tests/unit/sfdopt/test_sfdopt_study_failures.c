/* The study engine's per-design failures: designs the callback fails are
 * kept with their messages and left out of the surrogates and the
 * validation; too many failures end the run; a callback that returns
 * non-zero ends it too. */
#include "test_sfdopt_study_util.h"

/* A plane, y = 1 + 2 x0 + 3 x1, which the surrogates reproduce exactly: any
 * failed design that leaked into a fit (its y is 1e300) would show. */
static void plane(const double *x, double *y, double *c) {
  (void)c;
  y[0] = 1 + 2 * x[0] + 3 * x[1];
}

static int fails_right(const double *x) { return x[0] > 0.8; }
static int fails_most(const double *x) { return x[0] > 0.15; }
static int fails_all(const double *x) { (void)x; return 1; }

static void failed_designs_kept(void **state) {
  (void)state;
  study_test_sim sim = {plane, fails_right, 2, 1, 0, 0, 0, 0, 0, 0, NULL, 0};
  sfdopt_study *h = study_test_make(&sim);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_SAMPLES, 20), SFDOPT_OK);
  assert_int_equal(sfdopt_study_run(h), SFDOPT_OK);
  size_t failed = 0;
  for (size_t i = 0; i < 20; ++i) {
    double x[2], y, p;
    int st;
    assert_int_equal(sfdopt_study_design(h, SFDOPT_STUDY_PHASE_DESIGNS, i, x, &y, &p, &st),
                     SFDOPT_OK);
    const char *m = sfdopt_study_design_message(h, SFDOPT_STUDY_PHASE_DESIGNS, i);
    if (x[0] > 0.8) {
      ++failed;
      assert_int_equal(st, -7);
      assert_true(isnan(y) && isnan(p));
      assert_contains(m, "is out of the rule");
    } else {
      assert_int_equal(st, 0);
      assert_string_equal(m, "");
      assert_close(y, 1 + 2 * x[0] + 3 * x[1], 1e-15, 1);
      assert_close(p, y, 1e-9, 1); /* leave-one-out of a plane: exact */
    }
  }
  /* centred strata of 20: x0 = (i + 0.5) / 20 > 0.8 for i = 16 .. 19 */
  assert_int_equal(failed, 4);
  double v;
  assert_int_equal(sfdopt_study_result(h, SFDOPT_STUDY_RESULT_FAILED_DESIGNS, &v), SFDOPT_OK);
  assert_int_equal((int)v, 4);
  /* validation: 10 designs, x0 = (i + 0.5) / 10 > 0.8 for i = 8, 9 */
  assert_int_equal(sfdopt_study_result(h, SFDOPT_STUDY_RESULT_FAILED_VALIDATION, &v), SFDOPT_OK);
  assert_int_equal((int)v, 2);
  assert_int_equal(sfdopt_study_surrogate_get(h, 0, SFDOPT_STUDY_SURROGATE_VALIDATION_MAX, &v),
                   SFDOPT_OK);
  assert_true(v < 1e-9); /* the failed ones are not in the statistics */
  assert_int_equal(sfdopt_study_result(h, SFDOPT_STUDY_RESULT_EVALUATIONS, &v), SFDOPT_OK);
  assert_int_equal((int)v, (int)sim.rows);
  /* the surrogate, fitted to the 16 others, is the plane where none was */
  const double far[2] = {0.95, 0.5};
  double p;
  assert_int_equal(sfdopt_study_predict(h, far, &p), SFDOPT_OK);
  assert_close(p, 1 + 2 * 0.95 + 1.5, 1e-9, 1);
  /* the optimum: the corner (0, 0) */
  double x[2], y[1];
  study_test_verified(h, 1, x, y);
  assert_true(x[0] < 1e-6 && x[1] < 1e-6);
  /* a failed verification design: unknown feasibility, -1 only with constraints */
  int met;
  assert_int_equal(sfdopt_study_design_feasible(h, SFDOPT_STUDY_PHASE_DESIGNS, 19, &met),
                   SFDOPT_OK);
  assert_int_equal(met, 1);
  sfdopt_study_destroy(h);
}

/* The plane and a constraint x0 <= 0.5. */
static void plane_and_x0(const double *x, double *y, double *c) {
  plane(x, y, c);
  y[1] = x[0];
}

static void failed_and_constrained(void **state) {
  (void)state;
  study_test_sim sim = {plane_and_x0, fails_right, 2, 2, 0, 0, 0, 0, 0, 0, NULL, 0};
  sfdopt_study *h = study_test_make(&sim);
  assert_int_equal(sfdopt_study_set_output(h, 1, "x0", SFDOPT_STUDY_UPPER, 0.5, 1, 0), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_SAMPLES, 20), SFDOPT_OK);
  assert_int_equal(sfdopt_study_run(h), SFDOPT_OK);
  for (size_t i = 0; i < 20; ++i) {
    double x[2];
    int met;
    assert_int_equal(sfdopt_study_design(h, SFDOPT_STUDY_PHASE_DESIGNS, i, x, NULL, NULL, NULL),
                     SFDOPT_OK);
    assert_int_equal(sfdopt_study_design_feasible(h, SFDOPT_STUDY_PHASE_DESIGNS, i, &met),
                     SFDOPT_OK);
    assert_int_equal(met, x[0] > 0.8 ? -1 : x[0] <= 0.5);
  }
  sfdopt_study_destroy(h);
}

static void too_many_failures(void **state) {
  (void)state;
  study_test_sim sim = {plane, fails_most, 2, 1, 0, 0, 0, 0, 0, 0, NULL, 0};
  sfdopt_study *h = study_test_make(&sim);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_SAMPLES, 20), SFDOPT_OK);
  /* x0 = (i + 0.5) / 20 <= 0.15 for i = 0, 1, 2: 3 succeed, 2 (2 + 1) = 6 needed */
  assert_int_equal(sfdopt_study_run(h), SFDOPT_EINFEASIBLE);
  assert_contains(sfdopt_study_errmsg(h), "surrogates");
  assert_contains(sfdopt_study_errmsg(h), "only 3 of 20");
  assert_contains(sfdopt_study_errmsg(h), "is out of the rule");
  double v;
  assert_int_equal(sfdopt_study_result(h, SFDOPT_STUDY_RESULT_STEP, &v), SFDOPT_OK);
  assert_int_equal((int)v, SFDOPT_STUDY_STEP_EVALUATION);
  assert_int_equal(sfdopt_study_result(h, SFDOPT_STUDY_RESULT_FAILED_DESIGNS, &v), SFDOPT_OK);
  assert_int_equal((int)v, 17);
  assert_int_equal(sfdopt_study_surrogate_get(h, 0, SFDOPT_STUDY_SURROGATE_KERNEL, &v),
                   SFDOPT_EINVAL);
  sfdopt_study_destroy(h);
}

static void rerun_all_failing(void **state) {
  (void)state;
  study_test_sim sim = {plane, NULL, 2, 1, 0, 0, 0, 0, 0, 0, NULL, 0};
  sfdopt_study *h = study_test_make(&sim);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_SAMPLES, 20), SFDOPT_OK);
  assert_int_equal(sfdopt_study_run(h), SFDOPT_OK);
  sim.fails = fails_all;
  /* a second run: every design fails, too few for the surrogates */
  assert_int_equal(sfdopt_study_run(h), SFDOPT_EINFEASIBLE);
  sfdopt_study_destroy(h);
}

static int fails_validation(void *ud, int phase, size_t n, const double *x, double *y, double *c,
                            int *status, char *why, size_t why_size) {
  const int rc = study_test_eval(ud, phase, n, x, y, c, status, why, why_size);
  for (size_t i = 0; phase == SFDOPT_STUDY_PHASE_VALIDATION && i < n; ++i) {
    status[i] = -1; /* no message: the engine writes one */
  }
  return rc;
}

static void nothing_validated(void **state) {
  (void)state;
  study_test_sim sim = {plane, NULL, 2, 1, 0, 0, 0, 0, 0, 0, NULL, 0};
  sfdopt_study *h = study_test_make(&sim);
  assert_int_equal(sfdopt_study_set_evaluator(h, fails_validation, &sim), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_SAMPLES, 20), SFDOPT_OK);
  assert_int_equal(sfdopt_study_run(h), SFDOPT_OK);
  double v;
  for (int f = SFDOPT_STUDY_SURROGATE_VALIDATION_MEAN; f <= SFDOPT_STUDY_SURROGATE_VALIDATION_WORST;
       ++f) {
    assert_int_equal(sfdopt_study_surrogate_get(h, 0, (sfdopt_study_surrogate_field)f, &v),
                     SFDOPT_OK);
    assert_true(isnan(v));
  }
  assert_contains(sfdopt_study_design_message(h, SFDOPT_STUDY_PHASE_VALIDATION, 0), "status -1");
  sfdopt_study_destroy(h);
}

static void callback_error(void **state) {
  (void)state;
  for (int phase = SFDOPT_STUDY_PHASE_DESIGNS; phase <= SFDOPT_STUDY_PHASE_VERIFICATION; ++phase) {
    study_test_sim sim = {plane, NULL, 2, 1, 0, 0, 5, phase, 0, 0, NULL, 0};
    sfdopt_study *h = study_test_make(&sim);
    assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_SAMPLES, 20), SFDOPT_OK);
    assert_int_equal(sfdopt_study_run(h), SFDOPT_ECALLBACK);
    assert_contains(sfdopt_study_errmsg(h), "returned 5");
    double v;
    static const int done[] = {0, SFDOPT_STUDY_STEP_LHS, SFDOPT_STUDY_STEP_SURROGATES,
                               SFDOPT_STUDY_STEP_CHOICE};
    assert_int_equal(sfdopt_study_result(h, SFDOPT_STUDY_RESULT_STEP, &v), SFDOPT_OK);
    assert_int_equal((int)v, done[phase]);
    /* the discarded batch: its designs not evaluated */
    int st;
    if (phase != SFDOPT_STUDY_PHASE_VERIFICATION) {
      assert_int_equal(sfdopt_study_design(h, (sfdopt_study_phase)phase, 0, NULL, NULL, NULL, &st),
                       SFDOPT_OK);
      assert_int_equal(st, SFDOPT_STUDY_NOT_EVALUATED);
      assert_string_equal(sfdopt_study_design_message(h, (sfdopt_study_phase)phase, 0),
                          "not evaluated");
    }
    sfdopt_study_destroy(h);
  }
}

/* A design the callback calls successful but gives a NaN: failed by the engine. */
static void nan_plane(const double *x, double *y, double *c) {
  plane(x, y, c);
  if (x[1] > 0.9) y[0] = NAN;
}

static void nonfinite_value(void **state) {
  (void)state;
  study_test_sim sim = {nan_plane, NULL, 2, 1, 0, 0, 0, 0, 0, 0, NULL, 0};
  sfdopt_study *h = study_test_make(&sim);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_SAMPLES, 20), SFDOPT_OK);
  assert_int_equal(sfdopt_study_run(h), SFDOPT_OK);
  double v;
  assert_int_equal(sfdopt_study_result(h, SFDOPT_STUDY_RESULT_FAILED_DESIGNS, &v), SFDOPT_OK);
  assert_int_equal((int)v, 2); /* x1 = 0.925, 0.975 */
  size_t n_nan = 0;
  for (size_t i = 0; i < 20; ++i) {
    int st;
    assert_int_equal(sfdopt_study_design(h, SFDOPT_STUDY_PHASE_DESIGNS, i, NULL, NULL, NULL, &st),
                     SFDOPT_OK);
    if (st == SFDOPT_STUDY_NOT_FINITE) {
      ++n_nan;
      assert_contains(sfdopt_study_design_message(h, SFDOPT_STUDY_PHASE_DESIGNS, i), "y0");
    }
  }
  assert_int_equal(n_nan, 2);
  sfdopt_study_destroy(h);
}

/* An evaluator that gives a positive status (the engine's own range): the
 * design is failed as the callback's, with a message saying so, never read
 * back as "not evaluated". */
static int positive_eval(void *ud, int phase, size_t n, const double *x, double *y, double *c,
                         int *status, char *why, size_t why_size) {
  const int rc = study_test_eval(ud, phase, n, x, y, c, status, why, why_size);
  if (phase == SFDOPT_STUDY_PHASE_DESIGNS) status[0] = SFDOPT_STUDY_NOT_EVALUATED;
  return rc;
}

static void positive_status_refused(void **state) {
  (void)state;
  study_test_sim sim = {plane, NULL, 2, 1, 0, 0, 0, 0, 0, 0, NULL, 0};
  sfdopt_study *h = study_test_make(&sim);
  assert_int_equal(sfdopt_study_set_evaluator(h, positive_eval, &sim), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_SAMPLES, 20), SFDOPT_OK);
  assert_int_equal(sfdopt_study_run(h), SFDOPT_OK);
  int st;
  assert_int_equal(sfdopt_study_design(h, SFDOPT_STUDY_PHASE_DESIGNS, 0, NULL, NULL, NULL, &st),
                   SFDOPT_OK);
  assert_int_equal(st, SFDOPT_ECALLBACK);
  assert_contains(sfdopt_study_design_message(h, SFDOPT_STUDY_PHASE_DESIGNS, 0),
                  "status 1, which is not 0 or negative");
  double v;
  assert_int_equal(sfdopt_study_result(h, SFDOPT_STUDY_RESULT_FAILED_DESIGNS, &v), SFDOPT_OK);
  assert_int_equal((int)v, 1);
  sfdopt_study_destroy(h);
}

/* A setter that changes the outputs' components or a variable's bounds
 * discards the last run's results, which were laid out for the old ones. */
static void setters_discard_results(void **state) {
  (void)state;
  study_test_sim sim = {plane, NULL, 2, 1, 0, 0, 0, 0, 0, 0, NULL, 0};
  sfdopt_study *h = study_test_make(&sim);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_SAMPLES, 20), SFDOPT_OK);
  assert_int_equal(sfdopt_study_run(h), SFDOPT_OK);
  assert_int_equal(sfdopt_study_design_count(h, SFDOPT_STUDY_PHASE_DESIGNS), 20);
  assert_int_equal(sfdopt_study_set_output(h, 0, NULL, SFDOPT_STUDY_OBJECTIVE, 0, 1, 2),
                   SFDOPT_OK);
  assert_int_equal(sfdopt_study_design_count(h, SFDOPT_STUDY_PHASE_DESIGNS), 0);
  double c[2], y[1], x[2] = {0.5, 0.5};
  assert_int_not_equal(sfdopt_study_design_components(h, SFDOPT_STUDY_PHASE_DESIGNS, 0, c),
                       SFDOPT_OK);
  assert_int_not_equal(sfdopt_study_predict(h, x, y), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set_output(h, 0, NULL, SFDOPT_STUDY_OBJECTIVE, 0, 1, 0),
                   SFDOPT_OK);
  assert_int_equal(sfdopt_study_run(h), SFDOPT_OK);
  assert_int_equal(sfdopt_study_predict(h, x, y), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set_variable(h, 1, NULL, 0, 2, SFDOPT_STUDY_LINEAR), SFDOPT_OK);
  assert_int_not_equal(sfdopt_study_predict(h, x, y), SFDOPT_OK);
  assert_int_equal(sfdopt_study_design_count(h, SFDOPT_STUDY_PHASE_VERIFICATION), 0);
  sfdopt_study_destroy(h);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(failed_designs_kept), cmocka_unit_test(failed_and_constrained),
      cmocka_unit_test(too_many_failures),   cmocka_unit_test(rerun_all_failing),
      cmocka_unit_test(nothing_validated),   cmocka_unit_test(callback_error),
      cmocka_unit_test(nonfinite_value),     cmocka_unit_test(positive_status_refused),
      cmocka_unit_test(setters_discard_results)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
