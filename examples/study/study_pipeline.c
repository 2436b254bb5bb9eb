/* The study pipeline (study.h): each fault state is one run of libsfdopt's
 * study engine (rotorsfd/sfdopt/study.h) with the rotor simulator as its
 * evaluator (study_evaluate); this file sets the engine up from the settings,
 * chains the states and copies each run's results into study_result for the
 * report. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "study_internal.h"

#define FAIL(...) (snprintf(msg, msgn, __VA_ARGS__), -1)

/* The engine's progress: the wall time of the parts, and the stop flag. */
typedef struct run_clock {
  const study_settings *s;
  study_state_result *R;
  double t0;
  study_eval_ctx *ctx; /* the evaluator's */
  double t_eval;       /* seconds in the evaluator since the step began */
} run_clock;

/* study_evaluate, timed: the validation step holds the infill rounds'
 * refits beside its simulations, which the report's timings tell apart. */
static int timed_evaluate(void *ud, int phase, size_t n, const double *x, double *y, double *c,
                          int *status, char *why, size_t why_size) {
  run_clock *clk = ud;
  const double t = study_now();
  const int rc = study_evaluate(clk->ctx, phase, n, x, y, c, status, why, why_size);
  clk->t_eval += study_now() - t;
  return rc;
}

static int on_step(void *ud, int step, int done) {
  run_clock *c = ud;
  const double now = study_now();
  if (!done) {
    c->t0 = now;
    c->t_eval = 0;
  } else {
    const double dt = now - c->t0;
    switch (step) {
      case SFDOPT_STUDY_STEP_LHS: c->R->t_design += dt; break;
      case SFDOPT_STUDY_STEP_VALIDATION: /* the simulations, then the infill's refits */
        c->R->t_simulation += c->t_eval;
        c->R->t_surrogate += dt - c->t_eval;
        break;
      case SFDOPT_STUDY_STEP_EVALUATION:
      case SFDOPT_STUDY_STEP_VERIFICATION: c->R->t_simulation += dt; break;
      case SFDOPT_STUDY_STEP_SURROGATES: c->R->t_surrogate += dt; break;
      default: c->R->t_optimisation += dt; break;
    }
  }
  return study_stop_requested(c->s) ? 1 : 0;
}

/* The rule of state st as the engine numbers it (rule_pick's rule), and
 * the engine's CHOICE and CHOICE_OBJECTIVE: MIN of the settings' objective
 * where the state optimises it, else the ideal rule. */
static size_t state_rule(const study_settings *s, size_t st, int *choice, size_t *rank) {
  *choice = (int)s->choice;
  *rank = 0;
  if (s->choice != STUDY_CHOICE_MIN) return (size_t)s->choice;
  for (size_t k = 0, global = 0, local = 0; k < s->nout; ++k) {
    const int own = s->state[st].role[k] == SFDOPT_STUDY_OBJECTIVE;
    if (s->out[k].role == SFDOPT_STUDY_OBJECTIVE && global++ == s->choice_objective && own) {
      *rank = local;
      return 2 + local;
    }
    local += own;
  }
  *choice = STUDY_CHOICE_IDEAL;
  return 0;
}

/* The engine of state st, set up from the settings, starting from start. */
static int configure(const study_settings *s, size_t st, const double *start, sfdopt_study *h,
                     study_eval_ctx *ctx, run_clock *clk, char *msg, size_t msgn) {
  const study_state_def *sd = &s->state[st];
  int rc = SFDOPT_OK;
  for (size_t j = 0; rc == SFDOPT_OK && j < s->nv; ++j) {
    const study_var_def *v = &s->var[j];
    rc = sfdopt_study_set_variable(h, j, v->name, v->lo, v->hi,
                                   v->log ? SFDOPT_STUDY_LOG : SFDOPT_STUDY_LINEAR);
  }
  for (size_t k = 0; rc == SFDOPT_OK && k < s->nout; ++k) {
    const study_output_def *o = &s->out[k];
    const int role = sd->role[k];
    const int is_con = role == SFDOPT_STUDY_UPPER || role == SFDOPT_STUDY_LOWER;
    rc = sfdopt_study_set_output(h, k, o->name, (sfdopt_study_role)role, is_con ? o->limit : 0,
                                 role == SFDOPT_STUDY_OBJECTIVE ? o->weight : 1,
                                 (size_t)study_outputs_components(s, k));
  }
  int choice;
  size_t rank;
  state_rule(s, st, &choice, &rank);
  const struct {
    sfdopt_study_param p;
    double v;
  } opt[] = {{SFDOPT_STUDY_SAMPLES, (double)s->samples},
             {SFDOPT_STUDY_VALIDATION, (double)s->validation},
             {SFDOPT_STUDY_POPULATION, (double)s->population},
             {SFDOPT_STUDY_GENERATIONS, (double)s->generations},
             {SFDOPT_STUDY_CROSSOVER_PROB, s->crossover_prob},
             {SFDOPT_STUDY_ETA_C, s->eta_c},
             {SFDOPT_STUDY_ETA_M, s->eta_m},
             {SFDOPT_STUDY_CHOICE, (double)choice},
             {SFDOPT_STUDY_CHOICE_OBJECTIVE, (double)rank},
             {SFDOPT_STUDY_KERNEL, (double)s->kernel},
             {SFDOPT_STUDY_OUTPUT_TRANSFORM, (double)s->output_transform},
             {SFDOPT_STUDY_INPUT_MAP, (double)s->input_map},
             {SFDOPT_STUDY_SENSITIVITY_POINTS, (double)s->sensitivity_points},
             {SFDOPT_STUDY_SURROGATE_FAMILIES,
              s->kriging ? SFDOPT_STUDY_FAMILY_RBF | SFDOPT_STUDY_FAMILY_GP
                         : SFDOPT_STUDY_FAMILY_RBF},
             {SFDOPT_STUDY_INFILL_BUDGET, (double)s->infill_budget},
             {SFDOPT_STUDY_INFILL_TARGET, s->infill_target},
             {SFDOPT_STUDY_INFILL_BATCH, (double)s->infill_batch},
             {SFDOPT_STUDY_INFILL_CRITERION, (double)s->infill_criterion},
             /* the surrogates' fits on the simulations' threads (the same bytes) */
             {SFDOPT_STUDY_THREADS, (double)s->threads}};
  for (size_t i = 0; rc == SFDOPT_OK && i < sizeof opt / sizeof opt[0]; ++i)
    rc = sfdopt_study_set(h, opt[i].p, opt[i].v);
  if (rc == SFDOPT_OK) rc = sfdopt_study_set_start(h, start);
  if (rc == SFDOPT_OK) rc = sfdopt_study_set_seed(h, s->seed);
  clk->ctx = ctx;
  if (rc == SFDOPT_OK) rc = sfdopt_study_set_evaluator(h, timed_evaluate, clk);
  if (rc == SFDOPT_OK) rc = sfdopt_study_set_progress_callback(h, on_step, clk);
  return rc == SFDOPT_OK ? 0 : FAIL("state %s: %s", sd->name, sfdopt_study_errmsg(h));
}

/* Design i of a phase as the report keeps it: outputs, phasors (the
 * components of the harmonic outputs, in output order), prediction,
 * constraints met, and the simulator's message. */
static void copy_design(const study_settings *s, const sfdopt_study *h, sfdopt_study_phase ph,
                        size_t i, study_design *d) {
  double c[2 * STUDY_MAX_OUTPUTS];
  memset(d, 0, sizeof *d);
  sfdopt_study_design(h, ph, i, d->x, d->y, d->pred, &d->status);
  const int has_c = sfdopt_study_design_components(h, ph, i, c) == SFDOPT_OK;
  for (size_t k = 0, off = 0; k < s->nout; ++k) {
    d->phasor[k][0] = d->phasor[k][1] = NAN;
    if (study_outputs_components(s, k) != 2) continue;
    if (has_c && d->status == RSFD_OK) {
      d->phasor[k][0] = c[off];
      d->phasor[k][1] = c[off + 1];
    }
    off += 2;
  }
  const char *why = sfdopt_study_design_message(h, ph, i);
  snprintf(d->why, sizeof d->why, "%s", why ? why : "");
  if (d->status == SFDOPT_STUDY_NOT_EVALUATED) { /* its batch never ran: a stop */
    d->status = RSFD_ECANCELLED;
    snprintf(d->why, sizeof d->why, "not run: the study was stopped");
  } else if (d->status == SFDOPT_STUDY_NOT_FINITE) {
    d->status = RSFD_ENONFINITE;
  }
  if (sfdopt_study_design_feasible(h, ph, i, &d->met) != SFDOPT_OK) d->met = -1;
}

static int copy_phase(const study_settings *s, const sfdopt_study *h, sfdopt_study_phase ph,
                      study_design **out, size_t *n, size_t *failed, size_t *cancelled) {
  *n = sfdopt_study_design_count(h, ph);
  *failed = 0;
  if (cancelled) *cancelled = 0;
  free(*out);
  *out = *n ? calloc(*n, sizeof **out) : NULL;
  if (*n && !*out) return -1;
  for (size_t i = 0; i < *n; ++i) {
    copy_design(s, h, ph, i, &(*out)[i]);
    const int st = (*out)[i].status;
    if (st == RSFD_ECANCELLED && cancelled) ++*cancelled;
    else if (st != RSFD_OK) ++*failed;
  }
  return 0;
}

/* Field f of output k's surrogate, or fallback before there is one. */
static double surrogate_field(const sfdopt_study *h, size_t k, sfdopt_study_surrogate_field f,
                              double fallback) {
  double v;
  return sfdopt_study_surrogate_get(h, k, f, &v) == SFDOPT_OK ? v : fallback;
}

static double result_of(const sfdopt_study *h, sfdopt_study_result_id id) {
  double v = NAN;
  sfdopt_study_result(h, id, &v);
  return v;
}

/* The rules as the report lists them: the settings' own first, then ideal,
 * min of each objective in output order, improve. */
static void copy_rules(const study_settings *s, const sfdopt_study *h, study_state_result *R) {
  size_t obj[STUDY_MAX_OUTPUTS], nobj = 0;
  for (size_t k = 0; k < s->nout; ++k)
    if (s->state[R->state].role[k] == SFDOPT_STUDY_OBJECTIVE) obj[nobj++] = k;
  size_t order[STUDY_MAX_RULES], n = 0; /* engine rule numbers */
  order[n++] = 0;
  for (size_t k = 0; k < nobj; ++k) order[n++] = 2 + k;
  order[n++] = 1;
  int choice;
  size_t rank;
  const size_t own = state_rule(s, R->state, &choice, &rank);
  R->n_alt = 0;
  for (int pass = 0; pass < 2; ++pass)
    for (size_t r = 0; r < n; ++r) {
      if ((pass == 0) != (order[r] == own)) continue;
      size_t fi, row;
      if (sfdopt_study_rule_pick(h, order[r], &fi, &row) != SFDOPT_OK) continue;
      study_alternative *a = &R->alt[R->n_alt++];
      memset(a, 0, sizeof *a);
      a->choice = order[r] == 0 ? STUDY_CHOICE_IDEAL
                  : order[r] == 1 ? STUDY_CHOICE_IMPROVE
                                  : STUDY_CHOICE_MIN;
      a->objective = order[r] >= 2 ? obj[order[r] - 2] : 0;
      a->index = fi;
      copy_design(s, h, SFDOPT_STUDY_PHASE_VERIFICATION, row, &a->d);
      sfdopt_study_front(h, fi, a->d.x, a->d.pred);
    }
}

/* Everything the report needs from the engine's run, up to the step it reached. */
static int copy_results(const study_settings *s, const sfdopt_study *h, study_state_result *R,
                        char *msg, size_t msgn) {
  const double step = result_of(h, SFDOPT_STUDY_RESULT_STEP);
  if (copy_phase(s, h, SFDOPT_STUDY_PHASE_DESIGNS, &R->designs, &R->n_designs, &R->n_failed,
                 &R->n_cancelled) ||
      copy_phase(s, h, SFDOPT_STUDY_PHASE_VALIDATION, &R->validation, &R->n_validation,
                 &R->n_validation_failed, &R->n_validation_cancelled))
    return FAIL("out of memory for the designs");
  R->lhs_min_distance = result_of(h, SFDOPT_STUDY_RESULT_LHS_MIN_DISTANCE);
  R->validation_min_distance = result_of(h, SFDOPT_STUDY_RESULT_VALIDATION_MIN_DISTANCE);
  for (size_t k = 0; k < s->nout; ++k) {
    study_surrogate *u = &R->sur[k];
    u->kernel = (int)surrogate_field(h, k, SFDOPT_STUDY_SURROGATE_KERNEL, 0);
    u->output = (int)surrogate_field(h, k, SFDOPT_STUDY_SURROGATE_TRANSFORM, STUDY_LINEAR);
    u->input_map = (int)surrogate_field(h, k, SFDOPT_STUDY_SURROGATE_INPUT_MAP, STUDY_LINEAR);
    u->input_log = u->input_map == STUDY_LOG;
    u->epsilon = surrogate_field(h, k, SFDOPT_STUDY_SURROGATE_EPSILON, NAN);
    u->candidates = (size_t)surrogate_field(h, k, SFDOPT_STUDY_SURROGATE_CANDIDATES, 0);
    u->loo_mean = surrogate_field(h, k, SFDOPT_STUDY_SURROGATE_LOO_MEAN, NAN);
    u->loo_max = surrogate_field(h, k, SFDOPT_STUDY_SURROGATE_LOO_MAX, NAN);
    R->val_mean[k] = surrogate_field(h, k, SFDOPT_STUDY_SURROGATE_VALIDATION_MEAN, NAN);
    R->val_max[k] = surrogate_field(h, k, SFDOPT_STUDY_SURROGATE_VALIDATION_MAX, NAN);
    R->val_worst[k] = surrogate_field(h, k, SFDOPT_STUDY_SURROGATE_VALIDATION_WORST, NAN);
  }
  /* the infill designs follow the hypercube's, also in a round that stopped */
  R->n_infill = R->n_designs > s->samples ? R->n_designs - s->samples : 0;
  if (step < SFDOPT_STUDY_STEP_VALIDATION) return 0;
  const size_t nr = sfdopt_study_round_count(h);
  R->round_designs = malloc(sizeof *R->round_designs * (nr ? nr : 1));
  R->round_max = malloc(sizeof *R->round_max * s->nout * (nr ? nr : 1));
  if (!R->round_designs || !R->round_max) return FAIL("out of memory for the infill rounds");
  for (size_t r = 0; r < nr; ++r)
    sfdopt_study_round(h, r, &R->round_designs[r], NULL, &R->round_max[s->nout * r]);
  R->n_rounds = nr;
  R->target_met = (int)result_of(h, SFDOPT_STUDY_RESULT_INFILL_TARGET_MET);
  snprintf(R->infill_end, sizeof R->infill_end, "%s", sfdopt_study_infill_end(h));
  if (step < SFDOPT_STUDY_STEP_OPTIMISATION) return 0;
  const int opt = (int)result_of(h, SFDOPT_STUDY_RESULT_OPTIMISER);
  snprintf(R->optimiser, sizeof R->optimiser, "%s", sfdopt_study_optimiser_name(opt));
  snprintf(R->termination, sizeof R->termination, "%s", sfdopt_study_termination(h));
  R->iterations = (size_t)result_of(h, SFDOPT_STUDY_RESULT_ITERATIONS);
  R->evaluations = (size_t)result_of(h, SFDOPT_STUDY_RESULT_SURROGATE_EVALUATIONS);
  if (sfdopt_study_optimum(h, R->optimum, R->optimum_pred) != SFDOPT_OK) return 0;
  if (opt == SFDOPT_STUDY_OPTIMISER_NSGA2) {
    const size_t nf = sfdopt_study_front_count(h);
    R->front_x = malloc(sizeof(double) * s->nv * (nf ? nf : 1));
    R->front_pred = malloc(sizeof(double) * s->nout * (nf ? nf : 1));
    if (!R->front_x || !R->front_pred) return FAIL("out of memory for the front");
    R->n_front = nf;
    for (size_t i = 0; i < nf; ++i)
      sfdopt_study_front(h, i, &R->front_x[s->nv * i], &R->front_pred[s->nout * i]);
    size_t row;
    int choice;
    size_t rank;
    const size_t own = state_rule(s, R->state, &choice, &rank);
    if (sfdopt_study_rule_pick(h, own, &R->chosen, &row) != SFDOPT_OK) R->chosen = 0;
  }
  if (step < SFDOPT_STUDY_STEP_VERIFICATION) return 0;
  copy_design(s, h, SFDOPT_STUDY_PHASE_VERIFICATION, 0, &R->before);
  copy_design(s, h, SFDOPT_STUDY_PHASE_VERIFICATION, 1, &R->after);
  if (opt == SFDOPT_STUDY_OPTIMISER_NSGA2) copy_rules(s, h, R);
  if (step < SFDOPT_STUDY_STEP_SENSITIVITY) return 0;
  for (size_t j = 0; j < s->nv; ++j) {
    size_t np;
    const double *data;
    if (sfdopt_study_sensitivity(h, j, &np, &data) != SFDOPT_OK) continue;
    const size_t w = 1 + s->nout;
    if (!(R->sens[j] = malloc(sizeof(double) * w * (np ? np : 1))))
      return FAIL("out of memory for the sensitivity");
    memcpy(R->sens[j], data, sizeof(double) * w * np);
    R->n_sens = np;
  }
  return 0;
}

/* The stop flag (set by a signal handler) seen inside the engine's steps
 * too: the engine checks its own force-stop within SQP and NSGA-II, so a
 * watcher thread passes the flag on while a run lasts. */
typedef struct stop_watch {
  const study_settings *s;
  sfdopt_study *h;
  int done; /* written by the running thread, read by the watcher (atomic) */
} stop_watch;

static void *watch_stop(void *arg) {
  stop_watch *w = arg;
  const struct timespec nap = {0, 20 * 1000 * 1000};
  while (!__atomic_load_n(&w->done, __ATOMIC_ACQUIRE)) {
    if (study_stop_requested(w->s)) {
      sfdopt_study_force_stop(w->h);
      break;
    }
    nanosleep(&nap, NULL);
  }
  return NULL;
}

/* sfdopt_study_run with the stop flag watched (where a thread can be had). */
static int run_watched(const study_settings *s, sfdopt_study *h) {
  if (!s->stop) return sfdopt_study_run(h);
  stop_watch w = {s, h, 0};
  pthread_t t;
  const int watched = pthread_create(&t, NULL, watch_stop, &w) == 0;
  const int rc = sfdopt_study_run(h);
  if (watched) {
    __atomic_store_n(&w.done, 1, __ATOMIC_RELEASE);
    pthread_join(t, NULL);
  }
  return rc;
}

/* One state: the engine run, its results copied. */
static int run_state(const study_settings *s, study_state_result *R, const double *start,
                     char *msg, size_t msgn) {
  memcpy(R->start, start, sizeof(double) * s->nv);
  for (size_t k = 0; k < STUDY_MAX_OUTPUTS; ++k) /* not validated yet */
    R->val_mean[k] = R->val_max[k] = R->val_worst[k] = NAN;
  sfdopt_study *h;
  if (sfdopt_study_create(&h, s->nv, s->nout) != SFDOPT_OK)
    return FAIL("state %s: cannot create the study engine", s->state[R->state].name);
  R->engine = h;
  study_eval_ctx ctx = {s, R->state, {&R->before_rec, &R->after_rec}, &R->tally};
  run_clock clk = {s, R, 0, &ctx, 0};
  if (configure(s, R->state, start, h, &ctx, &clk, msg, msgn)) return -1;
  const int rc = run_watched(s, h);
  if (copy_results(s, h, R, msg, msgn)) return -1;
  if (rc == SFDOPT_ECANCELLED && study_stop_requested(s)) return 0;
  if (rc != SFDOPT_OK)
    return FAIL("state %s: %s", s->state[R->state].name, sfdopt_study_errmsg(h));
  R->complete = !study_stop_requested(s);
  return 0;
}

size_t study_simulation_count(const study_settings *s) {
  size_t n = 0;
  for (size_t i = 0; i < s->n_states; ++i) {
    size_t nobj = 0;
    for (size_t k = 0; k < s->nout; ++k) nobj += s->state[i].role[k] == SFDOPT_STUDY_OBJECTIVE;
    /* start and optimum, and with NSGA-II every other rule's pick at most */
    n += s->samples + s->validation + 2 + (nobj > 1 ? nobj + 1 : 0);
  }
  return n;
}

int study_run(const study_settings *s, study_result *r) {
  const double t0 = study_now();
  memset(r, 0, sizeof *r);
  r->settings = *s;
  if (study_settings_check(s, r->msg, sizeof r->msg)) return -1;
  double start[STUDY_MAX_VARS];
  memcpy(start, s->start, sizeof start);
  int rc = 0;
  for (size_t i = 0; i < s->n_states && rc == 0 && !study_stop_requested(s); ++i) {
    study_state_result *R = &r->st[i];
    R->state = i;
    ++r->n_states;
    rc = run_state(s, R, s->chain ? start : s->start, r->msg, sizeof r->msg);
    if (rc == 0 && R->complete) memcpy(start, R->optimum, sizeof start);
  }
  r->stopped = study_stop_requested(s) != 0;
  r->t_total = study_now() - t0;
  return rc;
}

void study_result_free(study_result *r) {
  for (size_t i = 0; i < STUDY_MAX_STATES; ++i) {
    study_state_result *R = &r->st[i];
    free(R->designs);
    free(R->validation);
    free(R->front_x);
    free(R->round_designs);
    free(R->round_max);
    free(R->front_pred);
    for (size_t j = 0; j < STUDY_MAX_VARS; ++j) free(R->sens[j]);
    study_record_free(&R->before_rec);
    study_record_free(&R->after_rec);
    sfdopt_study_destroy(R->engine);
  }
  memset(r->st, 0, sizeof r->st);
  r->n_states = 0;
}
