/* The study engine's determinism: the same settings give the same bytes of
 * every result, run after run, on a new handle, whatever order the callback
 * evaluates its rows in, and on any number of threads (SFDOPT_STUDY_THREADS). */
#include <stdlib.h>

#include "test_sfdopt_study_util.h"

/* Two objectives, one with components, a constraint and a monitor. */
static void problem(const double *x, double *y, double *c) {
  c[0] = x[0] - 0.4;
  c[1] = 0.5 * (x[1] - 0.2) + 0.1 * x[2];
  y[0] = 0; /* its norm */
  y[1] = (x[0] - 1) * (x[0] - 1) + x[1] * x[1] + x[2];
  y[2] = x[0] + x[1]; /* >= 0.3 */
  y[3] = x[0] * x[1] * x[2];
}

typedef struct dump {
  unsigned char *p;
  size_t n, cap;
} dump;

static void put(dump *d, const void *v, size_t n) {
  if (d->n + n > d->cap) {
    d->cap = 2 * (d->n + n);
    d->p = realloc(d->p, d->cap);
    assert_non_null(d->p);
  }
  memcpy(d->p + d->n, v, n);
  d->n += n;
}

/* Every result of h, as bytes. */
static dump dump_of(const sfdopt_study *h) {
  dump d = {NULL, 0, 0};
  for (int id = SFDOPT_STUDY_RESULT_STEP; id <= SFDOPT_STUDY_RESULT_INFILL_TARGET_MET; ++id) {
    double v;
    assert_int_equal(sfdopt_study_result(h, (sfdopt_study_result_id)id, &v), SFDOPT_OK);
    put(&d, &v, sizeof v);
  }
  for (int ph = SFDOPT_STUDY_PHASE_DESIGNS; ph <= SFDOPT_STUDY_PHASE_VERIFICATION; ++ph)
    for (size_t i = 0; i < sfdopt_study_design_count(h, (sfdopt_study_phase)ph); ++i) {
      double x[3], y[4], p[4], c[2];
      int st, met;
      assert_int_equal(sfdopt_study_design(h, (sfdopt_study_phase)ph, i, x, y, p, &st), SFDOPT_OK);
      assert_int_equal(sfdopt_study_design_components(h, (sfdopt_study_phase)ph, i, c), SFDOPT_OK);
      assert_int_equal(sfdopt_study_design_feasible(h, (sfdopt_study_phase)ph, i, &met), SFDOPT_OK);
      const char *m = sfdopt_study_design_message(h, (sfdopt_study_phase)ph, i);
      put(&d, x, sizeof x), put(&d, y, sizeof y), put(&d, p, sizeof p), put(&d, c, sizeof c);
      put(&d, &st, sizeof st), put(&d, &met, sizeof met), put(&d, m, strlen(m) + 1);
    }
  for (size_t k = 0; k < 4; ++k)
    for (int f = SFDOPT_STUDY_SURROGATE_KERNEL; f <= SFDOPT_STUDY_SURROGATE_FAMILY; ++f) {
      double v;
      assert_int_equal(sfdopt_study_surrogate_get(h, k, (sfdopt_study_surrogate_field)f, &v),
                       SFDOPT_OK);
      put(&d, &v, sizeof v);
    }
  for (size_t r = 0; r < sfdopt_study_round_count(h); ++r) {
    size_t n;
    double mean[4], max[4];
    assert_int_equal(sfdopt_study_round(h, r, &n, mean, max), SFDOPT_OK);
    put(&d, &n, sizeof n), put(&d, mean, sizeof mean), put(&d, max, sizeof max);
  }
  const char *t = sfdopt_study_termination(h);
  put(&d, t, strlen(t) + 1);
  for (size_t i = 0; i < sfdopt_study_front_count(h); ++i) {
    double x[3], p[4];
    assert_int_equal(sfdopt_study_front(h, i, x, p), SFDOPT_OK);
    put(&d, x, sizeof x), put(&d, p, sizeof p);
  }
  for (size_t r = 0; r < sfdopt_study_rule_count(h); ++r) {
    size_t fi, row;
    assert_int_equal(sfdopt_study_rule_pick(h, r, &fi, &row), SFDOPT_OK);
    put(&d, &fi, sizeof fi), put(&d, &row, sizeof row);
  }
  double x[3], p[4];
  assert_int_equal(sfdopt_study_optimum(h, x, p), SFDOPT_OK);
  put(&d, x, sizeof x), put(&d, p, sizeof p);
  for (size_t j = 0; j < 3; ++j) {
    size_t n;
    const double *s;
    assert_int_equal(sfdopt_study_sensitivity(h, j, &n, &s), SFDOPT_OK);
    put(&d, s, sizeof *s * n * 5);
  }
  return d;
}

static sfdopt_study *make(study_test_sim *sim) {
  sfdopt_study *h = study_test_make(sim);
  assert_int_equal(sfdopt_study_set_variable(h, 2, "c", 0.1, 1, SFDOPT_STUDY_LOG), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set_output(h, 0, "amp", SFDOPT_STUDY_OBJECTIVE, 0, 1, 2), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set_output(h, 2, "sum", SFDOPT_STUDY_LOWER, 0.3, 1, 0), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set_output(h, 3, "prod", SFDOPT_STUDY_MONITOR, 0, 1, 0), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_SAMPLES, 24), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_VALIDATION, 6), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_GENERATIONS, 40), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_SENSITIVITY_POINTS, 7), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set_seed(h, 12345), SFDOPT_OK);
  return h;
}

static void same_bytes(void **state) {
  (void)state;
  study_test_sim sim = {problem, NULL, 3, 4, 2, 0, 0, 0, 0, 0, NULL, 0};
  sfdopt_study *h = make(&sim);
  assert_int_equal(sfdopt_study_run(h), SFDOPT_OK);
  dump a = dump_of(h);
  /* the same handle again */
  assert_int_equal(sfdopt_study_run(h), SFDOPT_OK);
  dump b = dump_of(h);
  assert_int_equal(a.n, b.n);
  assert_memory_equal(a.p, b.p, a.n);
  /* a new handle whose callback goes through its rows backwards */
  study_test_sim rev = sim;
  rev.reverse = 1;
  sfdopt_study *g = make(&rev);
  assert_int_equal(sfdopt_study_run(g), SFDOPT_OK);
  dump c = dump_of(g);
  assert_int_equal(a.n, c.n);
  assert_memory_equal(a.p, c.p, a.n);
  /* and another seed changes them */
  assert_int_equal(sfdopt_study_set_seed(g, 7), SFDOPT_OK);
  assert_int_equal(sfdopt_study_run(g), SFDOPT_OK);
  dump e = dump_of(g);
  assert_true(e.n != a.n || memcmp(e.p, a.p, a.n) != 0);
  free(a.p), free(b.p), free(c.p), free(e.p);
  sfdopt_study_destroy(h);
  sfdopt_study_destroy(g);
}

/* 1, 2 and 5 threads for the surrogates' candidates: the same bytes (the
 * infill rounds, whose refits choose again, included). */
static void same_bytes_on_threads(void **state) {
  (void)state;
  study_test_sim sim = {problem, NULL, 3, 4, 2, 0, 0, 0, 0, 0, NULL, 0};
  dump ref = {NULL, 0, 0};
  static const int THREADS[] = {1, 2, 5};
  for (size_t i = 0; i < sizeof THREADS / sizeof THREADS[0]; ++i) {
    sfdopt_study *h = make(&sim);
    assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_INFILL_TARGET, 0), SFDOPT_OK);
    assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_INFILL_BUDGET, 12), SFDOPT_OK);
    assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_INFILL_BATCH, 6), SFDOPT_OK);
    assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_THREADS, THREADS[i]), SFDOPT_OK);
    assert_int_equal(sfdopt_study_run(h), SFDOPT_OK);
    double rounds;
    assert_int_equal(sfdopt_study_result(h, SFDOPT_STUDY_RESULT_INFILL_ROUNDS, &rounds), SFDOPT_OK);
    assert_true(rounds == 2);
    dump d = dump_of(h);
    if (i == 0) {
      ref = d;
    } else {
      assert_int_equal(ref.n, d.n);
      assert_memory_equal(ref.p, d.p, ref.n);
      free(d.p);
    }
    sfdopt_study_destroy(h);
  }
  free(ref.p);
  double lo, hi;
  assert_int_equal(sfdopt_study_param_bounds(SFDOPT_STUDY_THREADS, &lo, &hi), SFDOPT_OK);
  assert_true(lo == 1 && hi == 256);
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(same_bytes),
                                     cmocka_unit_test(same_bytes_on_threads)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
