/* The SQP's KKT check (src/sfdopt/sqp/sqp_kkt.c) alone, on points whose
 * least-squares multipliers and residuals are known by hand: an equality
 * at its optimum and away from it, inequalities and bounds with the right
 * and the wrong sign of multiplier, a dependent duplicate row, an inactive
 * inequality and the complementarity sum. */
#include <math.h>

#include "sqp/sqp_internal.h"
#include "rotorsfd/sfdopt/status.h"
#include "test_util.h"

#define NMAX 3
#define MMAX 3

typedef struct kkt_case {
  sfdopt_sqp *s;
  double x[NMAX], g[NMAX], c[MMAX], J[MMAX * NMAX];
  double lambda[MMAX], mu_lo[NMAX], mu_hi[NMAX];
  double work[SFDOPT_SQP_KKT_WORK(NMAX, MMAX)];
  size_t iwork[NMAX];
  sfdopt_sqp_kkt out;
} kkt_case;

static void run(kkt_case *k, double act) {
  sfdopt_sqp_point p = {k->x, 0, k->g, k->c, k->J, 1, 1};
  sfdopt_sqp_kkt_check(k->s, &p, act, &k->out, k->lambda, k->mu_lo, k->mu_hi, k->work,
                       k->iwork);
}

static kkt_case *make(size_t n, size_t n_eq, size_t n_ineq) {
  static kkt_case k;
  memset(&k, 0, sizeof k);
  assert_int_equal(sfdopt_sqp_create(&k.s, n, n_eq, n_ineq), SFDOPT_OK);
  return &k;
}

/* min x1 + x2 on x1^2 + x2^2 = 2: at (-1, -1) grad f = lambda grad c with
 * lambda = 1 / (-2) exactly; at (sqrt 2, 0) the fit of (1, 1) by
 * (2 sqrt 2, 0) leaves (0, 1). */
static void equality(void **state) {
  (void)state;
  kkt_case *k = make(2, 1, 0);
  k->x[0] = k->x[1] = -1;
  k->g[0] = k->g[1] = 1;
  k->J[0] = k->J[1] = -2;
  run(k, 1e-5);
  assert_close(k->lambda[0], -0.5, 1e-15, 0);
  assert_true(k->out.stationarity <= 1e-15);
  assert_true(k->out.complementarity == 0 && k->out.violation == 0);
  assert_close(k->out.grad_norm, 1, 0, 0);

  k->x[0] = sqrt(2), k->x[1] = 0;
  k->J[0] = 2 * sqrt(2), k->J[1] = 0;
  run(k, 1e-5);
  assert_close(k->lambda[0], 1 / (2 * sqrt(2)), 1e-14, 0);
  assert_close(k->out.stationarity, 1, 1e-15, 0);
  sfdopt_sqp_destroy(k->s);
}

/* c = x - 1 >= 0 active at x = 1: grad f = 1 is lambda = 1 >= 0, a KKT
 * point; grad f = -1 would need lambda = -1, so the constraint is dropped
 * and the whole gradient is left. */
static void inequality_sign(void **state) {
  (void)state;
  kkt_case *k = make(1, 0, 1);
  k->x[0] = 1, k->c[0] = 0, k->J[0] = 1;
  k->g[0] = 1;
  run(k, 1e-5);
  assert_close(k->lambda[0], 1, 1e-15, 0);
  assert_true(k->out.stationarity <= 1e-15);
  k->g[0] = -1;
  run(k, 1e-5);
  assert_true(k->lambda[0] == 0);
  assert_close(k->out.stationarity, 1, 1e-15, 0);
  sfdopt_sqp_destroy(k->s);
}

/* x <= 2 at x = 2 (and x >= -1 far away): f = -x gives mu_hi = 1; f = x
 * would need mu_hi = -1: dropped, stationarity 1. x >= -1 at x = -1 with
 * f = x: mu_lo = 1. */
static void bounds(void **state) {
  (void)state;
  kkt_case *k = make(1, 0, 0);
  const double lo = -1, hi = 2;
  assert_int_equal(sfdopt_sqp_set_bounds(k->s, &lo, &hi), SFDOPT_OK);
  k->x[0] = 2, k->g[0] = -1;
  run(k, 1e-5);
  assert_close(k->mu_hi[0], 1, 1e-15, 0);
  assert_true(k->mu_lo[0] == 0 && k->out.stationarity <= 1e-15);
  k->g[0] = 1;
  run(k, 1e-5);
  assert_true(k->mu_hi[0] == 0 && k->mu_lo[0] == 0);
  assert_close(k->out.stationarity, 1, 1e-15, 0);
  k->x[0] = -1;
  run(k, 1e-5);
  assert_close(k->mu_lo[0], 1, 1e-15, 0);
  assert_true(k->mu_hi[0] == 0 && k->out.stationarity <= 1e-15);
  sfdopt_sqp_destroy(k->s);
}

/* x1 + x2 = 0 twice, grad f = (1, 1): the first row takes lambda = 1, the
 * dependent copy 0, and nothing is left. */
static void dependent_rows(void **state) {
  (void)state;
  kkt_case *k = make(2, 2, 0);
  k->g[0] = k->g[1] = 1;
  k->J[0] = k->J[1] = k->J[2] = k->J[3] = 1;
  run(k, 1e-5);
  assert_close(k->lambda[0], 1, 1e-15, 0);
  assert_true(k->lambda[1] == 0 && k->out.stationarity <= 1e-15);
  sfdopt_sqp_destroy(k->s);
}

/* An inequality with c = 5 > act is not active: grad f = (1, 0) stays the
 * residual. With c = 1e-6 <= act it is, with lambda = 2 for grad c =
 * (0.5, 0): complementarity 2e-6. */
static void activity_and_complementarity(void **state) {
  (void)state;
  kkt_case *k = make(2, 0, 1);
  k->g[0] = 1;
  k->J[0] = 0.5;
  k->c[0] = 5;
  run(k, 1e-5);
  assert_true(k->lambda[0] == 0);
  assert_close(k->out.stationarity, 1, 0, 0);
  k->c[0] = 1e-6;
  run(k, 1e-5);
  assert_close(k->lambda[0], 2, 1e-15, 0);
  assert_true(k->out.stationarity <= 1e-15);
  assert_close(k->out.complementarity, 2e-6, 1e-12, 0);
  sfdopt_sqp_destroy(k->s);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(equality),
      cmocka_unit_test(inequality_sign),
      cmocka_unit_test(bounds),
      cmocka_unit_test(dependent_rows),
      cmocka_unit_test(activity_and_complementarity),
  };
  return cmocka_run_group_tests_name("sfdopt_internal_sqp_kkt", tests, NULL, NULL);
}
