/* Leave-one-out errors by Rippa's formula against the independent reference,
 * brute-force refits without each point; the shape-parameter search against a
 * fine scan of the same LOO curve. */
#include <stdlib.h>

#include "test_sfdopt_rbf_util.h"

enum { N = 24, D = 3, M = 2 };

static const double lo[D] = {-1, -1, -1}, hi[D] = {2, 2, 2};

static void data(double *x, double *y) {
  /* Weyl sequence points in the box; two smooth outputs */
  static const double alpha[D] = {0.7548776662466927, 0.5698402909980532, 0.4142135623730950};
  for (int i = 0; i < N; ++i) {
    for (int k = 0; k < D; ++k)
      x[i * D + k] = lo[k] + (hi[k] - lo[k]) * fmod(0.5 + (i + 1) * alpha[k], 1.0);
    const double *p = x + i * D;
    y[i * M] = sin(p[0] + 2 * p[1]) + p[2] * p[2];
    y[i * M + 1] = exp(-0.5 * (p[0] * p[0] + p[1] * p[1])) - p[2];
  }
}

static sfdopt_rbf *make(int kernel, double eps, int degree, double smoothing) {
  sfdopt_rbf *h = rbf_make(D, M, kernel, eps, degree, smoothing);
  /* a fixed box: refits without a point then use the same input map */
  assert_int_equal(sfdopt_rbf_set_bounds(h, lo, hi), SFDOPT_OK);
  return h;
}

/* e_ij = y_ij - s_j^(-i)(x_i) for every point, kernel, tail and smoothing. */
static void rippa_equals_refits(void **state) {
  (void)state;
  double x[N * D], y[N * M], e[N * M], xr[(N - 1) * D], yr[(N - 1) * M], s[M], worst = 0;
  data(x, y);
  for (int kernel = 1; kernel <= 6; ++kernel)
    for (int degree = -1; degree <= 1; ++degree)
      for (int sm = 0; sm < 2; ++sm) {
        const double smoothing = sm ? 0.01 : 0.0;
        sfdopt_rbf *h = make(kernel, 1.5, degree, smoothing);
        assert_int_equal(sfdopt_rbf_fit(h, N, x, y), SFDOPT_OK);
        assert_int_equal(sfdopt_rbf_loo_errors(h, e), SFDOPT_OK);
        double sum2 = 0, rms;
        for (int i = 0; i < N; ++i) {
          sfdopt_rbf *r = make(kernel, 1.5, degree, smoothing);
          for (int a = 0, b = 0; a < N; ++a) {
            if (a == i) continue;
            memcpy(xr + b * D, x + a * D, D * sizeof(double));
            memcpy(yr + b * M, y + a * M, M * sizeof(double));
            ++b;
          }
          assert_int_equal(sfdopt_rbf_fit(r, N - 1, xr, yr), SFDOPT_OK);
          assert_int_equal(sfdopt_rbf_predict(r, x + i * D, s), SFDOPT_OK);
          for (int j = 0; j < M; ++j) {
            double ref = y[i * M + j] - s[j];
            /* relative to the data's scale (|y| <= 5 here) */
            assert_close(e[i * M + j], ref, 1e-10, 5.0);
            worst = fmax(worst, fabs(e[i * M + j] - ref) / 5.0);
            sum2 += ref * ref;
          }
          sfdopt_rbf_destroy(r);
        }
        assert_int_equal(sfdopt_rbf_loo_rms(h, &rms), SFDOPT_OK);
        assert_close(rms, sqrt(sum2 / (N * M)), 1e-9, 0);
        sfdopt_rbf_destroy(h);
      }
  print_message("worst |Rippa - refit| / 5 = %.3g\n", worst);
}

/* The LOO RMS of a fit at eps into *rms; the fit's status, which may only be
 * SFDOPT_OK or SFDOPT_ELINALG (a singular system, too small an eps). */
static int loo_at(int kernel, double eps, const double *x, const double *y, double *rms) {
  sfdopt_rbf *h = make(kernel, eps, 0, 0.0);
  int st = sfdopt_rbf_fit(h, N, x, y);
  if (st == SFDOPT_OK) {
    assert_int_equal(sfdopt_rbf_loo_rms(h, rms), SFDOPT_OK);
    assert_true(isfinite(*rms));
  } else {
    assert_int_equal(st, SFDOPT_ELINALG);
    assert_contains(sfdopt_rbf_errmsg(h), "singular");
  }
  sfdopt_rbf_destroy(h);
  return st;
}

/* The chosen epsilon is no worse than the best of a 400-point scan of the
 * LOO curve over the same range, its reported LOO RMS is that of the fitted
 * model, and the handle holds it. */
static void select_epsilon_finds_minimum(void **state) {
  (void)state;
  double x[N * D], y[N * M];
  data(x, y);
  const int kernels[] = {SFDOPT_RBF_GAUSSIAN, SFDOPT_RBF_MULTIQUADRIC,
                         SFDOPT_RBF_INVERSE_MULTIQUADRIC};
  for (int k = 0; k < 3; ++k) {
    sfdopt_rbf *h = make(kernels[k], 1.0, 0, 0.0);
    assert_int_equal(sfdopt_rbf_set(h, SFDOPT_RBF_EPSILON_MIN, 0.05), SFDOPT_OK);
    assert_int_equal(sfdopt_rbf_set(h, SFDOPT_RBF_EPSILON_MAX, 20), SFDOPT_OK);
    double eps, loo, v, rms;
    assert_int_equal(sfdopt_rbf_select_epsilon(h, N, x, y, &eps, &loo), SFDOPT_OK);
    assert_true(eps >= 0.05 * (1 - 1e-12) && eps <= 20 * (1 + 1e-12));
    assert_int_equal(sfdopt_rbf_get(h, SFDOPT_RBF_EPSILON, &v), SFDOPT_OK);
    assert_true(v == eps);
    assert_int_equal(sfdopt_rbf_loo_rms(h, &rms), SFDOPT_OK);
    assert_true(rms == loo);
    double f;
    assert_int_equal(loo_at(kernels[k], eps, x, y, &f), SFDOPT_OK);
    assert_close(f, loo, 1e-12, 0);
    /* The scan: singular fits only at the small-eps end (a prefix of the
     * scan), which the search counts as infinitely bad too. */
    double best = HUGE_VAL, best_eps = 0;
    int singular = 0, ok_seen = 0;
    for (int i = 0; i < 400; ++i) {
      const double e = 0.05 * pow(20 / 0.05, i / 399.0);
      if (loo_at(kernels[k], e, x, y, &f) != SFDOPT_OK) {
        assert_false(ok_seen);
        ++singular;
        continue;
      }
      ok_seen = 1;
      if (f < best) best = f, best_eps = e;
    }
    assert_true(singular < 200);
    print_message("kernel %d: chosen eps %.6g (LOO %.6g), scan best eps %.6g (LOO %.6g), "
                  "%d of 400 singular\n",
                  kernels[k], eps, loo, best_eps, best, singular);
    assert_true(loo <= best * (1 + 1e-6));
    sfdopt_rbf_destroy(h);
  }
}

static void select_epsilon_special_cases(void **state) {
  (void)state;
  double x[N * D], y[N * M], eps = 0, loo = 0, rms;
  data(x, y);
  /* shape-free kernel: one fit, epsilon 1 in effect, option untouched */
  sfdopt_rbf *h = make(SFDOPT_RBF_CUBIC, 3.0, 1, 0.0);
  assert_int_equal(sfdopt_rbf_select_epsilon(h, N, x, y, &eps, &loo), SFDOPT_OK);
  assert_true(eps == 1.0);
  assert_int_equal(sfdopt_rbf_get(h, SFDOPT_RBF_EPSILON, &rms), SFDOPT_OK);
  assert_true(rms == 3.0);
  assert_int_equal(sfdopt_rbf_loo_rms(h, &rms), SFDOPT_OK);
  assert_true(rms == loo);
  sfdopt_rbf_destroy(h);
  /* coincident points without smoothing: singular for every epsilon */
  h = make(SFDOPT_RBF_GAUSSIAN, 1.0, 0, 0.0);
  x[3 * D] = x[0], x[3 * D + 1] = x[1], x[3 * D + 2] = x[2];
  eps = loo = -1;
  assert_int_equal(sfdopt_rbf_select_epsilon(h, N, x, y, &eps, &loo), SFDOPT_ELINALG);
  assert_contains(sfdopt_rbf_errmsg(h), "every epsilon");
  assert_true(eps == -1 && loo == -1 && sfdopt_rbf_point_count(h) == 0);
  /* after a fit, a failed search leaves that fit and its epsilon whole */
  double xg[N * D], yg[N * M], p0[M], p1[M], v;
  data(xg, yg);
  assert_int_equal(sfdopt_rbf_set(h, SFDOPT_RBF_EPSILON, 1.5), SFDOPT_OK);
  assert_int_equal(sfdopt_rbf_fit(h, N, xg, yg), SFDOPT_OK);
  assert_int_equal(sfdopt_rbf_predict(h, xg + 5 * D, p0), SFDOPT_OK);
  assert_int_equal(sfdopt_rbf_loo_rms(h, &rms), SFDOPT_OK);
  assert_int_equal(sfdopt_rbf_select_epsilon(h, N, x, y, &eps, &loo), SFDOPT_ELINALG);
  assert_true(eps == -1 && loo == -1 && sfdopt_rbf_point_count(h) == N);
  assert_int_equal(sfdopt_rbf_get(h, SFDOPT_RBF_EPSILON, &v), SFDOPT_OK);
  assert_true(v == 1.5);
  assert_int_equal(sfdopt_rbf_predict(h, xg + 5 * D, p1), SFDOPT_OK);
  assert_memory_equal(p0, p1, sizeof p0);
  assert_int_equal(sfdopt_rbf_loo_rms(h, &v), SFDOPT_OK);
  assert_true(v == rms);
  assert_int_equal(sfdopt_rbf_select_epsilon(h, N, NULL, y, &eps, &loo), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_rbf_select_epsilon(NULL, N, x, y, &eps, &loo), SFDOPT_EINVAL);
  sfdopt_rbf_destroy(h);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(rippa_equals_refits),
      cmocka_unit_test(select_epsilon_finds_minimum),
      cmocka_unit_test(select_epsilon_special_cases),
  };
  return cmocka_run_group_tests_name("sfdopt_rbf_loo", tests, NULL, NULL);
}
