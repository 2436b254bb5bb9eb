/* Internal: the rub-impact force (paper eqs. 3–4, docs/model.md
 * "Rub-impact"), written once. The element's own call (rsfd_rub_eval in
 * rub.c) and the right-hand side's inlined rub (single_kernels.h) both call
 * rsfd_rub_kernel_force, so the force a simulation uses is this file's, to
 * the bit. */
#ifndef RSFD_RUB_KERNEL_H
#define RSFD_RUB_KERNEL_H

#include <math.h>

#include "core/norm2.h"

/* The force on the rotor at (x, y) from the stator's centre: gap delta,
 * friction coefficient fr, contact stiffness ks. Returns 0 out of contact
 * (f is then zero: eq. 3), 1 in contact. */
static inline int rsfd_rub_kernel_force(double delta, double fr, double ks, double x, double y,
                                        double f[2]) {
  const double e2 = x * x + y * y;
  const double e = rsfd_norm2(x, y, e2);
  if (!(e >= delta) || e == 0) {
    f[0] = f[1] = 0.0;
    return 0;
  }
  const double g = ks * (e - delta) / e; /* FN / e */
  f[0] = -g * (x - fr * y);              /* eq. 4 */
  f[1] = -g * (fr * x + y);
  return 1;
}

#endif /* RSFD_RUB_KERNEL_H */
