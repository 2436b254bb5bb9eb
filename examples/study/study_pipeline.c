/* The study pipeline (study.h): the six steps for each fault state, chained. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "study_internal.h"

#define FAIL(...) (snprintf(msg, msgn, __VA_ARGS__), -1)

static int stopped(const study_settings *s) { return study_stop_requested(s); }

/* Step 1: n designs of an optimal (maximin) Latin hypercube over the ranges. */
static int latin_hypercube(const study_settings *s, size_t n, uint64_t seed, study_design *d,
                           double *dmin, char *msg, size_t msgn) {
  sfdopt_lhs *l;
  double *u = malloc(sizeof(double) * STUDY_NV * n);
  int rc = u ? sfdopt_lhs_create(&l, n, STUDY_NV) : SFDOPT_ENOMEM;
  if (rc != SFDOPT_OK) {
    free(u);
    return FAIL("LHS: %s", sfdopt_strerror(rc));
  }
  rc = sfdopt_lhs_set_seed(l, seed);
  for (int j = 0; rc == SFDOPT_OK && j < STUDY_NV; ++j)
    rc = sfdopt_lhs_set_bounds(l, (size_t)j, s->lo[j], s->hi[j], s->lhs_log[j]);
  if (rc == SFDOPT_OK) rc = sfdopt_lhs_generate(l, u);
  if (rc == SFDOPT_OK) rc = sfdopt_lhs_result(l, SFDOPT_LHS_RESULT_MIN_DISTANCE, dmin);
  if (rc == SFDOPT_OK) rc = sfdopt_lhs_scale(l, n, u, u);
  if (rc != SFDOPT_OK) snprintf(msg, msgn, "LHS: %s", sfdopt_lhs_errmsg(l));
  for (size_t i = 0; rc == SFDOPT_OK && i < n; ++i) {
    memset(&d[i], 0, sizeof d[i]);
    d[i].status = RSFD_ECANCELLED; /* until it is simulated */
    snprintf(d[i].why, sizeof d[i].why, "not run");
    for (int j = 0; j < STUDY_NV; ++j) d[i].x[j] = u[STUDY_NV * i + j];
    for (int k = 0; k < STUDY_NH; ++k) d[i].amp[k] = d[i].pred[k] = NAN;
  }
  sfdopt_lhs_destroy(l);
  free(u);
  return rc == SFDOPT_OK ? 0 : -1;
}

/* Step 2 (and 4's simulations): the designs simulated in place; counts the
 * failures and the designs not run. */
static int simulate(const study_settings *s, int st, const char *phase, size_t n,
                    study_design *d, size_t *failed, size_t *cancelled, char *msg, size_t msgn) {
  const study_sim_ctx c = {s, st, phase, NULL, NAN};
  int rc = study_simulate_designs(&c, n, d);
  if (rc == SFDOPT_ECALLBACK && stopped(s)) rc = SFDOPT_OK; /* a stop: the caller sees it */
  *failed = *cancelled = 0;
  for (size_t i = 0; rc == SFDOPT_OK && i < n; ++i) {
    if (d[i].status == RSFD_ECANCELLED) ++*cancelled;
    else if (d[i].status != RSFD_OK) ++*failed;
  }
  return rc == SFDOPT_OK ? 0 : FAIL("the simulations: %s", sfdopt_strerror(rc));
}

/* Step 3: the surrogates of 1X, 2X, 3X on the designs that succeeded, and
 * their LOO predictions of those designs. */
static int surrogates(const study_settings *s, study_state_result *R, char *msg, size_t msgn) {
  const size_t n = R->n_designs;
  double *x = malloc(sizeof(double) * STUDY_NV * n), *a = malloc(sizeof(double) * STUDY_NH * n);
  double *ph = malloc(sizeof(double) * 2 * STUDY_NH * n), *pred = malloc(sizeof(double) * n);
  size_t m = 0;
  int rc = (x && a && ph && pred) ? 0 : FAIL("out of memory for the surrogates");
  for (size_t i = 0; rc == 0 && i < n; ++i)
    if (R->designs[i].status == RSFD_OK) {
      memcpy(&x[STUDY_NV * m], R->designs[i].x, sizeof R->designs[i].x);
      memcpy(&a[STUDY_NH * m], R->designs[i].amp, sizeof R->designs[i].amp);
      memcpy(&ph[2 * STUDY_NH * m], R->designs[i].phasor, sizeof R->designs[i].phasor);
      ++m;
    }
  if (rc == 0 && m < 2 * (STUDY_NV + 1)) {
    size_t i = 0;
    while (i < n && R->designs[i].status == RSFD_OK) ++i;
    rc = FAIL("only %zu of %zu designs could be simulated: too few for a surrogate (design %zu: "
              "%s)", m, n, i, i < n ? R->designs[i].why : "?");
  }
  for (int k = 0; rc == 0 && k < STUDY_NH; ++k) {
    if (study_surrogate_fit(s, m, x, a, ph, k, &R->sur[k], msg, msgn) != SFDOPT_OK ||
        study_surrogate_loo(&R->sur[k], m, a, ph, k, pred) != SFDOPT_OK) {
      rc = -1;
      break;
    }
    for (size_t i = 0, j = 0; i < n; ++i)
      if (R->designs[i].status == RSFD_OK) R->designs[i].pred[k] = pred[j++];
  }
  free(x);
  free(a);
  free(ph);
  free(pred);
  return rc;
}

static int predict_all(const study_settings *s, const study_state_result *R,
                       const double x[STUDY_NV], double amp[STUDY_NH]) {
  for (int k = 0; k < STUDY_NH; ++k) {
    int rc = study_surrogate_predict(s, &R->sur[k], x, &amp[k], NULL);
    if (rc != SFDOPT_OK) return rc;
  }
  return SFDOPT_OK;
}

/* Step 4: surrogate against simulation on the validation designs. */
static int validate(const study_settings *s, study_state_result *R, char *msg, size_t msgn) {
  size_t cancelled;
  if (simulate(s, R->state, "validation", R->n_validation, R->validation,
               &R->n_validation_failed, &cancelled, msg, msgn))
    return -1;
  if (cancelled) return 0; /* the statistics stay NaN: not validated */
  size_t m = 0;
  for (int k = 0; k < STUDY_NH; ++k) R->val_mean[k] = R->val_max[k] = 0, R->val_worst[k] = NAN;
  for (size_t i = 0; i < R->n_validation; ++i) {
    study_design *d = &R->validation[i];
    if (d->status != RSFD_OK) continue;
    if (predict_all(s, R, d->x, d->pred) != SFDOPT_OK)
      return FAIL("the surrogate cannot be evaluated at validation design %zu", i);
    for (int k = 0; k < STUDY_NH; ++k) {
      const double e = fabs(d->pred[k] - d->amp[k]) / d->amp[k];
      R->val_mean[k] += e;
      if (e >= R->val_max[k]) {
        R->val_max[k] = e;
        R->val_worst[k] = d->amp[k];
      }
    }
    ++m;
  }
  for (int k = 0; k < STUDY_NH; ++k) {
    R->val_mean[k] = m ? R->val_mean[k] / (double)m : NAN;
    if (!m) R->val_max[k] = NAN;
  }
  return 0;
}

/* Surrogate objectives on the unit cube. */
typedef struct objective {
  const study_settings *s;
  const study_state_result *R;
  double a0; /* |predicted 1X| at the start (SQP on a linear output) */
} objective;

/* SQP: ln 1X when the surrogate fits ln 1X, else 1X over its value at the
 * start: either way scale-free, so that SQP's tolerances mean the same
 * whatever the amplitude's unit. */
static int sqp_objective(void *ud, const double *u, double *f, double *grad) {
  const objective *o = ud;
  double x[STUDY_NV], a;
  study_to_physical(o->s, NULL, u, x);
  int rc = study_surrogate_predict(o->s, &o->R->sur[0], x, &a, grad);
  if (rc != SFDOPT_OK) return rc;
  const int ln = o->R->sur[0].output == STUDY_LOG;
  const double scale = ln ? a : o->a0;
  *f = ln ? log(a) : a / o->a0;
  if (grad)
    for (int j = 0; j < STUDY_NV; ++j) grad[j] /= scale;
  return 0;
}

static int nsga2_objectives(void *ud, size_t n, const double *U, double *F, double *G) {
  (void)G;
  const objective *o = ud;
  for (size_t i = 0; i < n; ++i) {
    double x[STUDY_NV];
    study_to_physical(o->s, NULL, &U[STUDY_NV * i], x);
    int rc = predict_all(o->s, o->R, x, &F[STUDY_NH * i]);
    if (rc != SFDOPT_OK) return rc;
  }
  return 0;
}

static void clamp_unit(double u[STUDY_NV]) {
  for (int j = 0; j < STUDY_NV; ++j) u[j] = u[j] < 0 ? 0 : u[j] > 1 ? 1 : u[j];
}

/* One SQP run from u (in/out) on the unit cube; f receives the objective. */
static int sqp_from(objective *o, study_state_result *R, const char *label, double u[STUDY_NV],
                    double *f, char *msg, size_t msgn) {
  const double lo[STUDY_NV] = {0, 0, 0}, hi[STUDY_NV] = {1, 1, 1};
  sfdopt_sqp *q;
  int rc = sfdopt_sqp_create(&q, STUDY_NV, 0, 0);
  if (rc != SFDOPT_OK) return FAIL("SQP: %s", sfdopt_strerror(rc));
  rc = sfdopt_sqp_set_bounds(q, lo, hi);
  if (rc == SFDOPT_OK) rc = sfdopt_sqp_set_objective(q, sqp_objective, 1, o);
  if (rc == SFDOPT_OK) rc = sfdopt_sqp_run(q, u, f);
  R->iterations += sfdopt_sqp_iteration_count(q);
  R->evaluations += sfdopt_sqp_evaluation_count(q);
  /* no convergence within the limits still leaves the best point found */
  if (rc != SFDOPT_OK && rc != SFDOPT_ENOCONVERGE) {
    snprintf(msg, msgn, "SQP: %s", sfdopt_sqp_errmsg(q));
    sfdopt_sqp_destroy(q);
    return -1;
  }
  const size_t len = strlen(R->termination);
  snprintf(R->termination + len, sizeof R->termination - len, "%s%s: %s", len ? "; " : "", label,
           sfdopt_sqp_reason_to_string(sfdopt_sqp_termination(q)));
  sfdopt_sqp_destroy(q);
  return 0;
}

/* Step 5, normal state: min 1X by SQP, a local method (the paper's NLPQL is
 * one too), from two starts: the state's start design and the training
 * design of least simulated 1X; the better end point is kept. */
static int optimise_sqp(const study_settings *s, study_state_result *R, char *msg, size_t msgn) {
  objective o = {s, R, 1};
  double u[2][STUDY_NV], f[2], x0[STUDY_NV];
  study_to_unit(s, NULL, R->start, u[0]);
  clamp_unit(u[0]);
  study_to_physical(s, NULL, u[0], x0);
  if (study_surrogate_predict(s, &R->sur[0], x0, &o.a0, NULL) != SFDOPT_OK || !(o.a0 != 0))
    return FAIL("SQP: the 1X surrogate is zero or cannot be evaluated at the start design");
  o.a0 = fabs(o.a0);
  size_t best = 0;
  for (size_t i = 1; i < R->n_designs; ++i)
    if (R->designs[i].status == RSFD_OK &&
        (R->designs[best].status != RSFD_OK || R->designs[i].amp[0] < R->designs[best].amp[0]))
      best = i;
  study_to_unit(s, NULL, R->designs[best].x, u[1]);
  snprintf(R->optimiser, sizeof R->optimiser, "SQP");
  static const char *const FROM[2] = {"from the start design", "from the best training design"};
  for (int i = 0; i < 2; ++i)
    if (sqp_from(&o, R, FROM[i], u[i], &f[i], msg, msgn)) return -1;
  study_to_physical(s, NULL, u[f[1] < f[0]], R->optimum);
  return 0;
}

/* The front's design chosen by the settings' rule; objectives scaled to
 * [0, 1] over the front. start: the predicted amplitudes of the start design
 * (STUDY_CHOICE_IMPROVE keeps to the designs no worse in any of them, when
 * there are such designs). */
static size_t choose(const study_settings *s, size_t n, const double *F,
                     const double start[STUDY_NH]) {
  int any_better = 0;
  for (size_t i = 0; i < n && s->choice == STUDY_CHOICE_IMPROVE; ++i)
    any_better |= F[STUDY_NH * i] <= start[0] && F[STUDY_NH * i + 1] <= start[1] &&
                  F[STUDY_NH * i + 2] <= start[2];
  double lo[STUDY_NH], span[STUDY_NH];
  for (int k = 0; k < STUDY_NH; ++k) {
    double a = INFINITY, b = -INFINITY;
    for (size_t i = 0; i < n; ++i) {
      a = fmin(a, F[STUDY_NH * i + k]);
      b = fmax(b, F[STUDY_NH * i + k]);
    }
    lo[k] = a;
    span[k] = b > a ? b - a : 1;
  }
  size_t best = 0;
  double bestv[STUDY_NH] = {INFINITY, INFINITY, INFINITY};
  for (size_t i = 0; i < n; ++i) {
    double z[STUDY_NH], v[STUDY_NH];
    for (int k = 0; k < STUDY_NH; ++k) z[k] = (F[STUDY_NH * i + k] - lo[k]) / span[k];
    if (any_better && !(F[STUDY_NH * i] <= start[0] && F[STUDY_NH * i + 1] <= start[1] &&
                        F[STUDY_NH * i + 2] <= start[2]))
      continue;
    if (s->choice == STUDY_CHOICE_IDEAL || s->choice == STUDY_CHOICE_IMPROVE) {
      v[0] = 0;
      for (int k = 0; k < STUDY_NH; ++k) v[0] += s->weights[k] * z[k] * z[k];
      v[1] = v[2] = 0;
    } else { /* lexicographic: the chosen harmonic, then the others in order */
      const int first = (int)s->choice - 1;
      v[0] = z[first];
      for (int k = 0, m = 1; k < STUDY_NH; ++k)
        if (k != first) v[m++] = z[k];
    }
    int better = 0;
    for (int k = 0; k < STUDY_NH; ++k)
      if (v[k] != bestv[k]) {
        better = v[k] < bestv[k];
        break;
      }
    if (better) {
      best = i;
      memcpy(bestv, v, sizeof v);
    }
  }
  return best;
}

/* Step 5, faulted states: NSGA-II on the predicted (1X, 2X, 3X). */
static int optimise_nsga2(const study_settings *s, study_state_result *R, char *msg,
                          size_t msgn) {
  const double lo[STUDY_NV] = {0, 0, 0}, hi[STUDY_NV] = {1, 1, 1};
  objective o = {s, R, 1};
  sfdopt_nsga2 *g;
  int rc = sfdopt_nsga2_create(&g, STUDY_NV, STUDY_NH, 0);
  if (rc != SFDOPT_OK) return FAIL("NSGA-II: %s", sfdopt_strerror(rc));
  const struct {
    sfdopt_nsga2_param p;
    double v;
  } opt[] = {{SFDOPT_NSGA2_POPULATION, (double)s->population},
             {SFDOPT_NSGA2_GENERATIONS, (double)s->generations},
             {SFDOPT_NSGA2_CROSSOVER_PROB, s->crossover_prob},
             {SFDOPT_NSGA2_ETA_C, s->eta_c},
             {SFDOPT_NSGA2_ETA_M, s->eta_m}};
  for (size_t i = 0; rc == SFDOPT_OK && i < sizeof opt / sizeof opt[0]; ++i)
    rc = sfdopt_nsga2_set(g, opt[i].p, opt[i].v);
  if (rc == SFDOPT_OK) rc = sfdopt_nsga2_set_bounds(g, lo, hi);
  if (rc == SFDOPT_OK) rc = sfdopt_nsga2_set_seed(g, s->seed);
  if (rc == SFDOPT_OK) rc = sfdopt_nsga2_set_batch_objective(g, nsga2_objectives, &o);
  if (rc == SFDOPT_OK) rc = sfdopt_nsga2_run(g);
  snprintf(R->optimiser, sizeof R->optimiser, "NSGA-II");
  if (rc != SFDOPT_OK) {
    snprintf(msg, msgn, "NSGA-II: %s", sfdopt_nsga2_errmsg(g));
    sfdopt_nsga2_destroy(g);
    return -1;
  }
  const size_t nf = sfdopt_nsga2_front_count(g), *front = sfdopt_nsga2_front(g);
  const double *X = sfdopt_nsga2_population_x(g), *F = sfdopt_nsga2_population_f(g);
  R->front_x = malloc(sizeof(double) * STUDY_NV * (nf ? nf : 1));
  R->front_pred = malloc(sizeof(double) * STUDY_NH * (nf ? nf : 1));
  if (!R->front_x || !R->front_pred || nf == 0) {
    sfdopt_nsga2_destroy(g);
    return FAIL(nf ? "NSGA-II: out of memory for the front" : "NSGA-II: an empty front");
  }
  R->n_front = nf;
  for (size_t i = 0; i < nf; ++i) {
    study_to_physical(s, NULL, &X[STUDY_NV * front[i]], &R->front_x[STUDY_NV * i]);
    memcpy(&R->front_pred[STUDY_NH * i], &F[STUDY_NH * front[i]], sizeof(double) * STUDY_NH);
  }
  double start[STUDY_NH];
  if (predict_all(s, R, R->start, start) != SFDOPT_OK) {
    sfdopt_nsga2_destroy(g);
    return FAIL("the surrogate cannot be evaluated at the start design");
  }
  R->chosen = choose(s, nf, R->front_pred, start);
  /* every rule's pick, the settings' own first, to be simulated beside it */
  R->n_alt = 0;
  for (int c = -1; c < STUDY_N_CHOICES; ++c) {
    if (c == (int)s->choice) continue;
    study_settings t = *s;
    t.choice = c < 0 ? s->choice : (study_choice)c;
    study_alternative *a = &R->alt[R->n_alt++];
    memset(a, 0, sizeof *a);
    a->choice = t.choice;
    a->index = c < 0 ? R->chosen : choose(&t, nf, R->front_pred, start);
    memcpy(a->d.x, &R->front_x[STUDY_NV * a->index], sizeof a->d.x);
    memcpy(a->d.pred, &R->front_pred[STUDY_NH * a->index], sizeof a->d.pred);
    a->d.status = RSFD_ECANCELLED;
  }
  memcpy(R->optimum, &R->front_x[STUDY_NV * R->chosen], sizeof R->optimum);
  snprintf(R->termination, sizeof R->termination, "%zu generations", s->generations);
  R->iterations = s->generations;
  R->evaluations = (size_t)sfdopt_nsga2_evaluation_count(g);
  sfdopt_nsga2_destroy(g);
  return 0;
}

/* One-parameter sensitivity of the surrogates through the optimum. */
static int sensitivity(const study_settings *s, study_state_result *R, char *msg, size_t msgn) {
  const size_t np = s->sensitivity_points;
  R->n_sens = np;
  for (int j = 0; j < STUDY_NV; ++j) {
    if (!(R->sens[j] = malloc(sizeof(double) * 4 * np))) return FAIL("out of memory");
    for (size_t i = 0; i < np; ++i) {
      const double t = (double)i / (double)(np - 1);
      /* along variable j, laid out as its designs are; the others at the optimum */
      const double u[STUDY_NV] = {t, t, t};
      double x[STUDY_NV], xt[STUDY_NV];
      study_to_physical(s, s->lhs_log, u, xt);
      memcpy(x, R->optimum, sizeof x);
      x[j] = xt[j];
      double *row = &R->sens[j][4 * i];
      row[0] = x[j];
      if (predict_all(s, R, x, row + 1) != SFDOPT_OK)
        for (int k = 0; k < STUDY_NH; ++k) row[1 + k] = NAN;
    }
  }
  return 0;
}

/* Step 6: the start design and the optimum simulated again, side by side
 * on two threads when there are two. */
typedef struct verify_job {
  const study_settings *s;
  int st;
  study_design *d;
  study_record *rec;
} verify_job;

static void *verify_worker(void *arg) {
  verify_job *j = arg;
  study_simulate_record(j->s, j->st, j->d, j->rec);
  return NULL;
}

static void verify(const study_settings *s, study_state_result *R) {
  memset(&R->before, 0, sizeof R->before);
  memset(&R->after, 0, sizeof R->after);
  memcpy(R->before.x, R->start, sizeof R->start);
  memcpy(R->after.x, R->optimum, sizeof R->optimum);
  verify_job a = {s, R->state, &R->before, &R->before_rec};
  verify_job b = {s, R->state, &R->after, &R->after_rec};
  pthread_t t;
  const int two = s->threads > 1 && pthread_create(&t, NULL, verify_worker, &a) == 0;
  if (!two) verify_worker(&a);
  verify_worker(&b);
  if (two) pthread_join(t, NULL);
  predict_all(s, R, R->before.x, R->before.pred);
  predict_all(s, R, R->after.x, R->after.pred);
  for (size_t i = 1; s->progress && i <= 2; ++i)
    s->progress(s->progress_data, rsfd_reference_state_name(R->state), "verification", i, 2);
}

/* The other rules' picks from the front, simulated in one batch; a design
 * picked twice is simulated once, the settings' own pick is the verified one. */
static int alternatives(const study_settings *s, study_state_result *R, char *msg, size_t msgn) {
  study_design d[STUDY_N_CHOICES];
  size_t first[STUDY_N_CHOICES], n = 0, failed, cancelled;
  for (size_t i = 1; i < R->n_alt; ++i) { /* first[i]: i's row in d, or n_alt if the chosen */
    first[i] = R->alt[i].index == R->alt[0].index ? R->n_alt : n;
    for (size_t j = 1; j < i && first[i] == n; ++j)
      if (R->alt[j].index == R->alt[i].index) first[i] = first[j];
    if (first[i] == n) d[n++] = R->alt[i].d;
  }
  if (n && simulate(s, R->state, "alternatives", n, d, &failed, &cancelled, msg, msgn)) return -1;
  /* the picks not simulated again count as done for the progress line */
  for (size_t i = n + 1; s->progress && i < R->n_alt; ++i)
    s->progress(s->progress_data, rsfd_reference_state_name(R->state), "alternatives", n, n);
  if (R->n_alt) {
    memcpy(R->alt[0].d.amp, R->after.amp, sizeof R->after.amp);
    R->alt[0].d.status = R->after.status;
    memcpy(R->alt[0].d.why, R->after.why, sizeof R->after.why);
  }
  for (size_t i = 1; i < R->n_alt; ++i) {
    const study_design *src = first[i] == R->n_alt ? &R->alt[0].d : &d[first[i]];
    memcpy(R->alt[i].d.amp, src->amp, sizeof src->amp);
    R->alt[i].d.status = src->status;
    memcpy(R->alt[i].d.why, src->why, sizeof src->why);
  }
  return 0;
}

size_t study_simulation_count(const study_settings *s) {
  size_t n = 0;
  for (size_t i = 0; i < s->n_states; ++i)
    n += s->samples + s->validation + 2 + (s->states[i] != RSFD_STATE_NORMAL ? STUDY_N_CHOICES - 1 : 0);
  return n;
}

static int run_state(const study_settings *s, study_state_result *R, char *msg, size_t msgn) {
  double t0;
  const size_t n = s->samples, nv = s->validation;
  R->n_designs = n;
  R->n_validation = nv;
  for (int k = 0; k < STUDY_NH; ++k) /* no validation yet */
    R->val_mean[k] = R->val_max[k] = R->val_worst[k] = NAN;
  R->designs = calloc(n, sizeof *R->designs);
  R->validation = calloc(nv, sizeof *R->validation);
  if (!R->designs || !R->validation) return FAIL("out of memory for %zu designs", n + nv);
  t0 = study_now();
  /* the validation designs come from an independent hypercube (seed + 1000) */
  if (latin_hypercube(s, n, s->seed, R->designs, &R->lhs_min_distance, msg, msgn) ||
      latin_hypercube(s, nv, s->seed + 1000, R->validation, &R->validation_min_distance, msg,
                      msgn))
    return -1;
  R->t_design = study_now() - t0;
  t0 = study_now();
  if (simulate(s, R->state, "designs", n, R->designs, &R->n_failed, &R->n_cancelled, msg, msgn))
    return -1;
  R->t_simulation = study_now() - t0;
  if (stopped(s)) return 0;
  t0 = study_now();
  if (surrogates(s, R, msg, msgn)) return -1;
  R->t_surrogate = study_now() - t0;
  t0 = study_now();
  if (validate(s, R, msg, msgn)) return -1;
  R->t_simulation += study_now() - t0;
  if (stopped(s)) return 0;
  t0 = study_now();
  if ((R->state == RSFD_STATE_NORMAL ? optimise_sqp : optimise_nsga2)(s, R, msg, msgn))
    return -1;
  if (predict_all(s, R, R->optimum, R->optimum_pred) != SFDOPT_OK)
    return FAIL("the surrogate cannot be evaluated at the optimum");
  if (sensitivity(s, R, msg, msgn)) return -1;
  R->t_optimisation = study_now() - t0;
  t0 = study_now();
  verify(s, R);
  if (alternatives(s, R, msg, msgn)) return -1;
  R->t_simulation += study_now() - t0;
  R->complete = !stopped(s);
  return 0;
}

int study_run(const study_settings *s, study_result *r) {
  double t0;
  t0 = study_now();
  memset(r, 0, sizeof *r);
  r->settings = *s;
  if (study_settings_check(s, r->msg, sizeof r->msg)) return -1;
  double start[STUDY_NV];
  memcpy(start, s->start, sizeof start);
  int rc = 0;
  for (size_t i = 0; i < s->n_states && rc == 0 && !stopped(s); ++i) {
    study_state_result *R = &r->st[i];
    R->state = s->states[i];
    memcpy(R->start, s->chain ? start : s->start, sizeof start);
    ++r->n_states;
    rc = run_state(s, R, r->msg, sizeof r->msg);
    if (rc == 0 && R->complete) memcpy(start, R->optimum, sizeof start);
  }
  r->stopped = stopped(s) != 0;
  r->t_total = study_now() - t0;
  return rc;
}

void study_result_free(study_result *r) {
  for (size_t i = 0; i < STUDY_MAX_STATES; ++i) {
    study_state_result *R = &r->st[i];
    free(R->designs);
    free(R->validation);
    free(R->front_x);
    free(R->front_pred);
    for (int k = 0; k < STUDY_NH; ++k) study_surrogate_free(&R->sur[k]);
    for (int j = 0; j < STUDY_NV; ++j) free(R->sens[j]);
    study_record_free(&R->before_rec);
    study_record_free(&R->after_rec);
  }
  memset(r->st, 0, sizeof r->st);
  r->n_states = 0;
}
