/* Internal: the Hertzian ball bearing's force (paper eq. 15, docs/model.md
 * "Hertzian ball bearing"), written once. The element's own calls
 * (rsfd_bearing_force and rsfd_bearing_eval in bearing.c) and the right-hand
 * side's bearing pair (pair_kernels.h) both run rsfd_bearing_kernel_force,
 * on one bearing or on two of one ball count and cage angle in the lanes of
 * a vector (core/simd2.h), so the force a simulation uses is this file's, to
 * the bit.
 *
 * The sum runs in the frame turning with the cage: with (u, w) the
 * displacement turned by minus the cage angle, ball i at angle a_i = 2 pi i
 * / n deflects by delta_i = (u cos a_i + w sin a_i) cos(alpha) - gamma; the
 * sums A = sum q_i cos a_i, B = sum q_i sin a_i, q_i = Cb delta_i^1.5
 * H(delta_i), turned back by the cage angle give F. The loop has no
 * trigonometry and no dependency between balls. */
#ifndef RSFD_BEARING_KERNEL_H
#define RSFD_BEARING_KERNEL_H

#include <math.h>

#include "core/simd2.h"

/* The force on the inner ring for its displacement (x, y) relative to the
 * outer ring, lane by lane: cb the Hertz constant, gamma the clearance, ca
 * cos(alpha); dir the n balls' (cos a_i, sin a_i) at cage angle 0, 2 n
 * entries; cc, sc the cage angle's cosine and sine (one cage for the lanes). */
static inline void rsfd_bearing_kernel_force(rsfd_lanes cb, rsfd_lanes gamma, rsfd_lanes ca,
                                             const rsfd_lanes *dir, int n, rsfd_lanes x,
                                             rsfd_lanes y, double cc, double sc,
                                             rsfd_lanes *fx, rsfd_lanes *fy) {
  const rsfd_lanes c = rsfd_lanes_dup(cc), s = rsfd_lanes_dup(sc);
  const rsfd_lanes u = (x * c + y * s) * ca, w = (y * c - x * s) * ca;
  rsfd_lanes A = rsfd_lanes_dup(0.0), B = A;
  for (int i = 0; i < n; ++i) {
    const rsfd_lanes ci = dir[2 * i], si = dir[2 * i + 1];
    const rsfd_lanes delta = u * ci + w * si - gamma;
    /* most balls are out of the load zone (in both lanes), and a square
     * root is the costliest instruction here (a vector one about 8 cycles
     * of throughput): skip them, whose terms would add +0 */
    if (!rsfd_lanes_any_positive(delta)) continue;
    const rsfd_lanes d = rsfd_lanes_max0(delta);
    const rsfd_lanes q = cb * d * rsfd_lanes_sqrt(d);
    A += q * ci;
    B += q * si;
  }
  /* the inner ring receives -F */
  *fx = -(c * A - s * B);
  *fy = -(s * A + c * B);
}

/* The force's Jacobian d F / d(x, y) (row-major 2 x 2) for one bearing, its
 * parameters as above (dir's lane 0 read): d q_i / d(x cos t_i + y sin t_i)
 * = 1.5 Cb sqrt(delta_i) cos(alpha), summed as the tensor t_i t_i^T in the
 * cage frame, then turned back, K = R Kc R^T with R the rotation by the cage
 * angle. */
static inline void rsfd_bearing_kernel_jacobian(double cb, double gamma, double ca,
                                                const rsfd_lanes *dir, int n, double x, double y,
                                                double cc, double sc, double jac[4]) {
  const double u = (x * cc + y * sc) * ca, w = (y * cc - x * sc) * ca;
  double kuu = 0, kuw = 0, kww = 0;
  for (int i = 0; i < n; ++i) {
    const double ci = rsfd_lanes_at(dir[2 * i], 0), si = rsfd_lanes_at(dir[2 * i + 1], 0);
    const double delta = u * ci + w * si - gamma;
    if (delta <= 0) continue;
    const double dq = 1.5 * cb * sqrt(delta) * ca;
    kuu += dq * ci * ci;
    kuw += dq * ci * si;
    kww += dq * si * si;
  }
  const double kxx = cc * cc * kuu - 2 * cc * sc * kuw + sc * sc * kww;
  const double kyy = sc * sc * kuu + 2 * cc * sc * kuw + cc * cc * kww;
  const double kxy = cc * sc * (kuu - kww) + (cc * cc - sc * sc) * kuw;
  jac[0] = -kxx;
  jac[1] = -kxy;
  jac[2] = -kxy;
  jac[3] = -kyy;
}

#endif /* RSFD_BEARING_KERNEL_H */
