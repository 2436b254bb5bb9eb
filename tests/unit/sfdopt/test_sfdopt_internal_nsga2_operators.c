/* NSGA-II's variation operators against the closed-form distributions of
 * SBX's spread factor (Deb & Agrawal 1995, eq. 4) and of the polynomial
 * mutation's perturbation (Deb & Deb 2014, eq. 8), and their bounds. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "common/internal.h"
#include "nsga2/nsga2_operators.h"

enum { N = 200000 };

/* Far from the bounds the spread factor beta = |c2 - c1| / |p2 - p1| has
 * the density 0.5 (eta+1) beta^eta on [0, 1] and 0.5 (eta+1) beta^-(eta+2)
 * above: P(beta <= 1) = 1/2, E beta = (eta+1)/2 (1/(eta+2) + 1/eta),
 * E beta^2 = (eta+1)/2 (1/(eta+3) + 1/(eta-1)). Each variable is crossed
 * with probability 1/2 (uncrossed ones keep beta = 1 exactly). */
static void sbx_spread_far_from_bounds(void **state) {
  (void)state;
  sfdopt_rng r;
  sfdopt_rng_seed(&r, 1);
  const double lo[] = {-1e6}, hi[] = {1e6}, p1[] = {0.2}, p2[] = {1.2};
  for (double eta = 2; eta <= 20; eta += 18) {
    double s = 0, s2 = 0;
    long crossed = 0, below = 0;
    for (int i = 0; i < N; ++i) {
      double c1, c2;
      sfdopt_nsga2_sbx(&r, 1, lo, hi, 1.0, eta, p1, p2, &c1, &c2);
      if (c1 == p1[0] && c2 == p2[0]) continue;
      double beta = fabs(c2 - c1);
      /* the children are symmetric about the parents' mean */
      assert_true(fabs(0.5 * (c1 + c2) - 0.7) < 1e-9);
      ++crossed;
      below += beta <= 1;
      s += beta;
      s2 += beta * beta;
    }
    double mean = s / crossed, m2 = s2 / crossed;
    double want = 0.5 * (eta + 1) * (1 / (eta + 2) + 1 / eta);
    double want2 = 0.5 * (eta + 1) * (1 / (eta + 3) + 1 / (eta - 1));
    double sd = sqrt(want2 - want * want);
    assert_true(fabs((double)crossed / N - 0.5) < 5 * sqrt(0.25 / N));
    assert_true(fabs((double)below / crossed - 0.5) < 5 * sqrt(0.25 / crossed));
    assert_true(fabs(mean - want) < 5 * sd / sqrt((double)crossed));
    /* E beta^4 = (eta+1)/2 (1/(eta+5) + 1/(eta-3)) is finite for eta > 3 */
    if (eta > 3) {
      double want4 = 0.5 * (eta + 1) * (1 / (eta + 5) + 1 / (eta - 3));
      assert_true(fabs(m2 - want2) < 5 * sqrt((want4 - want2 * want2) / (double)crossed));
    }
  }
}

/* Parents on both bounds of [0, 1]: alpha = 2 - 1^-(eta+1) = 1, so
 * betaq = u^(1/(eta+1)) and the children 0.5 (1 -/+ betaq) stay inside;
 * E betaq = (eta+1)/(eta+2). */
static void sbx_bounded_at_the_bounds(void **state) {
  (void)state;
  sfdopt_rng r;
  sfdopt_rng_seed(&r, 2);
  const double lo[] = {0}, hi[] = {1}, p1[] = {0}, p2[] = {1}, eta = 20;
  double s = 0;
  long crossed = 0;
  for (int i = 0; i < N; ++i) {
    double c1, c2;
    sfdopt_nsga2_sbx(&r, 1, lo, hi, 0.9, eta, p1, p2, &c1, &c2);
    assert_true(c1 >= 0 && c1 <= 1 && c2 >= 0 && c2 <= 1);
    if (c1 == 0 && c2 == 1) continue;
    ++crossed;
    s += fabs(c2 - c1);
  }
  /* crossed: probability pc * 1/2 */
  assert_true(fabs((double)crossed / N - 0.45) < 5 * sqrt(0.45 * 0.55 / N));
  /* var betaq = (eta+1)/(eta+3) - mean^2 */
  double want = (eta + 1) / (eta + 2), var = (eta + 1) / (eta + 3) - want * want;
  assert_true(fabs(s / crossed - want) < 5 * sqrt(var / crossed));
  /* random parents anywhere in a box: children never leave it */
  const double l3[] = {-1, 0, 5}, h3[] = {1, 0, 6};
  for (int i = 0; i < 20000; ++i) {
    double a[3], b[3], c[3], d[3];
    for (int k = 0; k < 3; ++k) {
      a[k] = l3[k] + (h3[k] - l3[k]) * sfdopt_rng_uniform(&r);
      b[k] = l3[k] + (h3[k] - l3[k]) * sfdopt_rng_uniform(&r);
    }
    sfdopt_nsga2_sbx(&r, 3, l3, h3, 1.0, 2.0, a, b, c, d);
    for (int k = 0; k < 3; ++k) assert_true(c[k] >= l3[k] && c[k] <= h3[k] && d[k] >= l3[k] &&
                                            d[k] <= h3[k]);
  }
}

/* In the middle of [0, 1] the bounded form differs from the unbounded
 * density 0.5 (eta+1) (1-|d|)^eta only by 0.5^(eta+1) ~ 5e-7 (eta = 20):
 * E d = 0, E d^2 = 2 / ((eta+2)(eta+3)) (eq. 8 integrated). At the lower bound no move goes
 * down and half the draws leave x where it is. */
static void mutation_distribution_and_bounds(void **state) {
  (void)state;
  sfdopt_rng r;
  sfdopt_rng_seed(&r, 3);
  const double lo[] = {0}, hi[] = {1}, eta = 20;
  double s = 0, s2 = 0;
  for (int i = 0; i < N; ++i) {
    double x = 0.5;
    sfdopt_nsga2_mutate(&r, 1, lo, hi, 1.0, eta, &x);
    assert_true(x >= 0 && x <= 1);
    s += x - 0.5;
    s2 += (x - 0.5) * (x - 0.5);
  }
  /* E d^4 = 24 / ((eta+2)(eta+3)(eta+4)(eta+5)) */
  double var = 2 / ((eta + 2) * (eta + 3)), m4 = 24 / ((eta + 2) * (eta + 3) * (eta + 4) * (eta + 5));
  assert_true(fabs(s / N) < 5 * sqrt(var / N));
  assert_true(fabs(s2 / N - var) < 5 * sqrt((m4 - var * var) / N));
  long stayed = 0;
  for (int i = 0; i < N; ++i) {
    double x = 0;
    sfdopt_nsga2_mutate(&r, 1, lo, hi, 1.0, eta, &x);
    assert_true(x >= 0 && x <= 1);
    stayed += x == 0;
  }
  assert_true(fabs((double)stayed / N - 0.5) < 5 * sqrt(0.25 / N));
  /* probability per variable, and a fixed variable (lo == hi) is kept */
  const double l2[] = {0, 3}, h2[] = {1, 3};
  long moved = 0;
  for (int i = 0; i < N; ++i) {
    double x[2] = {0.5, 3};
    sfdopt_nsga2_mutate(&r, 2, l2, h2, 0.25, eta, x);
    moved += x[0] != 0.5;
    assert_true(x[1] == 3);
  }
  assert_true(fabs((double)moved / N - 0.25) < 5 * sqrt(0.25 * 0.75 / N));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(sbx_spread_far_from_bounds),
      cmocka_unit_test(sbx_bounded_at_the_bounds),
      cmocka_unit_test(mutation_distribution_and_bounds),
  };
  return cmocka_run_group_tests_name("sfdopt_nsga2_operators", tests, NULL, NULL);
}
