/* The internal generator of libsfdopt against the published xoshiro256**
 * reference outputs, and its derived draws against their distributions. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "common/internal.h"

/* State {1, 2, 3, 4}: the first output is rotl(5 * 2, 7) * 9 = 11520 by hand;
 * the others are what the authors' reference C code
 * (prng.di.unimi.it/xoshiro256starstar.c) prints from that state. */
static void xoshiro_reference_values(void **state) {
  (void)state;
  sfdopt_rng r = {{1, 2, 3, 4}};
  const uint64_t want[] = {11520ULL, 0ULL, 1509978240ULL, 1215971899390074240ULL};
  for (int i = 0; i < 4; ++i) assert_true(sfdopt_rng_next(&r) == want[i]);
}

static void uniform_moments_and_range(void **state) {
  (void)state;
  sfdopt_rng r;
  sfdopt_rng_seed(&r, 42);
  const int n = 200000;
  double s = 0, s2 = 0;
  for (int i = 0; i < n; ++i) {
    double u = sfdopt_rng_uniform(&r);
    assert_true(u >= 0.0 && u < 1.0);
    s += u;
    s2 += u * u;
  }
  double mean = s / n, var = s2 / n - mean * mean;
  /* 5 standard errors: sd(mean) = sqrt(1/12/n) = 6.5e-4 */
  assert_true(fabs(mean - 0.5) < 5 * 6.5e-4);
  assert_true(fabs(var - 1.0 / 12) < 2e-3);
}

static void below_is_uniform(void **state) {
  (void)state;
  sfdopt_rng r;
  sfdopt_rng_seed(&r, 7);
  int count[7] = {0};
  const int n = 70000;
  for (int i = 0; i < n; ++i) {
    uint64_t k = sfdopt_rng_below(&r, 7);
    assert_true(k < 7);
    count[k]++;
  }
  /* chi-square with 6 dof: P(> 22.46) = 0.001 */
  double chi = 0;
  for (int k = 0; k < 7; ++k) chi += (count[k] - 1e4) * (count[k] - 1e4) / 1e4;
  assert_true(chi < 22.46);
}

static void normal_moments(void **state) {
  (void)state;
  sfdopt_rng r;
  sfdopt_rng_seed(&r, 3);
  const int n = 200000;
  double s = 0, s2 = 0;
  for (int i = 0; i < n; ++i) {
    double z = sfdopt_rng_normal(&r);
    s += z;
    s2 += z * z;
  }
  assert_true(fabs(s / n) < 5 / sqrt((double)n));
  assert_true(fabs(s2 / n - 1.0) < 5 * sqrt(2.0 / n));
}

static void shuffle_is_permutation_and_seeded(void **state) {
  (void)state;
  size_t a[50], b[50];
  for (size_t i = 0; i < 50; ++i) a[i] = b[i] = i;
  sfdopt_rng r1, r2;
  sfdopt_rng_substream(&r1, 99, 5);
  sfdopt_rng_substream(&r2, 99, 5);
  sfdopt_rng_shuffle(&r1, a, 50);
  sfdopt_rng_shuffle(&r2, b, 50);
  int seen[50] = {0}, moved = 0;
  for (size_t i = 0; i < 50; ++i) {
    assert_true(a[i] == b[i]);
    seen[a[i]]++;
    moved += a[i] != i;
  }
  for (int i = 0; i < 50; ++i) assert_int_equal(seen[i], 1);
  assert_true(moved > 0);
  sfdopt_rng_substream(&r2, 99, 6);
  assert_true(sfdopt_rng_next(&r1) != sfdopt_rng_next(&r2));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(xoshiro_reference_values),
      cmocka_unit_test(uniform_moments_and_range),
      cmocka_unit_test(below_is_uniform),
      cmocka_unit_test(normal_moments),
      cmocka_unit_test(shuffle_is_permutation_and_seeded),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
