/* The study engine with one objective (SQP on the surrogates): known interior
 * optima, linear and logarithmic layouts, a monitor, and an output fitted
 * through its components. */
#include "test_sfdopt_study_util.h"

/* f = (x0 - 0.3)^2 + 2 (x1 - 0.6)^2 + 1 on [0, 1]^2: minimum 1 at (0.3, 0.6);
 * a monitor m = x0 + x1. */
static void quadratic(const double *x, double *y, double *c) {
  (void)c;
  y[0] = (x[0] - 0.3) * (x[0] - 0.3) + 2 * (x[1] - 0.6) * (x[1] - 0.6) + 1;
  y[1] = x[0] + x[1];
}

static void interior_optimum(void **state) {
  (void)state;
  study_test_sim sim = {quadratic, NULL, 2, 2, 0, 0, 0, 0, 0, 0, NULL, 0};
  sfdopt_study *h = study_test_make(&sim);
  assert_int_equal(sfdopt_study_set_output(h, 1, "sum", SFDOPT_STUDY_MONITOR, 0, 1, 0), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_SAMPLES, 30), SFDOPT_OK);
  const double start[2] = {0.9, 0.1};
  assert_int_equal(sfdopt_study_set_start(h, start), SFDOPT_OK);
  assert_int_equal(sfdopt_study_run(h), SFDOPT_OK);
  double v;
  assert_int_equal(sfdopt_study_result(h, SFDOPT_STUDY_RESULT_STEP, &v), SFDOPT_OK);
  assert_int_equal((int)v, SFDOPT_STUDY_STEP_SENSITIVITY);
  assert_int_equal(sfdopt_study_result(h, SFDOPT_STUDY_RESULT_OPTIMISER, &v), SFDOPT_OK);
  assert_int_equal((int)v, SFDOPT_STUDY_OPTIMISER_SQP);
  /* 30 + 10 + the start and the optimum (SQP: every rule picks the one end) */
  assert_int_equal(sim.rows, 42);
  assert_int_equal(sfdopt_study_design_count(h, SFDOPT_STUDY_PHASE_VERIFICATION), 2);
  assert_int_equal(sfdopt_study_front_count(h), 1);
  assert_int_equal(sfdopt_study_rule_count(h), 3);
  for (size_t r = 0; r < 3; ++r) {
    size_t fi = 9, row = 9;
    assert_int_equal(sfdopt_study_rule_pick(h, r, &fi, &row), SFDOPT_OK);
    assert_int_equal(fi, 0);
    assert_int_equal(row, 1);
  }
  double x0[2], y0[2], x[2], y[2];
  study_test_verified(h, 0, x0, y0);
  study_test_verified(h, 1, x, y);
  assert_true(x0[0] == 0.9 && x0[1] == 0.1);
  /* the surrogate of a quadratic from 30 designs: the optimum within 0.02 of
   * (0.3, 0.6), its value within 1e-3 of 1, better than the start's 2.13 */
  assert_close(x[0], 0.3, 0.02, 1);
  assert_close(x[1], 0.6, 0.02, 1);
  assert_close(y[0], 1, 1e-3, 1);
  assert_true(y[0] <= y0[0]);
  /* the monitor is fitted and predicted (linear: exactly, to rounding) */
  double p[2];
  assert_int_equal(sfdopt_study_optimum(h, x, p), SFDOPT_OK);
  assert_close(p[1], x[0] + x[1], 1e-9, 1);
  assert_int_equal(sfdopt_study_surrogate_get(h, 1, SFDOPT_STUDY_SURROGATE_LOO_MAX, &v), SFDOPT_OK);
  assert_true(v < 1e-9);
  int met = 0;
  assert_int_equal(sfdopt_study_design_feasible(h, SFDOPT_STUDY_PHASE_VERIFICATION, 1, &met),
                   SFDOPT_OK);
  assert_int_equal(met, 1); /* no constraints */
  assert_contains(sfdopt_study_termination(h), "from the start design");
  assert_contains(sfdopt_study_termination(h), "from the best training design");
  /* validation: 10 designs, the quadratic's surrogate within 1% */
  assert_int_equal(sfdopt_study_design_count(h, SFDOPT_STUDY_PHASE_VALIDATION), 10);
  assert_int_equal(sfdopt_study_surrogate_get(h, 0, SFDOPT_STUDY_SURROGATE_VALIDATION_MAX, &v),
                   SFDOPT_OK);
  assert_true(v < 0.01);
  /* sensitivity: 41 points along each variable, the other at the optimum */
  size_t n = 0;
  const double *d = NULL;
  assert_int_equal(sfdopt_study_sensitivity(h, 0, &n, &d), SFDOPT_OK);
  assert_int_equal(n, 41);
  assert_true(d[0] == 0 && d[3 * 40] == 1);
  assert_close(d[3 * 20], 0.5, 1e-15, 1);
  assert_close(d[3 * 20 + 2], 0.5 + x[1], 1e-9, 1);
  sfdopt_study_destroy(h);
}

/* f = (ln x0 - ln 0.1)^2 + (x1 - 0.5)^2 + 1, x0 in [0.01, 1] laid out
 * logarithmically: minimum 1 at (0.1, 0.5), the middle of x0's layout. */
static void log_quadratic(const double *x, double *y, double *c) {
  (void)c;
  const double l = log(x[0]) - log(0.1);
  y[0] = l * l + (x[1] - 0.5) * (x[1] - 0.5) + 1;
}

static void log_layout(void **state) {
  (void)state;
  study_test_sim sim = {log_quadratic, NULL, 2, 1, 0, 0, 0, 0, 0, 0, NULL, 0};
  sfdopt_study *h = study_test_make(&sim);
  assert_int_equal(sfdopt_study_set_variable(h, 0, "a", 0.01, 1, SFDOPT_STUDY_LOG), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_SAMPLES, 30), SFDOPT_OK);
  double s[2];
  assert_int_equal(sfdopt_study_get_start(h, s), SFDOPT_OK);
  assert_close(s[0], 0.1, 1e-15, 1); /* the midpoint in its layout */
  assert_close(s[1], 0.5, 1e-15, 1);
  s[0] = 0.9;
  s[1] = 0.05;
  assert_int_equal(sfdopt_study_set_start(h, s), SFDOPT_OK);
  assert_int_equal(sfdopt_study_run(h), SFDOPT_OK);
  /* mixed layouts: the layout map is a candidate beside all-linear (all-log
   * is not: x1's lo is 0) */
  double v;
  assert_int_equal(sfdopt_study_surrogate_get(h, 0, SFDOPT_STUDY_SURROGATE_CANDIDATES, &v),
                   SFDOPT_OK);
  assert_int_equal((int)v, 2 * 2 * (6 + 3)); /* maps x transforms (log, linear) x kernels
                                              (6 RBF, 3 GP) */
  assert_int_equal(sfdopt_study_surrogate_get(h, 0, SFDOPT_STUDY_SURROGATE_INPUT_MAP, &v),
                   SFDOPT_OK);
  assert_true((int)v == SFDOPT_STUDY_FIT_LINEAR || (int)v == SFDOPT_STUDY_FIT_LAYOUT);
  /* the training designs are spread evenly in ln x0 */
  size_t below = 0;
  for (size_t i = 0; i < 30; ++i) {
    double x[2];
    assert_int_equal(sfdopt_study_design(h, SFDOPT_STUDY_PHASE_DESIGNS, i, x, NULL, NULL, NULL),
                     SFDOPT_OK);
    below += x[0] < 0.1;
  }
  assert_int_equal(below, 15);
  double x[2], y[2], x0[2], y0[2];
  study_test_verified(h, 0, x0, y0);
  study_test_verified(h, 1, x, y);
  assert_close(x[0], 0.1, 0.05, 1); /* 5% in x0, 0.02 in x1 */
  assert_close(x[1], 0.5, 0.02, 1);
  assert_close(y[0], 1, 2e-3, 1);
  assert_true(y[0] <= y0[0]);
  sfdopt_study_destroy(h);
}

/* An output with two components (cos-like phasor of a design):
 * c = (x0 - 0.3, 2 (x1 - 0.6)), value |c|: a V-shaped minimum 0 at (0.3, 0.6)
 * that the value alone fits badly and the linear components exactly. */
static void phasor(const double *x, double *y, double *c) {
  c[0] = x[0] - 0.3;
  c[1] = 2 * (x[1] - 0.6);
  y[0] = -1; /* the engine takes the norm of the components itself */
}

static void norm_output(void **state) {
  (void)state;
  study_test_sim sim = {phasor, NULL, 2, 1, 2, 0, 0, 0, 0, 0, NULL, 0};
  sfdopt_study *h = study_test_make(&sim);
  assert_int_equal(sfdopt_study_set_output(h, 0, "amp", SFDOPT_STUDY_OBJECTIVE, 0, 1, 2),
                   SFDOPT_OK);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_SAMPLES, 20), SFDOPT_OK);
  assert_int_equal(sfdopt_study_run(h), SFDOPT_OK);
  double v;
  assert_int_equal(sfdopt_study_surrogate_get(h, 0, SFDOPT_STUDY_SURROGATE_TRANSFORM, &v),
                   SFDOPT_OK);
  assert_int_equal((int)v, SFDOPT_STUDY_FIT_NORM);
  /* the design's value is the norm, its components as written */
  double x[2], y[1], c[2];
  assert_int_equal(sfdopt_study_design(h, SFDOPT_STUDY_PHASE_DESIGNS, 3, x, y, NULL, NULL),
                   SFDOPT_OK);
  assert_int_equal(sfdopt_study_design_components(h, SFDOPT_STUDY_PHASE_DESIGNS, 3, c), SFDOPT_OK);
  assert_close(c[0], x[0] - 0.3, 1e-15, 1);
  assert_close(y[0], hypot(x[0] - 0.3, 2 * (x[1] - 0.6)), 1e-15, 1e-300);
  /* predictions of linear components are exact to rounding, anywhere */
  const double pts[3][2] = {{0.1, 0.9}, {0.77, 0.2}, {0.3, 0.6}};
  for (int i = 0; i < 3; ++i) {
    double p;
    assert_int_equal(sfdopt_study_predict(h, pts[i], &p), SFDOPT_OK);
    assert_close(p, hypot(pts[i][0] - 0.3, 2 * (pts[i][1] - 0.6)), 1e-8, 1e-8);
  }
  double xo[2], yo[1];
  study_test_verified(h, 1, xo, yo);
  assert_close(xo[0], 0.3, 1e-3, 1);
  assert_close(xo[1], 0.6, 1e-3, 1);
  assert_true(yo[0] < 2e-3);
  sfdopt_study_destroy(h);
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(interior_optimum),
                                     cmocka_unit_test(log_layout),
                                     cmocka_unit_test(norm_output)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
