/* Internal: whether a failed fixed-step (RK4) run failed because of its
 * step (docs/simulation.md, "When a fixed-step run fails"). Two checks, in
 * this order:
 *   stability  the system linearised at the run's start state: does a
 *              physically stable mode lie outside RK4's stability region at
 *              the run's step, and by enough to have grown tenfold before the
 *              failure? The suggestion is then the least number of steps per
 *              revolution that brings every such mode inside it, with a
 *              margin, rounded up;
 *   rerun      the run again at half the step from a revolution boundary at
 *              least one revolution before the failure, to one revolution past
 *              it (or the run's end): if that passes, the suggestion is twice
 *              the run's steps per revolution.
 * Neither counts its right-hand-side evaluations (sys->nrhs is restored) nor
 * calls a callback other than user force elements'; an allocation or LAPACK
 * failure gives no verdict from that check, and so does a model of more than
 * 128 stations from the stability check (its dense eigenproblem). */
#ifndef RSFD_STEP_CHECK_H
#define RSFD_STEP_CHECK_H

#include "model/system.h"

/* What the check needs of the failed run. */
typedef struct rsfd_step_run {
  rsfd_system *sys;     /* the run's system */
  long long spr;        /* steps per revolution */
  long long kfail;      /* the failing step started at grid point kfail */
  long long ktotal;     /* grid points of the whole run */
  double maxdisp;       /* RSFD_SIM_MAX_DISPLACEMENT */
  const double *y0;     /* the start state (q, v) at t = 0 */
  const double *yc;     /* the state at grid point kc, a revolution boundary */
  long long kc;         /* at least one revolution before the failure (or 0) */
} rsfd_step_run;

enum { RSFD_STEP_CHECK_NONE = 0, RSFD_STEP_CHECK_STABILITY = 1, RSFD_STEP_CHECK_RERUN = 2 };

typedef struct rsfd_step_verdict {
  int steps_per_rev; /* suggested; 0 when the step was not found to be the cause */
  int check;         /* RSFD_STEP_CHECK_*: the check that found it */
  double mode;       /* stability: |lambda| (rad/s) of the mode that needs the most steps */
  double tpass;      /* rerun: the time the half-step rerun reached without failing */
} rsfd_step_verdict;

/* The verdict on a run that ended with RSFD_ETOUCH or RSFD_EDIVERGED. */
void rsfd_step_check(const rsfd_step_run *run, rsfd_step_verdict *verdict);

#endif /* RSFD_STEP_CHECK_H */
