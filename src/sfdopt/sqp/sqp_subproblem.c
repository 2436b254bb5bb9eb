/* The SQP's quadratic subproblem at x:
 *
 *     minimise 1/2 d'Bd + g'd   subject to  c_E + J_E d = 0,  c_I + J_I d >= 0,
 *                                           lo - x <= d <= hi - x,
 *
 * with the bounds as ordinary inequality rows (finite bounds only). When the
 * linearised constraints are inconsistent the elastic form of Powell (1978,
 * section 3) and Schittkowski (1981, NLPQL) is solved instead: one more
 * variable delta in [0, 1] scales the constant term of every equality and
 * violated inequality by (1 - delta), at the cost rho (delta + delta^2 / 2).
 * d = 0, delta = 1 is always feasible, and for rho large enough delta is as
 * small as the linearisation allows. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "rotorsfd/sfdopt/status.h"
#include "sqp_internal.h"

int sfdopt_sqp_sub_size(size_t n, size_t m, size_t *nv, size_t *rows) {
  size_t two_n;
  if (!sfdopt_mul_ok(2, n, &two_n) || two_n > SIZE_MAX - 2 || m > SIZE_MAX - 2 - two_n) return 0;
  *nv = n + 1;
  *rows = m + two_n + 2;
  return sfdopt_bytes(*rows, *nv, 8 * sizeof(double)) != 0;
}

int sfdopt_sqp_sub_init(sfdopt_sqp_sub *q, size_t n, size_t m) {
  memset(q, 0, sizeof *q);
  size_t nv, rows;
  if (!sfdopt_sqp_sub_size(n, m, &nv, &rows)) return SFDOPT_ENOMEM;
  q->n = n;
  q->m = m;
  /* sfdopt_sqp_sub_size checked rows * nv doubles, the largest array */
  q->G = malloc(nv * nv * sizeof *q->G);
  q->gq = malloc(nv * sizeof *q->gq);
  q->A = malloc(rows * nv * sizeof *q->A);
  q->b = malloc(rows * sizeof *q->b);
  q->sol = malloc(nv * sizeof *q->sol);
  q->u = malloc(rows * sizeof *q->u);
  q->bound_var = malloc(rows * sizeof *q->bound_var);
  q->qp = sfdopt_qp_create(nv, rows);
  if (!q->G || !q->gq || !q->A || !q->b || !q->sol || !q->u || !q->bound_var || !q->qp) {
    sfdopt_sqp_sub_free(q);
    return SFDOPT_ENOMEM;
  }
  return SFDOPT_OK;
}

void sfdopt_sqp_sub_free(sfdopt_sqp_sub *q) {
  free(q->G);
  free(q->gq);
  free(q->A);
  free(q->b);
  free(q->sol);
  free(q->u);
  free(q->bound_var);
  sfdopt_qp_destroy(q->qp);
  memset(q, 0, sizeof *q);
}

/* Build the rows (nv = n or n + 1 columns) and solve. */
static int build_and_solve(sfdopt_sqp_sub *q, const sfdopt_sqp *s, const double *B,
                           const sfdopt_sqp_point *p, int relaxed, double rho) {
  const size_t n = q->n, m = q->m, nv = relaxed ? n + 1 : n;
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = 0; j < n; ++j) q->G[i * nv + j] = B[i * n + j];
    q->gq[i] = p->g[i];
  }
  if (relaxed) {
    for (size_t j = 0; j < n; ++j) q->G[j * nv + n] = q->G[n * nv + j] = 0;
    q->G[n * nv + n] = rho;
    q->gq[n] = rho;
  }
  size_t r = 0;
  for (size_t i = 0; i < m; ++i, ++r) {
    double *row = q->A + r * nv;
    memcpy(row, p->J + i * n, n * sizeof *row);
    q->b[r] = p->c[i];
    if (relaxed) row[n] = (i < s->n_eq || p->c[i] < 0) ? -p->c[i] : 0;
  }
  for (size_t j = 0; j < n; ++j) {
    for (int side = 0; side < 2; ++side) {
      const double bound = side ? s->hi[j] : s->lo[j];
      if (!isfinite(bound)) continue;
      double *row = q->A + r * nv;
      memset(row, 0, nv * sizeof *row);
      row[j] = side ? -1 : 1;
      q->b[r] = side ? bound - p->x[j] : p->x[j] - bound;
      q->bound_var[r] = side ? -(long)j - 1 : (long)j + 1;
      ++r;
    }
  }
  if (relaxed) { /* 0 <= delta <= 1 */
    for (int side = 0; side < 2; ++side, ++r) {
      double *row = q->A + r * nv;
      memset(row, 0, nv * sizeof *row);
      row[n] = side ? -1 : 1;
      q->b[r] = side ? 1 : 0;
      q->bound_var[r] = 0;
    }
  }
  q->rows = r;
  return sfdopt_qp_solve(q->qp, nv, q->G, q->gq, s->n_eq, r - s->n_eq, q->A, q->b, q->sol, q->u);
}

int sfdopt_sqp_sub_solve(sfdopt_sqp_sub *q, const sfdopt_sqp *s, const double *B,
                         const sfdopt_sqp_point *p, double rho) {
  q->relaxed = 0;
  q->delta = 0;
  int st = build_and_solve(q, s, B, p, 0, rho);
  if (st == SFDOPT_EINFEASIBLE) { /* inconsistent linearisation: the elastic form */
    st = build_and_solve(q, s, B, p, 1, rho);
    q->relaxed = 1;
    if (!st) q->delta = fmin(1, fmax(0, q->sol[q->n]));
  }
  return st;
}

void sfdopt_sqp_sub_multipliers(const sfdopt_sqp_sub *q, double *lambda, double *mu_lo,
                                double *mu_hi) {
  const size_t n = q->n, m = q->m;
  memcpy(lambda, q->u, m * sizeof *lambda);
  memset(mu_lo, 0, n * sizeof *mu_lo);
  memset(mu_hi, 0, n * sizeof *mu_hi);
  for (size_t r = m; r < q->rows; ++r) {
    const long v = q->bound_var[r];
    if (v > 0) mu_lo[v - 1] = q->u[r];
    else if (v < 0) mu_hi[-v - 1] = q->u[r];
  }
}
