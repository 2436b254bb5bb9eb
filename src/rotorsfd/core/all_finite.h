/* Internal: whether n values are all finite, the last check of a public
 * evaluation call, which returns RSFD_ENONFINITE rather than an overflowed
 * result (docs/api-conventions.md, "Status codes and messages"). */
#ifndef RSFD_ALL_FINITE_H
#define RSFD_ALL_FINITE_H

/* v * 0 is +-0 for a finite v and NaN for an infinite or NaN one, so one
 * comparison covers all n (fewer instructions than n isfinite tests, in
 * calls as short as the rub's; exact without -ffast-math). */
static inline int rsfd_all_finite(const double *v, int n) {
  double z = 0.0;
  for (int i = 0; i < n; ++i) z += v[i] * 0.0;
  return z == 0.0;
}

#endif /* RSFD_ALL_FINITE_H */
