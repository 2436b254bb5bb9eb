/* Internal: a model "compiled" for evaluation. Building it gathers what the
 * right-hand side needs into flat arrays (inverse masses, constant forces,
 * the enabled elements only), so that an evaluation allocates nothing and
 * walks no model structure. One system per run; not shared across threads. */
#ifndef RSFD_SYSTEM_H
#define RSFD_SYSTEM_H

#include "model_internal.h"
#include "forces/pair_kernels.h"
#include "forces/single_kernels.h"

typedef struct rsfd_sys_element {
  int kind, index; /* rsfd_element_kind, index in the model */
  int d0, d1;      /* first dof (2 * station) of the two bodies, -1 for ground */
  const void *h;
  double centre[2]; /* rub: the stator centre */
  double clearance; /* sfd: c, for the eccentricity ratio */
  int slot;         /* bearings: their cage angle's slot in rsfd_system.ang */
  int partner;      /* dampers, bearings: the next one of its kind (bearings: of
                       its ball count and cage angle), evaluated together with
                       this one by the right-hand side's pair kernels, where
                       there are vectors (-1: none) */
  int follower;     /* 1: evaluated with its partner, skipped on its own */
  const void *tab;  /* a bearing pair's table (rsfd_bearing_pair_table), 16-byte aligned */
  void *tabmem;     /* its allocation */
  /* user elements */
  const int *ust;
  int un;
  rsfd_user_force_fn fn;
  void *userdata;
} rsfd_sys_element;

/* An angle factor * w t and its cosine and sine at the last three times it
 * was evaluated: slot 0 is the shaft angle, the others the bearings' distinct
 * cage angles. An RK4 step evaluates the right-hand side four times at three
 * times, t, t + h/2 and t + h, the first being the previous step's last; with
 * rsfd_system_prepare_step t + h and the midpoint are the start turned by the
 * step's angle and by half of it, so that most steps need no sine or cosine
 * at all. */
#define RSFD_SYS_MAX_SLOTS 8
typedef struct rsfd_angle_slot {
  double factor;
  double t[3], c[3], s[3];
  int next;          /* the entry a miss overwrites */
  double h, ch, sh;  /* the last RK4 step, and its angle's cosine and sine */
  double chh, shh;   /* and half its angle's */
} rsfd_angle_slot;
#define RSFD_SYS_RESEED 64

#define RSFD_SYS_MAX_BAND 4
typedef struct rsfd_system {
  rsfd_angle_slot ang[RSFD_SYS_MAX_SLOTS];
  int nslot;
  /* the prepared step's cosines and sines by time (0: t, 1: tm, 2: t1) and
   * slot, as the right-hand side takes them */
  double stc[3][RSFD_SYS_MAX_SLOTS], sts[3][RSFD_SYS_MAX_SLOTS];
  long long nprep; /* RK4 steps prepared */
  int nst, ndof;
  double omega;
  double *f0;    /* constant forces per dof: gravity, caller's forces, preloads */
  /* The linear part by rows (one per station; x and y share it, the springs
   * being isotropic): F_i = f0_i - kdd_i q_i - cdd_i v_i + sum over the row's
   * neighbours j of (k_ij q_j + c_ij v_j). Gathering by rows, rather than
   * scattering spring by spring, writes each force once. */
  int nsp;
  int *spa, *spb; /* first dof of each spring end, -1 for ground (static Jacobian) */
  double *spk, *spc;
  double *kdd, *cdd; /* diagonal per dof: spring stiffness / damping sums, damping to ground */
  double *minvd;     /* 1 / mass per dof (x and y alike) */
  int *rowp, *col;  /* row i's neighbours are col[rowp[i] .. rowp[i+1]) (stations) */
  double *ko, *co;  /* their stiffness and damping */
  /* Banded form of the same, used when every inter-station spring joins
   * stations at most RSFD_SYS_MAX_BAND apart (a shaft's chain is 1 apart):
   * kb[j][d], cb[j][d] couple dof d and dof d + 2 (j + 1), so that each band
   * is two passes over the dofs that vectorise, without indices. */
  int band; /* 0: use the rows above */
  int band_damped; /* 0: every cb is zero */
  double *kb[4], *cb[4];
  double *kbl; /* kbl[d] = kb[0][d - 2] (0 for d < 2), for the one-pass chain */
  int nub;
  int *ubd;                 /* first dof of the unbalanced station */
  double *uba, *ubc, *ubs;  /* m e w^2 and cos, sin of the phase */
  int nel;
  rsfd_sys_element *el;
  /* The evaluation order: the bearing pairs, the damper pairs, then every
   * other element one by one (indices into el), so that the right-hand side
   * runs one loop per kind rather than a switch per element. */
  int nbpair, nspair, nsingle;
  int *bpair, *spair, *single;
  /* The chain's linear part (band 1, no dashpots between stations), per
   * station the (x, y) pairs of f0, kdd, cdd, kb[0] and kbl, 16-byte aligned
   * for two-lane vectors; NULL when the chain pass does not apply. */
  const double *chain;
  void *chainmem;
  /* the single couplings and rubs, inlined (single_kernels.h); single then
   * holds the elements of other kinds */
  int ncoup, nrub;
  rsfd_coupling_hot *coup;
  rsfd_rub_hot *rub;
#if RSFD_HAVE_V2
  /* the unbalances' terms as (x, y) vectors: cos a, (-sin a, sin a), m e w^2 */
  const rsfd_v2 *ubv;
  void *ubvmem;
  /* the pairs' parameters (pair_kernels.h), in the order of bpair, spair */
  rsfd_bearing_pair *bp;
  rsfd_sfd_pair *sp;
  void *bpmem, *spmem;
#endif
  double *ubuf;             /* scratch for user elements: x, v, f of the largest */
  double user_ground[2];    /* the last user element's forces on its RSFD_GROUND entries */
  int failed_element;       /* model index of the element whose error ended an evaluation */
  long long nrhs;           /* evaluations counted */
} rsfd_system;

/* What the system is built for. */
enum {
  RSFD_SYS_DYNAMIC = 0, /* every enabled element, unbalances, damping, preloads */
  RSFD_SYS_STATIC = 1   /* enabled static elements, no unbalance, no preload */
};

int rsfd_system_build(rsfd_system *sys, const rsfd_model *m, int mode);
void rsfd_system_free(rsfd_system *sys);

/* Total force on every dof, F[0 .. ndof), at time t for displacements q and
 * velocities v: -C v - K q + unbalance + f0 + element forces. Returns the
 * first element's error (failed_element set) or RSFD_OK. */
int rsfd_system_forces(rsfd_system *sys, double t, const double *restrict q,
                       const double *restrict v, double *restrict F);

/* Add element i's (of sys->el) forces into F (a user element's forces on
 * the ground, which F has no place for, into sys->user_ground). */
int rsfd_system_element_force(rsfd_system *sys, int i, double t, const double *q,
                              const double *v, double *F);

/* Fill the angle caches for an RK4 step's three times (t, tm, t1). */
void rsfd_system_prepare_step(rsfd_system *sys, double t, double tm, double t1);

/* rsfd_system_forces at the prepared step's time k (0: t, 1: tm, 2: t1),
 * whose angles are then taken from the caches without a search. */
int rsfd_system_forces_step(rsfd_system *sys, int k, double t, const double *restrict q,
                            const double *restrict v, double *restrict F);

/* The first-order right-hand side: y = (q, v), dy = (v, M^-1 F). */
int rsfd_system_rhs(rsfd_system *sys, double t, const double *restrict y, double *restrict dy);

#endif /* RSFD_SYSTEM_H */
