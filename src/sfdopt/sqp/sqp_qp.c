/* Dense strictly convex QP by the dual active-set method of Goldfarb &
 * Idnani (1983), "A numerically stable dual method for solving strictly
 * convex quadratic programs", Math. Programming 27:1–33.
 *
 * The method starts from the unconstrained minimiser -G^-1 g and adds
 * violated constraints one at a time, each step keeping the dual feasible
 * and the objective increasing, so it needs no feasible starting point and
 * cannot cycle. It works on J = L^-T Q and the upper-triangular R of
 * L^-1 N = Q [R; 0] (G = L L', N the active normals); adding or dropping a
 * constraint is a sequence of Givens rotations on J and R (their section 4).
 * The structure of the loop (steps 1, 2a–2c of their section 3) follows the
 * paper; the Cholesky factor and its inverse come from LAPACKE. */
#include <float.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "rotorsfd/sfdopt/status.h"
#include "sqp_internal.h"

struct sfdopt_qp {
  size_t n_cap, m_cap;
  double *J, *R;              /* n x n, row-major */
  double *d, *z, *r;          /* n */
  double *ua;                 /* n + 1: multipliers of the active slots */
  size_t *act;                /* n + 1: constraint index of each active slot */
  unsigned char *active;      /* m: 1 if the inequality is in the active set */
};

sfdopt_qp *sfdopt_qp_create(size_t n, size_t m) {
  /* sizes through sfdopt_bytes (0 on overflow); an n x n array of doubles
   * that fits in size_t has n < 2^31, within any lapack_int. m x n (the
   * caller's A) must fit too, for the checks of sfdopt_qp_solve. */
  const size_t nn_bytes = sfdopt_bytes(n, n, sizeof(double));
  const size_t d_bytes = sfdopt_bytes(3, n, sizeof(double));
  size_t mn;
  if (n == 0 || !nn_bytes || !d_bytes || m == SIZE_MAX || !sfdopt_mul_ok(m, n, &mn))
    return NULL;
  sfdopt_qp *q = calloc(1, sizeof *q);
  if (!q) return NULL;
  q->n_cap = n;
  q->m_cap = m;
  q->J = malloc(nn_bytes);
  q->R = malloc(nn_bytes);
  q->d = malloc(d_bytes);
  q->ua = calloc(n + 1, sizeof *q->ua);
  q->act = calloc(n + 1, sizeof *q->act);
  q->active = malloc(m + 1);
  if (!q->J || !q->R || !q->d || !q->ua || !q->act || !q->active) {
    sfdopt_qp_destroy(q);
    return NULL;
  }
  q->z = q->d + n;
  q->r = q->d + 2 * n;
  return q;
}

void sfdopt_qp_destroy(sfdopt_qp *q) {
  if (!q) return;
  free(q->J);
  free(q->R);
  free(q->d);
  free(q->ua);
  free(q->act);
  free(q->active);
  free(q);
}

/* A normal with |z| <= DEP_TOL |d| lies in the span of the active normals. */
#define DEP_TOL 1e-12


/* d = J' a; z = J[:, iq:] d[iq:] (the step in primal space); r = R^-1 d[:iq]
 * (the step in dual space); eqs. (4.4)–(4.5) of the paper. */
static void directions(const sfdopt_qp *q, size_t n, size_t iq, const double *a) {
  const double *J = q->J, *R = q->R;
  for (size_t k = 0; k < n; ++k) {
    double s = 0;
    for (size_t j = 0; j < n; ++j) s += J[j * n + k] * a[j];
    q->d[k] = s;
  }
  for (size_t j = 0; j < n; ++j) {
    double s = 0;
    for (size_t k = iq; k < n; ++k) s += J[j * n + k] * q->d[k];
    q->z[j] = s;
  }
  for (size_t i = iq; i-- > 0;) {
    double s = q->d[i];
    for (size_t j = i + 1; j < iq; ++j) s -= R[i * n + j] * q->r[j];
    q->r[i] = s / R[i * n + i];
  }
}

/* A Givens rotation that maps (a, b) to (h, 0), h >= 0, applied to columns
 * c0, c1 of the n x n row-major matrix M in the form of the paper (the
 * second entry through (s / (1 + c)) (t1 + new t0) - t1, which needs one
 * multiplication less). */
typedef struct givens {
  double c, s, nu;
} givens;

static int givens_make(double *a, double *b, givens *gv) {
  double h = hypot(*a, *b);
  if (h == 0) return 0;
  double c = *a / h, s = *b / h;
  if (c < 0) {
    c = -c;
    s = -s;
    *a = -h;
  } else {
    *a = h;
  }
  *b = 0;
  gv->c = c;
  gv->s = s;
  gv->nu = s / (1 + c);
  return 1;
}

static void givens_apply_cols(size_t n, size_t rows_from, size_t rows_to, double *M, size_t c0,
                              const givens *gv) {
  for (size_t k = rows_from; k < rows_to; ++k) {
    double t0 = M[k * n + c0], t1 = M[k * n + c0 + 1];
    M[k * n + c0] = t0 * gv->c + t1 * gv->s;
    M[k * n + c0 + 1] = gv->nu * (t0 + M[k * n + c0]) - t1;
  }
}

/* |z| = |d[iq:]|, the part of the normal outside the active span, is
 * negligible: the constraint depends on the active ones. Tested before any
 * step, so add_constraint never meets a dependent column. */
static int dependent(const sfdopt_qp *q, size_t n, size_t iq, double R_norm, double *zn) {
  const double dn = sqrt(sfdopt_dot(q->d, q->d, n));
  *zn = sqrt(sfdopt_dot(q->d + iq, q->d + iq, n - iq));
  return *zn <= DEP_TOL * dn || *zn <= 16 * DBL_EPSILON * R_norm;
}

/* Append d's direction as active column iq: rotate d[iq+1..n) into d[iq]
 * (and J alike), then R[:, iq] = d[0..iq]. */
static void add_constraint(sfdopt_qp *q, size_t n, size_t *iq, double *R_norm) {
  double *d = q->d;
  for (size_t j = n - 1; j > *iq; --j) {
    givens gv;
    if (givens_make(&d[j - 1], &d[j], &gv)) givens_apply_cols(n, 0, n, q->J, j - 1, &gv);
  }
  for (size_t i = 0; i <= *iq; ++i) q->R[i * n + *iq] = d[i];
  ++*iq;
  if (fabs(d[*iq - 1]) > *R_norm) *R_norm = fabs(d[*iq - 1]);
}

/* Remove active slot l (>= 0): shift the slots above it down (the
 * multiplier of the candidate at slot iq moves with them) and restore R to
 * upper-triangular form by rotations of its rows, which rotate J's columns. */
static void drop_constraint(sfdopt_qp *q, size_t n, size_t *iq, size_t l) {
  double *R = q->R;
  for (size_t i = l; i < *iq; ++i) {
    q->act[i] = q->act[i + 1];
    q->ua[i] = q->ua[i + 1];
    for (size_t j = 0; j < n; ++j) R[j * n + i] = i + 1 < *iq ? R[j * n + i + 1] : 0;
  }
  q->ua[*iq] = 0;
  --*iq;
  for (size_t j = l; j < *iq; ++j) {
    givens gv;
    if (!givens_make(&R[j * n + j], &R[(j + 1) * n + j], &gv)) continue;
    for (size_t k = j + 1; k < *iq; ++k) {
      double t0 = R[j * n + k], t1 = R[(j + 1) * n + k];
      R[j * n + k] = t0 * gv.c + t1 * gv.s;
      R[(j + 1) * n + k] = gv.nu * (t0 + R[j * n + k]) - t1;
    }
    givens_apply_cols(n, 0, n, q->J, j, &gv);
  }
}

/* G = L L' (LAPACKE), J = L^-T; x = -G^-1 g. G is symmetric, so its
 * row-major array is also its column-major one: the column-major calls work
 * in place (LAPACKE's row-major ones would allocate a transposed copy, and
 * could fail for lack of memory), and the _work variants allocate nothing.
 * Column-major, the factor's lower triangle L(i, j), i >= j, is at
 * L[j * n + i], which is row-major L^T: J = L^-T is read off row by row. */
static int factor(sfdopt_qp *q, size_t n, const double *G, const double *g, double *x) {
  double *L = q->R; /* R is free until the first constraint is added */
  memcpy(L, G, n * n * sizeof *L);
  /* 1 <= n <= n_cap < 2^31 (sfdopt_qp_create) and lda = n: xerbla cannot
   * fire. */
  lapack_int nn = (lapack_int)n;
  if (LAPACKE_dpotrf_work(LAPACK_COL_MAJOR, 'L', nn, L, nn) != 0) return SFDOPT_ELINALG;
  if (LAPACKE_dtrtri_work(LAPACK_COL_MAJOR, 'L', 'N', nn, L, nn) != 0) return SFDOPT_ELINALG;
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) q->J[i * n + j] = j >= i ? L[i * n + j] : 0;
  /* d = J' g, x = -J d */
  for (size_t k = 0; k < n; ++k) {
    double s = 0;
    for (size_t j = 0; j <= k; ++j) s += q->J[j * n + k] * g[j];
    q->d[k] = s;
  }
  for (size_t j = 0; j < n; ++j) {
    double s = 0;
    for (size_t k = j; k < n; ++k) s += q->J[j * n + k] * q->d[k];
    x[j] = -s;
  }
  memset(q->R, 0, n * n * sizeof *q->R);
  return SFDOPT_OK;
}

int sfdopt_qp_solve(sfdopt_qp *q, size_t n, const double *G, const double *g, size_t n_eq,
                    size_t n_ineq, const double *A, const double *b, double *x, double *u) {
  const size_t m = n_eq + n_ineq;
  if (!q || !G || !g || !x || n == 0 || n > q->n_cap || m > q->m_cap || (m && (!A || !b || !u)))
    return SFDOPT_EINVAL;
  /* n <= n_cap and m <= m_cap: n * n and m * n fit (sfdopt_qp_create) */
  if (sfdopt_first_nonfinite(G, n * n) < n * n || sfdopt_first_nonfinite(g, n) < n ||
      (m && (sfdopt_first_nonfinite(A, m * n) < m * n || sfdopt_first_nonfinite(b, m) < m)))
    return SFDOPT_EINVAL;
  int st = factor(q, n, G, g, x);
  if (st) return st;

  /* the largest |R_ii| so far: 0 while none is active, so that the first
   * constraint is judged by the relative test alone whatever the scale of G
   * (an elastic variable with a penalty of 1e150 has |z| ~ 1e-75) */
  double R_norm = 0;
  size_t iq = 0, iq_eq;
  /* Equalities: each is added with the full step that satisfies it. */
  for (size_t i = 0; i < n_eq; ++i) {
    const double *a = A + i * n;
    directions(q, n, iq, a);
    const double s_i = sfdopt_dot(a, x, n) + b[i];
    double zn;
    if (dependent(q, n, iq, R_norm, &zn)) {
      /* dependent: consistent ones are redundant, others infeasible */
      if (fabs(s_i) <= 1e-9 * (1 + fabs(b[i]))) continue;
      return SFDOPT_EINFEASIBLE;
    }
    const double t2 = -s_i / (zn * zn);
    for (size_t j = 0; j < n; ++j) x[j] += t2 * q->z[j];
    for (size_t k = 0; k < iq; ++k) q->ua[k] -= t2 * q->r[k];
    q->ua[iq] = t2;
    q->act[iq] = i;
    add_constraint(q, n, &iq, &R_norm);
  }
  iq_eq = iq;

  memset(q->active, 0, m);
  /* Each full step strictly increases the dual objective, so the loop ends;
   * the cap only guards against round-off. */
  const size_t cap = 50 * (n + m) + 100;
  size_t iter = 0;
  for (;;) {
    /* Step 1: the most violated inequality not yet active. */
    size_t p = m;
    double worst = 0, s_p = 0;
    const double xs = 1 + sqrt(sfdopt_dot(x, x, n));
    for (size_t i = n_eq; i < m; ++i) {
      if (q->active[i]) continue;
      const double *a = A + i * n;
      const double s_i = sfdopt_dot(a, x, n) + b[i];
      const double tol = 1e-13 * (fabs(b[i]) + sqrt(sfdopt_dot(a, a, n)) * xs);
      if (s_i < -tol && s_i < worst) {
        worst = s_i;
        p = i;
      }
    }
    if (p == m) break;
    s_p = worst;
    q->ua[iq] = 0;
    const double *np = A + p * n;
    for (;;) {
      if (++iter > cap) return SFDOPT_ENOCONVERGE;
      /* Step 2a: directions in primal (z) and dual (r) space. */
      directions(q, n, iq, np);
      /* Step 2b: partial step t1 (largest keeping the dual feasible) and
       * full step t2 (to satisfy constraint p). */
      double t1 = HUGE_VAL, t2 = HUGE_VAL;
      size_t l = 0;
      for (size_t k = iq_eq; k < iq; ++k)
        if (q->r[k] > 0 && q->ua[k] / q->r[k] < t1) {
          t1 = q->ua[k] / q->r[k];
          l = k;
        }
      double zn;
      if (!dependent(q, n, iq, R_norm, &zn)) t2 = -s_p / (zn * zn);
      const double t = t1 < t2 ? t1 : t2;
      /* Step 2c. */
      if (t == HUGE_VAL) return SFDOPT_EINFEASIBLE;
      for (size_t k = 0; k < iq; ++k) q->ua[k] -= t * q->r[k];
      q->ua[iq] += t;
      if (t2 == HUGE_VAL) { /* step in dual space only */
        q->active[q->act[l]] = 0;
        drop_constraint(q, n, &iq, l);
        continue;
      }
      for (size_t j = 0; j < n; ++j) x[j] += t * q->z[j];
      if (t2 <= t1) { /* full step: p joins the active set */
        q->act[iq] = p;
        add_constraint(q, n, &iq, &R_norm);
        q->active[p] = 1;
        break;
      }
      /* partial step: drop the blocking constraint, continue with p */
      q->active[q->act[l]] = 0;
      drop_constraint(q, n, &iq, l);
      s_p = sfdopt_dot(np, x, n) + b[p];
    }
  }
  if (u) {
    memset(u, 0, m * sizeof *u);
    for (size_t k = 0; k < iq; ++k) u[q->act[k]] = q->ua[k];
  }
  return SFDOPT_OK;
}
