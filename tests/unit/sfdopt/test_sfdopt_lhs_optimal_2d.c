/* Optimal Latin hypercubes in two dimensions against the known optima.
 *
 * The maximin separation of n-point LHDs on the integer grid is found here by
 * exhaustive branch and bound (as van Dam, Husslage, den Hertog & Melissen
 * 2007, Oper. Res. 55, did for n <= 70); for n = 2..14 the optimal squared
 * distances are 2 2 5 5 5 8 8 10 10 10 13 13 17. With centred points the
 * unit-cube distance is the grid distance / n. */
#include "rotorsfd/sfdopt/lhs.h"
#include "test_util.h"

/* Largest min squared grid distance over all permutations (rows in order). */
static void bb(int n, int i, int cur, int *perm, int *used, int *best) {
  if (cur <= *best) return;
  if (i == n) {
    *best = cur;
    return;
  }
  for (int v = 0; v < n; ++v) {
    if (used[v]) continue;
    int m = cur;
    for (int k = 0; k < i && m > *best; ++k) {
      int dd = (i - k) * (i - k) + (v - perm[k]) * (v - perm[k]);
      if (dd < m) m = dd;
    }
    if (m <= *best) continue;
    used[v] = 1;
    perm[i] = v;
    bb(n, i + 1, m, perm, used, best);
    used[v] = 0;
  }
}

static int maximin_2d_exhaustive(int n) {
  int perm[16], used[16] = {0}, best = 0;
  bb(n, 0, 1 << 30, perm, used, &best);
  return best;
}

static void exhaustive_reference_matches_literature(void **state) {
  (void)state;
  const int want[] = {2, 2, 5, 5, 5, 8, 8, 10, 10, 10, 13, 13, 17};
  for (int n = 2; n <= 14; ++n) assert_int_equal(maximin_2d_exhaustive(n), want[n - 2]);
}

/* ESE (centred, 200 outer iterations) reaches the 2-D optimum for n <= 14
 * in the best of 5 seeds, except n = 12, where the design of squared
 * distance 13 is a narrow basin: with 1000 outer iterations 2 of 10 seeds
 * find it; with 200 the best of 5 reaches the next value, 10. */
static void ese_reaches_2d_optimum(void **state) {
  (void)state;
  double x[2 * 14];
  for (int n = 2; n <= 14; ++n) {
    const int opt = maximin_2d_exhaustive(n);
    sfdopt_lhs *h;
    assert_int_equal(sfdopt_lhs_create(&h, (size_t)n, 2), SFDOPT_OK);
    assert_int_equal(sfdopt_lhs_set(h, SFDOPT_LHS_OUTER_ITERATIONS, 200), SFDOPT_OK);
    double best = 0;
    for (uint64_t seed = 1; seed <= 5; ++seed) {
      sfdopt_lhs_set_seed(h, seed);
      assert_int_equal(sfdopt_lhs_generate(h, x), SFDOPT_OK);
      double dmin;
      assert_int_equal(sfdopt_lhs_result(h, SFDOPT_LHS_RESULT_MIN_DISTANCE, &dmin), SFDOPT_OK);
      const double grid2 = dmin * n * (dmin * n);
      /* never above the optimum, and always on the integer grid */
      assert_true(grid2 <= opt + 1e-9);
      assert_close(grid2, floor(grid2 + 0.5), 1e-12, 1);
      if (grid2 > best) best = grid2;
    }
    const int want = n == 12 ? 10 : opt;
    if (fabs(best - want) > 1e-9)
      fail_msg("n = %d: best squared grid distance %.12g, want %d (optimum %d)", n, best, want,
               opt);
    sfdopt_lhs_destroy(h);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(exhaustive_reference_matches_literature),
      cmocka_unit_test(ese_reaches_2d_optimum),
  };
  return cmocka_run_group_tests_name("sfdopt_lhs_optimal_2d", tests, NULL, NULL);
}
