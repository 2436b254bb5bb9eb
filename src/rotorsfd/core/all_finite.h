/* Internal: whether n values are all finite, the last check of a public
 * evaluation call, which returns RSFD_ENONFINITE rather than an overflowed
 * result (docs/api-conventions.md, "Status codes and messages"). */
#ifndef RSFD_ALL_FINITE_H
#define RSFD_ALL_FINITE_H

#include <math.h>

static inline int rsfd_all_finite(const double *v, int n) {
  for (int i = 0; i < n; ++i)
    if (!isfinite(v[i])) return 0;
  return 1;
}

#endif /* RSFD_ALL_FINITE_H */
