/* The Hock–Schittkowski problems of tests/fixtures/hs_problems.h and
 * hs_problems_more.h: first the tables themselves against the book (f(x*) =
 * f*, x* feasible, gradients and Jacobians against central differences),
 * then the SQP from the standard starting points to |f - f*| <= 1e-6 with
 * violation <= 1e-8, the benchmark's bar, and on every problem of both
 * tables the postcondition of success: SFDOPT_OK only at a KKT point (by
 * this file's own non-negative least-squares fit) with f at f*. */
#include "hs_problems_more.h"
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
static void check_table(const hs_problem *table, size_t count) {
  for (size_t k = 0; k < count; ++k) {
    const hs_problem *p = &table[k];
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

static void table_matches_book(void **state) {
  (void)state;
  check_table(hs_problems, HS_COUNT);
  check_table(hs_more, HS_MORE_COUNT);
}

/* Analytic derivatives against central differences at x0 and at x*. */
static void check_derivatives(const hs_problem *table, size_t count) {
  for (size_t k = 0; k < count; ++k) {
    const hs_problem *p = &table[k];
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

static void derivatives_match_differences(void **state) {
  (void)state;
  check_derivatives(hs_problems, HS_COUNT);
  check_derivatives(hs_more, HS_MORE_COUNT);
}

/* HS002 from its standard start reaches the other local minimum of the
 * bounded Rosenbrock function (so do scipy's and NLopt's SLSQP, see
 * docs/sfdopt-sqp.md); HS013's optimum violates the constraint
 * qualification and no SLSQP-type method reaches it to 1e-6. Both are
 * checked separately below. HS033 (hs_problems_more.h) ends at a KKT point
 * that is not the book's optimum, accepted by no_false_success. */
static int is_special(const hs_problem *p) {
  return !strcmp(p->name, "HS002") || !strcmp(p->name, "HS013") || !strcmp(p->name, "HS033");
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

/* Every problem of the table but the special ones to the benchmark's bar. */
static void check_reach(const hs_problem *table, size_t count) {
  for (size_t k = 0; k < count; ++k) {
    const hs_problem *p = &table[k];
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

static void reach_optimum(void **state) {
  (void)state;
  check_reach(hs_problems, HS_COUNT);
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

/* ---- the KKT conditions at a returned point, by this test alone --------
 *
 * The smallest max-norm residual |grad f - sum u_k a_k| over the active
 * columns a_k (equalities, inequalities with c_i <= act, bounds within
 * act (1 + |x_j|)) with u_k >= 0 for the inequalities and bounds: every
 * subset of those columns is fitted by the normal equations (a non-negative
 * least-squares solution is the plain least-squares fit on its support) and
 * the subsets whose multipliers have the right signs compete. act and the
 * tolerances are the documented ones (docs/sfdopt-sqp.md, "Termination"):
 * tau = sqrt(KKT_TOL) = 1e-5, CTOL = 1e-9. */
#define KKT_TAU 1e-5
#define KKT_CTOL 1e-9
#define KKT_COLS (16 + HS_NMAX)

typedef struct kkt_residual {
  double stationarity, complementarity, grad_norm;
} kkt_residual;

/* Solve G u = b (k x k, row-major) by Gaussian elimination with partial
 * pivoting; 0 when singular. */
static int gauss(int k, double *G, double *b) {
  for (int c = 0; c < k; ++c) {
    int piv = c;
    for (int r = c + 1; r < k; ++r)
      if (fabs(G[r * k + c]) > fabs(G[piv * k + c])) piv = r;
    if (!(fabs(G[piv * k + c]) > 0)) return 0;
    for (int j = 0; j < k; ++j) {
      const double t = G[c * k + j];
      G[c * k + j] = G[piv * k + j], G[piv * k + j] = t;
    }
    const double t = b[c];
    b[c] = b[piv], b[piv] = t;
    for (int r = c + 1; r < k; ++r) {
      const double l = G[r * k + c] / G[c * k + c];
      for (int j = c; j < k; ++j) G[r * k + j] -= l * G[c * k + j];
      b[r] -= l * b[c];
    }
  }
  for (int c = k - 1; c >= 0; --c) {
    for (int j = c + 1; j < k; ++j) b[c] -= G[c * k + j] * b[j];
    b[c] /= G[c * k + c];
  }
  return 1;
}

static kkt_residual kkt_at(const hs_problem *p, const double *x, double f) {
  const int n = p->n, m = p->n_eq + p->n_ineq;
  const double act = fmax(KKT_CTOL, KKT_TAU);
  double g[HS_NMAX], c[16], J[16 * HS_NMAX], col[KKT_COLS][HS_NMAX], slack[KKT_COLS];
  double fx;
  p->obj(NULL, x, &fx, g);
  if (p->con) p->con(NULL, x, c, J);
  int k = 0, n_free = 0;
  for (int i = 0; i < p->n_eq; ++i, ++k, ++n_free) {
    memcpy(col[k], J + i * n, (size_t)n * sizeof(double));
    slack[k] = c[i];
  }
  for (int i = p->n_eq; i < m; ++i)
    if (c[i] <= act) {
      memcpy(col[k], J + i * n, (size_t)n * sizeof(double));
      slack[k++] = c[i];
    }
  for (int j = 0; j < n; ++j)
    for (int side = 0; side < 2; ++side) {
      const double b = side ? (p->hi ? p->hi[j] : HS_INF) : (p->lo ? p->lo[j] : -HS_INF);
      const double d = side ? b - x[j] : x[j] - b;
      if (!(d <= act * (1 + fabs(x[j])))) continue;
      memset(col[k], 0, sizeof col[k]);
      col[k][j] = side ? -1 : 1;
      slack[k++] = d;
    }
  kkt_residual best = {HUGE_VAL, HUGE_VAL, 0};
  for (int j = 0; j < n; ++j) best.grad_norm = fmax(best.grad_norm, fabs(g[j]));
  const int n_signed = k - n_free;
  for (long mask = 0; mask < (1L << n_signed); ++mask) {
    int use[KKT_COLS], q = 0;
    for (int i = 0; i < k; ++i)
      if (i < n_free || (mask >> (i - n_free) & 1)) use[q++] = i;
    double G[KKT_COLS * KKT_COLS], u[KKT_COLS];
    for (int a = 0; a < q; ++a) {
      u[a] = 0;
      for (int j = 0; j < n; ++j) u[a] += col[use[a]][j] * g[j];
      for (int b = 0; b < q; ++b) {
        double t = 0;
        for (int j = 0; j < n; ++j) t += col[use[a]][j] * col[use[b]][j];
        G[a * q + b] = t;
      }
    }
    if (q && !gauss(q, G, u)) continue; /* dependent: a smaller subset fits as well */
    int signs_ok = 1;
    for (int a = 0; a < q; ++a)
      if (use[a] >= n_free && u[a] < 0) signs_ok = 0;
    if (!signs_ok) continue;
    double r[HS_NMAX], stat = 0, comp = 0;
    memcpy(r, g, sizeof r);
    for (int a = 0; a < q; ++a) {
      for (int j = 0; j < n; ++j) r[j] -= u[a] * col[use[a]][j];
      comp += fabs(u[a] * slack[use[a]]);
    }
    for (int j = 0; j < n; ++j) stat = fmax(stat, fabs(r[j]));
    if (stat < best.stationarity) best.stationarity = stat, best.complementarity = comp;
  }
  (void)f;
  return best;
}

/* Where the SQP ends at a KKT point other than the book's optimum, from the
 * book's start (docs/sfdopt-sqp.md): HS002's other local minimum (-1.2210, 1.5) on the
 * bound x2 = 1.5; HS033's (0, 0, 2), f = -4, on the sphere |x| = 2 with
 * x1 = x2 = 0 (the multiplier of x2 >= 0 is zero there: a first-order point
 * that is not a minimiser, the book's x* = (0, sqrt 2, sqrt 2) is lower). */
static const struct {
  const char *name;
  double f;
} other_kkt_points[] = {{"HS002", 4.941229317989185}, {"HS033", -4}};

/* The postcondition of success on every problem of both tables: SFDOPT_OK
 * only where the KKT conditions hold to the documented tolerances and f is
 * f* (or one of the KKT points above). */
static void check_no_false_success(const hs_problem *table, size_t count, int *n_ok) {
  for (size_t k = 0; k < count; ++k) {
    const hs_problem *p = &table[k];
    double x[HS_NMAX], f;
    int st;
    sfdopt_sqp *s = solve(p, x, &f, &st);
    if (st == SFDOPT_OK) {
      ++*n_ok;
      const kkt_residual r = kkt_at(p, x, f);
      const double v = violation(p, x);
      if (!(v <= KKT_CTOL && r.stationarity <= KKT_TAU * (1 + r.grad_norm) &&
            r.complementarity <= KKT_TAU * (1 + fabs(f))))
        fail_msg("%s: SFDOPT_OK (%s) at a point that is not a KKT point: stationarity %g, "
                 "complementarity %g, violation %g",
                 p->name, sfdopt_sqp_reason_to_string(sfdopt_sqp_termination(s)),
                 r.stationarity, r.complementarity, v);
      double target = p->fstar;
      for (size_t i = 0; i < sizeof other_kkt_points / sizeof other_kkt_points[0]; ++i)
        if (!strcmp(p->name, other_kkt_points[i].name)) target = other_kkt_points[i].f;
      if (!(fabs(f - target) <= 1e-6 * (1 + fabs(target))))
        fail_msg("%s: SFDOPT_OK at f = %.12g, f* = %.12g", p->name, f, target);
    }
    sfdopt_sqp_destroy(s);
  }
}

static void no_false_success(void **state) {
  (void)state;
  int n_ok = 0;
  check_no_false_success(hs_problems, HS_COUNT, &n_ok);
  check_no_false_success(hs_more, HS_MORE_COUNT, &n_ok);
  /* HS013 alone fails (its optimum is not a KKT point) */
  assert_int_equal(n_ok, (int)(HS_COUNT + HS_MORE_COUNT) - 1);
}

/* The wider set from the book's starts: all but HS033 (ends at the KKT
 * point above) reach f* to the benchmark's bar. */
static void more_reach_optimum(void **state) {
  (void)state;
  check_reach(hs_more, HS_MORE_COUNT);
}

/* HS061 from (0, 0, 0): the parallel constraint gradients of the start
 * (3, 0, 0) and (4, 0, 0) give QP multipliers of order 1e12 and a BFGS
 * matrix of order 1e13; its vanishing step once passed for convergence at
 * x = (4.2068, -1.6764, 2.4139), f = -135.518, where grad L is 8.2 with
 * least-squares multipliers. Now the optimum, with the book's x*. */
static void hs061_from_book_start(void **state) {
  (void)state;
  const hs_problem *p = NULL;
  for (size_t k = 0; k < HS_MORE_COUNT; ++k)
    if (!strcmp(hs_more[k].name, "HS061")) p = &hs_more[k];
  assert_non_null(p);
  double x[HS_NMAX], f;
  int st;
  sfdopt_sqp *s = solve(p, x, &f, &st);
  assert_int_equal(st, SFDOPT_OK);
  assert_int_equal(sfdopt_sqp_termination(s), SFDOPT_SQP_CONVERGED_KKT);
  assert_true(fabs(f - -143.6461422) <= 1e-6);
  for (int j = 0; j < 3; ++j) assert_close(x[j], p->xstar[j], 1e-8, 1e-8);
  /* the multipliers of grad f = sum lambda_i grad c_i at x*, by hand:
   * 8 x1 - 33 = 3 l1 + 4 l2, 4 x2 + 16 = -4 x2 l1, 4 x3 - 24 = -2 x3 l2 */
  double lambda[2];
  assert_int_equal(sfdopt_sqp_multipliers(s, lambda), SFDOPT_OK);
  assert_close(lambda[0], -(4 * x[1] + 16) / (4 * x[1]), 1e-6, 1e-6);
  assert_close(lambda[1], -(4 * x[2] - 24) / (2 * x[2]), 1e-6, 1e-6);
  sfdopt_sqp_destroy(s);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(table_matches_book),
      cmocka_unit_test(derivatives_match_differences),
      cmocka_unit_test(reach_optimum),
      cmocka_unit_test(special_cases),
      cmocka_unit_test(hs061_from_book_start),
      cmocka_unit_test(more_reach_optimum),
      cmocka_unit_test(no_false_success),
  };
  return cmocka_run_group_tests_name("sfdopt_sqp_hs", tests, NULL, NULL);
}
