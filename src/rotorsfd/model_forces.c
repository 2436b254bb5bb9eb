/* The equations of motion's force vector: the model's linear part plus its
 * force elements, evaluated on a compiled rsfd_system. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "kernels.h"
#include "system.h"
#include "rotorsfd/status.h"

void rsfd_system_free(rsfd_system *sys) {
  if (!sys) return;
  free(sys->minv);
  free(sys->cdamp);
  free(sys->f0);
  free(sys->spa);
  free(sys->spb);
  free(sys->spk);
  free(sys->spc);
  free(sys->kd);
  free(sys->cd);
  free(sys->kdd);
  free(sys->cdd);
  free(sys->minvd);
  free(sys->rowp);
  free(sys->col);
  free(sys->ko);
  free(sys->co);
  free(sys->ubd);
  free(sys->uba);
  free(sys->ubc);
  free(sys->ubs);
  free(sys->el);
  free(sys->ubuf);
  memset(sys, 0, sizeof *sys);
}

static int dof_of(int station) { return station < 0 ? -1 : 2 * station; }

/* The slot of the angle factor * w t, shared by every element that needs it
 * (all bearings of one size share their cage angle); -1 if the slots are
 * full (the caller then computes its own). */
static int angle_slot(rsfd_system *sys, double factor) {
  for (int i = 0; i < sys->nslot; ++i)
    if (sys->ang[i].factor == factor) return i;
  if (sys->nslot == RSFD_SYS_MAX_SLOTS) return -1;
  rsfd_angle_slot *a = &sys->ang[sys->nslot];
  a->factor = factor;
  for (int k = 0; k < 3; ++k) a->t[k] = NAN;
  a->next = 0;
  return sys->nslot++;
}

/* the cache entry of slot a at time t, computed on a miss */
static inline int slot_entry(const rsfd_system *sys, rsfd_angle_slot *a, double t) {
  for (int k = 0; k < 3; ++k)
    if (a->t[k] == t) return k;
  const int k = a->next;
  const double x = a->factor * sys->omega * t;
  a->t[k] = t;
  a->c[k] = cos(x);
  a->s[k] = sin(x);
  a->next = (k + 1) % 3;
  return k;
}

/* cos and sin of slot i's angle at t */
static inline void slot_trig(rsfd_system *sys, int i, double t, double *c, double *s) {
  rsfd_angle_slot *a = &sys->ang[i];
  const int k = slot_entry(sys, a, t);
  *c = a->c[k];
  *s = a->s[k];
}

void rsfd_system_prepare_step(rsfd_system *sys, double t, double tm, double t1) {
  for (int i = 0; i < sys->nslot; ++i) {
    rsfd_angle_slot *a = &sys->ang[i];
    const int k0 = slot_entry(sys, a, t);
    const double c0 = a->c[k0], s0 = a->s[k0], x1 = a->factor * sys->omega * t1;
    const double c1 = cos(x1), s1 = sin(x1);
    /* the half angle: (e0 + e1) / |e0 + e1| for a step below pi (at least 4
     * steps per revolution, and cage ratios below 1) */
    const double cm = c0 + c1, sm = s0 + s1, r = 1.0 / sqrt(cm * cm + sm * sm);
    a->t[0] = t, a->c[0] = c0, a->s[0] = s0;
    a->t[1] = tm, a->c[1] = cm * r, a->s[1] = sm * r;
    a->t[2] = t1, a->c[2] = c1, a->s[2] = s1;
    a->next = 0;
  }
}

int rsfd_system_build(rsfd_system *sys, const rsfd_model *m, int mode) {
  memset(sys, 0, sizeof *sys);
  angle_slot(sys, 1.0); /* slot 0: the shaft */
  const int n = m->nst, nd = 2 * n;
  sys->nst = n;
  sys->ndof = nd;
  sys->omega = m->v[RSFD_MODEL_SPEED];
  sys->failed_element = -1;
  const size_t nn = (size_t)(n > 0 ? n : 1), nsp = (size_t)(m->nsp > 0 ? m->nsp : 1);
  const size_t nub = (size_t)(m->nub > 0 ? m->nub : 1), nel = (size_t)(m->nel > 0 ? m->nel : 1);
  sys->minv = malloc(nn * sizeof *sys->minv);
  sys->cdamp = malloc(nn * sizeof *sys->cdamp);
  sys->f0 = calloc(2 * nn, sizeof *sys->f0);
  sys->spa = malloc(nsp * sizeof *sys->spa);
  sys->spb = malloc(nsp * sizeof *sys->spb);
  sys->spk = malloc(nsp * sizeof *sys->spk);
  sys->spc = malloc(nsp * sizeof *sys->spc);
  sys->ubd = malloc(nub * sizeof *sys->ubd);
  sys->uba = malloc(nub * sizeof *sys->uba);
  sys->ubc = malloc(nub * sizeof *sys->ubc);
  sys->ubs = malloc(nub * sizeof *sys->ubs);
  sys->el = calloc(nel, sizeof *sys->el);
  sys->kd = calloc(nn, sizeof *sys->kd);
  sys->cd = calloc(nn, sizeof *sys->cd);
  sys->kdd = malloc(2 * nn * sizeof *sys->kdd);
  sys->cdd = malloc(2 * nn * sizeof *sys->cdd);
  sys->minvd = malloc(2 * nn * sizeof *sys->minvd);
  sys->rowp = calloc(nn + 1, sizeof *sys->rowp);
  sys->col = malloc(2 * nsp * sizeof *sys->col);
  sys->ko = malloc(2 * nsp * sizeof *sys->ko);
  sys->co = malloc(2 * nsp * sizeof *sys->co);
  int maxun = 1;
  for (int i = 0; i < m->nel; ++i)
    if (m->el[i].kind == RSFD_ELEMENT_USER && m->el[i].un > maxun) maxun = m->el[i].un;
  sys->ubuf = malloc((size_t)maxun * 6 * sizeof *sys->ubuf);
  if (!sys->minv || !sys->cdamp || !sys->f0 || !sys->spa || !sys->spb || !sys->spk ||
      !sys->spc || !sys->ubd || !sys->uba || !sys->ubc || !sys->ubs || !sys->el || !sys->ubuf ||
      !sys->kd || !sys->cd || !sys->rowp || !sys->col || !sys->ko || !sys->co || !sys->kdd ||
      !sys->cdd || !sys->minvd) {
    rsfd_system_free(sys);
    return RSFD_ENOMEM;
  }
  const double g = m->v[RSFD_MODEL_GRAVITY], w = sys->omega;
  for (int i = 0; i < n; ++i) {
    const rsfd_station *s = &m->st[i];
    sys->minv[i] = 1.0 / s->mass;
    sys->cdamp[i] = mode == RSFD_SYS_DYNAMIC ? s->damping : 0.0;
    sys->f0[2 * i] = s->force[0];
    sys->f0[2 * i + 1] = s->force[1] - s->mass * g;
    if (mode == RSFD_SYS_DYNAMIC && s->centred) {
      sys->f0[2 * i] += s->preload[0];
      sys->f0[2 * i + 1] += s->preload[1];
    }
  }
  sys->nsp = m->nsp;
  for (int i = 0; i < n; ++i) sys->cd[i] = sys->cdamp[i];
  for (int i = 0; i < m->nsp; ++i) {
    const rsfd_spring *sp = &m->sp[i];
    const double c = mode == RSFD_SYS_DYNAMIC ? sp->c : 0.0;
    sys->spa[i] = dof_of(sp->a);
    sys->spb[i] = dof_of(sp->b);
    sys->spk[i] = sp->k;
    sys->spc[i] = c;
    sys->kd[sp->a] += sp->k;
    sys->cd[sp->a] += c;
    sys->rowp[sp->a + 1]++;
    if (sp->b >= 0) {
      sys->kd[sp->b] += sp->k;
      sys->cd[sp->b] += c;
      sys->rowp[sp->b + 1]++;
    }
  }
  for (int i = 0; i < n; ++i) sys->rowp[i + 1] += sys->rowp[i];
  {
    int *fill = calloc(nn, sizeof *fill);
    if (!fill) {
      rsfd_system_free(sys);
      return RSFD_ENOMEM;
    }
    for (int i = 0; i < m->nsp; ++i) {
      const rsfd_spring *sp = &m->sp[i];
      if (sp->b < 0) continue;
      const double c = sys->spc[i];
      int ka = sys->rowp[sp->a] + fill[sp->a]++, kb = sys->rowp[sp->b] + fill[sp->b]++;
      sys->col[ka] = sp->b;
      sys->ko[ka] = sp->k;
      sys->co[ka] = c;
      sys->col[kb] = sp->a;
      sys->ko[kb] = sp->k;
      sys->co[kb] = c;
    }
    /* ground springs took a row slot each without a neighbour: close the gaps */
    int at = 0;
    for (int i = 0; i < n; ++i) {
      const int start = sys->rowp[i];
      sys->rowp[i] = at;
      for (int k = 0; k < fill[i]; ++k, ++at) {
        sys->col[at] = sys->col[start + k];
        sys->ko[at] = sys->ko[start + k];
        sys->co[at] = sys->co[start + k];
      }
    }
    sys->rowp[n] = at;
    free(fill);
  }
  for (int i = 0; i < 2 * n; ++i) {
    sys->kdd[i] = sys->kd[i / 2];
    sys->cdd[i] = sys->cd[i / 2];
    sys->minvd[i] = sys->minv[i / 2];
  }
  sys->nub = mode == RSFD_SYS_DYNAMIC ? m->nub : 0;
  for (int i = 0; i < sys->nub; ++i) {
    const rsfd_unbalance *u = &m->ub[i];
    sys->ubd[i] = dof_of(u->station);
    sys->uba[i] = u->mass * u->ecc * w * w;
    sys->ubc[i] = cos(u->phase);
    sys->ubs[i] = sin(u->phase);
  }
  for (int i = 0; i < m->nel; ++i) {
    const rsfd_element *e = &m->el[i];
    if (!e->enabled || (mode == RSFD_SYS_STATIC && !e->in_static)) continue;
    rsfd_sys_element *se = &sys->el[sys->nel++];
    se->kind = e->kind;
    se->index = i;
    se->d0 = dof_of(e->st[0]);
    se->d1 = dof_of(e->st[1]);
    se->h = e->h;
    if (e->kind == RSFD_ELEMENT_RUB && e->st[0] >= 0) {
      se->centre[0] = m->qstatic[2 * e->st[0]];
      se->centre[1] = m->qstatic[2 * e->st[0] + 1];
    }
    if (e->kind == RSFD_ELEMENT_SFD) rsfd_sfd_get(e->h, RSFD_SFD_CLEARANCE, &se->clearance);
    if (e->kind == RSFD_ELEMENT_BEARING) se->slot = angle_slot(sys, rsfd_bearing_cage_ratio(e->h));
    se->ust = e->ust;
    se->un = e->un;
    se->fn = e->fn;
    se->userdata = e->userdata;
  }
  return RSFD_OK;
}

/* Relative displacement of body d0 with respect to d1 (ground: 0). */
static void relative(const double *q, int d0, int d1, double r[2]) {
  r[0] = q[d0] - (d1 >= 0 ? q[d1] : 0.0);
  r[1] = q[d0 + 1] - (d1 >= 0 ? q[d1 + 1] : 0.0);
}

/* f on the first body, -f on the second. */
static void apply_pair(double *F, int d0, int d1, const double f[2]) {
  F[d0] += f[0];
  F[d0 + 1] += f[1];
  if (d1 >= 0) {
    F[d1] -= f[0];
    F[d1 + 1] -= f[1];
  }
}

static int user_element(rsfd_system *sys, const rsfd_sys_element *e, double t, double angle,
                        const double *q, const double *v, double *F) {
  const int n = e->un;
  double *x = sys->ubuf, *vv = x + 2 * n, *f = vv + 2 * n;
  for (int i = 0; i < n; ++i) {
    const int d = dof_of(e->ust[i]);
    x[2 * i] = d >= 0 ? q[d] : 0.0;
    x[2 * i + 1] = d >= 0 ? q[d + 1] : 0.0;
    vv[2 * i] = d >= 0 ? v[d] : 0.0;
    vv[2 * i + 1] = d >= 0 ? v[d + 1] : 0.0;
    f[2 * i] = f[2 * i + 1] = 0.0;
  }
  if (e->fn(e->userdata, t, angle, n, x, vv, f) != 0) return RSFD_ECALLBACK;
  for (int i = 0; i < n; ++i) {
    const int d = dof_of(e->ust[i]);
    if (d < 0) continue;
    F[d] += f[2 * i];
    F[d + 1] += f[2 * i + 1];
  }
  return RSFD_OK;
}

/* inlined into the right-hand side's loop; rsfd_system_element_force is the
 * out-of-line version for the static Jacobian */
static inline int element_force(rsfd_system *sys, int i, double t, const double *q,
                                const double *v, double *F) {
  const rsfd_sys_element *e = &sys->el[i];
  double r[2], rv[2], f[2], c, sn;
  int rc = RSFD_OK;
  switch (e->kind) {
    case RSFD_ELEMENT_BEARING:
      relative(q, e->d0, e->d1, r);
      if (e->slot >= 0) {
        slot_trig(sys, e->slot, t, &c, &sn);
      } else {
        const double cage = sys->omega * t * rsfd_bearing_cage_ratio(e->h);
        c = cos(cage);
        sn = sin(cage);
      }
      rsfd_bearing_eval(e->h, r[0], r[1], c, sn, f);
      break;
    case RSFD_ELEMENT_SFD:
      relative(q, e->d0, e->d1, r);
      relative(v, e->d0, e->d1, rv);
      rc = rsfd_sfd_eval(e->h, r[0], r[1], rv[0], rv[1], f);
      break;
    case RSFD_ELEMENT_COUPLING:
      relative(q, e->d0, e->d1, r);
      slot_trig(sys, 0, t, &c, &sn);
      rsfd_coupling_eval(e->h, r[0], r[1], c, sn, f);
      break;
    case RSFD_ELEMENT_RUB:
      rsfd_rub_eval(e->h, q[e->d0] - e->centre[0], q[e->d0 + 1] - e->centre[1], f);
      break;
    case RSFD_ELEMENT_MISALIGN2X:
      slot_trig(sys, 0, t, &c, &sn);
      rsfd_misalign2x_eval(e->h, c * c - sn * sn, 2.0 * sn * c, sys->omega, f);
      break;
    case RSFD_ELEMENT_USER:
      rc = user_element(sys, e, t, sys->omega * t, q, v, F);
      if (rc != RSFD_OK) sys->failed_element = e->index;
      return rc;
    default: return RSFD_OK;
  }
  if (rc != RSFD_OK) {
    sys->failed_element = e->index;
    return rc;
  }
  apply_pair(F, e->d0, e->d1, f);
  return RSFD_OK;
}

int rsfd_system_element_force(rsfd_system *sys, int i, double t, const double *q,
                              const double *v, double *F) {
  return element_force(sys, i, t, q, v, F);
}

int rsfd_system_forces(rsfd_system *sys, double t, const double *q, const double *v, double *F) {
  sys->nrhs++;
  const double *restrict f0 = sys->f0, *restrict kd = sys->kdd, *restrict cd = sys->cdd;
  const double *restrict ko = sys->ko, *restrict co = sys->co;
  const int *restrict rowp = sys->rowp, *restrict col = sys->col;
  /* the diagonal, dof by dof (vectorises), then the neighbours by rows */
  for (int d = 0; d < sys->ndof; ++d) F[d] = f0[d] - kd[d] * q[d] - cd[d] * v[d];
  for (int i = 0; i < sys->nst; ++i) {
    double fx = F[2 * i], fy = F[2 * i + 1];
    for (int k = rowp[i]; k < rowp[i + 1]; ++k) {
      const int j = 2 * col[k];
      fx += ko[k] * q[j] + co[k] * v[j];
      fy += ko[k] * q[j + 1] + co[k] * v[j + 1];
    }
    F[2 * i] = fx;
    F[2 * i + 1] = fy;
  }
  if (sys->nub) {
    double c, s;
    slot_trig(sys, 0, t, &c, &s);
    for (int i = 0; i < sys->nub; ++i) {
      /* m e w^2 (cos(wt + a), sin(wt + a)) by the angle-sum rule */
      const int d = sys->ubd[i];
      F[d] += sys->uba[i] * (c * sys->ubc[i] - s * sys->ubs[i]);
      F[d + 1] += sys->uba[i] * (s * sys->ubc[i] + c * sys->ubs[i]);
    }
  }
  for (int i = 0; i < sys->nel; ++i) {
    int rc = element_force(sys, i, t, q, v, F);
    if (rc != RSFD_OK) return rc;
  }
  return RSFD_OK;
}

int rsfd_system_rhs(rsfd_system *sys, double t, const double *y, double *dy) {
  const int nd = sys->ndof;
  const double *q = y, *v = y + nd;
  double *a = dy + nd;
  int rc = rsfd_system_forces(sys, t, q, v, a);
  if (rc != RSFD_OK) return rc;
  memcpy(dy, v, (size_t)nd * sizeof *dy);
  const double *restrict minv = sys->minvd;
  for (int d = 0; d < nd; ++d) a[d] *= minv[d];
  return RSFD_OK;
}
