/* The GP surrogate on closed forms and hand-derived values: one point, two
 * points under a squared-exponential kernel, the prior far from the data,
 * gradients against finite differences, LOO errors against refits, several
 * outputs as separate fits, determinism, clones, and every rejection with
 * the parameter named. (Agreement with scikit-learn: test_sfdopt_gp_sklearn.c.) */
#include <float.h>
#include <stdlib.h>

#include "rotorsfd/sfdopt/gp.h"
#include "test_util.h"

/* A 1-output GP with fixed hyperparameters (length scale ell in every
 * input), raw inputs, raw targets, no nugget and no jitter. */
static sfdopt_gp *fixed(size_t d, int kernel, int trend, double s2, double ell) {
  sfdopt_gp *h;
  assert_int_equal(sfdopt_gp_create(&h, d, 1), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set(h, SFDOPT_GP_KERNEL, kernel), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set(h, SFDOPT_GP_TREND, trend), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set(h, SFDOPT_GP_NORMALIZE_Y, 0), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set(h, SFDOPT_GP_UNIT_SCALING, 0), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set(h, SFDOPT_GP_OPTIMIZE, 0), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set(h, SFDOPT_GP_SIGNAL_VARIANCE, s2), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set(h, SFDOPT_GP_NUGGET, 0), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set(h, SFDOPT_GP_JITTER, 0), SFDOPT_OK);
  double l[8];
  for (size_t k = 0; k < d; ++k) l[k] = ell;
  assert_int_equal(sfdopt_gp_set_length_scales(h, l), SFDOPT_OK);
  return h;
}

static void one_point(void **state) {
  (void)state;
  const double x0 = 0.3, y0 = 2.0, s2 = 1.7, far = 1e3;
  for (int kernel = 1; kernel <= 3; ++kernel) {
    /* simple kriging: the datum at the point, the prior far away */
    sfdopt_gp *h = fixed(1, kernel, SFDOPT_GP_TREND_ZERO, s2, 0.5);
    assert_int_equal(sfdopt_gp_fit(h, 1, &x0, &y0), SFDOPT_OK);
    double m, v;
    assert_int_equal(sfdopt_gp_predict(h, &x0, &m, &v), SFDOPT_OK);
    assert_close(m, y0, 1e-15, 1);
    assert_true(v >= 0.0 && v <= 1e-15);
    assert_int_equal(sfdopt_gp_predict(h, &far, &m, &v), SFDOPT_OK);
    assert_close(m, 0.0, 1e-15, 1);
    assert_close(v, s2, 1e-15, 1);
    sfdopt_gp_destroy(h);
    /* ordinary kriging: beta = y0, so the mean is y0 everywhere, and far
     * away the variance is s2 plus the trend's, r^2 / A = s2 (r = -1, A =
     * 1 / s2) */
    h = fixed(1, kernel, SFDOPT_GP_TREND_CONSTANT, s2, 0.5);
    assert_int_equal(sfdopt_gp_fit(h, 1, &x0, &y0), SFDOPT_OK);
    assert_int_equal(sfdopt_gp_predict(h, &x0, &m, &v), SFDOPT_OK);
    assert_close(m, y0, 1e-15, 1);
    assert_true(v >= 0.0 && v <= 1e-15);
    assert_int_equal(sfdopt_gp_predict(h, &far, &m, &v), SFDOPT_OK);
    assert_close(m, y0, 1e-15, 1);
    assert_close(v, 2.0 * s2, 1e-15, 1);
    sfdopt_gp_destroy(h);
  }
}

/* Points 0 and 1, y = 1 and 2, SE with l = 1, s2 = 1: rho = e^-1/2,
 * alpha = K^-1 y = (1 - 2 rho, 2 - rho) / (1 - rho^2); at x = 1/2 (c = e^-1/8)
 * mean = 3 c / (1 + rho), variance = 1 - 2 c^2 / (1 + rho), d mean / dx =
 * c / (2 (1 - rho)), d variance / dx = 0; ln L = -y^T alpha / 2 -
 * ln(1 - rho^2) / 2 - ln(2 pi). */
static void two_points_by_hand(void **state) {
  (void)state;
  const double x[2] = {0.0, 1.0}, y[2] = {1.0, 2.0}, rho = exp(-0.5), c = exp(-0.125);
  sfdopt_gp *h = fixed(1, SFDOPT_GP_SQUARED_EXPONENTIAL, SFDOPT_GP_TREND_ZERO, 1.0, 1.0);
  assert_int_equal(sfdopt_gp_fit(h, 2, x, y), SFDOPT_OK);
  const double xm = 0.5;
  double m, v, gm, gv, ll;
  assert_int_equal(sfdopt_gp_predict(h, &xm, &m, &v), SFDOPT_OK);
  assert_close(m, 3.0 * c / (1.0 + rho), 1e-14, 1);
  assert_close(v, 1.0 - 2.0 * c * c / (1.0 + rho), 1e-14, 1);
  assert_int_equal(sfdopt_gp_gradient(h, &xm, &gm, &gv), SFDOPT_OK);
  assert_close(gm, c / (2.0 * (1.0 - rho)), 1e-14, 1);
  assert_close(gv, 0.0, 1e-14, 1);
  const double a0 = (1 - 2 * rho) / (1 - rho * rho), a1 = (2 - rho) / (1 - rho * rho);
  assert_int_equal(sfdopt_gp_get_log_likelihood(h, 0, &ll), SFDOPT_OK);
  assert_close(ll, -0.5 * (a0 + 2 * a1) - 0.5 * log(1 - rho * rho) - log(2 * TEST_PI), 1e-14, 1);
  /* the data themselves, with zero variance */
  for (int i = 0; i < 2; ++i) {
    assert_int_equal(sfdopt_gp_predict(h, &x[i], &m, &v), SFDOPT_OK);
    assert_close(m, y[i], 1e-14, 1);
    assert_true(v >= 0.0 && v <= 1e-15);
  }
  sfdopt_gp_destroy(h);
}

/* Smooth test data: n points in d dimensions (Weyl sequence over [-1, 2]). */
static void data(size_t n, size_t d, size_t m, double *x, double *y) {
  static const double a[5] = {0.7548776662466927, 0.5698402909980532, 0.4142135623730950,
                              0.2360679774997897, 0.1892254653};
  for (size_t i = 0; i < n; ++i) {
    for (size_t k = 0; k < d; ++k) x[i * d + k] = -1.0 + 3.0 * fmod(0.5 + (i + 1) * a[k], 1.0);
    for (size_t j = 0; j < m; ++j)
      y[i * m + j] = sin(1.3 * x[i * d] + j) + 0.3 * x[i * d + d - 1] * x[i * d + d - 1] + j;
  }
}

/* Gradients of mean and variance against finite differences, every kernel
 * and trend, unit-scaled inputs and standardised targets, fitted. */
static void gradients_match_differences(void **state) {
  (void)state;
  enum { N = 25, D = 3, M = 2 };
  double x[N * D], y[N * M];
  data(N, D, M, x, y);
  for (int kernel = 1; kernel <= 3; ++kernel)
    for (int trend = 0; trend <= 2; ++trend) {
      sfdopt_gp *h;
      assert_int_equal(sfdopt_gp_create(&h, D, M), SFDOPT_OK);
      assert_int_equal(sfdopt_gp_set(h, SFDOPT_GP_KERNEL, kernel), SFDOPT_OK);
      assert_int_equal(sfdopt_gp_set(h, SFDOPT_GP_TREND, trend), SFDOPT_OK);
      assert_int_equal(sfdopt_gp_set(h, SFDOPT_GP_STARTS, 3), SFDOPT_OK);
      /* a nugget of at least 1e-6 keeps the weights alpha moderate, so
       * that the differences below are not rounding */
      assert_int_equal(sfdopt_gp_set(h, SFDOPT_GP_NUGGET_MIN, 1e-6), SFDOPT_OK);
      int st = sfdopt_gp_fit(h, N, x, y);
      if (st) fail_msg("%s", sfdopt_gp_errmsg(h));
      const double p[D] = {0.31, -0.42, 1.17};
      double gm[D * M], gv[D * M];
      assert_int_equal(sfdopt_gp_gradient(h, p, gm, gv), SFDOPT_OK);
      /* 4th-order central differences, step 1e-3: truncation ~1e-12, and
       * rounding up to ~4e-9 where the squared-exponential's weights are
       * large (an output that does not depend on x_1 has a length scale at
       * its bound there; measured: the differences move by 4e-9 between
       * steps 1e-3 and 1e-2 around the analytic value), hence the floor of
       * 1e-2 on data of order 1 */
      for (int k = 0; k < D; ++k) {
        const double e = 1e-3, w[4] = {1.0 / 12, -2.0 / 3, 2.0 / 3, -1.0 / 12};
        double fm[M] = {0}, fv[M] = {0};
        for (int t = 0; t < 4; ++t) {
          double a[D], mt[M], vt[M];
          memcpy(a, p, sizeof a);
          a[k] += (t < 2 ? t - 2 : t - 1) * e;
          assert_int_equal(sfdopt_gp_predict(h, a, mt, vt), SFDOPT_OK);
          for (int j = 0; j < M; ++j) {
            fm[j] += w[t] * mt[j] / e;
            fv[j] += w[t] * vt[j] / e;
          }
        }
        for (int j = 0; j < M; ++j) {
          assert_close(gm[k * M + j], fm[j], 1e-6, 1e-2);
          assert_close(gv[k * M + j], fv[j], 1e-6, 1e-2);
        }
      }
      /* never a negative variance, at the data or between them */
      double mm[N * M], vv[N * M], sd[N * M];
      assert_int_equal(sfdopt_gp_predict_many(h, N, x, mm, vv, sd), SFDOPT_OK);
      for (int i = 0; i < N * M; ++i) {
        assert_true(vv[i] >= 0.0);
        assert_true(sd[i] == sqrt(vv[i]) || fabs(sd[i] - sqrt(vv[i])) <= 1e-15 * sd[i]);
      }
      sfdopt_gp_destroy(h);
    }
}

/* Dubrule's LOO errors equal refits without each point (fixed
 * hyperparameters, the same box, raw targets), zero and constant trend. (A
 * refit would centre a linear trend's coordinates on the remaining points:
 * the linear trend's LOO errors are checked against numpy refits that keep
 * the full fit's, in test_sfdopt_gp_sklearn.c.) */
static void loo_equals_refits(void **state) {
  (void)state;
  enum { N = 15, D = 2 };
  double x[N * D], y[N], xr[N * D], yr[N], e[N];
  const double lo[D] = {-1, -1}, hi[D] = {2, 2};
  data(N, D, 1, x, y);
  for (int trend = 0; trend <= 1; ++trend) {
    sfdopt_gp *h = fixed(D, SFDOPT_GP_MATERN52, trend, 1.3, 0.7);
    assert_int_equal(sfdopt_gp_set(h, SFDOPT_GP_UNIT_SCALING, 1), SFDOPT_OK);
    assert_int_equal(sfdopt_gp_set(h, SFDOPT_GP_NUGGET, 1e-4), SFDOPT_OK);
    assert_int_equal(sfdopt_gp_set_bounds(h, lo, hi), SFDOPT_OK);
    assert_int_equal(sfdopt_gp_fit(h, N, x, y), SFDOPT_OK);
    assert_int_equal(sfdopt_gp_loo_errors(h, e), SFDOPT_OK);
    double rms = 0, got;
    for (int i = 0; i < N; ++i) {
      int r = 0;
      for (int t = 0; t < N; ++t) {
        if (t == i) continue;
        memcpy(xr + r * D, x + t * D, D * sizeof(double));
        yr[r++] = y[t];
      }
      sfdopt_gp *g;
      assert_int_equal(sfdopt_gp_clone(h, &g), SFDOPT_OK);
      assert_int_equal(sfdopt_gp_fit(g, N - 1, xr, yr), SFDOPT_OK);
      double m;
      assert_int_equal(sfdopt_gp_predict(g, x + i * D, &m, NULL), SFDOPT_OK);
      assert_close(e[i], y[i] - m, 1e-9, 1e-3);
      rms += e[i] * e[i] / N;
      sfdopt_gp_destroy(g);
    }
    assert_int_equal(sfdopt_gp_loo_rms(h, &got), SFDOPT_OK);
    assert_close(got, sqrt(rms), 1e-12, 1e-12);
    sfdopt_gp_destroy(h);
  }
}

/* Several outputs are independent GPs: with the same fixed hyperparameters
 * each equals its own single-output fit, bit for bit. */
static void outputs_are_separate_fits(void **state) {
  (void)state;
  enum { N = 20, D = 2, M = 3 };
  double x[N * D], y[N * M], yj[N], p[D] = {0.2, 0.9}, mv[M], vv[M], g[D * M], gj[D];
  data(N, D, M, x, y);
  sfdopt_gp *h = fixed(D, SFDOPT_GP_MATERN32, SFDOPT_GP_TREND_LINEAR, 0.8, 0.6);
  sfdopt_gp_destroy(h);
  assert_int_equal(sfdopt_gp_create(&h, D, M), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set(h, SFDOPT_GP_OPTIMIZE, 0), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_fit(h, N, x, y), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_predict(h, p, mv, vv), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_gradient(h, p, g, NULL), SFDOPT_OK);
  for (int j = 0; j < M; ++j) {
    sfdopt_gp *s;
    assert_int_equal(sfdopt_gp_create(&s, D, 1), SFDOPT_OK);
    assert_int_equal(sfdopt_gp_set(s, SFDOPT_GP_OPTIMIZE, 0), SFDOPT_OK);
    for (int i = 0; i < N; ++i) yj[i] = y[i * M + j];
    assert_int_equal(sfdopt_gp_fit(s, N, x, yj), SFDOPT_OK);
    double m1, v1;
    assert_int_equal(sfdopt_gp_predict(s, p, &m1, &v1), SFDOPT_OK);
    assert_int_equal(sfdopt_gp_gradient(s, p, gj, NULL), SFDOPT_OK);
    assert_true(m1 == mv[j] && v1 == vv[j]);
    for (int k = 0; k < D; ++k) assert_true(gj[k] == g[k * M + j]);
    sfdopt_gp_destroy(s);
  }
  sfdopt_gp_destroy(h);
}

/* The same seed and data give the same bytes; a clone predicts the same and
 * stays itself when the original is refitted. */
static void determinism_and_clone(void **state) {
  (void)state;
  enum { N = 30, D = 3, M = 2 };
  double x[N * D], y[N * M], p[D] = {0.5, 0.1, -0.3};
  data(N, D, M, x, y);
  sfdopt_gp *a, *b, *c;
  assert_int_equal(sfdopt_gp_create(&a, D, M), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set_seed(a, 42), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_clone(a, &b), SFDOPT_OK); /* options and seed */
  uint64_t seed;
  assert_int_equal(sfdopt_gp_get_seed(b, &seed), SFDOPT_OK);
  assert_true(seed == 42);
  assert_int_equal(sfdopt_gp_fit(a, N, x, y), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_fit(b, N, x, y), SFDOPT_OK);
  double ma[M], va[M], mb[M], vb[M], la[D], lb[D], sa, sb, na, nb, lla, llb;
  for (size_t j = 0; j < M; ++j) {
    assert_int_equal(sfdopt_gp_get_hyperparameters(a, j, la, &sa, &na), SFDOPT_OK);
    assert_int_equal(sfdopt_gp_get_hyperparameters(b, j, lb, &sb, &nb), SFDOPT_OK);
    assert_memory_equal(la, lb, sizeof la);
    assert_true(sa == sb && na == nb);
    assert_int_equal(sfdopt_gp_get_log_likelihood(a, j, &lla), SFDOPT_OK);
    assert_int_equal(sfdopt_gp_get_log_likelihood(b, j, &llb), SFDOPT_OK);
    assert_true(lla == llb);
  }
  assert_int_equal(sfdopt_gp_clone(a, &c), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_point_count(c), N);
  assert_int_equal(sfdopt_gp_predict(a, p, ma, va), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_predict(c, p, mb, vb), SFDOPT_OK);
  assert_memory_equal(ma, mb, sizeof ma);
  assert_memory_equal(va, vb, sizeof va);
  /* refit the original on fewer points: the clone keeps its model */
  assert_int_equal(sfdopt_gp_fit(a, N / 2, x, y), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_point_count(c), N);
  double mc[M];
  assert_int_equal(sfdopt_gp_predict(c, p, mc, NULL), SFDOPT_OK);
  assert_memory_equal(mc, mb, sizeof mc);
  /* the fitted likelihood is at least that of the first start */
  sfdopt_gp *one;
  assert_int_equal(sfdopt_gp_clone(b, &one), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set(one, SFDOPT_GP_OPTIMIZE, 0), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_fit(one, N, x, y), SFDOPT_OK);
  for (size_t j = 0; j < M; ++j) {
    assert_int_equal(sfdopt_gp_get_log_likelihood(one, j, &lla), SFDOPT_OK);
    assert_int_equal(sfdopt_gp_get_log_likelihood(b, j, &llb), SFDOPT_OK);
    assert_true(llb >= lla);
  }
  sfdopt_gp_destroy(one);
  sfdopt_gp_destroy(a);
  sfdopt_gp_destroy(b);
  sfdopt_gp_destroy(c);
}

static void setters_reject_with_names(void **state) {
  (void)state;
  sfdopt_gp *h;
  sfdopt_gp *none = (sfdopt_gp *)1;
  assert_int_equal(sfdopt_gp_create(&none, 0, 1), SFDOPT_EINVAL);
  assert_null(none);
  assert_int_equal(sfdopt_gp_create(&h, 2, 1), SFDOPT_OK);
  assert_string_equal(sfdopt_gp_errmsg(h), "");
  static const struct {
    sfdopt_gp_param p;
    double bad;
    const char *name;
  } cases[] = {
      {SFDOPT_GP_KERNEL, 4, "SFDOPT_GP_KERNEL"},
      {SFDOPT_GP_KERNEL, 1.5, "SFDOPT_GP_KERNEL"},
      {SFDOPT_GP_TREND, 3, "SFDOPT_GP_TREND"},
      {SFDOPT_GP_NORMALIZE_Y, 2, "SFDOPT_GP_NORMALIZE_Y"},
      {SFDOPT_GP_UNIT_SCALING, -1, "SFDOPT_GP_UNIT_SCALING"},
      {SFDOPT_GP_OPTIMIZE, 0.5, "SFDOPT_GP_OPTIMIZE"},
      {SFDOPT_GP_SIGNAL_VARIANCE, 0, "SFDOPT_GP_SIGNAL_VARIANCE"},
      {SFDOPT_GP_NUGGET, -1e-9, "SFDOPT_GP_NUGGET"},
      {SFDOPT_GP_FIT_NUGGET, 3, "SFDOPT_GP_FIT_NUGGET"},
      {SFDOPT_GP_LENGTH_SCALE_MIN, -1, "SFDOPT_GP_LENGTH_SCALE_MIN"},
      {SFDOPT_GP_LENGTH_SCALE_MIN, 1e3, "SFDOPT_GP_LENGTH_SCALE_MIN"}, /* above the max */
      {SFDOPT_GP_LENGTH_SCALE_MAX, 1e-3, "SFDOPT_GP_LENGTH_SCALE_MAX"}, /* below the min */
      {SFDOPT_GP_SIGNAL_VARIANCE_MIN, 1e5, "SFDOPT_GP_SIGNAL_VARIANCE_MIN"},
      {SFDOPT_GP_SIGNAL_VARIANCE_MAX, INFINITY, "SFDOPT_GP_SIGNAL_VARIANCE_MAX"},
      {SFDOPT_GP_NUGGET_MIN, 0, "SFDOPT_GP_NUGGET_MIN"},
      {SFDOPT_GP_NUGGET_MAX, 1e-11, "SFDOPT_GP_NUGGET_MAX"},
      {SFDOPT_GP_STARTS, 0, "SFDOPT_GP_STARTS"},
      {SFDOPT_GP_MAX_ITERATIONS, 0, "SFDOPT_GP_MAX_ITERATIONS"},
      {SFDOPT_GP_TOLERANCE, 1, "SFDOPT_GP_TOLERANCE"},
      {SFDOPT_GP_JITTER, -1, "SFDOPT_GP_JITTER"},
      {SFDOPT_GP_JITTER, NAN, "SFDOPT_GP_JITTER"},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
    double before, after;
    assert_int_equal(sfdopt_gp_get(h, cases[i].p, &before), SFDOPT_OK);
    assert_int_equal(sfdopt_gp_set(h, cases[i].p, cases[i].bad), SFDOPT_EINVAL);
    assert_contains(sfdopt_gp_errmsg(h), cases[i].name);
    assert_int_equal(sfdopt_gp_get(h, cases[i].p, &after), SFDOPT_OK);
    assert_true(before == after);
  }
  assert_int_equal(sfdopt_gp_set(h, (sfdopt_gp_param)99, 1), SFDOPT_EINVAL);
  assert_contains(sfdopt_gp_errmsg(h), "unknown parameter id 99");
  assert_int_equal(sfdopt_gp_param_bounds((sfdopt_gp_param)99, NULL, NULL), SFDOPT_EINVAL);
  double lo, hi;
  assert_int_equal(sfdopt_gp_param_bounds(SFDOPT_GP_KERNEL, &lo, &hi), SFDOPT_OK);
  assert_true(lo == 1 && hi == 3);
  /* vectors */
  const double l_bad[2] = {1.0, NAN}, blo[2] = {0, 1}, bhi[2] = {1, 1};
  assert_int_equal(sfdopt_gp_set_length_scales(h, l_bad), SFDOPT_EINVAL);
  assert_contains(sfdopt_gp_errmsg(h), "length scale 1");
  assert_int_equal(sfdopt_gp_set_bounds(h, blo, bhi), SFDOPT_EINVAL);
  assert_contains(sfdopt_gp_errmsg(h), "bounds of input 1");
  assert_int_equal(sfdopt_gp_set_bounds(h, blo, NULL), SFDOPT_EINVAL);
  assert_contains(sfdopt_gp_errmsg(h), "both");
  /* a success leaves the message */
  assert_int_equal(sfdopt_gp_set(h, SFDOPT_GP_STARTS, 2), SFDOPT_OK);
  assert_contains(sfdopt_gp_errmsg(h), "both");
  sfdopt_gp_destroy(h);
  sfdopt_gp_destroy(NULL);
}

static void bad_data_and_calls(void **state) {
  (void)state;
  enum { N = 10, D = 2 };
  double x[N * D], y[N], p[D] = {0.1, 0.2}, m = 7, v = 7, g[D];
  data(N, D, 1, x, y);
  sfdopt_gp *h;
  assert_int_equal(sfdopt_gp_create(&h, D, 1), SFDOPT_OK);
  /* before a fit */
  assert_int_equal(sfdopt_gp_predict(h, p, &m, &v), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_gp_gradient(h, p, g, NULL), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_gp_loo_errors(h, g), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_gp_get_log_likelihood(h, 0, &v), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_gp_point_count(h), 0);
  assert_true(m == 7 && v == 7);
  /* NaN data, NULLs, too few points */
  x[3] = NAN;
  assert_int_equal(sfdopt_gp_fit(h, N, x, y), SFDOPT_EINVAL);
  assert_contains(sfdopt_gp_errmsg(h), "x[1][1] = nan");
  x[3] = 0.25;
  y[4] = INFINITY;
  assert_int_equal(sfdopt_gp_fit(h, N, x, y), SFDOPT_EINVAL);
  assert_contains(sfdopt_gp_errmsg(h), "y[4][0] = inf");
  y[4] = 0.5;
  assert_int_equal(sfdopt_gp_fit(h, N, NULL, y), SFDOPT_EINVAL);
  assert_contains(sfdopt_gp_errmsg(h), "NULL");
  assert_int_equal(sfdopt_gp_fit(h, 0, x, y), SFDOPT_EINVAL);
  assert_contains(sfdopt_gp_errmsg(h), "n = 0");
  assert_int_equal(sfdopt_gp_set(h, SFDOPT_GP_TREND, SFDOPT_GP_TREND_LINEAR), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_fit(h, 2, x, y), SFDOPT_EINVAL);
  assert_contains(sfdopt_gp_errmsg(h), "3 terms");
  /* a good fit, then failures that keep it */
  assert_int_equal(sfdopt_gp_set(h, SFDOPT_GP_STARTS, 2), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_fit(h, N, x, y), SFDOPT_OK);
  double m0, v0;
  assert_int_equal(sfdopt_gp_predict(h, p, &m0, &v0), SFDOPT_OK);
  /* coincident points without nugget or jitter: not positive definite */
  double xc[N * D];
  memcpy(xc, x, sizeof xc);
  xc[2] = xc[0];
  xc[3] = xc[1];
  assert_int_equal(sfdopt_gp_set(h, SFDOPT_GP_OPTIMIZE, 0), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set(h, SFDOPT_GP_NUGGET, 0), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set(h, SFDOPT_GP_JITTER, 0), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_fit(h, N, xc, y), SFDOPT_ELINALG);
  assert_contains(sfdopt_gp_errmsg(h), "not positive definite");
  assert_int_equal(sfdopt_gp_point_count(h), N);
  assert_int_equal(sfdopt_gp_predict(h, p, &m, &v), SFDOPT_OK);
  assert_true(m == m0 && v == v0);
  /* the nugget makes the same data fit */
  assert_int_equal(sfdopt_gp_set(h, SFDOPT_GP_NUGGET, 1e-6), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_fit(h, N, xc, y), SFDOPT_OK);
  /* bad query points and outputs */
  p[1] = NAN;
  assert_int_equal(sfdopt_gp_predict(h, p, &m, &v), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_gp_gradient(h, p, g, g), SFDOPT_EINVAL);
  p[1] = 0.2;
  assert_int_equal(sfdopt_gp_predict_many(h, 1, p, NULL, NULL, NULL), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_gp_predict_many(h, 0, p, &m, NULL, NULL), SFDOPT_OK);
  /* far outside, the linear trend's variance (~|x|^2) overflows: ENONFINITE,
   * the outputs untouched; the mean alone, and the gradients (~|x|), are
   * finite there (the Matérn kernel at r = inf is 0, not inf * 0) */
  const double huge[D] = {1e300, -1e300};
  double mh = 7, vh = 7, sh = 7, gh[D] = {7, 7};
  assert_int_equal(sfdopt_gp_predict_many(h, 1, huge, &mh, &vh, &sh), SFDOPT_ENONFINITE);
  assert_true(mh == 7 && vh == 7 && sh == 7);
  assert_int_equal(sfdopt_gp_gradient(h, huge, gh, NULL), SFDOPT_OK);
  assert_true(isfinite(gh[0]) && isfinite(gh[1]));
  assert_int_equal(sfdopt_gp_predict_many(h, 1, huge, &mh, NULL, NULL), SFDOPT_OK);
  assert_true(isfinite(mh));
  assert_int_equal(sfdopt_gp_get_hyperparameters(h, 1, NULL, &v, NULL), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_gp_get_log_likelihood(h, 1, &v), SFDOPT_EINVAL);
  sfdopt_gp_destroy(h);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(one_point),
      cmocka_unit_test(two_points_by_hand),
      cmocka_unit_test(gradients_match_differences),
      cmocka_unit_test(loo_equals_refits),
      cmocka_unit_test(outputs_are_separate_fits),
      cmocka_unit_test(determinism_and_clone),
      cmocka_unit_test(setters_reject_with_names),
      cmocka_unit_test(bad_data_and_calls),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
