/* rotorsfd — Coulomb rub-impact between a rotor station and a concentric
 * stator (paper eqs. 3–4).
 *
 * (x, y) is the station's displacement from the stator's centre. With
 * e = |(x, y)| and the gap delta, the contact is active when e >= delta:
 *     FN = ks (e - delta),  FT = f FN,
 *     Fx = -(FN / e) (x - f y),  Fy = -(FN / e) (f x + y),
 * the force ON THE ROTOR (normal force towards the centre, friction opposing
 * the counter-clockwise surface speed). Inside the gap the force is zero; at
 * e = delta it is continuous (zero).
 *
 * Defaults (paper Table A4): ks = 5e7 N/m, delta = 1e-5 m, f = 0.1. */
#ifndef ROTORSFD_RUB_H
#define ROTORSFD_RUB_H

#include "rotorsfd/export.h"

RSFD_EXTERN_C_BEGIN

typedef struct rsfd_rub rsfd_rub;

typedef enum rsfd_rub_param {
  RSFD_RUB_STIFFNESS = 1,  /* contact stiffness ks, N/m, >= 0 */
  RSFD_RUB_GAP = 2,        /* radial gap delta, m, > 0 */
  RSFD_RUB_FRICTION = 3    /* Coulomb friction coefficient f, >= 0 */
} rsfd_rub_param;

RSFD_API int rsfd_rub_create(rsfd_rub **out);
RSFD_API void rsfd_rub_destroy(rsfd_rub *r);
RSFD_API int rsfd_rub_clone(const rsfd_rub *r, rsfd_rub **out);
RSFD_API int rsfd_rub_set(rsfd_rub *r, rsfd_rub_param p, double value);
RSFD_API int rsfd_rub_get(const rsfd_rub *r, rsfd_rub_param p, double *value);
RSFD_API int rsfd_rub_param_bounds(rsfd_rub_param p, double *lo, double *hi);
RSFD_API const char *rsfd_rub_errmsg(const rsfd_rub *r);

/* Force on the rotor (N) at the displacement (x, y) (m) from the stator centre.
 * RSFD_ENONFINITE for non-finite inputs or a force that overflows, f untouched. */
RSFD_API int rsfd_rub_force(const rsfd_rub *r, double x, double y, double f[2]);

RSFD_EXTERN_C_END

#endif /* ROTORSFD_RUB_H */
