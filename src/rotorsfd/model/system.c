/* The equations of motion's force vector: the model's linear part plus its
 * force elements, evaluated on a compiled rsfd_system. */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "forces/kernels.h"
#include "system.h"
#include "rotorsfd/status.h"

void rsfd_system_free(rsfd_system *sys) {
  if (!sys) return;
  free(sys->f0);
  free(sys->spa);
  free(sys->spb);
  free(sys->spk);
  free(sys->spc);
  for (int j = 0; j < RSFD_SYS_MAX_BAND; ++j) {
    free(sys->kb[j]);
    free(sys->cb[j]);
  }
  free(sys->kbl);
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
  for (int i = 0; sys->el && i < sys->nel; ++i) free(sys->el[i].tabmem);
  free(sys->el);
  free(sys->bpair);
  free(sys->spair);
  free(sys->single);
  free(sys->chainmem);
  free(sys->coup);
  free(sys->rub);
#if RSFD_HAVE_V2
  free(sys->ubvmem);
  free(sys->bpmem);
  free(sys->spmem);
#endif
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
  a->h = NAN;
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
  /* The end angle is the start angle turned by the step's angle, whose sine
   * and cosine are kept for the step size; every RSFD_SYS_RESEED-th step (and
   * whenever the step or the start time changes) it is a fresh sincos, so
   * the rotations' rounding (an ulp each) never exceeds RSFD_SYS_RESEED
   * ulps. */
  const double h = t1 - t;
  const int reseed = sys->nprep++ % RSFD_SYS_RESEED == 0;
  /* grid steps differ from each other by the rounding of their end times,
   * up to an ulp of t1 each (2 eps t1), which at late times is far more than
   * 1e-12 h: within that they are the same step, whose rotation (kept from
   * its first, earliest and most accurate occurrence) is turned by */
  const double htol = 1e-12 * h + 4.0 * DBL_EPSILON * fabs(t1);
  for (int i = 0; i < sys->nslot; ++i) {
    rsfd_angle_slot *a = &sys->ang[i];
    const int hit = a->t[2] == t; /* the last step's end: no search */
    const int k0 = hit ? 2 : slot_entry(sys, a, t);
    const double c0 = a->c[k0], s0 = a->s[k0];
    double c1, s1;
    const int same_h = fabs(h - a->h) <= htol;
    if (!same_h) {
      const double xh = a->factor * sys->omega * h;
      a->h = h;
      a->ch = cos(xh);
      a->sh = sin(xh);
      a->chh = cos(0.5 * xh);
      a->shh = sin(0.5 * xh);
    }
    if (reseed || !hit || !same_h) {
      const double x1 = a->factor * sys->omega * t1;
      c1 = cos(x1);
      s1 = sin(x1);
    } else {
      c1 = c0 * a->ch - s0 * a->sh;
      s1 = s0 * a->ch + c0 * a->sh;
    }
    /* the midpoint: the start turned by half the step's angle */
    a->t[0] = t, a->c[0] = c0, a->s[0] = s0;
    a->t[1] = tm, a->c[1] = c0 * a->chh - s0 * a->shh, a->s[1] = s0 * a->chh + c0 * a->shh;
    a->t[2] = t1, a->c[2] = c1, a->s[2] = s1;
    a->next = 0;
    for (int k = 0; k < 3; ++k) {
      sys->stc[k][i] = a->c[k];
      sys->sts[k][i] = a->s[k];
    }
  }
}

/* ---- Building: the model compiled into flat arrays, step by step --------- */

/* Every array the steps below fill, at its final size (at least one entry
 * each, so that an empty model allocates like any other). */
static int alloc_arrays(rsfd_system *sys, const rsfd_model *m) {
  const size_t nn = (size_t)(m->nst > 0 ? m->nst : 1), nsp = (size_t)(m->nsp > 0 ? m->nsp : 1);
  const size_t nub = (size_t)(m->nub > 0 ? m->nub : 1), nel = (size_t)(m->nel > 0 ? m->nel : 1);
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
  sys->kdd = calloc(2 * nn, sizeof *sys->kdd);
  sys->cdd = calloc(2 * nn, sizeof *sys->cdd);
  sys->minvd = malloc(2 * nn * sizeof *sys->minvd);
  sys->rowp = calloc(nn + 1, sizeof *sys->rowp);
  sys->col = malloc(2 * nsp * sizeof *sys->col);
  sys->ko = malloc(2 * nsp * sizeof *sys->ko);
  sys->co = malloc(2 * nsp * sizeof *sys->co);
  /* the user elements' scratch: x, v and f of the one with most stations */
  int maxun = 1;
  for (int i = 0; i < m->nel; ++i)
    if (m->el[i].kind == RSFD_ELEMENT_USER && m->el[i].un > maxun) maxun = m->el[i].un;
  sys->ubuf = malloc((size_t)maxun * 6 * sizeof *sys->ubuf);
  if (!sys->f0 || !sys->spa || !sys->spb || !sys->spk || !sys->spc || !sys->ubd || !sys->uba ||
      !sys->ubc || !sys->ubs || !sys->el || !sys->ubuf || !sys->rowp || !sys->col || !sys->ko ||
      !sys->co || !sys->kdd || !sys->cdd || !sys->minvd)
    return RSFD_ENOMEM;
  return RSFD_OK;
}

/* Per station: 1 / mass, damping to ground, and the constant forces
 * (gravity, the caller's, and in a dynamic run the preload that holds a
 * centred station where the static solution put it). A static system has
 * no damping: it solves for the equilibrium, where v = 0. */
static int add_stations(rsfd_system *sys, const rsfd_model *m, int mode) {
  const double g = m->v[RSFD_MODEL_GRAVITY];
  for (int i = 0; i < m->nst; ++i) {
    const rsfd_station *s = &m->st[i];
    sys->minvd[2 * i] = sys->minvd[2 * i + 1] = 1.0 / s->mass;
    sys->cdd[2 * i] = sys->cdd[2 * i + 1] = mode == RSFD_SYS_DYNAMIC ? s->damping : 0.0;
    sys->f0[2 * i] = s->force[0];
    sys->f0[2 * i + 1] = s->force[1] - s->mass * g;
    if (mode == RSFD_SYS_DYNAMIC && s->centred) {
      sys->f0[2 * i] += s->preload[0];
      sys->f0[2 * i + 1] += s->preload[1];
    }
  }
  return RSFD_OK;
}

/* The springs one by one (the static Jacobian's list), their sums on the
 * diagonal, and how many neighbours each station's row will hold (rowp,
 * counted one entry ahead for the prefix sum of build_rows). */
static int add_springs(rsfd_system *sys, const rsfd_model *m, int mode) {
  sys->nsp = m->nsp;
  for (int i = 0; i < m->nsp; ++i) {
    const rsfd_spring *sp = &m->sp[i];
    const double c = mode == RSFD_SYS_DYNAMIC ? sp->c : 0.0;
    sys->spa[i] = dof_of(sp->a);
    sys->spb[i] = dof_of(sp->b);
    sys->spk[i] = sp->k;
    sys->spc[i] = c;
    for (int d = 0; d < 2; ++d) {
      sys->kdd[2 * sp->a + d] += sp->k;
      sys->cdd[2 * sp->a + d] += c;
      if (sp->b >= 0) {
        sys->kdd[2 * sp->b + d] += sp->k;
        sys->cdd[2 * sp->b + d] += c;
      }
    }
    sys->rowp[sp->a + 1]++;
    if (sp->b >= 0) sys->rowp[sp->b + 1]++;
  }
  return RSFD_OK;
}

/* The rows (rsfd_system.rowp, col, ko, co): each spring between two
 * stations is a neighbour in both rows, so that the right-hand side gathers
 * each station's force in one pass instead of scattering spring by spring. */
static int build_rows(rsfd_system *sys, const rsfd_model *m) {
  const int n = m->nst;
  for (int i = 0; i < n; ++i) sys->rowp[i + 1] += sys->rowp[i];
  int *fill = calloc((size_t)(n > 0 ? n : 1), sizeof *fill);
  if (!fill) return RSFD_ENOMEM;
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
  return RSFD_OK;
}

/* The banded form of the rows (rsfd_system.kb, cb, kbl), when every spring
 * joins stations at most RSFD_SYS_MAX_BAND apart: loops over the dofs
 * without indices, which vectorise (a shaft's chain is one band). */
static int build_bands(rsfd_system *sys, const rsfd_model *m) {
  const int n = m->nst;
  const size_t nn = (size_t)(n > 0 ? n : 1);
  int band = 0;
  for (int i = 0; i < m->nsp; ++i)
    if (m->sp[i].b >= 0) {
      const int width = abs(m->sp[i].a - m->sp[i].b);
      if (width > band) band = width;
    }
  if (band > RSFD_SYS_MAX_BAND) return RSFD_OK; /* the rows serve */
  for (int j = 0; j < band; ++j) {
    sys->kb[j] = calloc(2 * nn, sizeof *sys->kb[j]);
    sys->cb[j] = calloc(2 * nn, sizeof *sys->cb[j]);
    if (!sys->kb[j] || !sys->cb[j]) return RSFD_ENOMEM;
  }
  for (int i = 0; i < m->nsp; ++i) {
    const rsfd_spring *sp = &m->sp[i];
    if (sp->b < 0) continue;
    const int lo = sp->a < sp->b ? sp->a : sp->b, j = abs(sp->a - sp->b) - 1;
    for (int d = 0; d < 2; ++d) {
      sys->kb[j][2 * lo + d] += sp->k;
      sys->cb[j][2 * lo + d] += sys->spc[i];
    }
    if (sys->spc[i] != 0) sys->band_damped = 1;
  }
  sys->band = band;
  /* the first band seen from the other end, for the one-pass chain */
  sys->kbl = calloc(2 * nn, sizeof *sys->kbl);
  if (!sys->kbl) return RSFD_ENOMEM;
  if (band >= 1)
    for (int d = 2; d < 2 * n; ++d) sys->kbl[d] = sys->kb[0][d - 2];
  return RSFD_OK;
}

/* The unbalances (dynamic runs only): m e w^2 and the phase's cosine and
 * sine, so that each evaluation needs only the shaft angle's. */
static int add_unbalances(rsfd_system *sys, const rsfd_model *m, int mode) {
  const double w = sys->omega;
  sys->nub = mode == RSFD_SYS_DYNAMIC ? m->nub : 0;
  for (int i = 0; i < sys->nub; ++i) {
    const rsfd_unbalance *u = &m->ub[i];
    sys->ubd[i] = dof_of(u->station);
    sys->uba[i] = u->mass * u->ecc * w * w;
    sys->ubc[i] = cos(u->phase);
    sys->ubs[i] = sin(u->phase);
  }
  return RSFD_OK;
}

/* The elements the run has (enabled, and in a static run those marked for
 * it), with their dofs, and what their evaluation needs beyond the handle:
 * a rub's stator centre (the static position), a bearing's cage angle slot. */
static int add_elements(rsfd_system *sys, const rsfd_model *m, int mode) {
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
    if (e->kind == RSFD_ELEMENT_BEARING) se->slot = angle_slot(sys, rsfd_bearing_cage(e->h));
    se->partner = -1;
    se->ust = e->ust;
    se->un = e->un;
    se->fn = e->fn;
    se->userdata = e->userdata;
  }
  return RSFD_OK;
}

#if RSFD_HAVE_V2
/* bytes at a 16-byte boundary (two-lane vectors); *mem the allocation */
static void *alloc16b(size_t bytes, void **mem) {
  unsigned char *p = malloc(bytes + 15);
  *mem = p;
  return p ? (void *)(p + (16 - (uintptr_t)p % 16) % 16) : NULL;
}

static double *alloc16(size_t n, void **mem) { return alloc16b(n * sizeof(double), mem); }

/* Partners for the two lanes of the pair kernels (pair_kernels.h): the
 * dampers in order, two film forces side by side overlapping their long
 * chains of square roots, divisions and atan; the bearings of one ball count
 * and cage angle, whose ball sums run in one loop, with their table of ball
 * directions. */
static int pair_elements(rsfd_system *sys) {
  for (int i = 0, open_ = -1; i < sys->nel; ++i) {
    if (sys->el[i].kind != RSFD_ELEMENT_SFD) continue;
    if (open_ < 0) {
      open_ = i;
    } else {
      sys->el[open_].partner = i;
      sys->el[i].follower = 1;
      open_ = -1;
    }
  }
  for (int i = 0; i < sys->nel; ++i) {
    rsfd_sys_element *a = &sys->el[i];
    if (a->kind != RSFD_ELEMENT_BEARING || a->slot < 0 || a->follower || a->partner >= 0)
      continue;
    const int nb = rsfd_bearing_balls(a->h);
    for (int j = i + 1; j < sys->nel; ++j) {
      rsfd_sys_element *b = &sys->el[j];
      if (b->kind != RSFD_ELEMENT_BEARING || b->slot != a->slot || b->follower ||
          rsfd_bearing_balls(b->h) != nb)
        continue;
      void *mem;
      rsfd_v2 *tab = alloc16b((size_t)(2 * nb) * sizeof *tab, &mem);
      if (!tab) return RSFD_ENOMEM;
      rsfd_bearing_pair_table(a->h, tab);
      a->tabmem = mem;
      a->tab = tab;
      a->partner = j;
      b->follower = 1;
      break;
    }
  }
  return RSFD_OK;
}
#else
/* Without vectors every element is evaluated on its own. */
static int pair_elements(rsfd_system *sys) {
  (void)sys;
  return RSFD_OK;
}
#endif

/* The evaluation order: the bearing pairs, the damper pairs, the couplings
 * and rubs (with their kernels' parameters copied out of the handles), then
 * the elements of other kinds one by one; the right-hand side runs one loop
 * per list rather than a switch per element. */
static int plan_order(rsfd_system *sys) {
  const size_t nel = (size_t)(sys->nel > 0 ? sys->nel : 1);
  sys->bpair = malloc(nel * sizeof *sys->bpair);
  sys->spair = malloc(nel * sizeof *sys->spair);
  sys->single = malloc(nel * sizeof *sys->single);
  sys->coup = malloc(nel * sizeof *sys->coup);
  sys->rub = malloc(nel * sizeof *sys->rub);
  if (!sys->bpair || !sys->spair || !sys->single || !sys->coup || !sys->rub) return RSFD_ENOMEM;
  for (int i = 0; i < sys->nel; ++i) {
    const rsfd_sys_element *e = &sys->el[i];
    if (e->follower) continue;
    if (e->partner < 0 && e->kind == RSFD_ELEMENT_COUPLING) {
      rsfd_coupling_hot *c = &sys->coup[sys->ncoup++];
      c->k = *rsfd_coupling_kernel_of(e->h);
      c->d0 = e->d0;
      c->d1 = e->d1;
    } else if (e->partner < 0 && e->kind == RSFD_ELEMENT_RUB && e->d0 >= 0) {
      rsfd_rub_hot *r = &sys->rub[sys->nrub++];
      rsfd_rub_hot_params(e->h, r->p);
      r->centre[0] = e->centre[0];
      r->centre[1] = e->centre[1];
      r->d0 = e->d0;
      r->d1 = e->d1;
    } else if (e->partner < 0)
      sys->single[sys->nsingle++] = i;
    else if (e->kind == RSFD_ELEMENT_BEARING)
      sys->bpair[sys->nbpair++] = i;
    else
      sys->spair[sys->nspair++] = i;
  }
  return RSFD_OK;
}

#if RSFD_HAVE_V2
/* The pairs' parameters in the lanes of vectors (rsfd_bearing_pair,
 * rsfd_sfd_pair), in the order of bpair and spair. */
static int plan_pairs(rsfd_system *sys) {
  sys->bp = alloc16b((size_t)(sys->nbpair ? sys->nbpair : 1) * sizeof *sys->bp, &sys->bpmem);
  sys->sp = alloc16b((size_t)(sys->nspair ? sys->nspair : 1) * sizeof *sys->sp, &sys->spmem);
  if (!sys->bp || !sys->sp) return RSFD_ENOMEM;
  for (int j = 0; j < sys->nbpair; ++j) {
    const rsfd_sys_element *e[2] = {&sys->el[sys->bpair[j]], &sys->el[sys->el[sys->bpair[j]].partner]};
    rsfd_bearing_pair *p = &sys->bp[j];
    double cb[2], gamma[2], ca[2];
    for (int l = 0; l < 2; ++l) {
      rsfd_bearing_hot_params(e[l]->h, &cb[l], &gamma[l], &ca[l]);
      p->d0[l] = e[l]->d0;
      p->d1[l] = e[l]->d1;
    }
    p->cb = rsfd_v2_set(cb[0], cb[1]);
    p->gamma = rsfd_v2_set(gamma[0], gamma[1]);
    p->ca = rsfd_v2_set(ca[0], ca[1]);
    p->tab = e[0]->tab;
    p->n = rsfd_bearing_balls(e[0]->h);
    p->slot = e[0]->slot;
  }
  for (int j = 0; j < sys->nspair; ++j) {
    const rsfd_sys_element *e[2] = {&sys->el[sys->spair[j]], &sys->el[sys->el[sys->spair[j]].partner]};
    rsfd_sfd_pair *p = &sys->sp[j];
    double rc[2], k[2];
    for (int l = 0; l < 2; ++l) {
      p->closed_pi[l] = rsfd_sfd_hot_params(e[l]->h, &rc[l], &k[l]);
      p->h[l] = e[l]->h;
      p->index[l] = e[l]->index;
      p->d0[l] = e[l]->d0;
      p->d1[l] = e[l]->d1;
    }
    p->rc = rsfd_v2_set(rc[0], rc[1]);
    p->k = rsfd_v2_set(k[0], k[1]);
  }
  return RSFD_OK;
}

/* The linear part's terms as (x, y) vectors: the unbalances' (cos a,
 * (-sin a, sin a), m e w^2), and for a chain (band 1, no dashpots between
 * stations) per station the pairs of f0, kdd, cdd, kb[0] and kbl, five
 * aligned vectors read in one pass. */
static int plan_linear_vectors(rsfd_system *sys) {
  rsfd_v2 *u = alloc16b((size_t)(3 * (sys->nub ? sys->nub : 1)) * sizeof *u, &sys->ubvmem);
  if (!u) return RSFD_ENOMEM;
  for (int i = 0; i < sys->nub; ++i) {
    u[3 * i] = rsfd_v2_dup(sys->ubc[i]);
    u[3 * i + 1] = rsfd_v2_set(-sys->ubs[i], sys->ubs[i]);
    u[3 * i + 2] = rsfd_v2_dup(sys->uba[i]);
  }
  sys->ubv = u;
  if (!(sys->band == 1 && !sys->band_damped && sys->ndof >= 4)) return RSFD_OK;
  double *c = alloc16((size_t)(5 * sys->ndof), &sys->chainmem);
  if (!c) return RSFD_ENOMEM;
  for (int i = 0; i < sys->nst; ++i)
    for (int d = 0; d < 2; ++d) {
      const int k = 2 * i + d;
      c[10 * i + d] = sys->f0[k];
      c[10 * i + 2 + d] = sys->kdd[k];
      c[10 * i + 4 + d] = sys->cdd[k];
      c[10 * i + 6 + d] = sys->kb[0][k];
      c[10 * i + 8 + d] = sys->kbl[k];
    }
  sys->chain = c;
  return RSFD_OK;
}
#endif

int rsfd_system_build(rsfd_system *sys, const rsfd_model *m, int mode) {
  memset(sys, 0, sizeof *sys);
  angle_slot(sys, 1.0); /* slot 0: the shaft */
  sys->nst = m->nst;
  sys->ndof = 2 * m->nst;
  sys->omega = m->v[RSFD_MODEL_SPEED];
  sys->failed_element = -1;
  /* the linear part, the elements, then how the right-hand side runs them */
  int rc = alloc_arrays(sys, m);
  if (rc == RSFD_OK) rc = add_stations(sys, m, mode);
  if (rc == RSFD_OK) rc = add_springs(sys, m, mode);
  if (rc == RSFD_OK) rc = build_rows(sys, m);
  if (rc == RSFD_OK) rc = build_bands(sys, m);
  if (rc == RSFD_OK) rc = add_unbalances(sys, m, mode);
  if (rc == RSFD_OK) rc = add_elements(sys, m, mode);
  if (rc == RSFD_OK) rc = pair_elements(sys);
  if (rc == RSFD_OK) rc = plan_order(sys);
#if RSFD_HAVE_V2
  if (rc == RSFD_OK) rc = plan_pairs(sys);
  if (rc == RSFD_OK) rc = plan_linear_vectors(sys);
#endif
  if (rc != RSFD_OK) rsfd_system_free(sys);
  return rc;
}

/* Relative displacement of body d0 with respect to d1 (ground: 0). */
static void relative(const double *q, int d0, int d1, double r[2]) {
  r[0] = q[d0] - (d1 >= 0 ? q[d1] : 0.0);
  r[1] = q[d0 + 1] - (d1 >= 0 ? q[d1 + 1] : 0.0);
}

/* f on the first body, -f on the second. */
static void apply_pair(double *F, int d0, int d1, const double f[2]) {
#if RSFD_HAVE_V2
  /* x and y in the two lanes: the same additions */
  const rsfd_v2 fv = rsfd_v2_load(f);
  rsfd_v2_store(F + d0, rsfd_v2_load(F + d0) + fv);
  if (d1 >= 0) rsfd_v2_store(F + d1, rsfd_v2_load(F + d1) - fv);
#else
  F[d0] += f[0];
  F[d0 + 1] += f[1];
  if (d1 >= 0) {
    F[d1] -= f[0];
    F[d1 + 1] -= f[1];
  }
#endif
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
  double g0 = 0.0, g1 = 0.0;
  for (int i = 0; i < n; ++i) {
    const int d = dof_of(e->ust[i]);
    if (d < 0) {
      g0 += f[2 * i];
      g1 += f[2 * i + 1];
      continue;
    }
    F[d] += f[2 * i];
    F[d + 1] += f[2 * i + 1];
  }
  sys->user_ground[0] = g0;
  sys->user_ground[1] = g1;
  return RSFD_OK;
}

/* Element i's force added into F; sc, ss hold the cosine and sine of every
 * angle slot at t. Inlined into the right-hand side's loop (forced: with the
 * pair kernels inlined there GCC keeps it out of line, a call per single
 * element per evaluation, 1-3 % of a reference simulation);
 * rsfd_system_element_force is the out-of-line version for the static
 * Jacobian. */
#if defined(__GNUC__) || defined(__clang__)
#define RSFD_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define RSFD_ALWAYS_INLINE inline
#endif
static RSFD_ALWAYS_INLINE int element_force(rsfd_system *sys, int i, double t, const double *q,
                                const double *v, double *F, const double *sc,
                                const double *ss) {
  const rsfd_sys_element *e = &sys->el[i];
  double r[2], rv[2], f[2];
  int rc = RSFD_OK;
  switch (e->kind) {
    case RSFD_ELEMENT_BEARING:
      relative(q, e->d0, e->d1, r);
      if (e->slot >= 0) {
        rsfd_bearing_eval(e->h, r[0], r[1], sc[e->slot], ss[e->slot], f);
      } else {
        const double cage = sys->omega * t * rsfd_bearing_cage(e->h);
        rsfd_bearing_eval(e->h, r[0], r[1], cos(cage), sin(cage), f);
      }
      break;
    case RSFD_ELEMENT_SFD:
      relative(q, e->d0, e->d1, r);
      relative(v, e->d0, e->d1, rv);
      rc = rsfd_sfd_eval(e->h, r[0], r[1], rv[0], rv[1], f);
      break;
    case RSFD_ELEMENT_COUPLING:
      relative(q, e->d0, e->d1, r);
      rsfd_coupling_eval(e->h, r[0], r[1], sc[0], ss[0], f);
      break;
    case RSFD_ELEMENT_RUB:
      rsfd_rub_eval(e->h, q[e->d0] - e->centre[0], q[e->d0 + 1] - e->centre[1], f);
      break;
    case RSFD_ELEMENT_MISALIGN2X:
      rsfd_misalign2x_eval(e->h, sc[0] * sc[0] - ss[0] * ss[0], 2.0 * ss[0] * sc[0], sys->omega,
                           f);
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

/* cos and sin of every slot at t */
static inline void all_slots(rsfd_system *sys, double t, double *sc, double *ss) {
  for (int i = 0; i < sys->nslot; ++i) slot_trig(sys, i, t, &sc[i], &ss[i]);
}

int rsfd_system_element_force(rsfd_system *sys, int i, double t, const double *q,
                              const double *v, double *F) {
  double sc[RSFD_SYS_MAX_SLOTS], ss[RSFD_SYS_MAX_SLOTS];
  all_slots(sys, t, sc, ss);
  return element_force(sys, i, t, q, v, F, sc, ss);
}

/* The linear part, F = f0 - K q - C v: the diagonal, then the neighbours by
 * bands or by rows. A function of restrict parameters, so that the loops
 * vectorise. */
static void linear_forces(const rsfd_system *sys, const double *restrict q,
                          const double *restrict v, double *restrict F) {
  const int nd = sys->ndof;
  const double *restrict f0 = sys->f0, *restrict kd = sys->kdd, *restrict cd = sys->cdd;
#if RSFD_HAVE_V2
  if (sys->chain) {
    /* the chain below, a station's x and y in the two lanes: each station's
     * coefficients are five aligned vectors, its neighbours' displacements
     * the ones just loaded (the ends add k * 0 = +0, which changes nothing) */
    const rsfd_v2 *c = (const rsfd_v2 *)(const void *)sys->chain;
    const rsfd_v2 zero = rsfd_v2_dup(0.0);
    rsfd_v2 qp = zero, qc = rsfd_v2_load(q);
    const int n = sys->nst;
    int i = 0;
    for (; i + 1 < n; ++i, c += 5) {
      const rsfd_v2 qn = rsfd_v2_load(q + 2 * i + 2);
      rsfd_v2_store(F + 2 * i,
                    c[0] - c[1] * qc - c[2] * rsfd_v2_load(v + 2 * i) + c[3] * qn + c[4] * qp);
      qp = qc;
      qc = qn;
    }
    rsfd_v2_store(F + 2 * i,
                  c[0] - c[1] * qc - c[2] * rsfd_v2_load(v + 2 * i) + c[3] * zero + c[4] * qp);
    return;
  }
#endif
  if (sys->band == 1 && !sys->band_damped && nd >= 4) {
    /* a chain without dashpots between stations (the common shaft): one pass,
     * both neighbours from the band shifted either way (zero at the ends) */
    const double *restrict ku = sys->kb[0], *restrict kl = sys->kbl;
    F[0] = f0[0] - kd[0] * q[0] - cd[0] * v[0] + ku[0] * q[2];
    F[1] = f0[1] - kd[1] * q[1] - cd[1] * v[1] + ku[1] * q[3];
    for (int d = 2; d < nd - 2; ++d)
      F[d] = f0[d] - kd[d] * q[d] - cd[d] * v[d] + ku[d] * q[d + 2] + kl[d] * q[d - 2];
    F[nd - 2] = f0[nd - 2] - kd[nd - 2] * q[nd - 2] - cd[nd - 2] * v[nd - 2] +
                kl[nd - 2] * q[nd - 4];
    F[nd - 1] = f0[nd - 1] - kd[nd - 1] * q[nd - 1] - cd[nd - 1] * v[nd - 1] +
                kl[nd - 1] * q[nd - 3];
    return;
  }
  for (int d = 0; d < nd; ++d) F[d] = f0[d] - kd[d] * q[d] - cd[d] * v[d];
  for (int j = 0; j < sys->band; ++j) {
    const int o = 2 * (j + 1);
    const double *restrict kb = sys->kb[j], *restrict cb = sys->cb[j];
    if (sys->band_damped) {
      for (int d = 0; d < nd - o; ++d) F[d] += kb[d] * q[d + o] + cb[d] * v[d + o];
      for (int d = 0; d < nd - o; ++d) F[d + o] += kb[d] * q[d] + cb[d] * v[d];
    } else { /* shafts usually have no dashpots between stations */
      for (int d = 0; d < nd - o; ++d) F[d] += kb[d] * q[d + o];
      for (int d = 0; d < nd - o; ++d) F[d + o] += kb[d] * q[d];
    }
  }
  if (sys->band) return;
  const double *restrict ko = sys->ko, *restrict co = sys->co;
  const int *restrict rowp = sys->rowp, *restrict col = sys->col;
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
}

/* The forces at t, the slots' cosines and sines given. */
static int forces_at(rsfd_system *sys, double t, const double *sc, const double *ss,
                     const double *restrict q, const double *restrict v, double *restrict F) {
  sys->nrhs++;
  linear_forces(sys, q, v, F);
  if (sys->nub) {
    const double c = sc[0], s = ss[0];
#if RSFD_HAVE_V2
    /* x and y in the two lanes: c cos a + s (-sin a) is c cos a - s sin a */
    const rsfd_v2 cs = rsfd_v2_set(c, s), sc2 = rsfd_v2_set(s, c);
    for (int i = 0; i < sys->nub; ++i) {
      const rsfd_v2 *u = sys->ubv + 3 * i;
      const int d = sys->ubd[i];
      rsfd_v2_store(F + d, rsfd_v2_load(F + d) + u[2] * (cs * u[0] + sc2 * u[1]));
    }
#else
    for (int i = 0; i < sys->nub; ++i) {
      /* m e w^2 (cos(wt + a), sin(wt + a)) by the angle-sum rule */
      const int d = sys->ubd[i];
      F[d] += sys->uba[i] * (c * sys->ubc[i] - s * sys->ubs[i]);
      F[d + 1] += sys->uba[i] * (s * sys->ubc[i] + c * sys->ubs[i]);
    }
#endif
  }
#if RSFD_HAVE_V2
  for (int j = 0; j < sys->nbpair; ++j) {
    const rsfd_bearing_pair *p = &sys->bp[j];
    rsfd_bearing_pair_add(p, q, sc[p->slot], ss[p->slot], F);
  }
  for (int j = 0; j < sys->nspair; ++j) {
    int rc;
    const int l = rsfd_sfd_pair_add(&sys->sp[j], q, v, F, &rc);
    if (l >= 0) {
      sys->failed_element = sys->sp[j].index[l];
      return rc;
    }
  }
#endif
  for (int j = 0; j < sys->ncoup; ++j) rsfd_coupling_hot_add(&sys->coup[j], q, sc[0], ss[0], F);
  for (int j = 0; j < sys->nrub; ++j) rsfd_rub_hot_add(&sys->rub[j], q, F);
  for (int j = 0; j < sys->nsingle; ++j) {
    const int rc = element_force(sys, sys->single[j], t, q, v, F, sc, ss);
    if (rc != RSFD_OK) return rc;
  }
  return RSFD_OK;
}

int rsfd_system_forces(rsfd_system *sys, double t, const double *restrict q,
                       const double *restrict v, double *restrict F) {
  double sc[RSFD_SYS_MAX_SLOTS], ss[RSFD_SYS_MAX_SLOTS];
  all_slots(sys, t, sc, ss);
  return forces_at(sys, t, sc, ss, q, v, F);
}

int rsfd_system_forces_step(rsfd_system *sys, int k, double t, const double *restrict q,
                            const double *restrict v, double *restrict F) {
  return forces_at(sys, t, sys->stc[k], sys->sts[k], q, v, F);
}

int rsfd_system_rhs(rsfd_system *sys, double t, const double *restrict y, double *restrict dy) {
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
