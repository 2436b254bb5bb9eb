/* rotorsfd — Hertzian ball bearing (paper eq. 15).
 *
 * The bearing sits between an inner-ring station s and an outer-ring station
 * o. With the relative displacement (x, y) = (x_s - x_o, y_s - y_o) and ball
 * i = 1..n at angle
 *     theta_i = 2 pi (i - 1) / n + cage_angle,
 *     cage_angle = shaft_angle * Ri / (Ri + Ro),
 * each ball deflects by delta_i = (x cos theta_i + y sin theta_i) cos(alpha)
 * - gamma and carries Cb delta_i^(3/2) only when delta_i > 0 (Heaviside H).
 * The contact force is
 *     F = sum_i Cb delta_i^(3/2) H(delta_i) (cos theta_i, sin theta_i).
 * rsfd_bearing_force() returns the force ON THE INNER RING, -F; the outer
 * ring receives +F. Shaft angle (rad) is omega t for a constant speed.
 *
 * The ball pass makes the stiffness vary at the varying-compliance (VC)
 * frequency n * omega_cage = n * omega * Ri / (Ri + Ro).
 *
 * Defaults (paper Table A3; Ri, Ro assumed): n = 7, Cb = 5e9 N/m^1.5,
 * gamma = 3e-6 m, alpha = 0, Ri = 0.02 m, Ro = 0.03 m. */
#ifndef ROTORSFD_BEARING_H
#define ROTORSFD_BEARING_H

#include "rotorsfd/export.h"

RSFD_EXTERN_C_BEGIN

typedef struct rsfd_bearing rsfd_bearing;

/* Parameters. Values are explicit and stable; integer parameters are passed as
 * doubles holding an integer. Every parameter has inclusive bounds, see
 * rsfd_bearing_param_bounds(). */
typedef enum rsfd_bearing_param {
  RSFD_BEARING_BALLS = 1,         /* n, number of balls, integer 1..1024 */
  RSFD_BEARING_CB = 2,            /* Hertz contact stiffness Cb, N/m^1.5, > 0 */
  RSFD_BEARING_CLEARANCE = 3,     /* radial clearance gamma, m, >= 0 */
  RSFD_BEARING_CONTACT_ANGLE = 4, /* contact angle alpha, rad, [0, pi/2) */
  RSFD_BEARING_R_INNER = 5,       /* inner raceway radius Ri, m, > 0 */
  RSFD_BEARING_R_OUTER = 6        /* outer raceway radius Ro, m, > 0 */
} rsfd_bearing_param;

/* Create a bearing with the reference model's defaults. On failure *out is
 * NULL and RSFD_ENOMEM (or RSFD_EINVAL for out == NULL) is returned. */
RSFD_API int rsfd_bearing_create(rsfd_bearing **out);
/* Free a bearing. NULL is a no-op. */
RSFD_API void rsfd_bearing_destroy(rsfd_bearing *b);
/* A new, independent copy of b (for another thread). */
RSFD_API int rsfd_bearing_clone(const rsfd_bearing *b, rsfd_bearing **out);

/* Set a parameter. A rejected value leaves the bearing unchanged, returns
 * RSFD_EINVAL and records a message naming the parameter. */
RSFD_API int rsfd_bearing_set(rsfd_bearing *b, rsfd_bearing_param p, double value);
RSFD_API int rsfd_bearing_get(const rsfd_bearing *b, rsfd_bearing_param p, double *value);
/* Inclusive bounds of a parameter (a strictly positive parameter has the
 * smallest normal double as its lower bound). */
RSFD_API int rsfd_bearing_param_bounds(rsfd_bearing_param p, double *lo, double *hi);
/* Message of the last call on b that failed ("" until one fails); a call that
 * succeeds leaves it as it was (docs/api-conventions.md, "Status codes and
 * messages"). The pointer stays valid until b is destroyed. */
RSFD_API const char *rsfd_bearing_errmsg(const rsfd_bearing *b);

/* Force on the inner ring, f[0] = x, f[1] = y, in N, for the relative
 * displacement (x, y) in m and the shaft angle in rad. Thread-safe on a shared
 * const bearing. Returns RSFD_ENONFINITE for non-finite inputs or a force
 * that overflows (Cb delta^1.5 for a large enough displacement), f untouched. */
RSFD_API int rsfd_bearing_force(const rsfd_bearing *b, double x, double y,
                                double shaft_angle, double f[2]);
/* The same force and its Jacobian with respect to (x, y) of the force on the
 * inner ring: jac = {dfx/dx, dfx/dy, dfy/dx, dfy/dy} (row major), N/m. */
RSFD_API int rsfd_bearing_force_jacobian(const rsfd_bearing *b, double x, double y,
                                         double shaft_angle, double f[2],
                                         double jac[4]);

/* omega_cage / omega = Ri / (Ri + Ro). RSFD_EINVAL for a NULL argument,
 * RSFD_ENONFINITE (ratio untouched) if it is not finite. */
RSFD_API int rsfd_bearing_get_cage_ratio(const rsfd_bearing *b, double *ratio);
/* Varying-compliance frequency n * omega * Ri / (Ri + Ro), in the unit of
 * omega. RSFD_EINVAL for a NULL argument, RSFD_ENONFINITE (freq untouched)
 * for a non-finite omega or result. */
RSFD_API int rsfd_bearing_get_vc_frequency(const rsfd_bearing *b, double omega, double *freq);
/* The same as bare doubles, NaN for a NULL bearing. */
RSFD_API double rsfd_bearing_cage_ratio(const rsfd_bearing *b)
    RSFD_DEPRECATED("use rsfd_bearing_get_cage_ratio");
RSFD_API double rsfd_bearing_vc_frequency(const rsfd_bearing *b, double omega)
    RSFD_DEPRECATED("use rsfd_bearing_get_vc_frequency");

RSFD_EXTERN_C_END

#endif /* ROTORSFD_BEARING_H */
