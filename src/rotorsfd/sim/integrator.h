/* Internal: the integrators a simulation drives (integrator_rk4.c, the
 * paper's fixed-step RK4; integrator_odeiv2.c, GSL's adaptive steppers). */
#ifndef RSFD_INTEGRATOR_H
#define RSFD_INTEGRATOR_H

#include <math.h>

#include "core/simd2.h"
#include "model/system.h"
#include "run_budget.h"

typedef struct rsfd_rk4 {
  int n;
  double *k, *acc, *yt; /* forces (n / 2), accumulated slopes (n), stage state (n) */
} rsfd_rk4;

int rsfd_rk4_alloc(rsfd_rk4 *w, int n);
void rsfd_rk4_free(rsfd_rk4 *w);
/* One classical RK4 step from (t, y) to t1; y is updated in place, or left
 * as it was and *tfail set to the stage time when an evaluation fails. */
int rsfd_rk4_step(rsfd_rk4 *w, rsfd_system *sys, double t, double t1, double *y,
                  double *tfail);

/* Whether every displacement y[0 .. nd) is finite and within bound, the
 * divergence test after every fixed step (of a run and of its step check):
 * one branch-free pass (NaN fails every comparison). Displacements only: a
 * non-finite slope in a step reaches q in that step (through the stage
 * velocities) or, from the last stage, in the next. */
static inline int rsfd_state_within(const double *y, int nd, double bound) {
  /* quick test: if the sum of squares is within bound^2, so is every
   * component (a NaN or an overflow fails it); otherwise look closer */
  double s0 = 0, s1 = 0;
  int k = 0;
#if RSFD_HAVE_V2
  {
    rsfd_v2 acc = rsfd_v2_dup(0.0);
    for (; k + 1 < nd; k += 2) {
      const rsfd_v2 yk = rsfd_v2_load(y + k);
      acc += yk * yk;
    }
    s0 = acc[0];
    s1 = acc[1];
  }
#else
  for (; k + 1 < nd; k += 2) {
    s0 += y[k] * y[k];
    s1 += y[k + 1] * y[k + 1];
  }
#endif
  if (k < nd) s0 += y[k] * y[k];
  if (s0 + s1 <= bound * bound && isfinite(s0 + s1)) return 1;
  int bad = 0;
  for (int j = 0; j < nd; ++j) bad |= !(fabs(y[j]) <= bound);
  return !bad;
}

typedef struct rsfd_adaptive rsfd_adaptive;

/* kind: 1 rkf45, 2 rk8pd (rsfd_integrator values); h0 the first trial step. */
int rsfd_adaptive_create(rsfd_adaptive **out, rsfd_system *sys, int kind, double rtol,
                         double atol, double h0);
void rsfd_adaptive_destroy(rsfd_adaptive *a);
/* Integrate from *t to t1 (stopping exactly there), checking b before every
 * step (GSL takes a step's rejected trials within one call, so the step
 * budget may be overrun by those). On failure *t is the time reached. */
int rsfd_adaptive_advance(rsfd_adaptive *a, double *t, double t1, double *y, rsfd_budget *b);
void rsfd_adaptive_counts(const rsfd_adaptive *a, double *steps, double *rejected);

#endif /* RSFD_INTEGRATOR_H */
