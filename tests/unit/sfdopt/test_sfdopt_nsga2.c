/* NSGA-II: convergence on problems with known fronts (ZDT1 against the
 * issue's bar from pagmo2; the constrained TNK and CTP1 against their exact
 * fronts), reproducibility, callbacks, results and bad input. */
#include <signal.h>
#include <stdlib.h>

#include "rotorsfd/sfdopt/pareto.h"
#include "test_sfdopt_nsga2_util.h"

/* The settings (N 100, 250 generations, defaults pc 0.9, eta_c 20,
 * pm 1/n, eta_m 20) on ZDT1: pagmo2's nsga2 reaches a median 0.992 of the
 * exact hypervolume; the bar is within 0.5% of that. */
static void zdt1_reaches_pagmo_quality(void **state) {
  (void)state;
  const moo_problem *p = &moo_problems[0];
  const double ref[] = {1.1, 1.1};
  for (uint64_t seed = 1; seed <= 2; ++seed) {
    sfdopt_nsga2 *h = nsga2_make(p, 250, seed);
    assert_int_equal(sfdopt_nsga2_run(h), SFDOPT_OK);
    assert_int_equal(sfdopt_nsga2_population_count(h), 100);
    assert_true(sfdopt_nsga2_evaluation_count(h) == 100 * 251);
    double hv;
    assert_int_equal(sfdopt_pareto_hypervolume(sfdopt_nsga2_population_f(h), 100, 2, ref, &hv),
                     SFDOPT_OK);
    assert_true(hv / p->front_hv() >= 0.992 * 0.995);
    sfdopt_nsga2_destroy(h);
  }
}

/* Constrained problems: every first-front point feasible, and the front
 * within one point spacing (IGD < 0.01, the mean gap between 100 points on
 * fronts of length ~1.1-1.5 being 0.011-0.015) of the exact one. */
static void constrained_fronts_reached(void **state) {
  (void)state;
  static double R[2 * 1000];
  for (int k = 6; k < 8; ++k) {
    const moo_problem *p = &moo_problems[k];
    size_t nr = p->front(1000, R);
    assert_true(nr > 100);
    for (uint64_t seed = 1; seed <= 3; ++seed) {
      sfdopt_nsga2 *h = nsga2_make(p, 200, seed);
      assert_int_equal(sfdopt_nsga2_run(h), SFDOPT_OK);
      size_t nf = sfdopt_nsga2_front_count(h);
      const size_t *fi = sfdopt_nsga2_front(h);
      const double *F = sfdopt_nsga2_population_f(h), *G = sfdopt_nsga2_population_g(h);
      const int *rank = sfdopt_nsga2_population_rank(h);
      double FF[2 * 100], igd;
      assert_true(nf >= 50 && nf <= 100);
      for (size_t i = 0; i < nf; ++i) {
        assert_int_equal(rank[fi[i]], 0);
        assert_true(G[2 * fi[i]] <= 0 && G[2 * fi[i] + 1] <= 0);
        FF[2 * i] = F[2 * fi[i]];
        FF[2 * i + 1] = F[2 * fi[i] + 1];
      }
      assert_int_equal(sfdopt_pareto_igd(FF, nf, R, nr, 2, &igd), SFDOPT_OK);
      if (!(igd < 0.01)) fail_msg("%s seed %d: IGD %g", p->name, (int)seed, igd);
      sfdopt_nsga2_destroy(h);
    }
  }
}

typedef struct batch_ctx {
  const moo_problem *p;
  int reverse; /* evaluate the rows last first, as a scheduler might */
  size_t calls;
} batch_ctx;

static int batch_eval(void *ud, size_t n, const double *X, double *F, double *G) {
  batch_ctx *c = ud;
  ++c->calls;
  for (size_t k = 0; k < n; ++k) {
    size_t i = c->reverse ? n - 1 - k : k;
    c->p->eval((void *)c->p, X + i * c->p->n_vars, F + i * c->p->n_objs,
               G ? G + i * c->p->n_cons : NULL);
  }
  return 0;
}

static void reproducible(void **state) {
  (void)state;
  const moo_problem *p = &moo_problems[6]; /* TNK: constraints too */
  sfdopt_nsga2 *a = nsga2_make(p, 30, 5), *b = nsga2_make(p, 30, 5), *c = nsga2_make(p, 30, 6);
  assert_int_equal(sfdopt_nsga2_run(a), SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_run(b), SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_run(c), SFDOPT_OK);
  nsga2_assert_same_results(a, b, p);
  assert_true(memcmp(sfdopt_nsga2_population_x(a), sfdopt_nsga2_population_x(c),
                     200 * sizeof(double)) != 0);
  /* the batch callback, in either row order, gives the same bytes; one call
   * per generation */
  for (int rev = 0; rev < 2; ++rev) {
    batch_ctx ctx = {p, rev, 0};
    assert_int_equal(sfdopt_nsga2_set_batch_objective(b, batch_eval, &ctx), SFDOPT_OK);
    assert_int_equal(sfdopt_nsga2_run(b), SFDOPT_OK);
    assert_int_equal(ctx.calls, 31);
    nsga2_assert_same_results(a, b, p);
  }
  /* a clone runs to the same result and is independent of its original */
  sfdopt_nsga2 *d;
  assert_int_equal(sfdopt_nsga2_clone(a, &d), SFDOPT_OK);
  nsga2_assert_same_results(a, d, p);
  sfdopt_nsga2_destroy(a);
  assert_int_equal(sfdopt_nsga2_run(d), SFDOPT_OK);
  nsga2_assert_same_results(b, d, p);
  sfdopt_nsga2_destroy(b);
  sfdopt_nsga2_destroy(c);
  sfdopt_nsga2_destroy(d);
}

typedef struct gen_log {
  size_t calls, last_gen, stop_at;
  int front_ok;
} gen_log;

static int on_gen(void *ud, const sfdopt_nsga2 *h, size_t gen) {
  gen_log *g = ud;
  g->calls++;
  g->last_gen = gen;
  /* the view: the population's first front is its rank-0 individuals */
  const int *rank = sfdopt_nsga2_population_rank(h);
  size_t n0 = 0;
  for (size_t i = 0; i < sfdopt_nsga2_population_count(h); ++i) n0 += rank[i] == 0;
  if (n0 != sfdopt_nsga2_front_count(h)) g->front_ok = 0;
  return gen == g->stop_at;
}

static int stopping_objective(void *ud, const double *x, double *f, double *g) {
  sfdopt_nsga2 **h = ud;
  f[0] = x[0];
  f[1] = 1 - x[0];
  (void)g;
  if (x[0] > 2) sfdopt_nsga2_force_stop(*h); /* never: x in [0, 1] */
  return 0;
}

static int stop_now(void *ud, const sfdopt_nsga2 *h, size_t gen) {
  (void)gen;
  sfdopt_nsga2_force_stop(*(sfdopt_nsga2 **)ud);
  (void)h;
  return 0;
}

static void generation_callback_and_stop(void **state) {
  (void)state;
  const moo_problem *p = &moo_problems[0];
  sfdopt_nsga2 *h = nsga2_make(p, 12, 1);
  gen_log g = {0, 0, 1000, 1};
  assert_int_equal(sfdopt_nsga2_set_generation_callback(h, on_gen, &g), SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_run(h), SFDOPT_OK);
  assert_true(g.calls == 13 && g.last_gen == 12 && g.front_ok);
  /* stopping at generation 4: STOPPED, results of generation 4 readable */
  g = (gen_log){0, 0, 4, 1};
  assert_int_equal(sfdopt_nsga2_run(h), SFDOPT_ECANCELLED);
  assert_true(g.calls == 5 && g.front_ok);
  assert_true(sfdopt_nsga2_evaluation_count(h) == 500);
  assert_int_equal(sfdopt_nsga2_population_count(h), 100);
  const size_t *fi = sfdopt_nsga2_front(h);
  assert_true(sfdopt_nsga2_front_count(h) > 0 && sfdopt_nsga2_population_rank(h)[fi[0]] == 0);
  sfdopt_nsga2_destroy(h);
  /* force_stop from a callback: stops at the next boundary */
  double lo[] = {0}, hi[] = {1};
  assert_int_equal(sfdopt_nsga2_create(&h, 1, 2, 0), SFDOPT_OK);
  sfdopt_nsga2_set_bounds(h, lo, hi);
  sfdopt_nsga2_set_objective(h, stopping_objective, &h);
  sfdopt_nsga2_set_generation_callback(h, stop_now, &h);
  assert_int_equal(sfdopt_nsga2_run(h), SFDOPT_ECANCELLED);
  assert_true(sfdopt_nsga2_evaluation_count(h) == 100);
  sfdopt_nsga2_destroy(h);
}

static void initial_population_used(void **state) {
  (void)state;
  const moo_problem *p = &moo_problems[7];
  sfdopt_nsga2 *h = nsga2_make(p, 0, 1);
  const double X0[] = {0.25, 0, 0.75, 0.5};
  assert_int_equal(sfdopt_nsga2_set_initial_population(h, 2, X0), SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_run(h), SFDOPT_OK);
  assert_memory_equal(sfdopt_nsga2_population_x(h), X0, sizeof X0);
  /* CTP1 at (0.25, 0): f = (0.25, exp(-0.25)), feasible */
  assert_close(sfdopt_nsga2_population_f(h)[1], exp(-0.25), 1e-15, 0);
  const double out[] = {0.25, 1.5};
  assert_int_equal(sfdopt_nsga2_set_initial_population(h, 1, out), SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_run(h), SFDOPT_EINVAL);
  assert_contains(sfdopt_nsga2_errmsg(h), "x[1] = 1.5");
  /* the failed run left the previous result */
  assert_memory_equal(sfdopt_nsga2_population_x(h), X0, sizeof X0);
  sfdopt_nsga2_destroy(h);
}

static int nan_objective(void *ud, const double *x, double *f, double *g) {
  (void)g;
  (void)ud;
  f[0] = x[0];
  f[1] = x[0] > 0.5 ? NAN : 1 - x[0];
  return 0;
}
static int failing_objective(void *ud, const double *x, double *f, double *g) {
  (void)x;
  (void)g;
  (void)ud;
  f[0] = f[1] = 0;
  return 7;
}

static void bad_input(void **state) {
  (void)state;
  sfdopt_nsga2 *h = (sfdopt_nsga2 *)&h;
  assert_int_equal(sfdopt_nsga2_create(&h, 0, 2, 0), SFDOPT_EINVAL);
  assert_null(h);
  assert_int_equal(sfdopt_nsga2_create(&h, 2, 0, 0), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_nsga2_create(NULL, 2, 2, 0), SFDOPT_EINVAL);
  sfdopt_nsga2_destroy(NULL);
  assert_int_equal(sfdopt_nsga2_create(&h, 2, 2, 0), SFDOPT_OK);
  assert_null(sfdopt_nsga2_population_f(h));
  assert_int_equal(sfdopt_nsga2_population_count(h), 0);
  /* options: rejected values name the option and leave it unchanged */
  const struct {
    sfdopt_nsga2_param p;
    double v;
    const char *name;
  } bad[] = {{SFDOPT_NSGA2_POPULATION, 0, "SFDOPT_NSGA2_POPULATION"},
             {SFDOPT_NSGA2_POPULATION, 2, "SFDOPT_NSGA2_POPULATION"},
             {SFDOPT_NSGA2_POPULATION, 101, "odd"},
             {SFDOPT_NSGA2_POPULATION, NAN, "NaN"},
             {SFDOPT_NSGA2_GENERATIONS, 2.5, "SFDOPT_NSGA2_GENERATIONS"},
             {SFDOPT_NSGA2_CROSSOVER_PROB, 1.5, "SFDOPT_NSGA2_CROSSOVER_PROB"},
             {SFDOPT_NSGA2_ETA_C, -1, "SFDOPT_NSGA2_ETA_C"},
             {SFDOPT_NSGA2_MUTATION_PROB, -0.5, "SFDOPT_NSGA2_MUTATION_PROB"},
             {SFDOPT_NSGA2_ETA_M, INFINITY, "SFDOPT_NSGA2_ETA_M"}};
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
    double before, after;
    assert_int_equal(sfdopt_nsga2_get(h, bad[i].p, &before), SFDOPT_OK);
    assert_int_equal(sfdopt_nsga2_set(h, bad[i].p, bad[i].v), SFDOPT_EINVAL);
    assert_contains(sfdopt_nsga2_errmsg(h), bad[i].name);
    assert_int_equal(sfdopt_nsga2_get(h, bad[i].p, &after), SFDOPT_OK);
    assert_true(before == after);
  }
  assert_int_equal(sfdopt_nsga2_set(h, (sfdopt_nsga2_param)99, 1), SFDOPT_EINVAL);
  double lo, hi, v;
  assert_int_equal(sfdopt_nsga2_param_bounds(SFDOPT_NSGA2_POPULATION, &lo, &hi), SFDOPT_OK);
  assert_true(lo == 4);
  assert_int_equal(sfdopt_nsga2_get(h, SFDOPT_NSGA2_MUTATION_PROB, &v), SFDOPT_OK);
  assert_true(v == -1);
  /* bounds: crossed or non-finite, named by index */
  const double l1[] = {0, 1}, h1[] = {1, 0}, h2[] = {1, NAN};
  assert_int_equal(sfdopt_nsga2_set_bounds(h, l1, h1), SFDOPT_EINVAL);
  assert_contains(sfdopt_nsga2_errmsg(h), "x[1]");
  assert_contains(sfdopt_nsga2_errmsg(h), "crossed");
  assert_int_equal(sfdopt_nsga2_set_bounds(h, l1, h2), SFDOPT_EINVAL);
  assert_contains(sfdopt_nsga2_errmsg(h), "not finite");
  /* a run needs bounds and an objective */
  sfdopt_nsga2_set_objective(h, nan_objective, NULL);
  assert_int_equal(sfdopt_nsga2_run(h), SFDOPT_EINVAL);
  assert_contains(sfdopt_nsga2_errmsg(h), "bounds");
  const double l0[] = {0, 0}, u0[] = {1, 1};
  assert_int_equal(sfdopt_nsga2_set_bounds(h, l0, u0), SFDOPT_OK);
  sfdopt_nsga2_set_objective(h, NULL, NULL);
  assert_int_equal(sfdopt_nsga2_run(h), SFDOPT_EINVAL);
  assert_contains(sfdopt_nsga2_errmsg(h), "objective");
  /* NaN from the callback: a status and a message, no result */
  sfdopt_nsga2_set_objective(h, nan_objective, NULL);
  assert_int_equal(sfdopt_nsga2_run(h), SFDOPT_ENONFINITE);
  assert_contains(sfdopt_nsga2_errmsg(h), "f[1] = nan");
  assert_int_equal(sfdopt_nsga2_population_count(h), 0);
  sfdopt_nsga2_set_objective(h, failing_objective, NULL);
  assert_int_equal(sfdopt_nsga2_run(h), SFDOPT_ECALLBACK);
  assert_contains(sfdopt_nsga2_errmsg(h), "returned 7");
  /* too large an initial population, a NaN in one */
  const double X[] = {0, 0, NAN, 0};
  assert_int_equal(sfdopt_nsga2_set_initial_population(h, 2, X), SFDOPT_EINVAL);
  assert_contains(sfdopt_nsga2_errmsg(h), "row 1, x[0]");
  static double big[2 * 102];
  assert_int_equal(sfdopt_nsga2_set_initial_population(h, 102, big), SFDOPT_OK);
  sfdopt_nsga2_set_objective(h, nan_objective, NULL);
  assert_int_equal(sfdopt_nsga2_run(h), SFDOPT_EINVAL);
  assert_contains(sfdopt_nsga2_errmsg(h), "102 rows");
  sfdopt_nsga2_destroy(h);
}

/* ZDT1 that counts its calls and returns NaN at call nan_at (0: never). */
typedef struct count_ctx {
  size_t calls, nan_at;
} count_ctx;

static int counting_zdt1(void *ud, const double *x, double *f, double *g) {
  count_ctx *c = ud;
  moo_problems[0].eval((void *)&moo_problems[0], x, f, g);
  if (++c->calls == c->nan_at) f[0] = NAN;
  return 0;
}

/* A failed run leaves results that belong together: the population, front
 * and evaluation count of the previous run (failure in generation 0) or of
 * generation t - 1 (failure in generation t), byte for byte those of a run
 * that ends there. */
static void failed_run_keeps_consistent_results(void **state) {
  (void)state;
  const moo_problem *p = &moo_problems[0];
  count_ctx c = {0, 0};
  sfdopt_nsga2 *h = nsga2_make(p, 3, 1), *ref = nsga2_make(p, 3, 1);
  assert_int_equal(sfdopt_nsga2_set_objective(h, counting_zdt1, &c), SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_run(ref), SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_run(h), SFDOPT_OK);
  assert_true(sfdopt_nsga2_evaluation_count(h) == 400);
  /* NaN at call 7 of generation 0: the previous run's results and count */
  c = (count_ctx){0, 7};
  assert_int_equal(sfdopt_nsga2_run(h), SFDOPT_ENONFINITE);
  assert_contains(sfdopt_nsga2_errmsg(h), "generation 0");
  assert_true(sfdopt_nsga2_evaluation_count(h) == 400);
  nsga2_assert_same_results(h, ref, p);
  /* NaN at call 5 of generation 3 of 5: generation 2's results, 300
   * evaluations, the same bytes as a 2-generation run */
  assert_int_equal(sfdopt_nsga2_set(h, SFDOPT_NSGA2_GENERATIONS, 5), SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_set(ref, SFDOPT_NSGA2_GENERATIONS, 2), SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_run(ref), SFDOPT_OK);
  c = (count_ctx){0, 305};
  assert_int_equal(sfdopt_nsga2_run(h), SFDOPT_ENONFINITE);
  assert_contains(sfdopt_nsga2_errmsg(h), "generation 3");
  assert_true(sfdopt_nsga2_evaluation_count(h) == 300);
  nsga2_assert_same_results(h, ref, p);
  sfdopt_nsga2_destroy(h);
  sfdopt_nsga2_destroy(ref);
}

static int stop_in_objective(void *ud, const double *x, double *f, double *g) {
  sfdopt_nsga2 *h = *(sfdopt_nsga2 **)ud;
  f[0] = x[0];
  f[1] = 1 - x[0];
  (void)g;
  return sfdopt_nsga2_force_stop(h);
}

static int stop_at_gen_1(void *ud, const sfdopt_nsga2 *h, size_t gen) {
  (void)ud;
  (void)h;
  return gen == 1;
}

/* errmsg is the last failed call's message, stops included; a successful
 * call (a run too) leaves it. */
static void errmsg_policy(void **state) {
  (void)state;
  sfdopt_nsga2 *h = nsga2_make(&moo_problems[0], 2, 1);
  assert_string_equal(sfdopt_nsga2_errmsg(h), "");
  assert_int_equal(sfdopt_nsga2_set(h, SFDOPT_NSGA2_ETA_C, -1), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_nsga2_run(h), SFDOPT_OK);
  assert_contains(sfdopt_nsga2_errmsg(h), "SFDOPT_NSGA2_ETA_C");
  assert_int_equal(sfdopt_nsga2_set_generation_callback(h, stop_at_gen_1, NULL), SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_run(h), SFDOPT_ECANCELLED);
  assert_contains(sfdopt_nsga2_errmsg(h), "stopped by the generation callback after generation 1");
  assert_true(sfdopt_nsga2_evaluation_count(h) == 200);
  sfdopt_nsga2_destroy(h);
  /* force_stop from the objective: stops before the next evaluation */
  double lo[] = {0}, hi[] = {1};
  assert_int_equal(sfdopt_nsga2_create(&h, 1, 2, 0), SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_set_bounds(h, lo, hi), SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_set_objective(h, stop_in_objective, &h), SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_run(h), SFDOPT_ECANCELLED);
  assert_contains(sfdopt_nsga2_errmsg(h), "sfdopt_nsga2_force_stop during generation 0");
  assert_int_equal(sfdopt_nsga2_population_count(h), 0);
  assert_true(sfdopt_nsga2_evaluation_count(h) == 0);
  sfdopt_nsga2_destroy(h);
}

static sfdopt_nsga2 *signalled;
static volatile sig_atomic_t signal_calls;

static void on_sigusr1(int sig) {
  (void)sig;
  sfdopt_nsga2_force_stop(signalled);
}

static int raising_objective(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  (void)g;
  f[0] = x[0];
  f[1] = 1 - x[0];
  if (++signal_calls == 150) raise(SIGUSR1);
  return 0;
}

/* force_stop from a signal handler (as on Ctrl-C): the run stops at the
 * next evaluation with generation 0 as its result. */
static void force_stop_from_signal_handler(void **state) {
  (void)state;
  double lo[] = {0}, hi[] = {1};
  assert_int_equal(sfdopt_nsga2_create(&signalled, 1, 2, 0), SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_set_bounds(signalled, lo, hi), SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_set_objective(signalled, raising_objective, NULL), SFDOPT_OK);
  void (*old)(int) = signal(SIGUSR1, on_sigusr1);
  assert_true(old != SIG_ERR);
  signal_calls = 0;
  assert_int_equal(sfdopt_nsga2_run(signalled), SFDOPT_ECANCELLED);
  signal(SIGUSR1, old);
  assert_int_equal(signal_calls, 150);
  assert_int_equal(sfdopt_nsga2_population_count(signalled), 100);
  assert_true(sfdopt_nsga2_evaluation_count(signalled) == 100);
  sfdopt_nsga2_destroy(signalled);
}

static void seed_get_and_default(void **state) {
  (void)state;
  sfdopt_nsga2 *h;
  uint64_t seed = 7;
  assert_int_equal(sfdopt_nsga2_create(&h, 1, 1, 0), SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_get_seed(h, &seed), SFDOPT_OK);
  assert_true(seed == 0);
  assert_int_equal(sfdopt_nsga2_set_seed(h, UINT64_MAX), SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_get_seed(h, &seed), SFDOPT_OK);
  assert_true(seed == UINT64_MAX);
  assert_int_equal(sfdopt_nsga2_get_seed(h, NULL), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_nsga2_get_seed(NULL, &seed), SFDOPT_EINVAL);
  sfdopt_nsga2_destroy(h);
}

/* What param_bounds reports is what set accepts at the ends (the header
 * states the two extra rules: an even population, mutation -1 or [0, 1]). */
static void param_bounds_ends_accepted(void **state) {
  (void)state;
  sfdopt_nsga2 *h;
  assert_int_equal(sfdopt_nsga2_create(&h, 3, 2, 0), SFDOPT_OK);
  for (int p = SFDOPT_NSGA2_POPULATION; p <= SFDOPT_NSGA2_ETA_M; ++p) {
    double lo, hi;
    assert_int_equal(sfdopt_nsga2_param_bounds((sfdopt_nsga2_param)p, &lo, &hi), SFDOPT_OK);
    assert_int_equal(sfdopt_nsga2_set(h, (sfdopt_nsga2_param)p, lo), SFDOPT_OK);
    assert_int_equal(sfdopt_nsga2_set(h, (sfdopt_nsga2_param)p, hi), SFDOPT_OK);
  }
  double lo, hi;
  assert_int_equal(sfdopt_nsga2_param_bounds(SFDOPT_NSGA2_POPULATION, &lo, &hi), SFDOPT_OK);
  assert_true(lo == 4 && hi == 1e5);
  assert_int_equal(sfdopt_nsga2_set(h, SFDOPT_NSGA2_POPULATION, 1e5 + 2), SFDOPT_EINVAL);
  assert_int_equal(sfdopt_nsga2_set(h, SFDOPT_NSGA2_POPULATION, 7), SFDOPT_EINVAL);
  assert_contains(sfdopt_nsga2_errmsg(h), "must be even");
  assert_int_equal(sfdopt_nsga2_set(h, SFDOPT_NSGA2_MUTATION_PROB, -1e-9), SFDOPT_EINVAL);
  assert_contains(sfdopt_nsga2_errmsg(h), "nor -1");
  sfdopt_nsga2_destroy(h);
}

static int huge_violation(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  f[0] = x[0];
  f[1] = 1 - x[0];
  g[0] = g[1] = 1e308; /* finite, but their sum is not */
  return 0;
}

/* A violation sum overflowing from finite g_j is SFDOPT_ENONFINITE with a
 * message (it used to reach the ranking as an infinite violation, EINVAL
 * without one). */
static void violation_overflow(void **state) {
  (void)state;
  sfdopt_nsga2 *h;
  double lo[] = {0}, hi[] = {1};
  assert_int_equal(sfdopt_nsga2_create(&h, 1, 2, 2), SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_set_bounds(h, lo, hi), SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_set_objective(h, huge_violation, NULL), SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_run(h), SFDOPT_ENONFINITE);
  assert_contains(sfdopt_nsga2_errmsg(h), "violation of individual 0 of generation 0 overflows");
  sfdopt_nsga2_destroy(h);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(zdt1_reaches_pagmo_quality),
      cmocka_unit_test(constrained_fronts_reached),
      cmocka_unit_test(reproducible),
      cmocka_unit_test(generation_callback_and_stop),
      cmocka_unit_test(initial_population_used),
      cmocka_unit_test(bad_input),
      cmocka_unit_test(failed_run_keeps_consistent_results),
      cmocka_unit_test(errmsg_policy),
      cmocka_unit_test(force_stop_from_signal_handler),
      cmocka_unit_test(seed_get_and_default),
      cmocka_unit_test(param_bounds_ends_accepted),
      cmocka_unit_test(violation_overflow),
  };
  return cmocka_run_group_tests_name("sfdopt_nsga2", tests, NULL, NULL);
}
