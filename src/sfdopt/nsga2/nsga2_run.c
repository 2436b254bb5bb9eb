/* The NSGA-II main loop (Deb, Pratap, Agarwal & Meyarivan, IEEE TEC 6(2),
 * 2002, Sec. III-C): parents P_t (N) make offspring Q_t (N) by binary
 * tournaments on the crowded-comparison operator, SBX and polynomial
 * mutation; R_t = P_t + Q_t is sorted into fronts and P_{t+1} takes whole
 * fronts, the last one cut by descending crowding distance. The mating
 * scheme (two shuffles, four candidates per pair of children) is that of
 * Deb's reference code and pagmo's nsga2. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "nsga2_internal.h"
#include "nsga2_operators.h"
#include "pareto/pareto_internal.h"
#include "rotorsfd/sfdopt/pareto.h"

/* Scratch of one run, sized for R_t (2N individuals). */
typedef struct nsga2_work {
  nsga2_pop R;       /* rows 0..N: copy of P_t, rows N..2N: Q_t */
  size_t *order;     /* 2N: mating candidates, then the survivors */
  size_t *tmp;       /* 2N+1: sort scratch */
  double *key;       /* 2N: sort keys */
  size_t *front;     /* 2N: the cut front */
} nsga2_work;

static void work_free(nsga2_work *w) {
  sfdopt_nsga2_pop_free(&w->R);
  free(w->order);
  free(w->tmp);
  free(w->key);
  free(w->front);
}

static int work_alloc(const sfdopt_nsga2 *h, size_t n, nsga2_work *w) {
  memset(w, 0, sizeof *w);
  if (sfdopt_nsga2_pop_alloc(h, 2 * n, &w->R)) return SFDOPT_ENOMEM;
  w->order = malloc(2 * n * sizeof *w->order);
  w->tmp = malloc((2 * n + 1) * sizeof *w->tmp);
  w->key = malloc(2 * n * sizeof *w->key);
  w->front = malloc(2 * n * sizeof *w->front);
  if (!w->order || !w->tmp || !w->key || !w->front) {
    work_free(w);
    return SFDOPT_ENOMEM;
  }
  return SFDOPT_OK;
}

static int out_of_memory(sfdopt_nsga2 *h, const char *what, size_t gen) {
  sfdopt_errmsg_set(h->errmsg, "sfdopt_nsga2_run: out of memory %s generation %zu", what, gen);
  return SFDOPT_ENOMEM;
}

/* Checks row i's objectives and constraints and sets its violation. */
static int finish_row(sfdopt_nsga2 *h, nsga2_pop *p, size_t i, size_t gen) {
  const double *f = p->F + i * h->no, *g = p->G ? p->G + i * h->nc : NULL;
  size_t kf = sfdopt_first_nonfinite(f, h->no), kg = g ? sfdopt_first_nonfinite(g, h->nc) : 0;
  if (kf < h->no || (g && kg < h->nc)) {
    int is_f = kf < h->no;
    sfdopt_errmsg_set(h->errmsg,
                      "sfdopt_nsga2_run: the objective callback returned %s[%zu] = %g for "
                      "individual %zu of generation %zu",
                      is_f ? "f" : "g", is_f ? kf : kg, is_f ? f[kf] : g[kg], i, gen);
    return SFDOPT_ENONFINITE;
  }
  double v = 0.0;
  for (size_t j = 0; g && j < h->nc; ++j)
    if (g[j] > 0) v += g[j];
  if (isinf(v)) { /* finite g_j whose sum overflows */
    sfdopt_errmsg_set(h->errmsg,
                      "sfdopt_nsga2_run: the constraint violation of individual %zu of "
                      "generation %zu overflows (sum of its g_j > 0 exceeds DBL_MAX)",
                      i, gen);
    return SFDOPT_ENONFINITE;
  }
  p->cv[i] = v;
  return SFDOPT_OK;
}

static int callback_failed(sfdopt_nsga2 *h, int rc, size_t gen) {
  sfdopt_errmsg_set(h->errmsg,
                    "sfdopt_nsga2_run: the objective callback returned %d in generation %zu", rc,
                    gen);
  return SFDOPT_ECALLBACK;
}

/* Evaluates rows first .. first+count of p, counting them into *evals
 * (published with the population they make, so that a failed generation
 * is not counted). */
static int evaluate(sfdopt_nsga2 *h, nsga2_pop *p, size_t first, size_t count, size_t gen,
                    uint64_t *evals) {
  const size_t nv = h->nv, no = h->no, nc = h->nc;
  if (h->batch) {
    int rc = h->batch(h->batch_data, count, p->X + first * nv, p->F + first * no,
                      p->G ? p->G + first * nc : NULL);
    *evals += count;
    if (rc) return callback_failed(h, rc, gen);
  }
  for (size_t i = first; i < first + count; ++i) {
    if (!h->batch) {
      if (h->stop) {
        sfdopt_errmsg_set(h->errmsg,
                          "sfdopt_nsga2_run: stopped by sfdopt_nsga2_force_stop during "
                          "generation %zu",
                          gen);
        return SFDOPT_ECANCELLED;
      }
      int rc = h->fn(h->fn_data, p->X + i * nv, p->F + i * no, p->G ? p->G + i * nc : NULL);
      ++*evals;
      if (rc) return callback_failed(h, rc, gen);
    }
    int st = finish_row(h, p, i, gen);
    if (st) return st;
  }
  return SFDOPT_OK;
}

/* Ranks and crowding of p's n individuals (n <= w's N); only the ranking
 * allocates (and can fail, with SFDOPT_ENOMEM). */
static int rank_and_crowd(const sfdopt_nsga2 *h, nsga2_pop *p, size_t n, nsga2_work *w) {
  int st = sfdopt_pareto_rank(p->F, n, h->no, h->nc ? p->cv : NULL, p->rank);
  if (!st) sfdopt_pareto_crowding_work(p->F, n, h->no, p->rank, p->crowd, w->order, w->tmp);
  return st;
}

/* The first front of the published population. */
static void record_front(sfdopt_nsga2 *h) {
  h->n_front = 0;
  for (size_t i = 0; i < h->pop.n; ++i)
    if (h->pop.rank[i] == 0) h->front[h->n_front++] = i;
}

/* Binary tournament on the crowded-comparison operator (Deb et al. 2002,
 * Sec. III-B): lower rank, then larger crowding distance, then a coin. */
static size_t tournament(sfdopt_rng *r, const nsga2_pop *p, size_t a, size_t b) {
  if (p->rank[a] != p->rank[b]) return p->rank[a] < p->rank[b] ? a : b;
  if (p->crowd[a] != p->crowd[b]) return p->crowd[a] > p->crowd[b] ? a : b;
  return sfdopt_rng_uniform(r) < 0.5 ? a : b;
}

/* Q_t into rows N..2N of w->R. Draws every random number of the generation,
 * so evaluation order cannot change the result. */
static void make_offspring(const sfdopt_nsga2 *h, sfdopt_rng *r, const nsga2_pop *P,
                           double pm, nsga2_work *w) {
  const size_t n = P->n, nv = h->nv;
  size_t *cand = w->order;
  for (size_t i = 0; i < n; ++i) cand[i] = cand[n + i] = i;
  sfdopt_rng_shuffle(r, cand, n);
  sfdopt_rng_shuffle(r, cand + n, n);
  for (size_t k = 0; k < n / 2; ++k) {
    const size_t *q = cand + 4 * k;
    size_t a = tournament(r, P, q[0], q[1]);
    size_t b = tournament(r, P, q[2], q[3]);
    double *c1 = w->R.X + (n + 2 * k) * nv, *c2 = c1 + nv;
    sfdopt_nsga2_sbx(r, nv, h->lo, h->hi, h->opt[SFDOPT_NSGA2_CROSSOVER_PROB],
                     h->opt[SFDOPT_NSGA2_ETA_C], P->X + a * nv, P->X + b * nv, c1, c2);
    sfdopt_nsga2_mutate(r, nv, h->lo, h->hi, pm, h->opt[SFDOPT_NSGA2_ETA_M], c1);
    sfdopt_nsga2_mutate(r, nv, h->lo, h->hi, pm, h->opt[SFDOPT_NSGA2_ETA_M], c2);
  }
}

/* P_{t+1}: whole fronts of R_t while they fit, then the members of the
 * front that does not fit by descending crowding distance (ties: lower
 * index first, so the cut is deterministic). Only the ranking of R_t can
 * fail (SFDOPT_ENOMEM), before P is touched: a failure leaves P_t whole. */
static int select_survivors(const sfdopt_nsga2 *h, nsga2_work *w, nsga2_pop *P) {
  nsga2_pop *R = &w->R;
  const size_t n2 = R->n, n = P->n;
  int st = sfdopt_pareto_rank(R->F, n2, h->no, h->nc ? R->cv : NULL, R->rank);
  if (st) return st;
  size_t *order = w->order;
  sfdopt_pareto_group_by_rank(R->rank, n2, order, w->tmp);
  size_t lo = 0, hi = 0;
  while (hi < n) { /* the front order[lo .. hi) */
    lo = hi;
    while (hi < n2 && R->rank[order[hi]] == R->rank[order[lo]]) ++hi;
  }
  if (hi > n) {
    /* the grouping by rank left the cut front in index order; the
     * crowding works on a copy, which it reorders */
    size_t *cut = order + lo, len = hi - lo;
    memcpy(w->front, cut, len * sizeof *cut);
    sfdopt_pareto_front_crowding(R->F, h->no, w->front, len, R->crowd, w->tmp);
    for (size_t k = 0; k < len; ++k) w->key[cut[k]] = -R->crowd[cut[k]];
    sfdopt_pareto_argsort(cut, len, w->key, 1, w->tmp);
  }
  for (size_t j = 0; j < n; ++j) sfdopt_nsga2_pop_copy_row(h, R, order[j], P, j);
  /* The survivors keep their ranks (whatever dominates one of them
   * survives too; they are whole fronts, so ranks stay below n); crowding
   * is recomputed among the survivors, as pagmo does, in the work buffers
   * (order is free again). */
  sfdopt_pareto_crowding_work(P->F, n, h->no, P->rank, P->crowd, order, w->tmp);
  return SFDOPT_OK;
}

/* Checks what a run needs; fills the initial population's variables. */
static int initial_population(sfdopt_nsga2 *h, sfdopt_rng *r, nsga2_pop *P) {
  const size_t nv = h->nv;
  for (size_t i = 0; i < h->n_init; ++i)
    for (size_t j = 0; j < nv; ++j) {
      double x = h->init[i * nv + j];
      if (x < h->lo[j] || x > h->hi[j]) {
        sfdopt_errmsg_set(h->errmsg,
                          "sfdopt_nsga2_run: initial population row %zu, x[%zu] = %g is "
                          "outside the bounds [%g, %g]",
                          i, j, x, h->lo[j], h->hi[j]);
        return SFDOPT_EINVAL;
      }
    }
  if (h->n_init) memcpy(P->X, h->init, h->n_init * nv * sizeof *P->X);
  for (size_t i = h->n_init * nv; i < P->n * nv; ++i) {
    size_t j = i % nv;
    P->X[i] = h->lo[j] + sfdopt_rng_uniform(r) * (h->hi[j] - h->lo[j]);
  }
  return SFDOPT_OK;
}

static int check_setup(sfdopt_nsga2 *h, size_t n) {
  if (!h->lo) {
    sfdopt_errmsg_set(h->errmsg, "sfdopt_nsga2_run: no bounds (sfdopt_nsga2_set_bounds)");
    return SFDOPT_EINVAL;
  }
  if (!h->fn && !h->batch) {
    sfdopt_errmsg_set(h->errmsg, "sfdopt_nsga2_run: no objective callback");
    return SFDOPT_EINVAL;
  }
  if (h->n_init > n) {
    sfdopt_errmsg_set(h->errmsg,
                      "sfdopt_nsga2_run: the initial population has %zu rows, more than "
                      "SFDOPT_NSGA2_POPULATION = %zu",
                      h->n_init, n);
    return SFDOPT_EINVAL;
  }
  return SFDOPT_OK;
}

/* The generation boundary: the user's callback and the stop request. */
static int generation_done(sfdopt_nsga2 *h, size_t gen) {
  const char *by = NULL;
  if (h->on_gen && h->on_gen(h->on_gen_data, h, gen))
    by = "the generation callback";
  else if (h->stop)
    by = "sfdopt_nsga2_force_stop";
  if (!by) return SFDOPT_OK;
  sfdopt_errmsg_set(h->errmsg, "sfdopt_nsga2_run: stopped by %s after generation %zu", by, gen);
  return SFDOPT_ECANCELLED;
}

int sfdopt_nsga2_run(sfdopt_nsga2 *h) {
  if (!h) return SFDOPT_EINVAL;
  h->stop = 0; /* errmsg stays: it is the last failed call's */
  const size_t n = (size_t)h->opt[SFDOPT_NSGA2_POPULATION];
  const size_t gens = (size_t)h->opt[SFDOPT_NSGA2_GENERATIONS];
  const double pm = h->opt[SFDOPT_NSGA2_MUTATION_PROB] < 0 ? 1.0 / (double)h->nv
                                                            : h->opt[SFDOPT_NSGA2_MUTATION_PROB];
  int st = check_setup(h, n);
  if (st) return st;
  nsga2_pop P;
  nsga2_work w;
  size_t *front = malloc(n * sizeof *front);
  if (!front || sfdopt_nsga2_pop_alloc(h, n, &P)) {
    free(front);
    return out_of_memory(h, "allocating", 0);
  }
  if (work_alloc(h, n, &w)) {
    free(front);
    sfdopt_nsga2_pop_free(&P);
    return out_of_memory(h, "allocating", 0);
  }
  sfdopt_rng r;
  sfdopt_rng_seed(&r, h->seed);
  uint64_t evals = 0;
  st = initial_population(h, &r, &P);
  if (!st) st = evaluate(h, &P, 0, n, 0, &evals);
  if (!st && rank_and_crowd(h, &P, n, &w)) st = out_of_memory(h, "ranking", 0);
  if (st) { /* the previous results stay, with their evaluation count */
    free(front);
    sfdopt_nsga2_pop_free(&P);
    work_free(&w);
    return st;
  }
  /* Publish P_0: from here on the handle's population is P_t. */
  sfdopt_nsga2_pop_free(&h->pop);
  free(h->front);
  h->pop = P;
  h->front = front;
  h->evals = evals;
  record_front(h);
  st = generation_done(h, 0);
  for (size_t t = 1; t <= gens && !st; ++t) {
    make_offspring(h, &r, &h->pop, pm, &w);
    st = evaluate(h, &w.R, n, n, t, &evals);
    if (st) break;
    for (size_t i = 0; i < n; ++i) sfdopt_nsga2_pop_copy_row(h, &h->pop, i, &w.R, i);
    if (select_survivors(h, &w, &h->pop)) {
      st = out_of_memory(h, "ranking", t);
      break;
    }
    h->evals = evals;
    record_front(h);
    st = generation_done(h, t);
  }
  work_free(&w);
  return st;
}
