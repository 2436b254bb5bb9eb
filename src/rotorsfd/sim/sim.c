/* A simulation: run options, callbacks, records, the run loop and its
 * results. The integrators are integrator_rk4.c and integrator_odeiv2.c. */
#include "rotorsfd/sim.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "integrator.h"
#include "sim_internal.h"
#include "core/mathconst.h"
#include "model/model_internal.h"
#include "core/param_table.h"
#include "model/system.h"
#include "steady_state.h"
#include "step_check.h"
#include "rotorsfd/status.h"

#define NPARAM RSFD_SIM_NPARAM
#define NSTAT RSFD_SIM_NSTAT

static const rsfd_param_spec SPEC[NPARAM] = {
    {RSFD_SIM_INTEGRATOR, "RSFD_SIM_INTEGRATOR", "integrator (rsfd_integrator)", 0, 2, 1},
    {RSFD_SIM_STEPS_PER_REV, "RSFD_SIM_STEPS_PER_REV", "grid points per revolution", 4, 65536, 1},
    {RSFD_SIM_TRANSIENT_REVS, "RSFD_SIM_TRANSIENT_REVS", "transient revolutions", 0, 1e7, 1},
    {RSFD_SIM_RECORD_REVS, "RSFD_SIM_RECORD_REVS", "recorded revolutions", 1, 1e6, 1},
    {RSFD_SIM_RTOL, "RSFD_SIM_RTOL", "relative tolerance", 1e-15, 1.0, 0},
    {RSFD_SIM_ATOL, "RSFD_SIM_ATOL", "absolute tolerance", DBL_MIN, 1.0, 0},
    {RSFD_SIM_MAX_DISPLACEMENT, "RSFD_SIM_MAX_DISPLACEMENT", "divergence bound (m)", DBL_MIN,
     DBL_MAX, 0},
    {RSFD_SIM_START, "RSFD_SIM_START", "start state (rsfd_start)", 0, 2, 1},
    /* 2^53: every integer up to it is a double */
    {RSFD_SIM_MAX_STEPS, "RSFD_SIM_MAX_STEPS",
     "step budget (accepted + rejected steps; 0: 1000 per grid point)", 0, 9007199254740992.0, 1},
    {RSFD_SIM_TIME_LIMIT, "RSFD_SIM_TIME_LIMIT", "wall-clock limit of a run (s; 0: none)", 0, 1e9,
     0},
    {RSFD_SIM_TRACK_FORCES, "RSFD_SIM_TRACK_FORCES", "track the peak forces (0 or 1)", 0, 1, 1},
    {RSFD_SIM_TRANSIENT_AUTO, "RSFD_SIM_TRANSIENT_AUTO",
     "end the transient when the motion has settled (0 or 1)", 0, 1, 1},
    {RSFD_SIM_STEADY_TOL, "RSFD_SIM_STEADY_TOL", "steady-state tolerance (relative)", 1e-12, 0.1,
     0},
    {RSFD_SIM_STEADY_WINDOW, "RSFD_SIM_STEADY_WINDOW", "steady-state window (revolutions)", 1,
     100000, 1},
    {RSFD_SIM_HARMONIC_TOL, "RSFD_SIM_HARMONIC_TOL",
     "harmonic tolerance (relative; 0: fixed step and record)", 0, 0.1, 0},
    {RSFD_SIM_HARMONIC_FLOOR, "RSFD_SIM_HARMONIC_FLOOR", "harmonic tolerance's floor (m)", 0, 1,
     0},
    {RSFD_SIM_HARMONIC_MAX_REVS, "RSFD_SIM_HARMONIC_MAX_REVS",
     "most revolutions recorded under the harmonic tolerance", 2, 1e6, 1},
};

static void records_free(rsfd_sim *s) {
  for (int i = 0; i < s->nrec; ++i) {
    for (int c = 0; c < 4; ++c) {
      free(s->rec[i].ch[c]);
      s->rec[i].ch[c] = NULL;
    }
    s->rec[i].cap = 0;
  }
}

static int add_record(rsfd_sim *s, int station, int every, int *index) {
  if (s->nrec == s->caprec) {
    int cap = s->caprec ? 2 * s->caprec : 4;
    record *r = realloc(s->rec, (size_t)cap * sizeof *r);
    if (!r) return RSFD_ENOMEM;
    s->rec = r;
    s->caprec = cap;
  }
  record *r = &s->rec[s->nrec];
  memset(r, 0, sizeof *r);
  r->station = station;
  r->every = every;
  if (index) *index = s->nrec;
  s->nrec++;
  return RSFD_OK;
}

int rsfd_sim_create(rsfd_sim **out, const rsfd_model *m) {
  if (!out) return RSFD_EINVAL;
  *out = NULL;
  if (!m) return RSFD_EINVAL;
  rsfd_sim *s = calloc(1, sizeof *s);
  if (!s) return RSFD_ENOMEM;
  if (rsfd_model_clone(m, &s->m) != RSFD_OK || add_record(s, -1, 1, NULL) != RSFD_OK) {
    rsfd_sim_destroy(s);
    return RSFD_ENOMEM;
  }
  s->v[RSFD_SIM_INTEGRATOR] = RSFD_INTEGRATOR_RK4;
  s->v[RSFD_SIM_STEPS_PER_REV] = 256;
  s->v[RSFD_SIM_TRANSIENT_REVS] = 200;
  s->v[RSFD_SIM_RECORD_REVS] = 200;
  s->v[RSFD_SIM_RTOL] = 1e-9;
  s->v[RSFD_SIM_ATOL] = 1e-14;
  s->v[RSFD_SIM_MAX_DISPLACEMENT] = 0.01;
  s->v[RSFD_SIM_START] = RSFD_START_STATIC;
  s->v[RSFD_SIM_MAX_STEPS] = 0;
  s->v[RSFD_SIM_TIME_LIMIT] = 0;
  s->v[RSFD_SIM_TRACK_FORCES] = 0;
  s->v[RSFD_SIM_TRANSIENT_AUTO] = 0;
  s->v[RSFD_SIM_STEADY_TOL] = 1e-5;
  s->v[RSFD_SIM_STEADY_WINDOW] = 10;
  s->v[RSFD_SIM_HARMONIC_TOL] = 0;
  s->v[RSFD_SIM_HARMONIC_FLOOR] = 1e-11;
  s->v[RSFD_SIM_HARMONIC_MAX_REVS] = 200;
  s->peakg = NAN;
  s->stat[RSFD_SIM_STAT_FAILED_ELEMENT] = -1;
  *out = s;
  return RSFD_OK;
}

void rsfd_sim_destroy(rsfd_sim *s) {
  if (!s) return;
  records_free(s);
  free(s->rec);
  free(s->q0);
  free(s->v0);
  free(s->maxeps);
  free(s->peakf);
  rsfd_sim_rhs_free(s);
  rsfd_model_destroy(s->m);
  free(s);
}

const char *rsfd_sim_errmsg(const rsfd_sim *s) { return s ? s->msg : ""; }
rsfd_model *rsfd_sim_model(rsfd_sim *s) { return s ? s->m : NULL; }

int rsfd_sim_set(rsfd_sim *s, rsfd_sim_param p, double value) {
  if (!s) return RSFD_EINVAL;
  return rsfd_param_store(SPEC, NPARAM, s->v, (int)p, value, "rsfd_sim_set", s->msg);
}

int rsfd_sim_get(const rsfd_sim *s, rsfd_sim_param p, double *value) {
  if (!s) return RSFD_EINVAL;
  return rsfd_param_load(SPEC, NPARAM, s->v, (int)p, value);
}

int rsfd_sim_param_bounds(rsfd_sim_param p, double *lo, double *hi) {
  return rsfd_param_bounds(SPEC, NPARAM, (int)p, lo, hi);
}

int rsfd_sim_set_initial_state(rsfd_sim *s, const double *q, const double *v, int ndof) {
  static const char F[] = "rsfd_sim_set_initial_state";
  if (!s) return RSFD_EINVAL;
  if (!q || !v || ndof < 1) {
    rsfd_errmsg_set(s->msg, "%s: %s", F, !q ? "q is NULL" : !v ? "v is NULL" : "ndof < 1");
    return RSFD_EINVAL;
  }
  for (int i = 0; i < ndof; ++i)
    if (!isfinite(q[i]) || !isfinite(v[i])) {
      rsfd_errmsg_set(s->msg, "%s: q[%d] or v[%d] is not finite", F, i, i);
      return RSFD_EINVAL;
    }
  double *nq = rsfd_memdup(q, (size_t)ndof * sizeof *q);
  double *nv = rsfd_memdup(v, (size_t)ndof * sizeof *v);
  if (!nq || !nv) {
    free(nq);
    free(nv);
    rsfd_errmsg_set(s->msg, "%s: out of memory", F);
    return RSFD_ENOMEM;
  }
  free(s->q0);
  free(s->v0);
  s->q0 = nq;
  s->v0 = nv;
  s->n0 = ndof;
  return RSFD_OK;
}

int rsfd_sim_set_sample_callback(rsfd_sim *s, rsfd_sample_fn fn, void *userdata) {
  if (!s) return RSFD_EINVAL;
  s->sample = fn;
  s->sample_ud = userdata;
  return RSFD_OK;
}

int rsfd_sim_set_progress_callback(rsfd_sim *s, rsfd_progress_fn fn, void *userdata) {
  if (!s) return RSFD_EINVAL;
  s->progress = fn;
  s->progress_ud = userdata;
  return RSFD_OK;
}

int rsfd_sim_add_record(rsfd_sim *s, int station, int every, int *index) {
  static const char F[] = "rsfd_sim_add_record";
  if (!s) return RSFD_EINVAL;
  if (station < 0 || station >= s->m->nst) {
    rsfd_errmsg_set(s->msg, "%s: station = %d is not a station of the model (0..%d)", F, station,
                    s->m->nst - 1);
    return RSFD_EINVAL;
  }
  if (every < 1) {
    rsfd_errmsg_set(s->msg, "%s: every = %d must be >= 1", F, every);
    return RSFD_EINVAL;
  }
  const int rc = add_record(s, station, every, index);
  if (rc != RSFD_OK) rsfd_errmsg_set(s->msg, "%s: out of memory", F);
  return rc;
}

int rsfd_sim_record_count(const rsfd_sim *s) { return s ? s->nrec : 0; }

/* ---- the run ------------------------------------------------------------- */

typedef struct run {
  rsfd_sim *s;
  rsfd_system sys;
  int nd;       /* dofs */
  double *y;    /* (q, v) */
  long long spr, kstart, ktrans, ktotal; /* grid points: the stage's first, its record
                                            window's first, its end */
  double dt, maxdisp;
  double pf0, pf1;    /* the progress fraction reported over the stage runs from pf0 to pf1 */
  double steps0;      /* steps (accepted + rejected) of the run's earlier stages */
  double wall0; /* rsfd_budget_clock() when rsfd_sim_run was called */
  /* RK4: the state at the last two revolution boundaries (slot rev & 1) and
   * at the start (slot 2), for the step check of a failed run; NULL: none */
  double *ck;
  double *fbuf;      /* RSFD_SIM_TRACK_FORCES: one element's forces per dof, zero
                        between uses; NULL when not tracking */
  double preload[2]; /* and the sum of the centred stations' preloads */
  long long kend;    /* grid point whose step the run ended in (or reached) */
  rsfd_steady *steady; /* RSFD_SIM_TRANSIENT_AUTO: the detector; NULL when off or settled */
  int fail_dof;      /* divergence: the displacement beyond the bound, -1 if none */
  double fail_value; /* and its value */
} run;

/* Allocate the records for n grid points of the record window. */
static int records_alloc(rsfd_sim *s, long long npts, double t0, double dt) {
  for (int i = 0; i < s->nrec; ++i) {
    record *r = &s->rec[i];
    r->n = 0;
    r->t0 = t0;
    r->dt = dt * r->every;
    size_t cap = (size_t)((npts + r->every - 1) / r->every);
    if (cap < 1) cap = 1;
    if (r->ch[0] && r->cap >= cap) continue; /* the last run's buffers will do */
    for (int c = 0; c < 4; ++c) {
      free(r->ch[c]);
      r->ch[c] = malloc(cap * sizeof *r->ch[c]);
      if (!r->ch[c]) {
        for (int k = 0; k < 4; ++k) {
          free(r->ch[k]);
          r->ch[k] = NULL;
        }
        r->cap = 0;
        return RSFD_ENOMEM;
      }
    }
    r->cap = cap;
  }
  return RSFD_OK;
}

/* RSFD_SIM_TRACK_FORCES at a grid point of the record window: each enabled
 * element's force on its first body, and the force the ground receives from
 * the springs to ground (stiffness and dashpot), the elements whose second
 * body is the ground and the preloads of the centred stations (the static
 * load their support carries, model.h), their peak magnitudes kept. Left
 * out of the ground's sum: the stations' damping to ground, a model of the
 * losses (air, structure) that no support carries; the 2X misalignment
 * model, whose force is an excitation at its station that no body of the
 * model reacts; unbalances, gravity and constant forces, which are loads,
 * not connections. The evaluation leaves the run untouched: an angle
 * it looks up at the grid time is one the next step uses unchanged
 * (model/system.h), and an element whose force fails here (a damper at
 * eps >= 1) is skipped, since the step from this very state fails the run
 * on its own. */
static void track_forces(run *r, double t, const double *q, const double *v) {
  rsfd_sim *s = r->s;
  rsfd_system *sys = &r->sys;
  double *F = r->fbuf, g[2] = {-r->preload[0], -r->preload[1]};
  const int failed = sys->failed_element;
  for (int i = 0; i < sys->nel; ++i) {
    const rsfd_sys_element *e = &sys->el[i];
    const int user = e->kind == RSFD_ELEMENT_USER;
    double f[2] = {0.0, 0.0};
    if (rsfd_system_element_force(sys, i, t, q, v, F) == RSFD_OK) {
      if (e->d0 >= 0) {
        f[0] = F[e->d0];
        f[1] = F[e->d0 + 1];
      } else if (user) { /* a user element whose first station is the ground */
        f[0] = sys->user_ground[0];
        f[1] = sys->user_ground[1];
      }
      if (user) {
        g[0] += sys->user_ground[0];
        g[1] += sys->user_ground[1];
      } else if (e->d1 < 0 && e->kind != RSFD_ELEMENT_MISALIGN2X) {
        g[0] -= f[0];
        g[1] -= f[1];
      }
      const double a = hypot(f[0], f[1]);
      if (!(a <= s->peakf[e->index])) s->peakf[e->index] = a;
    } else {
      sys->failed_element = failed;
    }
    /* back to zero where the element wrote */
    if (user) {
      for (int j = 0; j < e->un; ++j)
        if (e->ust[j] >= 0) F[2 * e->ust[j]] = F[2 * e->ust[j] + 1] = 0.0;
    } else {
      if (e->d0 >= 0) F[e->d0] = F[e->d0 + 1] = 0.0;
      if (e->d1 >= 0) F[e->d1] = F[e->d1 + 1] = 0.0;
    }
  }
  for (int j = 0; j < sys->nsp; ++j) {
    if (sys->spb[j] >= 0) continue;
    const int d = sys->spa[j];
    g[0] += sys->spk[j] * q[d] + sys->spc[j] * v[d];
    g[1] += sys->spk[j] * q[d + 1] + sys->spc[j] * v[d + 1];
  }
  const double a = hypot(g[0], g[1]);
  if (!(a <= s->peakg)) s->peakg = a;
}

/* Grid point k reached with state y: callbacks, records, damper orbits. */
static int grid_point(run *r, long long k) {
  rsfd_sim *s = r->s;
  const double t = (double)k * r->dt;
  const double *q = r->y, *v = r->y + r->nd;
  if (s->sample && s->sample(s->sample_ud, t, q, v, r->nd) != 0) {
    rsfd_errmsg_set(s->msg, "rsfd_sim_run: the sample callback failed at t = %.9g s", t);
    return RSFD_ECALLBACK;
  }
  if (k >= r->ktrans && k < r->ktotal) {
    const long long j = k - r->ktrans;
    for (int i = 0; i < s->nrec; ++i) {
      record *rc = &s->rec[i];
      if (rc->every > 1 && j % rc->every) continue;
      const int d = 2 * rc->station;
      rc->ch[0][rc->n] = q[d];
      rc->ch[1][rc->n] = q[d + 1];
      rc->ch[2][rc->n] = v[d];
      rc->ch[3][rc->n] = v[d + 1];
      rc->n++;
    }
    for (int i = 0; i < r->sys.nel; ++i) {
      const rsfd_sys_element *e = &r->sys.el[i];
      if (e->kind != RSFD_ELEMENT_SFD) continue;
      const double x = q[e->d0] - (e->d1 >= 0 ? q[e->d1] : 0.0);
      const double yy = q[e->d0 + 1] - (e->d1 >= 0 ? q[e->d1 + 1] : 0.0);
      /* the largest e^2 here; rsfd_sim_run turns it into eps = sqrt(e^2) / c,
       * which is monotonic in e^2, at the end (the same bits as the largest
       * eps, without a square root and a division per step) */
      const double e2 = x * x + yy * yy;
      if (!(e2 <= s->maxeps[e->index])) s->maxeps[e->index] = e2;
    }
    if (r->fbuf) track_forces(r, t, q, v);
  }
  if (s->progress && k > r->kstart && k % r->spr == 0 &&
      s->progress(s->progress_ud,
                  r->pf0 + (r->pf1 - r->pf0) * (double)(k - r->kstart) /
                               (double)(r->ktotal - r->kstart)) != 0) {
    rsfd_errmsg_set(s->msg, "rsfd_sim_run: cancelled by the progress callback at t = %.9g s", t);
    return RSFD_ECANCELLED;
  }
  return RSFD_OK;
}

/* RSFD_EDIVERGED if the state is not finite or beyond the bound (the message
 * only on failure, and the displacement that failed in r->fail_dof, -1 for a
 * non-finite state). */
static int check_state(run *r, double t) {
  const double *y = r->y, bound = r->maxdisp;
  if (rsfd_state_within(y, r->nd, bound)) return RSFD_OK;
  for (int i = 0; i < r->nd; ++i)
    if (!isfinite(y[i])) {
      r->fail_dof = -1;
      rsfd_errmsg_set(r->s->msg, "rsfd_sim_run: the state turned non-finite at t = %.9g s", t);
      return RSFD_EDIVERGED;
    }
  for (int i = 0; i < r->nd; ++i)
    if (fabs(y[i]) > bound) {
      r->fail_dof = i;
      r->fail_value = y[i];
      rsfd_errmsg_set(r->s->msg,
                      "rsfd_sim_run: station %d %s = %g m exceeds RSFD_SIM_MAX_DISPLACEMENT = %g m "
                      "at t = %.9g s",
                      i / 2, i % 2 ? "y" : "x", y[i], bound, t);
      return RSFD_EDIVERGED;
    }
  return RSFD_EDIVERGED;
}

static int element_failed(run *r, int rc, double t) {
  rsfd_sim *s = r->s;
  const int el = r->sys.failed_element;
  s->stat[RSFD_SIM_STAT_FAILED_ELEMENT] = el;
  const char *nm = el >= 0 ? s->m->el[el].name : "";
  rsfd_errmsg_set(s->msg, "rsfd_sim_run: element %d%s%s%s: %s at t = %.9g s", el,
                  nm[0] ? " \"" : "", nm, nm[0] ? "\"" : "", rsfd_strerror(rc), t);
  return rc;
}

/* The message of a run the budget ended (RSFD_ELIMIT: which limit, its
 * value and the time reached) or the progress callback cancelled between
 * grid points. */
static void budget_message(run *r, const rsfd_budget *b, int rc, double t) {
  rsfd_sim *s = r->s;
  if (rc == RSFD_ECANCELLED)
    rsfd_errmsg_set(s->msg, "rsfd_sim_run: cancelled by the progress callback at t = %.9g s", t);
  else if (b->end == RSFD_BUDGET_TIME)
    rsfd_errmsg_set(s->msg,
                    "rsfd_sim_run: the time limit ran out: RSFD_SIM_TIME_LIMIT = %g s of wall "
                    "clock, at t = %.9g s of %.9g s",
                    b->time_limit, t, b->span);
  else
    rsfd_errmsg_set(s->msg,
                    "rsfd_sim_run: the step budget ran out: %.0f steps (accepted + rejected; "
                    "RSFD_SIM_MAX_STEPS%s), at t = %.9g s of %.9g s",
                    b->max_steps, s->v[RSFD_SIM_MAX_STEPS] > 0 ? "" : " = 0: 1000 per grid point",
                    t, b->span);
}

/* RSFD_SIM_TRANSIENT_AUTO at revolution boundary k of the transient: the
 * Poincaré sample; once settled, the record window starts here (and the run
 * is that much shorter: returns 1). At the most transient revolutions the
 * window starts anyway, not settled. */
static int settle_check(run *r, long long k) {
  rsfd_sim *s = r->s;
  const int settled = k < r->ktrans && rsfd_steady_add(r->steady, r->y);
  if (!settled && k < r->ktrans) return 0;
  s->stat[RSFD_SIM_STAT_SETTLED] = settled;
  if (settled) {
    r->ktotal = k + (r->ktotal - r->ktrans);
    r->ktrans = k;
    for (int i = 0; i < s->nrec; ++i) s->rec[i].t0 = (double)k * r->dt;
  }
  r->steady = NULL; /* the run owns it; freed by rsfd_sim_run */
  return settled;
}

static int integrate(run *r) {
  rsfd_sim *s = r->s;
  const int kind = (int)s->v[RSFD_SIM_INTEGRATOR];
  rsfd_rk4 rk = {0};
  rsfd_adaptive *ad = NULL;
  int rc = kind == RSFD_INTEGRATOR_RK4
               ? rsfd_rk4_alloc(&rk, 2 * r->nd)
               : rsfd_adaptive_create(&ad, &r->sys, kind, s->v[RSFD_SIM_RTOL],
                                      s->v[RSFD_SIM_ATOL], r->dt);
  if (rc != RSFD_OK) return rc;
  rsfd_budget b = {0};
  const double kspan = (double)(r->ktotal - r->kstart);
  b.max_steps = s->v[RSFD_SIM_MAX_STEPS] > 0
                    ? s->v[RSFD_SIM_MAX_STEPS]
                    : r->steps0 + RSFD_BUDGET_STEPS_PER_POINT * kspan;
  b.time_limit = s->v[RSFD_SIM_TIME_LIMIT];
  b.wall0 = r->wall0;
  b.next = r->steps0 + RSFD_BUDGET_CHECK_EVERY;
  b.span = (double)r->ktotal * r->dt;
  if (kind != RSFD_INTEGRATOR_RK4) { /* RK4 reaches a revolution in at most 65536 steps */
    b.progress = s->progress;
    b.progress_ud = s->progress_ud;
  }
  double tend = 0;
  long long k = r->kstart, knext = r->kstart; /* the next checkpoint's grid point */
  double *const ck = r->ck;
  const size_t ny = (size_t)(2 * r->nd);
  if (ck) memcpy(ck + 2 * ny, r->y, ny * sizeof *ck);
  for (; k < r->ktotal; ++k) {
    if (r->steady && k % r->spr == 0 && settle_check(r, k)) {
      /* a shorter run: the budget's span and automatic step count with it, so
       * that the progress fraction and the limits are a fixed run's */
      b.span = (double)r->ktotal * r->dt;
      if (!(s->v[RSFD_SIM_MAX_STEPS] > 0))
        b.max_steps = r->steps0 + RSFD_BUDGET_STEPS_PER_POINT * (double)(r->ktotal - r->kstart);
    }
    if ((rc = grid_point(r, k)) != RSFD_OK) break;
    if (ck && k == knext) { /* a revolution boundary: once per revolution */
      memcpy(ck + ny * (size_t)((k / r->spr) & 1), r->y, ny * sizeof *ck);
      knext += r->spr;
    }
    const double t = (double)k * r->dt, t1 = (double)(k + 1) * r->dt;
    if (kind == RSFD_INTEGRATOR_RK4) {
      double tf = t;
      if ((rc = rsfd_budget_check(&b, r->steps0 + (double)(k - r->kstart), t)) != RSFD_OK) {
        tend = t;
        budget_message(r, &b, rc, t);
        break;
      }
      rc = rsfd_rk4_step(&rk, &r->sys, t, t1, r->y, &tf);
      if (rc != RSFD_OK) {
        tend = tf;
        rc = element_failed(r, rc, tf);
        break;
      }
      s->stat[RSFD_SIM_STAT_STEPS] += 1;
    } else {
      double tt = t;
      rc = rsfd_adaptive_advance(ad, &tt, t1, r->y, &b);
      if (rc != RSFD_OK) {
        tend = tt;
        if (rc == RSFD_ELIMIT || rc == RSFD_ECANCELLED)
          budget_message(r, &b, rc, tt);
        else if (rc == RSFD_ENOCONVERGE)
          rsfd_errmsg_set(s->msg,
                          "rsfd_sim_run: the adaptive step fell to round-off at t = %.9g s", tt);
        else if (rc == RSFD_EDIVERGED)
          rsfd_errmsg_set(s->msg, "rsfd_sim_run: the slope turned non-finite at t = %.9g s", tt);
        else
          rc = element_failed(r, rc, tt);
        break;
      }
    }
    if ((rc = check_state(r, t1)) != RSFD_OK) {
      tend = t1;
      break;
    }
  }
  if (rc == RSFD_OK) {
    tend = (double)r->ktotal * r->dt;
    rc = grid_point(r, r->ktotal); /* the end state: callback and final progress */
  } else if (tend == 0) {
    tend = (double)k * r->dt;
  }
  s->stat[RSFD_SIM_STAT_END_TIME] = tend;
  r->kend = k;
  if (ad) {
    rsfd_adaptive_counts(ad, &s->stat[RSFD_SIM_STAT_STEPS], &s->stat[RSFD_SIM_STAT_REJECTED_STEPS]);
    rsfd_adaptive_destroy(ad);
  }
  rsfd_rk4_free(&rk);
  return rc;
}

/* The message of a failure the step check put down to the step: the cause,
 * then the advice, with the check that found it when the whole fits. The
 * cause is worded shortly (for a damper, "touches its housing" instead of
 * RSFD_ETOUCH's text) so that the advice fits in RSFD_ERRMSG_LEN with any
 * element name. */
static void step_message(run *r, int rc, const rsfd_step_verdict *v) {
  rsfd_sim *s = r->s;
  const double t = s->stat[RSFD_SIM_STAT_END_TIME];
  const int el = (int)s->stat[RSFD_SIM_STAT_FAILED_ELEMENT];
  char cause[RSFD_ERRMSG_LEN], check[64], msg[2 * RSFD_ERRMSG_LEN];
  if (el >= 0) {
    const char *nm = s->m->el[el].name;
    snprintf(cause, sizeof cause, "element %d%s%s%s %s", el, nm[0] ? " \"" : "", nm,
             nm[0] ? "\"" : "", rc == RSFD_ETOUCH ? "touches its housing" : rsfd_strerror(rc));
  } else if (r->fail_dof >= 0) {
    snprintf(cause, sizeof cause, "station %d %s = %g m exceeds RSFD_SIM_MAX_DISPLACEMENT",
             r->fail_dof / 2, r->fail_dof % 2 ? "y" : "x", r->fail_value);
  } else {
    snprintf(cause, sizeof cause, "the state turned non-finite");
  }
  if (v->check == RSFD_STEP_CHECK_STABILITY)
    snprintf(check, sizeof check, "RK4 is unstable for a %.3g rad/s mode; ", v->mode);
  else
    snprintf(check, sizeof check, "a half-step rerun passes t = %.6g s; ", v->tpass);
  static const char F[] = "rsfd_sim_run: %s at t = %.9g s; the step is too coarse for this model "
                          "(%stry RSFD_SIM_STEPS_PER_REV = %d or more, or an adaptive integrator)";
  const int len = snprintf(msg, sizeof msg, F, cause, t, check, v->steps_per_rev);
  if (len < 0 || len >= RSFD_ERRMSG_LEN)
    snprintf(msg, sizeof msg, F, cause, t, "", v->steps_per_rev);
  rsfd_errmsg_set(s->msg, "%s", msg);
}

/* An RK4 run that ended with RSFD_ETOUCH or RSFD_EDIVERGED: is the step the
 * cause? (step_check.h). Records, counters and the status stay as the run
 * left them; only the suggestion and the message change. */
static void diagnose(run *r, int rc) {
  rsfd_sim *s = r->s;
  const size_t ny = (size_t)(2 * r->nd);
  /* the checkpoint a whole revolution before the failing step (or the start) */
  const long long b1 = r->kend / r->spr, b0 = b1 > 0 ? b1 - 1 : 0;
  const rsfd_step_run in = {&r->sys, r->spr, r->kend, r->ktotal, r->maxdisp,
                            r->ck + 2 * ny, r->ck + ny * (size_t)(b0 & 1), b0 * r->spr};
  rsfd_step_verdict v;
  rsfd_step_check(&in, &v);
  if (v.steps_per_rev <= 0) return;
  s->stat[RSFD_SIM_STAT_SUGGESTED_STEPS_PER_REV] = v.steps_per_rev;
  step_message(r, rc, &v);
}

int rsfd_sim_start_state(rsfd_sim *s, double *y, const char *func) {
  const int start = (int)s->v[RSFD_SIM_START], nd = 2 * s->m->nst;
  double *q = y, *v = y + nd;
  if (start == RSFD_START_GIVEN && s->n0 != nd) {
    rsfd_errmsg_set(s->msg, "%s: RSFD_START_GIVEN needs an initial state of %d dofs (have %d)",
                    func, nd, s->n0);
    return RSFD_EINVAL;
  }
  memset(y, 0, (size_t)(2 * nd) * sizeof *y);
  if (start == RSFD_START_STATIC) {
    memcpy(q, s->m->qstatic, (size_t)nd * sizeof *q);
  } else if (start == RSFD_START_GIVEN) {
    memcpy(q, s->q0, (size_t)nd * sizeof *q);
    memcpy(v, s->v0, (size_t)nd * sizeof *v);
  }
  return RSFD_OK;
}

int rsfd_sim_solve_static(rsfd_sim *s, const char *func) {
  rsfd_model *m = s->m;
  /* the static problem gives the start, the preloads of centred stations and
   * the rubs' centres; a run from rest or a given state needs it only for
   * the last two */
  int need_static = (int)s->v[RSFD_SIM_START] == RSFD_START_STATIC;
  for (int i = 0; !need_static && i < m->nst; ++i) need_static = m->st[i].centred;
  for (int i = 0; !need_static && i < m->nel; ++i)
    need_static = m->el[i].enabled && m->el[i].kind == RSFD_ELEMENT_RUB;
  const int rc = need_static ? rsfd_model_solve_static(m) : RSFD_OK;
  if (rc != RSFD_OK) rsfd_errmsg_set(s->msg, "%s: %s", func, rsfd_model_errmsg(m));
  return rc;
}

/* Checks made once per rsfd_sim_run, before its first stage. */
static int run_checks(rsfd_sim *s) {
  rsfd_model *m = s->m;
  const int resp = (int)m->v[RSFD_MODEL_RESPONSE_STATION];
  if (m->nst < 1) {
    rsfd_errmsg_set(s->msg, "rsfd_sim_run: the model has no stations");
    return RSFD_EINVAL;
  }
  if (resp >= m->nst) {
    rsfd_errmsg_set(s->msg,
                    "rsfd_sim_run: RSFD_MODEL_RESPONSE_STATION = %d is not a station (0..%d)",
                    resp, m->nst - 1);
    return RSFD_EINVAL;
  }
  for (int i = 1; i < s->nrec; ++i)
    if (s->rec[i].station >= m->nst) {
      rsfd_errmsg_set(s->msg, "rsfd_sim_run: record %d follows station %d, not in the model", i,
                      s->rec[i].station);
      return RSFD_EINVAL;
    }
  if (s->v[RSFD_SIM_HARMONIC_TOL] > 0 && (int)s->v[RSFD_SIM_INTEGRATOR] != RSFD_INTEGRATOR_RK4) {
    rsfd_errmsg_set(s->msg,
                    "rsfd_sim_run: RSFD_SIM_HARMONIC_TOL = %g chooses the fixed step of "
                    "RSFD_INTEGRATOR_RK4; an adaptive integrator controls its error by "
                    "RSFD_SIM_RTOL and RSFD_SIM_ATOL",
                    s->v[RSFD_SIM_HARMONIC_TOL]);
    return RSFD_EINVAL;
  }
  s->rec[0].station = resp;
  return rsfd_sim_solve_static(s, "rsfd_sim_run");
}

/* Empty the records and the results of the record window (the stats a
 * stage sets are reset too; the counters are the caller's). */
static void clear_results(rsfd_sim *s) {
  for (int i = 0; i < s->nrec; ++i) s->rec[i].n = 0; /* buffers kept for reuse */
  s->stat[RSFD_SIM_STAT_FAILED_ELEMENT] = -1;
  s->stat[RSFD_SIM_STAT_SETTLED] = -1; /* until a record window starts */
  s->stat[RSFD_SIM_STAT_TRANSIENT_REVS] = 0;
  s->stat[RSFD_SIM_STAT_SUGGESTED_STEPS_PER_REV] = 0;
  free(s->maxeps);
  s->maxeps = NULL;
  free(s->peakf);
  s->peakf = NULL;
  s->peakg = NAN;
}

int rsfd_sim_stage_run(rsfd_sim *s, const rsfd_sim_stage *st, double *y) {
  rsfd_model *m = s->m;
  clear_results(s);
  int rc = RSFD_OK;
  run r;
  memset(&r, 0, sizeof r);
  r.s = s;
  r.wall0 = st->wall0;
  r.fail_dof = -1;
  r.nd = 2 * m->nst;
  r.spr = st->steps_per_rev;
  r.kstart = st->start_rev * r.spr;
  r.ktrans = r.kstart + st->transient_revs * r.spr;
  r.ktotal = r.ktrans + st->record_revs * r.spr;
  r.pf0 = st->progress0;
  r.pf1 = st->progress1;
  r.steps0 = s->stat[RSFD_SIM_STAT_STEPS] + s->stat[RSFD_SIM_STAT_REJECTED_STEPS];
  rsfd_steady steady;
  int steady_on = 0;
  if (s->v[RSFD_SIM_TRANSIENT_AUTO] != 0) {
    if (rsfd_steady_init(&steady, (size_t)r.nd, (size_t)s->v[RSFD_SIM_STEADY_WINDOW],
                         s->v[RSFD_SIM_STEADY_TOL]) != RSFD_OK) {
      rsfd_errmsg_set(s->msg, "rsfd_sim_run: out of memory");
      return RSFD_ENOMEM;
    }
    steady_on = 1;
    r.steady = &steady;
  }
  r.dt = RSFD_TWO_PI / (m->v[RSFD_MODEL_SPEED] * (double)r.spr);
  r.maxdisp = s->v[RSFD_SIM_MAX_DISPLACEMENT];
  s->nmaxeps = m->nel;
  s->maxeps = malloc((size_t)(m->nel > 0 ? m->nel : 1) * sizeof *s->maxeps);
  r.y = malloc((size_t)(2 * r.nd) * sizeof *r.y);
  /* the step check's checkpoints: without them (out of memory) the run is
   * the same, and a failure is not diagnosed; a stage that goes on from an
   * earlier one's state has no start state at t = 0 to rerun from */
  if ((int)s->v[RSFD_SIM_INTEGRATOR] == RSFD_INTEGRATOR_RK4 && r.kstart == 0)
    r.ck = malloc(3 * (size_t)(2 * r.nd) * sizeof *r.ck);
  const int track = s->v[RSFD_SIM_TRACK_FORCES] != 0;
  if (track) {
    s->peakf = malloc((size_t)(m->nel > 0 ? m->nel : 1) * sizeof *s->peakf);
    r.fbuf = calloc((size_t)r.nd, sizeof *r.fbuf);
    /* NaN until the record window measures it (enabled elements only) */
    for (int i = 0; s->peakf && i < m->nel; ++i) s->peakf[i] = NAN;
    /* the preloads as the system applies them (model/system.c) */
    for (int i = 0; i < m->nst; ++i)
      if (m->st[i].centred) {
        r.preload[0] += m->st[i].preload[0];
        r.preload[1] += m->st[i].preload[1];
      }
  }
  if (!s->maxeps || !r.y || (track && (!s->peakf || !r.fbuf)) ||
      (rc = rsfd_system_build(&r.sys, m, RSFD_SYS_DYNAMIC)) != RSFD_OK ||
      (rc = records_alloc(s, r.ktotal - r.ktrans, (double)r.ktrans * r.dt, r.dt)) != RSFD_OK) {
    if (rc == RSFD_OK) rc = RSFD_ENOMEM;
  }
  if (rc == RSFD_OK) {
    /* NaN until the record window measures it (enabled dampers only) */
    for (int i = 0; i < m->nel; ++i) s->maxeps[i] = NAN;
    if (r.kstart > 0)
      memcpy(r.y, y, (size_t)(2 * r.nd) * sizeof *r.y);
    else
      rc = rsfd_sim_start_state(s, r.y, "rsfd_sim_run");
    if (rc == RSFD_OK) rc = integrate(&r);
    s->stat[RSFD_SIM_STAT_RHS_EVALUATIONS] += (double)r.sys.nrhs;
    if (r.kend >= r.ktrans) s->stat[RSFD_SIM_STAT_TRANSIENT_REVS] =
        (double)((r.ktrans - r.kstart) / r.spr);
    else s->stat[RSFD_SIM_STAT_SETTLED] = -1; /* ended before a record window */
    if ((rc == RSFD_ETOUCH || rc == RSFD_EDIVERGED) && r.ck) diagnose(&r, rc);
    for (int i = 0; i < r.sys.nel; ++i) {
      const rsfd_sys_element *e = &r.sys.el[i];
      if (e->kind == RSFD_ELEMENT_SFD && !isnan(s->maxeps[e->index]))
        s->maxeps[e->index] = sqrt(s->maxeps[e->index]) / e->clearance;
    }
    if (rc == RSFD_OK && y) memcpy(y, r.y, (size_t)(2 * r.nd) * sizeof *y);
  }
  if (rc == RSFD_ENOMEM) rsfd_errmsg_set(s->msg, "rsfd_sim_run: out of memory");
  s->stat[RSFD_SIM_STAT_STEPS_PER_REV_USED] = (double)r.spr;
  s->stat[RSFD_SIM_STAT_RECORD_REVS_USED] = (double)st->record_revs;
  s->stat[RSFD_SIM_STAT_STAGES] += 1;
  free(r.y);
  free(r.ck);
  free(r.fbuf);
  if (steady_on) rsfd_steady_free(&steady);
  rsfd_system_free(&r.sys);
  return rc;
}

int rsfd_sim_run(rsfd_sim *s) {
  if (!s) return RSFD_EINVAL;
  const double wall0 = rsfd_budget_clock();
  for (int i = 1; i <= NSTAT; ++i) s->stat[i] = 0;
  clear_results(s); /* also when the checks fail: no result of an earlier run stays */
  s->stat[RSFD_SIM_STAT_HARMONIC_ERROR] = -1;
  int rc = run_checks(s);
  if (rc != RSFD_OK) return (int)(s->stat[RSFD_SIM_STAT_STATUS] = rc);
  if (s->v[RSFD_SIM_HARMONIC_TOL] > 0) {
    /* a stage that failed and was run again finer leaves its message; a run
     * that succeeds leaves the message as it was (sim.h) */
    char before[RSFD_ERRMSG_LEN];
    memcpy(before, s->msg, sizeof before);
    rc = rsfd_sim_run_accurate(s, wall0);
    if (rc == RSFD_OK) memcpy(s->msg, before, sizeof before);
  } else {
    const rsfd_sim_stage st = {(long long)s->v[RSFD_SIM_STEPS_PER_REV], 0,
                               (long long)s->v[RSFD_SIM_TRANSIENT_REVS],
                               (long long)s->v[RSFD_SIM_RECORD_REVS], 0.0, 1.0, wall0};
    rc = rsfd_sim_stage_run(s, &st, NULL);
  }
  return (int)(s->stat[RSFD_SIM_STAT_STATUS] = rc);
}

/* ---- results --------------------------------------------------------------- */

int rsfd_sim_get_stat(const rsfd_sim *s, rsfd_sim_stat stat, double *value) {
  if (!s || !value || stat < 1 || stat > NSTAT) return RSFD_EINVAL;
  *value = s->stat[stat];
  return RSFD_OK;
}

int rsfd_sim_record_data(const rsfd_sim *s, int record_index, rsfd_channel channel,
                         const double **data, size_t *n) {
  if (!s || !data || !n || record_index < 0 || record_index >= s->nrec || channel < 0 ||
      channel > 3)
    return RSFD_EINVAL;
  const record *r = &s->rec[record_index];
  *data = r->ch[channel];
  *n = r->ch[channel] ? r->n : 0;
  return RSFD_OK;
}

int rsfd_sim_record_timing(const rsfd_sim *s, int record_index, double *t0, double *dt) {
  if (!s || record_index < 0 || record_index >= s->nrec) return RSFD_EINVAL;
  if (t0) *t0 = s->rec[record_index].t0;
  if (dt) *dt = s->rec[record_index].dt;
  return RSFD_OK;
}

int rsfd_sim_record_station(const rsfd_sim *s, int record_index, int *station) {
  if (!s || !station || record_index < 0 || record_index >= s->nrec) return RSFD_EINVAL;
  *station = record_index == 0 && s->rec[0].station < 0
                 ? (int)s->m->v[RSFD_MODEL_RESPONSE_STATION]
                 : s->rec[record_index].station;
  return RSFD_OK;
}

int rsfd_sim_max_eccentricity(const rsfd_sim *s, int element, double *eps) {
  if (!s || !eps || !s->maxeps || element < 0 || element >= s->nmaxeps ||
      isnan(s->maxeps[element]))
    return RSFD_EINVAL;
  *eps = s->maxeps[element];
  return RSFD_OK;
}

int rsfd_sim_peak_element_force(const rsfd_sim *s, int element, double *f) {
  if (!s || !f || !s->peakf || element < 0 || element >= s->nmaxeps ||
      isnan(s->peakf[element]))
    return RSFD_EINVAL;
  *f = s->peakf[element];
  return RSFD_OK;
}

int rsfd_sim_peak_ground_force(const rsfd_sim *s, double *f) {
  if (!s || !f || !s->peakf || isnan(s->peakg)) return RSFD_EINVAL;
  *f = s->peakg;
  return RSFD_OK;
}

int rsfd_sim_harmonic_phasor(const rsfd_sim *s, double order, rsfd_window window,
                             double re_im[2]) {
  if (!s || !re_im || !(order >= 0) || !isfinite(order)) return RSFD_EINVAL;
  const record *r = &s->rec[0];
  if (!r->ch[0] || r->n < 2) return RSFD_EINVAL;
  const int dir = (int)s->m->v[RSFD_MODEL_RESPONSE_DIRECTION];
  const double w = order * s->m->v[RSFD_MODEL_SPEED];
  return rsfd_spectrum_phasor_at(r->ch[dir], r->n, r->dt, w, window, re_im);
}

/* The phasor's modulus, as rsfd_spectrum_amplitude_at takes it from the same
 * direct sum. */
int rsfd_sim_harmonic(const rsfd_sim *s, double order, rsfd_window window, double *amplitude) {
  double c[2];
  if (!amplitude) return RSFD_EINVAL;
  const int rc = rsfd_sim_harmonic_phasor(s, order, window, c);
  if (rc == RSFD_OK) *amplitude = hypot(c[0], c[1]);
  return rc;
}
