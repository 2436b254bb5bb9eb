/* The study engine's bad input: every setter's rejections (the message names
 * the parameter and the value, the handle is unchanged), runs that cannot
 * start, getters before a run, and the static names. */
#include <float.h>

#include "test_sfdopt_study_util.h"

static void plane(const double *x, double *y, double *c) {
  (void)c;
  y[0] = 1 + x[0] + x[1];
  y[1] = x[0];
}

static void create_and_destroy(void **state) {
  (void)state;
  sfdopt_study *h = (sfdopt_study *)1;
  assert_int_equal(sfdopt_study_create(&h, 0, 1), SFDOPT_EINVAL);
  assert_null(h);
  assert_int_equal(sfdopt_study_create(&h, 1, 0), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_study_create(&h, 1001, 1), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_study_create(&h, 1, 1001), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_study_create(NULL, 1, 1), SFDOPT_EINVAL);
  sfdopt_study_destroy(NULL);
  assert_int_equal(sfdopt_study_create(&h, 3, 2), SFDOPT_OK);
  assert_int_equal(sfdopt_study_var_count(h), 3);
  assert_int_equal(sfdopt_study_output_count(h), 2);
  assert_string_equal(sfdopt_study_errmsg(h), "");
  const char *name;
  double lo, hi, limit, weight;
  int layout, role;
  size_t comp;
  assert_int_equal(sfdopt_study_get_variable(h, 2, &name, &lo, &hi, &layout), SFDOPT_OK);
  assert_string_equal(name, "x2");
  assert_true(lo == 0 && hi == 1 && layout == SFDOPT_STUDY_LINEAR);
  assert_int_equal(sfdopt_study_get_output(h, 1, &name, &role, &limit, &weight, &comp), SFDOPT_OK);
  assert_string_equal(name, "y1");
  assert_true(role == SFDOPT_STUDY_OBJECTIVE && weight == 1 && comp == 0);
  uint64_t seed = 0;
  assert_int_equal(sfdopt_study_get_seed(h, &seed), SFDOPT_OK);
  assert_true(seed == 1);
  assert_int_equal(sfdopt_study_var_count(NULL), 0);
  assert_string_equal(sfdopt_study_errmsg(NULL), "");
  sfdopt_study_destroy(h);
}

/* The defaults of docs/sfdopt-study.md and the bounds of every option. */
static void options(void **state) {
  (void)state;
  sfdopt_study *h;
  assert_int_equal(sfdopt_study_create(&h, 2, 1), SFDOPT_OK);
  static const struct {
    sfdopt_study_param p;
    double def, lo, hi, bad;
  } T[] = {{SFDOPT_STUDY_SAMPLES, 80, 2, 1e6, 1},
           {SFDOPT_STUDY_VALIDATION, 10, 0, 1e6, -1},
           {SFDOPT_STUDY_OPTIMISER, 0, 0, 2, 3},
           {SFDOPT_STUDY_POPULATION, 40, 4, 1e5, 42.5},
           {SFDOPT_STUDY_GENERATIONS, 200, 0, 1e9, 2e9},
           {SFDOPT_STUDY_CROSSOVER_PROB, 0.9, 0, 1, 1.5},
           {SFDOPT_STUDY_ETA_C, 10, 0, 1000, -0.1},
           {SFDOPT_STUDY_ETA_M, 20, 0, 1000, 1001},
           {SFDOPT_STUDY_CHOICE, 0, 0, 2, 3},
           {SFDOPT_STUDY_CHOICE_OBJECTIVE, 0, 0, 1e6, 0.5},
           {SFDOPT_STUDY_KERNEL, -1, -1, 6, 7},
           {SFDOPT_STUDY_OUTPUT_TRANSFORM, -1, -1, 2, 3},
           {SFDOPT_STUDY_INPUT_MAP, -1, -1, 3, 4},
           {SFDOPT_STUDY_SENSITIVITY_POINTS, 41, 0, 1e6, NAN}};
  for (size_t i = 0; i < sizeof T / sizeof T[0]; ++i) {
    double v, lo, hi;
    assert_int_equal(sfdopt_study_get(h, T[i].p, &v), SFDOPT_OK);
    assert_true(v == T[i].def);
    assert_int_equal(sfdopt_study_param_bounds(T[i].p, &lo, &hi), SFDOPT_OK);
    assert_true(lo == T[i].lo && hi == T[i].hi);
    assert_int_equal(sfdopt_study_set(h, T[i].p, T[i].bad), SFDOPT_EINVAL);
    assert_contains(sfdopt_study_errmsg(h), "sfdopt_study_set: SFDOPT_STUDY_");
    assert_int_equal(sfdopt_study_get(h, T[i].p, &v), SFDOPT_OK);
    assert_true(v == T[i].def); /* unchanged */
  }
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_SAMPLES, 1), SFDOPT_EINVAL);
  assert_contains(sfdopt_study_errmsg(h), "SFDOPT_STUDY_SAMPLES (training designs) = 1");
  assert_contains(sfdopt_study_errmsg(h), "[2, 1e+06]");
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_POPULATION, 42), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_POPULATION, 41), SFDOPT_EINVAL);
  assert_contains(sfdopt_study_errmsg(h), "SFDOPT_STUDY_POPULATION");
  assert_contains(sfdopt_study_errmsg(h), "odd");
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_KERNEL, 0), SFDOPT_EINVAL);
  assert_contains(sfdopt_study_errmsg(h), "SFDOPT_STUDY_KERNEL");
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_INPUT_MAP, SFDOPT_STUDY_FIT_NORM),
                   SFDOPT_EINVAL);
  assert_contains(sfdopt_study_errmsg(h), "SFDOPT_STUDY_INPUT_MAP (input map");
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_SENSITIVITY_POINTS, NAN), SFDOPT_EINVAL);
  assert_contains(sfdopt_study_errmsg(h), "is NaN");
  assert_int_equal(sfdopt_study_set(h, (sfdopt_study_param)99, 1), SFDOPT_EINVAL);
  assert_contains(sfdopt_study_errmsg(h), "unknown parameter id 99");
  double v;
  assert_int_equal(sfdopt_study_get(h, (sfdopt_study_param)99, &v), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_study_param_bounds((sfdopt_study_param)0, NULL, NULL), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_study_set(NULL, SFDOPT_STUDY_SAMPLES, 10), SFDOPT_EINVAL);
  sfdopt_study_destroy(h);
}

static void variables_outputs_start(void **state) {
  (void)state;
  sfdopt_study *h;
  assert_int_equal(sfdopt_study_create(&h, 2, 2), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set_variable(h, 0, "clearance", 4e-5, 2e-4, SFDOPT_STUDY_LOG),
                   SFDOPT_OK);
  static const struct {
    size_t j;
    double lo, hi;
    int layout;
    const char *says;
  } BAD[] = {{2, 0, 1, 0, "variable 2 does not exist"},
             {0, NAN, 1, 0, "variable 0 (other): bounds [nan, 1] are not finite"},
             {0, 0, INFINITY, 0, "not finite"},
             {0, 1, 1, 0, "need lo < hi"},
             {0, 2, 1, 0, "need lo < hi"},
             {0, 0, 1, 2, "layout 2"},
             {0, 0, 1, SFDOPT_STUDY_LOG, "a log layout needs lo > 0, lo = 0"}};
  for (size_t i = 0; i < sizeof BAD / sizeof BAD[0]; ++i) {
    assert_int_equal(sfdopt_study_set_variable(h, BAD[i].j, "other", BAD[i].lo, BAD[i].hi,
                                               (sfdopt_study_layout)BAD[i].layout),
                     SFDOPT_EINVAL);
    assert_contains(sfdopt_study_errmsg(h), "sfdopt_study_set_variable");
    if (i) assert_contains(sfdopt_study_errmsg(h), BAD[i].says);
    const char *name;
    double lo, hi;
    int layout;
    assert_int_equal(sfdopt_study_get_variable(h, 0, &name, &lo, &hi, &layout), SFDOPT_OK);
    assert_string_equal(name, "clearance");
    assert_true(lo == 4e-5 && hi == 2e-4 && layout == SFDOPT_STUDY_LOG);
  }
  assert_contains(sfdopt_study_errmsg(h), "needs lo > 0");
  /* NULL keeps the name */
  assert_int_equal(sfdopt_study_set_variable(h, 0, NULL, 5e-5, 2e-4, SFDOPT_STUDY_LOG), SFDOPT_OK);
  const char *name;
  assert_int_equal(sfdopt_study_get_variable(h, 0, &name, NULL, NULL, NULL), SFDOPT_OK);
  assert_string_equal(name, "clearance");
  assert_int_equal(sfdopt_study_get_variable(h, 2, &name, NULL, NULL, NULL), SFDOPT_EINVAL);

  static const struct {
    size_t k;
    int role;
    double limit, weight;
    size_t comp;
    const char *says;
  } BADO[] = {{2, 0, 0, 1, 0, "output 2 does not exist"},
              {0, 4, 0, 1, 0, "role 4"},
              {0, -1, 0, 1, 0, "role -1"},
              {0, SFDOPT_STUDY_UPPER, NAN, 1, 0, "limit = nan, must be finite"},
              {0, SFDOPT_STUDY_LOWER, INFINITY, 1, 0, "limit = inf"},
              {0, 0, 0, -1, 0, "weight = -1, must be finite and >= 0"},
              {0, 0, 0, NAN, 0, "weight = nan"},
              {0, 0, 0, 1, 1, "components = 1, must be 0 or 2 to 1000"},
              {0, 0, 0, 1, 1001, "components = 1001"}};
  assert_int_equal(sfdopt_study_set_output(h, 0, "amp", SFDOPT_STUDY_OBJECTIVE, 0, 2, 2),
                   SFDOPT_OK);
  for (size_t i = 0; i < sizeof BADO / sizeof BADO[0]; ++i) {
    assert_int_equal(sfdopt_study_set_output(h, BADO[i].k, "other", (sfdopt_study_role)BADO[i].role,
                                             BADO[i].limit, BADO[i].weight, BADO[i].comp),
                     SFDOPT_EINVAL);
    assert_contains(sfdopt_study_errmsg(h), "sfdopt_study_set_output");
    assert_contains(sfdopt_study_errmsg(h), BADO[i].says);
    int role;
    double limit, weight;
    size_t comp;
    assert_int_equal(sfdopt_study_get_output(h, 0, &name, &role, &limit, &weight, &comp), SFDOPT_OK);
    assert_string_equal(name, "amp");
    assert_true(role == SFDOPT_STUDY_OBJECTIVE && weight == 2 && comp == 2);
  }
  /* a monitor's limit is not checked (it has none) */
  assert_int_equal(sfdopt_study_set_output(h, 1, NULL, SFDOPT_STUDY_MONITOR, NAN, 0, 0), SFDOPT_OK);

  const double out[2] = {1e-4, 2}, in[2] = {1e-4, 0.5};
  assert_int_equal(sfdopt_study_set_start(h, out), SFDOPT_EINVAL);
  assert_contains(sfdopt_study_errmsg(h), "x[1] (x1) = 2 is outside its bounds [0, 1]");
  assert_int_equal(sfdopt_study_set_start(h, NULL), SFDOPT_EINVAL);
  assert_contains(sfdopt_study_errmsg(h), "x is NULL");
  double s[2];
  assert_int_equal(sfdopt_study_get_start(h, s), SFDOPT_OK);
  assert_close(s[0], sqrt(5e-5 * 2e-4), 1e-14, 1); /* still the midpoint in its layout */
  assert_close(s[1], 0.5, 1e-15, 1);
  assert_int_equal(sfdopt_study_set_start(h, in), SFDOPT_OK);
  assert_int_equal(sfdopt_study_get_start(h, s), SFDOPT_OK);
  assert_true(s[0] == 1e-4 && s[1] == 0.5);
  sfdopt_study_destroy(h);
}

static void runs_that_cannot_start(void **state) {
  (void)state;
  study_test_sim sim = {plane, NULL, 2, 2, 0, 0, 0, 0, 0, 0, NULL, 0};
  sfdopt_study *h;
  assert_int_equal(sfdopt_study_create(&h, 2, 2), SFDOPT_OK);
  assert_int_equal(sfdopt_study_run(h), SFDOPT_EINVAL);
  assert_contains(sfdopt_study_errmsg(h), "no evaluator");
  assert_int_equal(sfdopt_study_set_evaluator(h, study_test_eval, &sim), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_SAMPLES, 20), SFDOPT_OK);
  /* no objective */
  for (size_t k = 0; k < 2; ++k)
    assert_int_equal(sfdopt_study_set_output(h, k, NULL, SFDOPT_STUDY_MONITOR, 0, 1, 0), SFDOPT_OK);
  assert_int_equal(sfdopt_study_run(h), SFDOPT_EINVAL);
  assert_contains(sfdopt_study_errmsg(h), "SFDOPT_STUDY_OBJECTIVE");
  assert_int_equal(sim.batches, 0);
  /* SQP with two objectives; CHOICE_MIN of an objective that is not there */
  for (size_t k = 0; k < 2; ++k)
    assert_int_equal(sfdopt_study_set_output(h, k, NULL, SFDOPT_STUDY_OBJECTIVE, 0, 1, 0), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_OPTIMISER, SFDOPT_STUDY_OPTIMISER_SQP), SFDOPT_OK);
  assert_int_equal(sfdopt_study_run(h), SFDOPT_EINVAL);
  assert_contains(sfdopt_study_errmsg(h), "SQP takes one objective, the study has 2");
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_OPTIMISER, SFDOPT_STUDY_OPTIMISER_AUTO), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_CHOICE, SFDOPT_STUDY_CHOICE_MIN), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_CHOICE_OBJECTIVE, 2), SFDOPT_OK);
  assert_int_equal(sfdopt_study_run(h), SFDOPT_EINVAL);
  assert_contains(sfdopt_study_errmsg(h), "SFDOPT_STUDY_CHOICE_OBJECTIVE = 2");
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_CHOICE, SFDOPT_STUDY_CHOICE_IDEAL), SFDOPT_OK);
  /* a start the bounds moved away from */
  const double start[2] = {0.9, 0.9};
  assert_int_equal(sfdopt_study_set_start(h, start), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set_variable(h, 1, "b", 0, 0.5, SFDOPT_STUDY_LINEAR), SFDOPT_OK);
  assert_int_equal(sfdopt_study_run(h), SFDOPT_EINVAL);
  assert_contains(sfdopt_study_errmsg(h), "x[1] (b) = 0.9 is outside its bounds [0, 0.5]");
  assert_int_equal(sfdopt_study_set_variable(h, 1, "b", 0, 1, SFDOPT_STUDY_LINEAR), SFDOPT_OK);
  /* an all-log input map where a variable's lo is 0; too few samples */
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_INPUT_MAP, SFDOPT_STUDY_FIT_LOG), SFDOPT_OK);
  assert_int_equal(sfdopt_study_run(h), SFDOPT_EINVAL);
  assert_contains(sfdopt_study_errmsg(h), "INPUT_MAP = log needs every lo > 0");
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_INPUT_MAP, SFDOPT_STUDY_AUTO), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_SAMPLES, 5), SFDOPT_OK);
  assert_int_equal(sfdopt_study_run(h), SFDOPT_EINVAL);
  assert_contains(sfdopt_study_errmsg(h), "SFDOPT_STUDY_SAMPLES = 5 is below 2 (n_vars + 1) = 6");
  assert_int_equal(sim.batches, 0);
  /* nothing was run: every result getter refuses */
  double v;
  assert_int_equal(sfdopt_study_result(h, SFDOPT_STUDY_RESULT_STEP, &v), SFDOPT_OK);
  assert_true(v == 0);
  assert_int_equal(sfdopt_study_result(h, SFDOPT_STUDY_RESULT_LHS_MIN_DISTANCE, &v), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_study_result(h, (sfdopt_study_result_id)0, &v), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_study_design_count(h, SFDOPT_STUDY_PHASE_DESIGNS), 0);
  assert_int_equal(sfdopt_study_design(h, SFDOPT_STUDY_PHASE_DESIGNS, 0, NULL, NULL, NULL, NULL),
                   SFDOPT_EINVAL);
  assert_string_equal(sfdopt_study_design_message(h, SFDOPT_STUDY_PHASE_DESIGNS, 0), "");
  assert_int_equal(sfdopt_study_surrogate_get(h, 0, SFDOPT_STUDY_SURROGATE_KERNEL, &v), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_study_predict(h, start, &v), SFDOPT_EINVAL);
  assert_string_equal(sfdopt_study_termination(h), "");
  assert_int_equal(sfdopt_study_front_count(h), 0);
  assert_int_equal(sfdopt_study_rule_count(h), 0);
  assert_int_equal(sfdopt_study_rule_pick(h, 0, NULL, NULL), SFDOPT_EINVAL);
  double x[2];
  assert_int_equal(sfdopt_study_optimum(h, x, NULL), SFDOPT_EINVAL);
  size_t n;
  const double *d;
  assert_int_equal(sfdopt_study_sensitivity(h, 0, &n, &d), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_study_force_stop(NULL), SFDOPT_EINVAL);
  sfdopt_study_destroy(h);
}

/* A setter from inside a run is refused (the callbacks may only read and stop). */
static sfdopt_study *g_self;
static int g_refused;
static int meddle(void *ud, int step, int done) {
  (void)ud;
  if (step == SFDOPT_STUDY_STEP_SURROGATES && !done) {
    g_refused = sfdopt_study_set(g_self, SFDOPT_STUDY_SAMPLES, 10) == SFDOPT_EINVAL &&
                strstr(sfdopt_study_errmsg(g_self), "is running") != NULL &&
                sfdopt_study_run(g_self) == SFDOPT_EINVAL;
  }
  return 0;
}

static void no_setter_while_running(void **state) {
  (void)state;
  study_test_sim sim = {plane, NULL, 2, 2, 0, 0, 0, 0, 0, 0, NULL, 0};
  sfdopt_study *h = study_test_make(&sim);
  assert_int_equal(sfdopt_study_set_output(h, 1, NULL, SFDOPT_STUDY_MONITOR, 0, 1, 0), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_SAMPLES, 20), SFDOPT_OK);
  g_self = h;
  assert_int_equal(sfdopt_study_set_progress_callback(h, meddle, NULL), SFDOPT_OK);
  assert_int_equal(sfdopt_study_run(h), SFDOPT_OK);
  assert_true(g_refused);
  double v;
  assert_int_equal(sfdopt_study_get(h, SFDOPT_STUDY_SAMPLES, &v), SFDOPT_OK);
  assert_true(v == 20);
  sfdopt_study_destroy(h);
}

static void names(void **state) {
  (void)state;
  assert_string_equal(sfdopt_study_fit_name(SFDOPT_STUDY_AUTO), "auto");
  assert_string_equal(sfdopt_study_fit_name(SFDOPT_STUDY_FIT_LINEAR), "linear");
  assert_string_equal(sfdopt_study_fit_name(SFDOPT_STUDY_FIT_LOG), "log");
  assert_string_equal(sfdopt_study_fit_name(SFDOPT_STUDY_FIT_NORM), "norm");
  assert_string_equal(sfdopt_study_fit_name(SFDOPT_STUDY_FIT_LAYOUT), "layout");
  assert_null(sfdopt_study_fit_name(4));
  assert_string_equal(sfdopt_study_choice_name(SFDOPT_STUDY_CHOICE_IDEAL), "ideal");
  assert_string_equal(sfdopt_study_choice_name(SFDOPT_STUDY_CHOICE_IMPROVE), "improve");
  assert_string_equal(sfdopt_study_choice_name(SFDOPT_STUDY_CHOICE_MIN), "min");
  assert_null(sfdopt_study_choice_name(3));
  assert_string_equal(sfdopt_study_optimiser_name(SFDOPT_STUDY_OPTIMISER_SQP), "SQP");
  assert_string_equal(sfdopt_study_optimiser_name(SFDOPT_STUDY_OPTIMISER_NSGA2), "NSGA-II");
  assert_string_equal(sfdopt_study_optimiser_name(SFDOPT_STUDY_OPTIMISER_AUTO), "auto");
  assert_null(sfdopt_study_optimiser_name(-1));
  static const char *const S[] = {"none",         "lhs",    "evaluation",   "surrogates", "validation",
                                  "optimisation", "choice", "verification", "sensitivity"};
  for (int s = 0; s <= SFDOPT_STUDY_STEP_SENSITIVITY; ++s)
    assert_string_equal(sfdopt_study_step_name(s), S[s]);
  assert_null(sfdopt_study_step_name(9));
  assert_null(sfdopt_study_step_name(-1));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(create_and_destroy),      cmocka_unit_test(options),
      cmocka_unit_test(variables_outputs_start), cmocka_unit_test(runs_that_cannot_start),
      cmocka_unit_test(no_setter_while_running), cmocka_unit_test(names)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
