/* SBX: K. Deb & R. B. Agrawal, "Simulated binary crossover for continuous
 * search space", Complex Systems 9 (1995) 115-148, eqs. (4)-(5); the bounded
 * spread of Deb's NSGA-II code (www.iitk.ac.in/kangal/codes.shtml,
 * crossover.c), where the density is cut at each bound and renormalised by
 * alpha = 2 - beta^-(eta+1).
 * Polynomial mutation: K. Deb & D. Deb, "Analysing mutation schemes for
 * real-parameter genetic algorithms", IJAISC 4(1) (2014) 1-28, eqs. (8)-(9)
 * (Deb's mutation.c). */
#include "nsga2_operators.h"

#include <math.h>
#include <string.h>

/* The bounded density's normaliser alpha = 2 - beta^-(eta+1), where beta
 * measures the room between the parent nearer a bound and that bound in
 * units of the parents' distance. Beyond big = 2^(54/(eta+1)) the power is
 * below 2^-54 and alpha rounds to 2 exactly, so the pow is skipped (the
 * usual case away from the bounds) without changing a bit. */
static double sbx_alpha(double beta, double eta, double big) {
  return beta > big ? 2.0 : 2.0 - pow(beta, -(eta + 1.0));
}

/* The spread factor for the uniform draw u (inverse of the truncated
 * cumulative distribution, Deb & Agrawal 1995, eq. (5)). */
static double sbx_betaq(double u, double alpha, double eta) {
  if (u <= 1.0 / alpha) return pow(u * alpha, 1.0 / (eta + 1.0));
  return pow(1.0 / (2.0 - u * alpha), 1.0 / (eta + 1.0));
}

static double clip(double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); }

void sfdopt_nsga2_sbx(sfdopt_rng *r, size_t n, const double *lo, const double *hi, double pc,
                      double eta, const double *p1, const double *p2, double *c1, double *c2) {
  memcpy(c1, p1, n * sizeof *c1);
  memcpy(c2, p2, n * sizeof *c2);
  if (!(sfdopt_rng_uniform(r) < pc)) return;
  const double big = pow(2.0, 54.0 / (eta + 1.0));
  for (size_t i = 0; i < n; ++i) {
    /* Only distinct parents in a non-degenerate box are crossed (1e-14 as
     * in Deb's code: beta below would overflow). */
    if (!(sfdopt_rng_uniform(r) < 0.5) || !(fabs(p1[i] - p2[i]) > 1e-14) || lo[i] == hi[i])
      continue;
    double y1 = fmin(p1[i], p2[i]), y2 = fmax(p1[i], p2[i]), d = y2 - y1;
    double u = sfdopt_rng_uniform(r);
    double a1 = sbx_alpha(1.0 + 2.0 * (y1 - lo[i]) / d, eta, big);
    double a2 = sbx_alpha(1.0 + 2.0 * (hi[i] - y2) / d, eta, big);
    double b1 = sbx_betaq(u, a1, eta), b2 = a2 == a1 ? b1 : sbx_betaq(u, a2, eta);
    double lower = clip(0.5 * ((y1 + y2) - b1 * d), lo[i], hi[i]);
    double upper = clip(0.5 * ((y1 + y2) + b2 * d), lo[i], hi[i]);
    if (sfdopt_rng_uniform(r) < 0.5) {
      c1[i] = lower;
      c2[i] = upper;
    } else {
      c1[i] = upper;
      c2[i] = lower;
    }
  }
}

void sfdopt_nsga2_mutate(sfdopt_rng *r, size_t n, const double *lo, const double *hi, double pm,
                         double eta, double *x) {
  const double p = 1.0 / (eta + 1.0);
  for (size_t i = 0; i < n; ++i) {
    if (!(sfdopt_rng_uniform(r) < pm) || lo[i] == hi[i]) continue;
    double span = hi[i] - lo[i], y = x[i];
    double d1 = (y - lo[i]) / span, d2 = (hi[i] - y) / span, u = sfdopt_rng_uniform(r), dq;
    /* Deb & Deb 2014, eq. (9): the perturbation's density is scaled so that
     * y + dq * span never leaves the box. */
    if (u < 0.5)
      dq = pow(2.0 * u + (1.0 - 2.0 * u) * pow(1.0 - d1, eta + 1.0), p) - 1.0;
    else
      dq = 1.0 - pow(2.0 * (1.0 - u) + 2.0 * (u - 0.5) * pow(1.0 - d2, eta + 1.0), p);
    x[i] = clip(y + dq * span, lo[i], hi[i]);
  }
}
