/* Internal: the right-hand side's kernels for pairs of like elements, two
 * bearings or two dampers in the two lanes of vectors, inlined into it: they
 * gather their inputs from the state and add their forces into F
 * themselves, from parameters the system copied out of the handles once, so
 * that an evaluation spends no calls, argument arrays or pointer chasing on
 * them. The forces are the elements' own bodies (bearing_kernel.h,
 * sfd_kernel.h) run on two lanes: each lane computes what the element's own
 * call computes, in the same order (the same bits). */
#ifndef RSFD_PAIR_KERNELS_H
#define RSFD_PAIR_KERNELS_H

#include "kernels.h"
#include "rotorsfd/status.h"
#include "core/simd2.h"

#if RSFD_HAVE_V2

/* Two bearings of one ball count and cage angle: rsfd_bearing_kernel_force's
 * parameters, one bearing a lane. */
typedef struct rsfd_bearing_pair {
  rsfd_v2 cb, gamma, ca; /* Hertz constant, clearance, cos(contact angle) of each */
  const rsfd_v2 *tab;    /* rsfd_bearing_pair_table, 2 n entries */
  int n, slot;           /* balls; the cage angle's slot */
  int d0[2], d1[2];      /* each one's first dof of its two bodies (-1: ground) */
} rsfd_bearing_pair;

/* Two dampers: rsfd_sfd_kernel_hot's parameters, one damper a lane. */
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

/* rsfd_bearing_kernel_force for both, cc, sc the cage angle's cosine and sine */
static inline void rsfd_bearing_pair_add(const rsfd_bearing_pair *p, const double *q, double cc,
                                         double sc, double *F) {
  const rsfd_v2 r0 = rsfd_pair_rel(q, p->d0[0], p->d1[0]), r1 = rsfd_pair_rel(q, p->d0[1], p->d1[1]);
  rsfd_v2 fx, fy;
  rsfd_bearing_kernel_force(p->cb, p->gamma, p->ca, p->tab, p->n, rsfd_v2_lo(r0, r1),
                            rsfd_v2_hi(r0, r1), cc, sc, &fx, &fy);
  rsfd_pair_apply(F, p->d0[0], p->d1[0], rsfd_v2_lo(fx, fy));
  rsfd_pair_apply(F, p->d0[1], p->d1[1], rsfd_v2_hi(fx, fy));
}

/* rsfd_sfd_kernel_hot for both, the lanes off it by rsfd_sfd_eval; returns
 * the lane that failed (its status in *rc), or -1. */
static inline int rsfd_sfd_pair_add(const rsfd_sfd_pair *p, const double *q, const double *v,
                                    double *F, int *rc) {
  const rsfd_v2 r0 = rsfd_pair_rel(q, p->d0[0], p->d1[0]), r1 = rsfd_pair_rel(q, p->d0[1], p->d1[1]);
  const rsfd_v2 w0 = rsfd_pair_rel(v, p->d0[0], p->d1[0]), w1 = rsfd_pair_rel(v, p->d0[1], p->d1[1]);
  const rsfd_v2 x = rsfd_v2_lo(r0, r1), y = rsfd_v2_hi(r0, r1);
  const rsfd_v2 vx = rsfd_v2_lo(w0, w1), vy = rsfd_v2_hi(w0, w1);
  rsfd_v2 fx, fy;
  int ok[2];
  rsfd_sfd_kernel_hot(2, p->rc, p->k, p->closed_pi, x, y, vx, vy, &fx, &fy, ok);
  rsfd_v2 fa = rsfd_v2_lo(fx, fy), fb = rsfd_v2_hi(fx, fy);
  if (!(ok[0] & ok[1])) {
    /* a lane off the hot path: the element's own call (whose hot path
     * fails the same way, so it takes the general one) */
    double f[2];
    if (!ok[0]) {
      if ((*rc = rsfd_sfd_eval(p->h[0], x[0], y[0], vx[0], vy[0], f)) != RSFD_OK) return 0;
      fa = rsfd_v2_load(f);
    }
    if (!ok[1]) {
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
