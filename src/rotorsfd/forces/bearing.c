/* Hertzian ball bearing, paper eq. 15: the handle and its parameters. The
 * force is bearing_kernel.h's. */
#include "rotorsfd/bearing.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "kernels.h"
#include "core/all_finite.h"
#include "core/mathconst.h"
#include "core/param_access.h"
#include "core/param_table.h"
#include "rotorsfd/status.h"

#define NPARAM 6

#define MAX_BALLS 1024

struct rsfd_bearing {
  double v[NPARAM + 1]; /* parameters, indexed by rsfd_bearing_param */
  double cos_alpha;
  /* ball directions (cos, sin)(2 pi i / n) at cage angle 0, in every lane:
   * the force is summed in the frame turning with the cage, where they are
   * constants */
  rsfd_lanes dir[2 * MAX_BALLS];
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
    b->dir[2 * i] = rsfd_lanes_dup(cos(RSFD_TWO_PI * i / n));
    b->dir[2 * i + 1] = rsfd_lanes_dup(sin(RSFD_TWO_PI * i / n));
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

double rsfd_bearing_cage(const rsfd_bearing *b) {
  double ri = b->v[RSFD_BEARING_R_INNER], ro = b->v[RSFD_BEARING_R_OUTER];
  return ri / (ri + ro);
}

static double vc_frequency(const rsfd_bearing *b, double omega) {
  return b->v[RSFD_BEARING_BALLS] * omega * rsfd_bearing_cage(b);
}

int rsfd_bearing_get_cage_ratio(const rsfd_bearing *b, double *ratio) {
  if (!b || !ratio) return RSFD_EINVAL;
  const double r = rsfd_bearing_cage(b);
  if (!isfinite(r)) return RSFD_ENONFINITE;
  *ratio = r;
  return RSFD_OK;
}

int rsfd_bearing_get_vc_frequency(const rsfd_bearing *b, double omega, double *freq) {
  if (!b || !freq) return RSFD_EINVAL;
  if (!isfinite(omega)) return RSFD_ENONFINITE;
  const double f = vc_frequency(b, omega);
  if (!isfinite(f)) return RSFD_ENONFINITE;
  *freq = f;
  return RSFD_OK;
}

double rsfd_bearing_cage_ratio(const rsfd_bearing *b) { return b ? rsfd_bearing_cage(b) : NAN; }

double rsfd_bearing_vc_frequency(const rsfd_bearing *b, double omega) {
  return b ? vc_frequency(b, omega) : NAN;
}

void rsfd_bearing_eval(const rsfd_bearing *b, double x, double y, double cc, double sc,
                       double f[2]) {
  rsfd_lanes fx, fy;
  rsfd_bearing_kernel_force(rsfd_lanes_dup(b->v[RSFD_BEARING_CB]),
                            rsfd_lanes_dup(b->v[RSFD_BEARING_CLEARANCE]),
                            rsfd_lanes_dup(b->cos_alpha), b->dir, (int)b->v[RSFD_BEARING_BALLS],
                            rsfd_lanes_dup(x), rsfd_lanes_dup(y), cc, sc, &fx, &fy);
  f[0] = rsfd_lanes_at(fx, 0);
  f[1] = rsfd_lanes_at(fy, 0);
}

int rsfd_bearing_balls(const rsfd_bearing *b) { return (int)b->v[RSFD_BEARING_BALLS]; }

#if RSFD_HAVE_V2
void rsfd_bearing_pair_table(const rsfd_bearing *b, rsfd_v2 *tab) {
  memcpy(tab, b->dir, (size_t)(2 * (int)b->v[RSFD_BEARING_BALLS]) * sizeof *tab);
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
  const double cage = shaft_angle * rsfd_bearing_cage(b), cc = cos(cage), sc = sin(cage);
  double out[6]; /* the force, then the Jacobian */
  rsfd_bearing_eval(b, x, y, cc, sc, out);
  if (jac)
    rsfd_bearing_kernel_jacobian(b->v[RSFD_BEARING_CB], b->v[RSFD_BEARING_CLEARANCE],
                                 b->cos_alpha, b->dir, (int)b->v[RSFD_BEARING_BALLS], x, y, cc,
                                 sc, out + 2);
  /* Cb delta^1.5 overflows for large enough displacements or Cb */
  if (!rsfd_all_finite(out, jac ? 6 : 2)) return RSFD_ENONFINITE;
  f[0] = out[0];
  f[1] = out[1];
  if (jac)
    for (int i = 0; i < 4; ++i) jac[i] = out[2 + i];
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
