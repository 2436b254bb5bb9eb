/* Short-bearing pi-film squeeze film damper, paper eqs. 13–14. */
#include "rotorsfd/sfd.h"

#include <float.h>
#include <gsl/gsl_integration.h>
#include <math.h>
#include <stdlib.h>

#include "kernels.h"
#include "core/mathconst.h"
#include "core/param_access.h"
#include "core/param_table.h"
#include "rotorsfd/status.h"

#define NPARAM 8
#define MAX_ORDER 1024
/* Below e = EPS_LINEAR * c the force is the e -> 0 limit (MODEL.md). */
#define EPS_LINEAR RSFD_SFD_EPS_LINEAR

struct rsfd_sfd {
  double v[NPARAM + 1];
  int order;          /* Gauss–Legendre points per panel */
  double *gl_x, *gl_w; /* nodes and weights on [-1, 1], order each */
  /* derived, kept by update_derived(): K = mu Rs L^3 / c^2 (eq. 14), 1 / c,
   * and whether the hot path (closed form, pi-film) applies */
  double k, rc;
  int closed_pi;
  char msg[RSFD_ERRMSG_LEN];
};

static const rsfd_param_spec SPEC[NPARAM] = {
    {RSFD_SFD_RADIUS, "RSFD_SFD_RADIUS", "damper radius Rs (m)", DBL_MIN, DBL_MAX, 0},
    {RSFD_SFD_LENGTH, "RSFD_SFD_LENGTH", "damper length L (m)", DBL_MIN, DBL_MAX, 0},
    {RSFD_SFD_CLEARANCE, "RSFD_SFD_CLEARANCE", "radial clearance c (m)", DBL_MIN, DBL_MAX, 0},
    {RSFD_SFD_VISCOSITY, "RSFD_SFD_VISCOSITY", "oil viscosity mu_s (Pa s)", DBL_MIN, DBL_MAX, 0},
    {RSFD_SFD_METHOD, "RSFD_SFD_METHOD", "integration method (0 closed form, 1 Gauss-Legendre)", 0, 1, 1},
    {RSFD_SFD_QUAD_ORDER, "RSFD_SFD_QUAD_ORDER", "Gauss-Legendre points per panel", 1, MAX_ORDER, 1},
    {RSFD_SFD_QUAD_SPLIT, "RSFD_SFD_QUAD_SPLIT", "split at the minimum film (0 or 1)", 0, 1, 1},
    {RSFD_SFD_FILM, "RSFD_SFD_FILM", "film extent (0 pi-film, 1 full 2 pi film)", 0, 1, 1},
};

const rsfd_param_spec *rsfd_sfd_param_specs(size_t *n) {
  *n = NPARAM;
  return SPEC;
}

/* Tabulate the n-point rule on [-1, 1] from GSL's tables. n is already
 * validated, so GSL's error handler can only be reached by its own
 * allocation failing. */
static int tabulate_rule(int n, double **xo, double **wo) {
  double *x = malloc((size_t)n * sizeof *x), *w = malloc((size_t)n * sizeof *w);
  gsl_integration_glfixed_table *t = gsl_integration_glfixed_table_alloc((size_t)n);
  if (!x || !w || !t) {
    free(x);
    free(w);
    if (t) gsl_integration_glfixed_table_free(t);
    return RSFD_ENOMEM;
  }
  for (int i = 0; i < n; ++i) gsl_integration_glfixed_point(-1.0, 1.0, (size_t)i, &x[i], &w[i], t);
  gsl_integration_glfixed_table_free(t);
  *xo = x;
  *wo = w;
  return RSFD_OK;
}

static int set_order(rsfd_sfd *s, int n) {
  double *x, *w;
  int rc = tabulate_rule(n, &x, &w);
  if (rc != RSFD_OK) {
    rsfd_errmsg_set(s->msg, "rsfd_sfd_set: out of memory tabulating a %d-point rule", n);
    return rc;
  }
  free(s->gl_x);
  free(s->gl_w);
  s->gl_x = x;
  s->gl_w = w;
  s->order = n;
  s->v[RSFD_SFD_QUAD_ORDER] = n;
  return RSFD_OK;
}

static void update_derived(rsfd_sfd *s) {
  const double c = s->v[RSFD_SFD_CLEARANCE], l = s->v[RSFD_SFD_LENGTH];
  s->k = s->v[RSFD_SFD_VISCOSITY] * s->v[RSFD_SFD_RADIUS] * l * l * l / (c * c);
  s->rc = 1.0 / c;
  s->closed_pi = s->v[RSFD_SFD_METHOD] == RSFD_SFD_CLOSED_FORM &&
                 s->v[RSFD_SFD_FILM] == RSFD_SFD_PI_FILM;
}

int rsfd_sfd_create(rsfd_sfd **out) {
  if (!out) return RSFD_EINVAL;
  rsfd_sfd *s = calloc(1, sizeof *s);
  *out = NULL;
  if (!s) return RSFD_ENOMEM;
  s->v[RSFD_SFD_RADIUS] = 0.03;
  s->v[RSFD_SFD_LENGTH] = 0.011;
  s->v[RSFD_SFD_CLEARANCE] = 8e-5;
  s->v[RSFD_SFD_VISCOSITY] = 0.02;
  s->v[RSFD_SFD_METHOD] = RSFD_SFD_CLOSED_FORM;
  s->v[RSFD_SFD_QUAD_SPLIT] = 1;
  if (set_order(s, 16) != RSFD_OK) {
    free(s);
    return RSFD_ENOMEM;
  }
  s->msg[0] = '\0';
  update_derived(s);
  *out = s;
  return RSFD_OK;
}

void rsfd_sfd_destroy(rsfd_sfd *s) {
  if (!s) return;
  free(s->gl_x);
  free(s->gl_w);
  free(s);
}

int rsfd_sfd_clone(const rsfd_sfd *s, rsfd_sfd **out) {
  if (!out) return RSFD_EINVAL;
  *out = NULL;
  if (!s) return RSFD_EINVAL;
  rsfd_sfd *c = rsfd_memdup(s, sizeof *c);
  if (!c) return RSFD_ENOMEM;
  c->gl_x = rsfd_memdup(s->gl_x, (size_t)s->order * sizeof *c->gl_x);
  c->gl_w = rsfd_memdup(s->gl_w, (size_t)s->order * sizeof *c->gl_w);
  if (!c->gl_x || !c->gl_w) {
    rsfd_sfd_destroy(c);
    return RSFD_ENOMEM;
  }
  *out = c;
  return RSFD_OK;
}

int rsfd_sfd_set(rsfd_sfd *s, rsfd_sfd_param p, double value) {
  if (!s) return RSFD_EINVAL;
  int rc = rsfd_param_check(rsfd_param_find(SPEC, NPARAM, (int)p), (int)p, value,
                            "rsfd_sfd_set", s->msg);
  if (rc != RSFD_OK) return rc;
  if (p == RSFD_SFD_QUAD_ORDER) return value == s->order ? RSFD_OK : set_order(s, (int)value);
  s->v[p] = value;
  update_derived(s);
  return RSFD_OK;
}

int rsfd_sfd_get(const rsfd_sfd *s, rsfd_sfd_param p, double *value) {
  if (!s) return RSFD_EINVAL;
  return rsfd_param_load(SPEC, NPARAM, s->v, (int)p, value);
}

int rsfd_sfd_param_bounds(rsfd_sfd_param p, double *lo, double *hi) {
  return rsfd_param_bounds(SPEC, NPARAM, (int)p, lo, hi);
}

const char *rsfd_sfd_errmsg(const rsfd_sfd *s) { return s ? s->msg : ""; }

/* g1 = psi - sin psi = int (1 - cos psi) and g2 = 3 psi / 2 - 2 sin psi +
 * sin psi cos psi / 2 = int (1 - cos psi)^2, from psi = 0. Both are tiny near
 * psi = 0 (psi^3 / 6, psi^5 / 20), where their direct forms cancel; for
 * |psi| < 1 they are Taylor series (Horner in psi^2; the last terms kept are
 * below 1e-17 of the sums). */
static const double G1_SERIES[10] = {
    /* (-1)^(k+1) / (2k+1)!, k = 1..10 */
    1.0 / 6.0, -1.0 / 120.0, 1.0 / 5040.0, -1.0 / 362880.0, 1.0 / 39916800.0,
    -1.0 / 6227020800.0, 1.0 / 1307674368000.0, -1.0 / 355687428096000.0,
    1.0 / 121645100408832000.0, -1.0 / 51090942171709440000.0};
static const double G2_SERIES[11] = {
    /* (-1)^k (2^(2k-1) - 2) / (2k+1)!, k = 2..12 */
    6.0 / 120.0, -30.0 / 5040.0, 126.0 / 362880.0, -510.0 / 39916800.0,
    2046.0 / 6227020800.0, -8190.0 / 1307674368000.0, 32766.0 / 355687428096000.0,
    -131070.0 / 121645100408832000.0, 524286.0 / 51090942171709440000.0,
    -2097150.0 / 25852016738884976640000.0, 8388606.0 / 15511210043330985984000000.0};

static double horner(const double *c, int n, double x) {
  double r = c[n - 1];
  for (int i = n - 2; i >= 0; --i) r = r * x + c[i];
  return r;
}

static double g1(double psi, double sn) {
  if (fabs(psi) >= 1.0) return psi - sn;
  const double p2 = psi * psi;
  return psi * p2 * horner(G1_SERIES, 10, p2);
}

static double g2(double psi, double sn, double cs) {
  if (fabs(psi) >= 1.0) return 1.5 * psi - 2.0 * sn + 0.5 * sn * cs;
  const double p2 = psi * psi;
  return psi * p2 * p2 * horner(G2_SERIES, 11, p2);
}

/* Closed form (Booker's integrals). The substitution tan(psi/2) =
 * sqrt((1-eps)/(1+eps)) tan(theta/2) — Kepler's true-to-eccentric anomaly map —
 * gives 1 + eps cos(theta) = beta^2 / (1 - eps cos psi), beta = sqrt(1-eps^2),
 * and turns the integrands into trigonometric polynomials:
 *   I1 = beta^-5 int (cos psi - eps)^2,  I2 = beta^-4 int sin psi (cos psi - eps),
 *   I3 = beta^-3 int sin^2 psi,
 * with psi(theta) = theta - 2 atan2(lam sin theta, 1 + lam cos theta), lam =
 * eps / (1 + beta), continuous in theta (no branch bookkeeping). With
 * v = 1 - cos psi, cos psi - eps = (1 - eps) - v, so
 *   int (cos psi - eps)^2 = (1-eps)^2 dpsi - 2 (1-eps) dg1 + dg2,
 *   int sin^2 psi = 2 dg1 - dg2,
 * which stay accurate when the pressure zone covers the thick film at eps
 * near 1 (there cos psi ~ 1 ~ eps and the plain expansion in cos psi loses
 * 1/(1-eps)^2 to cancellation), and as eps -> 0. */
static void integrals_closed(double eps, double ct, double st, double I[3]) {
  /* ct, st: cos and sin of theta1; the other end theta1 + pi has -ct, -st */
  const double beta = sqrt((1.0 - eps) * (1.0 + eps)), ome = 1.0 - eps;
  /* 1 - cos theta at both ends, without cancellation */
  const double omca = ct <= 0 ? 1.0 - ct : st * st / (1.0 + ct);
  const double omcb = ct >= 0 ? 1.0 + ct : st * st / (1.0 - ct);
  /* 1 + eps cos theta at both ends (h / c, down to 1 - eps at the minimum
   * film) as sums of positive terms: 1 + eps ct = (1 - eps) + eps (1 + ct) */
  const double ua = ome + eps * omcb, ub = ome + eps * omca;
  const double rua = 1.0 / ua, rub = 1.0 / ub;
  const double va = ome * omca * rua, vb = ome * omcb * rub; /* 1 - cos psi at the ends */
  const double sa = beta * st * rua, sb = -beta * st * rub;  /* sin psi */
  /* psi_b - psi_a in one atan: the two atan2 terms of psi differ by
   * arg((1 - lam e^(i theta1)) / (1 + lam e^(i theta1))) =
   * -atan(2 lam sin theta1 / (1 - lam^2)), and 2 lam / (1 - lam^2) = eps / beta */
  const double rb = 1.0 / beta;
  const double dpsi = RSFD_PI + 2.0 * atan(eps * st * rb);
  double dg1, dg2;
  if (dpsi >= 2.0) {
    /* a wide interval: g1 and g2 grow by at least 0.9 and 0.3 over it, so
     * their direct forms lose nothing to cancellation and the end points'
     * psi themselves are not needed */
    dg1 = dpsi - (sb - sa);
    dg2 = 1.5 * dpsi - 2.0 * (sb - sa) + 0.5 * (sb * (1.0 - vb) - sa * (1.0 - va));
  } else {
    /* a narrow interval (eps > 0.55 only): the end points, and the series
     * near psi = 0 */
    const double lam = eps / (1.0 + beta);
    const double tha = atan2(st, ct);
    const double psia = tha - 2.0 * atan2(lam * st, 1.0 + lam * ct);
    const double psib = psia + dpsi;
    dg1 = g1(psib, sb) - g1(psia, sa);
    dg2 = g2(psib, sb, 1.0 - vb) - g2(psia, sa, 1.0 - va);
  }
  const double rb3 = rb * rb * rb;
  I[0] = (ome * ome * dpsi - 2.0 * ome * dg1 + dg2) * (rb3 * rb * rb);
  /* I2 integrates in closed form in theta directly: with u = 1 + eps cos,
   * sin cos / u^3 = -(u^-2 - u^-3) du / eps^2, which between theta1 and
   * theta1 + pi simplifies to -2 eps cos^3 theta1 / (ua ub)^2 */
  const double ruab = rua * rub;
  I[1] = -2.0 * eps * ct * ct * ct * (ruab * ruab);
  I[2] = (2.0 * dg1 - dg2) * rb3;
}

static void gl_panel(const rsfd_sfd *s, double eps, double a, double b, double I[3]) {
  const double h = 0.5 * (b - a), m = 0.5 * (a + b);
  for (int i = 0; i < s->order; ++i) {
    double th = m + h * s->gl_x[i], c = cos(th), sn = sin(th);
    double u = 1.0 + eps * c, w = h * s->gl_w[i] / (u * u * u);
    I[0] += w * c * c;
    I[1] += w * sn * c;
    I[2] += w * sn * sn;
  }
}

static void integrals_quadrature(const rsfd_sfd *s, double eps, double theta1, double I[3]) {
  I[0] = I[1] = I[2] = 0.0;
  const double end = theta1 + RSFD_PI;
  /* the minimum film theta = pi (mod 2 pi) nearest above theta1 */
  const double peak = RSFD_PI + RSFD_TWO_PI * ceil((theta1 - RSFD_PI) / RSFD_TWO_PI);
  if (s->v[RSFD_SFD_QUAD_SPLIT] != 0 && peak > theta1 && peak < end) {
    gl_panel(s, eps, theta1, peak, I);
    gl_panel(s, eps, peak, end, I);
  } else {
    gl_panel(s, eps, theta1, end, I);
  }
}

/* I1..I3 over [theta1, theta1 + pi] by the handle's method, for theta1 given
 * by its cosine and sine (the force call has them without trigonometry;
 * quadrature needs the angle, and the integrals are 2 pi-periodic in theta1,
 * so atan2's branch is as good as any). */
static void half_film(const rsfd_sfd *s, double eps, double ct, double st, double I[3]) {
  if (s->v[RSFD_SFD_METHOD] == RSFD_SFD_CLOSED_FORM)
    integrals_closed(eps, ct, st, I);
  else
    integrals_quadrature(s, eps, atan2(st, ct), I);
}

/* The film's integrals: the pi-film's half, or for the full film that half
 * plus the other one, starting at theta1 + pi. */
static void integrals(const rsfd_sfd *s, double eps, double ct, double st, double I[3]) {
  half_film(s, eps, ct, st, I);
  if (s->v[RSFD_SFD_FILM] == RSFD_SFD_FULL_FILM) {
    double J[3];
    half_film(s, eps, -ct, -st, J);
    for (int j = 0; j < 3; ++j) I[j] += J[j];
  }
}

/* The status for an eccentricity ratio argument (finite already checked). */
static int eps_status(double eps) {
  return eps < 0 ? RSFD_EINVAL : eps >= 1 ? RSFD_ETOUCH : RSFD_OK;
}

int rsfd_sfd_integrals(const rsfd_sfd *s, double eps, double theta1, double I[3]) {
  if (!s || !I) return RSFD_EINVAL;
  if (!isfinite(eps) || !isfinite(theta1)) return RSFD_ENONFINITE;
  int rc = eps_status(eps);
  if (rc == RSFD_OK) integrals(s, eps, cos(theta1), sin(theta1), I);
  return rc;
}

/* The hot path — closed form, pi-film, a regular state — for up to two
 * dampers at once, lane by lane, arranged for the divider: three square
 * roots and two divisions per damper instead of three and six.
 *   e = sqrt(e^2), |e||v| = sqrt(e^2 |v|^2), beta = sqrt(1 - e^2 / c^2), and
 *   one reciprocal D = 1 / (e |e||v| beta) gives 1 / e, 1 / (|e||v|) and
 *   1 / beta by multiplications;
 *   1 / (ua ub) gives 1 / ua and 1 / ub.
 * 1 -+ cos(theta1) are taken directly, which is accurate here because the
 * lane is regular only for eps < 0.9: their rounding (1e-16 absolute) then
 * stays below 1e-15 of ua, ub >= 1 - eps. A lane is regular when
 * 1e-12 < eps < 0.9, v != 0, the squares are far from over/underflow and the
 * pressure zone is wide (psi_b - psi_a >= 2); ok[l] says whether lane l was
 * (its force is then in f[2l], f[2l+1]); the others take the general path. */
static void closed_pi_lanes(const rsfd_sfd *const *sv, int n, const double *in, double *f,
                            int *ok) {
  double x[2], y[2], vx[2], vy[2], rc[2], k[2], e2[2], v2[2], eps2[2];
  for (int l = 0; l < n; ++l) {
    const rsfd_sfd *s = sv[l];
    x[l] = in[4 * l], y[l] = in[4 * l + 1], vx[l] = in[4 * l + 2], vy[l] = in[4 * l + 3];
    rc[l] = s->rc;
    k[l] = s->k;
    e2[l] = x[l] * x[l] + y[l] * y[l];
    v2[l] = vx[l] * vx[l] + vy[l] * vy[l];
    eps2[l] = e2[l] * rc[l] * rc[l];
    const double ev = e2[l] * v2[l];
    ok[l] = s->closed_pi & (eps2[l] < 0.81) & (eps2[l] > 1.01 * EPS_LINEAR * EPS_LINEAR) &
            (ev > 1e-300) & (ev < 1e300);
  }
  double dpsi[2], z[2], beta[2], rb[2], re[2], rr[2], eps[2], rad[2], tng[2];
  for (int l = 0; l < n; ++l) {
    beta[l] = sqrt(1.0 - (ok[l] ? eps2[l] : 0.0));
    const double e = sqrt(e2[l]), ev = sqrt(e2[l] * v2[l]);
    const double D = 1.0 / (e * ev * beta[l]);
    re[l] = ev * beta[l] * D;
    rr[l] = e * beta[l] * D;
    rb[l] = e * ev * D;
    eps[l] = e * rc[l];
    rad[l] = x[l] * vx[l] + y[l] * vy[l];
    tng[l] = x[l] * vy[l] - y[l] * vx[l];
    z[l] = eps[l] * (rad[l] * rr[l]) * rb[l];
  }
  for (int l = 0; l < n; ++l) dpsi[l] = RSFD_PI + 2.0 * atan(z[l]);
  for (int l = 0; l < n; ++l) {
    if (!ok[l] || !(dpsi[l] >= 2.0)) {
      ok[l] = 0;
      continue;
    }
    const double ct = -tng[l] * rr[l], st = rad[l] * rr[l], ep = eps[l], ome = 1.0 - ep;
    const double omca = 1.0 - ct, omcb = 1.0 + ct;
    const double ua = ome + ep * omcb, ub = ome + ep * omca;
    const double rab = 1.0 / (ua * ub), rua = ub * rab, rub = ua * rab;
    const double va = ome * omca * rua, vb = ome * omcb * rub;
    const double sa = beta[l] * st * rua, sb = -beta[l] * st * rub;
    const double dp = dpsi[l];
    const double dg1 = dp - (sb - sa);
    const double dg2 = 1.5 * dp - 2.0 * (sb - sa) + 0.5 * (sb * (1.0 - vb) - sa * (1.0 - va));
    const double rb3 = rb[l] * rb[l] * rb[l];
    const double I1 = (ome * ome * dp - 2.0 * ome * dg1 + dg2) * (rb3 * rb[l] * rb[l]);
    const double I2 = -2.0 * ep * ct * ct * ct * (rab * rab);
    const double I3 = (2.0 * dg1 - dg2) * rb3;
    const double epsdot = rad[l] * re[l] * rc[l], epsomega = tng[l] * re[l] * rc[l];
    const double fr = -k[l] * (epsdot * I1 + epsomega * I2);
    const double ft = -k[l] * (epsdot * I2 + epsomega * I3);
    f[2 * l] = (x[l] * fr - y[l] * ft) * re[l];
    f[2 * l + 1] = (y[l] * fr + x[l] * ft) * re[l];
  }
}

/* The general path: every method, film, and the limits. */
static int sfd_eval_general(const rsfd_sfd *s, double x, double y, double vx, double vy,
                            double f[2]);

int rsfd_sfd_eval(const rsfd_sfd *s, double x, double y, double vx, double vy, double f[2]) {
  const double in[4] = {x, y, vx, vy};
  int ok;
  closed_pi_lanes(&s, 1, in, f, &ok);
  return ok ? RSFD_OK : sfd_eval_general(s, x, y, vx, vy, f);
}

int rsfd_sfd_hot_params(const rsfd_sfd *s, double *rc, double *k) {
  *rc = s->rc;
  *k = s->k;
  return s->closed_pi;
}


void rsfd_sfd_eval_pair(const rsfd_sfd *s0, const rsfd_sfd *s1, const double in[8],
                        double f[4], int rc[2]) {
  const rsfd_sfd *sv[2] = {s0, s1};
  int ok[2];
  closed_pi_lanes(sv, 2, in, f, ok);
  for (int l = 0; l < 2; ++l)
    rc[l] = ok[l] ? RSFD_OK
                  : sfd_eval_general(sv[l], in[4 * l], in[4 * l + 1], in[4 * l + 2],
                                     in[4 * l + 3], f + 2 * l);
}

static int sfd_eval_general(const rsfd_sfd *s, double x, double y, double vx, double vy,
                            double f[2]) {
  const double c = s->v[RSFD_SFD_CLEARANCE], k = s->k;
  double e2 = x * x + y * y;
  /* hypot's care only where the squares over- or underflow */
  const double e = e2 < 1e300 && e2 > 1e-300 ? sqrt(e2) : hypot(x, y);
  if (e >= c) return RSFD_ETOUCH;
  if (e < EPS_LINEAR * c) {
    /* I1 = I3 = pi/2 (pi-film) or pi (full film), I2 = 0: a linear damper */
    const double span = s->v[RSFD_SFD_FILM] == RSFD_SFD_FULL_FILM ? RSFD_PI : 0.5 * RSFD_PI;
    const double d = span * k / c;
    f[0] = -d * vx;
    f[1] = -d * vy;
    return RSFD_OK;
  }
  const double rc = 1.0 / c, re = 1.0 / e, eps = e * rc;
  /* epsdot = (x vx + y vy) / (c e), epsOmega = (x vy - y vx) / (c e), and
   * theta1 = pi - atan2(epsdot, epsOmega) by its cosine and sine,
   * (-epsOmega, epsdot) / |(epsdot, epsOmega)|, where |(epsdot, epsOmega)| =
   * |v| / c (Lagrange's identity): two independent square roots and one
   * division, rather than a chain of them */
  const double rad = x * vx + y * vy, tan_ = x * vy - y * vx;
  const double epsdot = rad * re * rc, epsomega = tan_ * re * rc;
  const double v2 = vx * vx + vy * vy;
  const double vn = v2 < 1e300 && v2 > 1e-300 ? sqrt(v2) : hypot(vx, vy);
  double I[3];
  if (vn > 0) {
    const double rr = re / vn;
    integrals(s, eps, -tan_ * rr, rad * rr, I);
  } else {
    /* at rest theta1 = pi, and the force is zero whatever the integrals */
    integrals(s, eps, -1.0, 0.0, I);
  }
  const double fr = -k * (epsdot * I[0] + epsomega * I[1]);
  const double ft = -k * (epsdot * I[1] + epsomega * I[2]);
  f[0] = (x * fr - y * ft) * re;
  f[1] = (y * fr + x * ft) * re;
  return RSFD_OK;
}

int rsfd_sfd_force(const rsfd_sfd *s, double x, double y, double vx, double vy,
                   double f[2]) {
  if (!s || !f) return RSFD_EINVAL;
  if (!isfinite(x) || !isfinite(y) || !isfinite(vx) || !isfinite(vy)) return RSFD_ENONFINITE;
  return rsfd_sfd_eval(s, x, y, vx, vy, f);
}

int rsfd_sfd_linear_coefficients(const rsfd_sfd *s, double eps, double whirl,
                                 double *stiffness, double *damping) {
  if (!s) return RSFD_EINVAL;
  if (!isfinite(eps) || !isfinite(whirl)) return RSFD_ENONFINITE;
  int rc = eps_status(eps);
  if (rc != RSFD_OK) return rc;
  const double c = s->v[RSFD_SFD_CLEARANCE], k = s->k;
  /* circular centred orbit: epsdot = 0, theta1 = pi, Fr = -K eps whirl I2,
   * Ft = -K eps whirl I3 */
  double I[3];
  integrals(s, eps, -1.0, 0.0, I);
  if (stiffness) *stiffness = k * whirl * I[1] / c;
  if (damping) *damping = k * I[2] / c;
  return RSFD_OK;
}
