/* Gear (spline) coupling misalignment meshing force, paper eqs. 5–12, with
 * the misalignment vector of eq. 9 read as the floating sleeve's centre
 * (rev 3, the default) or as the hub offset itself (rev 2): docs/model.md.
 * The force itself is coupling_kernel.h; this file keeps its sums. */
#include "rotorsfd/coupling.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>

#include "kernels.h"
#include "core/all_finite.h"
#include "core/mathconst.h"
#include "core/param_access.h"
#include "core/param_table.h"
#include "rotorsfd/status.h"

#define NPARAM 10
#define MAX_TEETH 4096

struct rsfd_coupling {
  double v[NPARAM + 1]; /* v[RSFD_COUPLING_SLEEVE_PHASE]: the phase as set (unused
                           while it follows e0) */
  int z;
  double *kl;          /* per-tooth stiffness KLi, z entries */
  double *cos0, *sin0; /* tooth angles 2 pi i / z at shaft angle 0 */
  double sum_kl;       /* sum KLi, for phi (eq. 6) and the mean */
  double b_c, b_s;     /* b = sum KLi (cos, sin)(a_i), the torque's direction */
  rsfd_coupling_kernel k; /* what the force needs, kept with the parameters */
  char msg[RSFD_ERRMSG_LEN];
};

static const rsfd_param_spec SPEC[NPARAM] = {
    {RSFD_COUPLING_TEETH, "RSFD_COUPLING_TEETH", "number of teeth z", 1, MAX_TEETH, 1},
    {RSFD_COUPLING_ARM, "RSFD_COUPLING_ARM", "meshing distance Li (m)", DBL_MIN, DBL_MAX, 0},
    {RSFD_COUPLING_ROOT_RADIUS, "RSFD_COUPLING_ROOT_RADIUS", "root circle radius R (m)", DBL_MIN, DBL_MAX, 0},
    {RSFD_COUPLING_TORQUE, "RSFD_COUPLING_TORQUE", "torque T (N m)", -DBL_MAX, DBL_MAX, 0},
    {RSFD_COUPLING_OFFSET_X, "RSFD_COUPLING_OFFSET_X", "static misalignment e0 x (m)", -DBL_MAX, DBL_MAX, 0},
    {RSFD_COUPLING_OFFSET_Y, "RSFD_COUPLING_OFFSET_Y", "static misalignment e0 y (m)", -DBL_MAX, DBL_MAX, 0},
    {RSFD_COUPLING_TOOTH_STIFFNESS, "RSFD_COUPLING_TOOTH_STIFFNESS", "tooth stiffness KLi (N/m)", DBL_MIN, DBL_MAX, 0},
    {RSFD_COUPLING_KINEMATICS, "RSFD_COUPLING_KINEMATICS", "kinematics (rsfd_coupling_kinematics)", 0, 1, 1},
    {RSFD_COUPLING_SLEEVE_PHASE, "RSFD_COUPLING_SLEEVE_PHASE", "sleeve phase beta0 (rad)", -DBL_MAX, DBL_MAX, 0},
    {RSFD_COUPLING_SLEEVE_PHASE_FROM_OFFSET, "RSFD_COUPLING_SLEEVE_PHASE_FROM_OFFSET",
     "sleeve phase follows e0 (0 or 1)", 0, 1, 1},
};

const rsfd_param_spec *rsfd_coupling_param_specs(size_t *n) {
  *n = NPARAM;
  return SPEC;
}

/* beta0 in use: the direction of e0 unless set (the force depends on it
 * only modulo pi, so atan2's sign conventions at e0 = 0 do not matter) */
static double sleeve_phase(const rsfd_coupling *c) {
  return c->v[RSFD_COUPLING_SLEEVE_PHASE_FROM_OFFSET] != 0
             ? atan2(c->v[RSFD_COUPLING_OFFSET_Y], c->v[RSFD_COUPLING_OFFSET_X])
             : c->v[RSFD_COUPLING_SLEEVE_PHASE];
}

/* eq. 6 with equal arms Li */
static double deflection_angle(const rsfd_coupling *c) {
  const double li = c->v[RSFD_COUPLING_ARM], r = c->v[RSFD_COUPLING_ROOT_RADIUS];
  return c->v[RSFD_COUPLING_TORQUE] / (li * (r + li) * c->sum_kl);
}

/* The kernel's copy of the parameters and of what derives from them (the
 * moments S are re-summed by update_moments only when the teeth change). */
static void update_kernel(rsfd_coupling *c) {
  rsfd_coupling_kernel *k = &c->k;
  const double torque_defl = deflection_angle(c) * c->v[RSFD_COUPLING_ARM];
  const double beta0 = sleeve_phase(c);
  k->e0x = c->v[RSFD_COUPLING_OFFSET_X];
  k->e0y = c->v[RSFD_COUPLING_OFFSET_Y];
  k->tb_c = torque_defl * c->b_c;
  k->tb_s = torque_defl * c->b_s;
  k->nb_c = cos(beta0);
  k->nb_s = sin(beta0);
  k->sn_c = k->s_cc * k->nb_c + k->s_cs * k->nb_s;
  k->sn_s = k->s_cs * k->nb_c + k->s_ss * k->nb_s;
  k->sleeve = c->v[RSFD_COUPLING_KINEMATICS] == RSFD_COUPLING_SLEEVE;
}

/* Re-sum the tooth moments (rather than update them, so that no rounding
 * drift accumulates). */
static void update_moments(rsfd_coupling *c) {
  double sum = 0, scc = 0, scs = 0, sss = 0, bc = 0, bs = 0;
  for (int i = 0; i < c->z; ++i) {
    const double k = c->kl[i], co = c->cos0[i], si = c->sin0[i];
    sum += k;
    scc += k * co * co;
    scs += k * co * si;
    sss += k * si * si;
    bc += k * co;
    bs += k * si;
  }
  c->sum_kl = sum;
  c->k.s_cc = scc;
  c->k.s_cs = scs;
  c->k.s_ss = sss;
  c->b_c = bc;
  c->b_s = bs;
  update_kernel(c);
}

/* Give every tooth the stiffness k (the tables already hold c->z teeth). */
static void uniform_teeth(rsfd_coupling *c, double k) {
  for (int i = 0; i < c->z; ++i) c->kl[i] = k;
  update_moments(c);
  c->v[RSFD_COUPLING_TOOTH_STIFFNESS] = k;
}

/* Replace the tooth tables by z uniform teeth of stiffness k; on allocation
 * failure the coupling is unchanged. */
static int set_teeth(rsfd_coupling *c, int z, double k) {
  double *kl = malloc((size_t)z * sizeof *kl);
  double *c0 = malloc((size_t)z * sizeof *c0);
  double *s0 = malloc((size_t)z * sizeof *s0);
  if (!kl || !c0 || !s0) {
    free(kl);
    free(c0);
    free(s0);
    rsfd_errmsg_set(c->msg, "rsfd_coupling_set: out of memory for %d teeth (3 x %zu bytes)", z,
                    (size_t)z * sizeof *kl);
    return RSFD_ENOMEM;
  }
  for (int i = 0; i < z; ++i) {
    c0[i] = cos(RSFD_TWO_PI * i / z);
    s0[i] = sin(RSFD_TWO_PI * i / z);
  }
  free(c->kl);
  free(c->cos0);
  free(c->sin0);
  c->kl = kl;
  c->cos0 = c0;
  c->sin0 = s0;
  c->z = z;
  c->v[RSFD_COUPLING_TEETH] = z;
  uniform_teeth(c, k);
  return RSFD_OK;
}

int rsfd_coupling_create(rsfd_coupling **out) {
  if (!out) return RSFD_EINVAL;
  *out = NULL;
  rsfd_coupling *c = calloc(1, sizeof *c);
  if (!c) return RSFD_ENOMEM;
  c->v[RSFD_COUPLING_ARM] = 3.07e-3;
  c->v[RSFD_COUPLING_ROOT_RADIUS] = 6.95e-2;
  c->v[RSFD_COUPLING_TORQUE] = 1000;
  c->v[RSFD_COUPLING_OFFSET_X] = 0;
  c->v[RSFD_COUPLING_OFFSET_Y] = 3e-4;
  c->v[RSFD_COUPLING_KINEMATICS] = RSFD_COUPLING_SLEEVE;
  c->v[RSFD_COUPLING_SLEEVE_PHASE_FROM_OFFSET] = 1;
  if (set_teeth(c, 14, 1e5) != RSFD_OK) {
    free(c);
    return RSFD_ENOMEM;
  }
  *out = c;
  return RSFD_OK;
}

void rsfd_coupling_destroy(rsfd_coupling *c) {
  if (!c) return;
  free(c->kl);
  free(c->cos0);
  free(c->sin0);
  free(c);
}

int rsfd_coupling_clone(const rsfd_coupling *c, rsfd_coupling **out) {
  if (!out) return RSFD_EINVAL;
  *out = NULL;
  if (!c) return RSFD_EINVAL;
  rsfd_coupling *d = rsfd_memdup(c, sizeof *d);
  if (!d) return RSFD_ENOMEM;
  const size_t bytes = (size_t)c->z * sizeof(double);
  d->kl = rsfd_memdup(c->kl, bytes);
  d->cos0 = rsfd_memdup(c->cos0, bytes);
  d->sin0 = rsfd_memdup(c->sin0, bytes);
  if (!d->kl || !d->cos0 || !d->sin0) {
    rsfd_coupling_destroy(d);
    return RSFD_ENOMEM;
  }
  *out = d;
  return RSFD_OK;
}

int rsfd_coupling_set(rsfd_coupling *c, rsfd_coupling_param p, double value) {
  if (!c) return RSFD_EINVAL;
  int rc = rsfd_param_check(rsfd_param_find(SPEC, NPARAM, (int)p), (int)p, value,
                            "rsfd_coupling_set", c->msg);
  if (rc != RSFD_OK) return rc;
  switch (p) {
    case RSFD_COUPLING_TEETH:
      return set_teeth(c, (int)value, c->v[RSFD_COUPLING_TOOTH_STIFFNESS]);
    case RSFD_COUPLING_TOOTH_STIFFNESS:
      uniform_teeth(c, value);
      return RSFD_OK;
    case RSFD_COUPLING_SLEEVE_PHASE: /* a phase set is kept, whatever e0 does */
      c->v[RSFD_COUPLING_SLEEVE_PHASE_FROM_OFFSET] = 0;
      c->v[p] = value;
      break;
    case RSFD_COUPLING_SLEEVE_PHASE_FROM_OFFSET:
      /* 0 keeps the phase in use, 1 follows e0 from now on */
      c->v[RSFD_COUPLING_SLEEVE_PHASE] = sleeve_phase(c);
      c->v[p] = value;
      break;
    default: c->v[p] = value; break;
  }
  update_kernel(c);
  return RSFD_OK;
}

int rsfd_coupling_get(const rsfd_coupling *c, rsfd_coupling_param p, double *value) {
  if (!c) return RSFD_EINVAL;
  if (p == RSFD_COUPLING_TOOTH_STIFFNESS && value) {
    *value = c->sum_kl / c->z;
    return RSFD_OK;
  }
  if (p == RSFD_COUPLING_SLEEVE_PHASE && value) {
    *value = sleeve_phase(c);
    return RSFD_OK;
  }
  return rsfd_param_load(SPEC, NPARAM, c->v, (int)p, value);
}

int rsfd_coupling_param_bounds(rsfd_coupling_param p, double *lo, double *hi) {
  return rsfd_param_bounds(SPEC, NPARAM, (int)p, lo, hi);
}

const char *rsfd_coupling_errmsg(const rsfd_coupling *c) { return c ? c->msg : ""; }

int rsfd_coupling_set_tooth_stiffness(rsfd_coupling *c, int tooth, double k) {
  if (!c) return RSFD_EINVAL;
  if (tooth < 0 || tooth >= c->z) {
    rsfd_errmsg_set(c->msg, "rsfd_coupling_set_tooth_stiffness: tooth %d outside 0..%d",
                    tooth, c->z - 1);
    return RSFD_ERANGE;
  }
  int rc = rsfd_param_check(rsfd_param_find(SPEC, NPARAM, RSFD_COUPLING_TOOTH_STIFFNESS),
                            RSFD_COUPLING_TOOTH_STIFFNESS, k,
                            "rsfd_coupling_set_tooth_stiffness", c->msg);
  if (rc != RSFD_OK) return rc;
  c->kl[tooth] = k;
  update_moments(c);
  return RSFD_OK;
}

int rsfd_coupling_get_tooth_stiffness(const rsfd_coupling *c, int tooth, double *k) {
  if (!c || !k) return RSFD_EINVAL;
  if (tooth < 0 || tooth >= c->z) return RSFD_ERANGE;
  *k = c->kl[tooth];
  return RSFD_OK;
}

int rsfd_coupling_get_deflection_angle(const rsfd_coupling *c, double *phi) {
  if (!c || !phi) return RSFD_EINVAL;
  const double a = deflection_angle(c);
  if (!isfinite(a)) return RSFD_ENONFINITE;
  *phi = a;
  return RSFD_OK;
}

double rsfd_coupling_deflection_angle(const rsfd_coupling *c) {
  return c ? deflection_angle(c) : NAN;
}

const rsfd_coupling_kernel *rsfd_coupling_kernel_of(const rsfd_coupling *c) { return &c->k; }

void rsfd_coupling_eval(const rsfd_coupling *c, double x, double y, double cr, double sr,
                        double f[2]) {
  rsfd_coupling_kernel_force(&c->k, x, y, cr, sr, f);
}

int rsfd_coupling_force(const rsfd_coupling *c, double x, double y, double shaft_angle,
                        double f[2]) {
  if (!c || !f) return RSFD_EINVAL;
  if (!isfinite(x) || !isfinite(y) || !isfinite(shaft_angle)) return RSFD_ENONFINITE;
  double g[2];
  rsfd_coupling_eval(c, x, y, cos(shaft_angle), sin(shaft_angle), g);
  /* phi = T / (Li (R + Li) sum KLi) overflows for tiny tooth stiffnesses */
  if (!rsfd_all_finite(g, 2)) return RSFD_ENONFINITE;
  f[0] = g[0];
  f[1] = g[1];
  return RSFD_OK;
}
