/* Coulomb rub-impact, paper eqs. 3–4: the handle and its parameters. The
 * force is rub_kernel.h's. */
#include "rotorsfd/rub.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>

#include "kernels.h"
#include "core/all_finite.h"
#include "core/param_access.h"
#include "core/param_table.h"
#include "rotorsfd/status.h"

#define NPARAM 3

struct rsfd_rub {
  double v[NPARAM + 1];
  char msg[RSFD_ERRMSG_LEN];
};

static const rsfd_param_spec SPEC[NPARAM] = {
    {RSFD_RUB_STIFFNESS, "RSFD_RUB_STIFFNESS", "contact stiffness ks (N/m)", 0, DBL_MAX, 0},
    {RSFD_RUB_GAP, "RSFD_RUB_GAP", "rotor-stator gap delta (m)", DBL_MIN, DBL_MAX, 0},
    {RSFD_RUB_FRICTION, "RSFD_RUB_FRICTION", "friction coefficient f", 0, DBL_MAX, 0},
};

const rsfd_param_spec *rsfd_rub_param_specs(size_t *n) {
  *n = NPARAM;
  return SPEC;
}

int rsfd_rub_create(rsfd_rub **out) {
  if (!out) return RSFD_EINVAL;
  rsfd_rub *r = calloc(1, sizeof *r);
  *out = r;
  if (!r) return RSFD_ENOMEM;
  r->v[RSFD_RUB_STIFFNESS] = 5e7;
  r->v[RSFD_RUB_GAP] = 1e-5;
  r->v[RSFD_RUB_FRICTION] = 0.1;
  return RSFD_OK;
}

void rsfd_rub_destroy(rsfd_rub *r) { free(r); }

int rsfd_rub_clone(const rsfd_rub *r, rsfd_rub **out) {
  if (!out) return RSFD_EINVAL;
  *out = r ? rsfd_memdup(r, sizeof *r) : NULL;
  return !r ? RSFD_EINVAL : *out ? RSFD_OK : RSFD_ENOMEM;
}

int rsfd_rub_set(rsfd_rub *r, rsfd_rub_param p, double value) {
  if (!r) return RSFD_EINVAL;
  return rsfd_param_store(SPEC, NPARAM, r->v, (int)p, value, "rsfd_rub_set", r->msg);
}

int rsfd_rub_get(const rsfd_rub *r, rsfd_rub_param p, double *value) {
  if (!r) return RSFD_EINVAL;
  return rsfd_param_load(SPEC, NPARAM, r->v, (int)p, value);
}

int rsfd_rub_param_bounds(rsfd_rub_param p, double *lo, double *hi) {
  return rsfd_param_bounds(SPEC, NPARAM, (int)p, lo, hi);
}

const char *rsfd_rub_errmsg(const rsfd_rub *r) { return r ? r->msg : ""; }

void rsfd_rub_hot_params(const rsfd_rub *r, double p[3]) {
  p[0] = r->v[RSFD_RUB_GAP];
  p[1] = r->v[RSFD_RUB_FRICTION];
  p[2] = r->v[RSFD_RUB_STIFFNESS];
}

void rsfd_rub_eval(const rsfd_rub *r, double x, double y, double f[2]) {
  rsfd_rub_kernel_force(r->v[RSFD_RUB_GAP], r->v[RSFD_RUB_FRICTION], r->v[RSFD_RUB_STIFFNESS], x,
                        y, f);
}

int rsfd_rub_force(const rsfd_rub *r, double x, double y, double f[2]) {
  if (!r || !f) return RSFD_EINVAL;
  if (!isfinite(x) || !isfinite(y)) return RSFD_ENONFINITE;
  double g[2];
  rsfd_rub_eval(r, x, y, g);
  /* ks (e - delta) overflows for large enough ks or displacements */
  if (!rsfd_all_finite(g, 2)) return RSFD_ENONFINITE;
  f[0] = g[0];
  f[1] = g[1];
  return RSFD_OK;
}
