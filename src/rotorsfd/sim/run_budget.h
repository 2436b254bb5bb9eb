/* Internal: the budget of a run (RSFD_SIM_MAX_STEPS, RSFD_SIM_TIME_LIMIT)
 * and the progress callback's calls between grid points, checked inside the
 * step loop of both integrators (docs/simulation.md, "Limits"), so that a
 * stiff model, whose steps shrink until a revolution never ends, is stopped
 * or can be cancelled all the same. */
#ifndef RSFD_RUN_BUDGET_H
#define RSFD_RUN_BUDGET_H

#include "rotorsfd/sim.h"
#include "rotorsfd/status.h"

/* Steps between looks at the clock and calls of the progress callback: a
 * clock read costs about as much as a few force evaluations, a step of the
 * smallest model a few dozen. */
#define RSFD_BUDGET_CHECK_EVERY 1024

/* The automatic step budget (RSFD_SIM_MAX_STEPS = 0): steps per grid point.
 * The reference model's adaptive runs take 2 (rk8pd) to 4 (rkf45) at the
 * default tolerances, 4 to 20 at rtol 1e-13 and atol 1e-18. */
#define RSFD_BUDGET_STEPS_PER_POINT 1000.0

typedef enum rsfd_budget_end {
  RSFD_BUDGET_RUNNING = 0,
  RSFD_BUDGET_STEPS = 1, /* the step budget ran out */
  RSFD_BUDGET_TIME = 2   /* the wall-clock limit ran out */
} rsfd_budget_end;

typedef struct rsfd_budget {
  double max_steps;  /* accepted + rejected steps allowed */
  double time_limit; /* wall-clock seconds, 0: none */
  double wall0;      /* rsfd_budget_clock() when the run started */
  double next;       /* the step count at which the clock and progress are due */
  double span;       /* the run's end time (s), for the progress fraction */
  rsfd_progress_fn progress; /* NULL: no calls between grid points */
  void *progress_ud;
  rsfd_budget_end end; /* which limit ended the run */
} rsfd_budget;

/* Seconds of a monotonic wall clock (POSIX CLOCK_MONOTONIC; time() where it
 * is missing). */
double rsfd_budget_clock(void);

/* The slow half of rsfd_budget_check: the clock, then the progress call. */
int rsfd_budget_due(rsfd_budget *b, double steps, double t);

/* Before a step, with `steps` taken so far (accepted + rejected) and the
 * time t reached: RSFD_OK, RSFD_ELIMIT (b->end says which) or
 * RSFD_ECANCELLED (the progress callback returned non-zero). */
static inline int rsfd_budget_check(rsfd_budget *b, double steps, double t) {
  if (steps >= b->max_steps) {
    b->end = RSFD_BUDGET_STEPS;
    return RSFD_ELIMIT;
  }
  return steps < b->next ? RSFD_OK : rsfd_budget_due(b, steps, t);
}

#endif /* RSFD_RUN_BUDGET_H */
