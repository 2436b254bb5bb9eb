/* The clock and the progress calls of a run's budget (run_budget.h). */
#define _POSIX_C_SOURCE 199309L /* clock_gettime, CLOCK_MONOTONIC */
#include "run_budget.h"

#include <time.h>

double rsfd_budget_clock(void) {
#if defined(CLOCK_MONOTONIC)
  struct timespec ts;
  if (clock_gettime(CLOCK_MONOTONIC, &ts) == 0)
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
#endif
  return (double)time(NULL);
}

int rsfd_budget_due(rsfd_budget *b, double steps, double t) {
  b->next = steps + RSFD_BUDGET_CHECK_EVERY;
  if (b->time_limit > 0 && rsfd_budget_clock() - b->wall0 >= b->time_limit) {
    b->end = RSFD_BUDGET_TIME;
    return RSFD_ELIMIT;
  }
  /* the fraction stays in (0, 1): t > 0 and t < the end of the run here */
  if (b->progress && t > 0 && t < b->span && b->progress(b->progress_ud, t / b->span) != 0)
    return RSFD_ECANCELLED;
  return RSFD_OK;
}
