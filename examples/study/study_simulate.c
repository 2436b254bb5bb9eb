/* The study's simulations (study_outputs.h): a batch of designs on all
 * cores, as the engine's evaluation callback.
 *
 * Each worker thread owns one simulation of the state, on its own copy of
 * the model, and reuses it from design to design: a design only changes the
 * parameters its variables set (study_spec_apply), and each run starts
 * afresh (rsfd_sim_run solves the static problem for the new design, starts
 * from it and empties the records and statistics). Designs are handed out
 * one at a time under a lock, and each result is written to its own row
 * only, so the results do not depend on the thread count or the order in
 * which threads finish. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "study_outputs.h"
#include "study_spec.h"

double study_now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* rsfd_progress_fn: cancel the running simulation once a stop is requested. */
static int cancel_on_stop(void *userdata, double fraction) {
  (void)fraction;
  return study_stop_requested(userdata);
}

static int set_sim(const study_settings *s, rsfd_sim *sim) {
  const int acc = s->harmonic_tol > 0;
  const long spr = s->steps_per_rev >= 0 ? s->steps_per_rev : acc ? STUDY_START_STEPS : -1;
  const long rec = s->record_revs >= 0 ? s->record_revs : acc ? STUDY_MIN_RECORD : -1;
  int rc = RSFD_OK;
  if (spr >= 0) rc = rsfd_sim_set(sim, RSFD_SIM_STEPS_PER_REV, (double)spr);
  if (rc == RSFD_OK && s->transient_revs >= 0)
    rc = rsfd_sim_set(sim, RSFD_SIM_TRANSIENT_REVS, (double)s->transient_revs);
  if (rc == RSFD_OK && rec >= 0) rc = rsfd_sim_set(sim, RSFD_SIM_RECORD_REVS, (double)rec);
  if (rc == RSFD_OK && acc) rc = rsfd_sim_set(sim, RSFD_SIM_HARMONIC_TOL, s->harmonic_tol);
  if (rc == RSFD_OK && acc) rc = rsfd_sim_set(sim, RSFD_SIM_HARMONIC_FLOOR, s->harmonic_floor);
  if (rc == RSFD_OK) rc = rsfd_sim_set_progress_callback(sim, cancel_on_stop, (void *)s);
  return rc;
}

/* The simulation of state st for one worker, on a copy of the user's model
 * or on the reference model in the state's model state, prepared for the
 * outputs; the reason in why if it cannot be made. */
static int make_sim(const study_settings *s, size_t st, rsfd_sim **simp, study_probe *p,
                    char *why) {
  rsfd_model *m = NULL;
  rsfd_sim *sim = NULL;
  *simp = NULL;
  const int ms = s->state[st].model_state;
  int rc = s->model ? rsfd_model_clone(s->model, &m)
                    : rsfd_reference_create(&m, RSFD_STATE_NORMAL, NULL);
  if (rc == RSFD_OK && ms >= 0) rc = rsfd_model_apply_state(m, ms);
  if (rc != RSFD_OK) {
    snprintf(why, STUDY_WHY, "the model in state %s: %s", s->state[st].name,
             m && rsfd_model_errmsg(m)[0] ? rsfd_model_errmsg(m) : rsfd_strerror(rc));
    rsfd_model_destroy(m);
    return rc;
  }
  rc = rsfd_sim_create(&sim, m); /* the simulation keeps its own copy */
  rsfd_model_destroy(m);
  if (rc == RSFD_OK) rc = set_sim(s, sim);
  if (rc != RSFD_OK) {
    snprintf(why, STUDY_WHY, "the simulation: %s",
             sim && rsfd_sim_errmsg(sim)[0] ? rsfd_sim_errmsg(sim) : rsfd_strerror(rc));
    rsfd_sim_destroy(sim);
    return rc;
  }
  if ((rc = study_outputs_prepare(s, sim, p, why, STUDY_WHY)) != RSFD_OK) {
    rsfd_sim_destroy(sim);
    return rc;
  }
  *simp = sim;
  return RSFD_OK;
}

/* The run's failure in words: the library's message, its advice on the
 * step without the library's parameter names. */
static void run_failure(rsfd_sim *sim, int rc, char *why) {
  const char *msg = rsfd_sim_errmsg(sim);
  double sug = 0;
  rsfd_sim_get_stat(sim, RSFD_SIM_STAT_SUGGESTED_STEPS_PER_REV, &sug);
  const char *coarse = sug > 0 ? strstr(msg, "; the step is too coarse") : NULL;
  if (coarse)
    snprintf(why, STUDY_WHY,
             "%.*s; the step is too coarse for this model (try %.0f or more steps per "
             "revolution)",
             (int)(coarse - msg), msg, sug);
  else
    snprintf(why, STUDY_WHY, "%s", msg[0] ? msg : rsfd_strerror(rc));
}

/* One design x on sim (its model takes the design), its outputs into y and
 * c; why says why it failed (empty on success). */
static int run_design(const study_settings *s, const study_probe *p, rsfd_sim *sim,
                      const double *x, double *y, double *c, char *why) {
  why[0] = '\0';
  int rc = study_spec_apply(s, rsfd_sim_model(sim), x, why, STUDY_WHY);
  if (rc == RSFD_OK && (rc = rsfd_sim_run(sim)) != RSFD_OK) run_failure(sim, rc, why);
  if (rc == RSFD_OK) rc = study_outputs_measure(s, p, sim, y, c, why, STUDY_WHY);
  return rc;
}

void study_tally_count(study_tally_bin *b, long value, size_t count) {
  const int L = STUDY_TALLY_BINS - 1;
  int k = 0;
  while (k < L && b[k].count && b[k].value < value) ++k;
  if (b[k].count && b[k].value == value) {
    b[k].count += count;
  } else if (!b[k].count) {
    b[k].value = value;
    b[k].count = count;
  } else if (k == L) {
    /* past the last bin: counted in it, which is labelled by the least
     * value it holds (so the bins do not depend on the order of the counts) */
    b[L].count += count;
    if (value < b[L].value) b[L].value = value;
  } else {
    /* before b[k]: the rest moves up, the last two bins merged under the
     * lesser value */
    if (b[L].count) {
      b[L].count += b[L - 1].count;
      b[L].value = b[L - 1].value;
    } else {
      b[L] = b[L - 1];
    }
    memmove(&b[k + 1], &b[k], (size_t)(L - 1 - k) * sizeof *b);
    b[k].value = value;
    b[k].count = count;
  }
}

/* One successful simulation's steps per revolution, revolutions recorded,
 * estimated harmonic error (-1: fixed settings) and evaluations, counted
 * (under the pool's lock: the sums do not depend on the order). */
static void tally_add(study_sim_tally *t, const double used[4]) {
  t->runs++;
  if (used[2] > 1) t->unmet++;
  study_tally_count(t->steps, (long)used[0], 1);
  study_tally_count(t->revs, (long)used[1], 1);
  t->rhs += used[3];
}

typedef struct pool {
  const study_eval_ctx *c;
  int phase;
  size_t n, next, done, ncomp;
  const double *x;
  double *y, *cc;
  int *status;
  char *why;
  size_t why_size;
  pthread_mutex_t lock;
} pool;

static const char *phase_name(int phase) {
  switch (phase) {
  case SFDOPT_STUDY_PHASE_DESIGNS: return "designs";
  case SFDOPT_STUDY_PHASE_VALIDATION: return "validation";
  case SFDOPT_STUDY_PHASE_VERIFICATION: return "verification";
  case SFDOPT_STUDY_PHASE_INFILL: return "infill";
  }
  return "designs";
}

static void *worker(void *arg) {
  pool *p = arg;
  const study_settings *s = p->c->s;
  const size_t nv = s->nv, nout = s->nout;
  rsfd_sim *sim = NULL;
  study_probe probe;
  char why[STUDY_WHY] = "", made[STUDY_WHY] = "";
  const int mrc = make_sim(s, p->c->state, &sim, &probe, made);
  for (;;) {
    pthread_mutex_lock(&p->lock);
    const size_t i = p->next < p->n ? p->next++ : p->n;
    pthread_mutex_unlock(&p->lock);
    if (i >= p->n) break;
    double y[STUDY_MAX_OUTPUTS], cc[2 * STUDY_MAX_OUTPUTS];
    int rc = mrc;
    if (rc == RSFD_OK && study_stop_requested(s)) {
      rc = RSFD_ECANCELLED;
      snprintf(why, sizeof why, "not run: the study was stopped");
    } else if (rc != RSFD_OK) {
      snprintf(why, sizeof why, "%s", made);
    } else {
      rc = run_design(s, &probe, sim, &p->x[i * nv], y, cc, why);
    }
    study_record *rec = p->phase == SFDOPT_STUDY_PHASE_VERIFICATION && i < 2 ? p->c->rec[i] : NULL;
    if (rc == RSFD_OK && rec && (rc = study_outputs_record(sim, rec)) != RSFD_OK)
      snprintf(why, sizeof why, "the record: %s", rsfd_strerror(rc));
    for (size_t k = 0; k < nout; ++k) p->y[i * nout + k] = rc == RSFD_OK ? y[k] : NAN;
    for (size_t k = 0; p->cc && k < p->ncomp; ++k)
      p->cc[i * p->ncomp + k] = rc == RSFD_OK ? cc[k] : NAN;
    p->status[i] = rc;
    double used[4] = {0, 0, -1, 0};
    if (rc == RSFD_OK && p->c->tally) {
      rsfd_sim_get_stat(sim, RSFD_SIM_STAT_STEPS_PER_REV_USED, &used[0]);
      rsfd_sim_get_stat(sim, RSFD_SIM_STAT_RECORD_REVS_USED, &used[1]);
      rsfd_sim_get_stat(sim, RSFD_SIM_STAT_HARMONIC_ERROR, &used[2]);
      rsfd_sim_get_stat(sim, RSFD_SIM_STAT_RHS_EVALUATIONS, &used[3]);
    }
    if (p->why && p->why_size)
      snprintf(&p->why[i * p->why_size], p->why_size, "%s", rc != RSFD_OK ? why : "");
    pthread_mutex_lock(&p->lock);
    ++p->done;
    if (rc == RSFD_OK && p->c->tally) tally_add(p->c->tally, used);
    if (s->progress && rc != RSFD_ECANCELLED)
      s->progress(s->progress_data, s->state[p->c->state].name, phase_name(p->phase), p->done,
                  p->n);
    pthread_mutex_unlock(&p->lock);
  }
  rsfd_sim_destroy(sim);
  return NULL;
}

int study_evaluate(void *ctx, int phase, size_t n, const double *x, double *y, double *c,
                   int *status, char *why, size_t why_size) {
  enum { MAXT = 256 };
  const study_eval_ctx *e = ctx;
  if (!e || !e->s || e->state >= e->s->n_states || (n && (!x || !y || !status))) return -1;
  if (n == 0) return 0;
  for (int r = 0; r < 2 && phase == SFDOPT_STUDY_PHASE_VERIFICATION; ++r)
    if (e->rec[r]) memset(e->rec[r], 0, sizeof *e->rec[r]);
  pool p = {e, phase, n, 0, 0, study_outputs_component_count(e->s), x, y, c, status, why,
            why_size, PTHREAD_MUTEX_INITIALIZER};
  if (!c) p.ncomp = 0;
  pthread_t tid[MAXT];
  size_t T = (size_t)(e->s->threads < 1 ? 1 : e->s->threads > MAXT ? MAXT : e->s->threads);
  if (T > n) T = n ? n : 1;
  size_t started = 1; /* thread 0 is this one */
  while (started < T && pthread_create(&tid[started], NULL, worker, &p) == 0) ++started;
  worker(&p); /* with fewer threads than asked the work is shared among those started */
  for (size_t t = 1; t < started; ++t) pthread_join(tid[t], NULL);
  pthread_mutex_destroy(&p.lock);
  return 0;
}
