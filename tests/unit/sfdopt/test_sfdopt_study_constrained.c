/* The study engine with constraints: min x0 + x1 s.t. x0 x1 >= 0.25 on
 * [0.1, 2]^2, whose optimum (0.5, 0.5) lies on the constraint, as a LOWER
 * bound on x0 x1 and as an UPPER bound on 1 / (x0 x1) <= 4; with SQP (one
 * objective) and NSGA-II (a second objective). The variables are laid out
 * logarithmically, where ln(x0 x1) is linear, so the surrogates can be exact
 * and the test is of the constraint's handling. */
#include "test_sfdopt_study_util.h"

static void lower_form(const double *x, double *y, double *c) {
  (void)c;
  y[0] = x[0] + x[1];
  y[1] = x[0] * x[1];
}

static void upper_form(const double *x, double *y, double *c) {
  (void)c;
  y[0] = x[0] + x[1];
  y[1] = 1 / (x[0] * x[1]);
}

static sfdopt_study *make(study_test_sim *sim, sfdopt_study_role role, double limit) {
  sfdopt_study *h = study_test_make(sim);
  for (size_t j = 0; j < 2; ++j)
    assert_int_equal(sfdopt_study_set_variable(h, j, NULL, 0.1, 2, SFDOPT_STUDY_LOG), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set_output(h, 0, "sum", SFDOPT_STUDY_OBJECTIVE, 0, 1, 0),
                   SFDOPT_OK);
  assert_int_equal(sfdopt_study_set_output(h, 1, "g", role, limit, 1, 0), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_SAMPLES, 20), SFDOPT_OK);
  const double start[2] = {1.5, 1.5}; /* feasible, f = 3 */
  assert_int_equal(sfdopt_study_set_start(h, start), SFDOPT_OK);
  return h;
}

static void check_optimum(const sfdopt_study *h) {
  double x[2], y[2], x0[2], y0[2];
  study_test_verified(h, 0, x0, y0);
  study_test_verified(h, 1, x, y);
  assert_close(x[0], 0.5, 1e-4, 1);
  assert_close(x[1], 0.5, 1e-4, 1);
  assert_close(y[0], 1, 1e-6, 1);
  assert_true(y[0] <= y0[0]);
  int met = -2;
  assert_int_equal(sfdopt_study_design_feasible(h, SFDOPT_STUDY_PHASE_VERIFICATION, 1, &met),
                   SFDOPT_OK);
  assert_int_equal(met, 1);
}

static void sqp_lower(void **state) {
  (void)state;
  study_test_sim sim = {lower_form, NULL, 2, 2, 0, 0, 0, 0, 0, 0, NULL, 0};
  sfdopt_study *h = make(&sim, SFDOPT_STUDY_LOWER, 0.25);
  assert_int_equal(sfdopt_study_run(h), SFDOPT_OK);
  check_optimum(h);
  /* the training designs' feasibility from their values */
  size_t n_met = 0, n_not = 0;
  for (size_t i = 0; i < 20; ++i) {
    double x[2];
    int met;
    assert_int_equal(sfdopt_study_design(h, SFDOPT_STUDY_PHASE_DESIGNS, i, x, NULL, NULL, NULL),
                     SFDOPT_OK);
    assert_int_equal(sfdopt_study_design_feasible(h, SFDOPT_STUDY_PHASE_DESIGNS, i, &met),
                     SFDOPT_OK);
    assert_int_equal(met, x[0] * x[1] >= 0.25);
    n_met += met == 1, n_not += met == 0;
  }
  assert_true(n_met > 0 && n_not > 0);
  sfdopt_study_destroy(h);
}

static void sqp_upper(void **state) {
  (void)state;
  study_test_sim sim = {upper_form, NULL, 2, 2, 0, 0, 0, 0, 0, 0, NULL, 0};
  sfdopt_study *h = make(&sim, SFDOPT_STUDY_UPPER, 4);
  assert_int_equal(sfdopt_study_run(h), SFDOPT_OK);
  check_optimum(h);
  sfdopt_study_destroy(h);
}

/* A second objective, x0 x1 itself (min), against min x0 + x1 and
 * x0 x1 >= 0.25: on the constraint the product is 0.25 whatever the sum, so
 * the feasible front is the one design (0.5, 0.5) ... approached by the
 * population's best; every front design is predicted feasible and every
 * verified one meets the constraint within the surrogates' exactness. */
static void product_objective(const double *x, double *y, double *c) {
  (void)c;
  y[0] = x[0] + x[1];
  y[1] = x[0] * x[1];
  y[2] = x[0] * x[1];
}

static void nsga2_lower(void **state) {
  (void)state;
  study_test_sim sim = {product_objective, NULL, 2, 3, 0, 0, 0, 0, 0, 0, NULL, 0};
  sfdopt_study *h = make(&sim, SFDOPT_STUDY_OBJECTIVE, 0);
  assert_int_equal(sfdopt_study_set_output(h, 2, "g", SFDOPT_STUDY_LOWER, 0.25, 1, 0), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_GENERATIONS, 100), SFDOPT_OK);
  assert_int_equal(sfdopt_study_run(h), SFDOPT_OK);
  double v;
  assert_int_equal(sfdopt_study_result(h, SFDOPT_STUDY_RESULT_OPTIMISER, &v), SFDOPT_OK);
  assert_int_equal((int)v, SFDOPT_STUDY_OPTIMISER_NSGA2);
  const size_t nf = sfdopt_study_front_count(h);
  assert_true(nf >= 1);
  for (size_t i = 0; i < nf; ++i) {
    double x[2], p[3];
    assert_int_equal(sfdopt_study_front(h, i, x, p), SFDOPT_OK);
    assert_true(p[2] >= 0.25);           /* predicted feasible */
    assert_close(p[2], x[0] * x[1], 1e-9, 1); /* exact surrogate */
  }
  /* the least sum (rule MIN of objective 0) is near (0.5, 0.5), sum 1 */
  size_t fi, row;
  assert_int_equal(sfdopt_study_rule_pick(h, 2, &fi, &row), SFDOPT_OK);
  double x[2], y[3];
  study_test_verified(h, row, x, y);
  assert_close(y[0], 1, 0.01, 1);
  assert_true(y[2] >= 0.25 * (1 - 1e-9)); /* predicted feasible, by an exact surrogate */
  for (size_t r = 0; r < sfdopt_study_design_count(h, SFDOPT_STUDY_PHASE_VERIFICATION); ++r) {
    int met;
    assert_int_equal(sfdopt_study_design_feasible(h, SFDOPT_STUDY_PHASE_VERIFICATION, r, &met),
                     SFDOPT_OK);
    assert_int_equal(met, 1);
  }
  sfdopt_study_destroy(h);
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(sqp_lower), cmocka_unit_test(sqp_upper),
                                     cmocka_unit_test(nsga2_lower)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
