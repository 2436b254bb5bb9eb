/* Hertzian ball bearing, paper eq. 15. */
#include "rotorsfd/bearing.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>

#include "kernels.h"
#include "core/mathconst.h"
#include "core/param_access.h"
#include "core/param_table.h"
#include "rotorsfd/status.h"

#define NPARAM 6

#define MAX_BALLS 1024

struct rsfd_bearing {
  double v[NPARAM + 1]; /* parameters, indexed by rsfd_bearing_param */
  double cos_alpha;
  /* ball angles 2 pi i / n at cage angle 0: the force is summed in the frame
   * turning with the cage, where they are constants */
  double cos0[MAX_BALLS], sin0[MAX_BALLS];
  char msg[RSFD_ERRMSG_LEN];
};

static const rsfd_param_spec SPEC[NPARAM] = {
    {RSFD_BEARING_BALLS, "RSFD_BEARING_BALLS", "number of balls n", 1, MAX_BALLS, 1},
    {RSFD_BEARING_CB, "RSFD_BEARING_CB", "Hertz contact stiffness Cb (N/m^1.5)", DBL_MIN, DBL_MAX, 0},
    {RSFD_BEARING_CLEARANCE, "RSFD_BEARING_CLEARANCE", "radial clearance gamma (m)", 0, DBL_MAX, 0},
    {RSFD_BEARING_CONTACT_ANGLE, "RSFD_BEARING_CONTACT_ANGLE", "contact angle alpha (rad)", 0, 1.5707963267948, 0},
    {RSFD_BEARING_R_INNER, "RSFD_BEARING_R_INNER", "inner raceway radius Ri (m)", DBL_MIN, DBL_MAX, 0},
    {RSFD_BEARING_R_OUTER, "RSFD_BEARING_R_OUTER", "outer raceway radius Ro (m)", DBL_MIN, DBL_MAX, 0},
};

const rsfd_param_spec *rsfd_bearing_param_specs(size_t *n) {
  *n = NPARAM;
  return SPEC;
}

static void update_derived(rsfd_bearing *b) {
  const int n = (int)b->v[RSFD_BEARING_BALLS];
  for (int i = 0; i < n; ++i) {
    b->cos0[i] = cos(RSFD_TWO_PI * i / n);
    b->sin0[i] = sin(RSFD_TWO_PI * i / n);
  }
  b->cos_alpha = cos(b->v[RSFD_BEARING_CONTACT_ANGLE]);
}

int rsfd_bearing_create(rsfd_bearing **out) {
  if (!out) return RSFD_EINVAL;
  rsfd_bearing *b = calloc(1, sizeof *b);
  *out = b;
  if (!b) return RSFD_ENOMEM;
  b->v[RSFD_BEARING_BALLS] = 7;
  b->v[RSFD_BEARING_CB] = 5e9;
  b->v[RSFD_BEARING_CLEARANCE] = 3e-6;
  b->v[RSFD_BEARING_CONTACT_ANGLE] = 0;
  b->v[RSFD_BEARING_R_INNER] = 0.02;
  b->v[RSFD_BEARING_R_OUTER] = 0.03;
  update_derived(b);
  return RSFD_OK;
}

void rsfd_bearing_destroy(rsfd_bearing *b) { free(b); }

int rsfd_bearing_clone(const rsfd_bearing *b, rsfd_bearing **out) {
  if (!out) return RSFD_EINVAL;
  *out = b ? rsfd_memdup(b, sizeof *b) : NULL;
  return !b ? RSFD_EINVAL : *out ? RSFD_OK : RSFD_ENOMEM;
}

int rsfd_bearing_set(rsfd_bearing *b, rsfd_bearing_param p, double value) {
  if (!b) return RSFD_EINVAL;
  int rc = rsfd_param_store(SPEC, NPARAM, b->v, (int)p, value, "rsfd_bearing_set", b->msg);
  if (rc == RSFD_OK) update_derived(b);
  return rc;
}

int rsfd_bearing_get(const rsfd_bearing *b, rsfd_bearing_param p, double *value) {
  if (!b) return RSFD_EINVAL;
  return rsfd_param_load(SPEC, NPARAM, b->v, (int)p, value);
}

int rsfd_bearing_param_bounds(rsfd_bearing_param p, double *lo, double *hi) {
  return rsfd_param_bounds(SPEC, NPARAM, (int)p, lo, hi);
}

const char *rsfd_bearing_errmsg(const rsfd_bearing *b) { return b ? b->msg : ""; }

double rsfd_bearing_cage_ratio(const rsfd_bearing *b) {
  if (!b) return NAN;
  double ri = b->v[RSFD_BEARING_R_INNER], ro = b->v[RSFD_BEARING_R_OUTER];
  return ri / (ri + ro);
}

double rsfd_bearing_vc_frequency(const rsfd_bearing *b, double omega) {
  if (!b) return NAN;
  return b->v[RSFD_BEARING_BALLS] * omega * rsfd_bearing_cage_ratio(b);
}

/* Sum over the balls in the cage frame: with (u, w) the displacement turned
 * by minus the cage angle, ball i at angle a_i = 2 pi i / n deflects by
 * delta_i = (u cos a_i + w sin a_i) cos(alpha) - gamma; the sums
 * A = sum q_i cos a_i, B = sum q_i sin a_i, q_i = Cb delta_i^1.5 H(delta_i),
 * turned back by the cage angle give F. The loop has no trigonometry and no
 * dependency between balls (it vectorises). jac may be NULL. */
static void bearing_sum(const rsfd_bearing *b, double x, double y, double cc, double sc,
                        double f[2], double jac[4]) {
  const int n = (int)b->v[RSFD_BEARING_BALLS];
  const double cb = b->v[RSFD_BEARING_CB], gamma = b->v[RSFD_BEARING_CLEARANCE];
  const double ca = b->cos_alpha;
  const double u = (x * cc + y * sc) * ca, w = (y * cc - x * sc) * ca;
  double A = 0, B = 0;
  for (int i = 0; i < n; ++i) {
    const double delta = u * b->cos0[i] + w * b->sin0[i] - gamma;
    const double d = delta > 0 ? delta : 0.0;
    const double q = cb * d * sqrt(d);
    A += q * b->cos0[i];
    B += q * b->sin0[i];
  }
  /* the inner ring receives -F */
  f[0] = -(cc * A - sc * B);
  f[1] = -(sc * A + cc * B);
  if (jac) {
    /* d q_i / d(x cos t_i + y sin t_i) = 1.5 Cb sqrt(delta) cos(alpha), summed
     * as the tensor t_i t_i^T in the cage frame, then turned back */
    double kuu = 0, kuw = 0, kww = 0;
    for (int i = 0; i < n; ++i) {
      const double delta = u * b->cos0[i] + w * b->sin0[i] - gamma;
      if (delta <= 0) continue;
      const double dq = 1.5 * cb * sqrt(delta) * ca;
      kuu += dq * b->cos0[i] * b->cos0[i];
      kuw += dq * b->cos0[i] * b->sin0[i];
      kww += dq * b->sin0[i] * b->sin0[i];
    }
    /* K = R Kc R^T with R the rotation by the cage angle */
    const double kxx = cc * cc * kuu - 2 * cc * sc * kuw + sc * sc * kww;
    const double kyy = sc * sc * kuu + 2 * cc * sc * kuw + cc * cc * kww;
    const double kxy = cc * sc * (kuu - kww) + (cc * cc - sc * sc) * kuw;
    jac[0] = -kxx;
    jac[1] = -kxy;
    jac[2] = -kxy;
    jac[3] = -kyy;
  }
}

void rsfd_bearing_eval(const rsfd_bearing *b, double x, double y, double cc, double sc,
                       double f[2]) {
  bearing_sum(b, x, y, cc, sc, f, NULL);
}

int rsfd_bearing_balls(const rsfd_bearing *b) { return (int)b->v[RSFD_BEARING_BALLS]; }

#if RSFD_HAVE_V2
void rsfd_bearing_pair_table(const rsfd_bearing *b, rsfd_v2 *tab) {
  const int n = (int)b->v[RSFD_BEARING_BALLS];
  for (int i = 0; i < n; ++i) {
    tab[2 * i] = rsfd_v2_dup(b->cos0[i]);
    tab[2 * i + 1] = rsfd_v2_dup(b->sin0[i]);
  }
}

void rsfd_bearing_hot_params(const rsfd_bearing *b, double *cb, double *gamma, double *ca) {
  *cb = b->v[RSFD_BEARING_CB];
  *gamma = b->v[RSFD_BEARING_CLEARANCE];
  *ca = b->cos_alpha;
}
#endif

static int bearing_eval(const rsfd_bearing *b, double x, double y, double shaft_angle,
                        double f[2], double jac[4]) {
  if (!b || !f) return RSFD_EINVAL;
  if (!isfinite(x) || !isfinite(y) || !isfinite(shaft_angle)) return RSFD_ENONFINITE;
  const double cage = shaft_angle * rsfd_bearing_cage_ratio(b);
  bearing_sum(b, x, y, cos(cage), sin(cage), f, jac);
  return RSFD_OK;
}

int rsfd_bearing_force(const rsfd_bearing *b, double x, double y, double shaft_angle,
                       double f[2]) {
  return bearing_eval(b, x, y, shaft_angle, f, NULL);
}

int rsfd_bearing_force_jacobian(const rsfd_bearing *b, double x, double y,
                                double shaft_angle, double f[2], double jac[4]) {
  if (!jac) return RSFD_EINVAL;
  return bearing_eval(b, x, y, shaft_angle, f, jac);
}
