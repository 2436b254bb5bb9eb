/* Space-filling criteria of any design: the minimum pairwise Euclidean
 * distance (maximin, Johnson, Moore & Ylvisaker 1990) and phi_p of Morris &
 * Mitchell (1995, eq. 4). */
#include <math.h>
#include <stdint.h>

#include "common/internal.h"
#include "rotorsfd/sfdopt/lhs.h"

/* n x d finite coordinates, the size addressable. */
static int check_design(size_t n, size_t d, const double *x, const double *out) {
  size_t len;
  if (n == 0 || d == 0 || !x || !out || !sfdopt_mul_ok(n, d, &len) ||
      len > SIZE_MAX / sizeof(double))
    return SFDOPT_EINVAL;
  return sfdopt_first_nonfinite(x, len) == len ? SFDOPT_OK : SFDOPT_EINVAL;
}

/* Smallest squared distance; +inf for one point. */
static double min_dist2(size_t n, size_t d, const double *x) {
  double m = INFINITY;
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j) {
      double s = sfdopt_dist2(x + i * d, x + j * d, d);
      if (s < m) m = s;
    }
  return m;
}

int sfdopt_lhs_min_distance(size_t n, size_t d, const double *x, double *out) {
  int st = check_design(n, d, x, out);
  if (st) return st;
  const double m2 = min_dist2(n, d, x);
  if (n > 1 && isinf(m2)) return SFDOPT_ENONFINITE; /* finite points, distances overflow */
  *out = sqrt(m2);
  return SFDOPT_OK;
}

/* phi_p = (1 / d_min) (sum (d_min / d_ij)^p)^(1/p): every term is <= 1 and
 * the largest is exactly 1, so nothing overflows, and terms that underflow
 * are below 2^-1074 of the sum, which cannot change it. */
int sfdopt_lhs_phi_p(size_t n, size_t d, const double *x, double p, double *out) {
  int st = check_design(n, d, x, out);
  if (st) return st;
  if (!(p > 0) || !isfinite(p)) return SFDOPT_EINVAL;
  double m2 = min_dist2(n, d, x);
  if (n > 1 && isinf(m2)) return SFDOPT_ENONFINITE;
  if (n == 1) {
    *out = 0;
    return SFDOPT_OK;
  }
  if (m2 == 0) {
    *out = INFINITY;
    return SFDOPT_OK;
  }
  double sum = 0;
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j)
      sum += pow(m2 / sfdopt_dist2(x + i * d, x + j * d, d), 0.5 * p);
  *out = pow(sum, 1.0 / p) / sqrt(m2);
  return SFDOPT_OK;
}
