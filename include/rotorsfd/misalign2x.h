/* rotorsfd — kinematic 2X misalignment force of a gear coupling.
 *
 * The model most of the misalignment literature uses instead of a tooth-by-
 * tooth mesh: the kinematics of a misaligned gear coupling make the centre of
 * its floating sleeve (mass m) run round a circle of radius dE at twice the
 * shaft speed, which loads the hub with the inertia force
 *     F = -2 m dE omega^2 (sin 2 phi, cos 2 phi),   phi = shaft angle = omega t.
 * The radius comes from the parallel offset dY and the angular misalignment
 * da (rad) across the sleeve's length dL:
 *     dE = dY / 2 + (dL / 2) tan(da / 2).
 * (Kinematic analysis of gear-coupling misalignment after Xu & Marangoni,
 * J. Sound Vib. 176 (1994), and Li & Yu, J. Sound Vib. 243 (2001); see
 * docs/model.md.) The force does not depend on the lateral motion: it is a
 * pure 2X excitation, the textbook signature of misalignment.
 *
 * Defaults: m = 1 kg (a coupling hub of the reference model), dY = 3e-4 m,
 * da = 0, dL = 0.1 m. */
#ifndef ROTORSFD_MISALIGN2X_H
#define ROTORSFD_MISALIGN2X_H

#include "rotorsfd/export.h"

RSFD_EXTERN_C_BEGIN

typedef struct rsfd_misalign2x rsfd_misalign2x;

typedef enum rsfd_misalign2x_param {
  RSFD_MISALIGN2X_MASS = 1,      /* sleeve (hub) mass m, kg, >= 0 */
  RSFD_MISALIGN2X_PARALLEL = 2,  /* parallel offset dY, m, >= 0 */
  RSFD_MISALIGN2X_ANGULAR = 3,   /* angular misalignment da, rad, [0, pi/2) */
  RSFD_MISALIGN2X_LENGTH = 4     /* sleeve length dL, m, >= 0 */
} rsfd_misalign2x_param;

RSFD_API int rsfd_misalign2x_create(rsfd_misalign2x **out);
RSFD_API void rsfd_misalign2x_destroy(rsfd_misalign2x *m);
RSFD_API int rsfd_misalign2x_clone(const rsfd_misalign2x *m, rsfd_misalign2x **out);
RSFD_API int rsfd_misalign2x_set(rsfd_misalign2x *m, rsfd_misalign2x_param p, double value);
RSFD_API int rsfd_misalign2x_get(const rsfd_misalign2x *m, rsfd_misalign2x_param p,
                                 double *value);
RSFD_API int rsfd_misalign2x_param_bounds(rsfd_misalign2x_param p, double *lo, double *hi);
RSFD_API const char *rsfd_misalign2x_errmsg(const rsfd_misalign2x *m);

/* The radius dE (m) from the current parameters. RSFD_EINVAL for a NULL
 * argument, RSFD_ENONFINITE (radius untouched) if it is not finite. */
RSFD_API int rsfd_misalign2x_get_radius(const rsfd_misalign2x *m, double *radius);
/* The same as a bare double, NaN for NULL. */
RSFD_API double rsfd_misalign2x_radius(const rsfd_misalign2x *m)
    RSFD_DEPRECATED("use rsfd_misalign2x_get_radius");

/* Force on the hub (N) at the shaft angle (rad) and shaft speed omega (rad/s).
 * RSFD_ENONFINITE for non-finite inputs or a force that overflows, f untouched. */
RSFD_API int rsfd_misalign2x_force(const rsfd_misalign2x *m, double shaft_angle,
                                   double omega, double f[2]);

RSFD_EXTERN_C_END

#endif /* ROTORSFD_MISALIGN2X_H */
