/* Internal: the right-hand side's kernels for pairs of like elements, two
 * bearings or two dampers in the two lanes of vectors, inlined into it: they
 * gather their inputs from the state and add their forces into F
 * themselves, from parameters the system copied out of the handles once, so
 * that an evaluation spends no calls, argument arrays or pointer chasing on
 * them. Each lane computes what the element's own kernel computes, in the
 * same order (the same bits). */
#ifndef RSFD_PAIR_KERNELS_H
#define RSFD_PAIR_KERNELS_H

#include "kernels.h"
#include "core/mathconst.h"
#include "rotorsfd/status.h"
#include "core/simd2.h"

#if RSFD_HAVE_V2
#include <math.h>

/* Two bearings of one ball count and cage angle (rsfd_bearing_eval). */
typedef struct rsfd_bearing_pair {
  rsfd_v2 cb, gamma, ca; /* Hertz constant, clearance, cos(contact angle) of each */
  const rsfd_v2 *tab;    /* rsfd_bearing_pair_table, 2 n entries */
  int n, slot;           /* balls; the cage angle's slot */
  int d0[2], d1[2];      /* each one's first dof of its two bodies (-1: ground) */
} rsfd_bearing_pair;

/* Two dampers (rsfd_sfd_eval). */
typedef struct rsfd_sfd_pair {
  rsfd_v2 rc, k;          /* 1 / c and K of each */
  const rsfd_sfd *h[2];   /* for the lanes off the hot path */
  int closed_pi[2];       /* whether the hot path applies to each */
  int index[2];           /* model element indices, for failures */
  int d0[2], d1[2];
} rsfd_sfd_pair;

/* body d0's (x, y) relative to body d1's (ground: zero) */
static inline rsfd_v2 rsfd_pair_rel(const double *q, int d0, int d1) {
  const rsfd_v2 a = rsfd_v2_load(q + d0);
  return d1 >= 0 ? a - rsfd_v2_load(q + d1) : a; /* q - 0 is q */
}

/* f = (fx, fy) on body d0, -f on body d1 */
static inline void rsfd_pair_apply(double *F, int d0, int d1, rsfd_v2 f) {
  rsfd_v2_store(F + d0, rsfd_v2_load(F + d0) + f);
  if (d1 >= 0) rsfd_v2_store(F + d1, rsfd_v2_load(F + d1) - f);
}

/* bearing_sum (bearing.c) for both, cc, sc the cage angle's cosine and sine */
static inline void rsfd_bearing_pair_add(const rsfd_bearing_pair *p, const double *q, double cc,
                                         double sc, double *F) {
  const rsfd_v2 r0 = rsfd_pair_rel(q, p->d0[0], p->d1[0]), r1 = rsfd_pair_rel(q, p->d0[1], p->d1[1]);
  const rsfd_v2 x = rsfd_v2_lo(r0, r1), y = rsfd_v2_hi(r0, r1);
  const rsfd_v2 c = rsfd_v2_dup(cc), s = rsfd_v2_dup(sc);
  const rsfd_v2 u = (x * c + y * s) * p->ca, w = (y * c - x * s) * p->ca;
  const rsfd_v2 zero = rsfd_v2_dup(0.0);
  rsfd_v2 A = zero, B = zero;
  for (int i = 0; i < p->n; ++i) {
    const rsfd_v2 ci = p->tab[2 * i], si = p->tab[2 * i + 1];
    const rsfd_v2 delta = u * ci + w * si - p->gamma;
    /* most balls are out of the load zone in both bearings, and a vector
     * square root is the costliest instruction here (about 8 cycles of
     * throughput): skip them, whose terms would add +0 */
    if (!rsfd_v2_any_positive(delta)) continue;
    const rsfd_v2 d = rsfd_v2_max0(delta);
    const rsfd_v2 qb = p->cb * d * rsfd_v2_sqrt(d);
    A += qb * ci;
    B += qb * si;
  }
  const rsfd_v2 fx = -(c * A - s * B), fy = -(s * A + c * B);
  rsfd_pair_apply(F, p->d0[0], p->d1[0], rsfd_v2_lo(fx, fy));
  rsfd_pair_apply(F, p->d0[1], p->d1[1], rsfd_v2_hi(fx, fy));
}

/* closed_pi_lanes (sfd.c) for both, the others by rsfd_sfd_eval; returns the
 * lane that failed (its status in *rc), or -1. */
static inline int rsfd_sfd_pair_add(const rsfd_sfd_pair *p, const double *q, const double *v,
                                    double *F, int *rc) {
  typedef rsfd_v2 v2;
  const v2 r0 = rsfd_pair_rel(q, p->d0[0], p->d1[0]), r1 = rsfd_pair_rel(q, p->d0[1], p->d1[1]);
  const v2 w0 = rsfd_pair_rel(v, p->d0[0], p->d1[0]), w1 = rsfd_pair_rel(v, p->d0[1], p->d1[1]);
  const v2 x = rsfd_v2_lo(r0, r1), y = rsfd_v2_hi(r0, r1);
  const v2 vx = rsfd_v2_lo(w0, w1), vy = rsfd_v2_hi(w0, w1);
  const v2 rc_ = p->rc, k = p->k;
  const v2 e2 = x * x + y * y, v2_ = vx * vx + vy * vy, eps2 = e2 * rc_ * rc_;
  const v2 ev2 = e2 * v2_;
  /* the hot path's conditions, as in closed_pi_lanes */
  const rsfd_v2i reg = (eps2 < rsfd_v2_dup(0.81)) & (eps2 > rsfd_v2_dup(1.01 * RSFD_SFD_EPS_LINEAR * RSFD_SFD_EPS_LINEAR)) &
                       (ev2 > rsfd_v2_dup(1e-300)) & (ev2 < rsfd_v2_dup(1e300));
  const v2 one = rsfd_v2_dup(1.0);
  const v2 beta = rsfd_v2_sqrt(one - rsfd_v2_and(reg, eps2));
  const v2 e = rsfd_v2_sqrt(e2), ev = rsfd_v2_sqrt(ev2);
  const v2 D = one / (e * ev * beta);
  const v2 re = ev * beta * D, rr = e * beta * D, rb = e * ev * D;
  const v2 eps = e * rc_, rad = x * vx + y * vy, tng = x * vy - y * vx;
  const v2 z = eps * (rad * rr) * rb;
  const v2 dp = rsfd_v2_set(RSFD_PI + 2.0 * atan(z[0]), RSFD_PI + 2.0 * atan(z[1]));
  const rsfd_v2i wide = dp >= rsfd_v2_dup(2.0);
  const int ok0 = p->closed_pi[0] & (reg[0] != 0) & (wide[0] != 0);
  const int ok1 = p->closed_pi[1] & (reg[1] != 0) & (wide[1] != 0);
  v2 fa = rsfd_v2_dup(0.0), fb = fa;
  if (ok0 | ok1) {
    const v2 ct = -tng * rr, st = rad * rr, ome = one - eps;
    const v2 omca = one - ct, omcb = one + ct;
    const v2 ua = ome + eps * omcb, ub = ome + eps * omca;
    const v2 rab = one / (ua * ub), rua = ub * rab, rub = ua * rab;
    const v2 va = ome * omca * rua, vb = ome * omcb * rub;
    const v2 sa = beta * st * rua, sb = -beta * st * rub;
    const v2 dg1 = dp - (sb - sa);
    const v2 dg2 = 1.5 * dp - 2.0 * (sb - sa) + 0.5 * (sb * (one - vb) - sa * (one - va));
    const v2 rb3 = rb * rb * rb;
    const v2 I1 = (ome * ome * dp - 2.0 * ome * dg1 + dg2) * (rb3 * rb * rb);
    const v2 I2 = -2.0 * eps * ct * ct * ct * (rab * rab);
    const v2 I3 = (2.0 * dg1 - dg2) * rb3;
    const v2 epsdot = rad * re * rc_, epsomega = tng * re * rc_;
    const v2 fr = -k * (epsdot * I1 + epsomega * I2);
    const v2 ft = -k * (epsdot * I2 + epsomega * I3);
    const v2 fx = (x * fr - y * ft) * re, fy = (y * fr + x * ft) * re;
    fa = rsfd_v2_lo(fx, fy);
    fb = rsfd_v2_hi(fx, fy);
  }
  if (!(ok0 & ok1)) {
    /* a lane off the hot path: the element's own kernel (whose hot path
     * fails the same way, so it takes the general one) */
    double f[2];
    if (!ok0) {
      if ((*rc = rsfd_sfd_eval(p->h[0], x[0], y[0], vx[0], vy[0], f)) != RSFD_OK) return 0;
      fa = rsfd_v2_load(f);
    }
    if (!ok1) {
      if ((*rc = rsfd_sfd_eval(p->h[1], x[1], y[1], vx[1], vy[1], f)) != RSFD_OK) return 1;
      fb = rsfd_v2_load(f);
    }
  }
  rsfd_pair_apply(F, p->d0[0], p->d1[0], fa);
  rsfd_pair_apply(F, p->d0[1], p->d1[1], fb);
  return -1;
}
#endif

#endif /* RSFD_PAIR_KERNELS_H */
