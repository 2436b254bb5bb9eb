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

/* The stage updates, as functions with restrict parameters (which GCC
 * honours there, and then vectorises the loops). first: accumulators start
 * from this stage's slopes instead of adding to them. */
static void stage_update(int nd, int first, double hs, const double *restrict F,
                         const double *restrict minv, const double *restrict q,
                         const double *restrict v, double *restrict accq, double *restrict accv,
                         double *restrict qt, double *restrict vt) {
  if (first) {
    for (int d = 0; d < nd; ++d) {
      const double a = F[d] * minv[d];
      accq[d] = v[d];
      accv[d] = a;
      qt[d] = q[d] + hs * v[d];
      vt[d] = v[d] + hs * a;
    }
  } else {
    for (int d = 0; d < nd; ++d) {
      const double a = F[d] * minv[d], vs = vt[d];
      accq[d] += 2.0 * vs;
      accv[d] += 2.0 * a;
      qt[d] = q[d] + hs * vs;
      vt[d] = v[d] + hs * a;
    }
  }
}

static void final_update(int nd, double h6, const double *restrict F,
                         const double *restrict minv, const double *restrict accq,
                         const double *restrict accv, const double *restrict vt,
                         double *restrict q, double *restrict v) {
  for (int d = 0; d < nd; ++d) {
    q[d] += h6 * (accq[d] + vt[d]);
    v[d] += h6 * (accv[d] + F[d] * minv[d]);
  }
}

/* The step works on the second-order structure: the slope of q is v itself,
 * so each stage computes only the forces, and one pass per stage updates
 * the q and v halves together (the same operations, in the same order, as
 * RK4 on the first-order system y = (q, v)). */
int rsfd_rk4_step(rsfd_rk4 *w, rsfd_system *sys, double t, double t1, double *y,
                  double *tfail) {
  const int nd = w->n / 2;
  double *F = w->k, *accq = w->acc, *accv = w->acc + nd;
  double *qt = w->yt, *vt = w->yt + nd;
  double *q = y, *v = y + nd;
  const double *minv = sys->minvd;
  /* the end time is t1 itself, not t + h, so that the next step's first
   * evaluation falls on the same time (the angle cache then holds) */
  const double h = t1 - t, h2 = 0.5 * h, tm = t + h2;
  int rc;
  rsfd_system_prepare_step(sys, t, tm, t1);
  if ((rc = rsfd_system_forces_step(sys, 0, t, q, v, F)) != RSFD_OK) goto fail_t;
  stage_update(nd, 1, h2, F, minv, q, v, accq, accv, qt, vt);
  if ((rc = rsfd_system_forces_step(sys, 1, tm, qt, vt, F)) != RSFD_OK) goto fail_mid;
  stage_update(nd, 0, h2, F, minv, q, v, accq, accv, qt, vt);
  if ((rc = rsfd_system_forces_step(sys, 1, tm, qt, vt, F)) != RSFD_OK) goto fail_mid;
  stage_update(nd, 0, h, F, minv, q, v, accq, accv, qt, vt);
  if ((rc = rsfd_system_forces_step(sys, 2, t1, qt, vt, F)) != RSFD_OK) {
    *tfail = t1;
    return rc;
  }
  final_update(nd, h / 6.0, F, minv, accq, accv, vt, q, v);
  return RSFD_OK;
fail_mid:
  *tfail = tm;
  return rc;
fail_t:
  *tfail = t;
  return rc;
}
