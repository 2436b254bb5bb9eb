/* The rotor model builder: stations, springs, unbalances, constant forces,
 * force elements, names. The static solve is static_solve.c, the force
 * evaluation system.c, the named fault states states.c. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "element_kinds.h"
#include "model_internal.h"
#include "rotorsfd/status.h"

static const rsfd_param_spec SPEC[RSFD_MODEL_NPARAM] = {
    {RSFD_MODEL_SPEED, "RSFD_MODEL_SPEED", "shaft speed w (rad/s)", DBL_MIN, DBL_MAX, 0},
    {RSFD_MODEL_GRAVITY, "RSFD_MODEL_GRAVITY", "gravity g (m/s^2, acting in -y)", 0, DBL_MAX, 0},
    {RSFD_MODEL_RESPONSE_STATION, "RSFD_MODEL_RESPONSE_STATION", "response station", 0, 1e9, 1},
    {RSFD_MODEL_RESPONSE_DIRECTION, "RSFD_MODEL_RESPONSE_DIRECTION",
     "response direction (0: x, 1: y)", 0, 1, 1},
};

int rsfd_model_create(rsfd_model **out) {
  if (!out) return RSFD_EINVAL;
  rsfd_model *m = calloc(1, sizeof *m);
  *out = m;
  if (!m) return RSFD_ENOMEM;
  m->v[RSFD_MODEL_SPEED] = 1000.0;
  m->v[RSFD_MODEL_GRAVITY] = 0.0;
  m->v[RSFD_MODEL_RESPONSE_STATION] = 0;
  m->v[RSFD_MODEL_RESPONSE_DIRECTION] = 1;
  return RSFD_OK;
}

static void element_free(rsfd_element *e) {
  if (e->h) rsfd_kind_ops_of(e->kind)->destroy(e->h);
  free(e->ust);
  e->h = NULL;
  e->ust = NULL;
}

void rsfd_model_destroy(rsfd_model *m) {
  if (!m) return;
  for (int i = 0; i < m->nel; ++i) element_free(&m->el[i]);
  free(m->el);
  free(m->st);
  free(m->sp);
  free(m->ub);
  free(m->qstatic);
  rsfd_model_states_free(m);
  free(m);
}

/* A deep copy of e's handle into *out (the user station list too). */
static int element_copy(const rsfd_element *e, rsfd_element *out) {
  *out = *e;
  out->h = NULL;
  out->ust = NULL;
  int rc = e->h ? rsfd_kind_ops_of(e->kind)->clone(e->h, &out->h) : RSFD_OK;
  if (rc == RSFD_OK && e->ust) {
    out->ust = rsfd_memdup(e->ust, (size_t)e->un * sizeof *e->ust);
    if (!out->ust) rc = RSFD_ENOMEM;
  }
  if (rc != RSFD_OK) element_free(out);
  return rc;
}

int rsfd_model_clone(const rsfd_model *m, rsfd_model **out) {
  if (!out) return RSFD_EINVAL;
  *out = NULL;
  if (!m) return RSFD_EINVAL;
  rsfd_model *c = calloc(1, sizeof *c);
  if (!c) return RSFD_ENOMEM;
  memcpy(c->v, m->v, sizeof m->v);
  int ok = 1;
  if (m->capst) {
    c->st = rsfd_memdup(m->st, (size_t)m->capst * sizeof *m->st);
    c->qstatic = rsfd_memdup(m->qstatic, (size_t)m->capst * 2 * sizeof *m->qstatic);
    ok = c->st && c->qstatic;
    c->nst = m->nst;
    c->capst = m->capst;
  }
  if (ok && m->capsp) {
    c->sp = rsfd_memdup(m->sp, (size_t)m->capsp * sizeof *m->sp);
    ok = c->sp != NULL;
    c->nsp = m->nsp;
    c->capsp = m->capsp;
  }
  if (ok && m->capub) {
    c->ub = rsfd_memdup(m->ub, (size_t)m->capub * sizeof *m->ub);
    ok = c->ub != NULL;
    c->nub = m->nub;
    c->capub = m->capub;
  }
  if (ok && m->capel) {
    c->el = calloc((size_t)m->capel, sizeof *c->el);
    ok = c->el != NULL;
    c->capel = m->capel;
    for (int i = 0; ok && i < m->nel; ++i) {
      ok = element_copy(&m->el[i], &c->el[i]) == RSFD_OK;
      if (ok) c->nel = i + 1;
    }
  }
  if (ok) ok = rsfd_model_states_copy(m, c) == RSFD_OK;
  if (!ok) {
    rsfd_model_destroy(c);
    return RSFD_ENOMEM;
  }
  *out = c;
  return RSFD_OK;
}

const char *rsfd_model_errmsg(const rsfd_model *m) { return m ? m->msg : ""; }

int rsfd_model_set(rsfd_model *m, rsfd_model_param p, double value) {
  if (!m) return RSFD_EINVAL;
  return rsfd_param_store(SPEC, RSFD_MODEL_NPARAM, m->v, (int)p, value, "rsfd_model_set",
                          m->msg);
}

int rsfd_model_get(const rsfd_model *m, rsfd_model_param p, double *value) {
  if (!m) return RSFD_EINVAL;
  return rsfd_param_load(SPEC, RSFD_MODEL_NPARAM, m->v, (int)p, value);
}

int rsfd_model_param_bounds(rsfd_model_param p, double *lo, double *hi) {
  return rsfd_param_bounds(SPEC, RSFD_MODEL_NPARAM, (int)p, lo, hi);
}

/* ---- validation helpers ------------------------------------------------ */

static int bad(rsfd_model *m, const char *func, const char *what, double value,
               const char *need) {
  rsfd_errmsg_set(m->msg, "%s: %s = %g %s", func, what, value, need);
  return RSFD_EINVAL;
}

static int check_station(rsfd_model *m, const char *func, const char *what, int s,
                         int ground_ok) {
  if (s >= 0 && s < m->nst) return RSFD_OK;
  if (ground_ok && s == RSFD_GROUND) return RSFD_OK;
  rsfd_errmsg_set(m->msg, "%s: %s = %d is not a station (0..%d%s)", func, what, s,
                  m->nst - 1, ground_ok ? " or RSFD_GROUND" : "");
  return RSFD_EINVAL;
}

static int check_nonneg(rsfd_model *m, const char *func, const char *what, double x) {
  return isfinite(x) && x >= 0 ? RSFD_OK : bad(m, func, what, x, "must be finite and >= 0");
}

static int check_finite(rsfd_model *m, const char *func, const char *what, double x) {
  return isfinite(x) ? RSFD_OK : bad(m, func, what, x, "must be finite");
}

int rsfd_model_grow(void **arr, int *cap, int n, size_t size) {
  if (n < *cap) return RSFD_OK;
  int nc = *cap ? 2 * *cap : 8;
  void *p = realloc(*arr, (size_t)nc * size);
  if (!p) return RSFD_ENOMEM;
  memset((char *)p + (size_t)*cap * size, 0, (size_t)(nc - *cap) * size);
  *arr = p;
  *cap = nc;
  return RSFD_OK;
}

/* ---- stations ------------------------------------------------------------ */

int rsfd_model_add_station(rsfd_model *m, double mass, double damping, int *index) {
  static const char F[] = "rsfd_model_add_station";
  if (!m) return RSFD_EINVAL;
  if (!(isfinite(mass) && mass > 0)) return bad(m, F, "mass", mass, "must be finite and > 0");
  if (check_nonneg(m, F, "damping", damping)) return RSFD_EINVAL;
  if (m->nst >= m->capst) {
    int cap = m->capst;
    if (rsfd_model_grow((void **)&m->st, &cap, m->nst, sizeof *m->st)) return RSFD_ENOMEM;
    double *q = realloc(m->qstatic, (size_t)cap * 2 * sizeof *q);
    if (!q) return RSFD_ENOMEM; /* m->st grew, harmlessly; capst unchanged */
    memset(q + 2 * m->capst, 0, (size_t)(cap - m->capst) * 2 * sizeof *q);
    m->qstatic = q;
    m->capst = cap;
  }
  rsfd_station *s = &m->st[m->nst];
  memset(s, 0, sizeof *s);
  s->mass = mass;
  s->damping = damping;
  m->qstatic[2 * m->nst] = m->qstatic[2 * m->nst + 1] = 0.0;
  if (index) *index = m->nst;
  m->nst++;
  return RSFD_OK;
}

int rsfd_model_station_count(const rsfd_model *m) { return m ? m->nst : 0; }

int rsfd_model_set_station(rsfd_model *m, int station, double mass, double damping) {
  static const char F[] = "rsfd_model_set_station";
  if (!m) return RSFD_EINVAL;
  if (check_station(m, F, "station", station, 0)) return RSFD_EINVAL;
  if (!(isfinite(mass) && mass > 0)) return bad(m, F, "mass", mass, "must be finite and > 0");
  if (check_nonneg(m, F, "damping", damping)) return RSFD_EINVAL;
  m->st[station].mass = mass;
  m->st[station].damping = damping;
  return RSFD_OK;
}

int rsfd_model_get_station(const rsfd_model *m, int station, double *mass, double *damping) {
  if (!m || station < 0 || station >= m->nst) return RSFD_EINVAL;
  if (mass) *mass = m->st[station].mass;
  if (damping) *damping = m->st[station].damping;
  return RSFD_OK;
}

int rsfd_model_set_centred(rsfd_model *m, int station, int centred) {
  if (!m) return RSFD_EINVAL;
  if (check_station(m, "rsfd_model_set_centred", "station", station, 0)) return RSFD_EINVAL;
  m->st[station].centred = centred != 0;
  if (!centred) m->st[station].preload[0] = m->st[station].preload[1] = 0.0;
  return RSFD_OK;
}

int rsfd_model_get_centred(const rsfd_model *m, int station, int *centred) {
  if (!m || !centred || station < 0 || station >= m->nst) return RSFD_EINVAL;
  *centred = m->st[station].centred;
  return RSFD_OK;
}

/* ---- springs, unbalances, forces ----------------------------------------- */

static int check_spring(rsfd_model *m, const char *F, double k, double c) {
  if (check_nonneg(m, F, "stiffness", k) || check_nonneg(m, F, "damping", c)) return RSFD_EINVAL;
  return RSFD_OK;
}

int rsfd_model_add_spring(rsfd_model *m, int a, int b, double stiffness, double damping,
                          int *index) {
  static const char F[] = "rsfd_model_add_spring";
  if (!m) return RSFD_EINVAL;
  if (check_station(m, F, "a", a, 0) || check_station(m, F, "b", b, 1)) return RSFD_EINVAL;
  if (a == b) {
    rsfd_errmsg_set(m->msg, "%s: a = b = %d: a spring needs two different ends", F, a);
    return RSFD_EINVAL;
  }
  if (check_spring(m, F, stiffness, damping)) return RSFD_EINVAL;
  if (rsfd_model_grow((void **)&m->sp, &m->capsp, m->nsp, sizeof *m->sp)) return RSFD_ENOMEM;
  rsfd_spring *s = &m->sp[m->nsp];
  memset(s, 0, sizeof *s);
  s->a = a;
  s->b = b;
  s->k = stiffness;
  s->c = damping;
  if (index) *index = m->nsp;
  m->nsp++;
  return RSFD_OK;
}

int rsfd_model_spring_count(const rsfd_model *m) { return m ? m->nsp : 0; }

int rsfd_model_set_spring(rsfd_model *m, int spring, double stiffness, double damping) {
  static const char F[] = "rsfd_model_set_spring";
  if (!m) return RSFD_EINVAL;
  if (spring < 0 || spring >= m->nsp) {
    rsfd_errmsg_set(m->msg, "%s: spring = %d is not a spring (0..%d)", F, spring, m->nsp - 1);
    return RSFD_EINVAL;
  }
  if (check_spring(m, F, stiffness, damping)) return RSFD_EINVAL;
  m->sp[spring].k = stiffness;
  m->sp[spring].c = damping;
  return RSFD_OK;
}

int rsfd_model_get_spring(const rsfd_model *m, int spring, int *a, int *b, double *stiffness,
                          double *damping) {
  if (!m || spring < 0 || spring >= m->nsp) return RSFD_EINVAL;
  const rsfd_spring *s = &m->sp[spring];
  if (a) *a = s->a;
  if (b) *b = s->b;
  if (stiffness) *stiffness = s->k;
  if (damping) *damping = s->c;
  return RSFD_OK;
}

static int check_unbalance(rsfd_model *m, const char *F, double mass, double ecc,
                           double phase) {
  if (check_nonneg(m, F, "mass", mass) || check_nonneg(m, F, "eccentricity", ecc) ||
      check_finite(m, F, "phase", phase))
    return RSFD_EINVAL;
  return RSFD_OK;
}

int rsfd_model_add_unbalance(rsfd_model *m, int station, double mass, double eccentricity,
                             double phase, int *index) {
  static const char F[] = "rsfd_model_add_unbalance";
  if (!m) return RSFD_EINVAL;
  if (check_station(m, F, "station", station, 0)) return RSFD_EINVAL;
  if (check_unbalance(m, F, mass, eccentricity, phase)) return RSFD_EINVAL;
  if (rsfd_model_grow((void **)&m->ub, &m->capub, m->nub, sizeof *m->ub)) return RSFD_ENOMEM;
  rsfd_unbalance *u = &m->ub[m->nub];
  u->station = station;
  u->mass = mass;
  u->ecc = eccentricity;
  u->phase = phase;
  if (index) *index = m->nub;
  m->nub++;
  return RSFD_OK;
}

int rsfd_model_unbalance_count(const rsfd_model *m) { return m ? m->nub : 0; }

int rsfd_model_set_unbalance(rsfd_model *m, int index, double mass, double eccentricity,
                             double phase) {
  static const char F[] = "rsfd_model_set_unbalance";
  if (!m) return RSFD_EINVAL;
  if (index < 0 || index >= m->nub) {
    rsfd_errmsg_set(m->msg, "%s: index = %d is not an unbalance (0..%d)", F, index, m->nub - 1);
    return RSFD_EINVAL;
  }
  if (check_unbalance(m, F, mass, eccentricity, phase)) return RSFD_EINVAL;
  m->ub[index].mass = mass;
  m->ub[index].ecc = eccentricity;
  m->ub[index].phase = phase;
  return RSFD_OK;
}

int rsfd_model_get_unbalance(const rsfd_model *m, int index, int *station, double *mass,
                             double *eccentricity, double *phase) {
  if (!m || index < 0 || index >= m->nub) return RSFD_EINVAL;
  const rsfd_unbalance *u = &m->ub[index];
  if (station) *station = u->station;
  if (mass) *mass = u->mass;
  if (eccentricity) *eccentricity = u->ecc;
  if (phase) *phase = u->phase;
  return RSFD_OK;
}

int rsfd_model_add_force(rsfd_model *m, int station, double fx, double fy) {
  static const char F[] = "rsfd_model_add_force";
  if (!m) return RSFD_EINVAL;
  if (check_station(m, F, "station", station, 0) || check_finite(m, F, "fx", fx) ||
      check_finite(m, F, "fy", fy))
    return RSFD_EINVAL;
  m->st[station].force[0] += fx;
  m->st[station].force[1] += fy;
  return RSFD_OK;
}

int rsfd_model_get_force(const rsfd_model *m, int station, double f[2]) {
  if (!m || !f || station < 0 || station >= m->nst) return RSFD_EINVAL;
  f[0] = m->st[station].force[0];
  f[1] = m->st[station].force[1];
  return RSFD_OK;
}

/* ---- elements -------------------------------------------------------------- */

/* Append an element owning handle h (already a copy). On failure h is freed
 * by the caller. */
static int add_element(rsfd_model *m, int kind, void *h, int s0, int s1, int *index) {
  if (rsfd_model_grow((void **)&m->el, &m->capel, m->nel, sizeof *m->el)) return RSFD_ENOMEM;
  rsfd_element *e = &m->el[m->nel];
  memset(e, 0, sizeof *e);
  e->kind = kind;
  e->h = h;
  e->st[0] = s0;
  e->st[1] = s1;
  e->enabled = 1;
  e->in_static = kind != RSFD_ELEMENT_RUB && kind != RSFD_ELEMENT_MISALIGN2X;
  if (index) *index = m->nel;
  m->nel++;
  return RSFD_OK;
}

static int check_pair(rsfd_model *m, const char *F, const char *wa, int a, const char *wb,
                      int b, int need_handle, const void *h) {
  if (!h && need_handle) {
    rsfd_errmsg_set(m->msg, "%s: the force-model handle is NULL", F);
    return RSFD_EINVAL;
  }
  if (check_station(m, F, wa, a, 0) || check_station(m, F, wb, b, 1)) return RSFD_EINVAL;
  if (a == b) {
    rsfd_errmsg_set(m->msg, "%s: %s = %s = %d: the element needs two different bodies", F, wa,
                    wb, a);
    return RSFD_EINVAL;
  }
  return RSFD_OK;
}

/* Check the bodies, copy the handle and append it as an element. */
static int add_handle(rsfd_model *m, int kind, const void *h, const char *func, const char *wa,
                      int a, const char *wb, int b, int *index) {
  if (!m) return RSFD_EINVAL;
  if (check_pair(m, func, wa, a, wb, b, 1, h)) return RSFD_EINVAL;
  const rsfd_kind_ops *ops = rsfd_kind_ops_of(kind);
  void *copy = NULL;
  if (ops->clone(h, &copy) != RSFD_OK) return RSFD_ENOMEM;
  int rc = add_element(m, kind, copy, a, b, index);
  if (rc != RSFD_OK) ops->destroy(copy);
  return rc;
}

int rsfd_model_add_bearing(rsfd_model *m, const rsfd_bearing *b, int inner, int outer,
                           int *index) {
  return add_handle(m, RSFD_ELEMENT_BEARING, b, "rsfd_model_add_bearing", "inner", inner,
                    "outer", outer, index);
}

int rsfd_model_add_sfd(rsfd_model *m, const rsfd_sfd *s, int journal, int housing,
                       int *index) {
  return add_handle(m, RSFD_ELEMENT_SFD, s, "rsfd_model_add_sfd", "journal", journal, "housing",
                    housing, index);
}

int rsfd_model_add_coupling(rsfd_model *m, const rsfd_coupling *cp, int hub_a, int hub_b,
                            int *index) {
  return add_handle(m, RSFD_ELEMENT_COUPLING, cp, "rsfd_model_add_coupling", "hub_a", hub_a,
                    "hub_b", hub_b, index);
}

int rsfd_model_add_rub(rsfd_model *m, const rsfd_rub *r, int station, int *index) {
  return add_handle(m, RSFD_ELEMENT_RUB, r, "rsfd_model_add_rub", "station", station, "stator",
                    RSFD_GROUND, index);
}

int rsfd_model_add_misalign2x(rsfd_model *m, const rsfd_misalign2x *mm, int station,
                              int *index) {
  return add_handle(m, RSFD_ELEMENT_MISALIGN2X, mm, "rsfd_model_add_misalign2x", "station",
                    station, "ground", RSFD_GROUND, index);
}

int rsfd_model_add_user_force(rsfd_model *m, const int *stations, int n, rsfd_user_force_fn fn,
                              void *userdata, int *index) {
  static const char F[] = "rsfd_model_add_user_force";
  if (!m) return RSFD_EINVAL;
  if (!fn || !stations || n < 1) {
    rsfd_errmsg_set(m->msg, "%s: %s", F,
                    !fn ? "fn is NULL" : !stations ? "stations is NULL" : "n must be >= 1");
    return RSFD_EINVAL;
  }
  for (int i = 0; i < n; ++i) {
    char what[32];
    snprintf(what, sizeof what, "stations[%d]", i);
    if (check_station(m, F, what, stations[i], 1)) return RSFD_EINVAL;
  }
  int *copy = rsfd_memdup(stations, (size_t)n * sizeof *stations);
  if (!copy) return RSFD_ENOMEM;
  int rc = add_element(m, RSFD_ELEMENT_USER, NULL, stations[0], n > 1 ? stations[1] : RSFD_GROUND,
                       index);
  if (rc) {
    free(copy);
    return rc;
  }
  rsfd_element *e = &m->el[m->nel - 1];
  e->ust = copy;
  e->un = n;
  e->fn = fn;
  e->userdata = userdata;
  return RSFD_OK;
}

int rsfd_model_element_count(const rsfd_model *m) { return m ? m->nel : 0; }

static rsfd_element *element_at(const rsfd_model *m, int index) {
  return m && index >= 0 && index < m->nel ? &m->el[index] : NULL;
}

int rsfd_model_get_element_kind(const rsfd_model *m, int index, rsfd_element_kind *kind) {
  const rsfd_element *e = element_at(m, index);
  if (!e || !kind) return RSFD_EINVAL;
  *kind = (rsfd_element_kind)e->kind;
  return RSFD_OK;
}

int rsfd_model_element_kind(const rsfd_model *m, int index) {
  const rsfd_element *e = element_at(m, index);
  return e ? e->kind : 0;
}

int rsfd_model_element_stations(const rsfd_model *m, int index, int st[2]) {
  const rsfd_element *e = element_at(m, index);
  if (!e || !st) return RSFD_EINVAL;
  st[0] = e->st[0];
  st[1] = e->st[1];
  return RSFD_OK;
}

static int no_element(rsfd_model *m, const char *F, int index) {
  if (m)
    rsfd_errmsg_set(m->msg, "%s: index = %d is not an element (0..%d)", F, index, m->nel - 1);
  return RSFD_EINVAL;
}

int rsfd_model_set_element_enabled(rsfd_model *m, int index, int enabled) {
  rsfd_element *e = element_at(m, index);
  if (!e) return no_element(m, "rsfd_model_set_element_enabled", index);
  e->enabled = enabled != 0;
  return RSFD_OK;
}

int rsfd_model_get_element_enabled(const rsfd_model *m, int index, int *enabled) {
  const rsfd_element *e = element_at(m, index);
  if (!e || !enabled) return RSFD_EINVAL;
  *enabled = e->enabled;
  return RSFD_OK;
}

int rsfd_model_set_element_static(rsfd_model *m, int index, int in_static) {
  static const char F[] = "rsfd_model_set_element_static";
  rsfd_element *e = element_at(m, index);
  if (!e) return no_element(m, F, index);
  if (in_static && (e->kind == RSFD_ELEMENT_RUB || e->kind == RSFD_ELEMENT_MISALIGN2X)) {
    rsfd_errmsg_set(m->msg,
                    "%s: element %d is a %s, which never takes part in the static solve", F,
                    index, e->kind == RSFD_ELEMENT_RUB ? "rub" : "2X misalignment model");
    return RSFD_EINVAL;
  }
  e->in_static = in_static != 0;
  return RSFD_OK;
}

int rsfd_model_get_element_static(const rsfd_model *m, int index, int *in_static) {
  const rsfd_element *e = element_at(m, index);
  if (!e || !in_static) return RSFD_EINVAL;
  *in_static = e->in_static;
  return RSFD_OK;
}

static void *handle_of(rsfd_model *m, int index, int kind) {
  rsfd_element *e = element_at(m, index);
  return e && e->kind == kind ? e->h : NULL;
}

rsfd_bearing *rsfd_model_bearing(rsfd_model *m, int index) {
  return handle_of(m, index, RSFD_ELEMENT_BEARING);
}
rsfd_sfd *rsfd_model_sfd(rsfd_model *m, int index) {
  return handle_of(m, index, RSFD_ELEMENT_SFD);
}
rsfd_coupling *rsfd_model_coupling(rsfd_model *m, int index) {
  return handle_of(m, index, RSFD_ELEMENT_COUPLING);
}
rsfd_rub *rsfd_model_rub(rsfd_model *m, int index) {
  return handle_of(m, index, RSFD_ELEMENT_RUB);
}
rsfd_misalign2x *rsfd_model_misalign2x(rsfd_model *m, int index) {
  return handle_of(m, index, RSFD_ELEMENT_MISALIGN2X);
}

/* ---- names ------------------------------------------------------------------ */

int rsfd_model_check_name(rsfd_model *m, const char *func, const char *name) {
  if (!name) {
    rsfd_errmsg_set(m->msg, "%s: name is NULL", func);
    return RSFD_EINVAL;
  }
  const size_t len = strlen(name);
  int ok = len >= 1 && len < RSFD_NAME_MAX && strcmp(name, "ground") != 0;
  for (size_t i = 0; ok && i < len; ++i) {
    const char ch = name[i];
    ok = (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') ||
         ch == '_' || ch == '-';
  }
  if (ok) return RSFD_OK;
  rsfd_errmsg_set(m->msg,
                  "%s: name \"%.40s\" must be 1..%d characters of [A-Za-z0-9_-], not \"ground\"",
                  func, name, RSFD_NAME_MAX - 1);
  return RSFD_EINVAL;
}

/* The name slot of an item, or NULL. */
static char *name_slot(const rsfd_model *m, rsfd_item item, int index) {
  if (!m || index < 0) return NULL;
  switch (item) {
    case RSFD_ITEM_STATION: return index < m->nst ? m->st[index].name : NULL;
    case RSFD_ITEM_SPRING: return index < m->nsp ? m->sp[index].name : NULL;
    case RSFD_ITEM_ELEMENT: return index < m->nel ? m->el[index].name : NULL;
    default: return NULL;
  }
}

static int item_count(const rsfd_model *m, rsfd_item item) {
  return item == RSFD_ITEM_STATION ? m->nst : item == RSFD_ITEM_SPRING ? m->nsp : m->nel;
}

static int find_name(const rsfd_model *m, rsfd_item item, const char *name) {
  const int n = item_count(m, item);
  for (int i = 0; i < n; ++i)
    if (strcmp(name_slot(m, item, i), name) == 0) return i;
  return -1;
}

static const char *item_word(rsfd_item item) {
  return item == RSFD_ITEM_STATION ? "station" : item == RSFD_ITEM_SPRING ? "spring" : "element";
}

int rsfd_model_set_name(rsfd_model *m, rsfd_item item, int index, const char *name) {
  static const char F[] = "rsfd_model_set_name";
  if (!m) return RSFD_EINVAL;
  char *slot = name_slot(m, item, index);
  if (!slot) {
    rsfd_errmsg_set(m->msg, "%s: no %s %d", F,
                    item >= RSFD_ITEM_STATION && item <= RSFD_ITEM_ELEMENT ? item_word(item)
                                                                          : "item of kind",
                    index);
    return RSFD_EINVAL;
  }
  if (rsfd_model_check_name(m, F, name)) return RSFD_EINVAL;
  int other = find_name(m, item, name);
  if (other >= 0 && other != index) {
    rsfd_errmsg_set(m->msg, "%s: name \"%s\" is already %s %d", F, name, item_word(item), other);
    return RSFD_EINVAL;
  }
  memcpy(slot, name, strlen(name) + 1);
  return RSFD_OK;
}

const char *rsfd_model_get_name(const rsfd_model *m, rsfd_item item, int index) {
  return name_slot(m, item, index);
}

int rsfd_model_find(const rsfd_model *m, rsfd_item item, const char *name) {
  if (!m || !name || item < RSFD_ITEM_STATION || item > RSFD_ITEM_ELEMENT) return -1;
  return name[0] ? find_name(m, item, name) : -1;
}
