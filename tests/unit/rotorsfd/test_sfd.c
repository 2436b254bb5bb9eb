/* Squeeze film damper (eqs. 13–14) against closed forms, ROSS's published
 * coefficients and an independent adaptive quadrature. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include "rotorsfd/sfd.h"
#include "rotorsfd/status.h"
#include "test_util.h"

/* GSL's default handler aborts; the library must never reach it. This
 * handler fails the test instead, so any call that would is caught. */
static void gsl_handler(const char *reason, const char *file, int line, int err) {
  fail_msg("GSL error handler reached: %s (%s:%d, %d)", reason, file, line, err);
}

static int setup(void **state) {
  rsfd_sfd *s;
  assert_int_equal(rsfd_sfd_create(&s), RSFD_OK);
  *state = s;
  return 0;
}
static int teardown(void **state) {
  rsfd_sfd_destroy(*state);
  return 0;
}

/* K = mu Rs L^3 / c^2 of eq. 14 from the handle's parameters; *c = c. */
static double film_constant(const rsfd_sfd *s, double *c) {
  double mu, rs, l;
  rsfd_sfd_get(s, RSFD_SFD_CLEARANCE, c);
  rsfd_sfd_get(s, RSFD_SFD_VISCOSITY, &mu);
  rsfd_sfd_get(s, RSFD_SFD_RADIUS, &rs);
  rsfd_sfd_get(s, RSFD_SFD_LENGTH, &l);
  return mu * rs * l * l * l / (*c * *c);
}

/* The circular-centred-orbit closed forms (docs/model.md, "Squeeze film damper"). */
static void circular_reference(double eps, double I[3]) {
  double b2 = 1 - eps * eps;
  I[0] = TEST_PI * (1 + 2 * eps * eps) / (2 * pow(b2, 2.5));
  I[1] = 2 * eps / (b2 * b2);
  I[2] = TEST_PI / (2 * pow(b2, 1.5));
}

static void closed_form_matches_circular_orbit(void **state) {
  rsfd_sfd *s = *state;
  const double eps[] = {0.0, 1e-9, 1e-4, 0.01, 0.1, 0.3, 0.5, 0.7, 0.9, 0.95};
  for (size_t k = 0; k < sizeof eps / sizeof *eps; ++k) {
    double I[3], R[3];
    assert_int_equal(rsfd_sfd_integrals(s, eps[k], TEST_PI, I), RSFD_OK);
    circular_reference(eps[k], R);
    assert_close(I[0], R[0], 1e-12, 0);
    assert_close(I[1], R[1], 1e-12, 1e-300);
    if (eps[k] > 0) assert_close(I[1], R[1], 1e-12, 0);
    assert_close(I[2], R[2], 1e-12, 0);
  }
}

/* The force on a journal whirling on a centred circle: Ft opposes the whirl,
 * Fr points to the centre, both with the closed forms of docs/model.md. */
static void force_on_circular_orbit(void **state) {
  rsfd_sfd *s = *state;
  double c;
  const double K = film_constant(s, &c), omega = 1000.0;
  const double eps[] = {0.05, 0.5, 0.9, 0.95};
  for (size_t k = 0; k < 4; ++k)
    for (double phi = 0.1; phi < 6.3; phi += 1.3) {
      double e = eps[k] * c, x = e * cos(phi), y = e * sin(phi);
      double vx = -omega * y, vy = omega * x, f[2];
      assert_int_equal(rsfd_sfd_force(s, x, y, vx, vy, f), RSFD_OK);
      double fr = (f[0] * x + f[1] * y) / e, ft = (-f[0] * y + f[1] * x) / e;
      double b2 = 1 - eps[k] * eps[k];
      assert_close(fr, -2 * K * eps[k] * eps[k] * omega / (b2 * b2), 1e-12, 0);
      assert_close(ft, -K * eps[k] * omega * TEST_PI / (2 * pow(b2, 1.5)), 1e-12, 0);
    }
}

/* ROSS (ross-rotordynamics) documents this test vector for its short,
 * cavitated squeeze film damper: K = 1.69362e8 N/m, C = 1.18284e5 N s/m. */
static void ross_test_vector(void **state) {
  rsfd_sfd *s = *state;
  assert_int_equal(rsfd_sfd_set(s, RSFD_SFD_VISCOSITY, 0.0279679), RSFD_OK);
  assert_int_equal(rsfd_sfd_set(s, RSFD_SFD_RADIUS, 0.06477), RSFD_OK);
  assert_int_equal(rsfd_sfd_set(s, RSFD_SFD_LENGTH, 0.02286), RSFD_OK);
  assert_int_equal(rsfd_sfd_set(s, RSFD_SFD_CLEARANCE, 7.62e-5), RSFD_OK);
  double k, cd;
  assert_int_equal(rsfd_sfd_linear_coefficients(s, 0.5, 1947.787, &k, &cd), RSFD_OK);
  /* the published figures carry 6 significant digits */
  assert_close(k, 1.69362e8, 5e-6, 0);
  assert_close(cd, 1.18284e5, 5e-6, 0);
  /* and the quadrature path gives the same to its own accuracy */
  assert_int_equal(rsfd_sfd_set(s, RSFD_SFD_METHOD, RSFD_SFD_GAUSS_LEGENDRE), RSFD_OK);
  assert_int_equal(rsfd_sfd_set(s, RSFD_SFD_QUAD_ORDER, 64), RSFD_OK);
  double k2, cd2;
  assert_int_equal(rsfd_sfd_linear_coefficients(s, 0.5, 1947.787, &k2, &cd2), RSFD_OK);
  assert_close(k2, k, 1e-13, 0);
  assert_close(cd2, cd, 1e-13, 0);
}

/* Independent reference: GSL's adaptive QAGS on the raw integrands. */
struct integrand {
  double eps;
  int which;
};
static double integrand_fn(double th, void *p) {
  const struct integrand *q = p;
  double c = cos(th), s = sin(th), u = 1 + q->eps * c, d = u * u * u;
  return q->which == 0 ? c * c / d : q->which == 1 ? s * c / d : s * s / d;
}
static void adaptive_reference(double eps, double theta1, double I[3]) {
  /* QAGS may report that round-off limits it (a tiny I2 against epsrel):
   * that is fine for a reference, so its handler is off while it runs. */
  gsl_error_handler_t *old = gsl_set_error_handler_off();
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(1000);
  for (int j = 0; j < 3; ++j) {
    struct integrand q = {eps, j};
    gsl_function F = {integrand_fn, &q};
    double err;
    /* split at the peak so QAGS sees smooth panels */
    double a = theta1, b = theta1 + TEST_PI, peak = TEST_PI + 2 * TEST_PI * ceil((a - TEST_PI) / (2 * TEST_PI));
    double r1 = 0, r2 = 0;
    if (peak > a && peak < b) {
      gsl_integration_qags(&F, a, peak, 1e-15, 1e-13, 1000, w, &r1, &err);
      gsl_integration_qags(&F, peak, b, 1e-15, 1e-13, 1000, w, &r2, &err);
    } else {
      gsl_integration_qags(&F, a, b, 1e-15, 1e-13, 1000, w, &r1, &err);
    }
    I[j] = r1 + r2;
  }
  gsl_integration_workspace_free(w);
  gsl_set_error_handler(old);
}

static void closed_form_any_theta1(void **state) {
  rsfd_sfd *s = *state;
  const double eps[] = {1e-3, 0.2, 0.5, 0.8, 0.9, 0.95, 0.99};
  for (size_t k = 0; k < 7; ++k)
    for (double th = -7.0; th < 7.0; th += 0.37) {
      double I[3], R[3];
      assert_int_equal(rsfd_sfd_integrals(s, eps[k], th, I), RSFD_OK);
      adaptive_reference(eps[k], th, R);
      /* relative to the largest of the three, since I2 crosses zero */
      double scale = fmax(fabs(R[0]), fmax(fabs(R[1]), fabs(R[2])));
      for (int j = 0; j < 3; ++j) assert_close(I[j], R[j], 1e-12, scale);
    }
}

/* Gauss–Legendre with the split at the minimum film converges fast; without
 * it the interior peak costs accuracy (docs/model.md, "Measured accuracy of the integrals"). */
static void quadrature_converges(void **state) {
  rsfd_sfd *s = *state;
  double Ic[3], Iq[3];
  assert_int_equal(rsfd_sfd_integrals(s, 0.9, TEST_PI / 2, Ic), RSFD_OK);
  assert_int_equal(rsfd_sfd_set(s, RSFD_SFD_METHOD, RSFD_SFD_GAUSS_LEGENDRE), RSFD_OK);
  assert_int_equal(rsfd_sfd_set(s, RSFD_SFD_QUAD_ORDER, 64), RSFD_OK);
  assert_int_equal(rsfd_sfd_integrals(s, 0.9, TEST_PI / 2, Iq), RSFD_OK);
  for (int j = 0; j < 3; ++j) assert_close(Iq[j], Ic[j], 1e-12, Ic[0]);
  /* one unsplit 16-point panel: about 6e-3 wrong (docs/model.md, "Measured accuracy of the integrals") */
  assert_int_equal(rsfd_sfd_set(s, RSFD_SFD_QUAD_SPLIT, 0), RSFD_OK);
  assert_int_equal(rsfd_sfd_set(s, RSFD_SFD_QUAD_ORDER, 16), RSFD_OK);
  assert_int_equal(rsfd_sfd_integrals(s, 0.9, TEST_PI / 2, Iq), RSFD_OK);
  double err = 0; /* relative to I1, the largest: I2 is zero here */
  for (int j = 0; j < 3; ++j) err = fmax(err, fabs(Iq[j] - Ic[j]) / Ic[0]);
  assert_true(err > 1e-3 && err < 2e-2);
}

/* The force through the closed form (theta1 from its cosine and sine) and
 * through 64-point split quadrature (theta1 from atan2) agree for general
 * motions: squeeze and whirl together, both whirl senses. */
static void general_motion_both_paths(void **state) {
  rsfd_sfd *s = *state, *q;
  assert_int_equal(rsfd_sfd_clone(s, &q), RSFD_OK);
  assert_int_equal(rsfd_sfd_set(q, RSFD_SFD_METHOD, RSFD_SFD_GAUSS_LEGENDRE), RSFD_OK);
  assert_int_equal(rsfd_sfd_set(q, RSFD_SFD_QUAD_ORDER, 64), RSFD_OK);
  double c;
  rsfd_sfd_get(s, RSFD_SFD_CLEARANCE, &c);
  for (int i = 0; i < 200; ++i) {
    double eps = 0.9 * (i % 10 + 0.5) / 10, a = 0.37 * i, e = eps * c;
    double vx = 0.05 * cos(1.3 * i), vy = 0.05 * sin(0.7 * i + 1);
    double f1[2], f2[2];
    assert_int_equal(rsfd_sfd_force(s, e * cos(a), e * sin(a), vx, vy, f1), RSFD_OK);
    assert_int_equal(rsfd_sfd_force(q, e * cos(a), e * sin(a), vx, vy, f2), RSFD_OK);
    double scale = hypot(f1[0], f1[1]);
    assert_close(f2[0], f1[0], 1e-12, scale);
    assert_close(f2[1], f1[1], 1e-12, scale);
  }
  rsfd_sfd_destroy(q);
}

static void small_eccentricity_limit(void **state) {
  rsfd_sfd *s = *state;
  double c;
  const double d = TEST_PI / 2 * film_constant(s, &c) / c;
  const double vx = 0.03, vy = -0.02;
  double f[2];
  /* exactly centred: the formulas divide by zero, the limit must be used */
  assert_int_equal(rsfd_sfd_force(s, 0, 0, vx, vy, f), RSFD_OK);
  assert_close(f[0], -d * vx, 1e-15, 0);
  assert_close(f[1], -d * vy, 1e-15, 0);
  /* just above the switch the full formula agrees with the limit */
  const double e = 1e-9 * c;
  assert_int_equal(rsfd_sfd_force(s, e * 0.6, e * 0.8, vx, vy, f), RSFD_OK);
  assert_close(f[0], -d * vx, 1e-7, 0);
  assert_close(f[1], -d * vy, 1e-7, 0);
}

/* The film carries pressure only where it is squeezed: a purely radial
 * outward motion meets a force opposing it, with no tangential part. */
static void pure_squeeze(void **state) {
  rsfd_sfd *s = *state;
  double c;
  rsfd_sfd_get(s, RSFD_SFD_CLEARANCE, &c);
  double f[2], I[3];
  assert_int_equal(rsfd_sfd_force(s, 0.5 * c, 0, 0.01, 0, f), RSFD_OK);
  assert_true(f[0] < 0);
  /* theta1 = pi/2: I2 = -2 eps c^3/(1 - eps^2 c^2)^2 with c = cos(pi/2) = 0 */
  assert_int_equal(rsfd_sfd_integrals(s, 0.5, TEST_PI / 2, I), RSFD_OK);
  assert_true(fabs(I[1]) < 1e-15);
  assert_true(fabs(f[1]) < 1e-12 * fabs(f[0]));
}

static void touching_is_a_status(void **state) {
  rsfd_sfd *s = *state;
  double c;
  rsfd_sfd_get(s, RSFD_SFD_CLEARANCE, &c);
  double f[2] = {42, 43}, I[3];
  assert_int_equal(rsfd_sfd_force(s, c, 0, 0, 1, f), RSFD_ETOUCH);
  assert_int_equal(rsfd_sfd_force(s, 0.8 * c, 0.7 * c, 0, 1, f), RSFD_ETOUCH);
  assert_true(f[0] == 42 && f[1] == 43);
  assert_int_equal(rsfd_sfd_integrals(s, 1.0, TEST_PI, I), RSFD_ETOUCH);
  assert_int_equal(rsfd_sfd_linear_coefficients(s, 1.2, 100, NULL, NULL), RSFD_ETOUCH);
  assert_int_equal(rsfd_sfd_force(s, NAN, 0, 0, 1, f), RSFD_ENONFINITE);
  assert_int_equal(rsfd_sfd_force(s, 0, 0, INFINITY, 1, f), RSFD_ENONFINITE);
  assert_true(f[0] == 42 && f[1] == 43);
}

static void bad_parameters_rejected(void **state) {
  rsfd_sfd *s = *state;
  const double bad_c[] = {0.0, -1e-5, NAN, INFINITY};
  for (int i = 0; i < 4; ++i) {
    assert_int_equal(rsfd_sfd_set(s, RSFD_SFD_CLEARANCE, bad_c[i]), RSFD_EINVAL);
    assert_contains(rsfd_sfd_errmsg(s), "RSFD_SFD_CLEARANCE");
  }
  double c;
  rsfd_sfd_get(s, RSFD_SFD_CLEARANCE, &c);
  assert_true(c == 8e-5);
  assert_int_equal(rsfd_sfd_set(s, RSFD_SFD_VISCOSITY, -0.02), RSFD_EINVAL);
  assert_contains(rsfd_sfd_errmsg(s), "RSFD_SFD_VISCOSITY");
  assert_int_equal(rsfd_sfd_set(s, RSFD_SFD_QUAD_ORDER, 0), RSFD_EINVAL);
  assert_int_equal(rsfd_sfd_set(s, RSFD_SFD_QUAD_ORDER, 12.5), RSFD_EINVAL);
  assert_contains(rsfd_sfd_errmsg(s), "RSFD_SFD_QUAD_ORDER");
  assert_int_equal(rsfd_sfd_set(s, RSFD_SFD_METHOD, 2), RSFD_EINVAL);
  assert_contains(rsfd_sfd_errmsg(s), "RSFD_SFD_METHOD");
  assert_int_equal(rsfd_sfd_set(s, (rsfd_sfd_param)99, 1), RSFD_EINVAL);
  assert_contains(rsfd_sfd_errmsg(s), "99");
  /* bounds at the end of the double range are said in words */
  assert_int_equal(rsfd_sfd_set(s, RSFD_SFD_CLEARANCE, -1e-5), RSFD_EINVAL);
  assert_contains(rsfd_sfd_errmsg(s), "RSFD_SFD_CLEARANCE (radial clearance c (m)) = -1e-05, must be > 0");
  assert_int_equal(rsfd_sfd_set(s, RSFD_SFD_CLEARANCE, INFINITY), RSFD_EINVAL);
  assert_contains(rsfd_sfd_errmsg(s), "= inf, must be finite");
  assert_int_equal(rsfd_sfd_set(s, RSFD_SFD_METHOD, 2), RSFD_EINVAL);
  assert_contains(rsfd_sfd_errmsg(s), "= 2 is outside [0, 1]");
  double lo, hi;
  assert_int_equal(rsfd_sfd_param_bounds(RSFD_SFD_CLEARANCE, &lo, &hi), RSFD_OK);
  assert_true(lo > 0 && hi > 1);
  assert_int_equal(rsfd_sfd_integrals(s, -0.1, 0, (double[3]){0}), RSFD_EINVAL);
}

/* The uncavitated film: over the whole period I1 = pi (1 + 2 eps^2) / beta^5,
 * I2 = 0, I3 = pi / beta^3 for any theta1; on a circular orbit there is no
 * radial force, twice the pi-film's damping, and the e -> 0 limit doubles. */
static void full_film(void **state) {
  rsfd_sfd *s = *state;
  assert_int_equal(rsfd_sfd_set(s, RSFD_SFD_FILM, RSFD_SFD_FULL_FILM), RSFD_OK);
  for (int method = 0; method <= 1; ++method) {
    assert_int_equal(rsfd_sfd_set(s, RSFD_SFD_METHOD, method), RSFD_OK);
    assert_int_equal(rsfd_sfd_set(s, RSFD_SFD_QUAD_ORDER, 64), RSFD_OK);
    const double eps[] = {0.0, 0.3, 0.7, 0.9};
    for (int k = 0; k < 4; ++k)
      for (double th = -3.0; th < 7.0; th += 0.9) {
        double I[3], b2 = 1 - eps[k] * eps[k];
        assert_int_equal(rsfd_sfd_integrals(s, eps[k], th, I), RSFD_OK);
        assert_close(I[0], TEST_PI * (1 + 2 * eps[k] * eps[k]) / pow(b2, 2.5), 1e-12, 0);
        assert_close(I[1], 0.0, 1e-12, I[0]);
        assert_close(I[2], TEST_PI / pow(b2, 1.5), 1e-12, 0);
      }
  }
  double c, kl, cl;
  const double K = film_constant(s, &c);
  assert_int_equal(rsfd_sfd_linear_coefficients(s, 0.5, 1000.0, &kl, &cl), RSFD_OK);
  assert_close(kl, 0.0, 1e-12, 1e3 * cl);
  assert_close(cl, TEST_PI * K / (c * pow(0.75, 1.5)), 1e-12, 0);
  double f[2];
  assert_int_equal(rsfd_sfd_force(s, 0, 0, 0.01, -0.02, f), RSFD_OK);
  assert_close(f[0], -TEST_PI * K / c * 0.01, 1e-15, 0);
  assert_close(f[1], TEST_PI * K / c * 0.02, 1e-15, 0);
  assert_int_equal(rsfd_sfd_set(s, RSFD_SFD_FILM, 2), RSFD_EINVAL);
  assert_contains(rsfd_sfd_errmsg(s), "RSFD_SFD_FILM");
}

/* Every Gauss–Legendre order GSL can tabulate is usable, and the rule is
 * exact for a polynomial-like small-eps integrand. */
static void any_quadrature_order(void **state) {
  rsfd_sfd *s = *state;
  assert_int_equal(rsfd_sfd_set(s, RSFD_SFD_METHOD, RSFD_SFD_GAUSS_LEGENDRE), RSFD_OK);
  const int orders[] = {1, 2, 7, 16, 33, 100, 1024};
  for (int i = 0; i < 7; ++i) {
    assert_int_equal(rsfd_sfd_set(s, RSFD_SFD_QUAD_ORDER, orders[i]), RSFD_OK);
    double I[3];
    assert_int_equal(rsfd_sfd_integrals(s, 0.0, 0.3, I), RSFD_OK);
    if (orders[i] >= 16) assert_close(I[2], TEST_PI / 2, 1e-13, 0);
  }
  rsfd_sfd *copy;
  assert_int_equal(rsfd_sfd_clone(s, &copy), RSFD_OK);
  rsfd_sfd_destroy(s);
  *state = copy;
  double I[3];
  assert_int_equal(rsfd_sfd_integrals(copy, 0.5, TEST_PI, I), RSFD_OK);
  double R[3];
  circular_reference(0.5, R);
  assert_close(I[0], R[0], 1e-13, 0);
}

int main(void) {
  gsl_set_error_handler(gsl_handler);
  const struct CMUnitTest tests[] = {
      cmocka_unit_test_setup_teardown(closed_form_matches_circular_orbit, setup, teardown),
      cmocka_unit_test_setup_teardown(force_on_circular_orbit, setup, teardown),
      cmocka_unit_test_setup_teardown(ross_test_vector, setup, teardown),
      cmocka_unit_test_setup_teardown(closed_form_any_theta1, setup, teardown),
      cmocka_unit_test_setup_teardown(quadrature_converges, setup, teardown),
      cmocka_unit_test_setup_teardown(general_motion_both_paths, setup, teardown),
      cmocka_unit_test_setup_teardown(small_eccentricity_limit, setup, teardown),
      cmocka_unit_test_setup_teardown(pure_squeeze, setup, teardown),
      cmocka_unit_test_setup_teardown(touching_is_a_status, setup, teardown),
      cmocka_unit_test_setup_teardown(bad_parameters_rejected, setup, teardown),
      cmocka_unit_test_setup_teardown(full_film, setup, teardown),
      cmocka_unit_test_setup_teardown(any_quadrature_order, setup, teardown),
  };
  return cmocka_run_group_tests_name("sfd", tests, NULL, NULL);
}
