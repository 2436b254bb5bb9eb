/* Internal to libsfdopt: the NSGA-II handle, shared by its setters
 * (nsga2.c) and its run (nsga2_run.c). */
#ifndef SFDOPT_NSGA2_INTERNAL_H
#define SFDOPT_NSGA2_INTERNAL_H

#include <signal.h>
#include <stddef.h>
#include <stdint.h>

#include "common/internal.h"
#include "rotorsfd/sfdopt/nsga2.h"

/* n individuals: X n x nv, F n x no, G n x nc (NULL when nc == 0), total
 * violation cv, constrained rank and crowding distance. */
typedef struct nsga2_pop {
  size_t n;
  double *X, *F, *G, *cv, *crowd;
  int *rank;
} nsga2_pop;

#define NSGA2_N_PARAMS 7 /* option ids 1..6 index opt[] directly */

struct sfdopt_nsga2 {
  size_t nv, no, nc;
  double opt[NSGA2_N_PARAMS];
  double *lo, *hi; /* NULL until set */
  uint64_t seed;
  sfdopt_nsga2_objective_fn fn;
  void *fn_data;
  sfdopt_nsga2_batch_fn batch;
  void *batch_data;
  sfdopt_nsga2_generation_fn on_gen;
  void *on_gen_data;
  double *init; /* n_init x nv, or NULL */
  size_t n_init;
  volatile sig_atomic_t stop; /* set by force_stop (a callback or a signal handler) */
  char errmsg[SFDOPT_ERRMSG_LEN];
  /* the result: the current population (pop.n == 0 before a run has ranked
   * one), its first front and the evaluations that made it, always of the
   * same complete generation */
  nsga2_pop pop;
  size_t *front, n_front;
  uint64_t evals;
};

/* Allocates a population of n individuals for h's sizes (all zero). */
int sfdopt_nsga2_pop_alloc(const sfdopt_nsga2 *h, size_t n, nsga2_pop *p);
void sfdopt_nsga2_pop_free(nsga2_pop *p);
/* Copies individual i of src to row j of dst. */
void sfdopt_nsga2_pop_copy_row(const sfdopt_nsga2 *h, const nsga2_pop *src, size_t i,
                               nsga2_pop *dst, size_t j);

#endif /* SFDOPT_NSGA2_INTERNAL_H */
