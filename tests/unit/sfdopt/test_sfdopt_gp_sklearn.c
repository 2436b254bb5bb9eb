/* The GP surrogate against scikit-learn's GaussianProcessRegressor
 * (scikit-learn 1.2.1) and, for the trends scikit-learn lacks, the kriging
 * equations in numpy, from tests/fixtures/gp_sklearn_reference.txt, which
 * examples/peers/gp_make_reference.py made (it gives the mapping of the
 * options). 1-D, 2-D and 5-D data, every kernel:
 *   fixed / white: mean and variance with given hyperparameters, 1e-9 relative;
 *   trend: ordinary and universal kriging's mean, variance, profile
 *          log-likelihood and LOO errors (brute-force refits), 1e-9;
 *   fitted: our maximum likelihood on the same bounds is at least
 *          scikit-learn's, and our log-likelihood at scikit-learn's optimum
 *          is its value to 1e-9. */
#include <float.h>
#include <stdlib.h>

#include "rotorsfd/sfdopt/gp.h"
#include "test_util.h"

#define REF_FILE RSFD_SOURCE_DIR "/tests/fixtures/gp_sklearn_reference.txt"

typedef struct ref_set {
  int d, n, nt;
  double *lo, *hi, *x, *y, *t;
} ref_set;

static double *read_doubles(FILE *f, size_t count) {
  double *a = malloc(count * sizeof(double));
  assert_non_null(a);
  for (size_t i = 0; i < count; ++i) assert_int_equal(fscanf(f, "%lf", &a[i]), 1);
  return a;
}

static const char *next_word(FILE *f, char buf[64]) {
  for (;;) {
    if (fscanf(f, " %63s", buf) != 1) return "";
    if (buf[0] != '#') return buf;
    int c;
    while ((c = fgetc(f)) != EOF && c != '\n') {
    }
  }
}

static double worst_fixed = 0, worst_ll = 0, worst_loo = 0, worst_gain = -1e300;

/* A handle on set s with fixed hyperparameters, fitted. */
static sfdopt_gp *fixed_gp(const ref_set *s, int kernel, int trend, int normalize, double s2,
                           double n2, double tau, const double *ell) {
  sfdopt_gp *h;
  assert_int_equal(sfdopt_gp_create(&h, (size_t)s->d, 1), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set(h, SFDOPT_GP_KERNEL, kernel), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set(h, SFDOPT_GP_TREND, trend), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set(h, SFDOPT_GP_NORMALIZE_Y, normalize), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set(h, SFDOPT_GP_OPTIMIZE, 0), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set(h, SFDOPT_GP_SIGNAL_VARIANCE, s2), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set(h, SFDOPT_GP_NUGGET, n2), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set(h, SFDOPT_GP_JITTER, tau), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set_length_scales(h, ell), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set_bounds(h, s->lo, s->hi), SFDOPT_OK);
  int st = sfdopt_gp_fit(h, (size_t)s->n, s->x, s->y);
  if (st != SFDOPT_OK) fail_msg("fit failed: %s", sfdopt_gp_errmsg(h));
  return h;
}

static double rel_err(double got, double want, double floor) {
  return fabs(got - want) / fmax(fabs(want), floor);
}

static double ystd(const ref_set *s) {
  double m = 0, v = 0;
  for (int i = 0; i < s->n; ++i) m += s->y[i] / s->n;
  for (int i = 0; i < s->n; ++i) v += (s->y[i] - m) * (s->y[i] - m) / s->n;
  return sqrt(v);
}

/* mean and variance at the test points against the file's, relative with
 * floors: 1e-3 for the mean (data of order 1 to 5, as the RBF's test), and
 * the prior variance for the variance, which near a data point is the
 * difference of two numbers of the prior's size (~0 at the point), so that
 * its rounding error in either code is of the prior's size times the
 * conditioning (measured up to 2.5e-12 of it on the noise-free 1-D set). */
static void check_predictions(FILE *f, const sfdopt_gp *h, const ref_set *s, double add_var,
                              double prior, const char *what) {
  double *want_m = read_doubles(f, (size_t)s->nt), *want_v = read_doubles(f, (size_t)s->nt);
  double *m = malloc((size_t)s->nt * sizeof(double)), *v = malloc((size_t)s->nt * sizeof(double));
  assert_int_equal(sfdopt_gp_predict_many(h, (size_t)s->nt, s->t, m, v, NULL), SFDOPT_OK);
  for (int i = 0; i < s->nt; ++i) {
    double em = rel_err(m[i], want_m[i], 1e-3);
    double ev = rel_err(v[i] + add_var, want_v[i], prior);
    if (!(em <= 1e-9 && ev <= 1e-9))
      fail_msg("%s %dD point %d: mean %.17g vs %.17g (%.3g), variance %.17g vs %.17g (%.3g)",
               what, s->d, i, m[i], want_m[i], em, v[i] + add_var, want_v[i], ev);
    worst_fixed = fmax(worst_fixed, fmax(em, ev));
  }
  free(want_m);
  free(want_v);
  free(m);
  free(v);
}

static void fixed_case(FILE *f, const ref_set *s, int white) {
  int id, kernel, normalize;
  double s2, n2, tau;
  assert_int_equal(fscanf(f, "%d %d %d %lf %lf %lf", &id, &kernel, &normalize, &s2, &n2, &tau), 6);
  double *ell = read_doubles(f, (size_t)s->d);
  sfdopt_gp *h = fixed_gp(s, kernel, SFDOPT_GP_TREND_ZERO, normalize, s2, n2, tau, ell);
  const double sc = normalize ? ystd(s) : 1.0;
  /* a WhiteKernel's noise is in scikit-learn's predicted variance */
  char what[96];
  snprintf(what, sizeof what, "%s kernel %d normalize %d s2 %g n2 %g", white ? "white" : "fixed", kernel, normalize, s2, n2);
  check_predictions(f, h, s, white ? n2 * sc * sc : 0.0, s2 * sc * sc, what);
  free(ell);
  sfdopt_gp_destroy(h);
}

static void trend_case(FILE *f, const ref_set *s) {
  int id, kernel, trend, normalize;
  double s2, n2, tau;
  assert_int_equal(fscanf(f, "%d %d %d %d %lf %lf %lf", &id, &kernel, &trend, &normalize, &s2,
                          &n2, &tau), 7);
  double *ell = read_doubles(f, (size_t)s->d);
  sfdopt_gp *h = fixed_gp(s, kernel, trend, normalize, s2, n2, tau, ell);
  const double sc = normalize ? ystd(s) : 1.0;
  check_predictions(f, h, s, 0.0, s2 * sc * sc, "trend");
  double want_ll, ll;
  assert_int_equal(fscanf(f, "%lf", &want_ll), 1);
  assert_int_equal(sfdopt_gp_get_log_likelihood(h, 0, &ll), SFDOPT_OK);
  double e = rel_err(ll, want_ll, 1.0);
  if (!(e <= 1e-9)) fail_msg("trend %d %dD: ln L %.17g vs %.17g", trend, s->d, ll, want_ll);
  worst_ll = fmax(worst_ll, e);
  double *want_loo = read_doubles(f, (size_t)s->n), *loo = malloc((size_t)s->n * sizeof(double));
  assert_int_equal(sfdopt_gp_loo_errors(h, loo), SFDOPT_OK);
  double emax = 0;
  for (int i = 0; i < s->n; ++i) emax = fmax(emax, fabs(want_loo[i]));
  for (int i = 0; i < s->n; ++i) {
    double el = fabs(loo[i] - want_loo[i]) / emax;
    if (!(el <= 1e-9))
      fail_msg("trend %d %dD: LOO %d %.17g vs %.17g", trend, s->d, i, loo[i], want_loo[i]);
    worst_loo = fmax(worst_loo, el);
  }
  free(want_loo);
  free(loo);
  free(ell);
  sfdopt_gp_destroy(h);
}

static void fitted_case(FILE *f, const ref_set *s) {
  int id, kernel, fit_nugget;
  double b[6], tau;
  assert_int_equal(fscanf(f, "%d %d %d %lf %lf %lf %lf %lf %lf %lf", &id, &kernel, &fit_nugget,
                          &b[0], &b[1], &b[2], &b[3], &b[4], &b[5], &tau), 10);
  double *ell = read_doubles(f, (size_t)s->d), *v = read_doubles(f, 4);
  const double s2 = v[0], n2 = v[1], want_ll = v[2], cond = v[3];
  /* our log-likelihood at scikit-learn's optimum */
  sfdopt_gp *h = fixed_gp(s, kernel, SFDOPT_GP_TREND_ZERO, 1, s2, n2, tau, ell);
  double ll;
  assert_int_equal(sfdopt_gp_get_log_likelihood(h, 0, &ll), SFDOPT_OK);
  /* 1e-9, or cond(K) eps where the matrix is so ill-conditioned that the
   * rounding of the standardised targets alone moves ln L by more (the 1-D
   * squared-exponential at its optimum: cond 7e9 and 7e11) */
  double e = rel_err(ll, want_ll, 1.0), bar = fmax(1e-9, cond * DBL_EPSILON);
  if (!(e <= bar))
    fail_msg("fitted %dD kernel %d nugget %d: ln L at scikit-learn's optimum %.17g vs %.17g "
             "(rel. %.3g > %.3g, cond %.3g)", s->d, kernel, fit_nugget, ll, want_ll, e, bar, cond);
  if (bar == 1e-9) worst_ll = fmax(worst_ll, e);
  else print_message("fitted %dD kernel %d nugget %d: cond(K) %.3g, ln L at scikit-learn's "
                     "optimum within %.3g (bar %.3g)\n", s->d, kernel, fit_nugget, cond, e, bar);
  sfdopt_gp_destroy(h);
  /* our own search on the same bounds */
  assert_int_equal(sfdopt_gp_create(&h, (size_t)s->d, 1), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set(h, SFDOPT_GP_KERNEL, kernel), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set(h, SFDOPT_GP_TREND, SFDOPT_GP_TREND_ZERO), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set(h, SFDOPT_GP_FIT_NUGGET, fit_nugget), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set(h, SFDOPT_GP_NUGGET, fit_nugget ? 1e-6 : 0.0), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set(h, SFDOPT_GP_JITTER, tau), SFDOPT_OK);
  const sfdopt_gp_param bp[6] = {SFDOPT_GP_LENGTH_SCALE_MIN,    SFDOPT_GP_LENGTH_SCALE_MAX,
                                 SFDOPT_GP_SIGNAL_VARIANCE_MIN, SFDOPT_GP_SIGNAL_VARIANCE_MAX,
                                 SFDOPT_GP_NUGGET_MIN,          SFDOPT_GP_NUGGET_MAX};
  for (int k = 0; k < 6; ++k) assert_int_equal(sfdopt_gp_set(h, bp[k], b[k]), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set_bounds(h, s->lo, s->hi), SFDOPT_OK);
  int st = sfdopt_gp_fit(h, (size_t)s->n, s->x, s->y);
  if (st != SFDOPT_OK) fail_msg("fit failed: %s", sfdopt_gp_errmsg(h));
  assert_int_equal(sfdopt_gp_get_log_likelihood(h, 0, &ll), SFDOPT_OK);
  /* at least scikit-learn's, less 1e-7 relative (its alpha vs our jitter) */
  if (!(ll >= want_ll - 1e-7 * fmax(1.0, fabs(want_ll))))
    fail_msg("fitted %dD kernel %d nugget %d: ln L %.17g below scikit-learn's %.17g", s->d,
             kernel, fit_nugget, ll, want_ll);
  worst_gain = fmax(worst_gain, ll - want_ll);
  /* GP_FITTED_OUT=file: our optimum, for examples/peers/gp_check_fitted.py to
   * recompute scikit-learn's ln L there */
  const char *out = getenv("GP_FITTED_OUT");
  FILE *fo = out ? fopen(out, "a") : NULL;
  if (fo) {
    double l[8], s2o, n2o;
    assert_true(s->d <= 8);
    assert_int_equal(sfdopt_gp_get_hyperparameters(h, 0, l, &s2o, &n2o), SFDOPT_OK);
    fprintf(fo, "%d %d %d %.17g %.17g %.17g %.17g", id, kernel, fit_nugget, tau, s2o, n2o, ll);
    for (int k = 0; k < s->d; ++k) fprintf(fo, " %.17g", l[k]);
    fputc('\n', fo);
    fclose(fo);
  }
  print_message("fitted %dD kernel %d nugget %d: ln L %.12g, scikit-learn %.12g (%+.2g)\n", s->d,
                kernel, fit_nugget, ll, want_ll, ll - want_ll);
  sfdopt_gp_destroy(h);
  free(ell);
  free(v);
}

static void agrees_with_sklearn(void **state) {
  (void)state;
  FILE *f = fopen(REF_FILE, "r");
  if (!f) fail_msg("cannot open %s", REF_FILE);
  ref_set sets[3];
  int nsets = 0, ncases = 0, expected = -1;
  char word[64];
  for (const char *w; *(w = next_word(f, word));) {
    if (!strcmp(w, "dataset")) {
      ref_set *s = &sets[nsets];
      int id;
      assert_true(nsets < 3);
      assert_int_equal(fscanf(f, "%d %d %d %d", &id, &s->d, &s->n, &s->nt), 4);
      assert_int_equal(id, nsets);
      s->lo = read_doubles(f, (size_t)s->d);
      s->hi = read_doubles(f, (size_t)s->d);
      s->x = read_doubles(f, (size_t)(s->n * s->d));
      s->y = read_doubles(f, (size_t)s->n);
      s->t = read_doubles(f, (size_t)(s->nt * s->d));
      ++nsets;
      continue;
    }
    if (!strcmp(w, "end")) {
      assert_int_equal(fscanf(f, "%d", &expected), 1);
      continue;
    }
    long pos = ftell(f);
    int id;
    assert_int_equal(fscanf(f, "%d", &id), 1);
    assert_true(id >= 0 && id < nsets);
    fseek(f, pos, SEEK_SET);
    if (!strcmp(w, "fixed") || !strcmp(w, "white"))
      fixed_case(f, &sets[id], !strcmp(w, "white"));
    else if (!strcmp(w, "trend"))
      trend_case(f, &sets[id]);
    else if (!strcmp(w, "fitted"))
      fitted_case(f, &sets[id]);
    else
      fail_msg("unexpected word \"%s\" in %s", w, REF_FILE);
    ++ncases;
  }
  fclose(f);
  assert_int_equal(ncases, expected);
  print_message("%d cases; worst relative error: predictions %.3g, ln L %.3g, LOO %.3g; "
                "largest ln L gain over scikit-learn %.3g\n",
                ncases, worst_fixed, worst_ll, worst_loo, worst_gain);
  for (int k = 0; k < nsets; ++k) {
    free(sets[k].lo);
    free(sets[k].hi);
    free(sets[k].x);
    free(sets[k].y);
    free(sets[k].t);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(agrees_with_sklearn)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
