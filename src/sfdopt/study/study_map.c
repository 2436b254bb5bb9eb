/* The study's designs <-> the unit cube (study_internal.h). The same
 * expressions in the same order as the study application had, so that its
 * results keep their bits. */
#include <math.h>

#include "study/study_internal.h"

void study_to_unit(const sfdopt_study *h, const int *log_, const double *x, double *u) {
  for (size_t j = 0; j < h->nv; ++j) {
    const double lo = h->var[j].lo, hi = h->var[j].hi;
    u[j] = log_ && log_[j] ? (log(x[j]) - log(lo)) / (log(hi) - log(lo))
                           : (x[j] - lo) / (hi - lo);
  }
}

void study_to_physical(const sfdopt_study *h, const int *log_, const double *u, double *x) {
  for (size_t j = 0; j < h->nv; ++j) {
    const double lo = h->var[j].lo, hi = h->var[j].hi;
    x[j] = log_ && log_[j] ? exp(log(lo) + u[j] * (log(hi) - log(lo))) : lo + u[j] * (hi - lo);
  }
}

void study_map_flags(const sfdopt_study *h, int input_map, int *log_) {
  for (size_t j = 0; j < h->nv; ++j)
    log_[j] = input_map == SFDOPT_STUDY_FIT_LAYOUT ? h->var[j].layout == SFDOPT_STUDY_LOG
                                                   : input_map == SFDOPT_STUDY_FIT_LOG;
}
