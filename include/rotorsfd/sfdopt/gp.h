/* libsfdopt — Gaussian-process regression (kriging) of a vector-valued
 * function of d inputs, with predicted variances (docs/sfdopt-gp.md).
 *
 * Each output j is an independent GP on the same inputs (its own
 * hyperparameters):
 *     y_j(x) = f(u)^T beta_j + Z_j(u),   cov Z_j(u, u') = s2_j k(u, u') + (n2_j + tau) [u = u'],
 * with u(x) the inputs mapped to the unit cube (optional), f the trend basis
 * (none, 1, or 1 and u: simple, ordinary or universal kriging; beta by
 * generalised least squares), k a squared-exponential or Matérn kernel with
 * one length scale per input (ARD), s2 the signal variance, n2 the nugget and
 * tau a fixed jitter.
 * The targets may be standardised first (scikit-learn's normalize_y), and the
 * hyperparameters are chosen by maximum likelihood (multi-start, bounded,
 * analytic gradients) or given. Predictions give the mean, the variance of
 * the latent function (the trend estimate's uncertainty included) and their
 * gradients; Dubrule's closed form gives leave-one-out errors without refits.
 *
 * A handle is used by one thread at a time (clone it for another); the const
 * calls (predictions, gradients, LOO, getters) may share one handle. */
#ifndef SFDOPT_GP_H
#define SFDOPT_GP_H

#include <stddef.h>
#include <stdint.h>

#include "rotorsfd/sfdopt/export.h"
#include "rotorsfd/sfdopt/status.h"

SFDOPT_EXTERN_C_BEGIN

typedef struct sfdopt_gp sfdopt_gp;

/* Correlation k(r) of the scaled distance r^2 = sum_k ((u_k - u'_k) / l_k)^2
 * (the definitions of scikit-learn's RBF and Matern kernels). */
typedef enum sfdopt_gp_kernel {
  SFDOPT_GP_SQUARED_EXPONENTIAL = 1, /* exp(-r^2 / 2) */
  SFDOPT_GP_MATERN32 = 2,            /* (1 + sqrt3 r) exp(-sqrt3 r) */
  SFDOPT_GP_MATERN52 = 3             /* (1 + sqrt5 r + 5 r^2 / 3) exp(-sqrt5 r) */
} sfdopt_gp_kernel;

/* The mean function, its coefficients estimated by generalised least squares. */
typedef enum sfdopt_gp_trend {
  SFDOPT_GP_TREND_ZERO = 0,     /* simple kriging: zero mean (scikit-learn's GP) */
  SFDOPT_GP_TREND_CONSTANT = 1, /* ordinary kriging */
  SFDOPT_GP_TREND_LINEAR = 2    /* universal kriging, 1 + d terms */
} sfdopt_gp_trend;

/* Variances (signal, nugget) are in the units of the standardised targets
 * while SFDOPT_GP_NORMALIZE_Y is 1, of the caller's y^2 otherwise; length
 * scales in the units of u (the unit cube while SFDOPT_GP_UNIT_SCALING is 1). */
typedef enum sfdopt_gp_param {
  SFDOPT_GP_KERNEL = 1,               /* a sfdopt_gp_kernel; default Matérn 5/2 */
  SFDOPT_GP_TREND = 2,                /* a sfdopt_gp_trend; default constant */
  SFDOPT_GP_NORMALIZE_Y = 3,          /* 1: y -> (y - mean) / std per output; default 1 */
  SFDOPT_GP_UNIT_SCALING = 4,         /* 1: inputs mapped to [0, 1]^d, 0: raw; default 1 */
  SFDOPT_GP_OPTIMIZE = 5,             /* 1: maximum likelihood, 0: the given values; default 1 */
  SFDOPT_GP_SIGNAL_VARIANCE = 6,      /* s2, first start or fixed value; default 1 */
  SFDOPT_GP_NUGGET = 7,               /* n2 >= 0, first start or fixed value; default 1e-6 */
  SFDOPT_GP_FIT_NUGGET = 8,           /* 1: n2 fitted within its bounds, 0: fixed; default 1 */
  SFDOPT_GP_LENGTH_SCALE_MIN = 9,     /* bounds of every l_k in the search; default 1e-2 */
  SFDOPT_GP_LENGTH_SCALE_MAX = 10,    /* default 1e2 */
  SFDOPT_GP_SIGNAL_VARIANCE_MIN = 11, /* default 1e-4 */
  SFDOPT_GP_SIGNAL_VARIANCE_MAX = 12, /* default 1e4 */
  SFDOPT_GP_NUGGET_MIN = 13,          /* default 1e-10 */
  SFDOPT_GP_NUGGET_MAX = 14,          /* default 1 */
  SFDOPT_GP_STARTS = 15,              /* starts of the likelihood search; default 10 */
  SFDOPT_GP_MAX_ITERATIONS = 16,      /* quasi-Newton iterations per start; default 200 */
  SFDOPT_GP_TOLERANCE = 17,           /* relative stop on the likelihood; default 1e-9 */
  SFDOPT_GP_JITTER = 18               /* tau added to K's diagonal (as the nugget, never
                                         fitted: scikit-learn's alpha); default 1e-10 */
} sfdopt_gp_param;

/* A GP of n_outputs functions of n_dims inputs, both in [1, INT_MAX / 2]
 * with n_dims x n_outputs doubles addressable; else SFDOPT_EINVAL, *out NULL. */
SFDOPT_API int sfdopt_gp_create(sfdopt_gp **out, size_t n_dims, size_t n_outputs);
SFDOPT_API void sfdopt_gp_destroy(sfdopt_gp *h);
/* Deep copy, including the fitted model and the seed. */
SFDOPT_API int sfdopt_gp_clone(const sfdopt_gp *h, sfdopt_gp **out);

/* Options take effect at the next fit; a fitted model keeps what it was
 * fitted with. A _MIN must stay below its _MAX. */
SFDOPT_API int sfdopt_gp_set(sfdopt_gp *h, sfdopt_gp_param p, double value);
SFDOPT_API int sfdopt_gp_get(const sfdopt_gp *h, sfdopt_gp_param p, double *value);
SFDOPT_API int sfdopt_gp_param_bounds(sfdopt_gp_param p, double *lo, double *hi);
/* The message of the last call on h that failed (a setter or the fit),
 * whatever its status; "" until one fails; never NULL. The const calls
 * report through their status alone. */
SFDOPT_API const char *sfdopt_gp_errmsg(const sfdopt_gp *h);

/* Box of the unit-cube map, u_k = (x_k - lo_k) / (hi_k - lo_k), lo_k < hi_k
 * finite; both NULL: the fitted data's min/max (the default). */
SFDOPT_API int sfdopt_gp_set_bounds(sfdopt_gp *h, const double *lo, const double *hi);
/* The length scales (n_dims values > 0, finite) of the first start, or the
 * fixed ones when SFDOPT_GP_OPTIMIZE is 0, for every output; NULL: all 1
 * (the default). Clipped into the search bounds when optimising. */
SFDOPT_API int sfdopt_gp_set_length_scales(sfdopt_gp *h, const double *length_scales);
/* Seed of the random starts after the first (default 0): the same seed and
 * options give the same bytes on any thread count, up to 512 points (and, with
 * a linear trend, 14 inputs; docs/sfdopt-gp.md, "Threads and reproducibility"). */
SFDOPT_API int sfdopt_gp_set_seed(sfdopt_gp *h, uint64_t seed);
SFDOPT_API int sfdopt_gp_get_seed(const sfdopt_gp *h, uint64_t *seed);

/* Fit to n points: x is n x n_dims and y n x n_outputs, row-major.
 * SFDOPT_EINVAL: NULLs, n < 1 or below the trend's terms, sizes that would
 * overflow, NaN or infinity in x or y; SFDOPT_ELINALG: the covariance matrix
 * is not positive definite at the given hyperparameters (coincident points
 * without a nugget: raise SFDOPT_GP_JITTER or fit the nugget), the trend's
 * normal matrix is singular (collinear points with a linear trend), or no
 * start of the search reached a positive definite matrix; SFDOPT_ENOMEM.
 * On failure the previous fit is kept whole; the message says why. */
SFDOPT_API int sfdopt_gp_fit(sfdopt_gp *h, size_t n, const double *x, const double *y);

/* Number of points of the fitted model (0 before the first fit). */
SFDOPT_API size_t sfdopt_gp_point_count(const sfdopt_gp *h);

/* At the n points x (n x n_dims): mean, variance and standard deviation of
 * every output (n x n_outputs each, row-major; any of them NULL is skipped,
 * not all). The variance is that of the latent function (no nugget), never
 * negative. SFDOPT_EINVAL: NULLs, no fit, NaN or infinite x, sizes that
 * overflow; SFDOPT_ENONFINITE: a result overflows at a finite x;
 * SFDOPT_ENOMEM. The outputs are untouched on failure; n = 0 does nothing. */
SFDOPT_API int sfdopt_gp_predict_many(const sfdopt_gp *h, size_t n, const double *x,
                                      double *mean, double *variance, double *stddev);
/* One point: mean[n_outputs], variance[n_outputs] (may be NULL). */
SFDOPT_API int sfdopt_gp_predict(const sfdopt_gp *h, const double *x, double *mean,
                                 double *variance);
/* dmean[k * n_outputs + j] = d mean_j / d x_k and dvariance likewise (may be
 * NULL), in the caller's units. Errors as sfdopt_gp_predict. */
SFDOPT_API int sfdopt_gp_gradient(const sfdopt_gp *h, const double *x, double *dmean,
                                  double *dvariance);

/* Output j's fitted hyperparameters: length_scales[n_dims], signal variance
 * and nugget (any may be NULL), in the units of SFDOPT_GP_* above. */
SFDOPT_API int sfdopt_gp_get_hyperparameters(const sfdopt_gp *h, size_t output,
                                             double *length_scales, double *signal_variance,
                                             double *nugget);
/* Output j's log marginal likelihood at its hyperparameters (of the
 * standardised targets while SFDOPT_GP_NORMALIZE_Y is 1; the trend at its
 * GLS estimate, i.e. the profile likelihood). */
SFDOPT_API int sfdopt_gp_get_log_likelihood(const sfdopt_gp *h, size_t output, double *ll);

/* e[i * n_outputs + j] = y_ij - mean_j^(-i)(x_i), the error at point i of
 * the model without point i (same hyperparameters, trend re-estimated), by
 * Dubrule's formula; n x n_outputs. SFDOPT_ENOMEM possible. */
SFDOPT_API int sfdopt_gp_loo_errors(const sfdopt_gp *h, double *e);
/* sqrt(mean of e^2) over all points and outputs. */
SFDOPT_API int sfdopt_gp_loo_rms(const sfdopt_gp *h, double *rms);

SFDOPT_EXTERN_C_END

#endif /* SFDOPT_GP_H */
