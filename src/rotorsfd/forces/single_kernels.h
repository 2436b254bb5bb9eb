/* Internal: the right-hand side's kernels for single couplings and rubs,
 * inlined into it like the pairs' (pair_kernels.h): they read the state and
 * add into F themselves, from parameters the system copied out of the
 * handles once. The forces are coupling_kernel.h's and rub_kernel.h's, the
 * bodies rsfd_coupling_eval and rsfd_rub_eval call too (the same bits). */
#ifndef RSFD_SINGLE_KERNELS_H
#define RSFD_SINGLE_KERNELS_H

#include "kernels.h"
#include "core/simd2.h"

typedef struct rsfd_coupling_hot {
  rsfd_coupling_kernel k; /* a copy of rsfd_coupling_kernel_of's */
  int d0, d1;             /* first dofs of hub A and hub B (-1: ground) */
} rsfd_coupling_hot;

typedef struct rsfd_rub_hot {
  double p[3];      /* gap, friction, stiffness (rsfd_rub_hot_params) */
  double centre[2]; /* the stator's centre */
  int d0, d1;
} rsfd_rub_hot;

/* f on body d0, -f on body d1 */
static inline void rsfd_single_apply(double *F, int d0, int d1, double fx, double fy) {
#if RSFD_HAVE_V2
  const rsfd_v2 f = rsfd_v2_set(fx, fy);
  rsfd_v2_store(F + d0, rsfd_v2_load(F + d0) + f);
  if (d1 >= 0) rsfd_v2_store(F + d1, rsfd_v2_load(F + d1) - f);
#else
  F[d0] += fx;
  F[d0 + 1] += fy;
  if (d1 >= 0) {
    F[d1] -= fx;
    F[d1 + 1] -= fy;
  }
#endif
}

/* cr, sr: the shaft angle's cosine and sine */
static inline void rsfd_coupling_hot_add(const rsfd_coupling_hot *c, const double *q, double cr,
                                         double sr, double *F) {
  const double x = q[c->d0] - (c->d1 >= 0 ? q[c->d1] : 0.0);
  const double y = q[c->d0 + 1] - (c->d1 >= 0 ? q[c->d1 + 1] : 0.0);
  double f[2];
  rsfd_coupling_kernel_force(&c->k, x, y, cr, sr, f);
  rsfd_single_apply(F, c->d0, c->d1, f[0], f[1]);
}

static inline void rsfd_rub_hot_add(const rsfd_rub_hot *r, const double *q, double *F) {
  double f[2];
  /* no contact: no force, and F is left as it is */
  if (rsfd_rub_kernel_force(r->p[0], r->p[1], r->p[2], q[r->d0] - r->centre[0],
                            q[r->d0 + 1] - r->centre[1], f))
    rsfd_single_apply(F, r->d0, r->d1, f[0], f[1]);
}

#endif /* RSFD_SINGLE_KERNELS_H */
