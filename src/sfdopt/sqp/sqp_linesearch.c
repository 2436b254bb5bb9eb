/* Line search on the L1 exact penalty function of Han (1977) and Powell
 * (1978, eq. 4.1)
 *
 *     phi(x) = f(x) + sum_E w_i |c_i(x)| + sum_I w_i max(0, -c_i(x)),
 *
 * whose weights w_i >= |lambda_i| make the QP step a descent direction
 * (Han 1977, theorem 3.1). Backtracking from alpha = 1 with the Armijo test
 * phi(x + alpha d) <= phi(x) + eta alpha D and a safeguarded quadratic
 * interpolation alpha := max(0.1 alpha, alpha_q) (Powell 1978, section 4). */
#include <float.h>
#include <math.h>
#include <string.h>

#include "rotorsfd/sfdopt/status.h"
#include "sqp_internal.h"

#define ARMIJO_ETA 0.1
#define MAX_TRIALS 20

double sfdopt_sqp_merit(const sfdopt_sqp *s, const double *w, double f, const double *c) {
  double phi = f;
  for (size_t i = 0; i < s->n_eq; ++i) phi += w[i] * fabs(c[i]);
  for (size_t i = s->n_eq; i < s->n_eq + s->n_ineq; ++i) phi += w[i] * fmax(0, -c[i]);
  return phi;
}

/* x + alpha d, kept inside the bounds against round-off. */
static void step_point(const sfdopt_sqp *s, const double *x, const double *d, double alpha,
                       double *xt) {
  for (size_t j = 0; j < s->n; ++j) xt[j] = fmin(s->hi[j], fmax(s->lo[j], x[j] + alpha * d[j]));
}

int sfdopt_sqp_line_search(sfdopt_sqp_eval *e, const sfdopt_sqp_point *cur, const double *d,
                           const double *w, double D, sfdopt_sqp_point *trial,
                           double *alpha_out) {
  sfdopt_sqp *s = e->s;
  const double phi0 = sfdopt_sqp_merit(s, w, cur->f, cur->c);
  /* differences below round-off of phi count as no increase */
  const double slack = 8 * DBL_EPSILON * fabs(phi0);
  double alpha = 1;
  for (int t = 0; t < MAX_TRIALS; ++t) {
    step_point(s, cur->x, d, alpha, trial->x);
    int st = sfdopt_sqp_evaluate(e, trial);
    if (st) return st;
    const double phi = sfdopt_sqp_merit(s, w, trial->f, trial->c);
    if (phi <= phi0 + ARMIJO_ETA * alpha * D + slack) {
      *alpha_out = alpha;
      return SFDOPT_OK;
    }
    /* minimiser of the quadratic through phi0, D and phi(alpha) */
    const double aq = -D * alpha * alpha / (2 * (phi - phi0 - alpha * D));
    alpha = fmax(0.1 * alpha, fmin(0.5 * alpha, aq));
  }
  sfdopt_errmsg_set(s->errmsg,
                    "sfdopt_sqp_run: line search found no decrease of the merit function in "
                    "%d trials (directional derivative %g)",
                    MAX_TRIALS, D);
  e->reason = SFDOPT_SQP_LINESEARCH_FAILED;
  return SFDOPT_ENOCONVERGE;
}
