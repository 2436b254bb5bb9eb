/* Pareto utilities against hand-worked sets, brute-force references
 * (inclusion-exclusion hypervolume, front peeling by the definition) and the
 * exact front hypervolumes of the test problems. */
#include <stdlib.h>

#include "moo_problems.h"
#include "rotorsfd/sfdopt/pareto.h"
#include "test_util.h"

/* a small deterministic generator for the random sets (independent of the
 * library's) */
static double lcg(uint64_t *s) {
  *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
  return (double)(*s >> 11) * 0x1.0p-53;
}

/* ---- hypervolume ---- */

static void hv_2d_by_hand(void **state) {
  (void)state;
  /* staircase (1,3) (2,2) (3,1) under ref (4,4): strips 1*1 + 1*2 + 1*3 */
  const double F[] = {1, 3, 2, 2, 3, 1}, ref[] = {4, 4};
  double hv = -1;
  assert_int_equal(sfdopt_pareto_hypervolume(F, 3, 2, ref, &hv), SFDOPT_OK);
  assert_close(hv, 6.0, 1e-15, 0);
  /* a dominated point, a duplicate, one beyond the reference and one on its
   * boundary change nothing */
  const double G[] = {3, 3, 1, 3, 5, 0, 2, 2, 4, 0.5, 3, 1, 1, 3};
  assert_int_equal(sfdopt_pareto_hypervolume(G, 7, 2, ref, &hv), SFDOPT_OK);
  assert_close(hv, 6.0, 1e-15, 0);
  assert_int_equal(sfdopt_pareto_hypervolume(G, 0, 2, ref, &hv), SFDOPT_OK);
  assert_true(hv == 0.0);
  /* 1-D: the distance to the reference */
  const double one[] = {0.25, 0.5};
  assert_int_equal(sfdopt_pareto_hypervolume(one, 2, 1, ref, &hv), SFDOPT_OK);
  assert_close(hv, 3.75, 1e-15, 0);
}

static void hv_3d_by_hand(void **state) {
  (void)state;
  double hv;
  const double a[] = {0, 0, 0}, ra[] = {1, 2, 3};
  assert_int_equal(sfdopt_pareto_hypervolume(a, 1, 3, ra, &hv), SFDOPT_OK);
  assert_close(hv, 6.0, 1e-15, 0);
  /* boxes 2*2*1 and 1*1*2 overlapping in [1,2]^3: 4 + 2 - 1 */
  const double b[] = {0, 0, 1, 1, 1, 0}, rb[] = {2, 2, 2};
  assert_int_equal(sfdopt_pareto_hypervolume(b, 2, 3, rb, &hv), SFDOPT_OK);
  assert_close(hv, 5.0, 1e-15, 0);
  /* the unit vectors under (2,2,2): 3*4 - 3*2 + 1 */
  const double c[] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  assert_int_equal(sfdopt_pareto_hypervolume(c, 3, 3, rb, &hv), SFDOPT_OK);
  assert_close(hv, 7.0, 1e-15, 0);
  /* 4-D, the same three plus a fourth coordinate 0 under 2: twice that */
  const double d[] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0}, rd[] = {2, 2, 2, 2};
  assert_int_equal(sfdopt_pareto_hypervolume(d, 3, 4, rd, &hv), SFDOPT_OK);
  assert_close(hv, 14.0, 1e-15, 0);
}

/* Inclusion-exclusion over all subsets: the volume of a union of boxes
 * [p, ref] is sum over non-empty S of (-1)^(|S|+1) vol(box of max_S p). */
static double hv_inclusion_exclusion(const double *F, size_t n, size_t m, const double *ref) {
  double total = 0;
  for (unsigned long s = 1; s < (1UL << n); ++s) {
    double corner[8], vol = 1;
    int bits = 0;
    for (size_t k = 0; k < m; ++k) corner[k] = -INFINITY;
    for (size_t i = 0; i < n; ++i)
      if (s >> i & 1) {
        ++bits;
        for (size_t k = 0; k < m; ++k) corner[k] = fmax(corner[k], F[i * m + k]);
      }
    for (size_t k = 0; k < m; ++k) vol *= fmax(0.0, ref[k] - corner[k]);
    total += bits % 2 ? vol : -vol;
  }
  return total;
}

static void hv_random_sets_vs_inclusion_exclusion(void **state) {
  (void)state;
  uint64_t s = 7;
  const double ref[] = {1, 1, 1, 1, 1};
  for (size_t m = 2; m <= 5; ++m)
    for (int trial = 0; trial < 40; ++trial) {
      size_t n = 1 + (size_t)(lcg(&s) * 11);
      double F[12 * 5];
      for (size_t i = 0; i < n * m; ++i) {
        F[i] = lcg(&s) * 1.2 - 0.05; /* some points beyond the reference */
        if (trial % 4 == 0) F[i] = floor(F[i] * 4) / 4; /* ties */
      }
      double hv, want = hv_inclusion_exclusion(F, n, m, ref);
      assert_int_equal(sfdopt_pareto_hypervolume(F, n, m, ref, &hv), SFDOPT_OK);
      assert_close(hv, want, 1e-12, 1e-12);
    }
}

/* A larger random 3-D set against Monte Carlo: 1e5 uniform samples give a
 * standard error of sqrt(p(1-p)/N) <= 1.6e-3 of the box. */
static void hv_3d_vs_monte_carlo(void **state) {
  (void)state;
  uint64_t s = 11;
  enum { N = 150, SAMPLES = 100000 };
  static double F[3 * N];
  for (int i = 0; i < N; ++i) { /* points near the sphere octant */
    double a = lcg(&s) * MOO_PI / 2, b = lcg(&s) * MOO_PI / 2, r = 1 + 0.2 * lcg(&s);
    F[3 * i] = r * cos(a) * cos(b);
    F[3 * i + 1] = r * cos(a) * sin(b);
    F[3 * i + 2] = r * sin(a);
  }
  const double ref[] = {1.1, 1.1, 1.1};
  long hits = 0;
  for (int k = 0; k < SAMPLES; ++k) {
    double x = 1.1 * lcg(&s), y = 1.1 * lcg(&s), z = 1.1 * lcg(&s);
    for (int i = 0; i < N; ++i)
      if (F[3 * i] <= x && F[3 * i + 1] <= y && F[3 * i + 2] <= z) {
        ++hits;
        break;
      }
  }
  double box = 1.331, p = (double)hits / SAMPLES, se = box * sqrt(p * (1 - p) / SAMPLES), hv;
  assert_int_equal(sfdopt_pareto_hypervolume(F, N, 3, ref, &hv), SFDOPT_OK);
  assert_true(fabs(hv - box * p) < 5 * se);
}

/* Dense samples of each exact front approach the closed-form hypervolume
 * from below: with k points the gap is the sum of the staircase's missing
 * corners, O(1/k). */
static void hv_exact_fronts(void **state) {
  (void)state;
  enum { K = 20001 };
  static double P[2 * K];
  const double ref[] = {1.1, 1.1, 1.1};
  for (int k = 0; k < 5; ++k) {
    const moo_problem *p = &moo_problems[k];
    size_t n = p->front(K, P);
    double hv;
    assert_int_equal(sfdopt_pareto_hypervolume(P, n, 2, ref, &hv), SFDOPT_OK);
    assert_true(hv <= p->front_hv() + 1e-12);
    assert_true(p->front_hv() - hv < 1e-4);
  }
  /* the published values (1.1^2 - 1/3, 1.1^2 - 2/3; ZDT3's and ZDT6's
   * from the front pieces) */
  assert_close(moo_zdt1_hv(), 0.87666666666666667, 1e-15, 0);
  assert_close(moo_zdt2_hv(), 0.54333333333333333, 1e-15, 0);
  assert_close(moo_zdt6_f1min(), 0.2807753191, 2e-9, 0);
  /* ZDT3 by a midpoint rule on the running minimum, independent of the
   * pieces */
  double area = 0, run = INFINITY;
  const int M = 400000;
  for (int i = 0; i < M; ++i) {
    double t = (i + 0.5) * 1.1 / M;
    if (t <= 1) run = fmin(run, moo_zdt3_h(t));
    area += run * 1.1 / M;
  }
  assert_close(moo_zdt3_hv(), 1.21 - area, 1e-6, 0);
  /* DTLZ2: 1.1^3 - pi/6 against a midpoint rule over (f1, f2) of the
   * height between the sphere and the reference */
  double vol = 0;
  const int G = 1000;
  for (int i = 0; i < G; ++i)
    for (int j = 0; j < G; ++j) {
      double x = (i + 0.5) * 1.1 / G, y = (j + 0.5) * 1.1 / G, r2 = 1 - x * x - y * y;
      vol += (1.1 - (r2 > 0 ? sqrt(r2) : 0)) * (1.1 / G) * (1.1 / G);
    }
  assert_close(moo_dtlz2_hv(), vol, 1e-5, 0);
  /* and the library's 3-D HV of a grid on the sphere, from below */
  static double S[3 * 4900];
  size_t n = moo_dtlz2_front(4900, S);
  double hv;
  assert_int_equal(sfdopt_pareto_hypervolume(S, n, 3, ref, &hv), SFDOPT_OK);
  assert_true(hv < moo_dtlz2_hv() && hv > moo_dtlz2_hv() - 0.03);
}

/* ---- sorting, crowding, filtering, IGD ---- */

/* Deb's definitions directly: peel the points no remaining one dominates
 * (constrained domination when cv != NULL). O(n^3). */
static int cdominates(const double *a, double ca, const double *b, double cb, size_t m,
                      int use_cv) {
  if (use_cv && (ca > 0 || cb > 0)) return ca < cb;
  int strict = 0;
  for (size_t k = 0; k < m; ++k) {
    if (a[k] > b[k]) return 0;
    if (a[k] < b[k]) strict = 1;
  }
  return strict;
}

static void brute_rank(const double *F, size_t n, size_t m, const double *cv, int *rank) {
  for (size_t i = 0; i < n; ++i) rank[i] = -1;
  for (int r = 0;; ++r) {
    int any = 0, mark[64] = {0};
    for (size_t i = 0; i < n; ++i) {
      if (rank[i] >= 0) continue;
      any = 1;
      mark[i] = 1;
      for (size_t j = 0; j < n; ++j)
        if (rank[j] < 0 && j != i &&
            cdominates(F + j * m, cv ? cv[j] : 0, F + i * m, cv ? cv[i] : 0, m, cv != NULL))
          mark[i] = 0;
    }
    if (!any) return;
    for (size_t i = 0; i < n; ++i)
      if (mark[i]) rank[i] = r;
  }
}

static void rank_by_hand(void **state) {
  (void)state;
  /* fronts {0, 1, 5}, {2, 4}, {3}; 5 duplicates 0 */
  const double F[] = {1, 4, 2, 2, 3, 3, 4, 4, 2, 5, 1, 4};
  int rank[6];
  const int want[] = {0, 0, 1, 2, 1, 0};
  assert_int_equal(sfdopt_pareto_rank(F, 6, 2, NULL, rank), SFDOPT_OK);
  for (int i = 0; i < 6; ++i) assert_int_equal(rank[i], want[i]);
  /* constrained: 3 feasible points, then violation 0.5 (two), then 2 */
  const double cv[] = {0.5, 0, 2, 0, 0.5, 0};
  const int wantc[] = {2, 0, 3, 1, 2, 0};
  assert_int_equal(sfdopt_pareto_rank(F, 6, 2, cv, rank), SFDOPT_OK);
  for (int i = 0; i < 6; ++i) assert_int_equal(rank[i], wantc[i]);
}

static void rank_random_vs_definition(void **state) {
  (void)state;
  uint64_t s = 3;
  for (int trial = 0; trial < 300; ++trial) {
    size_t m = 1 + (size_t)(lcg(&s) * 4), n = 1 + (size_t)(lcg(&s) * 60);
    double F[64 * 4], cv[64];
    for (size_t i = 0; i < n * m; ++i) F[i] = floor(lcg(&s) * 6); /* many ties */
    for (size_t i = 0; i < n; ++i) cv[i] = lcg(&s) < 0.6 ? 0 : floor(lcg(&s) * 3) + 1;
    int got[64], want[64];
    for (int c = 0; c < 2; ++c) {
      const double *v = c ? cv : NULL;
      assert_int_equal(sfdopt_pareto_rank(F, n, m, v, got), SFDOPT_OK);
      brute_rank(F, n, m, v, want);
      for (size_t i = 0; i < n; ++i) assert_int_equal(got[i], want[i]);
    }
  }
}

static void crowding_by_hand(void **state) {
  (void)state;
  /* the front (0,5) (1,3) (3,1) (4,0), spans 4 and 5:
   * (1,3): (3-0)/4 + (5-1)/5 = 1.55, (3,1): (4-1)/4 + (3-0)/5 = 1.35;
   * fronts 1 and 2 of one point each are infinite */
  const double F[] = {3, 1, 0, 5, 5, 5, 1, 3, 4, 0, 6, 6};
  const int rank[] = {0, 0, 1, 0, 0, 2};
  double d[6];
  assert_int_equal(sfdopt_pareto_crowding(F, 6, 2, rank, d), SFDOPT_OK);
  assert_close(d[0], 1.35, 1e-15, 0);
  assert_close(d[3], 1.55, 1e-15, 0);
  assert_true(isinf(d[1]) && isinf(d[4]) && isinf(d[2]) && isinf(d[5]));
  /* a constant objective adds nothing */
  const double G[] = {0, 1, 1, 1, 2, 1, 4, 1};
  const int r0[] = {0, 0, 0, 0};
  assert_int_equal(sfdopt_pareto_crowding(G, 4, 2, r0, d), SFDOPT_OK);
  assert_close(d[1], 0.5, 1e-15, 0);
  assert_close(d[2], 0.75, 1e-15, 0);
}

static void nondominated_and_igd_by_hand(void **state) {
  (void)state;
  const double F[] = {1, 4, 2, 2, 3, 3, 4, 4, 2, 5, 1, 4};
  size_t idx[6], n = 99;
  assert_int_equal(sfdopt_pareto_nondominated(F, 6, 2, idx, &n), SFDOPT_OK);
  assert_int_equal(n, 3);
  assert_true(idx[0] == 0 && idx[1] == 1 && idx[2] == 5);
  /* reference (0,0) and (3,0): nearest (2,2) at sqrt 8 and sqrt 5 */
  const double R[] = {0, 0, 3, 0};
  double igd;
  assert_int_equal(sfdopt_pareto_igd(F, 6, R, 2, 2, &igd), SFDOPT_OK);
  assert_close(igd, 0.5 * (sqrt(8.0) + sqrt(5.0)), 1e-15, 0);
}

static void bad_input(void **state) {
  (void)state;
  const double F[] = {1, NAN, 2, 2}, ok[] = {1, 2, 2, 1}, ref[] = {3, 3};
  double hv = 42, igd = 42;
  int rank[2] = {7, 7};
  size_t idx[2], n;
  assert_int_equal(sfdopt_pareto_hypervolume(F, 2, 2, ref, &hv), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_pareto_hypervolume(ok, 2, 0, ref, &hv), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_pareto_hypervolume(NULL, 2, 2, ref, &hv), SFDOPT_EINVAL);
  const double badref[] = {3, INFINITY};
  assert_int_equal(sfdopt_pareto_hypervolume(ok, 2, 2, badref, &hv), SFDOPT_EINVAL);
  assert_true(hv == 42);
  assert_int_equal(sfdopt_pareto_rank(F, 2, 2, NULL, rank), SFDOPT_EINVAL);
  const double negcv[] = {0, -1};
  assert_int_equal(sfdopt_pareto_rank(ok, 2, 2, negcv, rank), SFDOPT_EINVAL);
  assert_true(rank[0] == 7 && rank[1] == 7);
  assert_int_equal(sfdopt_pareto_nondominated(F, 2, 2, idx, &n), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_pareto_igd(ok, 0, ok, 2, 2, &igd), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_pareto_igd(ok, 2, F, 2, 2, &igd), SFDOPT_EINVAL);
  assert_true(igd == 42);
  const int negrank[] = {0, -1};
  double d[2];
  assert_int_equal(sfdopt_pareto_crowding(ok, 2, 2, negrank, d), SFDOPT_EINVAL);
}

/* Finite coordinates far apart (+-1e308) overflow a difference, a square
 * or a product: the result is the finite value it is, computed scaled, or
 * SFDOPT_ENONFINITE with the output untouched, never inf or NaN. */
static void huge_finite_values(void **state) {
  (void)state;
  double hv = -1;
  const double big2[2] = {-1e308, -1e308}, ref2[2] = {1e308, 1e308};
  assert_int_equal(sfdopt_pareto_hypervolume(big2, 1, 2, ref2, &hv), SFDOPT_ENONFINITE);
  assert_true(hv == -1);
  /* (2e308) (1e-300 + 1e-300) = 4e8 */
  const double F2[2] = {-1e308, -1e-300}, r2[2] = {1e308, 1e-300};
  assert_int_equal(sfdopt_pareto_hypervolume(F2, 1, 2, r2, &hv), SFDOPT_OK);
  assert_close(hv, 4e8, 1e-15, 0);
  /* 3-D and 4-D: two boxes 2e308 x 1e-300 x (1 or 1, 1), nested in the
   * first objective only */
  const double F3[6] = {-1e308, 0, 0, 0, -1e-300, 0}, r3[3] = {1e308, 1e-300, 1};
  assert_int_equal(sfdopt_pareto_hypervolume(F3, 2, 3, r3, &hv), SFDOPT_OK);
  assert_close(hv, 2e8 + 1e8, 1e-15, 0);
  const double F4[8] = {-1e308, 0, 0, 0, 0, -1e-300, 0, 0}, r4[4] = {1e308, 1e-300, 1, 1};
  assert_int_equal(sfdopt_pareto_hypervolume(F4, 2, 4, r4, &hv), SFDOPT_OK);
  assert_close(hv, 3e8, 1e-15, 0);
  const double F4b[4] = {-1e308, -1e308, -1e308, -1e308}, r4b[4] = {1e308, 1e308, 1, 1};
  assert_int_equal(sfdopt_pareto_hypervolume(F4b, 1, 4, r4b, &hv), SFDOPT_ENONFINITE);

  double igd = -1;
  const double A[2] = {1e200, 0}, O[2] = {0, 0};
  assert_int_equal(sfdopt_pareto_igd(A, 1, O, 1, 2, &igd), SFDOPT_OK);
  assert_close(igd, 1e200, 1e-15, 0);
  const double P[2] = {1e308, 1e308}, Q[2] = {-1e308, -1e308};
  igd = -1;
  assert_int_equal(sfdopt_pareto_igd(P, 1, Q, 1, 2, &igd), SFDOPT_ENONFINITE);
  assert_true(igd == -1);

  const double L[3] = {-1e308, 0, 1e308};
  const int rank[3] = {0, 0, 0};
  double cd[3];
  assert_int_equal(sfdopt_pareto_crowding(L, 3, 1, rank, cd), SFDOPT_OK);
  assert_true(cd[1] == 1.0 && isinf(cd[0]) && isinf(cd[2]));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(hv_2d_by_hand),
      cmocka_unit_test(hv_3d_by_hand),
      cmocka_unit_test(hv_random_sets_vs_inclusion_exclusion),
      cmocka_unit_test(hv_3d_vs_monte_carlo),
      cmocka_unit_test(hv_exact_fronts),
      cmocka_unit_test(rank_by_hand),
      cmocka_unit_test(rank_random_vs_definition),
      cmocka_unit_test(crowding_by_hand),
      cmocka_unit_test(nondominated_and_igd_by_hand),
      cmocka_unit_test(huge_finite_values),
      cmocka_unit_test(bad_input),
  };
  return cmocka_run_group_tests_name("sfdopt_pareto", tests, NULL, NULL);
}
