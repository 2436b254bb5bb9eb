/* The RBF surrogate's handle, options and evaluation against closed forms:
 * interpolation at the nodes, reproduction of polynomials, gradients against
 * central differences and a closed form, and bad input. (scipy agreement:
 * test_sfdopt_rbf_scipy.c; leave-one-out: test_sfdopt_rbf_loo.c.) */
#include <float.h>
#include <limits.h>
#include <stdint.h>
#include <stdlib.h>

#include "test_sfdopt_rbf_util.h"

static const int kernels[] = {SFDOPT_RBF_GAUSSIAN,          SFDOPT_RBF_MULTIQUADRIC,
                              SFDOPT_RBF_INVERSE_MULTIQUADRIC, SFDOPT_RBF_THIN_PLATE_SPLINE,
                              SFDOPT_RBF_CUBIC,             SFDOPT_RBF_LINEAR};
#define NKERNELS 6

/* Deterministic points in [lo, hi)^d: a Weyl (additive recurrence) sequence,
 * well spread and never coincident. */
static void points(size_t n, size_t d, double lo, double hi, double *x) {
  static const double alpha[] = {0.7548776662466927, 0.5698402909980532, 0.4142135623730950,
                                 0.7320508075688772, 0.2360679774997897, 0.6457513110645906};
  for (size_t i = 0; i < n; ++i)
    for (size_t k = 0; k < d; ++k) {
      double v = fmod(0.5 + (double)(i + 1) * alpha[k % 6] + 0.1 * (double)(k / 6), 1.0);
      x[i * d + k] = lo + (hi - lo) * v;
    }
}

static double smooth_f(const double *x, size_t d, int j) {
  double s = 0;
  for (size_t k = 0; k < d; ++k) s += (double)(k + 1) * x[k];
  return j == 0 ? sin(s) + x[0] * x[0] : exp(-0.3 * s) * cos(x[d - 1]);
}

static void fill(size_t n, size_t d, size_t m, double *x, double *y) {
  points(n, d, -1.0, 2.0, x);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < m; ++j) y[i * m + j] = smooth_f(x + i * d, d, (int)j);
}

static void defaults_and_bounds(void **state) {
  (void)state;
  sfdopt_rbf *h;
  double v, lo, hi;
  assert_int_equal(sfdopt_rbf_create(&h, 3, 2), SFDOPT_OK);
  const struct {
    sfdopt_rbf_param p;
    double def;
  } defs[] = {{SFDOPT_RBF_KERNEL, SFDOPT_RBF_THIN_PLATE_SPLINE},
              {SFDOPT_RBF_EPSILON, 1},
              {SFDOPT_RBF_DEGREE, 1},
              {SFDOPT_RBF_SMOOTHING, 0},
              {SFDOPT_RBF_UNIT_SCALING, 1},
              {SFDOPT_RBF_EPSILON_MIN, 1e-2},
              {SFDOPT_RBF_EPSILON_MAX, 1e2},
              {SFDOPT_RBF_EPSILON_GRID, 13},
              {SFDOPT_RBF_EPSILON_TOL, 1e-3}};
  for (size_t i = 0; i < sizeof defs / sizeof defs[0]; ++i) {
    assert_int_equal(sfdopt_rbf_get(h, defs[i].p, &v), SFDOPT_OK);
    assert_true(v == defs[i].def);
    assert_int_equal(sfdopt_rbf_param_bounds(defs[i].p, &lo, &hi), SFDOPT_OK);
    assert_true(lo <= v && v <= hi);
  }
  assert_int_equal(sfdopt_rbf_param_bounds(SFDOPT_RBF_EPSILON, &lo, &hi), SFDOPT_OK);
  assert_true(lo == DBL_MIN && hi == DBL_MAX);
  assert_int_equal(sfdopt_rbf_param_bounds((sfdopt_rbf_param)99, &lo, &hi), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_rbf_get(h, (sfdopt_rbf_param)99, &v), SFDOPT_EINVAL);
  assert_string_equal(sfdopt_rbf_errmsg(h), "");

  /* rejected values name the parameter and leave the handle as it was */
  const struct {
    sfdopt_rbf_param p;
    double bad;
    const char *name;
  } bads[] = {{SFDOPT_RBF_EPSILON, -1, "SFDOPT_RBF_EPSILON"},
              {SFDOPT_RBF_EPSILON, 0, "SFDOPT_RBF_EPSILON"},
              {SFDOPT_RBF_SMOOTHING, -1e-9, "SFDOPT_RBF_SMOOTHING"},
              {SFDOPT_RBF_SMOOTHING, NAN, "SFDOPT_RBF_SMOOTHING"},
              {SFDOPT_RBF_KERNEL, 7, "SFDOPT_RBF_KERNEL"},
              {SFDOPT_RBF_KERNEL, 1.5, "SFDOPT_RBF_KERNEL"},
              {SFDOPT_RBF_DEGREE, 2, "SFDOPT_RBF_DEGREE"},
              {SFDOPT_RBF_UNIT_SCALING, INFINITY, "SFDOPT_RBF_UNIT_SCALING"},
              {SFDOPT_RBF_EPSILON_MIN, 1e3, "SFDOPT_RBF_EPSILON_MIN"},
              {SFDOPT_RBF_EPSILON_MAX, 1e-3, "SFDOPT_RBF_EPSILON_MAX"},
              {SFDOPT_RBF_EPSILON_GRID, 2, "SFDOPT_RBF_EPSILON_GRID"}};
  for (size_t i = 0; i < sizeof bads / sizeof bads[0]; ++i) {
    double before, after;
    assert_int_equal(sfdopt_rbf_get(h, bads[i].p, &before), SFDOPT_OK);
    assert_int_equal(sfdopt_rbf_set(h, bads[i].p, bads[i].bad), SFDOPT_EINVAL);
    assert_contains(sfdopt_rbf_errmsg(h), bads[i].name);
    assert_int_equal(sfdopt_rbf_get(h, bads[i].p, &after), SFDOPT_OK);
    assert_true(before == after);
  }
  assert_int_equal(sfdopt_rbf_set(h, SFDOPT_RBF_EPSILON, -1), SFDOPT_EINVAL);
  assert_contains(sfdopt_rbf_errmsg(h), "SFDOPT_RBF_EPSILON (shape parameter) = -1, must be > 0");
  assert_int_equal(sfdopt_rbf_set(h, SFDOPT_RBF_KERNEL, SFDOPT_RBF_CUBIC), SFDOPT_OK);
  assert_int_equal(sfdopt_rbf_get(h, SFDOPT_RBF_KERNEL, &v), SFDOPT_OK);
  assert_true(v == SFDOPT_RBF_CUBIC);
  sfdopt_rbf_destroy(h);

  sfdopt_rbf_destroy(NULL);
  assert_int_equal(sfdopt_rbf_create(&h, 0, 1), SFDOPT_EINVAL);
  assert_null(h);
  assert_int_equal(sfdopt_rbf_create(&h, 1, 0), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_rbf_create(NULL, 1, 1), SFDOPT_EINVAL);
  /* counts LAPACK's int cannot hold, or a gradient that overflows a size */
  h = (sfdopt_rbf *)&h;
  assert_int_equal(sfdopt_rbf_create(&h, SIZE_MAX, 1), SFDOPT_EINVAL);
  assert_null(h);
  assert_int_equal(sfdopt_rbf_create(&h, 1, SIZE_MAX / 2), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_rbf_create(&h, (size_t)INT_MAX, 1), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_rbf_set(NULL, SFDOPT_RBF_EPSILON, 1), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_rbf_clone(NULL, &h), SFDOPT_EINVAL);
  assert_null(h);
  assert_true(sfdopt_rbf_point_count(NULL) == 0);
}

/* Without smoothing the surrogate passes through the data (every kernel,
 * every degree). */
static void interpolates_at_nodes(void **state) {
  (void)state;
  enum { N = 40, D = 3, M = 2 };
  double x[N * D], y[N * M], p[N * M];
  fill(N, D, M, x, y);
  for (int k = 0; k < NKERNELS; ++k)
    for (int degree = -1; degree <= 1; ++degree) {
      sfdopt_rbf *h = rbf_make(D, M, kernels[k], 1.5, degree, 0.0);
      assert_int_equal(sfdopt_rbf_fit(h, N, x, y), SFDOPT_OK);
      assert_true(sfdopt_rbf_point_count(h) == N);
      assert_int_equal(sfdopt_rbf_predict_many(h, N, x, p), SFDOPT_OK);
      for (int i = 0; i < N * M; ++i) assert_close(p[i], y[i], 1e-10, 1.0);
      sfdopt_rbf_destroy(h);
    }
}

/* Data from a polynomial of the tail's degree are reproduced everywhere: the
 * solution is c = 0 and the tail, whatever the kernel and smoothing. */
static void reproduces_polynomials(void **state) {
  (void)state;
  enum { N = 30, D = 4, T = 15 };
  double x[N * D], y[N], t[T * D], p[T];
  const double a[D] = {0.5, -1.25, 2.0, 0.75};
  points(N, D, -3.0, 1.0, x);
  points(T, D, -4.0, 2.0, t); /* also beyond the data */
  for (int degree = 0; degree <= 1; ++degree)
    for (int k = 0; k < NKERNELS; ++k)
      for (int sm = 0; sm < 2; ++sm) {
        for (int i = 0; i < N; ++i) {
          y[i] = 3.0;
          for (int l = 0; l < D && degree == 1; ++l) y[i] += a[l] * x[i * D + l];
        }
        sfdopt_rbf *h = rbf_make(D, 1, kernels[k], 2.0, degree, sm ? 0.1 : 0.0);
        assert_int_equal(sfdopt_rbf_fit(h, N, x, y), SFDOPT_OK);
        assert_int_equal(sfdopt_rbf_predict_many(h, T, t, p), SFDOPT_OK);
        for (int i = 0; i < T; ++i) {
          double want = 3.0;
          for (int l = 0; l < D && degree == 1; ++l) want += a[l] * t[i * D + l];
          assert_close(p[i], want, 1e-10, 1.0);
        }
        double g[D];
        assert_int_equal(sfdopt_rbf_gradient(h, t, g), SFDOPT_OK);
        for (int l = 0; l < D; ++l) assert_close(g[l], degree == 1 ? a[l] : 0.0, 1e-9, 1.0);
        sfdopt_rbf_destroy(h);
      }
}

/* Gradients against fourth-order central differences of the prediction, for
 * every kernel with a tail and smoothing, two outputs, raw and scaled inputs. */
static void gradient_matches_differences(void **state) {
  (void)state;
  enum { N = 35, D = 3, M = 2, T = 6 };
  double x[N * D], y[N * M], t[T * D];
  fill(N, D, M, x, y);
  points(T, D, -0.8, 1.9, t);
  for (int k = 0; k < NKERNELS; ++k)
    for (int scaled = 0; scaled < 2; ++scaled) {
      sfdopt_rbf *h = rbf_make(D, M, kernels[k], 0.8, 1, 1e-4);
      assert_int_equal(sfdopt_rbf_set(h, SFDOPT_RBF_UNIT_SCALING, scaled), SFDOPT_OK);
      assert_int_equal(sfdopt_rbf_fit(h, N, x, y), SFDOPT_OK);
      for (int i = 0; i < T; ++i) {
        double g[D * M], xp[D], yp[4][M];
        assert_int_equal(sfdopt_rbf_gradient(h, t + i * D, g), SFDOPT_OK);
        for (int l = 0; l < D; ++l) {
          const double hstep = 1e-3, off[4] = {-2, -1, 1, 2};
          for (int s = 0; s < 4; ++s) {
            memcpy(xp, t + i * D, sizeof xp);
            xp[l] += off[s] * hstep;
            assert_int_equal(sfdopt_rbf_predict(h, xp, yp[s]), SFDOPT_OK);
          }
          for (int j = 0; j < M; ++j) {
            double fd = (yp[0][j] - 8 * yp[1][j] + 8 * yp[2][j] - yp[3][j]) / (12 * hstep);
            assert_close(g[l * M + j], fd, 1e-6, 1.0);
          }
        }
      }
      sfdopt_rbf_destroy(h);
    }
}

/* One Gaussian centre without a tail: s(x) = y1/(1 + lambda) exp(-eps^2 |u - u1|^2),
 * u = (x - lo)/(hi - lo), so ds/dx_k = -2 eps^2 (u_k - u1_k) s(x) / (hi_k - lo_k). */
static void gradient_closed_form(void **state) {
  (void)state;
  const double lo[2] = {-1.0, 10.0}, hi[2] = {3.0, 12.0}, x1[2] = {0.5, 11.0}, y1 = 2.5;
  const double eps = 1.7, lambda = 0.25, x[2] = {1.3, 10.4};
  sfdopt_rbf *h = rbf_make(2, 1, SFDOPT_RBF_GAUSSIAN, eps, -1, lambda);
  assert_int_equal(sfdopt_rbf_set_bounds(h, lo, hi), SFDOPT_OK);
  assert_int_equal(sfdopt_rbf_fit(h, 1, x1, &y1), SFDOPT_OK);
  double u[2], u1[2], r2 = 0;
  for (int k = 0; k < 2; ++k) {
    u[k] = (x[k] - lo[k]) / (hi[k] - lo[k]);
    u1[k] = (x1[k] - lo[k]) / (hi[k] - lo[k]);
    r2 += (u[k] - u1[k]) * (u[k] - u1[k]);
  }
  double s = y1 / (1 + lambda) * exp(-eps * eps * r2), got, g[2];
  assert_int_equal(sfdopt_rbf_predict(h, x, &got), SFDOPT_OK);
  assert_close(got, s, 1e-14, 0);
  assert_int_equal(sfdopt_rbf_gradient(h, x, g), SFDOPT_OK);
  for (int k = 0; k < 2; ++k)
    assert_close(g[k], -2 * eps * eps * (u[k] - u1[k]) * s / (hi[k] - lo[k]), 1e-14, 0);
  sfdopt_rbf_destroy(h);
}

/* Several outputs share one factorisation and equal separate fits. */
static void outputs_share_one_fit(void **state) {
  (void)state;
  enum { N = 25, D = 2, M = 2, T = 7 };
  double x[N * D], y[N * M], yj[N], t[T * D], p[T * M], pj[T];
  fill(N, D, M, x, y);
  points(T, D, -1, 2, t);
  sfdopt_rbf *h = rbf_make(D, M, SFDOPT_RBF_MULTIQUADRIC, 1.2, 1, 1e-3);
  assert_int_equal(sfdopt_rbf_fit(h, N, x, y), SFDOPT_OK);
  assert_int_equal(sfdopt_rbf_predict_many(h, T, t, p), SFDOPT_OK);
  for (int j = 0; j < M; ++j) {
    sfdopt_rbf *h1 = rbf_make(D, 1, SFDOPT_RBF_MULTIQUADRIC, 1.2, 1, 1e-3);
    for (int i = 0; i < N; ++i) yj[i] = y[i * M + j];
    assert_int_equal(sfdopt_rbf_fit(h1, N, x, yj), SFDOPT_OK);
    assert_int_equal(sfdopt_rbf_predict_many(h1, T, t, pj), SFDOPT_OK);
    for (int i = 0; i < T; ++i) assert_close(p[i * M + j], pj[i], 1e-13, 1.0);
    sfdopt_rbf_destroy(h1);
  }
  sfdopt_rbf_destroy(h);
}

/* A clone keeps its own fitted model; options set after a fit wait for the
 * next fit. */
static void clone_and_option_timing(void **state) {
  (void)state;
  enum { N = 20, D = 2 };
  double x[N * D], y[N], y2[N], t[2] = {0.3, 0.4}, a, b, c;
  fill(N, D, 1, x, y);
  for (int i = 0; i < N; ++i) y2[i] = 2 * y[i] + 1;
  sfdopt_rbf *h = rbf_make(D, 1, SFDOPT_RBF_CUBIC, 1, 1, 0), *cl;
  assert_int_equal(sfdopt_rbf_clone(h, &cl), SFDOPT_OK); /* unfitted clone */
  assert_int_equal(sfdopt_rbf_predict(cl, t, &a), SFDOPT_EINVAL);
  sfdopt_rbf_destroy(cl);
  double lo[2] = {-2, -2}, hi[2] = {3, 3};
  assert_int_equal(sfdopt_rbf_set_bounds(h, lo, hi), SFDOPT_OK);
  assert_int_equal(sfdopt_rbf_fit(h, N, x, y), SFDOPT_OK);
  assert_int_equal(sfdopt_rbf_predict(h, t, &a), SFDOPT_OK);
  assert_int_equal(sfdopt_rbf_clone(h, &cl), SFDOPT_OK);
  assert_int_equal(sfdopt_rbf_fit(h, N, x, y2), SFDOPT_OK);
  assert_int_equal(sfdopt_rbf_predict(cl, t, &b), SFDOPT_OK);
  assert_true(a == b);
  assert_int_equal(sfdopt_rbf_predict(h, t, &c), SFDOPT_OK);
  assert_close(c, 2 * a + 1, 1e-12, 1.0); /* linear in the data */
  assert_int_equal(sfdopt_rbf_set(cl, SFDOPT_RBF_KERNEL, SFDOPT_RBF_LINEAR), SFDOPT_OK);
  assert_int_equal(sfdopt_rbf_predict(cl, t, &b), SFDOPT_OK);
  assert_true(a == b);
  assert_int_equal(sfdopt_rbf_fit(cl, N, x, y), SFDOPT_OK);
  assert_int_equal(sfdopt_rbf_predict(cl, t, &b), SFDOPT_OK);
  assert_true(a != b);
  sfdopt_rbf_destroy(cl);
  sfdopt_rbf_destroy(h);
}

static void bad_input(void **state) {
  (void)state;
  enum { N = 12, D = 2 };
  double x[N * D], y[N], t[2] = {0.1, 0.2}, before, after = 7.0, g[2] = {5, 6};
  fill(N, D, 1, x, y);
  sfdopt_rbf *h = rbf_make(D, 1, SFDOPT_RBF_THIN_PLATE_SPLINE, 1, 1, 0);
  /* before any fit: no model */
  assert_int_equal(sfdopt_rbf_predict(h, t, &after), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_rbf_loo_rms(h, &after), SFDOPT_EINVAL);
  assert_true(after == 7.0);
  assert_int_equal(sfdopt_rbf_fit(h, N, x, y), SFDOPT_OK);
  assert_int_equal(sfdopt_rbf_predict(h, t, &before), SFDOPT_OK);

  assert_int_equal(sfdopt_rbf_fit(NULL, N, x, y), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_rbf_fit(h, N, NULL, y), SFDOPT_EINVAL);
  assert_contains(sfdopt_rbf_errmsg(h), "NULL");
  assert_int_equal(sfdopt_rbf_fit(h, 0, x, y), SFDOPT_EINVAL);
  /* degree 1 in 2-D has 3 terms */
  assert_int_equal(sfdopt_rbf_fit(h, 2, x, y), SFDOPT_EINVAL);
  assert_contains(sfdopt_rbf_errmsg(h), "3 terms");
  double xb[N * D], yb[N];
  memcpy(xb, x, sizeof x);
  memcpy(yb, y, sizeof y);
  xb[5] = NAN;
  assert_int_equal(sfdopt_rbf_fit(h, N, xb, y), SFDOPT_EINVAL);
  assert_contains(sfdopt_rbf_errmsg(h), "x[2][1]");
  yb[4] = INFINITY;
  assert_int_equal(sfdopt_rbf_fit(h, N, x, yb), SFDOPT_EINVAL);
  assert_contains(sfdopt_rbf_errmsg(h), "y[4][0]");
  /* coincident points without smoothing: singular, with a message */
  memcpy(xb, x, sizeof x);
  xb[2 * 7] = xb[2 * 3];
  xb[2 * 7 + 1] = xb[2 * 3 + 1];
  assert_int_equal(sfdopt_rbf_fit(h, N, xb, y), SFDOPT_ELINALG);
  assert_contains(sfdopt_rbf_errmsg(h), "points 3 and 7 coincide");
  /* collinear points with a linear tail: singular */
  double xl[N * D];
  for (int i = 0; i < N; ++i) xl[2 * i] = xl[2 * i + 1] = 0.1 * i;
  assert_int_equal(sfdopt_rbf_fit(h, N, xl, y), SFDOPT_ELINALG);
  assert_contains(sfdopt_rbf_errmsg(h), "singular");
  /* every failure kept the previous fit */
  assert_int_equal(sfdopt_rbf_predict(h, t, &after), SFDOPT_OK);
  assert_true(before == after);
  /* the message is that of the last failure: a success leaves it */
  assert_int_equal(sfdopt_rbf_fit(h, N, x, y), SFDOPT_OK);
  assert_contains(sfdopt_rbf_errmsg(h), "singular");
  /* smoothing makes coincident points fine */
  assert_int_equal(sfdopt_rbf_set(h, SFDOPT_RBF_SMOOTHING, 1e-3), SFDOPT_OK);
  assert_int_equal(sfdopt_rbf_fit(h, N, xb, y), SFDOPT_OK);

  /* bounds */
  const double lo[2] = {0, 1}, hi[2] = {1, 0.5}, hi_nan[2] = {1, NAN};
  assert_int_equal(sfdopt_rbf_set_bounds(h, lo, hi), SFDOPT_EINVAL);
  assert_contains(sfdopt_rbf_errmsg(h), "input 1");
  assert_int_equal(sfdopt_rbf_set_bounds(h, lo, hi_nan), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_rbf_set_bounds(h, lo, NULL), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_rbf_set_bounds(h, NULL, NULL), SFDOPT_OK);

  /* evaluation: the caller's NaN / inf is SFDOPT_EINVAL, NULLs; outputs
   * untouched */
  double tn[2] = {NAN, 0}, ti[2] = {0, -INFINITY};
  after = 7.0;
  assert_int_equal(sfdopt_rbf_predict(h, tn, &after), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_rbf_predict(h, ti, &after), SFDOPT_EINVAL);
  assert_true(after == 7.0);
  assert_int_equal(sfdopt_rbf_gradient(h, tn, g), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_rbf_gradient(h, ti, g), SFDOPT_EINVAL);
  assert_true(g[0] == 5 && g[1] == 6);
  /* n x n_dims wrapping around to 0: rejected, nothing read or written */
  assert_int_equal(sfdopt_rbf_predict_many(h, SIZE_MAX / 2 + 1, t, &after), SFDOPT_EINVAL);
  assert_true(after == 7.0);
  assert_int_equal(sfdopt_rbf_predict_many(h, 0, t, &after), SFDOPT_OK);
  assert_true(after == 7.0);
  assert_int_equal(sfdopt_rbf_predict(h, NULL, &after), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_rbf_predict(NULL, t, &after), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_rbf_gradient(h, t, NULL), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_rbf_loo_errors(h, NULL), SFDOPT_EINVAL);
  sfdopt_rbf_destroy(h);
}

/* Far outside the data a finite point can overflow the kernel sum: at
 * |x| = 1e300 (r^2 ~ 1e600 after unit scaling) every unbounded kernel's
 * value is +-inf, so the surrogate is inf or NaN there; the reviewer's case
 * is the cubic at 1e150 (r^3 ~ 1e450). That is SFDOPT_ENONFINITE with the
 * outputs untouched, for a batch whose first point is fine too; the bounded
 * kernels (Gaussian, inverse multiquadric) leave only the finite tail. */
static void overflow_far_outside(void **state) {
  (void)state;
  enum { N = 12, D = 2, M = 2 };
  double x[N * D], y[N * M];
  fill(N, D, M, x, y);
  const double far[D] = {1e300, 0}, batch[2 * D] = {0.3, 0.4, 1e300, 0};
  for (int k = 0; k < NKERNELS; ++k) {
    const int bounded =
        kernels[k] == SFDOPT_RBF_GAUSSIAN || kernels[k] == SFDOPT_RBF_INVERSE_MULTIQUADRIC;
    sfdopt_rbf *h = rbf_make(D, M, kernels[k], 1.0, 1, 0.0);
    assert_int_equal(sfdopt_rbf_fit(h, N, x, y), SFDOPT_OK);
    double out[2 * M] = {7, 7, 7, 7};
    if (bounded) {
      assert_int_equal(sfdopt_rbf_predict(h, far, out), SFDOPT_OK);
      assert_true(isfinite(out[0]) && isfinite(out[1]));
    } else {
      assert_int_equal(sfdopt_rbf_predict(h, far, out), SFDOPT_ENONFINITE);
      assert_int_equal(sfdopt_rbf_predict_many(h, 2, batch, out), SFDOPT_ENONFINITE);
      for (int i = 0; i < 2 * M; ++i) assert_true(out[i] == 7);
    }
    sfdopt_rbf_destroy(h);
  }
  /* gradients: psi grows like r for the cubic and like log r for the
   * thin-plate spline, times r: infinite at 1e300 */
  const int grows[] = {SFDOPT_RBF_CUBIC, SFDOPT_RBF_THIN_PLATE_SPLINE};
  for (int k = 0; k < 2; ++k) {
    sfdopt_rbf *h = rbf_make(D, M, grows[k], 1.0, 1, 0.0);
    assert_int_equal(sfdopt_rbf_fit(h, N, x, y), SFDOPT_OK);
    double g[D * M] = {5, 5, 5, 5}, out[M] = {7, 7};
    assert_int_equal(sfdopt_rbf_gradient(h, far, g), SFDOPT_ENONFINITE);
    for (int i = 0; i < D * M; ++i) assert_true(g[i] == 5);
    if (grows[k] == SFDOPT_RBF_CUBIC) {
      const double reviewer[D] = {1e150, -1e150};
      assert_int_equal(sfdopt_rbf_predict(h, reviewer, out), SFDOPT_ENONFINITE);
      assert_true(out[0] == 7 && out[1] == 7);
    }
    sfdopt_rbf_destroy(h);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(defaults_and_bounds),
      cmocka_unit_test(interpolates_at_nodes),
      cmocka_unit_test(reproduces_polynomials),
      cmocka_unit_test(gradient_matches_differences),
      cmocka_unit_test(gradient_closed_form),
      cmocka_unit_test(outputs_share_one_fit),
      cmocka_unit_test(clone_and_option_timing),
      cmocka_unit_test(bad_input),
      cmocka_unit_test(overflow_far_outside),
  };
  return cmocka_run_group_tests_name("sfdopt_rbf", tests, NULL, NULL);
}
