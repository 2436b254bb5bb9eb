/* What every benchmark program needs: a monotonic wall clock and medians.
 * Define _POSIX_C_SOURCE (>= 199309L) before including any header. */
#ifndef RSFD_EXAMPLES_BENCH_UTIL_H
#define RSFD_EXAMPLES_BENCH_UTIL_H

#include <stdlib.h>
#include <time.h>

/* Seconds on the monotonic clock. */
static inline double bench_now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* qsort comparison of doubles, ascending. */
static inline int bench_cmp_double(const void *a, const void *b) {
  const double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* Sorts v[0 .. n) in place and returns its median (n >= 1): the middle value,
 * or the mean of the two middle values for even n. */
static inline double bench_median(double *v, size_t n) {
  qsort(v, n, sizeof *v, bench_cmp_double);
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

#endif /* RSFD_EXAMPLES_BENCH_UTIL_H */
