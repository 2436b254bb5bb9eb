/* The KKT conditions at a point, with least-squares multipliers computed
 * there (docs/sfdopt-sqp.md, "Termination"):
 *
 *     grad f = sum_A lambda_i grad c_i + mu_lo - mu_hi,
 *
 * over the equalities, the inequalities with c_i <= act and the bounds
 * within act of x. The QP's own multipliers and its predicted change
 * |g'd| describe the QP at B, not the point: a B that has grown huge along
 * some direction makes d, and with it |g'd|, vanish where grad L does not
 * (HS061 from (0, 0, 0)). These multipliers depend on the point alone.
 *
 * The columns are orthogonalised by modified Gram-Schmidt, twice ("twice is
 * enough"), and a column dependent on those before it gets a zero
 * multiplier; an inequality or one-sided bound whose multiplier comes out
 * negative is dropped, the most negative first, and the fit repeated (a
 * non-negative least-squares fit by the active-set method of Lawson &
 * Hanson 1974, ch. 23, from the full set). */
#include <math.h>
#include <string.h>

#include "sqp_internal.h"

/* Column k of the active set: constraint k < m, or bound column m + j
 * (+e_j for a lower bound, -e_j for an upper one, +e_j free when both are
 * active, lo_j = hi_j). */
static void column(const sfdopt_sqp *s, const sfdopt_sqp_point *p, const double *side, size_t k,
                   double *v) {
  const size_t n = s->n, m = s->n_eq + s->n_ineq;
  if (k < m) {
    memcpy(v, p->J + k * n, n * sizeof *v);
    return;
  }
  memset(v, 0, n * sizeof *v);
  v[k - m] = side[k - m] < 0 ? -1 : 1;
}

/* The least-squares fit of grad f by the columns with in[k] != 0;
 * mult[k] receives the multiplier of column k (0 for columns not in, or
 * dependent). Q and R: n x n each; v: n. */
static void fit(const sfdopt_sqp *s, const sfdopt_sqp_point *p, const double *in,
                const double *side, double *mult, double *Q, double *R, double *v,
                size_t *cols) {
  const size_t n = s->n, total = s->n_eq + s->n_ineq + n;
  size_t r = 0; /* columns kept */
  for (size_t k = 0; k < total; ++k) {
    mult[k] = 0;
    if (!in[k] || r == n) continue;
    column(s, p, side, k, v);
    const double norm0 = sqrt(sfdopt_dot(v, v, n));
    if (!(norm0 > 0)) continue;
    double *rk = R + r * n; /* column r of R, stored as a row */
    memset(rk, 0, n * sizeof *rk);
    for (int pass = 0; pass < 2; ++pass)
      for (size_t i = 0; i < r; ++i) {
        const double *qi = Q + i * n;
        const double t = sfdopt_dot(qi, v, n);
        rk[i] += t;
        for (size_t j = 0; j < n; ++j) v[j] -= t * qi[j];
      }
    const double norm = sqrt(sfdopt_dot(v, v, n));
    if (!(norm > 1e-10 * norm0)) continue; /* dependent on the columns before */
    rk[r] = norm;
    for (size_t j = 0; j < n; ++j) Q[r * n + j] = v[j] / norm;
    cols[r++] = k;
  }
  /* R lambda = Q' grad f, back substitution (R upper triangular: rk[i], i <= k) */
  for (size_t i = 0; i < r; ++i) v[i] = sfdopt_dot(Q + i * n, p->g, n);
  for (size_t i = r; i-- > 0;) {
    double t = v[i];
    for (size_t k = i + 1; k < r; ++k) t -= R[k * n + i] * v[k];
    v[i] = t / R[i * n + i];
  }
  for (size_t i = 0; i < r; ++i) mult[cols[i]] = v[i];
}

static double norm_inf(size_t n, const double *a) {
  double t = 0;
  for (size_t i = 0; i < n; ++i) t = fmax(t, fabs(a[i]));
  return t;
}

void sfdopt_sqp_kkt_check(const sfdopt_sqp *s, const sfdopt_sqp_point *p, double act,
                          sfdopt_sqp_kkt *out, double *lambda, double *mu_lo, double *mu_hi,
                          double *work, size_t *iwork) {
  const size_t n = s->n, m = s->n_eq + s->n_ineq, total = m + n;
  double *Q = work, *R = Q + n * n, *v = R + n * n, *in = v + n, *side = in + total,
         *mult = side + n;
  /* the active set: equalities, inequalities within act, bounds within act */
  for (size_t i = 0; i < m; ++i) in[i] = i < s->n_eq || p->c[i] <= act;
  for (size_t j = 0; j < n; ++j) {
    const double tol = act * (1 + fabs(p->x[j]));
    const int at_lo = p->x[j] - s->lo[j] <= tol, at_hi = s->hi[j] - p->x[j] <= tol;
    in[m + j] = at_lo || at_hi;
    side[j] = at_lo && at_hi ? 0 : at_hi ? -1 : 1; /* 0: free sign */
  }
  /* drop negative multipliers of inequalities and one-sided bounds, at most
   * once each */
  for (size_t drop = 0; drop <= total; ++drop) {
    fit(s, p, in, side, mult, Q, R, v, iwork);
    size_t worst = total;
    double most = 0;
    for (size_t k = s->n_eq; k < total; ++k)
      if (in[k] && (k < m || side[k - m] != 0) && mult[k] < most) most = mult[k], worst = k;
    if (worst == total) break;
    in[worst] = 0;
  }
  /* the residual and complementarity with the full multipliers */
  memcpy(v, p->g, n * sizeof *v);
  double comp = 0;
  for (size_t i = 0; i < m; ++i) {
    lambda[i] = mult[i];
    if (mult[i] == 0) continue;
    for (size_t j = 0; j < n; ++j) v[j] -= mult[i] * p->J[i * n + j];
    comp += fabs(mult[i] * p->c[i]);
  }
  for (size_t j = 0; j < n; ++j) {
    const double u = mult[m + j];
    v[j] -= side[j] < 0 ? -u : u;
    mu_lo[j] = side[j] > 0 || (side[j] == 0 && u > 0) ? u : 0;
    mu_hi[j] = side[j] < 0 ? u : side[j] == 0 && u < 0 ? -u : 0;
    if (mu_lo[j] != 0) comp += mu_lo[j] * (p->x[j] - s->lo[j]);
    if (mu_hi[j] != 0) comp += mu_hi[j] * (s->hi[j] - p->x[j]);
  }
  out->stationarity = norm_inf(n, v);
  out->complementarity = comp;
  out->violation = sfdopt_sqp_violation_of(s, p->c);
  out->grad_norm = norm_inf(n, p->g);
}
