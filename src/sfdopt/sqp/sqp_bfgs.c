/* Damped BFGS update of the Lagrangian Hessian approximation: Powell (1978),
 * "A fast algorithm for nonlinearly constrained optimization calculations",
 * Lecture Notes in Mathematics 630, eqs. (5.8)–(5.10).
 *
 * The Hessian of the Lagrangian need not be positive definite, so s'y may be
 * small or negative; Powell replaces y by eta = theta y + (1 - theta) B s
 * with theta chosen so that s'eta >= 0.2 s'Bs, which keeps B positive
 * definite (as the dual QP method needs) while it stays a BFGS update when
 * the curvature is good. */
#include <math.h>

#include "sqp_internal.h"

void sfdopt_sqp_bfgs_reset(size_t n, double *B, double scale) {
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) B[i * n + j] = i == j ? scale : 0;
}

int sfdopt_sqp_bfgs_update(size_t n, double *B, const double *s, double *y, double damping,
                           double *work) {
  double *Bs = work;
  double sBs = 0, sy = 0;
  for (size_t i = 0; i < n; ++i) {
    double t = 0;
    for (size_t j = 0; j < n; ++j) t += B[i * n + j] * s[j];
    Bs[i] = t;
    sBs += s[i] * t;
    sy += s[i] * y[i];
  }
  if (!(sBs > 0) || !isfinite(sy)) return 0;
  if (damping > 0) {
    if (sy < damping * sBs) { /* eq. (5.9) */
      const double theta = (1 - damping) * sBs / (sBs - sy);
      for (size_t i = 0; i < n; ++i) y[i] = theta * y[i] + (1 - theta) * Bs[i];
      sy = damping * sBs;
    }
  } else if (!(sy > 0)) {
    return 0;
  }
  /* B + eta eta' / s'eta - Bs s'B / s'Bs, eq. (5.10), kept exactly symmetric */
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j <= i; ++j) {
      const double v = B[i * n + j] + y[i] * y[j] / sy - Bs[i] * Bs[j] / sBs;
      B[i * n + j] = v;
      B[j * n + i] = v;
    }
  return 1;
}
