/* The infill criteria against their closed forms (values of the formulas
 * evaluated to 40 digits with mpmath, and hand-derived hypervolume
 * improvements), the selection against a dense grid of the criterion on
 * known 1-D GPs, believer and constant-liar batches (distinct points, each a
 * maximiser of the criterion of the fixed-hyperparameter refit built here by
 * hand), EHVI against a Monte-Carlo average of exact improvements, the loop,
 * determinism, and every rejection with its message. */
#include <float.h>
#include <stdlib.h>

#include "rotorsfd/sfdopt/infill.h"
#include "rotorsfd/sfdopt/pareto.h"
#include "test_util.h"

static void ei_closed_form(void **state) {
  (void)state;
  /* {mu, sigma, f_min, EI, -Phi(z), phi(z)} */
  static const double c[][6] = {
      {0, 1, 0, 0.39894228040143267794, -0.5, 0.39894228040143267794},
      {1, 2, 0, 0.39559311480261205919, -0.30853753872598689636, 0.35206532676429947777},
      {0.3, 0.5, 1, 0.71833407135423269377, -0.9192433407662289535, 0.14972746563574485264},
      {5, 1, 0, 5.3461655338328149539e-8, -2.8665157187919391167e-7, 1.4867195147342977079e-6},
      {7, 1, 0, 1.7603260116374831218e-13, -1.2798125438858350044e-12,
       9.1347204083645933429e-12},
      {12, 1, 0, 1.4605201169845547802e-34, -1.7764821120776789977e-33,
       2.146383735663060345e-32},
      {30, 1, 0, 1.6319567340914011894e-199, -4.9067139271481870595e-198,
       1.473646134878547519e-196},
  };
  for (size_t i = 0; i < sizeof c / sizeof c[0]; ++i) {
    double ei, dmu, ds;
    assert_int_equal(sfdopt_infill_expected_improvement(c[i][0], c[i][1], c[i][2], &ei, &dmu, &ds),
                     SFDOPT_OK);
    assert_close(ei, c[i][3], 1e-13, 0);
    assert_close(dmu, c[i][4], 1e-13, 0);
    assert_close(ds, c[i][5], 1e-13, 0);
  }
  /* sigma = 0: the improvement itself */
  double ei, dmu;
  assert_int_equal(sfdopt_infill_expected_improvement(2.0, 0.0, 1.0, &ei, &dmu, NULL), SFDOPT_OK);
  assert_true(ei == 0.0 && dmu == 0.0);
  assert_int_equal(sfdopt_infill_expected_improvement(1.0, 0.0, 1.0, &ei, NULL, NULL), SFDOPT_OK);
  assert_true(ei == 0.0);
  assert_int_equal(sfdopt_infill_expected_improvement(0.25, 0.0, 1.0, &ei, &dmu, NULL), SFDOPT_OK);
  assert_true(ei == 0.75 && dmu == -1.0);
  /* monotone: decreasing in mu, increasing in sigma, and above max(f_min - mu, 0) */
  double prev = INFINITY;
  for (int i = 0; i <= 400; ++i) {
    const double mu = -10.0 + 0.05 * i;
    assert_int_equal(sfdopt_infill_expected_improvement(mu, 0.7, 0.0, &ei, NULL, NULL), SFDOPT_OK);
    assert_true(ei < prev && ei > 0.0 && ei >= fmax(-mu, 0.0));
    prev = ei;
  }
  prev = 0.0; /* from sigma = 0.05, z = -20 (below, EI underflows to 0) */
  for (int i = 5; i <= 400; ++i) {
    assert_int_equal(sfdopt_infill_expected_improvement(1.0, 0.01 * i, 0.0, &ei, NULL, NULL),
                     SFDOPT_OK);
    assert_true(ei > prev);
    prev = ei;
  }
  /* rejections leave the output alone */
  ei = 42.0;
  assert_int_equal(sfdopt_infill_expected_improvement(0.0, -1.0, 0.0, &ei, NULL, NULL),
                   SFDOPT_EINVAL);
  assert_int_equal(sfdopt_infill_expected_improvement(NAN, 1.0, 0.0, &ei, NULL, NULL),
                   SFDOPT_EINVAL);
  assert_int_equal(sfdopt_infill_expected_improvement(0.0, INFINITY, 0.0, &ei, NULL, NULL),
                   SFDOPT_EINVAL);
  assert_int_equal(sfdopt_infill_expected_improvement(0.0, 1.0, 0.0, NULL, NULL, NULL),
                   SFDOPT_EINVAL);
  assert_true(ei == 42.0);
}

static void lcb_closed_form(void **state) {
  (void)state;
  double v = 7.0;
  assert_int_equal(sfdopt_infill_lower_confidence_bound(1.0, 0.5, 2.0, &v), SFDOPT_OK);
  assert_true(v == 0.0);
  assert_int_equal(sfdopt_infill_lower_confidence_bound(-3.0, 2.0, 0.0, &v), SFDOPT_OK);
  assert_true(v == -3.0);
  assert_int_equal(sfdopt_infill_lower_confidence_bound(1.0, 0.5, -1.0, &v), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_infill_lower_confidence_bound(1.0, -0.5, 1.0, &v), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_infill_lower_confidence_bound(1.0, NAN, 1.0, &v), SFDOPT_EINVAL);
  assert_true(v == -3.0);
}

static void ehvi_hand_derived(void **state) {
  (void)state;
  double v;
  /* no front: E[(r1 - Y1)^+] E[(r2 - Y2)^+] = phi(0)^2 = 1 / (2 pi) */
  const double m0[2] = {0, 0}, s1[2] = {1, 1}, r0[2] = {0, 0};
  assert_int_equal(sfdopt_infill_ehvi_2d(m0, s1, NULL, 0, r0, &v), SFDOPT_OK);
  assert_close(v, 0.15915494309189533577, 1e-14, 0);
  /* front {(0, 0)}, ref (1, 1): G(0) G(1) + (G(1) - G(0)) G(0), G(a) = a Phi(a) + phi(a) */
  const double p0[2] = {0, 0}, r1[2] = {1, 1};
  assert_int_equal(sfdopt_infill_ehvi_2d(m0, s1, p0, 1, r1, &v), SFDOPT_OK);
  assert_close(v, 0.70520574536891014866, 1e-14, 0);
  /* sigma = 0: the improvement of a sure point. Front (1,3), (2,2), (3,1), a
   * dominated (3,3) and one beyond the reference (0, 5); ref (4, 4), HV 6 */
  const double F[] = {3, 3, 1, 3, 0, 5, 2, 2, 3, 1}, r4[2] = {4, 4}, s0[2] = {0, 0};
  const double a[2] = {0.5, 0.5}, b[2] = {1.5, 1.5}, c[2] = {2.5, 2.5}, e[2] = {5, 0};
  assert_int_equal(sfdopt_infill_ehvi_2d(a, s0, F, 5, r4, &v), SFDOPT_OK);
  assert_close(v, 12.25 - 6.0, 1e-15, 0);
  assert_int_equal(sfdopt_infill_ehvi_2d(b, s0, F, 5, r4, &v), SFDOPT_OK);
  assert_close(v, 6.25 - 5.0, 1e-15, 0); /* dominated part: 0.5 + 2 + 2.5 */
  assert_int_equal(sfdopt_infill_ehvi_2d(c, s0, F, 5, r4, &v), SFDOPT_OK);
  assert_true(v == 0.0); /* dominated by (2, 2) */
  assert_int_equal(sfdopt_infill_ehvi_2d(e, s0, F, 5, r4, &v), SFDOPT_OK);
  assert_true(v == 0.0); /* beyond the reference */
  /* Monte Carlo: the mean of the exact improvement HV(F + y) - HV(F) over
   * 40,000 normal draws (Box-Muller on a fixed LCG), within 4 standard
   * errors */
  const double mu[2] = {2.2, 1.6}, sg[2] = {0.8, 0.5};
  double ehvi;
  assert_int_equal(sfdopt_infill_ehvi_2d(mu, sg, F, 5, r4, &ehvi), SFDOPT_OK);
  double hv0, P[12], s = 0.0, s2 = 0.0;
  memcpy(P, F, sizeof F);
  assert_int_equal(sfdopt_pareto_hypervolume(F, 5, 2, r4, &hv0), SFDOPT_OK);
  assert_close(hv0, 6.0, 1e-15, 0);
  uint64_t lcg = 12345;
  const int N = 40000;
  for (int i = 0; i < N; ++i) {
    double u[2];
    for (int k = 0; k < 2; ++k) {
      lcg = lcg * 6364136223846793005ULL + 1442695040888963407ULL;
      u[k] = ((double)(lcg >> 11) + 0.5) / 9007199254740992.0;
    }
    const double rr = sqrt(-2.0 * log(u[0]));
    P[10] = mu[0] + sg[0] * rr * cos(2.0 * TEST_PI * u[1]);
    P[11] = mu[1] + sg[1] * rr * sin(2.0 * TEST_PI * u[1]);
    double hv;
    assert_int_equal(sfdopt_pareto_hypervolume(P, 6, 2, r4, &hv), SFDOPT_OK);
    s += hv - hv0;
    s2 += (hv - hv0) * (hv - hv0);
  }
  const double mean = s / N, se = sqrt((s2 / N - mean * mean) / N);
  assert_true(fabs(ehvi - mean) <= 4.0 * se);
  assert_true(se < 0.02 * mean);
  /* rejections */
  const double neg[2] = {1, -1};
  v = 3.0;
  assert_int_equal(sfdopt_infill_ehvi_2d(mu, neg, F, 5, r4, &v), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_infill_ehvi_2d(mu, sg, NULL, 2, r4, &v), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_infill_ehvi_2d(mu, sg, F, 5, NULL, &v), SFDOPT_EINVAL);
  const double Fn[2] = {NAN, 1};
  assert_int_equal(sfdopt_infill_ehvi_2d(mu, sg, Fn, 1, r4, &v), SFDOPT_EINVAL);
  assert_true(v == 3.0);
}

/* ---- selection on known 1-D GPs ------------------------------------------ */

#define N1 5
static const double X1[N1] = {0.05, 0.3, 0.45, 0.7, 0.95};

static double f1(double x) { return sin(7.0 * x) + 0.5 * x; }
static double f2(double x) { return cos(5.0 * x) - 0.3 * x; }

/* A GP of m outputs at fixed hyperparameters on [0, 1] (squared
 * exponential, l = 0.15, s2 = 1, constant trend, raw targets). */
static sfdopt_gp *gp_fixed(size_t m, size_t n, const double *x, const double *y) {
  sfdopt_gp *g;
  const double lo = 0.0, hi = 1.0, l = 0.15;
  assert_int_equal(sfdopt_gp_create(&g, 1, m), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set(g, SFDOPT_GP_KERNEL, SFDOPT_GP_SQUARED_EXPONENTIAL), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set(g, SFDOPT_GP_NORMALIZE_Y, 0), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set(g, SFDOPT_GP_OPTIMIZE, 0), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set(g, SFDOPT_GP_NUGGET, 0), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set_bounds(g, &lo, &hi), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set_length_scales(g, &l), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_fit(g, n, x, y), SFDOPT_OK);
  return g;
}

static void data1(size_t m, double *y) {
  for (size_t i = 0; i < N1; ++i) {
    y[i * m] = f1(X1[i]);
    if (m > 1) y[i * m + 1] = f2(X1[i]);
  }
}

/* The dense grid's best value and where, of the criterion of h on (g, data). */
#define GRID 20001
static void grid_best(sfdopt_infill *h, const sfdopt_gp *g, size_t n, const double *x,
                      const double *y, double *best, double *at) {
  static double pts[GRID], val[GRID];
  for (int i = 0; i < GRID; ++i) pts[i] = (double)i / (GRID - 1);
  assert_int_equal(sfdopt_infill_evaluate(h, g, n, x, y, GRID, pts, val), SFDOPT_OK);
  *best = -INFINITY;
  for (int i = 0; i < GRID; ++i)
    if (val[i] > *best) {
      *best = val[i];
      *at = pts[i];
    }
}

static void select_maximises_criterion(void **state) {
  (void)state;
  for (int crit = SFDOPT_INFILL_EI; crit <= SFDOPT_INFILL_EHVI; ++crit) {
    const size_t m = crit == SFDOPT_INFILL_EHVI ? 2 : 1;
    double y[2 * N1];
    data1(m, y);
    sfdopt_gp *g = gp_fixed(m, N1, X1, y);
    sfdopt_infill *h;
    assert_int_equal(sfdopt_infill_create(&h, 1), SFDOPT_OK);
    assert_int_equal(sfdopt_infill_set(h, SFDOPT_INFILL_CRITERION, crit), SFDOPT_OK);
    assert_int_equal(sfdopt_infill_set(h, SFDOPT_INFILL_TOLERANCE, 1e-8), SFDOPT_OK);
    double xs, best, at = -1.0, v;
    assert_int_equal(sfdopt_infill_select(h, g, N1, X1, y, 1, &xs), SFDOPT_OK);
    grid_best(h, g, N1, X1, y, &best, &at);
    assert_int_equal(sfdopt_infill_evaluate(h, g, N1, X1, y, 1, &xs, &v), SFDOPT_OK);
    assert_true(v >= best * (1.0 - 1e-9));
    assert_true(fabs(xs - at) < 1e-3);
    /* the criterion values are the closed forms of the GP's prediction */
    double mu[2], var[2], q = 0.62, want;
    assert_int_equal(sfdopt_gp_predict(g, &q, mu, var), SFDOPT_OK);
    assert_int_equal(sfdopt_infill_evaluate(h, g, N1, X1, y, 1, &q, &v), SFDOPT_OK);
    double f_min = y[0];
    for (size_t i = 1; i < N1; ++i) f_min = fmin(f_min, y[i * m]);
    if (crit == SFDOPT_INFILL_EI) {
      assert_int_equal(sfdopt_infill_expected_improvement(mu[0], sqrt(var[0]), f_min, &want, NULL,
                                                          NULL),
                       SFDOPT_OK);
    } else if (crit == SFDOPT_INFILL_LCB) {
      want = 2.0 * sqrt(var[0]) - mu[0];
    } else if (crit == SFDOPT_INFILL_VARIANCE) {
      want = var[0];
    } else {
      /* the automatic reference: max + 0.1 (max - min) per objective */
      double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY}, ref[2], sd[2];
      for (size_t i = 0; i < N1; ++i)
        for (int k = 0; k < 2; ++k) {
          lo[k] = fmin(lo[k], y[i * 2 + k]);
          hi[k] = fmax(hi[k], y[i * 2 + k]);
        }
      for (int k = 0; k < 2; ++k) {
        ref[k] = hi[k] + 0.1 * (hi[k] - lo[k]);
        sd[k] = sqrt(var[k]);
      }
      assert_int_equal(sfdopt_infill_ehvi_2d(mu, sd, y, N1, ref, &want), SFDOPT_OK);
    }
    assert_close(v, want, 1e-14, 1e-300);
    sfdopt_infill_destroy(h);
    sfdopt_gp_destroy(g);
  }
}

/* Batches: q distinct points in the box, the second a maximiser of the
 * criterion of the refit (by hand here, at the same fixed hyperparameters)
 * with the first point's believed or lied value. The caller's GP is fitted
 * by maximum likelihood, so a refit that re-estimated them would differ. */
static void batches_refit_at_fixed_hyperparameters(void **state) {
  (void)state;
  double y[N1];
  data1(1, y);
  const double lo = 0.0, hi = 1.0;
  sfdopt_gp *g;
  assert_int_equal(sfdopt_gp_create(&g, 1, 1), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set(g, SFDOPT_GP_NORMALIZE_Y, 0), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set(g, SFDOPT_GP_FIT_NUGGET, 0), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set(g, SFDOPT_GP_NUGGET, 0), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set_bounds(g, &lo, &hi), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_fit(g, N1, X1, y), SFDOPT_OK);
  double ell, s2, n2, ell_after, s2_after;
  assert_int_equal(sfdopt_gp_get_hyperparameters(g, 0, &ell, &s2, &n2), SFDOPT_OK);
  for (int batch = SFDOPT_INFILL_BELIEVER; batch <= SFDOPT_INFILL_LIAR_MAX; ++batch)
    for (int crit = SFDOPT_INFILL_EI; crit <= SFDOPT_INFILL_VARIANCE; ++crit) {
      sfdopt_infill *h;
      assert_int_equal(sfdopt_infill_create(&h, 1), SFDOPT_OK);
      assert_int_equal(sfdopt_infill_set(h, SFDOPT_INFILL_CRITERION, crit), SFDOPT_OK);
      assert_int_equal(sfdopt_infill_set(h, SFDOPT_INFILL_BATCH, batch), SFDOPT_OK);
      assert_int_equal(sfdopt_infill_set(h, SFDOPT_INFILL_TOLERANCE, 1e-8), SFDOPT_OK);
      double xb[4];
      assert_int_equal(sfdopt_infill_select(h, g, N1, X1, y, 4, xb), SFDOPT_OK);
      for (int i = 0; i < 4; ++i) {
        assert_true(xb[i] >= 0.0 && xb[i] <= 1.0);
        for (int k = 0; k < i; ++k) assert_true(fabs(xb[i] - xb[k]) >= 1e-6);
        for (int k = 0; k < N1; ++k) assert_true(fabs(xb[i] - X1[k]) >= 1e-6);
      }
      /* the first point is the single selection's */
      double x1;
      assert_int_equal(sfdopt_infill_select(h, g, N1, X1, y, 1, &x1), SFDOPT_OK);
      assert_true(x1 == xb[0]);
      /* the refit by hand: data + (x1, lie), the fitted hyperparameters fixed */
      double lie, mn = y[0], mx = y[0], av = 0.0;
      for (int i = 0; i < N1; ++i) {
        mn = fmin(mn, y[i]);
        mx = fmax(mx, y[i]);
        av += y[i] / N1;
      }
      assert_int_equal(sfdopt_gp_predict(g, &x1, &lie, NULL), SFDOPT_OK);
      if (batch == SFDOPT_INFILL_LIAR_MIN) lie = mn;
      if (batch == SFDOPT_INFILL_LIAR_MEAN) lie = av;
      if (batch == SFDOPT_INFILL_LIAR_MAX) lie = mx;
      double x2[N1 + 1], y2[N1 + 1];
      memcpy(x2, X1, sizeof X1);
      memcpy(y2, y, sizeof y);
      x2[N1] = x1;
      y2[N1] = lie;
      sfdopt_gp *r;
      assert_int_equal(sfdopt_gp_create(&r, 1, 1), SFDOPT_OK);
      assert_int_equal(sfdopt_gp_set(r, SFDOPT_GP_NORMALIZE_Y, 0), SFDOPT_OK);
      assert_int_equal(sfdopt_gp_set(r, SFDOPT_GP_OPTIMIZE, 0), SFDOPT_OK);
      assert_int_equal(sfdopt_gp_set(r, SFDOPT_GP_SIGNAL_VARIANCE, s2), SFDOPT_OK);
      assert_int_equal(sfdopt_gp_set(r, SFDOPT_GP_NUGGET, n2), SFDOPT_OK);
      assert_int_equal(sfdopt_gp_set_length_scales(r, &ell), SFDOPT_OK);
      assert_int_equal(sfdopt_gp_set_bounds(r, &lo, &hi), SFDOPT_OK);
      assert_int_equal(sfdopt_gp_fit(r, N1 + 1, x2, y2), SFDOPT_OK);
      double best, at = -1.0, v;
      grid_best(h, r, N1 + 1, x2, y2, &best, &at);
      assert_int_equal(sfdopt_infill_evaluate(h, r, N1 + 1, x2, y2, 1, &xb[1], &v), SFDOPT_OK);
      assert_true(v >= best - 1e-9 * fabs(best) - 1e-15);
      sfdopt_gp_destroy(r);
      sfdopt_infill_destroy(h);
    }
  /* the caller's GP is untouched */
  assert_int_equal(sfdopt_gp_get_hyperparameters(g, 0, &ell_after, &s2_after, NULL), SFDOPT_OK);
  assert_true(ell_after == ell && s2_after == s2);
  assert_int_equal((int)sfdopt_gp_point_count(g), N1);
  sfdopt_gp_destroy(g);
}

/* ---- the loop ------------------------------------------------------------ */

typedef struct calls {
  int n, fail_at, nan_at;
} calls;

/* Branin-like bowl in 2-D: (x0 - 0.3)^2 + (x1 - 0.6)^2, minimum 0. */
static int bowl(void *ud, size_t n, const double *x, double *y) {
  calls *c = ud;
  ++c->n;
  if (c->n == c->fail_at) return 7;
  for (size_t i = 0; i < n; ++i) {
    const double a = x[2 * i] - 0.3, b = x[2 * i + 1] - 0.6;
    y[i] = c->n == c->nan_at ? NAN : a * a + b * b;
  }
  return 0;
}

static sfdopt_gp *gp2(void) {
  sfdopt_gp *g;
  assert_int_equal(sfdopt_gp_create(&g, 2, 1), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set(g, SFDOPT_GP_STARTS, 2), SFDOPT_OK);
  return g;
}

static void run_loop(void **state) {
  (void)state;
  sfdopt_infill *h;
  assert_int_equal(sfdopt_infill_create(&h, 2), SFDOPT_OK);
  calls c = {0, -1, -1};
  assert_int_equal(sfdopt_infill_set_objective(h, bowl, &c), SFDOPT_OK);
  assert_int_equal(sfdopt_infill_set(h, SFDOPT_INFILL_INITIAL_POINTS, 8), SFDOPT_OK);
  assert_int_equal(sfdopt_infill_set(h, SFDOPT_INFILL_BATCH_SIZE, 3), SFDOPT_OK);
  assert_int_equal(sfdopt_infill_set_seed(h, 5), SFDOPT_OK);
  sfdopt_gp *g = gp2();
  double x[2 * 20], y[20], x2[2 * 20], y2[20];
  size_t n = 0, n2 = 0;
  assert_int_equal(sfdopt_infill_run(h, g, 20, x, y, &n), SFDOPT_OK);
  assert_int_equal((int)n, 20);
  assert_int_equal(c.n, 1 + 4); /* the LHS, then batches of 3, 3, 3, 3 */
  assert_int_equal((int)sfdopt_gp_point_count(g), 20);
  double best = INFINITY;
  for (int i = 0; i < 20; ++i) {
    assert_true(x[2 * i] >= 0 && x[2 * i] <= 1 && x[2 * i + 1] >= 0 && x[2 * i + 1] <= 1);
    if (i >= 8) best = fmin(best, y[i]);
  }
  assert_true(best < 1e-3); /* the infill found the bowl's bottom */
  /* determinism: the same seed, the same bytes */
  sfdopt_gp *g2 = gp2();
  c.n = 0;
  assert_int_equal(sfdopt_infill_run(h, g2, 20, x2, y2, &n2), SFDOPT_OK);
  assert_int_equal((int)n2, 20);
  assert_memory_equal(x, x2, sizeof x);
  assert_memory_equal(y, y2, sizeof y);
  /* the target stops it after the batch that reaches it */
  assert_int_equal(sfdopt_infill_set(h, SFDOPT_INFILL_TARGET, 1e9), SFDOPT_OK);
  c.n = 0;
  assert_int_equal(sfdopt_infill_run(h, g2, 20, x2, y2, &n2), SFDOPT_OK);
  assert_int_equal((int)n2, 8);
  assert_int_equal(sfdopt_infill_set(h, SFDOPT_INFILL_TARGET, -DBL_MAX), SFDOPT_OK);
  /* a failing objective, a NaN: the batches so far are kept */
  c.n = 0;
  c.fail_at = 3;
  assert_int_equal(sfdopt_infill_run(h, g2, 20, x2, y2, &n2), SFDOPT_ECALLBACK);
  assert_int_equal((int)n2, 11);
  assert_contains(sfdopt_infill_errmsg(h), "returned 7");
  assert_memory_equal(x, x2, 11 * 2 * sizeof(double));
  c.n = 0;
  c.fail_at = -1;
  c.nan_at = 2;
  assert_int_equal(sfdopt_infill_run(h, g2, 20, x2, y2, &n2), SFDOPT_ENONFINITE);
  assert_int_equal((int)n2, 8);
  assert_contains(sfdopt_infill_errmsg(h), "y[8][0] = nan");
  /* bad calls */
  assert_int_equal(sfdopt_infill_run(h, g2, 0, x2, y2, &n2), SFDOPT_EINVAL);
  assert_contains(sfdopt_infill_errmsg(h), "budget");
  assert_int_equal(sfdopt_infill_set_objective(h, NULL, NULL), SFDOPT_OK);
  assert_int_equal(sfdopt_infill_run(h, g2, 20, x2, y2, &n2), SFDOPT_EINVAL);
  assert_contains(sfdopt_infill_errmsg(h), "no objective");
  assert_int_equal(sfdopt_infill_set_objective(h, bowl, &c), SFDOPT_OK);
  assert_int_equal(sfdopt_infill_set(h, SFDOPT_INFILL_CRITERION, SFDOPT_INFILL_EHVI), SFDOPT_OK);
  assert_int_equal(sfdopt_infill_run(h, g2, 20, x2, y2, &n2), SFDOPT_EINVAL);
  assert_contains(sfdopt_infill_errmsg(h), "1 outputs");
  sfdopt_gp_destroy(g);
  sfdopt_gp_destroy(g2);
  sfdopt_infill_destroy(h);
}

/* x^2 and (x - 1)^2 on [0, 1]: every x is Pareto-optimal, f2 = (1 - sqrt f1)^2,
 * and the front's hypervolume to (1, 1) is int_0^1 (2 sqrt t - t) dt = 5/6. */
static int two_bowls(void *ud, size_t n, const double *x, double *y) {
  (void)ud;
  for (size_t i = 0; i < n; ++i) {
    y[2 * i] = x[i] * x[i];
    y[2 * i + 1] = (x[i] - 1) * (x[i] - 1);
  }
  return 0;
}

static void run_ehvi(void **state) {
  (void)state;
  sfdopt_infill *h;
  sfdopt_gp *g;
  assert_int_equal(sfdopt_infill_create(&h, 1), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_create(&g, 1, 2), SFDOPT_OK);
  assert_int_equal(sfdopt_gp_set(g, SFDOPT_GP_STARTS, 2), SFDOPT_OK);
  assert_int_equal(sfdopt_infill_set_objective(h, two_bowls, NULL), SFDOPT_OK);
  assert_int_equal(sfdopt_infill_set(h, SFDOPT_INFILL_CRITERION, SFDOPT_INFILL_EHVI), SFDOPT_OK);
  assert_int_equal(sfdopt_infill_set(h, SFDOPT_INFILL_INITIAL_POINTS, 4), SFDOPT_OK);
  assert_int_equal(sfdopt_infill_set(h, SFDOPT_INFILL_BATCH_SIZE, 2), SFDOPT_OK);
  const double target = 0.95 * 5.0 / 6.0, ref[2] = {1, 1};
  assert_int_equal(sfdopt_infill_set(h, SFDOPT_INFILL_TARGET_HYPERVOLUME, target), SFDOPT_OK);
  double x[40], y[80], hv;
  size_t n = 0;
  assert_int_equal(sfdopt_infill_run(h, g, 40, x, y, &n), SFDOPT_EINVAL);
  assert_contains(sfdopt_infill_errmsg(h), "needs a reference point");
  assert_int_equal(sfdopt_infill_set_reference(h, ref), SFDOPT_OK);
  assert_int_equal(sfdopt_infill_run(h, g, 40, x, y, &n), SFDOPT_OK);
  assert_true(n > 4 && n < 40);
  assert_int_equal(sfdopt_pareto_hypervolume(y, n, 2, ref, &hv), SFDOPT_OK);
  assert_true(hv >= target);
  /* it stopped after the batch that reached the target */
  assert_int_equal(sfdopt_pareto_hypervolume(y, n - 2, 2, ref, &hv), SFDOPT_OK);
  assert_true(hv < target);
  sfdopt_gp_destroy(g);
  sfdopt_infill_destroy(h);
}

static void rejections(void **state) {
  (void)state;
  sfdopt_infill *h = NULL;
  assert_int_equal(sfdopt_infill_create(&h, 0), SFDOPT_EINVAL);
  assert_null(h);
  assert_int_equal(sfdopt_infill_create(NULL, 1), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_infill_create(&h, 1), SFDOPT_OK);
  assert_string_equal(sfdopt_infill_errmsg(h), "");
  double v;
  assert_int_equal(sfdopt_infill_set(h, SFDOPT_INFILL_KAPPA, -1.0), SFDOPT_EINVAL);
  assert_contains(sfdopt_infill_errmsg(h), "SFDOPT_INFILL_KAPPA");
  assert_int_equal(sfdopt_infill_set(h, SFDOPT_INFILL_CRITERION, 5), SFDOPT_EINVAL);
  assert_contains(sfdopt_infill_errmsg(h), "SFDOPT_INFILL_CRITERION");
  assert_int_equal(sfdopt_infill_set(h, SFDOPT_INFILL_BATCH_SIZE, 2.5), SFDOPT_EINVAL);
  assert_contains(sfdopt_infill_errmsg(h), "not an integer");
  assert_int_equal(sfdopt_infill_set(h, SFDOPT_INFILL_TOLERANCE, NAN), SFDOPT_EINVAL);
  assert_contains(sfdopt_infill_errmsg(h), "SFDOPT_INFILL_TOLERANCE");
  assert_int_equal(sfdopt_infill_set(h, (sfdopt_infill_param)99, 1.0), SFDOPT_EINVAL);
  assert_contains(sfdopt_infill_errmsg(h), "unknown parameter");
  assert_int_equal(sfdopt_infill_get(h, SFDOPT_INFILL_KAPPA, &v), SFDOPT_OK);
  assert_true(v == 2.0); /* unchanged */
  double lo, hi;
  assert_int_equal(sfdopt_infill_param_bounds(SFDOPT_INFILL_STARTS, &lo, &hi), SFDOPT_OK);
  assert_true(lo == 0.0 && hi == 1000.0);
  const double b0 = 1.0, b1 = 1.0;
  assert_int_equal(sfdopt_infill_set_bounds(h, &b0, &b1), SFDOPT_EINVAL);
  assert_contains(sfdopt_infill_errmsg(h), "variable 0");
  const double rn[2] = {1.0, INFINITY};
  assert_int_equal(sfdopt_infill_set_reference(h, rn), SFDOPT_EINVAL);
  assert_contains(sfdopt_infill_errmsg(h), "reference");
  /* selection */
  double y[2 * N1], xs = -1.0;
  data1(1, y);
  sfdopt_gp *g = gp_fixed(1, N1, X1, y);
  assert_int_equal(sfdopt_infill_select(h, g, N1, X1, y, 0, &xs), SFDOPT_EINVAL);
  assert_contains(sfdopt_infill_errmsg(h), "q = 0");
  assert_int_equal(sfdopt_infill_select(h, g, N1 - 1, X1, y, 1, &xs), SFDOPT_EINVAL);
  assert_contains(sfdopt_infill_errmsg(h), "fitted to 5");
  assert_int_equal(sfdopt_infill_select(h, g, N1, X1, NULL, 1, &xs), SFDOPT_EINVAL);
  assert_contains(sfdopt_infill_errmsg(h), "NULL");
  y[2] = NAN;
  assert_int_equal(sfdopt_infill_select(h, g, N1, X1, y, 1, &xs), SFDOPT_EINVAL);
  assert_contains(sfdopt_infill_errmsg(h), "y[2][0] = nan");
  data1(1, y);
  assert_int_equal(sfdopt_infill_set(h, SFDOPT_INFILL_CRITERION, SFDOPT_INFILL_EHVI), SFDOPT_OK);
  assert_int_equal(sfdopt_infill_select(h, g, N1, X1, y, 1, &xs), SFDOPT_EINVAL);
  assert_contains(sfdopt_infill_errmsg(h), "needs GP outputs 0 and the next");
  assert_int_equal(sfdopt_infill_set(h, SFDOPT_INFILL_CRITERION, SFDOPT_INFILL_EI), SFDOPT_OK);
  assert_int_equal(sfdopt_infill_set(h, SFDOPT_INFILL_OUTPUT, 1), SFDOPT_OK);
  assert_int_equal(sfdopt_infill_select(h, g, N1, X1, y, 1, &xs), SFDOPT_EINVAL);
  assert_contains(sfdopt_infill_errmsg(h), "needs GP output 1, but the GP has 1 output");
  assert_int_equal(sfdopt_infill_set(h, SFDOPT_INFILL_OUTPUT, 0), SFDOPT_OK);
  sfdopt_infill *h2;
  assert_int_equal(sfdopt_infill_create(&h2, 2), SFDOPT_OK);
  assert_int_equal(sfdopt_infill_select(h2, g, N1, X1, y, 1, &xs), SFDOPT_EINVAL);
  assert_contains(sfdopt_infill_errmsg(h2), "the GP has 1 inputs, the infill handle 2");
  assert_true(xs == -1.0); /* untouched */
  /* a clone selects the same point */
  sfdopt_infill *c;
  double xa, xc;
  assert_int_equal(sfdopt_infill_set_seed(h, 11), SFDOPT_OK);
  assert_int_equal(sfdopt_infill_clone(h, &c), SFDOPT_OK);
  assert_int_equal(sfdopt_infill_select(h, g, N1, X1, y, 1, &xa), SFDOPT_OK);
  assert_int_equal(sfdopt_infill_select(c, g, N1, X1, y, 1, &xc), SFDOPT_OK);
  assert_true(xa == xc);
  uint64_t seed;
  assert_int_equal(sfdopt_infill_get_seed(c, &seed), SFDOPT_OK);
  assert_true(seed == 11);
  sfdopt_infill_destroy(c);
  sfdopt_infill_destroy(h2);
  sfdopt_infill_destroy(h);
  sfdopt_infill_destroy(NULL);
  sfdopt_gp_destroy(g);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(ei_closed_form),
      cmocka_unit_test(lcb_closed_form),
      cmocka_unit_test(ehvi_hand_derived),
      cmocka_unit_test(select_maximises_criterion),
      cmocka_unit_test(batches_refit_at_fixed_hyperparameters),
      cmocka_unit_test(run_loop),
      cmocka_unit_test(run_ehvi),
      cmocka_unit_test(rejections),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
