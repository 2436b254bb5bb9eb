/* The study's simulations (study.h): a batch of designs on all cores, and the
 * verification runs that keep their records.
 *
 * Each worker thread owns its model and simulations; designs are handed out
 * one at a time under a lock, and each result is written to its design's row
 * only, so the results do not depend on the thread count or the order in
 * which threads finish. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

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

/* The model of state st for one worker: a copy of the user's, or the
 * reference model. */
static int make_model(const study_settings *s, int st, rsfd_model **m, char *why) {
  int rc = s->model ? rsfd_model_clone(s->model, m)
                    : rsfd_reference_create(m, (rsfd_reference_state)st, NULL);
  if (rc == RSFD_OK) rc = rsfd_reference_set_state(*m, (rsfd_reference_state)st);
  if (rc != RSFD_OK)
    snprintf(why, STUDY_WHY, "the model: %s", *m ? rsfd_model_errmsg(*m) : rsfd_strerror(rc));
  return rc;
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

/* The phasors of 1X, 2X, 3X of a finished run's response (record 0, the
 * model's response direction). */
static int phasors(rsfd_sim *sim, double ph[STUDY_NH][2]) {
  rsfd_model *m = rsfd_sim_model(sim);
  double dir = 1, w = 0, t0, dt;
  const double *x;
  size_t n;
  rsfd_model_get(m, RSFD_MODEL_RESPONSE_DIRECTION, &dir);
  rsfd_model_get(m, RSFD_MODEL_SPEED, &w);
  int rc = rsfd_sim_record_data(sim, 0, (rsfd_channel)(int)dir, &x, &n);
  if (rc == RSFD_OK) rc = rsfd_sim_record_timing(sim, 0, &t0, &dt);
  for (int k = 0; rc == RSFD_OK && k < STUDY_NH; ++k)
    rc = rsfd_spectrum_phasor_at(x, n, dt, (k + 1.0) * w, RSFD_WINDOW_RECTANGULAR, ph[k]);
  return rc;
}

/* One design on model m (its design is changed): the simulation, left in
 * *simp for the caller to read and destroy; amp and ph receive the
 * amplitudes and phasors of 1X, 2X, 3X (NaN if it fails). */
static int run_design(const study_settings *s, rsfd_model *m, const double x[STUDY_NV],
                      rsfd_sim **simp, double amp[STUDY_NH], double ph[STUDY_NH][2], char *why) {
  const rsfd_reference_design d = {x[0], x[1], x[2]};
  rsfd_sim *sim = NULL;
  int rc = rsfd_reference_set_design(m, &d);
  if (rc != RSFD_OK) {
    snprintf(why, STUDY_WHY, "%s", rsfd_model_errmsg(m));
    return rc;
  }
  if ((rc = rsfd_sim_create(&sim, m)) == RSFD_OK && (rc = set_sim(s, sim)) == RSFD_OK)
    rc = rsfd_sim_run(sim);
  for (int k = 0; rc == RSFD_OK && k < STUDY_NH; ++k)
    rc = rsfd_sim_harmonic(sim, k + 1.0, RSFD_WINDOW_RECTANGULAR, &amp[k]);
  if (rc == RSFD_OK) rc = phasors(sim, ph);
  if (rc != RSFD_OK) {
    const char *msg = sim ? rsfd_sim_errmsg(sim) : "";
    double sug = 0;
    if (sim) rsfd_sim_get_stat(sim, RSFD_SIM_STAT_SUGGESTED_STEPS_PER_REV, &sug);
    const char *coarse = sug > 0 ? strstr(msg, "; the step is too coarse") : NULL;
    if (coarse) /* the cause, and the advice without the library's parameter names */
      snprintf(why, STUDY_WHY,
               "%.*s; the step is too coarse for this model (try %.0f or more steps per "
               "revolution)",
               (int)(coarse - msg), msg, sug);
    else
      snprintf(why, STUDY_WHY, "%s", msg[0] ? msg : rsfd_strerror(rc));
    for (int k = 0; k < STUDY_NH; ++k) amp[k] = ph[k][0] = ph[k][1] = NAN;
  }
  *simp = sim;
  return rc;
}

typedef struct pool {
  const study_sim_ctx *c;
  size_t n, next, done;
  const double *X;
  double *F;
  double (*ph)[STUDY_NH][2]; /* n */
  int *status;
  char *why; /* n x STUDY_WHY */
  pthread_mutex_t lock;
} pool;

static void *worker(void *arg) {
  pool *p = arg;
  const study_settings *s = p->c->s;
  rsfd_model *m = NULL;
  char why[STUDY_WHY] = "";
  const int mrc = make_model(s, p->c->state, &m, why);
  for (;;) {
    pthread_mutex_lock(&p->lock);
    const size_t i = p->next < p->n ? p->next++ : p->n;
    pthread_mutex_unlock(&p->lock);
    if (i >= p->n) break;
    double *amp = &p->F[STUDY_NH * i];
    char *w = &p->why[STUDY_WHY * i];
    int rc = mrc;
    if (rc == RSFD_OK && stop_requested(s)) {
      rc = RSFD_ECANCELLED;
      snprintf(w, STUDY_WHY, "not run: the study was stopped");
    } else if (rc != RSFD_OK) {
      snprintf(w, STUDY_WHY, "%s", why);
    } else {
      rsfd_sim *sim = NULL;
      rc = run_design(s, m, &p->X[STUDY_NV * i], &sim, amp, p->ph[i], w);
      rsfd_sim_destroy(sim);
    }
    if (rc != RSFD_OK)
      for (int k = 0; k < STUDY_NH; ++k) {
        amp[k] = p->c->failed_value;
        p->ph[i][k][0] = p->ph[i][k][1] = NAN;
      }
    p->status[i] = rc;
    pthread_mutex_lock(&p->lock);
    ++p->done;
    if (s->progress && rc != RSFD_ECANCELLED)
      s->progress(s->progress_data, rsfd_reference_state_name((rsfd_reference_state)p->c->state),
                  p->c->phase, p->done, p->n);
    pthread_mutex_unlock(&p->lock);
  }
  rsfd_model_destroy(m);
  return NULL;
}

int study_simulate_batch(void *ctx, size_t n, const double *X, double *F, double *G) {
  (void)G;
  const study_sim_ctx *c = ctx;
  enum { MAXT = 256 };
  /* why: zeroed, so a design that succeeds has an empty message */
  pool p = {c, n, 0, 0, X, F, malloc(sizeof *p.ph * (n ? n : 1)), malloc(sizeof(int) * (n ? n : 1)),
            calloc(n ? n : 1, STUDY_WHY), PTHREAD_MUTEX_INITIALIZER};
  if (!p.ph || !p.status || !p.why) {
    free(p.ph);
    free(p.status);
    free(p.why);
    return SFDOPT_ENOMEM;
  }
  pthread_t tid[MAXT];
  size_t T = (size_t)(c->s->threads < 1 ? 1 : c->s->threads > MAXT ? MAXT : c->s->threads);
  if (T > n) T = n ? n : 1;
  size_t started = 1; /* thread 0 is this one */
  while (started < T && pthread_create(&tid[started], NULL, worker, &p) == 0) ++started;
  worker(&p); /* with fewer threads than asked the work is shared among those started */
  for (size_t t = 1; t < started; ++t) pthread_join(tid[t], NULL);
  pthread_mutex_destroy(&p.lock);
  if (c->designs)
    for (size_t i = 0; i < n; ++i) {
      c->designs[i].status = p.status[i];
      memcpy(c->designs[i].phasor, p.ph[i], sizeof p.ph[i]);
      memcpy(c->designs[i].why, &p.why[STUDY_WHY * i], STUDY_WHY);
      c->designs[i].why[STUDY_WHY - 1] = '\0';
    }
  free(p.ph);
  free(p.status);
  free(p.why);
  return stop_requested(c->s) ? SFDOPT_ECALLBACK : SFDOPT_OK;
}

void study_record_free(study_record *rec) {
  for (int c = 0; c < 4; ++c) free(rec->ch[c]);
  memset(rec, 0, sizeof *rec);
}

int study_simulate_record(const study_settings *s, int st, study_design *d, study_record *rec) {
  rsfd_model *m = NULL;
  rsfd_sim *sim = NULL;
  memset(rec, 0, sizeof *rec);
  d->why[0] = '\0';
  int rc = make_model(s, st, &m, d->why);
  if (rc == RSFD_OK && stop_requested(s)) {
    rc = RSFD_ECANCELLED;
    snprintf(d->why, STUDY_WHY, "not run: the study was stopped");
  }
  if (rc == RSFD_OK) rc = run_design(s, m, d->x, &sim, d->amp, d->phasor, d->why);
  d->status = rc;
  if (rc != RSFD_OK) {
    for (int k = 0; k < STUDY_NH; ++k) d->amp[k] = d->phasor[k][0] = d->phasor[k][1] = NAN;
    rsfd_sim_destroy(sim);
    rsfd_model_destroy(m);
    return rc;
  }
  rsfd_model *sm = rsfd_sim_model(sim);
  double v = 0;
  rsfd_model_get(sm, RSFD_MODEL_SPEED, &rec->speed);
  rsfd_model_get(sm, RSFD_MODEL_RESPONSE_DIRECTION, &v);
  rec->direction = (int)v;
  rsfd_model_get(sm, RSFD_MODEL_RESPONSE_STATION, &v);
  const char *nm = rsfd_model_get_name(sm, RSFD_ITEM_STATION, (int)v);
  if (nm && nm[0]) snprintf(rec->station, sizeof rec->station, "%s", nm);
  else snprintf(rec->station, sizeof rec->station, "station%d", (int)v);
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
  /* the first bearing's VC line: n_balls x cage ratio */
  rec->vc_order = -1;
  const int nel = rsfd_model_element_count(sm);
  rsfd_element_kind k;
  for (int i = 0; i < nel; ++i)
    if (rsfd_model_get_element_kind(sm, i, &k) == RSFD_OK && k == RSFD_ELEMENT_BEARING) {
      const rsfd_bearing *b = rsfd_model_bearing(sm, i);
      double balls = NAN;
      rsfd_bearing_get(b, RSFD_BEARING_BALLS, &balls);
      rec->vc_order = balls * rsfd_bearing_cage_ratio(b);
      break;
    }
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
  rsfd_model_destroy(m);
  return rc;
}
