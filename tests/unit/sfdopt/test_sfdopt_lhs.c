/* The Latin hypercube handle: options, bad input, the Latin property,
 * reproducibility, scaling, callbacks and the reported criteria. */
#define _POSIX_C_SOURCE 200112L /* pthreads, clock_gettime */
#include <float.h>
#include <signal.h>
#include <stdlib.h>
#include <time.h>
#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#endif
#if defined(_POSIX_THREADS) && _POSIX_THREADS > 0 && defined(_POSIX_THREAD_CPUTIME) && \
    _POSIX_THREAD_CPUTIME >= 0
#include <pthread.h>
#define HAVE_THREAD_CPUTIME 1
#endif

#include "rotorsfd/sfdopt/lhs.h"
#include "test_util.h"

static sfdopt_lhs *make(size_t n, size_t d) {
  sfdopt_lhs *h = NULL;
  assert_int_equal(sfdopt_lhs_create(&h, n, d), SFDOPT_OK);
  assert_non_null(h);
  return h;
}

/* Every column holds one point per stratum [i/n, (i+1)/n); centred points
 * sit exactly at (i + 0.5) / n. */
static void assert_latin(size_t n, size_t d, const double *x, int centred) {
  char *seen = calloc(n, 1);
  for (size_t c = 0; c < d; ++c) {
    memset(seen, 0, n);
    for (size_t i = 0; i < n; ++i) {
      const double u = x[i * d + c];
      assert_true(u >= 0.0 && u < 1.0);
      size_t s = (size_t)floor(u * (double)n);
      assert_true(s < n);
      assert_false(seen[s]);
      seen[s] = 1;
      if (centred) assert_true(u == ((double)s + 0.5) / (double)n);
    }
  }
  free(seen);
}

static void defaults_and_bounds(void **state) {
  (void)state;
  sfdopt_lhs *h = make(10, 3);
  const struct {
    sfdopt_lhs_param p;
    double v;
  } want[] = {{SFDOPT_LHS_CRITERION, SFDOPT_LHS_CRITERION_MAXIMIN},
              {SFDOPT_LHS_P, 50},
              {SFDOPT_LHS_PLACEMENT, SFDOPT_LHS_PLACEMENT_CENTRED},
              {SFDOPT_LHS_OUTER_ITERATIONS, 20},
              {SFDOPT_LHS_INNER_ITERATIONS, 0},
              {SFDOPT_LHS_CANDIDATES, 0},
              {SFDOPT_LHS_THRESHOLD_INIT, 0.005},
              {SFDOPT_LHS_ALPHA1, 0.8},
              {SFDOPT_LHS_ALPHA2, 0.9},
              {SFDOPT_LHS_ALPHA3, 0.7},
              {SFDOPT_LHS_TOLERANCE, 1e-6},
              {SFDOPT_LHS_TIME_LIMIT, 0}};
  for (size_t k = 0; k < sizeof want / sizeof want[0]; ++k) {
    double v, lo, hi;
    assert_int_equal(sfdopt_lhs_get(h, want[k].p, &v), SFDOPT_OK);
    assert_true(v == want[k].v);
    assert_int_equal(sfdopt_lhs_param_bounds(want[k].p, &lo, &hi), SFDOPT_OK);
    assert_true(lo <= v && v <= hi);
    /* the bounds themselves are accepted */
    assert_int_equal(sfdopt_lhs_set(h, want[k].p, lo), SFDOPT_OK);
    assert_int_equal(sfdopt_lhs_set(h, want[k].p, hi), SFDOPT_OK);
  }
  assert_int_equal(sfdopt_lhs_param_bounds((sfdopt_lhs_param)99, NULL, NULL), SFDOPT_EINVAL);
  uint64_t seed;
  assert_int_equal(sfdopt_lhs_get_seed(h, &seed), SFDOPT_OK);
  assert_true(seed == 1);
  double lo, hi;
  int lg;
  assert_int_equal(sfdopt_lhs_get_bounds(h, 2, &lo, &hi, &lg), SFDOPT_OK);
  assert_true(lo == 0 && hi == 1 && lg == 0);
  assert_true(sfdopt_lhs_point_count(h) == 10 && sfdopt_lhs_dim_count(h) == 3);
  assert_string_equal(sfdopt_lhs_errmsg(h), "");
  sfdopt_lhs_destroy(h);
  sfdopt_lhs_destroy(NULL);
}

static void bad_create(void **state) {
  (void)state;
  sfdopt_lhs *h = (sfdopt_lhs *)&h; /* not NULL: create must clear it */
  assert_int_equal(sfdopt_lhs_create(&h, 0, 3), SFDOPT_EINVAL);
  assert_null(h);
  h = (sfdopt_lhs *)&h;
  assert_int_equal(sfdopt_lhs_create(&h, 5, 0), SFDOPT_EINVAL);
  assert_null(h);
  assert_int_equal(sfdopt_lhs_create(NULL, 5, 3), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_lhs_create(&h, SIZE_MAX / 2, SIZE_MAX / 2), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_lhs_clone(NULL, &h), SFDOPT_EINVAL);
  assert_null(h);
  assert_string_equal(sfdopt_lhs_errmsg(NULL), "");
}

static void bad_options_rejected(void **state) {
  (void)state;
  sfdopt_lhs *h = make(10, 2);
  const struct {
    sfdopt_lhs_param p;
    double v;
    const char *name;
  } bad[] = {{SFDOPT_LHS_CRITERION, 3, "SFDOPT_LHS_CRITERION"},
             {SFDOPT_LHS_CRITERION, 0.5, "SFDOPT_LHS_CRITERION"},
             {SFDOPT_LHS_P, 0.5, "SFDOPT_LHS_P"},
             {SFDOPT_LHS_P, NAN, "SFDOPT_LHS_P"},
             {SFDOPT_LHS_PLACEMENT, -1, "SFDOPT_LHS_PLACEMENT"},
             {SFDOPT_LHS_OUTER_ITERATIONS, 0, "SFDOPT_LHS_OUTER_ITERATIONS"},
             {SFDOPT_LHS_INNER_ITERATIONS, 2.5, "SFDOPT_LHS_INNER_ITERATIONS"},
             {SFDOPT_LHS_CANDIDATES, -1, "SFDOPT_LHS_CANDIDATES"},
             {SFDOPT_LHS_THRESHOLD_INIT, 2, "SFDOPT_LHS_THRESHOLD_INIT"},
             {SFDOPT_LHS_ALPHA1, 1, "SFDOPT_LHS_ALPHA1"},
             {SFDOPT_LHS_ALPHA2, 0, "SFDOPT_LHS_ALPHA2"},
             {SFDOPT_LHS_ALPHA3, INFINITY, "SFDOPT_LHS_ALPHA3"},
             {SFDOPT_LHS_TOLERANCE, -1e-9, "SFDOPT_LHS_TOLERANCE"},
             {SFDOPT_LHS_TIME_LIMIT, -1, "SFDOPT_LHS_TIME_LIMIT"}};
  for (size_t k = 0; k < sizeof bad / sizeof bad[0]; ++k) {
    double before, after;
    assert_int_equal(sfdopt_lhs_get(h, bad[k].p, &before), SFDOPT_OK);
    assert_int_equal(sfdopt_lhs_set(h, bad[k].p, bad[k].v), SFDOPT_EINVAL);
    assert_contains(sfdopt_lhs_errmsg(h), bad[k].name);
    assert_int_equal(sfdopt_lhs_get(h, bad[k].p, &after), SFDOPT_OK);
    assert_true(before == after);
  }
  assert_int_equal(sfdopt_lhs_set(h, SFDOPT_LHS_P, 2000), SFDOPT_EINVAL);
  assert_contains(sfdopt_lhs_errmsg(h), "2000 is outside [1, 1000]");
  assert_int_equal(sfdopt_lhs_set(h, (sfdopt_lhs_param)0, 1), SFDOPT_EINVAL);
  assert_contains(sfdopt_lhs_errmsg(h), "unknown parameter");
  double v;
  assert_int_equal(sfdopt_lhs_get(h, (sfdopt_lhs_param)13, &v), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_lhs_get(h, SFDOPT_LHS_P, NULL), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_lhs_set(NULL, SFDOPT_LHS_P, 2), SFDOPT_EINVAL);
  sfdopt_lhs_destroy(h);
}

static void bad_bounds_rejected(void **state) {
  (void)state;
  sfdopt_lhs *h = make(10, 2);
  assert_int_equal(sfdopt_lhs_set_bounds(h, 1, 2.0, 5.0, 1), SFDOPT_OK);
  const struct {
    size_t j;
    double lo, hi;
    int lg;
    const char *what;
  } bad[] = {{1, 3, 2, 0, "variable 1: bounds crossed"},
             {1, NAN, 2, 0, "variable 1: bounds [nan, 2] are not finite"},
             {1, 0, INFINITY, 0, "not finite"},
             {1, 0, 2, 1, "variable 1: log scale needs lo > 0, lo = 0"},
             {1, -1, 2, 1, "log scale needs lo > 0"},
             {2, 0, 1, 0, "variable 2 does not exist"}};
  for (size_t k = 0; k < sizeof bad / sizeof bad[0]; ++k) {
    assert_int_equal(sfdopt_lhs_set_bounds(h, bad[k].j, bad[k].lo, bad[k].hi, bad[k].lg),
                     SFDOPT_EINVAL);
    assert_contains(sfdopt_lhs_errmsg(h), bad[k].what);
    double lo, hi;
    int lg;
    assert_int_equal(sfdopt_lhs_get_bounds(h, 1, &lo, &hi, &lg), SFDOPT_OK);
    assert_true(lo == 2.0 && hi == 5.0 && lg == 1);
  }
  assert_int_equal(sfdopt_lhs_get_bounds(h, 2, NULL, NULL, NULL), SFDOPT_EINVAL);
  /* a fixed variable (lo == hi) is allowed */
  assert_int_equal(sfdopt_lhs_set_bounds(h, 0, 4.0, 4.0, 0), SFDOPT_OK);
  sfdopt_lhs_destroy(h);
}

static void null_pointers_and_no_results(void **state) {
  (void)state;
  sfdopt_lhs *h = make(5, 2);
  double v = 7, x[10];
  assert_int_equal(sfdopt_lhs_result(h, SFDOPT_LHS_RESULT_MIN_DISTANCE, &v), SFDOPT_EINVAL);
  assert_true(v == 7);
  assert_int_equal(sfdopt_lhs_generate(h, NULL), SFDOPT_EINVAL);
  assert_contains(sfdopt_lhs_errmsg(h), "unit (the output design) is NULL");
  assert_int_equal(sfdopt_lhs_generate(NULL, x), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_lhs_scale(h, 5, NULL, x), SFDOPT_EINVAL);
  assert_contains(sfdopt_lhs_errmsg(h), "unit is NULL");
  assert_int_equal(sfdopt_lhs_scale(h, 5, x, NULL), SFDOPT_EINVAL);
  assert_contains(sfdopt_lhs_errmsg(h), "x is NULL");
  assert_int_equal(sfdopt_lhs_set_seed(NULL, 3), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_lhs_set_progress_callback(NULL, NULL, NULL), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_lhs_force_stop(NULL), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_lhs_generate(h, x), SFDOPT_OK);
  assert_int_equal(sfdopt_lhs_result(h, (sfdopt_lhs_result_id)0, &v), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_lhs_result(h, SFDOPT_LHS_RESULT_PHI_P, NULL), SFDOPT_EINVAL);
  sfdopt_lhs_destroy(h);
}

/* Each criterion and placement, and sizes from one point up. */
static void latin_property_all_options(void **state) {
  (void)state;
  const size_t sizes[][2] = {{1, 1}, {1, 4}, {2, 3}, {7, 1}, {17, 5}, {40, 3}};
  for (size_t s = 0; s < sizeof sizes / sizeof sizes[0]; ++s) {
    const size_t n = sizes[s][0], d = sizes[s][1];
    double *x = malloc(n * d * sizeof *x);
    for (int crit = 0; crit <= 2; ++crit)
      for (int place = 0; place <= 1; ++place) {
        sfdopt_lhs *h = make(n, d);
        assert_int_equal(sfdopt_lhs_set(h, SFDOPT_LHS_CRITERION, crit), SFDOPT_OK);
        assert_int_equal(sfdopt_lhs_set(h, SFDOPT_LHS_PLACEMENT, place), SFDOPT_OK);
        assert_int_equal(sfdopt_lhs_set(h, SFDOPT_LHS_OUTER_ITERATIONS, 5), SFDOPT_OK);
        assert_int_equal(sfdopt_lhs_generate(h, x), SFDOPT_OK);
        assert_latin(n, d, x, place == SFDOPT_LHS_PLACEMENT_CENTRED);
        sfdopt_lhs_destroy(h);
      }
    free(x);
  }
}

static void same_seed_same_bytes(void **state) {
  (void)state;
  const size_t n = 25, d = 4;
  double a[100], b[100], c[100];
  for (int place = 0; place <= 1; ++place) {
    sfdopt_lhs *h = make(n, d), *k;
    sfdopt_lhs_set(h, SFDOPT_LHS_PLACEMENT, place);
    sfdopt_lhs_set_seed(h, 12345);
    assert_int_equal(sfdopt_lhs_generate(h, a), SFDOPT_OK);
    assert_int_equal(sfdopt_lhs_clone(h, &k), SFDOPT_OK);
    assert_int_equal(sfdopt_lhs_generate(k, b), SFDOPT_OK);
    assert_memory_equal(a, b, sizeof a);
    assert_int_equal(sfdopt_lhs_generate(h, b), SFDOPT_OK); /* again, same handle */
    assert_memory_equal(a, b, sizeof a);
    sfdopt_lhs_set_seed(k, 12346);
    assert_int_equal(sfdopt_lhs_generate(k, c), SFDOPT_OK);
    assert_true(memcmp(a, c, sizeof a) != 0);
    sfdopt_lhs_destroy(h);
    sfdopt_lhs_destroy(k);
  }
}

/* Centred points scale to the strata's centres exactly: linear lo + (i +
 * 0.5) (hi - lo) / n, logarithmic lo (hi / lo)^((i + 0.5) / n). */
static void scaling_at_cell_centres(void **state) {
  (void)state;
  const size_t n = 4, d = 2;
  sfdopt_lhs *h = make(n, d);
  assert_int_equal(sfdopt_lhs_set_bounds(h, 0, -2.0, 6.0, 0), SFDOPT_OK);
  assert_int_equal(sfdopt_lhs_set_bounds(h, 1, 1e-3, 1e-1, 1), SFDOPT_OK);
  double u[8], x[8];
  assert_int_equal(sfdopt_lhs_generate(h, u), SFDOPT_OK);
  assert_int_equal(sfdopt_lhs_scale(h, n, u, x), SFDOPT_OK);
  int seen[2][4] = {{0}};
  for (size_t i = 0; i < n; ++i) {
    const int s0 = (int)floor(u[2 * i] * 4), s1 = (int)floor(u[2 * i + 1] * 4);
    seen[0][s0] = seen[1][s1] = 1;
    assert_true(x[2 * i] == -2.0 + 8.0 * (s0 + 0.5) / 4); /* exact: binary fractions */
    /* 10^(-3 + 2 (s + 0.5) / 4): 10^-2.75, 10^-2.25, 10^-1.75, 10^-1.25 */
    assert_close(x[2 * i + 1], pow(10.0, -2.75 + 0.5 * s1), 4 * DBL_EPSILON, 0);
  }
  for (int s = 0; s < 4; ++s) assert_true(seen[0][s] && seen[1][s]);
  /* ends map to the bounds exactly; in place is allowed */
  double e[4] = {0, 0, 1, 1};
  assert_int_equal(sfdopt_lhs_scale(h, 2, e, e), SFDOPT_OK);
  assert_true(e[0] == -2.0 && e[1] == 1e-3 && e[2] == 6.0 && e[3] == 1e-1);
  /* outside the unit cube: rejected with the element named, x untouched */
  double bad[4] = {0.5, 0.5, 1.5, 0.5}, out[4] = {9, 9, 9, 9};
  assert_int_equal(sfdopt_lhs_scale(h, 2, bad, out), SFDOPT_EINVAL);
  assert_contains(sfdopt_lhs_errmsg(h), "unit[1][0] = 1.5 is outside [0, 1]");
  assert_true(out[0] == 9 && out[3] == 9);
  bad[2] = NAN;
  assert_int_equal(sfdopt_lhs_scale(h, 2, bad, out), SFDOPT_EINVAL);
  assert_contains(sfdopt_lhs_errmsg(h), "unit[1][0] = nan");
  /* n_rows x d wrapping around to 0 would scale nothing and say OK */
  assert_int_equal(sfdopt_lhs_scale(h, SIZE_MAX / 2 + 1, e, out), SFDOPT_EINVAL);
  assert_contains(sfdopt_lhs_errmsg(h), "overflow");
  assert_true(out[0] == 9 && out[3] == 9);
  sfdopt_lhs_destroy(h);
}

/* Straightforward references for the reported criteria, written out here
 * rather than through the library's functions: the smallest pairwise distance
 * over all O(n^2 d) pairs, and phi_p = (sum_{i<j} d_ij^-p)^(1/p) as Morris &
 * Mitchell (1995, eq. 4) write it (in the unit cube with n = 30, d_ij >=
 * 1/30, so d^-50 <= 30^50 ~ 7e73 cannot overflow). */
static double ref_min_distance(size_t n, size_t d, const double *x) {
  double m = INFINITY;
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      double s = 0;
      for (size_t c = 0; c < d; ++c) s += pow(x[i * d + c] - x[j * d + c], 2);
      m = fmin(m, sqrt(s));
    }
  return m;
}

static double ref_phi_p(size_t n, size_t d, const double *x, double p) {
  double sum = 0;
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j) {
      double s = 0;
      for (size_t c = 0; c < d; ++c) s += pow(x[i * d + c] - x[j * d + c], 2);
      sum += pow(sqrt(s), -p);
    }
  return pow(sum, 1 / p);
}

/* The reported criteria are those of the design written, and the start's
 * those of the random design the same seed gives without a search, both
 * against the references above. */
static void reported_criteria(void **state) {
  (void)state;
  const size_t n = 30, d = 3;
  double x[90], r[90], v;
  sfdopt_lhs *h = make(n, d);
  sfdopt_lhs_set_seed(h, 9);
  assert_int_equal(sfdopt_lhs_generate(h, x), SFDOPT_OK);
  assert_int_equal(sfdopt_lhs_result(h, SFDOPT_LHS_RESULT_MIN_DISTANCE, &v), SFDOPT_OK);
  assert_close(v, ref_min_distance(n, d, x), 1e-15, 0);
  assert_int_equal(sfdopt_lhs_result(h, SFDOPT_LHS_RESULT_PHI_P, &v), SFDOPT_OK);
  assert_close(v, ref_phi_p(n, d, x, 50), 1e-13, 0);
  assert_int_equal(sfdopt_lhs_result(h, SFDOPT_LHS_RESULT_OUTER_ITERATIONS, &v), SFDOPT_OK);
  assert_true(v == 20);
  assert_int_equal(sfdopt_lhs_result(h, SFDOPT_LHS_RESULT_EXCHANGES_TRIED, &v), SFDOPT_OK);
  /* ne = 435: J = min(435 / 5, 50) = 50, M = min(2 * 435 * 3 / 50, 100) = 52 */
  assert_true(v == 20.0 * 52 * 50);

  sfdopt_lhs *k = make(n, d);
  sfdopt_lhs_set_seed(k, 9);
  sfdopt_lhs_set(k, SFDOPT_LHS_CRITERION, SFDOPT_LHS_CRITERION_NONE);
  assert_int_equal(sfdopt_lhs_generate(k, r), SFDOPT_OK);
  assert_int_equal(sfdopt_lhs_result(h, SFDOPT_LHS_RESULT_START_MIN_DISTANCE, &v), SFDOPT_OK);
  assert_close(v, ref_min_distance(n, d, r), 1e-15, 0);
  assert_int_equal(sfdopt_lhs_result(h, SFDOPT_LHS_RESULT_START_PHI_P, &v), SFDOPT_OK);
  assert_close(v, ref_phi_p(n, d, r, 50), 1e-13, 0);
  /* without a search the design is its start */
  assert_int_equal(sfdopt_lhs_result(k, SFDOPT_LHS_RESULT_PHI_P, &v), SFDOPT_OK);
  assert_close(v, ref_phi_p(n, d, r, 50), 1e-13, 0);
  assert_int_equal(sfdopt_lhs_result(k, SFDOPT_LHS_RESULT_MIN_DISTANCE, &v), SFDOPT_OK);
  assert_close(v, ref_min_distance(n, d, r), 1e-15, 0);

  /* a failed generate leaves the design and the results of the last run */
  double before[6], after;
  for (int id = 1; id <= 6; ++id)
    assert_int_equal(sfdopt_lhs_result(h, (sfdopt_lhs_result_id)id, &before[id - 1]),
                     SFDOPT_OK);
  assert_int_equal(sfdopt_lhs_generate(h, NULL), SFDOPT_EINVAL);
  for (int id = 1; id <= 6; ++id) {
    assert_int_equal(sfdopt_lhs_result(h, (sfdopt_lhs_result_id)id, &after), SFDOPT_OK);
    assert_true(after == before[id - 1]);
  }
  /* and its message stays through later successes */
  assert_int_equal(sfdopt_lhs_generate(h, x), SFDOPT_OK);
  assert_contains(sfdopt_lhs_errmsg(h), "unit (the output design) is NULL");
  sfdopt_lhs_destroy(h);
  sfdopt_lhs_destroy(k);
}

typedef struct progress_log {
  size_t calls, stop_at, last_iter;
  double last_dmin, last_phi;
  int monotone;
  sfdopt_lhs *force; /* force-stop this handle instead of returning non-zero */
} progress_log;

static int progress(void *userdata, size_t it, double dmin, double phi) {
  progress_log *l = userdata;
  if (it != l->calls + 1 || dmin < l->last_dmin) l->monotone = 0;
  l->calls++;
  l->last_iter = it;
  l->last_dmin = dmin;
  l->last_phi = phi;
  if (l->calls == l->stop_at) {
    if (l->force) return sfdopt_lhs_force_stop(l->force);
    return 1;
  }
  return 0;
}

/* A callback returning non-zero, or calling force_stop, ends the run with
 * SFDOPT_ECANCELLED and the design kept so far written: a valid LHS whose
 * criteria are the ones the callback last saw. */
static void progress_stops(void **state) {
  (void)state;
  const size_t n = 20, d = 3;
  double x[60], v;
  for (int force = 0; force <= 1; ++force) {
    sfdopt_lhs *h = make(n, d);
    progress_log log = {0, 3, 0, 0, 0, 1, force ? h : NULL};
    assert_int_equal(sfdopt_lhs_set_progress_callback(h, progress, &log), SFDOPT_OK);
    int st = sfdopt_lhs_generate(h, x);
    assert_int_equal(st, SFDOPT_ECANCELLED);
    assert_contains(sfdopt_lhs_errmsg(h), "stopped");
    /* force_stop is seen at the next inner iteration, after the callback */
    assert_int_equal(log.calls, force ? 3 : 3);
    assert_true(log.monotone);
    assert_latin(n, d, x, 1);
    assert_int_equal(sfdopt_lhs_result(h, SFDOPT_LHS_RESULT_OUTER_ITERATIONS, &v), SFDOPT_OK);
    assert_true(v == 3);
    assert_int_equal(sfdopt_lhs_result(h, SFDOPT_LHS_RESULT_MIN_DISTANCE, &v), SFDOPT_OK);
    assert_close(v, log.last_dmin, 1e-14, 0);
    /* the next run starts with the stop request cleared */
    assert_int_equal(sfdopt_lhs_set_progress_callback(h, NULL, NULL), SFDOPT_OK);
    assert_int_equal(sfdopt_lhs_generate(h, x), SFDOPT_OK);
    sfdopt_lhs_destroy(h);
  }
}

/* The O(n) updates of phi_p against its direct evaluation: the callback's
 * best phi_p (from the updated sums) is the phi_p of the design returned,
 * for p even (integer power of s^2/D), odd (of s/d) and non-integer (pow). */
static void updates_match_direct_phi_p(void **state) {
  (void)state;
  const size_t n = 24, d = 3;
  double x[72], v;
  const double ps[] = {50, 7, 2.5};
  for (int place = 0; place <= 1; ++place)
    for (size_t k = 0; k < 3; ++k) {
      sfdopt_lhs *h = make(n, d);
      progress_log log = {0, 0, 0, 0, 0, 1, NULL};
      sfdopt_lhs_set(h, SFDOPT_LHS_CRITERION, SFDOPT_LHS_CRITERION_PHI_P);
      sfdopt_lhs_set(h, SFDOPT_LHS_PLACEMENT, place);
      sfdopt_lhs_set(h, SFDOPT_LHS_P, ps[k]);
      sfdopt_lhs_set(h, SFDOPT_LHS_OUTER_ITERATIONS, 5);
      sfdopt_lhs_set_progress_callback(h, progress, &log);
      assert_int_equal(sfdopt_lhs_generate(h, x), SFDOPT_OK);
      assert_int_equal(sfdopt_lhs_phi_p(n, d, x, ps[k], &v), SFDOPT_OK);
      assert_close(log.last_phi, v, 1e-12, 0);
      double v0;
      sfdopt_lhs_result(h, SFDOPT_LHS_RESULT_START_PHI_P, &v0);
      assert_true(v < v0);
      sfdopt_lhs_destroy(h);
    }
}

/* A CPU-time limit ends a search that would otherwise run 1e9 outer
 * iterations, normally (SFDOPT_OK). */
static void time_limit_ends_search(void **state) {
  (void)state;
  double x[40 * 3], v;
  sfdopt_lhs *h = make(40, 3);
  sfdopt_lhs_set(h, SFDOPT_LHS_OUTER_ITERATIONS, 1e9);
  sfdopt_lhs_set(h, SFDOPT_LHS_TIME_LIMIT, 0.05);
  assert_int_equal(sfdopt_lhs_generate(h, x), SFDOPT_OK);
  assert_int_equal(sfdopt_lhs_result(h, SFDOPT_LHS_RESULT_OUTER_ITERATIONS, &v), SFDOPT_OK);
  assert_true(v < 1e9);
  assert_latin(40, 3, x, 1);
  sfdopt_lhs_destroy(h);
}

#ifdef HAVE_THREAD_CPUTIME
static double thread_cpu(void) {
  struct timespec ts;
  assert_int_equal(clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts), 0);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Burns 0.4 s of its own CPU time. */
static void *spin(void *arg) {
  volatile double s = 0;
  while (thread_cpu() < 0.4)
    for (int i = 0; i < 10000; ++i) s += 1e-9;
  return arg;
}
#endif

/* The budget is the CPU time of the thread running the search: another
 * thread burning CPU alongside does not use it up. With the process's CPU
 * time (clock()) the search would stop once both threads together had used
 * it, after about half of it on two cores. */
static void time_limit_is_per_thread(void **state) {
  (void)state;
#ifdef HAVE_THREAD_CPUTIME
  double x[40 * 3];
  sfdopt_lhs *h = make(40, 3);
  sfdopt_lhs_set(h, SFDOPT_LHS_OUTER_ITERATIONS, 1e9);
  sfdopt_lhs_set(h, SFDOPT_LHS_TIME_LIMIT, 0.15);
  pthread_t other;
  assert_int_equal(pthread_create(&other, NULL, spin, NULL), 0);
  const double t0 = thread_cpu();
  assert_int_equal(sfdopt_lhs_generate(h, x), SFDOPT_OK);
  const double used = thread_cpu() - t0;
  assert_int_equal(pthread_join(other, NULL), 0);
  print_message("search used %.3f s of this thread's CPU (limit 0.15 s)\n", used);
  assert_true(used >= 0.15);
  assert_latin(40, 3, x, 1);
  sfdopt_lhs_destroy(h);
#else
  print_message("no CLOCK_THREAD_CPUTIME_ID, skipped\n");
#endif
}

/* J = 1e6 candidates per inner iteration (n = 1500: 1.1e6 pairs): drawing
 * them distinct is O(J) and the budget is checked inside the iteration, so a
 * 0.05 s limit ends the search within its first inner iteration, with fewer
 * than J exchanges tried (drawing them by comparing each with all before it,
 * 5e11 comparisons, took hours). */
static void time_limit_inside_large_inner_iteration(void **state) {
  (void)state;
  const size_t n = 1500, d = 2;
  double *x = malloc(n * d * sizeof *x), v;
  sfdopt_lhs *h = make(n, d);
  sfdopt_lhs_set(h, SFDOPT_LHS_CANDIDATES, 1e6);
  sfdopt_lhs_set(h, SFDOPT_LHS_TIME_LIMIT, 0.05);
  assert_int_equal(sfdopt_lhs_generate(h, x), SFDOPT_OK);
  assert_int_equal(sfdopt_lhs_result(h, SFDOPT_LHS_RESULT_EXCHANGES_TRIED, &v), SFDOPT_OK);
  print_message("%.0f exchanges tried before the limit\n", v);
  assert_true(v > 0 && v < 1e6);
  assert_int_equal(sfdopt_lhs_result(h, SFDOPT_LHS_RESULT_OUTER_ITERATIONS, &v), SFDOPT_OK);
  assert_true(v == 1);
  assert_latin(n, d, x, 1);
  free(x);
  sfdopt_lhs_destroy(h);
}

/* J is capped at the number of pairs ne = n (n - 1) / 2: with n = 5 (ne =
 * 10) a request of 1e6 tries all 10 in each of M = min(2 ne d / J, 100) = 4
 * inner iterations (d = 2). */
static void candidates_capped_at_pairs(void **state) {
  (void)state;
  double x[10], v;
  sfdopt_lhs *h = make(5, 2);
  sfdopt_lhs_set(h, SFDOPT_LHS_CANDIDATES, 1e6);
  sfdopt_lhs_set(h, SFDOPT_LHS_OUTER_ITERATIONS, 3);
  assert_int_equal(sfdopt_lhs_generate(h, x), SFDOPT_OK);
  assert_int_equal(sfdopt_lhs_result(h, SFDOPT_LHS_RESULT_EXCHANGES_TRIED, &v), SFDOPT_OK);
  assert_true(v == 3.0 * 4 * 10);
  assert_latin(5, 2, x, 1);
  sfdopt_lhs_destroy(h);
}

/* force_stop from a signal handler (as for Ctrl-C): the handler only sets
 * the handle's sig_atomic_t flag; the search returns SFDOPT_ECANCELLED. */
static sfdopt_lhs *signalled;

static void on_signal(int sig) {
  (void)sig;
  sfdopt_lhs_force_stop(signalled);
}

static int raise_at_2(void *userdata, size_t it, double dmin, double phi) {
  (void)userdata, (void)dmin, (void)phi;
  if (it == 2) raise(SIGINT);
  return 0;
}

static void force_stop_from_signal_handler(void **state) {
  (void)state;
  double x[20 * 3], v;
  signalled = make(20, 3);
  void (*old)(int) = signal(SIGINT, on_signal);
  assert_true(old != SIG_ERR);
  sfdopt_lhs_set_progress_callback(signalled, raise_at_2, NULL);
  assert_int_equal(sfdopt_lhs_generate(signalled, x), SFDOPT_ECANCELLED);
  signal(SIGINT, old);
  assert_contains(sfdopt_lhs_errmsg(signalled), "stopped after 2 outer iterations");
  assert_int_equal(sfdopt_lhs_result(signalled, SFDOPT_LHS_RESULT_OUTER_ITERATIONS, &v),
                   SFDOPT_OK);
  assert_true(v == 2);
  assert_latin(20, 3, x, 1);
  sfdopt_lhs_destroy(signalled);
  signalled = NULL;
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(defaults_and_bounds),
      cmocka_unit_test(bad_create),
      cmocka_unit_test(bad_options_rejected),
      cmocka_unit_test(bad_bounds_rejected),
      cmocka_unit_test(null_pointers_and_no_results),
      cmocka_unit_test(latin_property_all_options),
      cmocka_unit_test(same_seed_same_bytes),
      cmocka_unit_test(scaling_at_cell_centres),
      cmocka_unit_test(reported_criteria),
      cmocka_unit_test(progress_stops),
      cmocka_unit_test(updates_match_direct_phi_p),
      cmocka_unit_test(time_limit_ends_search),
      cmocka_unit_test(time_limit_is_per_thread),
      cmocka_unit_test(time_limit_inside_large_inner_iteration),
      cmocka_unit_test(candidates_capped_at_pairs),
      cmocka_unit_test(force_stop_from_signal_handler),
  };
  return cmocka_run_group_tests_name("sfdopt_lhs", tests, NULL, NULL);
}
