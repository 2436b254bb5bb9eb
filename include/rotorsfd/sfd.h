/* rotorsfd — short-bearing squeeze film damper, pi-film (paper eqs. 13–14).
 *
 * The damper journal (the bearing's outer ring) moves at (x, y) with velocity
 * (vx, vy) relative to the housing. With e = |(x, y)| and radial clearance c:
 *     eps = e / c,  epsdot = (x vx + y vy) / (c e),  epsOmega = (x vy - y vx) / (c e)
 *     theta1 = pi - atan2(epsdot, epsOmega)
 * (theta measured from the maximum film thickness; the film carries pressure
 * on theta in [theta1, theta1 + pi], the half being squeezed) and
 *     I1 = int cos^2 / (1 + eps cos)^3,  I2 = int sin cos / (1 + eps cos)^3,
 *     I3 = int sin^2 / (1 + eps cos)^3  over [theta1, theta1 + pi],
 *     K = mu Rs L^3 / c^2,  Fr = -K (epsdot I1 + epsOmega I2),
 *     Ft = -K (epsdot I2 + epsOmega I3),
 *     Fx = (x Fr - y Ft) / e,  Fy = (y Fr + x Ft) / e.
 * rsfd_sfd_force() returns (Fx, Fy), the film force ON THE JOURNAL.
 *
 * I1..I3 are computed either in closed form (default; Booker's integrals,
 * evaluated through the substitution that makes them polynomial, exact for
 * any theta1 and stable as eps -> 0) or by Gauss–Legendre quadrature of a
 * selectable order, the paper's way (optionally split at theta = pi, the
 * minimum film, where the integrand peaks). Below e = 1e-12 c the force is the
 * e -> 0 limit -(pi/2) K / c (vx, vy). eps >= 1 is RSFD_ETOUCH, never a number.
 * An uncavitated (full 2 pi) film is available as an option.
 *
 * Defaults (paper Table A2 and Table 1): Rs = 0.03 m, L = 0.011 m,
 * c = 8e-5 m, mu = 0.02 Pa s, closed-form integrals. */
#ifndef ROTORSFD_SFD_H
#define ROTORSFD_SFD_H

#include "rotorsfd/export.h"

RSFD_EXTERN_C_BEGIN

typedef struct rsfd_sfd rsfd_sfd;

/* Which part of the film carries pressure (values of RSFD_SFD_FILM). */
typedef enum rsfd_sfd_film {
  RSFD_SFD_PI_FILM = 0,   /* cavitated: only the squeezed half, [theta1, theta1 + pi]
                             (the paper's model, the default) */
  RSFD_SFD_FULL_FILM = 1  /* uncavitated: the whole film, [theta1, theta1 + 2 pi];
                             pressure may go negative; no radial stiffness for a
                             circular centred orbit */
} rsfd_sfd_film;

/* How I1..I3 are computed (values of RSFD_SFD_METHOD). */
typedef enum rsfd_sfd_method {
  RSFD_SFD_CLOSED_FORM = 0,
  RSFD_SFD_GAUSS_LEGENDRE = 1
} rsfd_sfd_method;

typedef enum rsfd_sfd_param {
  RSFD_SFD_RADIUS = 1,      /* damper radius Rs, m, > 0 */
  RSFD_SFD_LENGTH = 2,      /* damper length L, m, > 0 */
  RSFD_SFD_CLEARANCE = 3,   /* radial clearance c (the paper's CS), m, > 0 */
  RSFD_SFD_VISCOSITY = 4,   /* oil viscosity mu_s, Pa s, > 0 */
  RSFD_SFD_METHOD = 5,      /* an rsfd_sfd_method */
  RSFD_SFD_QUAD_ORDER = 6,  /* Gauss–Legendre points per panel, 1..1024, default 16 */
  RSFD_SFD_QUAD_SPLIT = 7,  /* 1: split the interval at theta = pi when inside
                               (default), 0: one panel (the paper's way) */
  RSFD_SFD_FILM = 8         /* an rsfd_sfd_film, default RSFD_SFD_PI_FILM */
} rsfd_sfd_param;

RSFD_API int rsfd_sfd_create(rsfd_sfd **out);
RSFD_API void rsfd_sfd_destroy(rsfd_sfd *s);
RSFD_API int rsfd_sfd_clone(const rsfd_sfd *s, rsfd_sfd **out);
/* A rejected value leaves s unchanged; RSFD_ENOMEM is possible for a new
 * quadrature order (its nodes are tabulated in the handle). */
RSFD_API int rsfd_sfd_set(rsfd_sfd *s, rsfd_sfd_param p, double value);
RSFD_API int rsfd_sfd_get(const rsfd_sfd *s, rsfd_sfd_param p, double *value);
RSFD_API int rsfd_sfd_param_bounds(rsfd_sfd_param p, double *lo, double *hi);
RSFD_API const char *rsfd_sfd_errmsg(const rsfd_sfd *s);

/* Film force on the journal (N) for its displacement (m) and velocity (m/s)
 * relative to the housing. RSFD_ETOUCH if e >= c, RSFD_ENONFINITE for
 * non-finite inputs or a force that overflows (K = mu Rs L^3 / c^2 times a
 * velocity up to DBL_MAX); f is untouched on error. Thread-safe on a const
 * handle. rsfd_sfd_integrals and rsfd_sfd_linear_coefficients likewise
 * return RSFD_ENONFINITE rather than an overflowed value. */
RSFD_API int rsfd_sfd_force(const rsfd_sfd *s, double x, double y, double vx,
                            double vy, double f[2]);

/* The integrals integrals[0..2] = I1, I2, I3 over [theta1, theta1 + pi] (pi-film) or
 * [theta1, theta1 + 2 pi] (full film) at the eccentricity ratio eps in
 * [0, 1), by the handle's method. */
RSFD_API int rsfd_sfd_integrals(const rsfd_sfd *s, double eps, double theta1,
                                double integrals[3]);

/* Linearised coefficients for a circular centred orbit of eccentricity ratio
 * eps in [0, 1) and whirl speed whirl (rad/s) — the quantities rotordynamics
 * codes such as ROSS tabulate for the short damper:
 *     stiffness k = -Fr / e,   damping c = -Ft / (e whirl),
 * cavitated (pi-film):  k = 2 mu Rs L^3 eps whirl / (c^3 (1 - eps^2)^2),
 *                       c = pi mu Rs L^3 / (2 c^3 (1 - eps^2)^(3/2));
 * uncavitated (full):   k = 0,  c = pi mu Rs L^3 / (c^3 (1 - eps^2)^(3/2))
 * (k in N/m, c in N s/m). Either output pointer may be NULL. */
RSFD_API int rsfd_sfd_linear_coefficients(const rsfd_sfd *s, double eps, double whirl,
                                          double *stiffness, double *damping);

RSFD_EXTERN_C_END

#endif /* ROTORSFD_SFD_H */
