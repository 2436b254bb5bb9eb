/* rotorsfd — gear (spline) coupling misalignment meshing force (paper eqs. 5–12).
 *
 * The coupling joins hub A and hub B. Their offset, plus the static
 * misalignment e0, is
 *     d = (xA - xB, yA - yB) + e0.
 * The misalignment vector (x, y) of eq. 9 depends on the kinematics:
 *   RSFD_COUPLING_SLEEVE (default; docs/model.md rev 3): the floating sleeve's
 *     centre, (x, y) = (d . n) n, n = (cos(w t + beta0), sin(w t + beta0)) the
 *     sleeve's sliding line turning with the shaft; beta0 follows the
 *     direction of e0 unless set (RSFD_COUPLING_SLEEVE_PHASE);
 *   RSFD_COUPLING_PROJECTION (rev 2): (x, y) = d.
 * Tooth i = 1..z has arm Li, stiffness KLi and line of action at
 *     theta_i = 2 pi (i - 1) / z + shaft_angle.
 * The torque T deflects the teeth by phi = T / sum_i Li KLi (R + Li) (eq. 6);
 * the misalignment's projection on tooth i's line of action adds to it:
 *     FLi = (phi Li + x cos theta_i + y sin theta_i) KLi          (eq. 10)
 *     F = (sum_i FLi cos theta_i, sum_i FLi sin theta_i)          (eqs. 11–12)
 * rsfd_coupling_force() returns the force ON HUB A, -F; hub B receives +F.
 *
 * For identical teeth (z >= 3) the torque term sums to zero and
 *     sleeve:      F = (z/2) KL (d . n) n — with d = e0, a static force
 *                  (z/4) KL |e0| along e0 plus a forward 2X force of the same
 *                  size, (z/4) KL |e0| (cos(2 w t + beta0), sin(2 w t + beta0))
 *                  when beta0 is e0's direction: the misalignment's signature;
 *     projection:  F = (z/2) KL d, an isotropic spring with a static offset.
 * Uneven tooth stiffness (set per tooth) brings T, R and Li into the force;
 * the tooth sum, not these closed forms, is what is computed.
 *
 * Defaults (paper Table A5; KL, e0 and the kinematics assumed): z = 14,
 * Li = 3.07e-3 m, R = 6.95e-2 m, T = 1000 N m, KLi = 1e5 N/m, e0 = (0, 3e-4) m,
 * sleeve kinematics with beta0 = atan2(e0y, e0x) = pi/2. */
#ifndef ROTORSFD_COUPLING_H
#define ROTORSFD_COUPLING_H

#include "rotorsfd/export.h"

RSFD_EXTERN_C_BEGIN

typedef struct rsfd_coupling rsfd_coupling;

/* What the misalignment vector of eq. 9 is (values of RSFD_COUPLING_KINEMATICS). */
typedef enum rsfd_coupling_kinematics {
  RSFD_COUPLING_SLEEVE = 0,    /* the floating sleeve's centre (d . n) n (rev 3, default) */
  RSFD_COUPLING_PROJECTION = 1 /* the hub offset d itself (rev 2: no 2X forcing) */
} rsfd_coupling_kinematics;

typedef enum rsfd_coupling_param {
  RSFD_COUPLING_TEETH = 1,           /* z, integer 1..4096; changing it resets every
                                        tooth to the value last set through
                                        RSFD_COUPLING_TOOTH_STIFFNESS (default 1e5) */
  RSFD_COUPLING_ARM = 2,             /* meshing distance Li, m, > 0 */
  RSFD_COUPLING_ROOT_RADIUS = 3,     /* root circle radius R, m, > 0 */
  RSFD_COUPLING_TORQUE = 4,          /* transmitted torque T, N m, any finite value */
  RSFD_COUPLING_OFFSET_X = 5,        /* static misalignment e0 x, m, finite */
  RSFD_COUPLING_OFFSET_Y = 6,        /* static misalignment e0 y, m, finite */
  RSFD_COUPLING_TOOTH_STIFFNESS = 7, /* set: every tooth's KLi (N/m, > 0);
                                        get: the mean KLi over the teeth */
  RSFD_COUPLING_KINEMATICS = 8,      /* an rsfd_coupling_kinematics, default SLEEVE */
  RSFD_COUPLING_SLEEVE_PHASE = 9,    /* beta0, rad, finite: set fixes it (and sets
                                        SLEEVE_PHASE_FROM_OFFSET to 0); get: the
                                        phase in use. Only beta0 modulo pi matters */
  RSFD_COUPLING_SLEEVE_PHASE_FROM_OFFSET = 10 /* 1 (default): beta0 = atan2(e0y, e0x),
                                        following e0 as it changes; 0: beta0 as set
                                        (setting 0 keeps the phase in use) */
} rsfd_coupling_param;

RSFD_API int rsfd_coupling_create(rsfd_coupling **out);
RSFD_API void rsfd_coupling_destroy(rsfd_coupling *c);
RSFD_API int rsfd_coupling_clone(const rsfd_coupling *c, rsfd_coupling **out);
RSFD_API int rsfd_coupling_set(rsfd_coupling *c, rsfd_coupling_param p, double value);
RSFD_API int rsfd_coupling_get(const rsfd_coupling *c, rsfd_coupling_param p, double *value);
RSFD_API int rsfd_coupling_param_bounds(rsfd_coupling_param p, double *lo, double *hi);
RSFD_API const char *rsfd_coupling_errmsg(const rsfd_coupling *c);

/* Stiffness KLi of one tooth, tooth = 0 .. z-1 (tooth 0 is the paper's i = 1). */
RSFD_API int rsfd_coupling_set_tooth_stiffness(rsfd_coupling *c, int tooth, double k);
RSFD_API int rsfd_coupling_get_tooth_stiffness(const rsfd_coupling *c, int tooth, double *k);

/* Torsional deflection angle phi of eq. 6, rad. RSFD_EINVAL for a NULL
 * argument, RSFD_ENONFINITE (phi untouched) if it is not finite. */
RSFD_API int rsfd_coupling_get_deflection_angle(const rsfd_coupling *c, double *phi);
/* The same as a bare double, NaN for NULL. */
RSFD_API double rsfd_coupling_deflection_angle(const rsfd_coupling *c)
    RSFD_DEPRECATED("use rsfd_coupling_get_deflection_angle");

/* Force on hub A (N) for the hubs' relative displacement (x, y) = (xA - xB,
 * yA - yB) in m (e0 is added inside) and the shaft angle in rad.
 * RSFD_ENONFINITE for non-finite inputs or a force that overflows (phi of
 * eq. 6 for tooth stiffnesses near DBL_MIN), f untouched. */
RSFD_API int rsfd_coupling_force(const rsfd_coupling *c, double x, double y,
                                 double shaft_angle, double f[2]);

RSFD_EXTERN_C_END

#endif /* ROTORSFD_COUPLING_H */
