/* The infill criteria as closed forms of a predicted mean and standard
 * deviation: expected improvement (Jones, Schonlau & Welch 1998, eq. 15),
 * the lower confidence bound (Cox & John 1997), and the two-objective
 * expected hypervolume improvement (Emmerich, Giannakoglou & Naujoks 2006;
 * the strip decomposition of Yang et al. 2019), docs/sfdopt-infill.md. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "infill_internal.h"
#include "rotorsfd/sfdopt/pareto.h"

#define INV_SQRT_2PI 0.39894228040143267794

static double npdf(double z) { return INV_SQRT_2PI * exp(-0.5 * z * z); }
static double ncdf(double z) { return 0.5 * erfc(-z / sqrt(2.0)); }

/* phi(z) + z Phi(z) = E[(z - N(0,1))^+]. For z < -5 the two terms cancel
 * (their sum is ~phi(z) / z^2), so there Phi(z) = phi(z) M(t), t = -z, with
 * Laplace's continued fraction M(t) = 1 / (t + 1 / (t + 2 / (t + ...))):
 * writing M = 1 / (t + 1 / C), C = t + 2 / (t + 3 / ...), the sum is
 * phi(z) (1 - t M) = phi(z) / (1 + t C), free of cancellation. 60 terms
 * reach full precision for t >= 5. */
static double tail_fraction(double t) {
  double c = t;
  for (int k = 60; k >= 2; --k) c = t + k / c;
  return c;
}

static double ei_unit(double z) {
  if (z >= -5.0) return npdf(z) + z * ncdf(z);
  return npdf(z) / (1.0 - z * tail_fraction(-z));
}

/* Phi(z), by the same continued fraction below -5 (more accurate there than
 * erfc's last digits). */
static double ncdf_tail(double z) {
  if (z >= -5.0) return ncdf(z);
  const double t = -z;
  return npdf(z) / (t + 1.0 / tail_fraction(t));
}

int sfdopt_infill_expected_improvement(double mu, double sigma, double f_min, double *ei,
                                       double *dei_dmu, double *dei_dsigma) {
  if (!ei || !isfinite(mu) || !isfinite(sigma) || !isfinite(f_min) || sigma < 0.0)
    return SFDOPT_EINVAL;
  const double g = f_min - mu;
  double v, dmu, dsig;
  if (sigma == 0.0) {
    v = g > 0.0 ? g : 0.0;
    dmu = g > 0.0 ? -1.0 : 0.0;
    dsig = g == 0.0 ? INV_SQRT_2PI : 0.0;
  } else {
    const double z = g / sigma;
    if (!isfinite(z)) { /* sigma subnormal: the sigma = 0 limit */
      v = g > 0.0 ? g : 0.0;
      dmu = g > 0.0 ? -1.0 : 0.0;
      dsig = 0.0;
    } else {
      /* z >= 0: phi(z) + z Phi(z) = z + (phi(-z) - z Phi(-z)), so EI = g plus a
       * non-negative term, never below g by rounding */
      v = z >= 0.0 ? g + sigma * ei_unit(-z) : sigma * ei_unit(z);
      dmu = -ncdf_tail(z);
      dsig = npdf(z);
    }
  }
  if (!isfinite(v)) return SFDOPT_EINVAL; /* f_min - mu overflowed */
  *ei = v;
  if (dei_dmu) *dei_dmu = dmu;
  if (dei_dsigma) *dei_dsigma = dsig;
  return SFDOPT_OK;
}

int sfdopt_infill_lower_confidence_bound(double mu, double sigma, double kappa, double *lcb) {
  if (!lcb || !isfinite(mu) || !isfinite(sigma) || !isfinite(kappa) || sigma < 0.0 ||
      kappa < 0.0)
    return SFDOPT_EINVAL;
  const double v = mu - kappa * sigma;
  if (!isfinite(v)) return SFDOPT_EINVAL;
  *lcb = v;
  return SFDOPT_OK;
}

/* E[(a - Y)^+] = integral of P(Y <= s) ds over (-inf, a], Y ~ N(mu, sigma^2). */
static double partial_mean(double a, double mu, double sigma) {
  if (sigma == 0.0) return a > mu ? a - mu : 0.0;
  return sigma * ei_unit((a - mu) / sigma);
}

static int by_first(const void *pa, const void *pb) {
  const double *a = pa, *b = pb;
  return a[0] < b[0] ? -1 : a[0] > b[0] ? 1 : (a[1] < b[1] ? -1 : a[1] > b[1] ? 1 : 0);
}

/* EHVI = integral over the region below ref that no point of F dominates of
 * P(Y1 <= z1) P(Y2 <= z2) dz (the improvement is the measure of that region
 * dominated by Y; Fubini and independence). With the front sorted by the
 * first objective, p_1 .. p_k, that region is the strips z1 in (p_i1,
 * p_(i+1)1] below z2 = p_i2 (p_0 = (-inf, ref2), p_(k+1)1 = ref1), and the
 * integral of each strip factors into E[(b - Y1)^+] - E[(a - Y1)^+] times
 * E[(p_i2 - Y2)^+]. */
int sfdopt_infill_ehvi_2d(const double mu[2], const double sigma[2], const double *F,
                          size_t n, const double ref[2], double *ehvi) {
  if (!mu || !sigma || !ref || !ehvi || (n > 0 && !F)) return SFDOPT_EINVAL;
  for (int k = 0; k < 2; ++k)
    if (!isfinite(mu[k]) || !isfinite(sigma[k]) || sigma[k] < 0.0 || !isfinite(ref[k]))
      return SFDOPT_EINVAL;
  if (n > 0 && sfdopt_first_nonfinite(F, 2 * n) < 2 * n) return SFDOPT_EINVAL;
  double *P = NULL;
  size_t k = 0;
  if (n > 0) {
    size_t bytes = sfdopt_bytes(n, 2, sizeof(double));
    if (bytes == 0 || !(P = malloc(bytes))) return SFDOPT_ENOMEM;
    for (size_t i = 0; i < n; ++i)
      if (F[2 * i] < ref[0] && F[2 * i + 1] < ref[1]) {
        P[2 * k] = F[2 * i];
        P[2 * k + 1] = F[2 * i + 1];
        ++k;
      }
    qsort(P, k, 2 * sizeof(double), by_first);
    /* keep the staircase: each kept point strictly below the last in f2 */
    size_t w = 0;
    for (size_t i = 0; i < k; ++i)
      if (w == 0 || P[2 * i + 1] < P[2 * (w - 1) + 1]) {
        P[2 * w] = P[2 * i];
        P[2 * w + 1] = P[2 * i + 1];
        ++w;
      }
    k = w;
  }
  double sum = 0.0, left = 0.0, upper = ref[1];
  for (size_t i = 0; i <= k; ++i) {
    const double right_edge = i < k ? P[2 * i] : ref[0];
    const double right = partial_mean(right_edge, mu[0], sigma[0]);
    sum += (right - left) * partial_mean(upper, mu[1], sigma[1]);
    left = right;
    if (i < k) upper = P[2 * i + 1];
  }
  free(P);
  if (!isfinite(sum)) return SFDOPT_ENONFINITE;
  *ehvi = sum > 0.0 ? sum : 0.0;
  return SFDOPT_OK;
}
