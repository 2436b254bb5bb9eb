/* Classical fourth-order Runge–Kutta, fixed step (the paper's integrator).
 * The slopes are accumulated as they are computed (acc = k1 + 2 k2 + 2 k3 +
 * k4), so a step holds three work vectors instead of five. */
#include <stdlib.h>

#include "integrator.h"
#include "rotorsfd/status.h"

int rsfd_rk4_alloc(rsfd_rk4 *w, int n) {
  w->n = n;
  const size_t sz = (size_t)(n > 0 ? n : 1) * sizeof(double);
  w->k = malloc(sz);
  w->acc = malloc(sz);
  w->yt = malloc(sz);
  if (!w->k || !w->acc || !w->yt) {
    rsfd_rk4_free(w);
    return RSFD_ENOMEM;
  }
  return RSFD_OK;
}

void rsfd_rk4_free(rsfd_rk4 *w) {
  free(w->k);
  free(w->acc);
  free(w->yt);
  w->k = w->acc = w->yt = NULL;
}

int rsfd_rk4_step(rsfd_rk4 *w, rsfd_system *sys, double t, double t1, double *y, double *tfail) {
  const int n = w->n;
  double *k = w->k, *acc = w->acc, *yt = w->yt;
  /* the end time is t1 itself, not t + h, so that the next step's first
   * evaluation falls on the same time (the angle cache then holds) */
  const double h = t1 - t, h2 = 0.5 * h, tm = t + h2;
  int rc;
  rsfd_system_prepare_step(sys, t, tm, t1);
  /* stage 1 */
  if ((rc = rsfd_system_rhs(sys, t, y, k)) != RSFD_OK) goto fail_t;
  for (int i = 0; i < n; ++i) {
    acc[i] = k[i];
    yt[i] = y[i] + h2 * k[i];
  }
  /* stage 2 */
  if ((rc = rsfd_system_rhs(sys, tm, yt, k)) != RSFD_OK) goto fail_mid;
  for (int i = 0; i < n; ++i) {
    acc[i] += 2.0 * k[i];
    yt[i] = y[i] + h2 * k[i];
  }
  /* stage 3 */
  if ((rc = rsfd_system_rhs(sys, tm, yt, k)) != RSFD_OK) goto fail_mid;
  for (int i = 0; i < n; ++i) {
    acc[i] += 2.0 * k[i];
    yt[i] = y[i] + h * k[i];
  }
  /* stage 4 */
  if ((rc = rsfd_system_rhs(sys, t1, yt, k)) != RSFD_OK) {
    *tfail = t1;
    return rc;
  }
  const double h6 = h / 6.0;
  for (int i = 0; i < n; ++i) y[i] += h6 * (acc[i] + k[i]);
  return RSFD_OK;
fail_mid:
  *tfail = tm;
  return rc;
fail_t:
  *tfail = t;
  return rc;
}
