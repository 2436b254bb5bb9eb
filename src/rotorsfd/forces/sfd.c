/* Short-bearing pi-film squeeze film damper, paper eqs. 13–14: the handle,
 * its parameters and the Gauss–Legendre integrals. The closed form and the
 * force are sfd_kernel.h's. */
#include "rotorsfd/sfd.h"

#include <float.h>
#include <gsl/gsl_integration.h>
#include <math.h>
#include <stdlib.h>

#include "kernels.h"
#include "core/all_finite.h"
#include "core/mathconst.h"
#include "core/param_access.h"
#include "core/param_table.h"
#include "rotorsfd/status.h"

#define NPARAM 8
#define MAX_ORDER 1024

struct rsfd_sfd {
  double v[NPARAM + 1];
  int order;          /* Gauss–Legendre points per panel */
  double *gl_x, *gl_w; /* nodes and weights on [-1, 1], order each */
  rsfd_sfd_kernel kern; /* what the force needs, kept by update_derived() */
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
    rsfd_errmsg_set(s->msg, "rsfd_sfd_set: out of memory tabulating a %d-point rule (2 x %zu bytes "
                    "and GSL's table)", n, (size_t)n * sizeof(double));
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
  rsfd_sfd_kernel *p = &s->kern;
  const double c = s->v[RSFD_SFD_CLEARANCE], l = s->v[RSFD_SFD_LENGTH];
  p->c = c;
  p->k = s->v[RSFD_SFD_VISCOSITY] * s->v[RSFD_SFD_RADIUS] * l * l * l / (c * c);
  p->rc = 1.0 / c;
  p->halves = s->v[RSFD_SFD_FILM] == RSFD_SFD_FULL_FILM ? 2 : 1;
  p->closed_pi = s->v[RSFD_SFD_METHOD] == RSFD_SFD_CLOSED_FORM && p->halves == 1;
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
 * so atan2's branch is as good as any); ctx is the handle. */
static void half_film(const void *ctx, double eps, double ct, double st, double I[3]) {
  const rsfd_sfd *s = ctx;
  if (s->v[RSFD_SFD_METHOD] == RSFD_SFD_CLOSED_FORM)
    rsfd_sfd_kernel_closed_half(NULL, eps, ct, st, I);
  else
    integrals_quadrature(s, eps, atan2(st, ct), I);
}

static void integrals(const rsfd_sfd *s, double eps, double ct, double st, double I[3]) {
  rsfd_sfd_kernel_film(s->kern.halves, half_film, s, eps, ct, st, I);
}

/* The status for an eccentricity ratio argument (finite already checked). */
static int eps_status(double eps) {
  return eps < 0 ? RSFD_EINVAL : eps >= 1 ? RSFD_ETOUCH : RSFD_OK;
}

int rsfd_sfd_integrals(const rsfd_sfd *s, double eps, double theta1, double I[3]) {
  if (!s || !I) return RSFD_EINVAL;
  if (!isfinite(eps) || !isfinite(theta1)) return RSFD_ENONFINITE;
  int rc = eps_status(eps);
  if (rc != RSFD_OK) return rc;
  double J[3];
  integrals(s, eps, cos(theta1), sin(theta1), J);
  /* (1 + eps cos)^-3 stays below ~1e48 for eps < 1; checked as every
   * public evaluation is (docs/model.md, "Finite results") */
  if (!rsfd_all_finite(J, 3)) return RSFD_ENONFINITE;
  I[0] = J[0];
  I[1] = J[1];
  I[2] = J[2];
  return RSFD_OK;
}

int rsfd_sfd_eval(const rsfd_sfd *s, double x, double y, double vx, double vy, double f[2]) {
  const rsfd_sfd_kernel *p = &s->kern;
  rsfd_lanes fx, fy;
  int ok;
  if (rsfd_sfd_kernel_hot(1, rsfd_lanes_dup(p->rc), rsfd_lanes_dup(p->k), &p->closed_pi,
                          rsfd_lanes_dup(x), rsfd_lanes_dup(y), rsfd_lanes_dup(vx),
                          rsfd_lanes_dup(vy), &fx, &fy, &ok)) {
    f[0] = rsfd_lanes_at(fx, 0);
    f[1] = rsfd_lanes_at(fy, 0);
    return RSFD_OK;
  }
  return rsfd_sfd_kernel_general(p, half_film, s, x, y, vx, vy, f);
}

int rsfd_sfd_hot_params(const rsfd_sfd *s, double *rc, double *k) {
  *rc = s->kern.rc;
  *k = s->kern.k;
  return s->kern.closed_pi;
}

int rsfd_sfd_force(const rsfd_sfd *s, double x, double y, double vx, double vy,
                   double f[2]) {
  if (!s || !f) return RSFD_EINVAL;
  if (!isfinite(x) || !isfinite(y) || !isfinite(vx) || !isfinite(vy)) return RSFD_ENONFINITE;
  double g[2];
  int rc = rsfd_sfd_eval(s, x, y, vx, vy, g);
  if (rc != RSFD_OK) return rc;
  /* K = mu Rs L^3 / c^2 and the velocities are only bounded by DBL_MAX */
  if (!rsfd_all_finite(g, 2)) return RSFD_ENONFINITE;
  f[0] = g[0];
  f[1] = g[1];
  return RSFD_OK;
}

int rsfd_sfd_linear_coefficients(const rsfd_sfd *s, double eps, double whirl,
                                 double *stiffness, double *damping) {
  if (!s) return RSFD_EINVAL;
  if (!isfinite(eps) || !isfinite(whirl)) return RSFD_ENONFINITE;
  int rc = eps_status(eps);
  if (rc != RSFD_OK) return rc;
  const double c = s->v[RSFD_SFD_CLEARANCE], k = s->kern.k;
  /* circular centred orbit: epsdot = 0, theta1 = pi, Fr = -K eps whirl I2,
   * Ft = -K eps whirl I3 */
  double I[3];
  integrals(s, eps, -1.0, 0.0, I);
  const double kc[2] = {k * whirl * I[1] / c, k * I[2] / c};
  if (!rsfd_all_finite(kc, 2)) return RSFD_ENONFINITE;
  if (stiffness) *stiffness = kc[0];
  if (damping) *damping = kc[1];
  return RSFD_OK;
}
