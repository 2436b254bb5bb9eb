/* Adaptive error-controlled integration through GSL's odeiv2 (rkf45,
 * rk8pd) with the standard control on y (eps_abs + eps_rel |y|).
 *
 * GSL's default error handler aborts; none of the calls below can reach it
 * with the arguments given (dimension >= 1, consistent step and evolve
 * sizes, h > 0 towards t1 > t) except an out-of-memory inside the alloc
 * functions. A failing right-hand side is reported to GSL as GSL_EDOM, a
 * recoverable stepper failure: GSL halves the step and tries again, so a
 * trial stage that overshoots into a damper's clearance does not end the
 * run; if the step cannot shrink further the failure is real and its status
 * (kept here) is returned. A failing user callback is GSL_EBADFUNC: final. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <stdlib.h>

#include "integrator.h"
#include "rotorsfd/status.h"

struct rsfd_adaptive {
  gsl_odeiv2_step *step;
  gsl_odeiv2_control *control;
  gsl_odeiv2_evolve *evolve;
  gsl_odeiv2_system gsys;
  rsfd_system *sys;
  double h;
  int status; /* the last failing evaluation's status */
};

static int gsl_rhs(double t, const double y[], double dydt[], void *params) {
  rsfd_adaptive *a = params;
  int rc = rsfd_system_rhs(a->sys, t, y, dydt);
  if (rc == RSFD_OK) {
    /* a non-finite slope must not be accepted either */
    for (int i = 0; i < a->sys->ndof * 2; ++i)
      if (!(dydt[i] - dydt[i] == 0)) {
        a->status = RSFD_EDIVERGED;
        return GSL_EDOM;
      }
    return GSL_SUCCESS;
  }
  a->status = rc;
  return rc == RSFD_ECALLBACK ? GSL_EBADFUNC : GSL_EDOM;
}

int rsfd_adaptive_create(rsfd_adaptive **out, rsfd_system *sys, int kind, double rtol,
                         double atol, double h0) {
  rsfd_adaptive *a = calloc(1, sizeof *a);
  *out = a;
  if (!a) return RSFD_ENOMEM;
  const size_t dim = (size_t)(2 * sys->ndof);
  const gsl_odeiv2_step_type *T = kind == 2 ? gsl_odeiv2_step_rk8pd : gsl_odeiv2_step_rkf45;
  a->sys = sys;
  a->h = h0;
  a->gsys.function = gsl_rhs;
  a->gsys.jacobian = NULL;
  a->gsys.dimension = dim;
  a->gsys.params = a;
  a->step = gsl_odeiv2_step_alloc(T, dim);
  a->control = gsl_odeiv2_control_standard_new(atol, rtol, 1.0, 0.0);
  a->evolve = gsl_odeiv2_evolve_alloc(dim);
  if (!a->step || !a->control || !a->evolve) {
    rsfd_adaptive_destroy(a);
    *out = NULL;
    return RSFD_ENOMEM;
  }
  return RSFD_OK;
}

void rsfd_adaptive_destroy(rsfd_adaptive *a) {
  if (!a) return;
  if (a->evolve) gsl_odeiv2_evolve_free(a->evolve);
  if (a->control) gsl_odeiv2_control_free(a->control);
  if (a->step) gsl_odeiv2_step_free(a->step);
  free(a);
}

int rsfd_adaptive_advance(rsfd_adaptive *a, double *t, double t1, double *y, rsfd_budget *b) {
  while (*t < t1) {
    /* before every step, not once per grid point: a stiff model's steps can
     * shrink until the next grid point is never reached (run_budget.h) */
    const double steps = (double)a->evolve->count + (double)a->evolve->failed_steps;
    const int rc = rsfd_budget_check(b, steps, *t);
    if (rc != RSFD_OK) return rc;
    a->status = RSFD_OK;
    int s = gsl_odeiv2_evolve_apply(a->evolve, a->control, a->step, &a->gsys, t, t1, &a->h, y);
    if (s != GSL_SUCCESS) {
      /* GSL_EDOM / GSL_EBADFUNC: an evaluation failed and the step could not
       * shrink past it, or a callback failed: its status. GSL_FAILURE: the
       * tolerance cannot be met with a step above round-off (any failed
       * trial stage before it was recovered from). */
      if ((s == GSL_EDOM || s == GSL_EBADFUNC) && a->status != RSFD_OK) return a->status;
      return RSFD_ENOCONVERGE;
    }
  }
  return RSFD_OK;
}

void rsfd_adaptive_counts(const rsfd_adaptive *a, double *steps, double *rejected) {
  *steps = (double)a->evolve->count;
  *rejected = (double)a->evolve->failed_steps;
}
