/* The RBF surrogate against scipy.interpolate.RBFInterpolator (scipy 1.10.1):
 * predictions of every kernel, tail degrees -1/0/1, smoothing 0 and 1e-3, in
 * 2-D (two outputs, user box and data min/max scaling, and no scaling) and
 * 5-D, from tests/fixtures/rbf_scipy_reference.txt, which
 * examples/peers/rbf_make_reference.py made. Bar: 1e-9 relative. */
#include <stdlib.h>

#include "rotorsfd/sfdopt/rbf.h"
#include "test_util.h"

#define REF_FILE RSFD_SOURCE_DIR "/tests/fixtures/rbf_scipy_reference.txt"

typedef struct ref_set {
  int d, n, m, nt;
  double *lo, *hi, *x, *y, *t;
} ref_set;

static double *read_doubles(FILE *f, size_t count) {
  double *a = malloc(count * sizeof(double));
  assert_non_null(a);
  for (size_t i = 0; i < count; ++i) assert_int_equal(fscanf(f, "%lf", &a[i]), 1);
  return a;
}

/* Skips '#' comment lines, returns the next word (or "" at EOF). */
static const char *next_word(FILE *f, char buf[64]) {
  for (;;) {
    if (fscanf(f, " %63s", buf) != 1) return "";
    if (buf[0] != '#') return buf;
    int c;
    while ((c = fgetc(f)) != EOF && c != '\n') {
    }
  }
}

/* Worst relative error |ours - scipy| / max(|scipy|, 1e-3 * max|y|) of the
 * case just read, all test points and outputs. */
static double run_case(FILE *f, const ref_set *s, int kernel, double eps, int degree,
                       double smoothing, const char *scaling) {
  sfdopt_rbf *h;
  assert_int_equal(sfdopt_rbf_create(&h, (size_t)s->d, (size_t)s->m), SFDOPT_OK);
  assert_int_equal(sfdopt_rbf_set(h, SFDOPT_RBF_KERNEL, kernel), SFDOPT_OK);
  assert_int_equal(sfdopt_rbf_set(h, SFDOPT_RBF_EPSILON, eps), SFDOPT_OK);
  assert_int_equal(sfdopt_rbf_set(h, SFDOPT_RBF_DEGREE, degree), SFDOPT_OK);
  assert_int_equal(sfdopt_rbf_set(h, SFDOPT_RBF_SMOOTHING, smoothing), SFDOPT_OK);
  if (!strcmp(scaling, "box"))
    assert_int_equal(sfdopt_rbf_set_bounds(h, s->lo, s->hi), SFDOPT_OK);
  else if (!strcmp(scaling, "none"))
    assert_int_equal(sfdopt_rbf_set(h, SFDOPT_RBF_UNIT_SCALING, 0), SFDOPT_OK);
  int st = sfdopt_rbf_fit(h, (size_t)s->n, s->x, s->y);
  if (st != SFDOPT_OK) fail_msg("fit failed: %s", sfdopt_rbf_errmsg(h));
  double *want = read_doubles(f, (size_t)(s->nt * s->m));
  double *got = malloc((size_t)(s->nt * s->m) * sizeof(double));
  assert_int_equal(sfdopt_rbf_predict_many(h, (size_t)s->nt, s->t, got), SFDOPT_OK);
  double ymax = 0, worst = 0;
  for (int i = 0; i < s->n * s->m; ++i) ymax = fmax(ymax, fabs(s->y[i]));
  for (int i = 0; i < s->nt * s->m; ++i) {
    double rel = fabs(got[i] - want[i]) / fmax(fabs(want[i]), 1e-3 * ymax);
    worst = fmax(worst, rel);
  }
  /* one point through the single-point call gives the same numbers */
  double y1[2];
  assert_int_equal(sfdopt_rbf_predict(h, s->t, y1), SFDOPT_OK);
  for (int j = 0; j < s->m; ++j) assert_true(y1[j] == got[j]);
  free(want);
  free(got);
  sfdopt_rbf_destroy(h);
  return worst;
}

static void agrees_with_scipy(void **state) {
  (void)state;
  FILE *f = fopen(REF_FILE, "r");
  if (!f) fail_msg("cannot open %s", REF_FILE);
  ref_set sets[2];
  int nsets = 0, ncases = 0, expected = -1;
  double worst = 0;
  char word[64], name[64], scaling[64];
  for (const char *w; *(w = next_word(f, word));) {
    if (!strcmp(w, "dataset")) {
      ref_set *s = &sets[nsets];
      int id;
      assert_true(nsets < 2);
      assert_int_equal(fscanf(f, "%d %d %d %d %d", &id, &s->d, &s->n, &s->m, &s->nt), 5);
      assert_int_equal(id, nsets);
      s->lo = read_doubles(f, (size_t)s->d);
      s->hi = read_doubles(f, (size_t)s->d);
      s->x = read_doubles(f, (size_t)(s->n * s->d));
      s->y = read_doubles(f, (size_t)(s->n * s->m));
      s->t = read_doubles(f, (size_t)(s->nt * s->d));
      ++nsets;
    } else if (!strcmp(w, "case")) {
      int id, kernel, degree;
      double eps, smoothing;
      assert_int_equal(fscanf(f, "%d %63s %d %lf %d %lf %63s", &id, name, &kernel, &eps,
                              &degree, &smoothing, scaling),
                       7);
      assert_true(id >= 0 && id < nsets);
      double rel = run_case(f, &sets[id], kernel, eps, degree, smoothing, scaling);
      if (!(rel <= 1e-9))
        fail_msg("%s eps %g degree %d smoothing %g scaling %s, %dD: rel. error %.3g > 1e-9",
                 name, eps, degree, smoothing, scaling, sets[id].d, rel);
      worst = fmax(worst, rel);
      ++ncases;
    } else if (!strcmp(w, "end")) {
      assert_int_equal(fscanf(f, "%d", &expected), 1);
    } else {
      fail_msg("unexpected word \"%s\" in %s", w, REF_FILE);
    }
  }
  fclose(f);
  assert_int_equal(ncases, expected);
  assert_true(ncases >= 100);
  print_message("%d cases, worst relative error %.3g\n", ncases, worst);
  for (int k = 0; k < nsets; ++k) {
    free(sets[k].lo);
    free(sets[k].hi);
    free(sets[k].x);
    free(sets[k].y);
    free(sets[k].t);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(agrees_with_scipy),
  };
  return cmocka_run_group_tests_name("sfdopt_rbf_scipy", tests, NULL, NULL);
}
