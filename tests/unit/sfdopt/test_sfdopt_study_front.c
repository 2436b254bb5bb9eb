/* The study engine with two objectives (NSGA-II on the surrogates):
 * Schaffer's f0 = x0^2 + x1^2, f1 = (x0 - 1)^2 + x1^2 on [-0.5, 1.5] x
 * [-1, 1], whose Pareto set is x1 = 0, x0 = t in [0, 1], its front
 * (t^2, (1 - t)^2), i.e. sqrt(f0) + sqrt(f1) = 1; the predicted front against
 * it (IGD), and each choice rule's pick against the rule's definition
 * (docs/sfdopt-study.md, "Choice rules"). */
#include "rotorsfd/sfdopt/pareto.h"
#include "test_sfdopt_study_util.h"

static void bi(const double *x, double *y, double *c) {
  (void)c;
  y[0] = x[0] * x[0] + x[1] * x[1];
  y[1] = (x[0] - 1) * (x[0] - 1) + x[1] * x[1];
}

static const double W[2] = {1, 2}; /* the objectives' weights */

/* The rule's definition on the front's predictions P (n x 2): the index of
 * the least weighted squared distance to the ideal point of the scaled
 * objectives, among the designs no worse than s (when any is), or of the
 * least objective k then the other. */
static size_t by_definition(size_t rule, size_t n, const double *P, const double *s) {
  double lo[2], hi[2];
  for (int k = 0; k < 2; ++k) {
    lo[k] = hi[k] = P[k];
    for (size_t i = 1; i < n; ++i) lo[k] = fmin(lo[k], P[2 * i + k]), hi[k] = fmax(hi[k], P[2 * i + k]);
  }
  int any = 0;
  for (size_t i = 0; i < n; ++i) any |= P[2 * i] <= s[0] && P[2 * i + 1] <= s[1];
  size_t best = n;
  double bv[2] = {INFINITY, INFINITY};
  for (size_t i = 0; i < n; ++i) {
    double z[2], v[2];
    for (int k = 0; k < 2; ++k) z[k] = (P[2 * i + k] - lo[k]) / (hi[k] > lo[k] ? hi[k] - lo[k] : 1);
    if (rule == 1 && any && !(P[2 * i] <= s[0] && P[2 * i + 1] <= s[1])) continue;
    if (rule < 2) v[0] = W[0] * z[0] * z[0] + W[1] * z[1] * z[1], v[1] = 0;
    else v[0] = z[rule - 2], v[1] = z[3 - rule];
    if (v[0] < bv[0] || (v[0] == bv[0] && v[1] < bv[1])) best = i, bv[0] = v[0], bv[1] = v[1];
  }
  return best;
}

static void pareto_front(void **state) {
  (void)state;
  study_test_sim sim = {bi, NULL, 2, 2, 0, 0, 0, 0, 0, 0, NULL, 0};
  sfdopt_study *h = study_test_make(&sim);
  assert_int_equal(sfdopt_study_set_variable(h, 0, NULL, -0.5, 1.5, SFDOPT_STUDY_LINEAR), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set_variable(h, 1, NULL, -1, 1, SFDOPT_STUDY_LINEAR), SFDOPT_OK);
  for (size_t k = 0; k < 2; ++k)
    assert_int_equal(sfdopt_study_set_output(h, k, NULL, SFDOPT_STUDY_OBJECTIVE, 0, W[k], 0),
                     SFDOPT_OK);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_SAMPLES, 40), SFDOPT_OK);
  /* NSGA-II and the rules are under test, on the RBFs (with their linear
   * tail, within 1e-5 of these quadratics on the validation designs): the
   * GP of constant trend that leave-one-out prefers leaves x1 = -0.11 on its
   * predicted front */
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_SURROGATE_FAMILIES, SFDOPT_STUDY_FAMILY_RBF),
                   SFDOPT_OK);
  const double start[2] = {0.9, 0.9};
  assert_int_equal(sfdopt_study_set_start(h, start), SFDOPT_OK);
  assert_int_equal(sfdopt_study_run(h), SFDOPT_OK);
  double v;
  assert_int_equal(sfdopt_study_result(h, SFDOPT_STUDY_RESULT_OPTIMISER, &v), SFDOPT_OK);
  assert_int_equal((int)v, SFDOPT_STUDY_OPTIMISER_NSGA2);
  assert_int_equal(sfdopt_study_result(h, SFDOPT_STUDY_RESULT_ITERATIONS, &v), SFDOPT_OK);
  assert_int_equal((int)v, 200);
  assert_int_equal(sfdopt_study_result(h, SFDOPT_STUDY_RESULT_SURROGATE_EVALUATIONS, &v),
                   SFDOPT_OK);
  assert_int_equal((int)v, 40 * 201);
  assert_string_equal(sfdopt_study_termination(h), "200 generations");

  const size_t nf = sfdopt_study_front_count(h);
  assert_true(nf >= 20);
  double *P = malloc(sizeof *P * 2 * nf), *X = malloc(sizeof *X * 2 * nf), R[2 * 201];
  for (int i = 0; i <= 200; ++i) {
    const double t = i / 200.0;
    R[2 * i] = t * t, R[2 * i + 1] = (1 - t) * (1 - t);
  }
  /* every predicted front point within 0.01 of the true front (sampled at
   * steps of at most 0.01 in either objective), its design near the Pareto
   * set: NSGA-II's 200 generations leave x1 within 0.1 of 0 (f grows as
   * x1^2) */
  for (size_t i = 0; i < nf; ++i) {
    assert_int_equal(sfdopt_study_front(h, i, &X[2 * i], &P[2 * i]), SFDOPT_OK);
    double d = INFINITY;
    for (int r = 0; r <= 200; ++r) d = fmin(d, hypot(P[2 * i] - R[2 * r], P[2 * i + 1] - R[2 * r + 1]));
    assert_true(d < 0.01);
    assert_true(fabs(X[2 * i + 1]) < 0.1);
    assert_true(X[2 * i] > -0.01 && X[2 * i] < 1.01);
  }
  double igd;
  assert_int_equal(sfdopt_pareto_igd(P, nf, R, 201, 2, &igd), SFDOPT_OK);
  /* 40 individuals along a curve 1.15 long: spacing about 0.03, IGD about a
   * quarter of it, plus the surrogate's error */
  assert_true(igd < 0.03);

  /* each rule: its definition's pick, its design as verified in its row */
  double sp[2];
  assert_int_equal(sfdopt_study_predict(h, start, sp), SFDOPT_OK);
  assert_int_equal(sfdopt_study_rule_count(h), 4);
  const size_t rows = sfdopt_study_design_count(h, SFDOPT_STUDY_PHASE_VERIFICATION);
  assert_true(rows >= 2 && rows <= 5);
  for (size_t r = 0; r < 4; ++r) {
    size_t fi, row;
    assert_int_equal(sfdopt_study_rule_pick(h, r, &fi, &row), SFDOPT_OK);
    assert_int_equal(fi, by_definition(r, nf, P, sp));
    if (r == 0) assert_int_equal(row, 1); /* IDEAL, the default choice, is the optimum */
    double x[2], y[2];
    study_test_verified(h, row, x, y);
    assert_memory_equal(x, &X[2 * fi], sizeof x);
    assert_close(y[1], (x[0] - 1) * (x[0] - 1) + x[1] * x[1], 1e-15, 1);
  }
  /* MIN of objective k: the least predicted objective k on the front */
  for (size_t k = 0; k < 2; ++k) {
    size_t fi;
    assert_int_equal(sfdopt_study_rule_pick(h, 2 + k, &fi, NULL), SFDOPT_OK);
    for (size_t i = 0; i < nf; ++i) assert_true(P[2 * fi + k] <= P[2 * i + k]);
  }
  /* IMPROVE: predicted no worse than the start in both */
  size_t fi;
  assert_int_equal(sfdopt_study_rule_pick(h, 1, &fi, NULL), SFDOPT_OK);
  assert_true(P[2 * fi] <= sp[0] && P[2 * fi + 1] <= sp[1]);
  /* the optimum is the choice's pick; CHOICE = MIN of objective 1 moves it */
  double xo[2];
  assert_int_equal(sfdopt_study_optimum(h, xo, NULL), SFDOPT_OK);
  assert_int_equal(sfdopt_study_rule_pick(h, 0, &fi, NULL), SFDOPT_OK);
  assert_memory_equal(xo, &X[2 * fi], sizeof xo);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_CHOICE, SFDOPT_STUDY_CHOICE_MIN), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_CHOICE_OBJECTIVE, 1), SFDOPT_OK);
  assert_int_equal(sfdopt_study_run(h), SFDOPT_OK);
  size_t row;
  assert_int_equal(sfdopt_study_rule_pick(h, 3, &fi, &row), SFDOPT_OK);
  assert_int_equal(row, 1);
  assert_int_equal(sfdopt_study_optimum(h, xo, NULL), SFDOPT_OK);
  assert_close(xo[0], 1, 0.02, 1); /* least f1: x0 = 1 */
  free(P);
  free(X);
  sfdopt_study_destroy(h);
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(pareto_front)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
