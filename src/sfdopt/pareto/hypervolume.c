/* Exact hypervolume by dimension sweep: a sort-and-sweep in 2-D, the 3-D
 * sweep of Beume, Fonseca, López-Ibáñez, Paquete & Vahrenhold ("On the
 * complexity of computing the hypervolume indicator", IEEE TEC 13(5), 2009)
 * with the 2-D front kept in a sorted array, and slicing along the last
 * objective above that (While, Hingston, Barone & Huband, "A faster
 * algorithm for calculating hypervolume", IEEE TEC 10(1), 2006: HSO). */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "common/internal.h"
#include "pareto_internal.h"
#include "rotorsfd/sfdopt/pareto.h"

/* Q: n points (n x m, row-major) that all strictly dominate ref. */
static int hv_points(const double *Q, size_t n, size_t m, const double *ref, double *out);

static int hv2(const double *Q, size_t n, const double *ref, size_t *idx, size_t *tmp,
               double *out) {
  for (size_t i = 0; i < n; ++i) idx[i] = i;
  sfdopt_pareto_argsort(idx, n, Q, 2, tmp);
  /* By ascending f1, each point adds the strip between its f2 and the lowest
   * f2 seen so far, from its f1 to the reference. */
  double v = 0.0, ylow = ref[1];
  for (size_t k = 0; k < n; ++k) {
    const double *p = Q + 2 * idx[k];
    if (p[1] < ylow) {
      v += (ref[0] - p[0]) * (ylow - p[1]);
      ylow = p[1];
    }
  }
  *out = v;
  return SFDOPT_OK;
}

/* Area dominated by the 2-D staircase x[0..k) ascending, y[0..k) descending. */
static double staircase_area(const double *x, const double *y, size_t k, const double *ref) {
  double a = 0.0;
  for (size_t j = 0; j < k; ++j) a += ((j + 1 < k ? x[j + 1] : ref[0]) - x[j]) * (ref[1] - y[j]);
  return a;
}

static int hv3(const double *Q, size_t n, const double *ref, size_t *idx, size_t *tmp,
               double *out) {
  double *x = malloc(2 * n * sizeof *x);
  if (!x) return SFDOPT_ENOMEM;
  double *y = x + n;
  for (size_t i = 0; i < n; ++i) idx[i] = i;
  sfdopt_pareto_argsort(idx, n, Q + 2, 3, tmp);
  /* Sweep up the third objective; between two consecutive f3 values the
   * slice is the area dominated by the points below, kept as a 2-D
   * non-dominated staircase (Beume et al. 2009, Sec. IV). */
  size_t k = 0;
  double v = 0.0, area = 0.0, zprev = Q[2 + 3 * idx[0]];
  for (size_t t = 0; t < n; ++t) {
    const double *p = Q + 3 * idx[t];
    v += area * (p[2] - zprev);
    zprev = p[2];
    size_t lo = 0, hi = k; /* first j with x[j] >= p[0] */
    while (lo < hi) {
      size_t mid = lo + (hi - lo) / 2;
      if (x[mid] < p[0])
        lo = mid + 1;
      else
        hi = mid;
    }
    size_t at = lo;
    if (at > 0 && y[at - 1] <= p[1]) continue;          /* dominated from the left */
    if (at < k && x[at] == p[0] && y[at] <= p[1]) continue; /* same f1, no lower f2 */
    size_t end = at;
    while (end < k && y[end] >= p[1]) ++end; /* the points p dominates */
    memmove(x + at + 1, x + end, (k - end) * sizeof *x);
    memmove(y + at + 1, y + end, (k - end) * sizeof *y);
    k = k - (end - at) + 1;
    x[at] = p[0];
    y[at] = p[1];
    area = staircase_area(x, y, k, ref);
  }
  v += area * (ref[2] - zprev);
  free(x);
  *out = v;
  return SFDOPT_OK;
}

/* m >= 4: slices between consecutive values of the last objective, each the
 * (m-1)-D hypervolume of the points below it. */
static int hv_slices(const double *Q, size_t n, size_t m, const double *ref, size_t *idx,
                     size_t *tmp, double *out) {
  double *proj = malloc(n * (m - 1) * sizeof *proj);
  if (!proj) return SFDOPT_ENOMEM;
  for (size_t i = 0; i < n; ++i) idx[i] = i;
  sfdopt_pareto_argsort(idx, n, Q + m - 1, m, tmp);
  double v = 0.0;
  int st = SFDOPT_OK;
  for (size_t t = 0; t < n && st == SFDOPT_OK; ++t) {
    const double *p = Q + m * idx[t];
    memcpy(proj + t * (m - 1), p, (m - 1) * sizeof *proj);
    double znext = t + 1 < n ? Q[m * idx[t + 1] + m - 1] : ref[m - 1], slice = 0.0;
    if (znext > p[m - 1]) {
      st = hv_points(proj, t + 1, m - 1, ref, &slice);
      v += slice * (znext - p[m - 1]);
    }
  }
  free(proj);
  *out = v;
  return st;
}

static int hv_points(const double *Q, size_t n, size_t m, const double *ref, double *out) {
  if (n == 0) {
    *out = 0.0;
    return SFDOPT_OK;
  }
  if (m == 1) {
    double lo = Q[0];
    for (size_t i = 1; i < n; ++i)
      if (Q[i] < lo) lo = Q[i];
    *out = ref[0] - lo;
    return SFDOPT_OK;
  }
  size_t *idx = malloc(2 * n * sizeof *idx);
  if (!idx) return SFDOPT_ENOMEM;
  int st = m == 2   ? hv2(Q, n, ref, idx, idx + n, out)
           : m == 3 ? hv3(Q, n, ref, idx, idx + n, out)
                    : hv_slices(Q, n, m, ref, idx, idx + n, out);
  free(idx);
  return st;
}

/* The hypervolume of Q (q points) in the box below ref when the direct sum
 * overflowed: every objective k scaled by 2^-e[k] (exact, so the sweep sees
 * the same differences, scaled) to below 1/4 in magnitude, where no
 * difference or product can overflow, and scaled back in the exponent. */
static int hv_scaled(double *Q, size_t q, size_t m, const double *ref, double *rs, double *out) {
  long total = 0;
  for (size_t k = 0; k < m; ++k) {
    double big = fabs(ref[k]);
    for (size_t i = 0; i < q; ++i) big = fmax(big, fabs(Q[i * m + k]));
    int e;
    frexp(big, &e); /* big < 2^e */
    e += 2;
    total += e;
    rs[k] = ldexp(ref[k], -e);
    for (size_t i = 0; i < q; ++i) Q[i * m + k] = ldexp(Q[i * m + k], -e);
  }
  double v;
  int st = hv_points(Q, q, m, rs, &v);
  if (st != SFDOPT_OK) return st;
  int ev;
  const double mant = frexp(v, &ev);
  if (v != 0 && total + ev > DBL_MAX_EXP) return SFDOPT_ENONFINITE;
  *out = ldexp(mant, (int)(total + ev));
  return isfinite(*out) ? SFDOPT_OK : SFDOPT_ENONFINITE;
}

int sfdopt_pareto_hypervolume(const double *F, size_t n, size_t m, const double *ref,
                              double *hv) {
  size_t nm;
  if (m == 0 || !ref || !hv || (n > 0 && !F) || !sfdopt_mul_ok(n, m, &nm) ||
      nm > SIZE_MAX - m || sfdopt_first_nonfinite(ref, m) < m ||
      (n > 0 && sfdopt_first_nonfinite(F, nm) < nm))
    return SFDOPT_EINVAL;
  /* Keep the points strictly inside the reference box; the others bound a
   * box of zero volume. Q has room for a scaled ref after the points. */
  double *Q = malloc((nm + m) * sizeof *Q);
  if (!Q) return SFDOPT_ENOMEM;
  size_t q = 0;
  for (size_t i = 0; i < n; ++i) {
    size_t k = 0;
    while (k < m && F[i * m + k] < ref[k]) ++k;
    if (k == m) memcpy(Q + m * q++, F + i * m, m * sizeof *Q);
  }
  double v = 0.0;
  int st = hv_points(Q, q, m, ref, &v);
  /* finite coordinates far apart (+-1e308) overflow a difference or a
   * product: the scaled sum says whether the volume itself is finite */
  if (st == SFDOPT_OK && !isfinite(v)) st = hv_scaled(Q, q, m, ref, Q + nm, &v);
  free(Q);
  if (st == SFDOPT_OK) *hv = v;
  return st;
}
