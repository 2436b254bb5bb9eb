/* The study's outputs measured on one simulation run (study_outputs.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model_util.h"
#include "study_ellipse.h"
#include "study_outputs.h"
#include "study_spec_items.h"

int study_outputs_components(const study_settings *s, size_t k) {
  return k < s->nout && s->out[k].quantity == STUDY_Q_HARMONIC ? 2 : 0;
}

size_t study_outputs_component_count(const study_settings *s) {
  size_t c = 0;
  for (size_t k = 0; k < s->nout; ++k) c += (size_t)study_outputs_components(s, k);
  return c;
}

int study_outputs_prepare(const study_settings *s, rsfd_sim *sim, study_probe *p, char *why,
                          size_t n) {
  rsfd_model *m = rsfd_sim_model(sim);
  double v = 0, d = 1;
  rsfd_model_get(m, RSFD_MODEL_RESPONSE_STATION, &v);
  rsfd_model_get(m, RSFD_MODEL_RESPONSE_DIRECTION, &d);
  const int response = (int)v, rdir = (int)d;
  int forces = 0;
  for (size_t k = 0; k < s->nout; ++k) {
    const study_output_def *o = &s->out[k];
    const int station = o->station < 0 ? response : o->station;
    const int dir = o->direction < 0 ? rdir : o->direction;
    p->record[k] = -1;
    p->channel[k] = dir;
    forces |= o->quantity == STUDY_Q_FORCE || o->quantity == STUDY_Q_GROUND;
    if (o->quantity != STUDY_Q_HARMONIC && o->quantity != STUDY_Q_ORBIT) continue;
    /* the response channel through rsfd_sim_harmonic_phasor, as the paper's
     * measure; other channels from record 0 or the station's own record */
    if (station == response && (o->quantity == STUDY_Q_ORBIT || dir != rdir)) p->record[k] = 0;
    if (station == response) continue;
    for (size_t i = 0; i < k && p->record[k] < 0; ++i) {
      const int si = s->out[i].station < 0 ? response : s->out[i].station;
      if (si == station && p->record[i] > 0) p->record[k] = p->record[i];
    }
    if (p->record[k] < 0 && rsfd_sim_add_record(sim, station, 1, &p->record[k]) != RSFD_OK)
      return snprintf(why, n, "output %s: %s", o->name, rsfd_sim_errmsg(sim)), RSFD_EINVAL;
  }
  const int rc = forces ? rsfd_sim_set(sim, RSFD_SIM_TRACK_FORCES, 1) : RSFD_OK;
  if (rc != RSFD_OK) snprintf(why, n, "the simulation: %s", rsfd_sim_errmsg(sim));
  return rc;
}

/* The phasor of output k's channel at order (order * w). */
static int phasor(const study_probe *p, size_t k, rsfd_sim *sim, double order, double ph[2]) {
  if (p->record[k] < 0) return rsfd_sim_harmonic_phasor(sim, order, RSFD_WINDOW_RECTANGULAR, ph);
  const double *data;
  size_t n;
  double t0, dt, speed;
  int rc = rsfd_sim_record_data(sim, p->record[k], (rsfd_channel)p->channel[k], &data, &n);
  if (rc == RSFD_OK) rc = rsfd_sim_record_timing(sim, p->record[k], &t0, &dt);
  if (rc == RSFD_OK) rc = rsfd_model_get(rsfd_sim_model(sim), RSFD_MODEL_SPEED, &speed);
  return rc == RSFD_OK ? rsfd_spectrum_phasor_at(data, n, dt, order * speed, RSFD_WINDOW_RECTANGULAR, ph)
                       : rc;
}

/* The largest of a per-element measure over o's elements that are enabled
 * in this run (eps: rsfd_sim_max_eccentricity, else the peak force). A
 * switched-off element exerts no force (0 N) and has no film, so an
 * eccentricity over dampers that are all off is an error. */
static int element_max(const study_output_def *o, rsfd_sim *sim, double *y, char *why, size_t n) {
  rsfd_model *m = rsfd_sim_model(sim);
  const int eps = o->quantity == STUDY_Q_ECCENTRICITY;
  double best = -INFINITY;
  for (size_t i = 0; i < o->n_elements; ++i) {
    int on = 0;
    double v;
    rsfd_model_get_element_enabled(m, o->element[i], &on);
    if (!on) continue;
    const int rc = eps ? rsfd_sim_max_eccentricity(sim, o->element[i], &v)
                       : rsfd_sim_peak_element_force(sim, o->element[i], &v);
    if (rc != RSFD_OK) {
      char label[SPEC_LABEL];
      spec_item_label(m, RSFD_ITEM_ELEMENT, o->element[i], label);
      snprintf(why, n, "output %s: element %s: %s", o->name, label,
               rsfd_sim_errmsg(sim)[0] ? rsfd_sim_errmsg(sim) : rsfd_strerror(rc));
      return rc;
    }
    if (v > best) best = v;
  }
  if (best == -INFINITY && !eps) best = 0;
  if (best == -INFINITY) {
    snprintf(why, n, "output %s: none of its dampers is switched on in this state", o->name);
    return RSFD_EINVAL;
  }
  *y = best;
  return RSFD_OK;
}

int study_outputs_measure(const study_settings *s, const study_probe *p, rsfd_sim *sim,
                          double *y, double *c, char *why, size_t n) {
  size_t ci = 0;
  for (size_t k = 0; k < s->nout; ++k) {
    const study_output_def *o = &s->out[k];
    int rc = RSFD_OK;
    double ph[2], order = o->order;
    if (o->vc) order = model_vc_order(rsfd_sim_model(sim), NULL); /* the design may move it */
    switch (o->quantity) {
    case STUDY_Q_HARMONIC:
      rc = phasor(p, k, sim, order, ph);
      if (rc == RSFD_OK) {
        y[k] = hypot(ph[0], ph[1]);
        if (c) c[ci] = ph[0], c[ci + 1] = ph[1];
      }
      ci += 2;
      break;
    case STUDY_Q_ORBIT: {
      study_probe q = *p;
      double X[2], Y[2];
      q.channel[k] = RSFD_CHANNEL_X;
      rc = phasor(&q, k, sim, order, X);
      q.channel[k] = RSFD_CHANNEL_Y;
      if (rc == RSFD_OK) rc = phasor(&q, k, sim, order, Y);
      if (rc == RSFD_OK) study_ellipse_axis_ratio(X, Y, &y[k]);
      break;
    }
    case STUDY_Q_ECCENTRICITY:
    case STUDY_Q_FORCE:
      if ((rc = element_max(o, sim, &y[k], why, n)) != RSFD_OK) return rc;
      break;
    case STUDY_Q_GROUND: rc = rsfd_sim_peak_ground_force(sim, &y[k]); break;
    default: rc = RSFD_EINVAL;
    }
    if (rc != RSFD_OK) {
      snprintf(why, n, "output %s: %s", o->name,
               rsfd_sim_errmsg(sim)[0] ? rsfd_sim_errmsg(sim) : rsfd_strerror(rc));
      return rc;
    }
  }
  return RSFD_OK;
}

void study_record_free(study_record *rec) {
  for (int c = 0; c < 4; ++c) free(rec->ch[c]);
  memset(rec, 0, sizeof *rec);
}

int study_outputs_record(rsfd_sim *sim, study_record *rec) {
  rsfd_model *sm = rsfd_sim_model(sim);
  double v = 0;
  int rc = RSFD_OK;
  memset(rec, 0, sizeof *rec);
  rsfd_model_get(sm, RSFD_MODEL_SPEED, &rec->speed);
  rsfd_model_get(sm, RSFD_MODEL_RESPONSE_DIRECTION, &v);
  rec->direction = (int)v;
  rsfd_model_get(sm, RSFD_MODEL_RESPONSE_STATION, &v);
  model_station_label(sm, (int)v, rec->station, sizeof rec->station);
  /* as run: with the harmonic tolerance, the last stage's (sim.h) */
  rsfd_sim_get_stat(sim, RSFD_SIM_STAT_STEPS_PER_REV_USED, &v);
  rec->steps_per_rev = (long)v;
  rsfd_sim_get_stat(sim, RSFD_SIM_STAT_TRANSIENT_REVS, &v);
  rec->transient_revs = (long)v;
  rsfd_sim_get_stat(sim, RSFD_SIM_STAT_RECORD_REVS_USED, &v);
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
  /* every damper, in element order; NaN where it is off */
  for (int e = 0, ne = rsfd_model_element_count(sm); e < ne; ++e) {
    if (!spec_element_is(sm, e, RSFD_ELEMENT_SFD) || rec->n_dampers == STUDY_MAX_TARGETS) continue;
    const size_t j = rec->n_dampers++;
    spec_item_label(sm, RSFD_ITEM_ELEMENT, e, rec->damper[j]);
    rec->max_eps[j] = NAN;
    rsfd_sim_max_eccentricity(sim, e, &rec->max_eps[j]);
  }
  if (rc != RSFD_OK) study_record_free(rec);
  return rc;
}
