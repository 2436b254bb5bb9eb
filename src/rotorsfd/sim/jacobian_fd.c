/* The central-difference Jacobian of the right-hand side (jacobian_fd.h). */
#include "jacobian_fd.h"

#include <math.h>

#include "rotorsfd/status.h"

int rsfd_fd_jacobian(rsfd_system *sys, double t, double *y, double *Fp, double *Fm, double *A,
                     size_t rs, size_t cs) {
  const int nd = sys->ndof, n = 2 * nd;
  int rc = RSFD_OK;
  /* column j: the slopes' derivatives with respect to y_j */
  for (int j = 0; rc == RSFD_OK && j < n; ++j) {
    const double d = j < nd ? RSFD_FD_DQ : RSFD_FD_DV, yj = y[j];
    y[j] = yj + d;
    rc = rsfd_system_forces(sys, t, y, y + nd, Fp);
    y[j] = yj - d;
    if (rc == RSFD_OK) rc = rsfd_system_forces(sys, t, y, y + nd, Fm);
    y[j] = yj;
    /* dq/dt = v: the identity in the upper right block */
    for (int i = 0; i < nd; ++i) A[(size_t)i * rs + (size_t)j * cs] = j == nd + i ? 1.0 : 0.0;
    for (int i = 0; rc == RSFD_OK && i < nd; ++i) {
      const double a = sys->minvd[i] * (Fp[i] - Fm[i]) / (2.0 * d);
      if (!isfinite(a)) rc = RSFD_ENONFINITE;
      A[(size_t)(nd + i) * rs + (size_t)j * cs] = a;
    }
  }
  return rc;
}

int rsfd_fd_time_derivative(rsfd_system *sys, double t, const double *y, double *Fp,
                            double *Fm, double *dfdt) {
  const int nd = sys->ndof;
  const double dt = RSFD_FD_DT / sys->omega, tp = t + dt, tm = t - dt;
  /* the times as rounded: at t = 1 s an ulp of t is 2e-7 of dt = 1e-9 s */
  const double span = tp - tm;
  int rc = rsfd_system_forces(sys, tp, y, y + nd, Fp);
  if (rc == RSFD_OK) rc = rsfd_system_forces(sys, tm, y, y + nd, Fm);
  for (int i = 0; rc == RSFD_OK && i < nd; ++i) {
    const double a = sys->minvd[i] * (Fp[i] - Fm[i]) / span;
    if (!isfinite(a)) rc = RSFD_ENONFINITE;
    dfdt[i] = 0.0;
    dfdt[nd + i] = a;
  }
  return rc;
}
