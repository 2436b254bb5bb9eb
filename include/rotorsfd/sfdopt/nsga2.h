/* libsfdopt — NSGA-II, the elitist non-dominated sorting genetic algorithm
 * of Deb, Pratap, Agarwal & Meyarivan (IEEE TEC 6(2), 2002), real-coded with
 * bounded SBX crossover (Deb & Agrawal 1995) and polynomial mutation, and
 * Deb's constrained domination for inequality constraints.
 *
 * All objectives are minimised. Constraints are g_j(x) <= 0 (feasible);
 * an individual's violation is sum_j max(0, g_j(x)).
 *
 *     sfdopt_nsga2 *h;
 *     sfdopt_nsga2_create(&h, n_vars, n_objs, n_constraints);
 *     sfdopt_nsga2_set_bounds(h, lo, hi);
 *     sfdopt_nsga2_set_objective(h, my_fn, my_data);
 *     sfdopt_nsga2_set(h, SFDOPT_NSGA2_GENERATIONS, 250);
 *     sfdopt_nsga2_set_seed(h, 42);
 *     int st = sfdopt_nsga2_run(h);    // 0, SFDOPT_ECANCELLED, or an error
 *     const double *F = sfdopt_nsga2_population_f(h);  // rows of n_objs
 *
 * Same seed and options give bit-identical results, whichever objective
 * callback (per individual or batch) evaluates them and in whatever order a
 * batch callback evaluates its rows: every random number of a generation is
 * drawn before its offspring are evaluated. A handle is used by one thread
 * at a time (clone it for another); sfdopt_nsga2_force_stop may also be
 * called from the run's own callbacks or from a signal handler. */
#ifndef SFDOPT_NSGA2_H
#define SFDOPT_NSGA2_H

#include <stddef.h>
#include <stdint.h>

#include "rotorsfd/sfdopt/export.h"
#include "rotorsfd/sfdopt/status.h"

SFDOPT_EXTERN_C_BEGIN

typedef struct sfdopt_nsga2 sfdopt_nsga2;

/* Options (values stable). Each option's default is the last
 * figure of its line (docs/sfdopt-nsga2.md).
 * sfdopt_nsga2_param_bounds gives the interval [lo, hi]; two options accept
 * only part of theirs: SFDOPT_NSGA2_POPULATION must also be even, and
 * SFDOPT_NSGA2_MUTATION_PROB is either in [0, 1] or exactly the sentinel -1
 * (values in (-1, 0) are rejected). */
typedef enum sfdopt_nsga2_param {
  SFDOPT_NSGA2_POPULATION = 1,     /* population size N, even, [4, 1e5]; 100 */
  SFDOPT_NSGA2_GENERATIONS = 2,    /* generations after the initial one, [0, 1e9]; 250 */
  SFDOPT_NSGA2_CROSSOVER_PROB = 3, /* SBX probability per pair, [0, 1]; 0.9 */
  SFDOPT_NSGA2_ETA_C = 4,          /* SBX distribution index, [0, 1000]; 20 */
  SFDOPT_NSGA2_MUTATION_PROB = 5,  /* per variable, [0, 1], or -1 = 1/n_vars; -1 */
  SFDOPT_NSGA2_ETA_M = 6           /* mutation distribution index, [0, 1000]; 20 */
} sfdopt_nsga2_param;

/* One individual: f[n_objs] and g[n_constraints] (g is NULL when there are
 * no constraints). Return 0, or non-zero to stop the run (SFDOPT_ECALLBACK). */
typedef int (*sfdopt_nsga2_objective_fn)(void *userdata, const double *x, double *f,
                                         double *g);
/* n individuals at once, row-major: X is n x n_vars, F n x n_objs, G
 * n x n_constraints (NULL without constraints). The rows are independent,
 * so they may be evaluated in parallel (threads, MPI). */
typedef int (*sfdopt_nsga2_batch_fn)(void *userdata, size_t n, const double *X, double *F,
                                     double *G);
/* After generation gen (0: the initial population) has been evaluated and
 * ranked; h's population getters show it. Non-zero stops the run, which then
 * returns SFDOPT_ECANCELLED with that population as its result. Must not modify
 * or run h. */
typedef int (*sfdopt_nsga2_generation_fn)(void *userdata, const sfdopt_nsga2 *h, size_t gen);

/* n_vars >= 1, n_objs >= 1, n_constraints >= 0 (each at most 1e6). */
SFDOPT_API int sfdopt_nsga2_create(sfdopt_nsga2 **out, size_t n_vars, size_t n_objs,
                                   size_t n_constraints);
SFDOPT_API void sfdopt_nsga2_destroy(sfdopt_nsga2 *h);
/* Deep copy: options, callbacks (the same userdata pointers) and results. */
SFDOPT_API int sfdopt_nsga2_clone(const sfdopt_nsga2 *h, sfdopt_nsga2 **out);

SFDOPT_API int sfdopt_nsga2_set(sfdopt_nsga2 *h, sfdopt_nsga2_param p, double value);
SFDOPT_API int sfdopt_nsga2_get(const sfdopt_nsga2 *h, sfdopt_nsga2_param p, double *value);
/* Bounds of p (either pointer may be NULL; see the options above for the
 * two that accept only part of [lo, hi]); SFDOPT_EINVAL for an unknown p. */
SFDOPT_API int sfdopt_nsga2_param_bounds(sfdopt_nsga2_param p, double *lo, double *hi);
/* Message of the last call on h that failed, whatever its status (a setter,
 * or a run incl. SFDOPT_ECANCELLED and SFDOPT_ENOMEM); a call that succeeds
 * leaves it as it was; "" until a call fails. */
SFDOPT_API const char *sfdopt_nsga2_errmsg(const sfdopt_nsga2 *h);

/* Box bounds lo[i] <= x_i <= hi[i], finite, lo[i] <= hi[i] (equal fixes
 * x_i). Required before a run. */
SFDOPT_API int sfdopt_nsga2_set_bounds(sfdopt_nsga2 *h, const double *lo, const double *hi);
/* The seed of the run's generator; the default is 0. */
SFDOPT_API int sfdopt_nsga2_set_seed(sfdopt_nsga2 *h, uint64_t seed);
SFDOPT_API int sfdopt_nsga2_get_seed(const sfdopt_nsga2 *h, uint64_t *seed);
/* Setting one objective callback replaces the other; fn NULL clears it. */
SFDOPT_API int sfdopt_nsga2_set_objective(sfdopt_nsga2 *h, sfdopt_nsga2_objective_fn fn,
                                          void *userdata);
SFDOPT_API int sfdopt_nsga2_set_batch_objective(sfdopt_nsga2 *h, sfdopt_nsga2_batch_fn fn,
                                                void *userdata);
SFDOPT_API int sfdopt_nsga2_set_generation_callback(sfdopt_nsga2 *h,
                                                    sfdopt_nsga2_generation_fn fn,
                                                    void *userdata);
/* The first n rows of the initial population (n x n_vars, copied; finite,
 * else SFDOPT_EINVAL; within the bounds at run time, and n <= the
 * population size); the rest are drawn uniformly in the bounds. n == 0
 * clears it. */
SFDOPT_API int sfdopt_nsga2_set_initial_population(sfdopt_nsga2 *h, size_t n, const double *X);

/* Runs NSGA-II from a fresh initial population. Returns 0; SFDOPT_ECANCELLED
 * (generation callback or force stop); SFDOPT_ECALLBACK (an objective
 * callback failed); SFDOPT_ENONFINITE (it returned NaN or infinity, or an
 * individual's violation sum overflows); SFDOPT_EINVAL (no bounds or
 * objective, an initial population out of bounds or too large);
 * SFDOPT_ENOMEM. Every failure, cancellations included, sets errmsg. The results
 * (population, front, evaluations) always belong to one complete
 * generation: after a cancellation or a failure in generation t >= 1 they are
 * generation t-1's; after one in generation 0 the previous run's stay (or
 * none). */
SFDOPT_API int sfdopt_nsga2_run(sfdopt_nsga2 *h);
/* Asks a running sfdopt_nsga2_run to stop at its next evaluation or
 * generation boundary (NLopt-style; the run clears the request when it
 * starts). It only sets a volatile sig_atomic_t flag, so it may be called
 * from one of the run's own callbacks or from a signal handler (Ctrl-C),
 * not from another thread. */
SFDOPT_API int sfdopt_nsga2_force_stop(sfdopt_nsga2 *h);

/* Results of the last run (NULL / 0 before one). Pointers stay valid until
 * the next run or destroy. Population rows are in rank order of selection,
 * not sorted. */
/* N, the population's rows. */
SFDOPT_API size_t sfdopt_nsga2_population_count(const sfdopt_nsga2 *h);
SFDOPT_API const double *sfdopt_nsga2_population_x(const sfdopt_nsga2 *h); /* N x n_vars */
SFDOPT_API const double *sfdopt_nsga2_population_f(const sfdopt_nsga2 *h); /* N x n_objs */
/* N x n_constraints (NULL without constraints). */
SFDOPT_API const double *sfdopt_nsga2_population_g(const sfdopt_nsga2 *h);
/* Constrained-domination rank, 0 = first front. */
SFDOPT_API const int *sfdopt_nsga2_population_rank(const sfdopt_nsga2 *h);
/* Crowding distance within the individual's front (+infinity at its ends). */
SFDOPT_API const double *sfdopt_nsga2_population_crowding(const sfdopt_nsga2 *h);
/* The first front: indices (ascending) of the rank-0 individuals. With
 * constraints and no feasible individual, these are the least violating. */
SFDOPT_API size_t sfdopt_nsga2_front_count(const sfdopt_nsga2 *h);
SFDOPT_API const size_t *sfdopt_nsga2_front(const sfdopt_nsga2 *h);
/* Objective evaluations (individuals evaluated) that made the current
 * population: N x (generations completed + 1); evaluations of a generation
 * that failed or was cancelled part-way are not counted. */
SFDOPT_API uint64_t sfdopt_nsga2_evaluation_count(const sfdopt_nsga2 *h);

/* ---- Deprecated names, kept through 0.x (exported, same behaviour; calls
 * warn). docs/api-conventions.md gives the naming rules. */
SFDOPT_DEPRECATED("use sfdopt_nsga2_population_count")
SFDOPT_API size_t sfdopt_nsga2_population_size(const sfdopt_nsga2 *h);
SFDOPT_DEPRECATED("use sfdopt_nsga2_front_count")
SFDOPT_API size_t sfdopt_nsga2_front_size(const sfdopt_nsga2 *h);
SFDOPT_DEPRECATED("use sfdopt_nsga2_evaluation_count")
SFDOPT_API uint64_t sfdopt_nsga2_evaluations(const sfdopt_nsga2 *h);

SFDOPT_EXTERN_C_END

#endif /* SFDOPT_NSGA2_H */
