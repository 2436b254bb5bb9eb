/* Internal: the integrators a simulation drives (integrator_rk4.c, the
 * paper's fixed-step RK4; integrator_odeiv2.c, GSL's adaptive steppers). */
#ifndef RSFD_INTEGRATOR_H
#define RSFD_INTEGRATOR_H

#include "system.h"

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

typedef struct rsfd_adaptive rsfd_adaptive;

/* kind: 1 rkf45, 2 rk8pd (rsfd_integrator values); h0 the first trial step. */
int rsfd_adaptive_create(rsfd_adaptive **out, rsfd_system *sys, int kind, double rtol,
                         double atol, double h0);
void rsfd_adaptive_destroy(rsfd_adaptive *a);
/* Integrate from *t to t1 (stopping exactly there). On failure *t is the
 * time reached. */
int rsfd_adaptive_advance(rsfd_adaptive *a, double *t, double t1, double *y);
void rsfd_adaptive_counts(const rsfd_adaptive *a, double *steps, double *rejected);

#endif /* RSFD_INTEGRATOR_H */
