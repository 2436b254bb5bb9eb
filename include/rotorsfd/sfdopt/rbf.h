/* libsfdopt — radial basis function (RBF) surrogate of a vector-valued
 * function of d inputs (docs/sfdopt-rbf.md).
 *
 * The surrogate of output j is
 *     s_j(x) = sum_i c_ij phi(eps |u(x) - u_i|) + sum_l b_lj p_l(u(x)),
 * with u(x) the inputs mapped to the unit cube (optional), phi one of the
 * kernels below (the definitions of scipy.interpolate.RBFInterpolator), p_l
 * the monomials of an optional polynomial tail of degree 0 or 1, and the
 * coefficients the solution of the saddle-point system
 *     [A + lambda I  P] [c]   [y]
 *     [P^T           0] [b] = [0],   A_ik = phi(eps |u_i - u_k|),
 * (lambda: smoothing; 0 interpolates). All n_outputs share one factorisation.
 *
 * Leave-one-out errors come from Rippa's formula (Rippa 1999) without refits,
 * and sfdopt_rbf_select_epsilon picks the shape parameter minimising their
 * RMS. A handle is used by one thread at a time (clone it for another); the
 * const calls (predict, gradient, LOO) may share one handle across threads. */
#ifndef SFDOPT_RBF_H
#define SFDOPT_RBF_H

#include <stddef.h>

#include "rotorsfd/sfdopt/export.h"
#include "rotorsfd/sfdopt/status.h"

SFDOPT_EXTERN_C_BEGIN

typedef struct sfdopt_rbf sfdopt_rbf;

/* Kernels phi(r), r = eps |u - u_i|, signed as in scipy so that the system is
 * positive definite on the polynomial tail's complement. Thin-plate, cubic
 * and linear are shape-free: they ignore epsilon (it would only rescale the
 * smoothing). */
typedef enum sfdopt_rbf_kernel {
  SFDOPT_RBF_GAUSSIAN = 1,             /* exp(-r^2)           positive definite */
  SFDOPT_RBF_MULTIQUADRIC = 2,         /* -sqrt(1 + r^2)      needs degree >= 0 */
  SFDOPT_RBF_INVERSE_MULTIQUADRIC = 3, /* 1 / sqrt(1 + r^2)   positive definite */
  SFDOPT_RBF_THIN_PLATE_SPLINE = 4,    /* r^2 log r           needs degree 1 */
  SFDOPT_RBF_CUBIC = 5,                /* r^3                 needs degree 1 */
  SFDOPT_RBF_LINEAR = 6                /* -r                  needs degree >= 0 */
} sfdopt_rbf_kernel;

typedef enum sfdopt_rbf_param {
  SFDOPT_RBF_KERNEL = 1,        /* a sfdopt_rbf_kernel; default thin-plate spline */
  SFDOPT_RBF_EPSILON = 2,       /* shape parameter eps > 0; default 1 */
  SFDOPT_RBF_DEGREE = 3,        /* polynomial tail: -1 none, 0 constant, 1 linear; default 1 */
  SFDOPT_RBF_SMOOTHING = 4,     /* lambda >= 0 added to A's diagonal; default 0 */
  SFDOPT_RBF_UNIT_SCALING = 5,  /* 1: inputs mapped to [0, 1]^d, 0: raw; default 1 */
  SFDOPT_RBF_EPSILON_MIN = 6,   /* lower end of the epsilon search; default 0.01 */
  SFDOPT_RBF_EPSILON_MAX = 7,   /* upper end of the epsilon search; default 100 */
  SFDOPT_RBF_EPSILON_GRID = 8,  /* log-spaced grid points bracketing the minimum; default 13 */
  SFDOPT_RBF_EPSILON_TOL = 9    /* Brent tolerance on ln(eps); default 1e-3 */
} sfdopt_rbf_param;

/* A surrogate of n_outputs functions of n_dims inputs, both in [1, INT_MAX / 2]
 * (LAPACK counts in int) with n_dims x n_outputs doubles addressable; else
 * SFDOPT_EINVAL and *out = NULL. */
SFDOPT_API int sfdopt_rbf_create(sfdopt_rbf **out, size_t n_dims, size_t n_outputs);
SFDOPT_API void sfdopt_rbf_destroy(sfdopt_rbf *h);
/* Deep copy, including the fitted model. */
SFDOPT_API int sfdopt_rbf_clone(const sfdopt_rbf *h, sfdopt_rbf **out);

/* Options take effect at the next fit; a fitted model keeps the options it
 * was fitted with. */
SFDOPT_API int sfdopt_rbf_set(sfdopt_rbf *h, sfdopt_rbf_param p, double value);
SFDOPT_API int sfdopt_rbf_get(const sfdopt_rbf *h, sfdopt_rbf_param p, double *value);
SFDOPT_API int sfdopt_rbf_param_bounds(sfdopt_rbf_param p, double *lo, double *hi);
/* The message of the last call on h that failed (a setter, sfdopt_rbf_fit or
 * sfdopt_rbf_select_epsilon), whatever its status, SFDOPT_ENOMEM included; a
 * call that succeeds leaves it as it was; "" until a call fails; never NULL.
 * The const calls (predictions, gradients, LOO errors, getters) report
 * through their status alone. */
SFDOPT_API const char *sfdopt_rbf_errmsg(const sfdopt_rbf *h);

/* Box of the unit-cube scaling, u_k = (x_k - lo_k) / (hi_k - lo_k), with
 * lo_k < hi_k finite. Both NULL: scale by the fitted data's min/max again
 * (the default). Ignored while SFDOPT_RBF_UNIT_SCALING is 0. */
SFDOPT_API int sfdopt_rbf_set_bounds(sfdopt_rbf *h, const double *lo, const double *hi);

/* Fit to n points: x is n x n_dims and y n x n_outputs, both row-major.
 * SFDOPT_EINVAL: NULLs, n below the number of polynomial terms, n so large
 * that a size (n + q rows in int, (n + q)^2, n x n_dims, (n + q) x n_outputs
 * doubles) would overflow, NaN or infinity in x or y; SFDOPT_ELINALG: the
 * system is (numerically) singular, e.g. coincident points without smoothing
 * or collinear points with degree 1, or its solution overflows;
 * SFDOPT_ENOMEM. On failure the previous fit is kept whole (model, options in
 * effect and point count); the message says why. */
SFDOPT_API int sfdopt_rbf_fit(sfdopt_rbf *h, size_t n, const double *x, const double *y);

/* Choose epsilon in [SFDOPT_RBF_EPSILON_MIN, SFDOPT_RBF_EPSILON_MAX] minimising
 * the leave-one-out RMS over points and outputs (log grid, then Brent), set
 * SFDOPT_RBF_EPSILON to it and fit with it. Values whose system is singular
 * count as infinitely bad. epsilon and loo_rms (either may be NULL) receive
 * the choice and its LOO RMS.
 * A shape-free kernel (thin-plate, cubic, linear) has nothing to choose: it
 * is fitted once, exactly as sfdopt_rbf_fit would, *epsilon receives 1 (the
 * value in effect) and SFDOPT_RBF_EPSILON is left as it was (it takes effect
 * only once a kernel with a shape is selected).
 * Errors as sfdopt_rbf_fit, plus SFDOPT_ELINALG when every epsilon tried is
 * singular; on failure the previous fit, SFDOPT_RBF_EPSILON, *epsilon and
 * *loo_rms are all left as they were. */
SFDOPT_API int sfdopt_rbf_select_epsilon(sfdopt_rbf *h, size_t n, const double *x,
                                         const double *y, double *epsilon, double *loo_rms);

/* Number of points of the fitted model (0 before the first fit). */
SFDOPT_API size_t sfdopt_rbf_point_count(const sfdopt_rbf *h);

/* y[n_outputs] at one point x[n_dims]. SFDOPT_EINVAL: NULLs, no fit yet, or
 * x holds NaN or infinity; SFDOPT_ENONFINITE: the surrogate overflows at this
 * finite x (far outside the data, e.g. a cubic kernel at |x| = 1e150).
 * On any failure y is left untouched. */
SFDOPT_API int sfdopt_rbf_predict(const sfdopt_rbf *h, const double *x, double *y);
/* y (n x n_outputs) at the n points x (n x n_dims), row-major; n = 0 does
 * nothing. Errors as sfdopt_rbf_predict (any point), plus SFDOPT_EINVAL when
 * n x n_dims or n x n_outputs doubles overflow a size_t, and SFDOPT_ENOMEM:
 * the values are computed into a scratch of n x n_outputs doubles and copied
 * to y only when all are finite, so y is untouched on failure. */
SFDOPT_API int sfdopt_rbf_predict_many(const sfdopt_rbf *h, size_t n, const double *x,
                                       double *y);
/* g[k * n_outputs + j] = d s_j / d x_k at x (n_dims x n_outputs, row-major),
 * in the caller's units. The linear kernel's cone has no gradient at a
 * centre; the centre's own term is taken as 0 there. Errors as
 * sfdopt_rbf_predict (and SFDOPT_ENOMEM beyond 256 doubles of scratch); g is
 * untouched on failure. */
SFDOPT_API int sfdopt_rbf_gradient(const sfdopt_rbf *h, const double *x, double *g);

/* e[i * n_outputs + j] = y_ij - s_j^(-i)(x_i), the error at point i of the fit
 * without point i (same kernel, epsilon, smoothing and input scaling), by
 * Rippa's formula e_i = c_i / (M^-1)_ii on the augmented matrix M.
 * e has sfdopt_rbf_point_count(h) x n_outputs entries. SFDOPT_ENOMEM possible. */
SFDOPT_API int sfdopt_rbf_loo_errors(const sfdopt_rbf *h, double *e);
/* sqrt(mean of e^2) over all points and outputs. */
SFDOPT_API int sfdopt_rbf_loo_rms(const sfdopt_rbf *h, double *rms);

/* ---- Deprecated names, kept through 0.x (exported, same behaviour; calls
 * warn). docs/api-conventions.md gives the naming rules. */
SFDOPT_DEPRECATED("use sfdopt_rbf_point_count")
SFDOPT_API size_t sfdopt_rbf_n_points(const sfdopt_rbf *h);

SFDOPT_EXTERN_C_END

#endif /* SFDOPT_RBF_H */
