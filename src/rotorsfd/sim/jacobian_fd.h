/* Internal: the Jacobian of a system's first-order right-hand side
 * y' = f(t, y) = (v, M^-1 F(t, q, v)) by central differences, the one
 * linearisation both the step check (step_check.c) and the public
 * rsfd_sim_jacobian use.
 *
 * Steps: RSFD_FD_DQ = 1e-9 m on every displacement, RSFD_FD_DV = 1e-6 m/s on
 * every velocity (why those, step_check.c's header), and RSFD_FD_DT =
 * 1e-6 / w s on the time, the shaft turning by a microradian: the forces
 * depend on t through the angles w t (unbalance, ball and tooth positions, the
 * 2X force) and user elements, and a microradian is far below any of their
 * periods (the fastest, a bearing's varying compliance at about 3X, turns by
 * 3e-6 rad) while the rounding of F stays below eps |F| / 1e-6 = 2e-10 |F|
 * per radian. A derivative in y is (F(+) - F(-)) / (2 step), the step as
 * given (the perturbed values round by 2e-16 |y|, 2e-11 of the step for a
 * displacement of 1e-4 m or a velocity of 0.1 m/s); the one in t divides by
 * the difference of the rounded times, which at late times is not 2 dt. */
#ifndef RSFD_JACOBIAN_FD_H
#define RSFD_JACOBIAN_FD_H

#include <stddef.h>

#include "model/system.h"

#define RSFD_FD_DQ 1e-9 /* m */
#define RSFD_FD_DV 1e-6 /* m/s */
#define RSFD_FD_DT 1e-6 /* rad of shaft turn: the time step is RSFD_FD_DT / w */

/* df/dy at (t, y), n = 2 * sys->ndof, into the n x n matrix A whose entry
 * (row i, column j) is A[i * rs + j * cs] (row major: rs = n, cs = 1; column
 * major: rs = 1, cs = n); every entry is written. y is perturbed in place and
 * restored; Fp, Fm are work vectors of sys->ndof. Returns the first failing
 * force evaluation's status (sys->failed_element set), RSFD_ENONFINITE for a
 * non-finite derivative, or RSFD_OK; A is partly written on failure. */
int rsfd_fd_jacobian(rsfd_system *sys, double t, double *y, double *Fp, double *Fm, double *A,
                     size_t rs, size_t cs);

/* df/dt at (t, y) into dfdt[0 .. n): 0 for the displacements' rows. Same
 * work vectors and statuses. */
int rsfd_fd_time_derivative(rsfd_system *sys, double t, const double *y, double *Fp,
                            double *Fm, double *dfdt);

#endif /* RSFD_JACOBIAN_FD_H */
