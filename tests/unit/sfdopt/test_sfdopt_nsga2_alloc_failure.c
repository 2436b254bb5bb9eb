/* NSGA-II when memory runs out. This executable defines malloc and calloc
 * (test_alloc_failure.h), which take precedence over the C library's for
 * libsfdopt too: the k-th allocation after arming fails; every k is tried in
 * turn. Each failure must return SFDOPT_ENOMEM with a message, and
 * a run must leave results that belong to one complete generation: byte
 * for byte those of a same-seed run that ends at the last generation the
 * failed run completed (or the previous run's, for a failure in generation
 * 0). Elsewhere (no glibc, or clang) the tests say so and pass. */
#include <stdlib.h>

#include "test_alloc_failure.h"
#include "test_sfdopt_nsga2_util.h"

/* ---- tests --------------------------------------------------------------- */

enum { N = 12, GENS = 3 };

/* p with a small population, gens generations, seed 3. */
static sfdopt_nsga2 *make(const moo_problem *p, int gens) {
  sfdopt_nsga2 *h = nsga2_make(p, gens, 3);
  assert_int_equal(sfdopt_nsga2_set(h, SFDOPT_NSGA2_POPULATION, N), SFDOPT_OK);
  return h;
}

static int note_generation(void *ud, const sfdopt_nsga2 *h, size_t gen) {
  (void)h;
  *(long *)ud = (long)gen;
  return 0;
}

/* Each allocation of a run (TNK: constraints, so every array is there)
 * fails in turn, up to the first k at which the run succeeds. */
static void run_allocation_failures(void **state) {
  (void)state;
  SKIP_WITHOUT_INJECTION();
  const moo_problem *p = &moo_problems[6];
  sfdopt_nsga2 *ref[GENS + 1];
  for (int g = 0; g <= GENS; ++g) {
    ref[g] = make(p, g);
    assert_int_equal(sfdopt_nsga2_run(ref[g]), SFDOPT_OK);
  }
  sfdopt_nsga2 *h = make(p, GENS);
  long last_gen = -1;
  assert_int_equal(sfdopt_nsga2_set_generation_callback(h, note_generation, &last_gen),
                   SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_run(h), SFDOPT_OK); /* the previous results */
  int failures = 0, failures_after_gen0 = 0;
  for (long k = 1;; ++k) {
    last_gen = -1;
    arm(k);
    int st = sfdopt_nsga2_run(h);
    long made = disarm();
    if (st == SFDOPT_OK) {
      assert_true(made < k);
      break;
    }
    assert_int_equal(st, SFDOPT_ENOMEM);
    assert_contains(sfdopt_nsga2_errmsg(h), "sfdopt_nsga2_run: out of memory");
    /* generation 0 failed: the previous run (GENS generations) stays */
    nsga2_assert_same_results(h, ref[last_gen < 0 ? GENS : last_gen], p);
    ++failures;
    failures_after_gen0 += last_gen >= 0;
  }
  /* the sweep reached allocations inside the generations */
  assert_true(failures > 10 && failures_after_gen0 >= GENS);
  sfdopt_nsga2_destroy(h);
  for (int g = 0; g <= GENS; ++g) sfdopt_nsga2_destroy(ref[g]);
}

/* Setters, create and clone: ENOMEM with a message (setters), the handle
 * unchanged. */
static void setter_allocation_failures(void **state) {
  (void)state;
  SKIP_WITHOUT_INJECTION();
  const moo_problem *p = &moo_problems[0];
  sfdopt_nsga2 *h = make(p, 1), *ref = make(p, 1), *c = (sfdopt_nsga2 *)&c;
  double lo[30] = {0}, hi[30];
  for (int i = 0; i < 30; ++i) hi[i] = 0.5;
  for (long k = 1; k <= 2; ++k) {
    arm(k);
    assert_int_equal(sfdopt_nsga2_set_bounds(h, lo, hi), SFDOPT_ENOMEM);
    disarm();
    assert_contains(sfdopt_nsga2_errmsg(h), "sfdopt_nsga2_set_bounds: out of memory");
  }
  const double X0[30] = {0.5};
  arm(1);
  assert_int_equal(sfdopt_nsga2_set_initial_population(h, 1, X0), SFDOPT_ENOMEM);
  disarm();
  assert_contains(sfdopt_nsga2_errmsg(h), "sfdopt_nsga2_set_initial_population: out of memory");
  /* neither the bounds nor the initial population changed */
  assert_int_equal(sfdopt_nsga2_run(h), SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_run(ref), SFDOPT_OK);
  nsga2_assert_same_results(h, ref, p);
  /* create: *out NULL */
  arm(1);
  assert_int_equal(sfdopt_nsga2_create(&c, 2, 2, 0), SFDOPT_ENOMEM);
  disarm();
  assert_null(c);
  /* clone: every allocation in turn (the sanitizer build checks the partial
   * copies are freed) */
  for (long k = 1;; ++k) {
    arm(k);
    int st = sfdopt_nsga2_clone(h, &c);
    disarm();
    if (st == SFDOPT_OK) break;
    assert_int_equal(st, SFDOPT_ENOMEM);
    assert_null(c);
  }
  nsga2_assert_same_results(c, ref, p);
  sfdopt_nsga2_destroy(c);
  sfdopt_nsga2_destroy(h);
  sfdopt_nsga2_destroy(ref);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(run_allocation_failures),
      cmocka_unit_test(setter_allocation_failures),
  };
  return cmocka_run_group_tests_name("sfdopt_nsga2_alloc_failure", tests, NULL, NULL);
}
