/* libsfdopt's SQP through its public API: closed-form optima and
 * multipliers, finite differences, every termination reason, and bad input
 * as a status and a message. */
#include <float.h>
#include <signal.h>
#include <stdlib.h>

#include "hs_problems.h"
#include "rotorsfd/sfdopt/sqp.h"
#include "test_util.h"

static const hs_problem *hs(const char *name) {
  for (size_t k = 0; k < HS_COUNT; ++k)
    if (!strcmp(hs_problems[k].name, name)) return &hs_problems[k];
  fail_msg("no problem %s", name);
  return &hs_problems[0]; /* not reached */
}

/* A handle for problem p; analytic derivatives unless fd. */
static sfdopt_sqp *make(const hs_problem *p, int fd, void *ud) {
  sfdopt_sqp *s = NULL;
  assert_int_equal(sfdopt_sqp_create(&s, (size_t)p->n, (size_t)p->n_eq, (size_t)p->n_ineq),
                   SFDOPT_OK);
  assert_int_equal(sfdopt_sqp_set_bounds(s, p->lo, p->hi), SFDOPT_OK);
  assert_int_equal(sfdopt_sqp_set_objective(s, p->obj, !fd, ud), SFDOPT_OK);
  if (p->con) assert_int_equal(sfdopt_sqp_set_constraints(s, p->con, !fd, ud), SFDOPT_OK);
  return s;
}

/* ---- optima and multipliers ---------------------------------------------- */

/* Rosenbrock (1960) from (-1.2, 1): minimum 0 at (1, 1). */
static void rosenbrock_unconstrained(void **state) {
  (void)state;
  sfdopt_sqp *s = NULL;
  assert_int_equal(sfdopt_sqp_create(&s, 2, 0, 0), SFDOPT_OK);
  assert_int_equal(sfdopt_sqp_set_objective(s, hs_rosenbrock, 1, NULL), SFDOPT_OK);
  double x[2] = {-1.2, 1}, f;
  assert_int_equal(sfdopt_sqp_run(s, x, &f), SFDOPT_OK);
  assert_int_equal(sfdopt_sqp_termination(s), SFDOPT_SQP_CONVERGED_KKT);
  assert_true(f < 1e-12);
  assert_close(x[0], 1, 1e-6, 1);
  assert_close(x[1], 1, 1e-6, 1);
  assert_true(sfdopt_sqp_iteration_count(s) > 0);
  assert_true(sfdopt_sqp_evaluation_count(s) >= sfdopt_sqp_iteration_count(s));
  sfdopt_sqp_destroy(s);
}

static int lin_obj(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  *f = x[0] + x[1];
  if (g) g[0] = g[1] = 1;
  return 0;
}
static int circle_con(void *ud, const double *x, double *c, double *J) {
  (void)ud;
  c[0] = x[0] * x[0] + x[1] * x[1] - 2;
  if (J) {
    J[0] = 2 * x[0];
    J[1] = 2 * x[1];
  }
  return 0;
}
static int quad1_obj(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  *f = (x[0] - 2) * (x[0] - 2);
  if (g) g[0] = 2 * (x[0] - 2);
  return 0;
}
static int one_minus_x(void *ud, const double *x, double *c, double *J) {
  (void)ud;
  c[0] = 1 - x[0];
  if (J) J[0] = -1;
  return 0;
}

/* Closed forms: min x1 + x2 on x'x = 2 is (-1, -1) with grad f = lambda
 * grad c, lambda = -1/2; min (x - 2)^2 with 1 - x >= 0 is x = 1, lambda = 2;
 * the same with the bound x <= 1 has the bound multiplier mu_hi = 2. */
static void multipliers(void **state) {
  (void)state;
  sfdopt_sqp *s = NULL;
  double x[2] = {-0.5, -1.5}, f, lam[1];
  assert_int_equal(sfdopt_sqp_create(&s, 2, 1, 0), SFDOPT_OK);
  sfdopt_sqp_set_objective(s, lin_obj, 1, NULL);
  sfdopt_sqp_set_constraints(s, circle_con, 1, NULL);
  assert_int_equal(sfdopt_sqp_run(s, x, &f), SFDOPT_OK);
  assert_close(x[0], -1, 1e-8, 1);
  assert_close(x[1], -1, 1e-8, 1);
  assert_int_equal(sfdopt_sqp_multipliers(s, lam), SFDOPT_OK);
  assert_close(lam[0], -0.5, 1e-6, 1);
  sfdopt_sqp_destroy(s);

  double y[1] = {-3};
  assert_int_equal(sfdopt_sqp_create(&s, 1, 0, 1), SFDOPT_OK);
  sfdopt_sqp_set_objective(s, quad1_obj, 1, NULL);
  sfdopt_sqp_set_constraints(s, one_minus_x, 1, NULL);
  assert_int_equal(sfdopt_sqp_run(s, y, &f), SFDOPT_OK);
  assert_close(y[0], 1, 1e-12, 1);
  assert_int_equal(sfdopt_sqp_multipliers(s, lam), SFDOPT_OK);
  assert_close(lam[0], 2, 1e-10, 1);
  sfdopt_sqp_destroy(s);

  double mlo[1], mhi[1];
  const double hi[1] = {1};
  y[0] = -3;
  assert_int_equal(sfdopt_sqp_create(&s, 1, 0, 0), SFDOPT_OK);
  sfdopt_sqp_set_objective(s, quad1_obj, 1, NULL);
  sfdopt_sqp_set_bounds(s, NULL, hi);
  assert_int_equal(sfdopt_sqp_run(s, y, &f), SFDOPT_OK);
  assert_true(y[0] == 1);
  assert_int_equal(sfdopt_sqp_bound_multipliers(s, mlo, mhi), SFDOPT_OK);
  assert_true(mlo[0] == 0);
  assert_close(mhi[0], 2, 1e-10, 1);
  sfdopt_sqp_destroy(s);
}

/* Finite differences (forward and central) reach the same optimum as the
 * analytic derivatives, within the benchmark's bar; no point outside the
 * bounds is ever evaluated. */
typedef struct bounds_guard {
  const hs_problem *p;
  int outside;
} bounds_guard;
static int guarded_obj(void *ud, const double *x, double *f, double *g) {
  bounds_guard *b = ud;
  for (int j = 0; j < b->p->n; ++j)
    if ((b->p->lo && x[j] < b->p->lo[j]) || (b->p->hi && x[j] > b->p->hi[j])) b->outside = 1;
  return b->p->obj(NULL, x, f, g);
}
static int guarded_con(void *ud, const double *x, double *c, double *J) {
  bounds_guard *b = ud;
  return b->p->con(NULL, x, c, J);
}

static void finite_differences(void **state) {
  (void)state;
  const char *names[] = {"HS071", "HS100", "HS040", "HS065", "HS044"};
  for (int central = 0; central < 2; ++central)
    for (size_t k = 0; k < sizeof names / sizeof names[0]; ++k) {
      const hs_problem *p = hs(names[k]);
      bounds_guard b = {p, 0};
      hs_problem q = *p;
      q.obj = guarded_obj;
      q.con = guarded_con;
      sfdopt_sqp *s = make(&q, 1, &b);
      assert_int_equal(sfdopt_sqp_set(s, SFDOPT_SQP_FD_METHOD, central), SFDOPT_OK);
      /* forward differences limit the attainable KKT accuracy to ~sqrt(eps) */
      assert_int_equal(sfdopt_sqp_set(s, SFDOPT_SQP_KKT_TOL, central ? 1e-10 : 1e-8), SFDOPT_OK);
      double x[HS_NMAX], f;
      memcpy(x, p->x0, sizeof x);
      const int st = sfdopt_sqp_run(s, x, &f);
      if (st != SFDOPT_OK || fabs(f - p->fstar) > 1e-6 || sfdopt_sqp_violation(s) > 1e-8)
        fail_msg("%s (%s): status %d, f = %.12g (f* = %.12g), violation %g", p->name,
                 central ? "central" : "forward", st, f, p->fstar, sfdopt_sqp_violation(s));
      assert_false(b.outside);
      /* the gradient came from differences: n or 2n calls per gradient */
      assert_true(sfdopt_sqp_evaluation_count(s) >=
                  (size_t)p->n * sfdopt_sqp_gradient_evaluation_count(s));
      sfdopt_sqp_destroy(s);
    }
}

/* ---- termination reasons --------------------------------------------------- */

static int run_hs(sfdopt_sqp *s, const hs_problem *p, double *x, double *f) {
  memcpy(x, p->x0, HS_NMAX * sizeof *x);
  return sfdopt_sqp_run(s, x, f);
}

static void reason_limits(void **state) {
  (void)state;
  const hs_problem *p = hs("HS100");
  double x[HS_NMAX], f;
  sfdopt_sqp *s = make(p, 0, NULL);
  assert_int_equal(sfdopt_sqp_set(s, SFDOPT_SQP_MAX_ITER, 2), SFDOPT_OK);
  assert_int_equal(run_hs(s, p, x, &f), SFDOPT_ENOCONVERGE);
  assert_int_equal(sfdopt_sqp_termination(s), SFDOPT_SQP_MAX_ITERATIONS);
  assert_int_equal(sfdopt_sqp_iteration_count(s), 2);
  assert_contains(sfdopt_sqp_errmsg(s), "SFDOPT_SQP_MAX_ITER");
  /* the returned point is the last accepted iterate: f is its value */
  double fx;
  p->obj(NULL, x, &fx, NULL);
  assert_true(fx == f);

  assert_int_equal(sfdopt_sqp_set(s, SFDOPT_SQP_MAX_ITER, 100), SFDOPT_OK);
  assert_int_equal(sfdopt_sqp_set(s, SFDOPT_SQP_MAX_EVAL, 4), SFDOPT_OK);
  assert_int_equal(run_hs(s, p, x, &f), SFDOPT_ENOCONVERGE);
  assert_int_equal(sfdopt_sqp_termination(s), SFDOPT_SQP_MAX_EVALUATIONS);
  assert_int_equal(sfdopt_sqp_evaluation_count(s), 4);
  assert_contains(sfdopt_sqp_errmsg(s), "SFDOPT_SQP_MAX_EVAL");
  sfdopt_sqp_destroy(s);
}

static void reason_ftol_xtol(void **state) {
  (void)state;
  const hs_problem *p = hs("HS100");
  double x[HS_NMAX], f;
  sfdopt_sqp *s = make(p, 0, NULL);
  assert_int_equal(sfdopt_sqp_set(s, SFDOPT_SQP_FTOL, 1e-3), SFDOPT_OK);
  assert_int_equal(run_hs(s, p, x, &f), SFDOPT_OK);
  assert_int_equal(sfdopt_sqp_termination(s), SFDOPT_SQP_CONVERGED_FTOL);
  assert_true(sfdopt_sqp_violation(s) <= 1e-9);
  assert_int_equal(sfdopt_sqp_set(s, SFDOPT_SQP_FTOL, 0), SFDOPT_OK);
  assert_int_equal(sfdopt_sqp_set(s, SFDOPT_SQP_XTOL, 1e-2), SFDOPT_OK);
  assert_int_equal(run_hs(s, p, x, &f), SFDOPT_OK);
  assert_int_equal(sfdopt_sqp_termination(s), SFDOPT_SQP_CONVERGED_XTOL);
  assert_true(fabs(f - p->fstar) < 1); /* loose by design: XTOL = 1e-2 */
  sfdopt_sqp_destroy(s);
}

/* FTOL = 0.9 on Rosenbrock from (-2, 1) (HS001) is met far from (1, 1):
 * the KKT check at the point refuses it, and since the iteration still
 * moves, that is no stall: it goes on to the optimum and ends at a KKT
 * point, never a success where the gradient is not small. */
static void loose_ftol_goes_on(void **state) {
  (void)state;
  const hs_problem *p = hs("HS001");
  double x[HS_NMAX], f;
  sfdopt_sqp *s = make(p, 0, NULL);
  assert_int_equal(sfdopt_sqp_set(s, SFDOPT_SQP_FTOL, 0.9), SFDOPT_OK);
  assert_int_equal(run_hs(s, p, x, &f), SFDOPT_OK);
  assert_true(fabs(f - p->fstar) < 1e-6);
  double fx, g[2];
  p->obj(NULL, x, &fx, g);
  assert_true(fmax(fabs(g[0]), fabs(g[1])) <= 1e-5 * (1 + fmax(fabs(g[0]), fabs(g[1]))));
  assert_int_equal((int)SFDOPT_SQP_STALLED, 12);
  assert_contains(sfdopt_sqp_reason_to_string(SFDOPT_SQP_STALLED), "stalled");
  sfdopt_sqp_destroy(s);
}

/* f = OFF + (x0 - 1)^4 + (x1 + 2)^4 from (0, 0): the QP's test, scaled by
 * 1 + |f|, passes on every iteration once OFF is large beside |grad f|^2,
 * long before the KKT check at the point does. The iteration still moves,
 * so those are no stall: every offset ends converged at the KKT tolerance,
 * near (1, -2) (|grad f| = 4 |x - x*|^3 <= sqrt(KKT_TOL) puts x within
 * 0.014 of it per coordinate). */
static int offset_quartic(void *ud, const double *x, double *f, double *g) {
  const double off = *(const double *)ud, a = x[0] - 1, b = x[1] + 2;
  *f = off + a * a * a * a + b * b * b * b;
  if (g) g[0] = 4 * a * a * a, g[1] = 4 * b * b * b;
  return 0;
}

static void large_f_offset_converges(void **state) {
  (void)state;
  static const double OFF[] = {0, 1e4, 1e6, 1e8, 1e10};
  for (size_t i = 0; i < sizeof OFF / sizeof OFF[0]; ++i) {
    sfdopt_sqp *s;
    const double lo[2] = {-10, -10}, hi[2] = {10, 10};
    assert_int_equal(sfdopt_sqp_create(&s, 2, 0, 0), SFDOPT_OK);
    assert_int_equal(sfdopt_sqp_set_bounds(s, lo, hi), SFDOPT_OK);
    assert_int_equal(sfdopt_sqp_set_objective(s, offset_quartic, 1, (void *)&OFF[i]), SFDOPT_OK);
    double x[2] = {0, 0}, f;
    assert_int_equal(sfdopt_sqp_run(s, x, &f), SFDOPT_OK);
    assert_int_equal(sfdopt_sqp_termination(s), SFDOPT_SQP_CONVERGED_KKT);
    assert_true(fabs(x[0] - 1) < 0.02 && fabs(x[1] + 2) < 0.02);
    sfdopt_sqp_destroy(s);
  }
}

/* A gradient of the wrong sign makes every QP step an ascent direction of
 * the merit function: the line search must fail, not loop. */
static int wrong_gradient(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  *f = x[0] * x[0];
  if (g) g[0] = -2 * x[0];
  return 0;
}
static void reason_linesearch(void **state) {
  (void)state;
  sfdopt_sqp *s = NULL;
  assert_int_equal(sfdopt_sqp_create(&s, 1, 0, 0), SFDOPT_OK);
  sfdopt_sqp_set_objective(s, wrong_gradient, 1, NULL);
  double x[1] = {1}, f;
  assert_int_equal(sfdopt_sqp_run(s, x, &f), SFDOPT_ENOCONVERGE);
  assert_int_equal(sfdopt_sqp_termination(s), SFDOPT_SQP_LINESEARCH_FAILED);
  assert_contains(sfdopt_sqp_errmsg(s), "line search");
  assert_true(x[0] == 1 && f == 1);
  sfdopt_sqp_destroy(s);
}

/* x - 1 >= 0 and -x >= 0 cannot both hold: QP infeasible, reported as
 * SFDOPT_EINFEASIBLE. */
static int infeasible_con(void *ud, const double *x, double *c, double *J) {
  (void)ud;
  c[0] = x[0] - 1;
  c[1] = -x[0];
  if (J) {
    J[0] = 1;
    J[1] = -1;
  }
  return 0;
}
static void reason_infeasible(void **state) {
  (void)state;
  sfdopt_sqp *s = NULL;
  double x[1] = {0.3}, f;
  assert_int_equal(sfdopt_sqp_create(&s, 1, 0, 2), SFDOPT_OK);
  sfdopt_sqp_set_objective(s, quad1_obj, 1, NULL);
  sfdopt_sqp_set_constraints(s, infeasible_con, 1, NULL);
  assert_int_equal(sfdopt_sqp_run(s, x, &f), SFDOPT_EINFEASIBLE);
  assert_int_equal(sfdopt_sqp_termination(s), SFDOPT_SQP_QP_INFEASIBLE);
  assert_contains(sfdopt_sqp_errmsg(s), "inconsistent");
  sfdopt_sqp_destroy(s);
}

typedef struct counter {
  sfdopt_sqp *s;
  int calls, stop_at, fail_at;
  double bad_value;
  int bad_at, bad_grad;
} counter;
static int counting_obj(void *ud, const double *x, double *f, double *g) {
  counter *c = ud;
  ++c->calls;
  hs_rosenbrock(NULL, x, f, g);
  if (c->calls == c->stop_at) sfdopt_sqp_force_stop(c->s);
  if (c->calls == c->bad_at) {
    if (c->bad_grad && g) g[1] = c->bad_value;
    else *f = c->bad_value;
  }
  return c->calls == c->fail_at;
}

static void reason_callbacks(void **state) {
  (void)state;
  sfdopt_sqp *s = NULL;
  assert_int_equal(sfdopt_sqp_create(&s, 2, 0, 0), SFDOPT_OK);
  double x[2], f = 42;
  struct {
    counter c;
    int status;
    sfdopt_sqp_reason reason;
    const char *msg;
  } cases[] = {
      {{s, 0, 5, 0, 0, 0, 0}, SFDOPT_ECANCELLED, SFDOPT_SQP_CANCELLED, "force_stop"},
      {{s, 0, 0, 3, 0, 0, 0}, SFDOPT_ECALLBACK, SFDOPT_SQP_CALLBACK_ERROR, "objective"},
      {{s, 0, 0, 0, NAN, 3, 0}, SFDOPT_ENONFINITE, SFDOPT_SQP_NONFINITE, "nan"},
      {{s, 0, 0, 0, INFINITY, 3, 1}, SFDOPT_ENONFINITE, SFDOPT_SQP_NONFINITE, "gradient"},
  };
  for (size_t k = 0; k < sizeof cases / sizeof cases[0]; ++k) {
    sfdopt_sqp_set_objective(s, counting_obj, 1, &cases[k].c);
    x[0] = -1.2, x[1] = 1;
    assert_int_equal(sfdopt_sqp_run(s, x, &f), cases[k].status);
    assert_int_equal(sfdopt_sqp_termination(s), cases[k].reason);
    assert_contains(sfdopt_sqp_errmsg(s), cases[k].msg);
  }
  /* a failure at the starting point leaves x and f untouched */
  counter c0 = {s, 0, 0, 1, 0, 0, 0};
  sfdopt_sqp_set_objective(s, counting_obj, 1, &c0);
  x[0] = -1.2, x[1] = 1, f = 42;
  assert_int_equal(sfdopt_sqp_run(s, x, &f), SFDOPT_ECALLBACK);
  assert_true(x[0] == -1.2 && x[1] == 1 && f == 42);
  /* a new run clears an earlier force_stop */
  counter c1 = {s, 0, 0, 0, 0, 0, 0};
  sfdopt_sqp_set_objective(s, counting_obj, 1, &c1);
  sfdopt_sqp_force_stop(s);
  assert_int_equal(sfdopt_sqp_run(s, x, &f), SFDOPT_OK);
  sfdopt_sqp_destroy(s);
}

static int nan_con(void *ud, const double *x, double *c, double *J) {
  (void)x;
  (void)J;
  (void)ud;
  c[0] = NAN;
  return 0;
}
static void nonfinite_constraint(void **state) {
  (void)state;
  sfdopt_sqp *s = NULL;
  assert_int_equal(sfdopt_sqp_create(&s, 1, 0, 1), SFDOPT_OK);
  sfdopt_sqp_set_objective(s, quad1_obj, 0, NULL);
  sfdopt_sqp_set_constraints(s, nan_con, 0, NULL);
  double x[1] = {0}, f = 5;
  assert_int_equal(sfdopt_sqp_run(s, x, &f), SFDOPT_ENONFINITE);
  assert_contains(sfdopt_sqp_errmsg(s), "constraint 0");
  assert_true(x[0] == 0 && f == 5);
  sfdopt_sqp_destroy(s);
}

/* NULL clears a callback, as in NSGA-II and LHS; a run then fails with
 * SFDOPT_EINVAL and says which callback is missing. */
static void null_clears_callbacks(void **state) {
  (void)state;
  sfdopt_sqp *s = NULL;
  double x[1] = {-3}, f;
  assert_int_equal(sfdopt_sqp_create(&s, 1, 0, 1), SFDOPT_OK);
  assert_int_equal(sfdopt_sqp_set_objective(s, quad1_obj, 1, NULL), SFDOPT_OK);
  assert_int_equal(sfdopt_sqp_set_constraints(s, one_minus_x, 1, NULL), SFDOPT_OK);
  assert_int_equal(sfdopt_sqp_run(s, x, &f), SFDOPT_OK);
  assert_int_equal(sfdopt_sqp_set_constraints(s, NULL, 1, NULL), SFDOPT_OK);
  x[0] = -3;
  assert_int_equal(sfdopt_sqp_run(s, x, &f), SFDOPT_EINVAL);
  assert_contains(sfdopt_sqp_errmsg(s), "no constraint callback");
  assert_int_equal(sfdopt_sqp_set_objective(s, NULL, 1, NULL), SFDOPT_OK);
  assert_int_equal(sfdopt_sqp_run(s, x, &f), SFDOPT_EINVAL);
  assert_contains(sfdopt_sqp_errmsg(s), "no objective");
  assert_true(x[0] == -3);
  sfdopt_sqp_destroy(s);
}

/* ---- failed runs: what the handle and the message hold ------------------- */

static int fail_first(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  (void)x;
  (void)g;
  *f = 0;
  return 1;
}
static int nan_con_first(void *ud, const double *x, double *c, double *J) {
  (void)ud;
  (void)x;
  (void)J;
  c[0] = NAN;
  return 0;
}

/* A run whose starting point cannot be evaluated leaves x, f and every
 * result of the previous run (reason, counts, violation, multipliers). */
static void start_failure_keeps_previous_results(void **state) {
  (void)state;
  sfdopt_sqp *s = NULL;
  double x[1] = {-3}, f, lam[1];
  assert_int_equal(sfdopt_sqp_create(&s, 1, 0, 1), SFDOPT_OK);
  sfdopt_sqp_set_objective(s, quad1_obj, 1, NULL);
  sfdopt_sqp_set_constraints(s, one_minus_x, 1, NULL);
  assert_int_equal(sfdopt_sqp_run(s, x, &f), SFDOPT_OK);
  const size_t iters = sfdopt_sqp_iteration_count(s), nfev = sfdopt_sqp_evaluation_count(s),
               ngev = sfdopt_sqp_gradient_evaluation_count(s);
  const double viol = sfdopt_sqp_violation(s);

  for (int k = 0; k < 2; ++k) {
    if (k == 0) sfdopt_sqp_set_objective(s, fail_first, 1, NULL);
    else sfdopt_sqp_set_constraints(s, nan_con_first, 1, NULL);
    x[0] = 0.25, f = 42;
    assert_int_equal(sfdopt_sqp_run(s, x, &f), k == 0 ? SFDOPT_ECALLBACK : SFDOPT_ENONFINITE);
    assert_contains(sfdopt_sqp_errmsg(s), k == 0 ? "objective" : "constraint 0");
    assert_true(x[0] == 0.25 && f == 42);
    assert_int_equal(sfdopt_sqp_termination(s), SFDOPT_SQP_CONVERGED_KKT);
    assert_int_equal(sfdopt_sqp_iteration_count(s), iters);
    assert_int_equal(sfdopt_sqp_evaluation_count(s), nfev);
    assert_int_equal(sfdopt_sqp_gradient_evaluation_count(s), ngev);
    assert_true(sfdopt_sqp_violation(s) == viol);
    assert_int_equal(sfdopt_sqp_multipliers(s, lam), SFDOPT_OK);
    assert_close(lam[0], 2, 1e-10, 1);
    sfdopt_sqp_set_objective(s, quad1_obj, 1, NULL);
  }
  sfdopt_sqp_destroy(s);
}

static int linear_obj(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  *f = x[0];
  if (g) g[0] = 1;
  return 0;
}

/* The first QP of a run fails: min x over x >= -1.5e308 from x = 1e308,
 * whose bound row x - lo overflows to inf. That is an overflow from finite
 * inputs (SFDOPT_ENONFINITE, the message says where), the returned point
 * is the start, and no QP was solved in this run: its multipliers are zero,
 * not the previous run's lambda = 2 nor uninitialised memory. */
static void first_qp_fails(void **state) {
  (void)state;
  sfdopt_sqp *s = NULL;
  double x[1] = {-3}, f, lam[1] = {7}, mlo[1] = {7}, mhi[1] = {7};
  assert_int_equal(sfdopt_sqp_create(&s, 1, 0, 1), SFDOPT_OK);
  sfdopt_sqp_set_objective(s, quad1_obj, 1, NULL);
  sfdopt_sqp_set_constraints(s, one_minus_x, 1, NULL);
  assert_int_equal(sfdopt_sqp_run(s, x, &f), SFDOPT_OK);
  assert_int_equal(sfdopt_sqp_multipliers(s, lam), SFDOPT_OK);
  assert_close(lam[0], 2, 1e-10, 1);

  const double lo[1] = {-1.5e308};
  assert_int_equal(sfdopt_sqp_set_bounds(s, lo, NULL), SFDOPT_OK);
  sfdopt_sqp_set_objective(s, linear_obj, 1, NULL);
  x[0] = 1e308;
  assert_int_equal(sfdopt_sqp_run(s, x, &f), SFDOPT_ENONFINITE);
  assert_int_equal(sfdopt_sqp_termination(s), SFDOPT_SQP_NONFINITE);
  assert_contains(sfdopt_sqp_errmsg(s), "QP subproblem at iteration 0 overflowed");
  assert_true(x[0] == 1e308 && f == 1e308);
  assert_int_equal(sfdopt_sqp_iteration_count(s), 0);
  assert_int_equal(sfdopt_sqp_evaluation_count(s), 1);
  assert_true(sfdopt_sqp_violation(s) == 1e308 - 1);
  assert_int_equal(sfdopt_sqp_multipliers(s, lam), SFDOPT_OK);
  assert_int_equal(sfdopt_sqp_bound_multipliers(s, mlo, mhi), SFDOPT_OK);
  assert_true(lam[0] == 0 && mlo[0] == 0 && mhi[0] == 0);
  sfdopt_sqp_destroy(s);
}

/* The reviewer's case: f = 1e305 + x1^2 with x0^2 + 1 = 0 from (0, 0). The
 * linearisation 1 + 0 d = 0 is inconsistent, so the elastic QP is solved,
 * whose penalty 1e4 (1 + |f| + |g|) would overflow: capped, the QP is
 * solved and the run reports the local infeasibility it is, with finite
 * multipliers. */
static int huge_obj(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  *f = 1e305 + x[1] * x[1];
  if (g) {
    g[0] = 0;
    g[1] = 2 * x[1];
  }
  return 0;
}
static int no_root_con(void *ud, const double *x, double *c, double *J) {
  (void)ud;
  c[0] = x[0] * x[0] + 1;
  if (J) {
    J[0] = 2 * x[0];
    J[1] = 0;
  }
  return 0;
}
static void elastic_penalty_does_not_overflow(void **state) {
  (void)state;
  sfdopt_sqp *s = NULL;
  double x[2] = {0, 0}, f, lam[1];
  assert_int_equal(sfdopt_sqp_create(&s, 2, 1, 0), SFDOPT_OK);
  sfdopt_sqp_set_objective(s, huge_obj, 1, NULL);
  sfdopt_sqp_set_constraints(s, no_root_con, 1, NULL);
  const int st = sfdopt_sqp_run(s, x, &f);
  if (st != SFDOPT_EINFEASIBLE) fail_msg("status %d: %s", st, sfdopt_sqp_errmsg(s));
  assert_int_equal(sfdopt_sqp_termination(s), SFDOPT_SQP_QP_INFEASIBLE);
  assert_contains(sfdopt_sqp_errmsg(s), "inconsistent");
  assert_true(x[0] == 0 && x[1] == 0 && f == 1e305);
  assert_true(sfdopt_sqp_violation(s) == 1);
  assert_int_equal(sfdopt_sqp_multipliers(s, lam), SFDOPT_OK);
  assert_true(isfinite(lam[0]));
  sfdopt_sqp_destroy(s);
}

/* x0^2 + x1^2 + 1 = 0 has no root; from (1, 1) the linearisation is
 * consistent, so the steps drive x towards the origin, where it stops being
 * so: an infeasible problem is SFDOPT_EINFEASIBLE, not an overflow. */
static int sum_obj(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  *f = x[0] + x[1];
  if (g) g[0] = g[1] = 1;
  return 0;
}
static int circle_no_root_con(void *ud, const double *x, double *c, double *J) {
  (void)ud;
  c[0] = x[0] * x[0] + x[1] * x[1] + 1;
  if (J) {
    J[0] = 2 * x[0];
    J[1] = 2 * x[1];
  }
  return 0;
}
static void infeasible_equality_is_infeasible(void **state) {
  (void)state;
  sfdopt_sqp *s = NULL;
  for (int derivatives = 0; derivatives < 2; ++derivatives) {
    double x[2] = {1, 1}, f;
    assert_int_equal(sfdopt_sqp_create(&s, 2, 1, 0), SFDOPT_OK);
    sfdopt_sqp_set_objective(s, sum_obj, derivatives, NULL);
    sfdopt_sqp_set_constraints(s, circle_no_root_con, derivatives, NULL);
    const int st = sfdopt_sqp_run(s, x, &f);
    if (st != SFDOPT_EINFEASIBLE)
      fail_msg("derivatives %d: status %d: %s", derivatives, st, sfdopt_sqp_errmsg(s));
    assert_int_equal(sfdopt_sqp_termination(s), SFDOPT_SQP_QP_INFEASIBLE);
    assert_contains(sfdopt_sqp_errmsg(s), "infeasible");
    assert_true(isfinite(x[0]) && isfinite(x[1]) && isfinite(f));
    assert_true(sfdopt_sqp_violation(s) >= 1);
    sfdopt_sqp_destroy(s);
  }
}

/* The message is that of the last call that failed: a successful run does
 * not clear it (neither at its start nor at its end), a successful setter
 * neither; the next failure replaces it. */
static void errmsg_is_last_failure(void **state) {
  (void)state;
  sfdopt_sqp *s = NULL;
  double x[1] = {-3}, f;
  assert_int_equal(sfdopt_sqp_create(&s, 1, 0, 1), SFDOPT_OK);
  assert_string_equal(sfdopt_sqp_errmsg(s), "");
  sfdopt_sqp_set_objective(s, quad1_obj, 1, NULL);
  sfdopt_sqp_set_constraints(s, one_minus_x, 1, NULL);
  assert_int_equal(sfdopt_sqp_set(s, SFDOPT_SQP_CTOL, -1), SFDOPT_EINVAL);
  assert_contains(sfdopt_sqp_errmsg(s), "SFDOPT_SQP_CTOL");
  assert_int_equal(sfdopt_sqp_run(s, x, &f), SFDOPT_OK);
  assert_contains(sfdopt_sqp_errmsg(s), "SFDOPT_SQP_CTOL");
  assert_int_equal(sfdopt_sqp_set(s, SFDOPT_SQP_MAX_EVAL, 1), SFDOPT_OK);
  x[0] = -3;
  assert_int_equal(sfdopt_sqp_run(s, x, &f), SFDOPT_ENOCONVERGE);
  assert_contains(sfdopt_sqp_errmsg(s), "SFDOPT_SQP_MAX_EVAL");
  assert_int_equal(sfdopt_sqp_set(s, SFDOPT_SQP_MAX_EVAL, 0), SFDOPT_OK);
  assert_int_equal(sfdopt_sqp_run(s, x, &f), SFDOPT_OK);
  assert_contains(sfdopt_sqp_errmsg(s), "SFDOPT_SQP_MAX_EVAL");
  sfdopt_sqp_destroy(s);
}

/* A NaN in the Jacobian is named by its row and column. */
static int three_obj(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  *f = x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
  if (g)
    for (int j = 0; j < 3; ++j) g[j] = 2 * x[j];
  return 0;
}
static int nan_jacobian(void *ud, const double *x, double *c, double *J) {
  (void)ud;
  c[0] = x[0];
  c[1] = x[1];
  if (J) {
    for (int k = 0; k < 6; ++k) J[k] = 0;
    J[0] = 1;
    J[1 * 3 + 2] = NAN;
  }
  return 0;
}
static void nonfinite_jacobian(void **state) {
  (void)state;
  sfdopt_sqp *s = NULL;
  assert_int_equal(sfdopt_sqp_create(&s, 3, 0, 2), SFDOPT_OK);
  sfdopt_sqp_set_objective(s, three_obj, 1, NULL);
  sfdopt_sqp_set_constraints(s, nan_jacobian, 1, NULL);
  double x[3] = {1, 1, 1}, f;
  assert_int_equal(sfdopt_sqp_run(s, x, &f), SFDOPT_ENONFINITE);
  assert_contains(sfdopt_sqp_errmsg(s), "Jacobian entry (1, 2) is nan");
  sfdopt_sqp_destroy(s);
}

/* force_stop from a signal handler (the Ctrl-C case): the objective raises
 * SIGUSR1 on its third call; the run stops at its next check with the
 * results so far. */
static sfdopt_sqp *volatile signalled;
static void on_sigusr1(int sig) {
  (void)sig;
  sfdopt_sqp_force_stop(signalled);
}
static int raising_obj(void *ud, const double *x, double *f, double *g) {
  int *calls = ud;
  hs_rosenbrock(NULL, x, f, g);
  if (++*calls == 3) raise(SIGUSR1);
  return 0;
}
static void force_stop_from_signal_handler(void **state) {
  (void)state;
  sfdopt_sqp *s = NULL;
  int calls = 0;
  assert_int_equal(sfdopt_sqp_create(&s, 2, 0, 0), SFDOPT_OK);
  sfdopt_sqp_set_objective(s, raising_obj, 1, &calls);
  signalled = s;
  void (*old)(int) = signal(SIGUSR1, on_sigusr1);
  assert_true(old != SIG_ERR);
  double x[2] = {-1.2, 1}, f;
  const int st = sfdopt_sqp_run(s, x, &f);
  signal(SIGUSR1, old);
  assert_int_equal(st, SFDOPT_ECANCELLED);
  assert_int_equal(calls, 3);
  assert_int_equal(sfdopt_sqp_termination(s), SFDOPT_SQP_CANCELLED);
  assert_int_equal(sfdopt_sqp_evaluation_count(s), 3);
  assert_contains(sfdopt_sqp_errmsg(s), "force_stop");
  double fx;
  hs_rosenbrock(NULL, x, &fx, NULL);
  assert_true(fx == f);
  sfdopt_sqp_destroy(s);
}

/* ---- bad input, options, copies --------------------------------------------- */

static void bad_input(void **state) {
  (void)state;
  sfdopt_sqp *s = (sfdopt_sqp *)&s;
  assert_int_equal(sfdopt_sqp_create(&s, 0, 0, 0), SFDOPT_EINVAL);
  assert_null(s);
  assert_int_equal(sfdopt_sqp_create(NULL, 2, 0, 0), SFDOPT_EINVAL);
  sfdopt_sqp_destroy(NULL);
  assert_int_equal(sfdopt_sqp_create(&s, 2, 1, 1), SFDOPT_OK);

  const double lo[2] = {0, 3}, hi[2] = {1, 2}, nan_lo[2] = {NAN, 0};
  assert_int_equal(sfdopt_sqp_set_bounds(s, lo, hi), SFDOPT_EINVAL);
  assert_contains(sfdopt_sqp_errmsg(s), "variable 1");
  assert_int_equal(sfdopt_sqp_set_bounds(s, nan_lo, NULL), SFDOPT_EINVAL);
  assert_contains(sfdopt_sqp_errmsg(s), "variable 0");

  double v;
  assert_int_equal(sfdopt_sqp_set(s, SFDOPT_SQP_CTOL, -1), SFDOPT_EINVAL);
  assert_contains(sfdopt_sqp_errmsg(s), "SFDOPT_SQP_CTOL");
  assert_int_equal(sfdopt_sqp_get(s, SFDOPT_SQP_CTOL, &v), SFDOPT_OK);
  assert_true(v == 1e-9); /* unchanged */
  assert_int_equal(sfdopt_sqp_set(s, SFDOPT_SQP_MAX_ITER, 2.5), SFDOPT_EINVAL);
  assert_contains(sfdopt_sqp_errmsg(s), "SFDOPT_SQP_MAX_ITER");
  assert_int_equal(sfdopt_sqp_set(s, SFDOPT_SQP_BFGS_DAMPING, NAN), SFDOPT_EINVAL);
  assert_contains(sfdopt_sqp_errmsg(s), "SFDOPT_SQP_BFGS_DAMPING");
  assert_int_equal(sfdopt_sqp_set(s, (sfdopt_sqp_param)99, 1), SFDOPT_EINVAL);
  assert_contains(sfdopt_sqp_errmsg(s), "99");
  assert_int_equal(sfdopt_sqp_get(s, (sfdopt_sqp_param)0, &v), SFDOPT_EINVAL);
  double blo, bhi;
  assert_int_equal(sfdopt_sqp_param_bounds(SFDOPT_SQP_BFGS_DAMPING, &blo, &bhi), SFDOPT_OK);
  assert_true(blo == 0 && bhi == 0.99);
  assert_int_equal(sfdopt_sqp_param_bounds((sfdopt_sqp_param)12, &blo, &bhi), SFDOPT_EINVAL);

  double x[2] = {0, 0}, f;
  assert_int_equal(sfdopt_sqp_run(s, x, &f), SFDOPT_EINVAL);
  assert_contains(sfdopt_sqp_errmsg(s), "objective");
  sfdopt_sqp_set_objective(s, hs_rosenbrock, 1, NULL);
  assert_int_equal(sfdopt_sqp_run(s, x, &f), SFDOPT_EINVAL);
  assert_contains(sfdopt_sqp_errmsg(s), "constraint");
  sfdopt_sqp_set_constraints(s, hs014_c, 1, NULL);
  assert_int_equal(sfdopt_sqp_run(s, NULL, &f), SFDOPT_EINVAL);
  x[1] = NAN;
  assert_int_equal(sfdopt_sqp_run(s, x, &f), SFDOPT_EINVAL);
  assert_contains(sfdopt_sqp_errmsg(s), "x[1]");
  assert_int_equal(sfdopt_sqp_multipliers(s, NULL), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_sqp_run(NULL, x, &f), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_sqp_termination(NULL), SFDOPT_SQP_NOT_RUN);
  assert_string_equal(sfdopt_sqp_reason_to_string((sfdopt_sqp_reason)77), "unknown reason");
  sfdopt_sqp_destroy(s);
}

/* A clone solves independently and identically (same arithmetic). */
static void clone_is_independent(void **state) {
  (void)state;
  const hs_problem *p = hs("HS071");
  sfdopt_sqp *a = make(p, 0, NULL), *b = NULL;
  assert_int_equal(sfdopt_sqp_clone(a, &b), SFDOPT_OK);
  assert_int_equal(sfdopt_sqp_set(a, SFDOPT_SQP_MAX_ITER, 1), SFDOPT_OK);
  double xa[HS_NMAX], xb[HS_NMAX], fa, fb;
  assert_int_equal(run_hs(a, p, xa, &fa), SFDOPT_ENOCONVERGE);
  assert_int_equal(run_hs(b, p, xb, &fb), SFDOPT_OK);
  assert_true(fabs(fb - p->fstar) <= 1e-6);
  assert_int_equal(sfdopt_sqp_set(a, SFDOPT_SQP_MAX_ITER, 100), SFDOPT_OK);
  assert_int_equal(run_hs(a, p, xa, &fa), SFDOPT_OK);
  assert_memory_equal(xa, xb, (size_t)p->n * sizeof *xa);
  assert_true(fa == fb);
  sfdopt_sqp_destroy(a);
  sfdopt_sqp_destroy(b);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(rosenbrock_unconstrained),
      cmocka_unit_test(multipliers),
      cmocka_unit_test(finite_differences),
      cmocka_unit_test(reason_limits),
      cmocka_unit_test(reason_ftol_xtol),
      cmocka_unit_test(loose_ftol_goes_on), cmocka_unit_test(large_f_offset_converges),
      cmocka_unit_test(reason_linesearch),
      cmocka_unit_test(reason_infeasible),
      cmocka_unit_test(reason_callbacks),
      cmocka_unit_test(nonfinite_constraint),
      cmocka_unit_test(null_clears_callbacks),
      cmocka_unit_test(start_failure_keeps_previous_results),
      cmocka_unit_test(first_qp_fails),
      cmocka_unit_test(elastic_penalty_does_not_overflow),
      cmocka_unit_test(infeasible_equality_is_infeasible),
      cmocka_unit_test(errmsg_is_last_failure),
      cmocka_unit_test(nonfinite_jacobian),
      cmocka_unit_test(force_stop_from_signal_handler),
      cmocka_unit_test(bad_input),
      cmocka_unit_test(clone_is_independent),
  };
  return cmocka_run_group_tests_name("sfdopt_sqp", tests, NULL, NULL);
}
