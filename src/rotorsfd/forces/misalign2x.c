/* Kinematic 2X misalignment force of a gear coupling's floating sleeve. */
#include "rotorsfd/misalign2x.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>

#include "kernels.h"
#include "core/all_finite.h"
#include "core/param_access.h"
#include "core/param_table.h"
#include "rotorsfd/status.h"

#define NPARAM 4

struct rsfd_misalign2x {
  double v[NPARAM + 1];
  char msg[RSFD_ERRMSG_LEN];
};

static const rsfd_param_spec SPEC[NPARAM] = {
    {RSFD_MISALIGN2X_MASS, "RSFD_MISALIGN2X_MASS", "sleeve mass m (kg)", 0, DBL_MAX, 0},
    {RSFD_MISALIGN2X_PARALLEL, "RSFD_MISALIGN2X_PARALLEL", "parallel misalignment dY (m)", 0, DBL_MAX, 0},
    {RSFD_MISALIGN2X_ANGULAR, "RSFD_MISALIGN2X_ANGULAR", "angular misalignment da (rad)", 0, 1.5707963267948, 0},
    {RSFD_MISALIGN2X_LENGTH, "RSFD_MISALIGN2X_LENGTH", "sleeve length dL (m)", 0, DBL_MAX, 0},
};

const rsfd_param_spec *rsfd_misalign2x_param_specs(size_t *n) {
  *n = NPARAM;
  return SPEC;
}

int rsfd_misalign2x_create(rsfd_misalign2x **out) {
  if (!out) return RSFD_EINVAL;
  rsfd_misalign2x *m = calloc(1, sizeof *m);
  *out = m;
  if (!m) return RSFD_ENOMEM;
  m->v[RSFD_MISALIGN2X_MASS] = 1.0;
  m->v[RSFD_MISALIGN2X_PARALLEL] = 3e-4;
  m->v[RSFD_MISALIGN2X_ANGULAR] = 0.0;
  m->v[RSFD_MISALIGN2X_LENGTH] = 0.1;
  return RSFD_OK;
}

void rsfd_misalign2x_destroy(rsfd_misalign2x *m) { free(m); }

int rsfd_misalign2x_clone(const rsfd_misalign2x *m, rsfd_misalign2x **out) {
  if (!out) return RSFD_EINVAL;
  *out = m ? rsfd_memdup(m, sizeof *m) : NULL;
  return !m ? RSFD_EINVAL : *out ? RSFD_OK : RSFD_ENOMEM;
}

int rsfd_misalign2x_set(rsfd_misalign2x *m, rsfd_misalign2x_param p, double value) {
  if (!m) return RSFD_EINVAL;
  return rsfd_param_store(SPEC, NPARAM, m->v, (int)p, value, "rsfd_misalign2x_set", m->msg);
}

int rsfd_misalign2x_get(const rsfd_misalign2x *m, rsfd_misalign2x_param p, double *value) {
  if (!m) return RSFD_EINVAL;
  return rsfd_param_load(SPEC, NPARAM, m->v, (int)p, value);
}

int rsfd_misalign2x_param_bounds(rsfd_misalign2x_param p, double *lo, double *hi) {
  return rsfd_param_bounds(SPEC, NPARAM, (int)p, lo, hi);
}

const char *rsfd_misalign2x_errmsg(const rsfd_misalign2x *m) { return m ? m->msg : ""; }

static double radius(const rsfd_misalign2x *m) {
  return 0.5 * m->v[RSFD_MISALIGN2X_PARALLEL] +
         0.5 * m->v[RSFD_MISALIGN2X_LENGTH] * tan(0.5 * m->v[RSFD_MISALIGN2X_ANGULAR]);
}

int rsfd_misalign2x_get_radius(const rsfd_misalign2x *m, double *out) {
  if (!m || !out) return RSFD_EINVAL;
  const double r = radius(m);
  if (!isfinite(r)) return RSFD_ENONFINITE;
  *out = r;
  return RSFD_OK;
}

double rsfd_misalign2x_radius(const rsfd_misalign2x *m) { return m ? radius(m) : NAN; }

void rsfd_misalign2x_eval(const rsfd_misalign2x *m, double c2, double s2, double omega,
                          double f[2]) {
  const double a = -2.0 * m->v[RSFD_MISALIGN2X_MASS] * radius(m) * omega * omega;
  f[0] = a * s2;
  f[1] = a * c2;
}

int rsfd_misalign2x_force(const rsfd_misalign2x *m, double shaft_angle, double omega,
                          double f[2]) {
  if (!m || !f) return RSFD_EINVAL;
  if (!isfinite(shaft_angle) || !isfinite(omega)) return RSFD_ENONFINITE;
  double g[2];
  rsfd_misalign2x_eval(m, cos(2.0 * shaft_angle), sin(2.0 * shaft_angle), omega, g);
  /* m dE omega^2 overflows for large enough omega or parameters */
  if (!rsfd_all_finite(g, 2)) return RSFD_ENONFINITE;
  f[0] = g[0];
  f[1] = g[1];
  return RSFD_OK;
}
