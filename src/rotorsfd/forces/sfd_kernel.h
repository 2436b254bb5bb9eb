/* Internal: the squeeze film damper's force (paper eqs. 13–14, docs/model.md
 * "Squeeze film damper"), written once: the short-bearing film's integrals
 * I1..I3 in closed form over the pi-film (one half of the film) or the full
 * film (both halves), and the force they give. The element's own call
 * (rsfd_sfd_force in sfd.c) and the right-hand side's damper pair
 * (pair_kernels.h) both run these bodies, on one damper or on two in the
 * lanes of a vector (core/simd2.h), so the force a simulation uses is this
 * file's, to the bit. sfd.c keeps the handle and the Gauss–Legendre
 * integrals, which the general path below is given as its half-film rule. */
#ifndef RSFD_SFD_KERNEL_H
#define RSFD_SFD_KERNEL_H

#include <math.h>

#include "core/mathconst.h"
#include "core/norm2.h"
#include "core/simd2.h"
#include "rotorsfd/status.h"

/* Below e = RSFD_SFD_EPS_LINEAR c a damper's force is its e -> 0 limit. */
#define RSFD_SFD_EPS_LINEAR 1e-12

/* What the force needs of a damper, kept by its handle. */
typedef struct rsfd_sfd_kernel {
  double c, rc, k; /* clearance, 1 / c, K = mu Rs L^3 / c^2 (eq. 14) */
  int halves;      /* 1: pi-film, 2: full film */
  int closed_pi;   /* the hot path applies: closed form and pi-film */
} rsfd_sfd_kernel;

/* g1 = psi - sin psi = int (1 - cos psi) and g2 = 3 psi / 2 - 2 sin psi +
 * sin psi cos psi / 2 = int (1 - cos psi)^2, from psi = 0 (sn, cs: sin and
 * cos psi). Both are tiny near psi = 0 (psi^3 / 6, psi^5 / 20), where their
 * direct forms cancel; for |psi| < 1 they are Taylor series (Horner in
 * psi^2; the last terms kept are below 1e-17 of the sums). */
static inline double rsfd_sfd_kernel_horner(const double *c, int n, double x) {
  double r = c[n - 1];
  for (int i = n - 2; i >= 0; --i) r = r * x + c[i];
  return r;
}

static inline double rsfd_sfd_kernel_g1(double psi, double sn) {
  static const double series[10] = {
      /* (-1)^(k+1) / (2k+1)!, k = 1..10 */
      1.0 / 6.0, -1.0 / 120.0, 1.0 / 5040.0, -1.0 / 362880.0, 1.0 / 39916800.0,
      -1.0 / 6227020800.0, 1.0 / 1307674368000.0, -1.0 / 355687428096000.0,
      1.0 / 121645100408832000.0, -1.0 / 51090942171709440000.0};
  if (fabs(psi) >= 1.0) return psi - sn;
  const double p2 = psi * psi;
  return psi * p2 * rsfd_sfd_kernel_horner(series, 10, p2);
}

static inline double rsfd_sfd_kernel_g2(double psi, double sn, double cs) {
  static const double series[11] = {
      /* (-1)^k (2^(2k-1) - 2) / (2k+1)!, k = 2..12 */
      6.0 / 120.0, -30.0 / 5040.0, 126.0 / 362880.0, -510.0 / 39916800.0,
      2046.0 / 6227020800.0, -8190.0 / 1307674368000.0, 32766.0 / 355687428096000.0,
      -131070.0 / 121645100408832000.0, 524286.0 / 51090942171709440000.0,
      -2097150.0 / 25852016738884976640000.0, 8388606.0 / 15511210043330985984000000.0};
  if (fabs(psi) >= 1.0) return 1.5 * psi - 2.0 * sn + 0.5 * sn * cs;
  const double p2 = psi * psi;
  return psi * p2 * p2 * rsfd_sfd_kernel_horner(series, 11, p2);
}

/* The length of the psi interval of [theta1, theta1 + pi]: the two atan2
 * terms of psi (below) differ by arg((1 - lam e^(i theta1)) / (1 + lam
 * e^(i theta1))) = -atan(2 lam sin theta1 / (1 - lam^2)), and 2 lam / (1 -
 * lam^2) = eps / beta; rb = 1 / beta. One atan per lane. */
static inline rsfd_lanes rsfd_sfd_kernel_dpsi(const int lanes, rsfd_lanes eps, rsfd_lanes st,
                                              rsfd_lanes rb) {
  const rsfd_lanes z = eps * st * rb;
  const double d0 = RSFD_PI + 2.0 * atan(rsfd_lanes_at(z, 0));
  if (lanes == 1) return rsfd_lanes_dup(d0);
  return rsfd_lanes_set(d0, RSFD_PI + 2.0 * atan(rsfd_lanes_at(z, 1)));
}

/* I1..I3 over [theta1, theta1 + pi] in closed form (Booker's integrals). The
 * substitution tan(psi/2) = sqrt((1-eps)/(1+eps)) tan(theta/2) — Kepler's
 * true-to-eccentric anomaly map — gives 1 + eps cos(theta) = beta^2 / (1 -
 * eps cos psi), beta = sqrt(1-eps^2), and turns the integrands into
 * trigonometric polynomials:
 *   I1 = beta^-5 int (cos psi - eps)^2,  I2 = beta^-4 int sin psi (cos psi - eps),
 *   I3 = beta^-3 int sin^2 psi,
 * with psi(theta) = theta - 2 atan2(lam sin theta, 1 + lam cos theta), lam =
 * eps / (1 + beta), continuous in theta (no branch bookkeeping). With
 * v = 1 - cos psi, cos psi - eps = (1 - eps) - v, so
 *   int (cos psi - eps)^2 = (1-eps)^2 dpsi - 2 (1-eps) dg1 + dg2,
 *   int sin^2 psi = 2 dg1 - dg2,
 * which stay accurate when the pressure zone covers the thick film at eps
 * near 1 (there cos psi ~ 1 ~ eps and the plain expansion in cos psi loses
 * 1/(1-eps)^2 to cancellation), and as eps -> 0.
 *
 * ct, st: cos and sin of theta1 (the other end has -ct, -st); beta, its
 * reciprocal rb and dpsi (rsfd_sfd_kernel_dpsi) given. REGULAR, a constant:
 * 1 for the hot path's lanes, known to have eps < 0.9 and a wide interval,
 * where 1 -+ cos theta1 are taken directly (their rounding, 1e-16 absolute,
 * stays below 1e-15 of ua, ub >= 1 - eps) and one division gives both 1 / ua
 * and 1 / ub; 0 for any eps < 1 and theta1, one lane only. */
static inline void rsfd_sfd_kernel_half(const int regular, rsfd_lanes eps, rsfd_lanes ct,
                                        rsfd_lanes st, rsfd_lanes beta, rsfd_lanes rb,
                                        rsfd_lanes dpsi, rsfd_lanes Ik[3]) {
  const rsfd_lanes one = rsfd_lanes_dup(1.0), zero = rsfd_lanes_dup(0.0), ome = one - eps;
  rsfd_lanes omca, omcb, rua, rub, rab;
  if (regular) {
    omca = one - ct;
    omcb = one + ct;
  } else { /* 1 - cos theta at both ends, without cancellation */
    omca = rsfd_lanes_select(ct <= zero, one - ct, st * st / (one + ct));
    omcb = rsfd_lanes_select(ct >= zero, one + ct, st * st / (one - ct));
  }
  /* 1 + eps cos theta at both ends (h / c, down to 1 - eps at the minimum
   * film) as sums of positive terms: 1 + eps ct = (1 - eps) + eps (1 + ct) */
  const rsfd_lanes ua = ome + eps * omcb, ub = ome + eps * omca;
  if (regular) {
    rab = one / (ua * ub);
    rua = ub * rab;
    rub = ua * rab;
  } else {
    rua = one / ua;
    rub = one / ub;
    rab = rua * rub;
  }
  const rsfd_lanes va = ome * omca * rua, vb = ome * omcb * rub; /* 1 - cos psi at the ends */
  const rsfd_lanes sa = beta * st * rua, sb = -beta * st * rub;  /* sin psi */
  rsfd_lanes dg1, dg2;
  if (regular || rsfd_lanes_at(dpsi, 0) >= 2.0) {
    /* a wide interval: g1 and g2 grow by at least 0.9 and 0.3 over it, so
     * their direct forms lose nothing to cancellation and the end points'
     * psi themselves are not needed */
    dg1 = dpsi - (sb - sa);
    dg2 = 1.5 * dpsi - 2.0 * (sb - sa) + 0.5 * (sb * (one - vb) - sa * (one - va));
  } else {
    /* a narrow interval (eps > 0.55 only): the end points, and the series
     * near psi = 0 */
    const double e = rsfd_lanes_at(eps, 0), c = rsfd_lanes_at(ct, 0), s = rsfd_lanes_at(st, 0);
    const double lam = e / (1.0 + rsfd_lanes_at(beta, 0));
    const double psia = atan2(s, c) - 2.0 * atan2(lam * s, 1.0 + lam * c);
    const double psib = psia + rsfd_lanes_at(dpsi, 0);
    const double a = rsfd_lanes_at(sa, 0), b = rsfd_lanes_at(sb, 0);
    const double ca = 1.0 - rsfd_lanes_at(va, 0), cb = 1.0 - rsfd_lanes_at(vb, 0);
    dg1 = rsfd_lanes_dup(rsfd_sfd_kernel_g1(psib, b) - rsfd_sfd_kernel_g1(psia, a));
    dg2 = rsfd_lanes_dup(rsfd_sfd_kernel_g2(psib, b, cb) - rsfd_sfd_kernel_g2(psia, a, ca));
  }
  const rsfd_lanes rb3 = rb * rb * rb;
  Ik[0] = (ome * ome * dpsi - 2.0 * ome * dg1 + dg2) * (rb3 * rb * rb);
  /* I2 integrates in closed form in theta directly: with u = 1 + eps cos,
   * sin cos / u^3 = -(u^-2 - u^-3) du / eps^2, which between theta1 and
   * theta1 + pi simplifies to -2 eps cos^3 theta1 / (ua ub)^2 */
  Ik[1] = -2.0 * eps * ct * ct * ct * (rab * rab);
  Ik[2] = (2.0 * dg1 - dg2) * rb3;
}

/* rsfd_sfd_kernel_half for one lane, any eps in [0, 1) and theta1: the
 * closed-form rule of the general path (rsfd_sfd_half_rule's signature). */
static inline void rsfd_sfd_kernel_closed_half(const void *unused, double eps, double ct,
                                               double st, double Ik[3]) {
  (void)unused;
  const rsfd_lanes one = rsfd_lanes_dup(1.0), e = rsfd_lanes_dup(eps);
  const rsfd_lanes c = rsfd_lanes_dup(ct), s = rsfd_lanes_dup(st);
  const rsfd_lanes beta = rsfd_lanes_sqrt((one - e) * (one + e)), rb = one / beta;
  rsfd_lanes J[3];
  rsfd_sfd_kernel_half(0, e, c, s, beta, rb, rsfd_sfd_kernel_dpsi(1, e, s, rb), J);
  for (int j = 0; j < 3; ++j) Ik[j] = rsfd_lanes_at(J[j], 0);
}

/* Eq. 13's force from the integrals, for the journal at (x, y) moving at v:
 * rad = e . v, tng = e x v, re = 1 / e, rc = 1 / c, so that epsdot = rad /
 * (c e) and epsOmega = tng / (c e); (Fr, Ft) turned to (Fx, Fy) by e's
 * direction. */
static inline void rsfd_sfd_kernel_film_force(rsfd_lanes k, rsfd_lanes rc, rsfd_lanes re,
                                              rsfd_lanes x, rsfd_lanes y, rsfd_lanes rad,
                                              rsfd_lanes tng, const rsfd_lanes Ik[3],
                                              rsfd_lanes *fx, rsfd_lanes *fy) {
  const rsfd_lanes epsdot = rad * re * rc, epsomega = tng * re * rc;
  const rsfd_lanes fr = -k * (epsdot * Ik[0] + epsomega * Ik[1]);
  const rsfd_lanes ft = -k * (epsdot * Ik[1] + epsomega * Ik[2]);
  *fx = (x * fr - y * ft) * re;
  *fy = (y * fr + x * ft) * re;
}

/* The hot path — closed form, pi-film, a regular state — for LANES dampers
 * (1 or 2, a constant) in the lanes of x, y, vx, vy, arranged for the
 * divider: three square roots and two divisions per damper instead of three
 * and six.
 *   e = sqrt(e^2), |e||v| = sqrt(e^2 |v|^2), beta = sqrt(1 - e^2 / c^2), and
 *   one reciprocal D = 1 / (e |e||v| beta) gives 1 / e, 1 / (|e||v|) and
 *   1 / beta by multiplications; theta1's direction is (-epsOmega, epsdot) /
 *   |(epsdot, epsOmega)|, and |(epsdot, epsOmega)| = |v| / c (Lagrange's
 *   identity).
 * A lane is regular when closed_pi[l], 1e-12 < eps < 0.9, v != 0, the
 * squares are far from over/underflow and the pressure zone is wide
 * (dpsi >= 2); ok[l] says whether lane l was (its force is then lane l of
 * *fx, *fy); the others take the general path. Returns whether any was. */
static inline int rsfd_sfd_kernel_hot(const int lanes, rsfd_lanes rc, rsfd_lanes k,
                                      const int closed_pi[], rsfd_lanes x, rsfd_lanes y,
                                      rsfd_lanes vx, rsfd_lanes vy, rsfd_lanes *fx,
                                      rsfd_lanes *fy, int ok[]) {
  typedef rsfd_lanes V;
  *fx = *fy = rsfd_lanes_dup(0.0); /* lanes not ok: defined, unused */
  if (lanes == 1 && !closed_pi[0]) return ok[0] = 0; /* spared the square roots and atan */
  const V e2 = x * x + y * y, v2 = vx * vx + vy * vy, eps2 = e2 * rc * rc, ev2 = e2 * v2;
  const rsfd_lanes_mask reg =
      (eps2 < rsfd_lanes_dup(0.81)) &
      (eps2 > rsfd_lanes_dup(1.01 * RSFD_SFD_EPS_LINEAR * RSFD_SFD_EPS_LINEAR)) &
      (ev2 > rsfd_lanes_dup(1e-300)) & (ev2 < rsfd_lanes_dup(1e300));
  const V one = rsfd_lanes_dup(1.0);
  const V beta = rsfd_lanes_sqrt(one - rsfd_lanes_and(reg, eps2));
  const V e = rsfd_lanes_sqrt(e2), ev = rsfd_lanes_sqrt(ev2);
  const V D = one / (e * ev * beta);
  const V re = ev * beta * D, rr = e * beta * D, rb = e * ev * D;
  const V eps = e * rc, rad = x * vx + y * vy, tng = x * vy - y * vx;
  const V ct = -tng * rr, st = rad * rr;
  const V dpsi = rsfd_sfd_kernel_dpsi(lanes, eps, st, rb);
  const rsfd_lanes_mask wide = dpsi >= rsfd_lanes_dup(2.0);
  int any = 0;
  for (int l = 0; l < lanes; ++l)
    any |= ok[l] = closed_pi[l] & rsfd_lanes_mask_at(reg, l) & rsfd_lanes_mask_at(wide, l);
  if (!any) return 0;
  V Ik[3];
  rsfd_sfd_kernel_half(1, eps, ct, st, beta, rb, dpsi, Ik);
  rsfd_sfd_kernel_film_force(k, rc, re, x, y, rad, tng, Ik, fx, fy);
  return 1;
}

/* I1..I3 over [theta1, theta1 + pi] by some rule (ctx its data). */
typedef void rsfd_sfd_half_rule(const void *ctx, double eps, double ct, double st, double Ik[3]);

/* The film's integrals: the pi-film's half, or for the full film that half
 * plus the other one, starting at theta1 + pi. */
static inline void rsfd_sfd_kernel_film(int halves, rsfd_sfd_half_rule *half, const void *ctx,
                                        double eps, double ct, double st, double Ik[3]) {
  half(ctx, eps, ct, st, Ik);
  if (halves == 2) {
    double J[3];
    half(ctx, eps, -ct, -st, J);
    for (int j = 0; j < 3; ++j) Ik[j] += J[j];
  }
}

/* The general path, one damper: every film, any rule for the integrals
 * (half, ctx), and the limits. RSFD_ETOUCH for e >= c; inputs are assumed
 * finite. */
static inline int rsfd_sfd_kernel_general(const rsfd_sfd_kernel *p, rsfd_sfd_half_rule *half,
                                          const void *ctx, double x, double y, double vx,
                                          double vy, double f[2]) {
  const double c = p->c, k = p->k;
  const double e2 = x * x + y * y;
  const double e = rsfd_norm2(x, y, e2);
  if (e >= c) return RSFD_ETOUCH;
  if (e < RSFD_SFD_EPS_LINEAR * c) {
    /* I1 = I3 = pi/2 (pi-film) or pi (full film), I2 = 0: a linear damper */
    const double d = (p->halves == 2 ? RSFD_PI : 0.5 * RSFD_PI) * k / c;
    f[0] = -d * vx;
    f[1] = -d * vy;
    return RSFD_OK;
  }
  const double re = 1.0 / e, eps = e * p->rc;
  /* theta1 = pi - atan2(epsdot, epsOmega), by its cosine and sine as in the
   * hot path, the norm |v| by its own square root */
  const double rad = x * vx + y * vy, tng = x * vy - y * vx;
  const double v2 = vx * vx + vy * vy;
  const double vn = rsfd_norm2(vx, vy, v2);
  double Ik[3];
  if (vn > 0) {
    const double rr = re / vn;
    rsfd_sfd_kernel_film(p->halves, half, ctx, eps, -tng * rr, rad * rr, Ik);
  } else {
    /* at rest theta1 = pi, and the force is zero whatever the integrals */
    rsfd_sfd_kernel_film(p->halves, half, ctx, eps, -1.0, 0.0, Ik);
  }
  const rsfd_lanes J[3] = {rsfd_lanes_dup(Ik[0]), rsfd_lanes_dup(Ik[1]), rsfd_lanes_dup(Ik[2])};
  rsfd_lanes fx, fy;
  rsfd_sfd_kernel_film_force(rsfd_lanes_dup(k), rsfd_lanes_dup(p->rc), rsfd_lanes_dup(re),
                             rsfd_lanes_dup(x), rsfd_lanes_dup(y), rsfd_lanes_dup(rad),
                             rsfd_lanes_dup(tng), J, &fx, &fy);
  f[0] = rsfd_lanes_at(fx, 0);
  f[1] = rsfd_lanes_at(fy, 0);
  return RSFD_OK;
}

#endif /* RSFD_SFD_KERNEL_H */
