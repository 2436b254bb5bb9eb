/* The Hock–Schittkowski problems of tests/fixtures/hs_problems.h: first the table
 * itself against the book (f(x*) = f*, x* feasible, gradients and Jacobians
 * against central differences), then the SQP from the standard starting
 * points to |f - f*| <= 1e-6 with violation <= 1e-8, the benchmark's bar. */
#include "hs_problems.h"
#include "rotorsfd/sfdopt/sqp.h"
#include "test_util.h"

static double violation(const hs_problem *p, const double *x) {
  double c[16], v = 0;
  if (p->con) p->con(NULL, x, c, NULL);
  for (int i = 0; i < p->n_eq + p->n_ineq; ++i) v = fmax(v, i < p->n_eq ? fabs(c[i]) : -c[i]);
  for (int j = 0; j < p->n; ++j) {
    if (p->lo) v = fmax(v, p->lo[j] - x[j]);
    if (p->hi) v = fmax(v, x[j] - p->hi[j]);
  }
  return v;
}

/* The book's x* (given to about 7 digits) reproduces f* and is feasible to
 * the digits given: a check of the transcription. A relative rounding of
 * 1e-6 in x moves c_i by up to 1e-6 sum_j |dc_i/dx_j| |x_j|: that is the
 * tolerance of constraint i. */
static void table_matches_book(void **state) {
  (void)state;
  for (size_t k = 0; k < HS_COUNT; ++k) {
    const hs_problem *p = &hs_problems[k];
    const double *x = p->xstar;
    double f, g[HS_NMAX], c[16], J[16 * HS_NMAX];
    p->obj(NULL, x, &f, g);
    double tol_f = 0;
    for (int j = 0; j < p->n; ++j) tol_f += 1e-6 * fabs(g[j] * x[j]);
    if (!(fabs(f - p->fstar) <= 1e-8 * (1 + fabs(p->fstar)) + tol_f))
      fail_msg("%s: f(x*) = %.10g, f* = %.10g", p->name, f, p->fstar);
    if (!p->con) continue;
    p->con(NULL, x, c, J);
    for (int i = 0; i < p->n_eq + p->n_ineq; ++i) {
      double tol = 1e-8;
      for (int j = 0; j < p->n; ++j) tol += 1e-6 * fabs(J[i * p->n + j] * x[j]);
      const double v = i < p->n_eq ? fabs(c[i]) : -c[i];
      if (!(v <= tol)) fail_msg("%s: x* violates constraint %d by %g > %g", p->name, i, v, tol);
    }
  }
}

/* Analytic derivatives against central differences at x0 and at x*. */
static void derivatives_match_differences(void **state) {
  (void)state;
  for (size_t k = 0; k < HS_COUNT; ++k) {
    const hs_problem *p = &hs_problems[k];
    const int m = p->n_eq + p->n_ineq;
    for (int at = 0; at < 2; ++at) {
      double x[HS_NMAX], g[HS_NMAX], J[16 * HS_NMAX], c[16], f;
      memcpy(x, at ? p->xstar : p->x0, sizeof x);
      p->obj(NULL, x, &f, g);
      if (p->con) p->con(NULL, x, c, J);
      for (int j = 0; j < p->n; ++j) {
        const double h = 1e-6 * fmax(1, fabs(x[j])), xj = x[j];
        double fp, fm, cp[16], cm[16];
        x[j] = xj + h;
        p->obj(NULL, x, &fp, NULL);
        if (p->con) p->con(NULL, x, cp, NULL);
        x[j] = xj - h;
        p->obj(NULL, x, &fm, NULL);
        if (p->con) p->con(NULL, x, cm, NULL);
        x[j] = xj;
        const double fd = (fp - fm) / (2 * h);
        if (!(fabs(fd - g[j]) <= 1e-6 * (1 + fabs(g[j]) + fabs(f))))
          fail_msg("%s: df/dx%d = %.10g, differences %.10g", p->name, j, g[j], fd);
        for (int i = 0; i < m; ++i) {
          const double cd = (cp[i] - cm[i]) / (2 * h), a = J[i * p->n + j];
          if (!(fabs(cd - a) <= 1e-6 * (1 + fabs(a) + fabs(c[i]))))
            fail_msg("%s: dc%d/dx%d = %.10g, differences %.10g", p->name, i, j, a, cd);
        }
      }
    }
  }
}

/* HS002 from its standard start reaches the other local minimum of the
 * bounded Rosenbrock function (so do scipy's and NLopt's SLSQP, see
 * docs/sfdopt-sqp.md); HS013's optimum violates the constraint
 * qualification and no SLSQP-type method reaches it to 1e-6. Both are
 * checked separately below. */
static int is_special(const hs_problem *p) {
  return !strcmp(p->name, "HS002") || !strcmp(p->name, "HS013");
}

static sfdopt_sqp *solve(const hs_problem *p, double *x, double *f, int *status) {
  sfdopt_sqp *s = NULL;
  assert_int_equal(sfdopt_sqp_create(&s, (size_t)p->n, (size_t)p->n_eq, (size_t)p->n_ineq),
                   SFDOPT_OK);
  assert_int_equal(sfdopt_sqp_set_bounds(s, p->lo, p->hi), SFDOPT_OK);
  assert_int_equal(sfdopt_sqp_set_objective(s, p->obj, 1, NULL), SFDOPT_OK);
  if (p->con) assert_int_equal(sfdopt_sqp_set_constraints(s, p->con, 1, NULL), SFDOPT_OK);
  memcpy(x, p->x0, HS_NMAX * sizeof *x);
  *status = sfdopt_sqp_run(s, x, f);
  return s;
}

static void reach_optimum(void **state) {
  (void)state;
  for (size_t k = 0; k < HS_COUNT; ++k) {
    const hs_problem *p = &hs_problems[k];
    if (is_special(p)) continue;
    double x[HS_NMAX], f;
    int st;
    sfdopt_sqp *s = solve(p, x, &f, &st);
    /* the reported violation is the true one at the returned x */
    assert_close(sfdopt_sqp_violation(s), violation(p, x), 1e-12, 1e-300);
    if (st != SFDOPT_OK || !(fabs(f - p->fstar) <= 1e-6) || !(violation(p, x) <= 1e-8))
      fail_msg("%s: status %d (%s), f = %.12g, f* = %.12g, violation %g", p->name, st,
               sfdopt_sqp_reason_to_string(sfdopt_sqp_termination(s)), f, p->fstar,
               violation(p, x));
    sfdopt_sqp_destroy(s);
  }
}

/* HS002: the local minimum on the bound x2 = 1.5 at negative x1, where
 * d/dx1 [100 (1.5 - x1^2)^2 + (1 - x1)^2] = 0. HS013: the iterates stay
 * feasible and approach (1, 0) from the left without reaching it. */
static void special_cases(void **state) {
  (void)state;
  for (size_t k = 0; k < HS_COUNT; ++k) {
    const hs_problem *p = &hs_problems[k];
    if (!is_special(p)) continue;
    double x[HS_NMAX], f;
    int st;
    sfdopt_sqp *s = solve(p, x, &f, &st);
    if (!strcmp(p->name, "HS002")) {
      assert_int_equal(st, SFDOPT_OK);
      assert_true(x[1] == 1.5);
      const double d = -400 * x[0] * (1.5 - x[0] * x[0]) - 2 * (1 - x[0]);
      assert_true(x[0] < 0 && fabs(d) < 1e-6);
    } else {
      assert_true(violation(p, x) <= 1e-8);
      assert_true(f >= p->fstar - 1e-8 && f - p->fstar < 1e-2);
    }
    sfdopt_sqp_destroy(s);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(table_matches_book),
      cmocka_unit_test(derivatives_match_differences),
      cmocka_unit_test(reach_optimum),
      cmocka_unit_test(special_cases),
  };
  return cmocka_run_group_tests_name("sfdopt_sqp_hs", tests, NULL, NULL);
}
