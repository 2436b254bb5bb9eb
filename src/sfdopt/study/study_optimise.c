/* Step 5: the optimum on the surrogates (docs/sfdopt-study.md,
 * "Optimisation"), on the optimisers' unit cube (every variable linear over
 * its bounds). One objective: SQP, a local method, from two starts (the
 * start design and the training design of least evaluated objective, among
 * those that meet the constraints if any does), the better end kept. Several:
 * NSGA-II, its first front. Constraints on the predicted outputs in both. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rotorsfd/sfdopt/nsga2.h"
#include "rotorsfd/sfdopt/sqp.h"
#include "study/study_internal.h"

/* The scale of constraint o's g: |limit|, or for a zero limit the training
 * values' largest magnitude (1 if they are all zero). */
static double g_scale(const study_output *o, double fit_scale) {
  return fabs(o->limit) > 0 ? fabs(o->limit) : fit_scale > 0 ? fit_scale : 1.0;
}

double study_constraint_g(const study_output *o, double fit_scale, double v) {
  return (o->role == SFDOPT_STUDY_UPPER ? v - o->limit : o->limit - v) / g_scale(o, fit_scale);
}

int study_values_feasible(const sfdopt_study *h, const double *y) {
  for (size_t k = 0; k < h->no; ++k) {
    const study_output *o = &h->out[k];
    const double tol = STUDY_FEASIBILITY_TOL * fabs(o->limit);
    if (o->role == SFDOPT_STUDY_UPPER && !(y[k] <= o->limit + tol)) return 0;
    if (o->role == SFDOPT_STUDY_LOWER && !(y[k] >= o->limit - tol)) return 0;
  }
  return 1;
}

/* What the optimisers' callbacks see. */
typedef struct surrogate_problem {
  sfdopt_study *h;
  size_t k;     /* SQP: the objective's output */
  int ln;       /* SQP: the objective's surrogate fits its logarithm */
  double a0;    /* SQP: |predicted objective| at the start */
  sfdopt_sqp *q;
  sfdopt_nsga2 *g;
  double *x;    /* n_vars scratch */
} surrogate_problem;

/* SQP: ln a when the surrogate fits ln a, else a over its value at the
 * start: either way scale-free, so that SQP's tolerances mean the same
 * whatever the output's unit. */
static int sqp_objective(void *ud, const double *u, double *f, double *grad) {
  surrogate_problem *p = ud;
  if (study_stop_requested(p->h)) sfdopt_sqp_force_stop(p->q);
  double a;
  study_to_physical(p->h, NULL, u, p->x);
  int rc = study_predict_output(p->h, p->k, p->x, &a, grad);
  if (rc != SFDOPT_OK) return rc;
  const double scale = p->ln ? a : p->a0;
  *f = p->ln ? log(a) : a / p->a0;
  if (grad)
    for (size_t j = 0; j < p->h->nv; ++j) grad[j] /= scale;
  return 0;
}

/* SQP's inequalities c >= 0: -g of each constraint output. */
static int sqp_constraints(void *ud, const double *u, double *c, double *jac) {
  surrogate_problem *p = ud;
  const sfdopt_study *h = p->h;
  study_to_physical(h, NULL, u, p->x);
  for (size_t k = 0, i = 0; k < h->no; ++k) {
    const study_output *o = &h->out[k];
    if (o->role != SFDOPT_STUDY_UPPER && o->role != SFDOPT_STUDY_LOWER) continue;
    double v, *row = jac ? &jac[h->nv * i] : NULL;
    const int rc = study_predict_output(h, k, p->x, &v, row);
    if (rc != SFDOPT_OK) return rc;
    c[i] = -study_constraint_g(o, h->r.fit[k].scale, v);
    if (row) { /* d(-g)/du = -(+-1 / scale) dv/du */
      const double slope = (o->role == SFDOPT_STUDY_UPPER ? -1.0 : 1.0) / g_scale(o, h->r.fit[k].scale);
      for (size_t j = 0; j < h->nv; ++j) row[j] *= slope;
    }
    ++i;
  }
  return 0;
}

static void clamp_unit(size_t n, double *u) {
  for (size_t j = 0; j < n; ++j) u[j] = u[j] < 0 ? 0 : u[j] > 1 ? 1 : u[j];
}

/* One SQP run from u (in/out); f and viol receive the end's objective and
 * constraint violation. */
static int sqp_from(surrogate_problem *p, const char *label, double *u, double *f, double *viol) {
  sfdopt_study *h = p->h;
  study_results *R = &h->r;
  const size_t ncon = study_constraint_count(h);
  double *lo = calloc(h->nv, sizeof *lo), *hi = malloc(sizeof *hi * h->nv);
  sfdopt_sqp *q = NULL;
  int rc = lo && hi ? sfdopt_sqp_create(&q, h->nv, 0, ncon) : SFDOPT_ENOMEM;
  for (size_t j = 0; hi && j < h->nv; ++j) hi[j] = 1;
  if (rc != SFDOPT_OK) {
    free(lo), free(hi);
    study_msg(h, "sfdopt_study_run: optimisation: SQP: %s", sfdopt_strerror(rc));
    return rc;
  }
  p->q = q;
  rc = sfdopt_sqp_set_bounds(q, lo, hi);
  free(lo), free(hi);
  if (rc == SFDOPT_OK) rc = sfdopt_sqp_set_objective(q, sqp_objective, 1, p);
  if (rc == SFDOPT_OK && ncon) rc = sfdopt_sqp_set_constraints(q, sqp_constraints, 1, p);
  if (rc == SFDOPT_OK) rc = sfdopt_sqp_run(q, u, f);
  R->iterations += sfdopt_sqp_iteration_count(q);
  R->sur_evaluations += sfdopt_sqp_evaluation_count(q);
  /* the violation in units of SQP's own tolerance: <= 1 is feasible */
  double ctol = 1;
  sfdopt_sqp_get(q, SFDOPT_SQP_CTOL, &ctol);
  *viol = ncon ? sfdopt_sqp_violation(q) / ctol : 0;
  if (rc == SFDOPT_ECANCELLED || study_stop_requested(h)) {
    study_msg(h, "sfdopt_study_run: optimisation: stopped (SQP %s)", label);
    sfdopt_sqp_destroy(q);
    return SFDOPT_ECANCELLED;
  }
  /* no convergence within the limits, or no feasible point near, still
   * leaves the best point found */
  if (rc != SFDOPT_OK && rc != SFDOPT_ENOCONVERGE && rc != SFDOPT_EINFEASIBLE) {
    study_msg(h, "sfdopt_study_run: optimisation: SQP %s: %s", label, sfdopt_sqp_errmsg(q));
    sfdopt_sqp_destroy(q);
    return rc;
  }
  const size_t len = strlen(R->termination);
  snprintf(R->termination + len, sizeof R->termination - len, "%s%s: %s", len ? "; " : "", label,
           sfdopt_sqp_reason_to_string(sfdopt_sqp_termination(q)));
  sfdopt_sqp_destroy(q);
  return SFDOPT_OK;
}

/* The front of one design x, its predictions beside it. */
static int front_of_one(sfdopt_study *h, const double *x) {
  study_results *R = &h->r;
  R->front_x = malloc(sizeof *R->front_x * h->nv);
  R->front_pred = malloc(sizeof *R->front_pred * h->no);
  if (!R->front_x || !R->front_pred) {
    study_msg(h, "sfdopt_study_run: optimisation: out of memory for the optimum");
    return SFDOPT_ENOMEM;
  }
  memcpy(R->front_x, x, sizeof *x * h->nv);
  const int rc = study_predict_all(h, x, R->front_pred);
  if (rc != SFDOPT_OK) {
    study_msg(h, "sfdopt_study_run: optimisation: the surrogates cannot be evaluated at the "
                 "optimum (%s)", sfdopt_strerror(rc));
    return rc;
  }
  R->n_front = 1;
  return SFDOPT_OK;
}

static int optimise_sqp(sfdopt_study *h, surrogate_problem *p) {
  study_results *R = &h->r;
  const study_batch *b = &R->b[SFDOPT_STUDY_PHASE_DESIGNS];
  const size_t nv = h->nv, k = study_objective_output(h, 0);
  double *u = malloc(sizeof *u * 2 * nv), *start = malloc(sizeof *start * nv);
  if (!u || !start) {
    free(u), free(start);
    study_msg(h, "sfdopt_study_run: optimisation: out of memory");
    return SFDOPT_ENOMEM;
  }
  p->k = k;
  p->ln = R->fit[k].transform == SFDOPT_STUDY_FIT_LOG;
  study_start_of(h, start);
  study_to_unit(h, NULL, start, u);
  clamp_unit(nv, u);
  study_to_physical(h, NULL, u, p->x);
  int rc = study_predict_output(h, k, p->x, &p->a0, NULL);
  free(start);
  /* a start whose prediction is near zero would blow the objective up:
   * the scale is at least a thousandth of the training values' largest */
  if (rc == SFDOPT_OK) p->a0 = fmax(fabs(p->a0), 1e-3 * R->fit[k].scale);
  if (rc != SFDOPT_OK || !(p->a0 > 0)) {
    free(u);
    study_msg(h, "sfdopt_study_run: optimisation: SQP: the surrogate of output %zu (%s) cannot "
                 "be evaluated at the start design, or every training value is zero", k,
              h->out[k].name);
    return rc != SFDOPT_OK ? rc : SFDOPT_EINVAL;
  }
  /* the second start: the least evaluated objective, among the designs
   * meeting the constraints when any does */
  int any_feasible = 0;
  for (size_t i = 0; i < b->n; ++i)
    any_feasible |= b->status[i] == 0 && study_values_feasible(h, &b->y[h->no * i]);
#define OK_(i) (b->status[i] == 0 && (!any_feasible || study_values_feasible(h, &b->y[h->no * (i)])))
  size_t best = 0;
  for (size_t i = 1; i < b->n; ++i)
    if (OK_(i) && (!OK_(best) || b->y[h->no * i + k] < b->y[h->no * best + k])) best = i;
#undef OK_
  study_to_unit(h, NULL, &b->x[nv * best], &u[nv]);
  R->optimiser = SFDOPT_STUDY_OPTIMISER_SQP;
  static const char *const FROM[2] = {"from the start design", "from the best training design"};
  double f[2], viol[2];
  for (int i = 0; i < 2 && rc == SFDOPT_OK; ++i) rc = sqp_from(p, FROM[i], &u[nv * i], &f[i], &viol[i]);
  if (rc == SFDOPT_OK) {
    int second = f[1] < f[0];
    if (study_constraint_count(h)) { /* feasible first, then the less violation */
      const int feas0 = viol[0] <= 1, feas1 = viol[1] <= 1;
      if (feas0 != feas1) second = feas1;
      else if (!feas0) second = viol[1] < viol[0];
    }
    study_to_physical(h, NULL, &u[nv * second], p->x);
    rc = front_of_one(h, p->x);
  }
  free(u);
  return rc;
}

static int nsga2_objectives(void *ud, size_t n, const double *U, double *F, double *G) {
  surrogate_problem *p = ud;
  const sfdopt_study *h = p->h;
  const size_t nobj = study_objective_count(h), ncon = study_constraint_count(h);
  if (study_stop_requested(h)) sfdopt_nsga2_force_stop(p->g);
  for (size_t i = 0; i < n; ++i) {
    study_to_physical(h, NULL, &U[h->nv * i], p->x);
    for (size_t k = 0, a = 0, c = 0; k < h->no; ++k) {
      const study_output *o = &h->out[k];
      const int con = o->role == SFDOPT_STUDY_UPPER || o->role == SFDOPT_STUDY_LOWER;
      if (o->role != SFDOPT_STUDY_OBJECTIVE && !con) continue;
      double v;
      const int rc = study_predict_output(h, k, p->x, &v, NULL);
      if (rc != SFDOPT_OK) return rc;
      if (con) G[ncon * i + c++] = study_constraint_g(o, h->r.fit[k].scale, v);
      else F[nobj * i + a++] = v;
    }
  }
  return 0;
}

static int nsga2_generation(void *ud, const sfdopt_nsga2 *g, size_t gen) {
  (void)g, (void)gen;
  const surrogate_problem *p = ud;
  return study_stop_requested(p->h);
}

static int optimise_nsga2(sfdopt_study *h, surrogate_problem *p) {
  study_results *R = &h->r;
  const size_t nv = h->nv, nobj = study_objective_count(h), ncon = study_constraint_count(h);
  sfdopt_nsga2 *g = NULL;
  double *lo = calloc(nv, sizeof *lo), *hi = malloc(sizeof *hi * nv);
  int rc = lo && hi ? sfdopt_nsga2_create(&g, nv, nobj, ncon) : SFDOPT_ENOMEM;
  for (size_t j = 0; hi && j < nv; ++j) hi[j] = 1;
  if (rc != SFDOPT_OK) {
    free(lo), free(hi);
    study_msg(h, "sfdopt_study_run: optimisation: NSGA-II: %s", sfdopt_strerror(rc));
    return rc;
  }
  p->g = g;
  const struct {
    sfdopt_nsga2_param np;
    sfdopt_study_param sp;
  } opt[] = {{SFDOPT_NSGA2_POPULATION, SFDOPT_STUDY_POPULATION},
             {SFDOPT_NSGA2_GENERATIONS, SFDOPT_STUDY_GENERATIONS},
             {SFDOPT_NSGA2_CROSSOVER_PROB, SFDOPT_STUDY_CROSSOVER_PROB},
             {SFDOPT_NSGA2_ETA_C, SFDOPT_STUDY_ETA_C},
             {SFDOPT_NSGA2_ETA_M, SFDOPT_STUDY_ETA_M}};
  for (size_t i = 0; rc == SFDOPT_OK && i < sizeof opt / sizeof opt[0]; ++i)
    rc = sfdopt_nsga2_set(g, opt[i].np, h->opt[opt[i].sp]);
  if (rc == SFDOPT_OK) rc = sfdopt_nsga2_set_bounds(g, lo, hi);
  free(lo), free(hi);
  if (rc == SFDOPT_OK) rc = sfdopt_nsga2_set_seed(g, h->seed);
  if (rc == SFDOPT_OK) rc = sfdopt_nsga2_set_batch_objective(g, nsga2_objectives, p);
  if (rc == SFDOPT_OK) rc = sfdopt_nsga2_set_generation_callback(g, nsga2_generation, p);
  if (rc == SFDOPT_OK) rc = sfdopt_nsga2_run(g);
  R->optimiser = SFDOPT_STUDY_OPTIMISER_NSGA2;
  if (rc == SFDOPT_ECANCELLED || study_stop_requested(h)) {
    study_msg(h, "sfdopt_study_run: optimisation: stopped (NSGA-II)");
    sfdopt_nsga2_destroy(g);
    return SFDOPT_ECANCELLED;
  }
  if (rc != SFDOPT_OK) {
    study_msg(h, "sfdopt_study_run: optimisation: NSGA-II: %s", sfdopt_nsga2_errmsg(g));
    sfdopt_nsga2_destroy(g);
    return rc;
  }
  /* the first front: under constrained domination it holds only designs
   * predicted feasible when there are such, else the least violating */
  const size_t nf = sfdopt_nsga2_front_count(g), *front = sfdopt_nsga2_front(g);
  const double *X = sfdopt_nsga2_population_x(g);
  R->front_x = malloc(sizeof *R->front_x * nv * (nf ? nf : 1));
  R->front_pred = malloc(sizeof *R->front_pred * h->no * (nf ? nf : 1));
  if (!R->front_x || !R->front_pred || nf == 0) {
    sfdopt_nsga2_destroy(g);
    study_msg(h, nf ? "sfdopt_study_run: optimisation: NSGA-II: out of memory for the front"
                    : "sfdopt_study_run: optimisation: NSGA-II: an empty front");
    return nf ? SFDOPT_ENOMEM : SFDOPT_EINFEASIBLE;
  }
  for (size_t i = 0; i < nf && rc == SFDOPT_OK; ++i) {
    study_to_physical(h, NULL, &X[nv * front[i]], &R->front_x[nv * i]);
    rc = study_predict_all(h, &R->front_x[nv * i], &R->front_pred[h->no * i]);
  }
  if (rc != SFDOPT_OK) {
    sfdopt_nsga2_destroy(g);
    study_msg(h, "sfdopt_study_run: optimisation: the surrogates cannot be evaluated on the "
                 "front (%s)", sfdopt_strerror(rc));
    return rc;
  }
  R->n_front = nf;
  snprintf(R->termination, sizeof R->termination, "%zu generations",
           study_opt_size(h, SFDOPT_STUDY_GENERATIONS));
  R->iterations = study_opt_size(h, SFDOPT_STUDY_GENERATIONS);
  R->sur_evaluations = (size_t)sfdopt_nsga2_evaluation_count(g);
  sfdopt_nsga2_destroy(g);
  return SFDOPT_OK;
}

int study_optimise(sfdopt_study *h) {
  surrogate_problem p = {h, 0, 0, 1, NULL, NULL, malloc(sizeof(double) * h->nv)};
  if (!p.x) {
    study_msg(h, "sfdopt_study_run: optimisation: out of memory");
    return SFDOPT_ENOMEM;
  }
  int which = study_opt_int(h, SFDOPT_STUDY_OPTIMISER);
  if (which == SFDOPT_STUDY_OPTIMISER_AUTO)
    which = study_objective_count(h) == 1 ? SFDOPT_STUDY_OPTIMISER_SQP
                                          : SFDOPT_STUDY_OPTIMISER_NSGA2;
  const int rc = which == SFDOPT_STUDY_OPTIMISER_SQP ? optimise_sqp(h, &p) : optimise_nsga2(h, &p);
  free(p.x);
  return rc;
}
