/* Internal: the force elements' evaluation calls, without argument checks
 * and with the trigonometry of the shaft and cage angles done by the caller
 * (a right-hand side evaluates each angle once for all elements, and an RK4
 * step has only two new times). The public rsfd_*_force calls check their
 * arguments and call these. The forces themselves are written once each, in
 * sfd_kernel.h, bearing_kernel.h, coupling_kernel.h and rub_kernel.h, which
 * these calls and the right-hand side's inlined kernels (pair_kernels.h,
 * single_kernels.h) share. */
#ifndef RSFD_KERNELS_H
#define RSFD_KERNELS_H

#include "rotorsfd/bearing.h"
#include "rotorsfd/coupling.h"
#include "rotorsfd/misalign2x.h"
#include "rotorsfd/rub.h"
#include "rotorsfd/sfd.h"
#include "bearing_kernel.h"
#include "coupling_kernel.h"
#include "rub_kernel.h"
#include "sfd_kernel.h"
#include "core/simd2.h"

/* cc, sc: cosine and sine of the cage angle (shaft angle * cage ratio). */
void rsfd_bearing_eval(const rsfd_bearing *b, double x, double y, double cc, double sc,
                       double f[2]);
/* The cage ratio Ri / (Ri + Ro), unchecked (rsfd_bearing_get_cage_ratio). */
double rsfd_bearing_cage(const rsfd_bearing *b);
/* The ball count; two bearings of one count and one cage ratio can be
 * evaluated as a pair. */
int rsfd_bearing_balls(const rsfd_bearing *b);
#if RSFD_HAVE_V2
/* The pair's table of ball directions (2 n entries: cos, sin of each ball's
 * angle in both lanes), filled once per simulation. */
void rsfd_bearing_pair_table(const rsfd_bearing *b, rsfd_v2 *tab);
#endif
/* What a bearing pair's kernel (pair_kernels.h) needs of each bearing. */
void rsfd_bearing_hot_params(const rsfd_bearing *b, double *cb, double *gamma, double *ca);
/* What a damper pair's kernel needs: 1 / c, K, and (returned) whether the
 * closed-form pi-film hot path applies. */
int rsfd_sfd_hot_params(const rsfd_sfd *s, double *rc, double *k);
/* RSFD_ETOUCH for e >= c; inputs are assumed finite. */
int rsfd_sfd_eval(const rsfd_sfd *s, double x, double y, double vx, double vy, double f[2]);
/* What the inlined kernels (single_kernels.h) need: of a coupling its
 * kernel's parameters (coupling_kernel.h, copied by the system); of a rub
 * its gap, friction coefficient and stiffness. */
const rsfd_coupling_kernel *rsfd_coupling_kernel_of(const rsfd_coupling *c);
void rsfd_rub_hot_params(const rsfd_rub *r, double p[3]);
/* cr, sr: cosine and sine of the shaft angle. */
void rsfd_coupling_eval(const rsfd_coupling *c, double x, double y, double cr, double sr,
                        double f[2]);
void rsfd_rub_eval(const rsfd_rub *r, double x, double y, double f[2]);
/* c2, s2: cosine and sine of twice the shaft angle. */
void rsfd_misalign2x_eval(const rsfd_misalign2x *m, double c2, double s2, double omega,
                          double f[2]);

#endif /* RSFD_KERNELS_H */
