/* The study engine's kriging candidates (SFDOPT_STUDY_SURROGATE_FAMILIES):
 * the option's bounds and default, a smooth output that a GP fits far better
 * than every RBF (the GP wins leave-one-out and the verified optimum is the
 * known one), an output that an RBF reproduces exactly staying RBF, the
 * predicted standard deviations, and the same bytes on a second run. */
#include <string.h>

#include "rotorsfd/sfdopt/gp.h"
#include "rotorsfd/sfdopt/rbf.h"
#include "test_sfdopt_study_util.h"

/* y0 = 2 - exp(-(x0 - 0.35)^2 / (2 0.15^2) - (x1 - 0.6)^2 / (2 0.5^2)) on
 * [0, 1]^2: an analytic bump, minimum 1 at (0.35, 0.6), of the
 * squared-exponential kernel's form with a length scale per variable, which
 * a GP's one length scale per variable follows and the RBFs' one radial
 * shape cannot; y1 = 1 + x0 + 2 x1, a plane, which the RBFs' linear
 * tail reproduces to rounding (a GP of constant trend only approaches it). */
static void bump_and_plane(const double *x, double *y, double *c) {
  (void)c;
  const double a = x[0] - 0.35, b = x[1] - 0.6;
  y[0] = 2 - exp(-a * a / (2 * 0.15 * 0.15) - b * b / (2 * 0.5 * 0.5));
  y[1] = 1 + x[0] + 2 * x[1];
}

static void option(void **state) {
  (void)state;
  sfdopt_study *h;
  assert_int_equal(sfdopt_study_create(&h, 2, 1), SFDOPT_OK);
  double v, lo, hi;
  assert_int_equal(sfdopt_study_get(h, SFDOPT_STUDY_SURROGATE_FAMILIES, &v), SFDOPT_OK);
  assert_true(v == (SFDOPT_STUDY_FAMILY_RBF | SFDOPT_STUDY_FAMILY_GP)); /* the default */
  assert_int_equal(sfdopt_study_param_bounds(SFDOPT_STUDY_SURROGATE_FAMILIES, &lo, &hi),
                   SFDOPT_OK);
  assert_true(lo == 1 && hi == 3);
  static const double BAD[] = {0, 4, 1.5, NAN};
  for (size_t i = 0; i < sizeof BAD / sizeof BAD[0]; ++i) {
    assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_SURROGATE_FAMILIES, BAD[i]),
                     SFDOPT_EINVAL);
    assert_contains(sfdopt_study_errmsg(h), "SFDOPT_STUDY_SURROGATE_FAMILIES");
  }
  assert_int_equal(sfdopt_study_get(h, SFDOPT_STUDY_SURROGATE_FAMILIES, &v), SFDOPT_OK);
  assert_true(v == (SFDOPT_STUDY_FAMILY_RBF | SFDOPT_STUDY_FAMILY_GP)); /* the default */
  for (int f = 1; f <= 3; ++f)
    assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_SURROGATE_FAMILIES, f), SFDOPT_OK);
  double x[2] = {0.5, 0.5}, sd[1];
  assert_int_equal(sfdopt_study_predict_sd(h, x, sd), SFDOPT_EINVAL); /* not fitted */
  sfdopt_study_destroy(h);
}

/* A study of the bump (objective) and the plane (monitor), 30 designs. */
static sfdopt_study *bump_study(study_test_sim *sim, int families) {
  sfdopt_study *h = study_test_make(sim);
  assert_int_equal(sfdopt_study_set_output(h, 1, "plane", SFDOPT_STUDY_MONITOR, 0, 1, 0),
                   SFDOPT_OK);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_SAMPLES, 30), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_SURROGATE_FAMILIES, families), SFDOPT_OK);
  /* the families compared on the same designs */
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_INFILL_BUDGET, 0), SFDOPT_OK);
  const double start[2] = {0.9, 0.1};
  assert_int_equal(sfdopt_study_set_start(h, start), SFDOPT_OK);
  assert_int_equal(sfdopt_study_run(h), SFDOPT_OK);
  return h;
}

static double field(const sfdopt_study *h, size_t k, sfdopt_study_surrogate_field f) {
  double v = NAN;
  assert_int_equal(sfdopt_study_surrogate_get(h, k, f, &v), SFDOPT_OK);
  return v;
}

static void gp_wins_smooth_rbf_keeps_plane(void **state) {
  (void)state;
  study_test_sim sim = {bump_and_plane, NULL, 2, 2, 0, 0, 0, 0, 0, 0, NULL, 0};
  sfdopt_study *rbf = bump_study(&sim, SFDOPT_STUDY_FAMILY_RBF);
  sfdopt_study *both = bump_study(&sim, SFDOPT_STUDY_FAMILY_RBF | SFDOPT_STUDY_FAMILY_GP);
  /* RBF only: the family is RBF; the candidates are 2 transforms x 6
   * kernels (one input map: every variable linear, lo = 0 rules out log) */
  assert_int_equal((int)field(rbf, 0, SFDOPT_STUDY_SURROGATE_FAMILY), SFDOPT_STUDY_FAMILY_RBF);
  assert_int_equal((int)field(rbf, 0, SFDOPT_STUDY_SURROGATE_CANDIDATES), 12);
  /* both: 2 x (6 + 3) candidates; the bump's surrogate a GP, its kernel
   * reported apart from the RBF kernels, and its leave-one-out error under
   * a fifth of the best RBF's */
  assert_int_equal((int)field(both, 0, SFDOPT_STUDY_SURROGATE_CANDIDATES), 18);
  assert_int_equal((int)field(both, 0, SFDOPT_STUDY_SURROGATE_FAMILY), SFDOPT_STUDY_FAMILY_GP);
  const int kernel = (int)field(both, 0, SFDOPT_STUDY_SURROGATE_KERNEL);
  assert_true(kernel > SFDOPT_STUDY_GP_KERNEL_BASE + 0 &&
              kernel <= SFDOPT_STUDY_GP_KERNEL_BASE + SFDOPT_GP_MATERN52);
  assert_true(field(both, 0, SFDOPT_STUDY_SURROGATE_EPSILON) == 1);
  const double loo_rbf = field(rbf, 0, SFDOPT_STUDY_SURROGATE_LOO_MEAN);
  const double loo_gp = field(both, 0, SFDOPT_STUDY_SURROGATE_LOO_MEAN);
  assert_true(loo_gp < 0.2 * loo_rbf);
  /* and the validation agrees: the GP's mean error under half the RBF's */
  assert_true(field(both, 0, SFDOPT_STUDY_SURROGATE_VALIDATION_MEAN) <
              0.5 * field(rbf, 0, SFDOPT_STUDY_SURROGATE_VALIDATION_MEAN));
  /* the plane: an RBF with its linear tail is exact, so it stays RBF */
  assert_int_equal((int)field(both, 1, SFDOPT_STUDY_SURROGATE_FAMILY), SFDOPT_STUDY_FAMILY_RBF);
  assert_true(field(both, 1, SFDOPT_STUDY_SURROGATE_KERNEL) < SFDOPT_STUDY_GP_KERNEL_BASE);
  assert_true(field(both, 1, SFDOPT_STUDY_SURROGATE_LOO_MAX) < 1e-9);
  /* the verified optimum of the GP study: (0.35, 0.6), value 1 */
  double x[2], y[2];
  study_test_verified(both, 1, x, y);
  assert_close(x[0], 0.35, 0.01, 1);
  assert_close(x[1], 0.6, 0.01, 1);
  assert_close(y[0], 1, 1e-4, 1);
  /* standard deviations: the GP's finite and positive between the designs,
   * NaN for the RBF; the same call on the RBF-only study NaN throughout */
  double sd[2], sd_rbf[2];
  assert_int_equal(sfdopt_study_predict_sd(both, x, sd), SFDOPT_OK);
  assert_true(isfinite(sd[0]) && sd[0] > 0 && sd[0] < 0.01);
  assert_true(isnan(sd[1]));
  assert_int_equal(sfdopt_study_predict_sd(rbf, x, sd_rbf), SFDOPT_OK);
  assert_true(isnan(sd_rbf[0]) && isnan(sd_rbf[1]));
  /* at a training design the latent variance is the nugget's order at most:
   * far below its value between the designs */
  double xt[2], sdt[2];
  assert_int_equal(sfdopt_study_design(both, SFDOPT_STUDY_PHASE_DESIGNS, 0, xt, NULL, NULL, NULL),
                   SFDOPT_OK);
  assert_int_equal(sfdopt_study_predict_sd(both, xt, sdt), SFDOPT_OK);
  const double mid[2] = {0.5, 0.5};
  assert_int_equal(sfdopt_study_predict_sd(both, mid, sd), SFDOPT_OK);
  assert_true(sdt[0] < 0.1 * sd[0]);
  const double bad[2] = {NAN, 0.5};
  assert_int_equal(sfdopt_study_predict_sd(both, bad, sd), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_study_predict_sd(NULL, mid, sd), SFDOPT_EINVAL);
  sfdopt_study_destroy(rbf);
  sfdopt_study_destroy(both);
}

/* An output of two components (1 + x0, 2 - x1), its value their norm: with
 * GP candidates only and the norm's transform there are the 3 GP kernels,
 * the chosen one a GP, the verified optimum the known corner, and the
 * standard deviation through the norm finite and small (the components are
 * planes, which the GP fits to a few millionths) at a design and between. */
static void components(const double *x, double *y, double *c) {
  c[0] = 1 + x[0];
  c[1] = 2 - x[1];
  y[0] = hypot(c[0], c[1]);
}

static void gp_only_norm(void **state) {
  (void)state;
  study_test_sim sim = {components, NULL, 2, 1, 2, 0, 0, 0, 0, 0, NULL, 0};
  sfdopt_study *h = study_test_make(&sim);
  assert_int_equal(sfdopt_study_set_output(h, 0, "r", SFDOPT_STUDY_OBJECTIVE, 0, 1, 2), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_SAMPLES, 20), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_SURROGATE_FAMILIES, SFDOPT_STUDY_FAMILY_GP),
                   SFDOPT_OK);
  assert_int_equal(sfdopt_study_set(h, SFDOPT_STUDY_OUTPUT_TRANSFORM, SFDOPT_STUDY_FIT_NORM),
                   SFDOPT_OK);
  assert_int_equal(sfdopt_study_run(h), SFDOPT_OK);
  assert_int_equal((int)field(h, 0, SFDOPT_STUDY_SURROGATE_CANDIDATES), 3);
  assert_int_equal((int)field(h, 0, SFDOPT_STUDY_SURROGATE_FAMILY), SFDOPT_STUDY_FAMILY_GP);
  assert_int_equal((int)field(h, 0, SFDOPT_STUDY_SURROGATE_TRANSFORM), SFDOPT_STUDY_FIT_NORM);
  /* the minimum of |(1 + x0, 2 - x1)| on the square: |(1, 1)| at the corner (0, 1) */
  double x[2], y[1];
  study_test_verified(h, 1, x, y);
  assert_close(x[0], 0, 1e-3, 1);
  assert_close(x[1], 1, 1e-3, 1);
  assert_close(y[0], sqrt(2), 1e-3, 1);
  const double mid[2] = {0.5, 0.5};
  double p, sd, sdt, xt[2];
  assert_int_equal(sfdopt_study_predict(h, mid, &p), SFDOPT_OK);
  assert_close(p, hypot(1.5, 1.5), 1e-3, 1);
  assert_int_equal(sfdopt_study_predict_sd(h, mid, &sd), SFDOPT_OK);
  assert_true(isfinite(sd) && sd > 0 && sd < 1e-2);
  assert_int_equal(sfdopt_study_design(h, SFDOPT_STUDY_PHASE_DESIGNS, 3, xt, NULL, NULL, NULL),
                   SFDOPT_OK);
  assert_int_equal(sfdopt_study_predict_sd(h, xt, &sdt), SFDOPT_OK);
  assert_true(isfinite(sdt) && sdt >= 0 && sdt < 1e-2);
  sfdopt_study_destroy(h);
}

/* Every prediction, standard deviation, front and verified design of two
 * runs with kriging, the second with its rows evaluated backwards. */
static void same_bytes(void **state) {
  (void)state;
  study_test_sim a = {bump_and_plane, NULL, 2, 2, 0, 0, 0, 0, 0, 0, NULL, 0};
  study_test_sim b = a;
  b.reverse = 1;
  sfdopt_study *h[2] = {bump_study(&a, 3), bump_study(&b, 3)};
  double p[2][2], s[2][2], o[2][2], loo[2][2];
  const double x[2] = {0.2, 0.7};
  for (int r = 0; r < 2; ++r) {
    assert_int_equal(sfdopt_study_predict(h[r], x, p[r]), SFDOPT_OK);
    assert_int_equal(sfdopt_study_predict_sd(h[r], x, s[r]), SFDOPT_OK);
    assert_int_equal(sfdopt_study_optimum(h[r], o[r], NULL), SFDOPT_OK);
    loo[r][0] = field(h[r], 0, SFDOPT_STUDY_SURROGATE_LOO_MEAN);
    loo[r][1] = field(h[r], 0, SFDOPT_STUDY_SURROGATE_VALIDATION_MAX);
  }
  assert_memory_equal(p[0], p[1], sizeof p[0]);
  assert_memory_equal(s[0], s[1], sizeof s[0]);
  assert_memory_equal(o[0], o[1], sizeof o[0]);
  assert_memory_equal(loo[0], loo[1], sizeof loo[0]);
  sfdopt_study_destroy(h[0]);
  sfdopt_study_destroy(h[1]);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(option),
      cmocka_unit_test(gp_wins_smooth_rbf_keeps_plane),
      cmocka_unit_test(gp_only_norm),
      cmocka_unit_test(same_bytes),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
