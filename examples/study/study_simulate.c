/* The study's simulations (study.h): a batch of designs on all cores, and the
 * verification runs that keep their records.
 *
 * Each worker thread owns one simulation of the state, on its own copy of
 * the model, and reuses it from design to design: a design only changes the
 * dampers and cages of the simulation's model (rsfd_reference_set_design),
 * and each run starts afresh (rsfd_sim_run solves the static problem for the
 * new design, starts from it and empties the records and statistics).
 * Designs are handed out one at a time under a lock, and each result is
 * written to its design only, so the results do not depend on the thread
 * count or the order in which threads finish. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "model_util.h"
#include "study_internal.h"

double study_now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int stop_requested(const study_settings *s) { return study_stop_requested(s); }

/* rsfd_progress_fn: cancel the running simulation once a stop is requested. */
static int cancel_on_stop(void *userdata, double fraction) {
  (void)fraction;
  return stop_requested(userdata);
}

static int set_sim(const study_settings *s, rsfd_sim *sim) {
  int rc = RSFD_OK;
  if (s->steps_per_rev >= 0)
    rc = rsfd_sim_set(sim, RSFD_SIM_STEPS_PER_REV, (double)s->steps_per_rev);
  if (rc == RSFD_OK && s->transient_revs >= 0)
    rc = rsfd_sim_set(sim, RSFD_SIM_TRANSIENT_REVS, (double)s->transient_revs);
  if (rc == RSFD_OK && s->record_revs >= 0)
    rc = rsfd_sim_set(sim, RSFD_SIM_RECORD_REVS, (double)s->record_revs);
  if (rc == RSFD_OK) rc = rsfd_sim_set_progress_callback(sim, cancel_on_stop, (void *)s);
  return rc;
}

/* The simulation of state st for one worker (or one verification run), on a
 * copy of the user's model or on the reference model; NULL and the reason
 * in why if it cannot be made. */
static int make_sim(const study_settings *s, int st, rsfd_sim **simp, char *why) {
  rsfd_model *m = NULL;
  rsfd_sim *sim = NULL;
  *simp = NULL;
  int rc = s->model ? rsfd_model_clone(s->model, &m)
                    : rsfd_reference_create(&m, (rsfd_reference_state)st, NULL);
  if (rc == RSFD_OK) rc = rsfd_reference_set_state(m, (rsfd_reference_state)st);
  if (rc != RSFD_OK) {
    snprintf(why, STUDY_WHY, "the model: %s", m ? rsfd_model_errmsg(m) : rsfd_strerror(rc));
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
  *simp = sim;
  return RSFD_OK;
}

/* One design x on sim (its model takes the design): amp and ph receive the
 * amplitudes and phasors of 1X, 2X, 3X of the response, each pair from one
 * direct sum (rsfd_sim_harmonic_phasor; amp = |phasor|), NaN if it fails
 * (why says why; empty on success). */
static int run_design(rsfd_sim *sim, const double x[STUDY_NV], double amp[STUDY_NH],
                      double ph[STUDY_NH][2], char *why) {
  rsfd_model *m = rsfd_sim_model(sim);
  const rsfd_reference_design d = study_sfd_design(x);
  why[0] = '\0';
  int rc = rsfd_reference_set_design(m, &d);
  if (rc != RSFD_OK) {
    snprintf(why, STUDY_WHY, "%s", rsfd_model_errmsg(m));
  } else {
    rc = rsfd_sim_run(sim);
    for (int k = 0; rc == RSFD_OK && k < STUDY_NH; ++k) {
      rc = rsfd_sim_harmonic_phasor(sim, k + 1.0, RSFD_WINDOW_RECTANGULAR, ph[k]);
      amp[k] = hypot(ph[k][0], ph[k][1]);
    }
    if (rc != RSFD_OK) {
      const char *msg = rsfd_sim_errmsg(sim);
      double sug = 0;
      rsfd_sim_get_stat(sim, RSFD_SIM_STAT_SUGGESTED_STEPS_PER_REV, &sug);
      const char *coarse = sug > 0 ? strstr(msg, "; the step is too coarse") : NULL;
      if (coarse) /* the cause, and the advice without the library's parameter names */
        snprintf(why, STUDY_WHY,
                 "%.*s; the step is too coarse for this model (try %.0f or more steps per "
                 "revolution)",
                 (int)(coarse - msg), msg, sug);
      else
        snprintf(why, STUDY_WHY, "%s", msg[0] ? msg : rsfd_strerror(rc));
    }
  }
  if (rc != RSFD_OK)
    for (int k = 0; k < STUDY_NH; ++k) amp[k] = ph[k][0] = ph[k][1] = NAN;
  return rc;
}

typedef struct pool {
  const study_sim_ctx *c;
  size_t n, next, done;
  study_design *d; /* n */
  pthread_mutex_t lock;
} pool;

static void *worker(void *arg) {
  pool *p = arg;
  const study_settings *s = p->c->s;
  rsfd_sim *sim = NULL;
  char why[STUDY_WHY] = "";
  const int mrc = make_sim(s, p->c->state, &sim, why);
  for (;;) {
    pthread_mutex_lock(&p->lock);
    const size_t i = p->next < p->n ? p->next++ : p->n;
    pthread_mutex_unlock(&p->lock);
    if (i >= p->n) break;
    study_design *d = &p->d[i];
    int rc = mrc;
    if (rc == RSFD_OK && stop_requested(s)) {
      rc = RSFD_ECANCELLED;
      snprintf(d->why, STUDY_WHY, "not run: the study was stopped");
    } else if (rc != RSFD_OK) {
      snprintf(d->why, STUDY_WHY, "%s", why);
    } else {
      rc = run_design(sim, d->x, d->amp, d->phasor, d->why);
    }
    if (rc != RSFD_OK)
      for (int k = 0; k < STUDY_NH; ++k) d->amp[k] = d->phasor[k][0] = d->phasor[k][1] = NAN;
    d->status = rc;
    pthread_mutex_lock(&p->lock);
    ++p->done;
    if (s->progress && rc != RSFD_ECANCELLED)
      s->progress(s->progress_data, rsfd_reference_state_name((rsfd_reference_state)p->c->state),
                  p->c->phase, p->done, p->n);
    pthread_mutex_unlock(&p->lock);
  }
  rsfd_sim_destroy(sim);
  return NULL;
}

int study_simulate_designs(const study_sim_ctx *c, size_t n, study_design *d) {
  enum { MAXT = 256 };
  pool p = {c, n, 0, 0, d, PTHREAD_MUTEX_INITIALIZER};
  pthread_t tid[MAXT];
  size_t T = (size_t)(c->s->threads < 1 ? 1 : c->s->threads > MAXT ? MAXT : c->s->threads);
  if (T > n) T = n ? n : 1;
  size_t started = 1; /* thread 0 is this one */
  while (started < T && pthread_create(&tid[started], NULL, worker, &p) == 0) ++started;
  worker(&p); /* with fewer threads than asked the work is shared among those started */
  for (size_t t = 1; t < started; ++t) pthread_join(tid[t], NULL);
  pthread_mutex_destroy(&p.lock);
  return stop_requested(c->s) ? SFDOPT_ECALLBACK : SFDOPT_OK;
}

int study_simulate_batch(void *ctx, size_t n, const double *X, double *F, double *G) {
  (void)G;
  const study_sim_ctx *c = ctx;
  study_design *d = c->designs ? c->designs : malloc(sizeof *d * (n ? n : 1));
  if (!d) return SFDOPT_ENOMEM;
  for (size_t i = 0; i < n; ++i) memcpy(d[i].x, &X[STUDY_NV * i], sizeof d[i].x);
  const int rc = study_simulate_designs(c, n, d);
  for (size_t i = 0; i < n; ++i)
    for (int k = 0; k < STUDY_NH; ++k)
      F[STUDY_NH * i + k] = d[i].status == RSFD_OK ? d[i].amp[k] : c->failed_value;
  if (d != c->designs) free(d);
  return rc;
}

void study_record_free(study_record *rec) {
  for (int c = 0; c < 4; ++c) free(rec->ch[c]);
  memset(rec, 0, sizeof *rec);
}

int study_simulate_record(const study_settings *s, int st, study_design *d, study_record *rec) {
  rsfd_sim *sim = NULL;
  memset(rec, 0, sizeof *rec);
  d->why[0] = '\0';
  int rc = make_sim(s, st, &sim, d->why);
  if (rc == RSFD_OK && stop_requested(s)) {
    rc = RSFD_ECANCELLED;
    snprintf(d->why, STUDY_WHY, "not run: the study was stopped");
  }
  if (rc == RSFD_OK) rc = run_design(sim, d->x, d->amp, d->phasor, d->why);
  d->status = rc;
  if (rc != RSFD_OK) {
    for (int k = 0; k < STUDY_NH; ++k) d->amp[k] = d->phasor[k][0] = d->phasor[k][1] = NAN;
    rsfd_sim_destroy(sim);
    return rc;
  }
  rsfd_model *sm = rsfd_sim_model(sim);
  double v = 0;
  rsfd_model_get(sm, RSFD_MODEL_SPEED, &rec->speed);
  rsfd_model_get(sm, RSFD_MODEL_RESPONSE_DIRECTION, &v);
  rec->direction = (int)v;
  rsfd_model_get(sm, RSFD_MODEL_RESPONSE_STATION, &v);
  model_station_label(sm, (int)v, rec->station, sizeof rec->station);
  rsfd_sim_get(sim, RSFD_SIM_STEPS_PER_REV, &v);
  rec->steps_per_rev = (long)v;
  rsfd_sim_get(sim, RSFD_SIM_TRANSIENT_REVS, &v);
  rec->transient_revs = (long)v;
  rsfd_sim_get(sim, RSFD_SIM_RECORD_REVS, &v);
  rec->record_revs = (long)v;
  rsfd_sim_record_timing(sim, 0, &rec->t0, &rec->dt);
  for (int c = 0; c < 4 && rc == RSFD_OK; ++c) {
    const double *data;
    size_t n;
    rc = rsfd_sim_record_data(sim, 0, (rsfd_channel)c, &data, &n);
    if (rc == RSFD_OK && !(rec->ch[c] = malloc(sizeof(double) * (n ? n : 1)))) rc = RSFD_ENOMEM;
    if (rc == RSFD_OK) memcpy(rec->ch[c], data, sizeof(double) * n), rec->n = n;
  }
  rec->vc_order = model_vc_order(sm, NULL);
  for (int j = 0; j < 2; ++j) {
    const int e = rsfd_model_find(sm, RSFD_ITEM_ELEMENT, j ? "sfd2" : "sfd1");
    rec->max_eps[j] = NAN;
    if (e >= 0) rsfd_sim_max_eccentricity(sim, e, &rec->max_eps[j]);
  }
  if (rc != RSFD_OK) {
    snprintf(d->why, STUDY_WHY, "the record: %s", rsfd_strerror(rc));
    d->status = rc;
    study_record_free(rec);
  }
  rsfd_sim_destroy(sim);
  return rc;
}
