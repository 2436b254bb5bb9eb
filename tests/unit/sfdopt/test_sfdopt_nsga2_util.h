/* Shared by the NSGA-II tests: a handle set up for a test problem, and a
 * byte-for-byte comparison of two handles' results. */
#ifndef TEST_SFDOPT_NSGA2_UTIL_H
#define TEST_SFDOPT_NSGA2_UTIL_H

#include "moo_problems.h"
#include "rotorsfd/sfdopt/nsga2.h"
#include "test_util.h"

/* p's bounds and objective, gens generations, seed; the other options at
 * their defaults. */
static inline sfdopt_nsga2 *nsga2_make(const moo_problem *p, int gens, uint64_t seed) {
  sfdopt_nsga2 *h;
  double lo[32], hi[32];
  assert_int_equal(sfdopt_nsga2_create(&h, p->n_vars, p->n_objs, p->n_cons), SFDOPT_OK);
  moo_bounds(p, lo, hi);
  assert_int_equal(sfdopt_nsga2_set_bounds(h, lo, hi), SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_set_objective(h, p->eval, (void *)p), SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_set(h, SFDOPT_NSGA2_GENERATIONS, gens), SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_set_seed(h, seed), SFDOPT_OK);
  return h;
}

/* Every result of a and b (problem p) is the same bytes: population,
 * ranks, crowding, front and evaluation count. */
static inline void nsga2_assert_same_results(const sfdopt_nsga2 *a, const sfdopt_nsga2 *b,
                                             const moo_problem *p) {
  size_t n = sfdopt_nsga2_population_count(a);
  assert_int_equal(n, sfdopt_nsga2_population_count(b));
  assert_true(sfdopt_nsga2_evaluation_count(a) == sfdopt_nsga2_evaluation_count(b));
  assert_memory_equal(sfdopt_nsga2_population_x(a), sfdopt_nsga2_population_x(b),
                      n * p->n_vars * sizeof(double));
  assert_memory_equal(sfdopt_nsga2_population_f(a), sfdopt_nsga2_population_f(b),
                      n * p->n_objs * sizeof(double));
  if (p->n_cons)
    assert_memory_equal(sfdopt_nsga2_population_g(a), sfdopt_nsga2_population_g(b),
                        n * p->n_cons * sizeof(double));
  assert_memory_equal(sfdopt_nsga2_population_rank(a), sfdopt_nsga2_population_rank(b),
                      n * sizeof(int));
  assert_memory_equal(sfdopt_nsga2_population_crowding(a), sfdopt_nsga2_population_crowding(b),
                      n * sizeof(double));
  assert_int_equal(sfdopt_nsga2_front_count(a), sfdopt_nsga2_front_count(b));
  assert_memory_equal(sfdopt_nsga2_front(a), sfdopt_nsga2_front(b),
                      sfdopt_nsga2_front_count(a) * sizeof(size_t));
}

#endif
