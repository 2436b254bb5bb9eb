/* The public right-hand side (sim.h, "the right-hand side, for a host's own
 * integrator"): a system built as a run builds its own, evaluated by the
 * function the adaptive integrators call (rsfd_system_rhs), its Jacobian by
 * the step check's central differences (jacobian_fd.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "jacobian_fd.h"
#include "sim_internal.h"
#include "model/model_internal.h"
#include "rotorsfd/status.h"

static void state_free(rsfd_sim_rhs_state *r) {
  if (r->ready) rsfd_system_free(&r->sys);
  free(r->dy);
  free(r->fp);
  free(r->fm);
  free(r->y);
  free(r->jac);
  memset(r, 0, sizeof *r);
}

void rsfd_sim_rhs_free(rsfd_sim *s) { state_free(&s->rhs); }

int rsfd_sim_state_size(const rsfd_sim *s, size_t *n) {
  if (!s || !n) return RSFD_EINVAL;
  *n = 4 * (size_t)s->m->nst;
  return RSFD_OK;
}

int rsfd_sim_initial_state(rsfd_sim *s, double *y, size_t n) {
  static const char F[] = "rsfd_sim_initial_state";
  if (!s) return RSFD_EINVAL;
  const size_t want = 4 * (size_t)s->m->nst;
  if (s->m->nst < 1) {
    rsfd_errmsg_set(s->msg, "%s: the model has no stations", F);
    return RSFD_EINVAL;
  }
  if (!y) {
    rsfd_errmsg_set(s->msg, "%s: y is NULL", F);
    return RSFD_EINVAL;
  }
  if (n != want) {
    rsfd_errmsg_set(s->msg, "%s: n = %zu is not the state size %zu (4 x %d stations)", F, n,
                    want, s->m->nst);
    return RSFD_EINVAL;
  }
  int rc = rsfd_sim_solve_static(s, F);
  if (rc != RSFD_OK) return rc;
  /* the new system and buffers replace the old ones only once all exist */
  rsfd_sim_rhs_state r;
  memset(&r, 0, sizeof r);
  r.n = n;
  r.dy = malloc(n * sizeof *r.dy);
  r.y = malloc(n * sizeof *r.y);
  r.fp = malloc(n / 2 * sizeof *r.fp);
  r.fm = malloc(n / 2 * sizeof *r.fm);
  double *y0 = malloc(n * sizeof *y0);
  if (!r.dy || !r.y || !r.fp || !r.fm || !y0 ||
      (rc = rsfd_system_build(&r.sys, s->m, RSFD_SYS_DYNAMIC)) != RSFD_OK) {
    if (rc == RSFD_OK) rc = RSFD_ENOMEM;
  } else {
    r.ready = 1;
    rc = rsfd_sim_start_state(s, y0, F);
  }
  if (rc != RSFD_OK) {
    if (rc == RSFD_ENOMEM) rsfd_errmsg_set(s->msg, "%s: out of memory", F);
    state_free(&r);
    free(y0);
    return rc;
  }
  rsfd_sim_rhs_free(s);
  s->rhs = r;
  memcpy(y, y0, n * sizeof *y);
  free(y0);
  return RSFD_OK;
}

/* The checks rsfd_sim_rhs and rsfd_sim_jacobian share; the message names F. */
static int check_call(rsfd_sim *s, double t, const double *y, const void *out,
                      const char *outname, size_t n, const char *F) {
  const rsfd_sim_rhs_state *r = &s->rhs;
  if (!r->ready) {
    rsfd_errmsg_set(s->msg, "%s: no system prepared: call rsfd_sim_initial_state first", F);
    return RSFD_EINVAL;
  }
  if (!y || !out) {
    rsfd_errmsg_set(s->msg, "%s: %s is NULL", F, !y ? "y" : outname);
    return RSFD_EINVAL;
  }
  if (n != r->n) {
    rsfd_errmsg_set(s->msg,
                    "%s: n = %zu is not the state size %zu of the system that "
                    "rsfd_sim_initial_state prepared",
                    F, n, r->n);
    return RSFD_EINVAL;
  }
  if (!isfinite(t)) {
    rsfd_errmsg_set(s->msg, "%s: t = %g is not finite", F, t);
    return RSFD_EINVAL;
  }
  for (size_t i = 0; i < n; ++i)
    if (!isfinite(y[i])) {
      rsfd_errmsg_set(s->msg, "%s: y[%zu] = %g is not finite", F, i, y[i]);
      return RSFD_ENONFINITE;
    }
  return RSFD_OK;
}

/* An element's failure, named as rsfd_sim_run names it. */
static int element_failed(rsfd_sim *s, int rc, double t, const char *F) {
  const int el = s->rhs.sys.failed_element;
  const char *nm = el >= 0 && el < s->m->nel ? s->m->el[el].name : "";
  rsfd_errmsg_set(s->msg, "%s: element %d%s%s%s: %s at t = %.9g s", F, el, nm[0] ? " \"" : "",
                  nm, nm[0] ? "\"" : "", rsfd_strerror(rc), t);
  return rc;
}

int rsfd_sim_rhs(rsfd_sim *s, double t, const double *y, double *dydt, size_t n) {
  static const char F[] = "rsfd_sim_rhs";
  if (!s) return RSFD_EINVAL;
  int rc = check_call(s, t, y, dydt, "dydt", n, F);
  if (rc != RSFD_OK) return rc;
  rsfd_sim_rhs_state *r = &s->rhs;
  if ((rc = rsfd_system_rhs(&r->sys, t, y, r->dy)) != RSFD_OK) return element_failed(s, rc, t, F);
  for (size_t i = 0; i < n; ++i)
    if (!isfinite(r->dy[i])) {
      rsfd_errmsg_set(s->msg, "%s: the slope turned non-finite at t = %.9g s (dydt[%zu])", F, t,
                      i);
      return RSFD_EDIVERGED;
    }
  memcpy(dydt, r->dy, n * sizeof *dydt);
  return RSFD_OK;
}

int rsfd_sim_jacobian(rsfd_sim *s, double t, const double *y, double *dfdy, double *dfdt,
                      size_t n) {
  static const char F[] = "rsfd_sim_jacobian";
  if (!s) return RSFD_EINVAL;
  int rc = check_call(s, t, y, dfdy, "dfdy", n, F);
  if (rc != RSFD_OK) return rc;
  rsfd_sim_rhs_state *r = &s->rhs;
  if (!r->jac) {
    /* n = 4 * stations is far from overflowing n * n for any model that fits
     * in memory; check anyway */
    if (n > ((size_t)-1) / sizeof *r->jac / n || !(r->jac = malloc(n * n * sizeof *r->jac))) {
      rsfd_errmsg_set(s->msg, "%s: out of memory for the %zu x %zu matrix", F, n, n);
      return RSFD_ENOMEM;
    }
  }
  memcpy(r->y, y, n * sizeof *r->y);
  /* the time derivative lands in dy (the slopes' scratch) until both succeed */
  rc = rsfd_fd_jacobian(&r->sys, t, r->y, r->fp, r->fm, r->jac, n, 1);
  if (rc == RSFD_OK && dfdt) rc = rsfd_fd_time_derivative(&r->sys, t, y, r->fp, r->fm, r->dy);
  if (rc == RSFD_ENONFINITE) {
    rsfd_errmsg_set(s->msg, "%s: a derivative is not finite at t = %.9g s", F, t);
    return rc;
  }
  if (rc != RSFD_OK) return element_failed(s, rc, t, F);
  memcpy(dfdy, r->jac, n * n * sizeof *dfdy);
  if (dfdt) memcpy(dfdt, r->dy, n * sizeof *dfdt);
  return RSFD_OK;
}
