/* Internal to the RBF surrogate: the handle, the fitted model and the
 * kernels, shared by rbf.c (handle and options), rbf_buffer.c, rbf_fit.c,
 * rbf_ldlt.c, rbf_predict.c, rbf_loo.c and rbf_shape.c. */
#ifndef SFDOPT_RBF_INTERNAL_H
#define SFDOPT_RBF_INTERNAL_H

#include <math.h>
#include <stddef.h>

#include <lapacke.h>

#include "common/internal.h"
#include "rotorsfd/sfdopt/rbf.h"

/* What one fit produced; predictions use only this, so options changed after
 * a fit take effect at the next one. */
typedef struct rbf_model {
  size_t n;           /* centres; 0: not fitted */
  size_t q;           /* polynomial terms: 0, 1 or 1 + d */
  int kernel;
  double eps;         /* in effect (1 for the shape-free kernels) */
  double *xlo, *xw;   /* input map u = (x - xlo) / xw, d each */
  double *pmid, *pscale; /* tail coordinates (u - pmid) / pscale, d each (as scipy) */
  double *centres;    /* n x d, mapped inputs u_i */
  double *coef;       /* (n + q) x m row-major: c, then b */
  double *factor;     /* dsytrf_rk factor of M, (n + q)^2 column-major, lower */
  size_t factor_len;  /* doubles allocated there (>= (n + q)^2) */
  double *dsub;       /* its e: subdiagonals of D's 2 x 2 blocks, n + q */
  lapack_int *ipiv;   /* its pivots */
} rbf_model;

/* Buffers a handle keeps from one fit to the next (rbf_buffer.c): the matrix
 * the next fit builds and factors in (a successful fit hands it to its model
 * and gets the replaced model's back) and the fit's scratch (transposed
 * centres, LAPACK's workspace, right-hand sides). */
typedef struct rbf_work {
  double *matrix, *scratch;
  size_t matrix_len, scratch_len; /* doubles */
} rbf_work;

struct sfdopt_rbf {
  size_t d, m;
  int kernel, degree, unit_scaling, eps_grid;
  double eps, smoothing, eps_min, eps_max, eps_tol;
  double *lo, *hi;    /* user box, d each, or NULL: the data's min/max */
  rbf_model model;
  rbf_work work;
  char errmsg[SFDOPT_ERRMSG_LEN];
};

/* 1 for thin-plate, cubic and linear, which ignore epsilon. */
int sfdopt_rbf_kernel_shape_free(int kernel);
/* Polynomial terms of degree (-1, 0, 1) in d dimensions. */
size_t sfdopt_rbf_poly_terms(int degree, size_t d);

/* The kernels as functions of s = r^2 (no square root where none is needed),
 * and psi(s) = phi'(r) / r, the radial factor of the gradient. psi is 0 at
 * s = 0 for thin-plate and linear, whose terms vanish or have no gradient
 * there. Inline: they sit in the O(n^2) loops. */
static inline double sfdopt_rbf_phi(int kernel, double s) {
  switch (kernel) {
    case SFDOPT_RBF_GAUSSIAN: return exp(-s);
    case SFDOPT_RBF_MULTIQUADRIC: return -sqrt(1.0 + s);
    case SFDOPT_RBF_INVERSE_MULTIQUADRIC: return 1.0 / sqrt(1.0 + s);
    case SFDOPT_RBF_THIN_PLATE_SPLINE: return s > 0.0 ? 0.5 * s * log(s) : 0.0;
    case SFDOPT_RBF_CUBIC: return s * sqrt(s);
    default: return -sqrt(s); /* SFDOPT_RBF_LINEAR */
  }
}

static inline double sfdopt_rbf_psi(int kernel, double s) {
  switch (kernel) {
    case SFDOPT_RBF_GAUSSIAN: return -2.0 * exp(-s);
    case SFDOPT_RBF_MULTIQUADRIC: return -1.0 / sqrt(1.0 + s);
    case SFDOPT_RBF_INVERSE_MULTIQUADRIC: {
      double t = 1.0 / sqrt(1.0 + s);
      return -t * t * t;
    }
    case SFDOPT_RBF_THIN_PLATE_SPLINE: return s > 0.0 ? log(s) + 1.0 : 0.0;
    case SFDOPT_RBF_CUBIC: return 3.0 * sqrt(s);
    default: return s > 0.0 ? -1.0 / sqrt(s) : 0.0; /* SFDOPT_RBF_LINEAR */
  }
}

/* Input map of a fitted model: u = (x - xlo) / xw. */
static inline void sfdopt_rbf_map(const rbf_model *mo, const double *x, size_t d, double *u) {
  for (size_t k = 0; k < d; ++k) u[k] = (x[k] - mo->xlo[k]) / mo->xw[k];
}

/* The q tail monomials at the mapped point u: 1, then (u_k - pmid_k) / pscale_k. */
static inline void sfdopt_rbf_poly(const rbf_model *mo, const double *u, size_t d,
                                   double *p) {
  if (mo->q == 0) return;
  p[0] = 1.0;
  if (mo->q > 1)
    for (size_t k = 0; k < d; ++k) p[1 + k] = (u[k] - mo->pmid[k]) / mo->pscale[k];
}

/* Model storage: init to empty, free, deep copy (SFDOPT_ENOMEM). */
void sfdopt_rbf_model_init(rbf_model *mo);
void sfdopt_rbf_model_free(rbf_model *mo);
int sfdopt_rbf_model_copy(rbf_model *dst, const rbf_model *src, size_t d, size_t m);

/* malloc for the (n + q)^2 matrices: from 1 MiB on, aligned to 2 MiB and
 * advised as transparent huge pages (Linux). Released by free(). */
void *sfdopt_rbf_big_alloc(size_t bytes);
/* Grows *buf (capacity *cap doubles, contents dropped) to at least len
 * doubles; SFDOPT_ENOMEM leaves it empty. */
int sfdopt_rbf_reserve(double **buf, size_t *cap, size_t len);
void sfdopt_rbf_work_init(rbf_work *w);
void sfdopt_rbf_work_free(rbf_work *w);
/* Frees a model that is being replaced, keeping its matrix in w for the
 * next fit if it is larger than the one w has. */
void sfdopt_rbf_model_retire(rbf_model *mo, rbf_work *w);

/* The kept factor M = P L D L^T P^T (rbf_ldlt.c). D^-1 as the quadratic
 * form x^T D^-1 x = sum_k g_k x_k^2 + 2 h_k x_k x_(k+1), h_k != 0 only at
 * the first row of a 2 x 2 block (g, h: N each). */
static inline size_t sfdopt_rbf_ldlt_swap(const lapack_int *ipiv, size_t k) {
  /* Row interchanged with row k (both rows of a 2 x 2 block have ipiv < 0). */
  return (size_t)(ipiv[k] > 0 ? ipiv[k] : -ipiv[k]) - 1;
}
void sfdopt_rbf_ldlt_dinv(const double *F, size_t N, const double *dsub,
                          const lapack_int *ipiv, double *g, double *h);
/* Estimated reciprocal 1-norm condition number of M (0: singular); anorm is
 * ||M||_1, work 4N doubles, iwork N. */
double sfdopt_rbf_ldlt_rcond(const double *F, size_t N, const double *dsub,
                             const lapack_int *ipiv, double anorm, double *work,
                             lapack_int *iwork);

/* Systems of at most this many rows (n + q) give the same bits on any
 * OpenBLAS thread count (docs/sfdopt-rbf.md, "Threads and reproducibility"):
 * there dsytrf_rk's panel updates stay below the sizes at which OpenBLAS
 * splits dgemv (m n >= 9,216) and dgemm (m n k > 262,144) between threads,
 * and the LOO inverts L with the unblocked dtrti2, which it never splits.
 * Larger systems use the blocked, threaded routines: faster, but their
 * last bits may change with OPENBLAS_NUM_THREADS. */
#define SFDOPT_RBF_UNTHREADED_N 128

/* Fit the handle's options to the data into *out (allocated here; freed on
 * failure), building and factoring in w's buffers; on success out->factor
 * is w's matrix, which w gives up. Checks nothing of x/y (the callers do);
 * writes a message into msg on failure, prefixed with func. */
int sfdopt_rbf_fit_model(const sfdopt_rbf *h, double eps, size_t n, const double *x,
                         const double *y, rbf_work *w, rbf_model *out, const char *func,
                         char msg[SFDOPT_ERRMSG_LEN]);
/* Rippa's leave-one-out errors of a fitted model, n x m. */
int sfdopt_rbf_model_loo(const rbf_model *mo, size_t m, double *e);
/* Their root mean square over points and outputs. */
int sfdopt_rbf_model_loo_rms(const rbf_model *mo, size_t m, double *rms);
/* Validates the fit's arguments (NULLs, n, finiteness) into h->errmsg. */
int sfdopt_rbf_check_data(sfdopt_rbf *h, size_t n, const double *x, const double *y,
                          const char *func);

#endif /* SFDOPT_RBF_INTERNAL_H */
