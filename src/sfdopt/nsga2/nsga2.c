/* The NSGA-II handle: creation, options, callbacks and result getters (the
 * algorithm itself is nsga2_run.c). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "nsga2_internal.h"

#define NSGA2_MAX_DIM 1000000 /* n_vars, n_objs, n_constraints */

static const sfdopt_param_spec nsga2_params[] = {
    {SFDOPT_NSGA2_POPULATION, "SFDOPT_NSGA2_POPULATION", "population size, even", 4, 1e5, 1},
    {SFDOPT_NSGA2_GENERATIONS, "SFDOPT_NSGA2_GENERATIONS", "number of generations", 0, 1e9, 1},
    {SFDOPT_NSGA2_CROSSOVER_PROB, "SFDOPT_NSGA2_CROSSOVER_PROB", "SBX crossover probability", 0,
     1, 0},
    {SFDOPT_NSGA2_ETA_C, "SFDOPT_NSGA2_ETA_C", "SBX distribution index", 0, 1000, 0},
    /* [-1, 1] encloses the accepted values: [0, 1] and the sentinel -1
     * (1/n_vars); sfdopt_nsga2_set rejects (-1, 0), as it rejects an odd
     * population. */
    {SFDOPT_NSGA2_MUTATION_PROB, "SFDOPT_NSGA2_MUTATION_PROB",
     "mutation probability per variable, -1 = 1/n_vars", -1, 1, 0},
    {SFDOPT_NSGA2_ETA_M, "SFDOPT_NSGA2_ETA_M", "mutation distribution index", 0, 1000, 0},
};
#define N_SPECS (sizeof nsga2_params / sizeof nsga2_params[0])

int sfdopt_nsga2_pop_alloc(const sfdopt_nsga2 *h, size_t n, nsga2_pop *p) {
  memset(p, 0, sizeof *p);
  size_t nx, nf, ng;
  /* calloc checks count x sizeof itself */
  if (!sfdopt_mul_ok(n, h->nv, &nx) || !sfdopt_mul_ok(n, h->no, &nf) ||
      !sfdopt_mul_ok(n, h->nc, &ng))
    return SFDOPT_ENOMEM;
  p->n = n;
  p->X = calloc(nx, sizeof *p->X);
  p->F = calloc(nf, sizeof *p->F);
  p->G = ng ? calloc(ng, sizeof *p->G) : NULL;
  p->cv = calloc(n, sizeof *p->cv);
  p->crowd = calloc(n, sizeof *p->crowd);
  p->rank = calloc(n, sizeof *p->rank);
  if (!p->X || !p->F || (ng && !p->G) || !p->cv || !p->crowd || !p->rank) {
    sfdopt_nsga2_pop_free(p);
    return SFDOPT_ENOMEM;
  }
  return SFDOPT_OK;
}

void sfdopt_nsga2_pop_free(nsga2_pop *p) {
  free(p->X);
  free(p->F);
  free(p->G);
  free(p->cv);
  free(p->crowd);
  free(p->rank);
  memset(p, 0, sizeof *p);
}

void sfdopt_nsga2_pop_copy_row(const sfdopt_nsga2 *h, const nsga2_pop *src, size_t i,
                               nsga2_pop *dst, size_t j) {
  memcpy(dst->X + j * h->nv, src->X + i * h->nv, h->nv * sizeof *dst->X);
  memcpy(dst->F + j * h->no, src->F + i * h->no, h->no * sizeof *dst->F);
  if (h->nc) memcpy(dst->G + j * h->nc, src->G + i * h->nc, h->nc * sizeof *dst->G);
  dst->cv[j] = src->cv[i];
  dst->crowd[j] = src->crowd[i];
  dst->rank[j] = src->rank[i];
}

int sfdopt_nsga2_create(sfdopt_nsga2 **out, size_t n_vars, size_t n_objs,
                        size_t n_constraints) {
  if (!out) return SFDOPT_EINVAL;
  *out = NULL;
  if (n_vars < 1 || n_objs < 1 || n_vars > NSGA2_MAX_DIM || n_objs > NSGA2_MAX_DIM ||
      n_constraints > NSGA2_MAX_DIM)
    return SFDOPT_EINVAL;
  sfdopt_nsga2 *h = calloc(1, sizeof *h);
  if (!h) return SFDOPT_ENOMEM;
  h->nv = n_vars;
  h->no = n_objs;
  h->nc = n_constraints;
  h->opt[SFDOPT_NSGA2_POPULATION] = 100;
  h->opt[SFDOPT_NSGA2_GENERATIONS] = 250;
  h->opt[SFDOPT_NSGA2_CROSSOVER_PROB] = 0.9;
  h->opt[SFDOPT_NSGA2_ETA_C] = 20;
  h->opt[SFDOPT_NSGA2_MUTATION_PROB] = -1;
  h->opt[SFDOPT_NSGA2_ETA_M] = 20;
  *out = h;
  return SFDOPT_OK;
}

void sfdopt_nsga2_destroy(sfdopt_nsga2 *h) {
  if (!h) return;
  free(h->lo);
  free(h->hi);
  free(h->init);
  sfdopt_nsga2_pop_free(&h->pop);
  free(h->front);
  free(h);
}

/* A copy of n elements of size sz at src, or NULL for none; *ok = 0 when
 * the copy failed. */
static void *dup_array(const void *src, size_t n, size_t sz, int *ok) {
  if (!src || n == 0) return NULL;
  void *d = sfdopt_memdup(src, n * sz);
  if (!d) *ok = 0;
  return d;
}

int sfdopt_nsga2_clone(const sfdopt_nsga2 *h, sfdopt_nsga2 **out) {
  if (!out) return SFDOPT_EINVAL;
  *out = NULL;
  if (!h) return SFDOPT_EINVAL;
  sfdopt_nsga2 *c = malloc(sizeof *c);
  if (!c) return SFDOPT_ENOMEM;
  *c = *h;
  const nsga2_pop *p = &h->pop;
  const size_t n = p->n, d = sizeof(double);
  int ok = 1;
  c->lo = dup_array(h->lo, h->nv, d, &ok);
  c->hi = dup_array(h->hi, h->nv, d, &ok);
  c->init = dup_array(h->init, h->n_init * h->nv, d, &ok);
  c->pop.X = dup_array(p->X, n * h->nv, d, &ok);
  c->pop.F = dup_array(p->F, n * h->no, d, &ok);
  c->pop.G = dup_array(p->G, n * h->nc, d, &ok);
  c->pop.cv = dup_array(p->cv, n, d, &ok);
  c->pop.crowd = dup_array(p->crowd, n, d, &ok);
  c->pop.rank = dup_array(p->rank, n, sizeof(int), &ok);
  c->front = dup_array(h->front, h->n_front, sizeof(size_t), &ok);
  if (!ok) {
    sfdopt_nsga2_destroy(c);
    return SFDOPT_ENOMEM;
  }
  *out = c;
  return SFDOPT_OK;
}

int sfdopt_nsga2_set(sfdopt_nsga2 *h, sfdopt_nsga2_param p, double value) {
  if (!h) return SFDOPT_EINVAL;
  int st = sfdopt_param_check(nsga2_params, N_SPECS, (int)p, value, "sfdopt_nsga2_set",
                              h->errmsg);
  if (st) return st;
  /* Pairs of parents make pairs of children, so N is even; the mutation
   * probability's only negative value is the 1/n_vars sentinel. */
  if (p == SFDOPT_NSGA2_POPULATION && fmod(value, 2.0) != 0.0) {
    sfdopt_errmsg_set(h->errmsg,
                      "sfdopt_nsga2_set: SFDOPT_NSGA2_POPULATION (population size) = %g is odd "
                      "(it must be even, in [4, 1e5])",
                      value);
    return SFDOPT_EINVAL;
  }
  if (p == SFDOPT_NSGA2_MUTATION_PROB && value < 0 && value != -1) {
    sfdopt_errmsg_set(h->errmsg,
                      "sfdopt_nsga2_set: SFDOPT_NSGA2_MUTATION_PROB (mutation probability) = %g "
                      "is neither in [0, 1] nor -1 (= 1/n_vars)",
                      value);
    return SFDOPT_EINVAL;
  }
  h->opt[p] = value;
  return SFDOPT_OK;
}

int sfdopt_nsga2_get(const sfdopt_nsga2 *h, sfdopt_nsga2_param p, double *value) {
  if (!h || !value || !sfdopt_param_find(nsga2_params, N_SPECS, (int)p)) return SFDOPT_EINVAL;
  *value = h->opt[p];
  return SFDOPT_OK;
}

int sfdopt_nsga2_param_bounds(sfdopt_nsga2_param p, double *lo, double *hi) {
  return sfdopt_param_bounds(nsga2_params, N_SPECS, (int)p, lo, hi);
}

const char *sfdopt_nsga2_errmsg(const sfdopt_nsga2 *h) { return h ? h->errmsg : ""; }

int sfdopt_nsga2_set_bounds(sfdopt_nsga2 *h, const double *lo, const double *hi) {
  if (!h) return SFDOPT_EINVAL;
  if (!lo || !hi) {
    sfdopt_errmsg_set(h->errmsg, "sfdopt_nsga2_set_bounds: lo or hi is NULL");
    return SFDOPT_EINVAL;
  }
  for (size_t i = 0; i < h->nv; ++i)
    if (!isfinite(lo[i]) || !isfinite(hi[i]) || lo[i] > hi[i]) {
      sfdopt_errmsg_set(h->errmsg,
                        "sfdopt_nsga2_set_bounds: bounds of x[%zu] = [%g, %g] are %s", i, lo[i],
                        hi[i], lo[i] > hi[i] ? "crossed" : "not finite");
      return SFDOPT_EINVAL;
    }
  double *l = sfdopt_memdup(lo, h->nv * sizeof *lo), *u = sfdopt_memdup(hi, h->nv * sizeof *hi);
  if (!l || !u) {
    free(l);
    free(u);
    sfdopt_errmsg_set(h->errmsg, "sfdopt_nsga2_set_bounds: out of memory copying %zu bounds",
                      h->nv);
    return SFDOPT_ENOMEM;
  }
  free(h->lo);
  free(h->hi);
  h->lo = l;
  h->hi = u;
  return SFDOPT_OK;
}

int sfdopt_nsga2_set_seed(sfdopt_nsga2 *h, uint64_t seed) {
  if (!h) return SFDOPT_EINVAL;
  h->seed = seed;
  return SFDOPT_OK;
}

int sfdopt_nsga2_get_seed(const sfdopt_nsga2 *h, uint64_t *seed) {
  if (!h || !seed) return SFDOPT_EINVAL;
  *seed = h->seed;
  return SFDOPT_OK;
}

int sfdopt_nsga2_set_objective(sfdopt_nsga2 *h, sfdopt_nsga2_objective_fn fn, void *userdata) {
  if (!h) return SFDOPT_EINVAL;
  h->fn = fn;
  h->fn_data = userdata;
  h->batch = NULL;
  h->batch_data = NULL;
  return SFDOPT_OK;
}

int sfdopt_nsga2_set_batch_objective(sfdopt_nsga2 *h, sfdopt_nsga2_batch_fn fn,
                                     void *userdata) {
  if (!h) return SFDOPT_EINVAL;
  h->batch = fn;
  h->batch_data = userdata;
  h->fn = NULL;
  h->fn_data = NULL;
  return SFDOPT_OK;
}

int sfdopt_nsga2_set_generation_callback(sfdopt_nsga2 *h, sfdopt_nsga2_generation_fn fn,
                                         void *userdata) {
  if (!h) return SFDOPT_EINVAL;
  h->on_gen = fn;
  h->on_gen_data = userdata;
  return SFDOPT_OK;
}

int sfdopt_nsga2_set_initial_population(sfdopt_nsga2 *h, size_t n, const double *X) {
  if (!h) return SFDOPT_EINVAL;
  double *copy = NULL;
  if (n > 0) {
    const size_t bytes = sfdopt_bytes(n, h->nv, sizeof *X), nx = bytes / sizeof *X;
    if (!X || !bytes) {
      sfdopt_errmsg_set(h->errmsg, "sfdopt_nsga2_set_initial_population: X is NULL or %zu x %zu "
                        "is too large", n, h->nv);
      return SFDOPT_EINVAL;
    }
    const size_t i = sfdopt_first_nonfinite(X, nx);
    if (i < nx) {
      sfdopt_errmsg_set(h->errmsg,
                        "sfdopt_nsga2_set_initial_population: row %zu, x[%zu] = %g is not "
                        "finite",
                        i / h->nv, i % h->nv, X[i]);
      return SFDOPT_EINVAL;
    }
    copy = sfdopt_memdup(X, bytes);
    if (!copy) {
      sfdopt_errmsg_set(h->errmsg,
                        "sfdopt_nsga2_set_initial_population: out of memory copying %zu x %zu",
                        n, h->nv);
      return SFDOPT_ENOMEM;
    }
  }
  free(h->init);
  h->init = copy;
  h->n_init = n;
  return SFDOPT_OK;
}

/* Only writes the sig_atomic_t flag, so it is safe in a signal handler. */
int sfdopt_nsga2_force_stop(sfdopt_nsga2 *h) {
  if (!h) return SFDOPT_EINVAL;
  h->stop = 1;
  return SFDOPT_OK;
}

size_t sfdopt_nsga2_population_count(const sfdopt_nsga2 *h) { return h ? h->pop.n : 0; }
const double *sfdopt_nsga2_population_x(const sfdopt_nsga2 *h) { return h ? h->pop.X : NULL; }
const double *sfdopt_nsga2_population_f(const sfdopt_nsga2 *h) { return h ? h->pop.F : NULL; }
const double *sfdopt_nsga2_population_g(const sfdopt_nsga2 *h) { return h ? h->pop.G : NULL; }
const int *sfdopt_nsga2_population_rank(const sfdopt_nsga2 *h) {
  return h ? h->pop.rank : NULL;
}
const double *sfdopt_nsga2_population_crowding(const sfdopt_nsga2 *h) {
  return h ? h->pop.crowd : NULL;
}
size_t sfdopt_nsga2_front_count(const sfdopt_nsga2 *h) { return h ? h->n_front : 0; }
const size_t *sfdopt_nsga2_front(const sfdopt_nsga2 *h) { return h ? h->front : NULL; }
uint64_t sfdopt_nsga2_evaluation_count(const sfdopt_nsga2 *h) { return h ? h->evals : 0; }
