/* libsfdopt — adaptive infill on a kriging model (docs/sfdopt-infill.md):
 * where to evaluate next, given a GP fitted to the data so far.
 *
 * Criteria, every objective minimised, from a GP's predicted mean mu and
 * standard deviation sigma (of the latent function):
 *   - expected improvement over f_min (Jones, Schonlau & Welch 1998, eq. 15):
 *       EI = (f_min - mu) Phi(z) + sigma phi(z),  z = (f_min - mu) / sigma;
 *   - lower confidence bound mu - kappa sigma (Cox & John 1997), maximised as
 *     kappa sigma - mu;
 *   - maximum variance sigma^2;
 *   - expected hypervolume improvement of two objectives over the current
 *     non-dominated set (Emmerich, Giannakoglou & Naujoks 2006; the exact 2-D
 *     sum of Yang et al. 2019), for fronts.
 * Selection maximises the criterion over the design box: a seeded random
 * Latin hypercube of candidates, then a compass search from the best few.
 * A batch of q points is chosen one at a time, each time adding the chosen
 * point to the data with a believed (kriging believer) or lied (constant
 * liar: min, mean or max of the data) value and refitting the GP at the same
 * hyperparameters (Ginsbourger, Le Riche & Carraro 2010), so the q points can
 * be evaluated together.
 *
 * A handle is used by one thread at a time; the same options, seed and data
 * give the same points on any thread count (within the GP's own limits,
 * docs/sfdopt-gp.md). */
#ifndef SFDOPT_INFILL_H
#define SFDOPT_INFILL_H

#include <stddef.h>
#include <stdint.h>

#include "rotorsfd/sfdopt/export.h"
#include "rotorsfd/sfdopt/gp.h"
#include "rotorsfd/sfdopt/status.h"

SFDOPT_EXTERN_C_BEGIN

typedef struct sfdopt_infill sfdopt_infill;

/* Values of SFDOPT_INFILL_CRITERION. */
typedef enum sfdopt_infill_criterion {
  SFDOPT_INFILL_EI = 1,       /* expected improvement of output SFDOPT_INFILL_OUTPUT */
  SFDOPT_INFILL_LCB = 2,      /* lower confidence bound of that output */
  SFDOPT_INFILL_VARIANCE = 3, /* its predicted variance */
  SFDOPT_INFILL_EHVI = 4      /* expected hypervolume improvement of outputs
                                 SFDOPT_INFILL_OUTPUT and SFDOPT_INFILL_OUTPUT + 1 */
} sfdopt_infill_criterion;

/* Values of SFDOPT_INFILL_BATCH: the value given to a chosen point of a
 * batch before the next is chosen. */
typedef enum sfdopt_infill_batch {
  SFDOPT_INFILL_BELIEVER = 0,  /* the GP's mean there (kriging believer) */
  SFDOPT_INFILL_LIAR_MIN = 1,  /* the data's minimum, per output (constant liar) */
  SFDOPT_INFILL_LIAR_MEAN = 2, /* the data's mean */
  SFDOPT_INFILL_LIAR_MAX = 3   /* the data's maximum */
} sfdopt_infill_batch;

/* Options (sfdopt_infill_set / _get / _param_bounds); defaults in brackets. */
typedef enum sfdopt_infill_param {
  SFDOPT_INFILL_CRITERION = 1,          /* sfdopt_infill_criterion [EI] */
  SFDOPT_INFILL_KAPPA = 2,              /* kappa of the LCB, [0, 1e3] [2] */
  SFDOPT_INFILL_BATCH = 3,              /* sfdopt_infill_batch [BELIEVER] */
  SFDOPT_INFILL_OUTPUT = 4,             /* the GP output that is the objective (the
                                           first of two for EHVI) [0] */
  SFDOPT_INFILL_CANDIDATES = 5,         /* Latin-hypercube candidates per point;
                                           0: 100 n_dims [0] */
  SFDOPT_INFILL_STARTS = 6,             /* best candidates refined by compass search,
                                           [0, 1000] [4] */
  SFDOPT_INFILL_TOLERANCE = 7,          /* the compass search's last step, relative to
                                           the box's width, [1e-12, 0.5] [1e-4] */
  SFDOPT_INFILL_INITIAL_POINTS = 8,     /* sfdopt_infill_run's maximin LHS; 0: 10 n_dims
                                           (Jones et al. 1998) [0] */
  SFDOPT_INFILL_BATCH_SIZE = 9,         /* q of sfdopt_infill_run, [1, 1e6] [1] */
  SFDOPT_INFILL_TARGET = 10,            /* sfdopt_infill_run stops once the objective's
                                           best value is <= this (EI, LCB, VARIANCE)
                                           [-DBL_MAX: never] */
  SFDOPT_INFILL_TARGET_HYPERVOLUME = 11 /* ... once the hypervolume of the evaluated
                                           points (EHVI, to the reference point) is >=
                                           this [DBL_MAX: never] */
} sfdopt_infill_param;

/* ---- The criteria as closed forms (pure functions) ------------------------ */

/* EI of a N(mu, sigma^2) value below f_min, and its derivatives by mu and by
 * sigma (-Phi(z) and phi(z); either pointer may be NULL). sigma = 0 gives
 * max(f_min - mu, 0). Computed without cancellation far in the tail (a
 * continued fraction for z < -5), so it is > 0 for every sigma > 0 until it
 * underflows. SFDOPT_EINVAL: ei NULL, sigma < 0, a NaN or infinite input;
 * outputs untouched on failure. */
SFDOPT_API int sfdopt_infill_expected_improvement(double mu, double sigma, double f_min,
                                                  double *ei, double *dei_dmu,
                                                  double *dei_dsigma);
/* mu - kappa sigma (kappa >= 0, sigma >= 0, finite). */
SFDOPT_API int sfdopt_infill_lower_confidence_bound(double mu, double sigma, double kappa,
                                                    double *lcb);
/* Expected hypervolume improvement, two objectives, of an independent
 * N(mu_k, sigma_k^2) point over the set F (n x 2, row-major; n = 0 allowed,
 * F may then be NULL) to the reference point ref: only the points of F that
 * strictly dominate ref count, dominated ones add nothing. Exact: the
 * non-dominated region below ref split into n' + 1 strips, EHVI = sum over
 * strips of E[(b - Y1)^+]-differences times E[(u - Y2)^+]
 * (docs/sfdopt-infill.md). sigma_k = 0 allowed (then the improvement
 * itself). SFDOPT_EINVAL: NULLs, a negative sigma, NaN or infinity;
 * SFDOPT_ENONFINITE: the sum overflows (coordinates near DBL_MAX);
 * SFDOPT_ENOMEM. *ehvi untouched on failure. */
SFDOPT_API int sfdopt_infill_ehvi_2d(const double mu[2], const double sigma[2], const double *F,
                                     size_t n, const double ref[2], double *ehvi);

/* ---- Selection ------------------------------------------------------------ */

/* Infill in n_dims >= 1 variables; the box starts as [0, 1]^n_dims. */
SFDOPT_API int sfdopt_infill_create(sfdopt_infill **out, size_t n_dims);
SFDOPT_API void sfdopt_infill_destroy(sfdopt_infill *h);
SFDOPT_API int sfdopt_infill_clone(const sfdopt_infill *h, sfdopt_infill **out);

SFDOPT_API int sfdopt_infill_set(sfdopt_infill *h, sfdopt_infill_param p, double value);
SFDOPT_API int sfdopt_infill_get(const sfdopt_infill *h, sfdopt_infill_param p, double *value);
SFDOPT_API int sfdopt_infill_param_bounds(sfdopt_infill_param p, double *lo, double *hi);
/* The message of the last call on h that failed, whatever its status; ""
 * until one fails; never NULL. */
SFDOPT_API const char *sfdopt_infill_errmsg(const sfdopt_infill *h);

/* The design box, lo_k < hi_k finite (n_dims values each). */
SFDOPT_API int sfdopt_infill_set_bounds(sfdopt_infill *h, const double *lo, const double *hi);
/* EHVI's reference point (2 finite values); NULL: from the data at each
 * selection, max + 0.1 (max - min) per objective (1 added where max = min). */
SFDOPT_API int sfdopt_infill_set_reference(sfdopt_infill *h, const double *ref);
/* Seed of the candidates (default 0); sub-stream k for the batch's k-th point. */
SFDOPT_API int sfdopt_infill_set_seed(sfdopt_infill *h, uint64_t seed);
SFDOPT_API int sfdopt_infill_get_seed(const sfdopt_infill *h, uint64_t *seed);

/* The criterion (larger is better: EI, kappa sigma - mu, sigma^2, EHVI) at
 * n_points points (n_points x n_dims) of gp, fitted to the n points (x, y)
 * given here (y: n x the GP's outputs; f_min, the front and the automatic
 * reference come from them). values[n_points]. */
SFDOPT_API int sfdopt_infill_evaluate(sfdopt_infill *h, const sfdopt_gp *gp, size_t n,
                                      const double *x, const double *y, size_t n_points,
                                      const double *points, double *values);

/* The next q >= 1 points (xnew: q x n_dims), inside the box, each at least
 * 1e-6 box widths (max norm) from the data and from each other. gp must be
 * fitted to exactly the n points (x, y) (n = sfdopt_gp_point_count(gp));
 * it is not changed: for q > 1 the refits with believed or lied values are
 * on internal copies at gp's hyperparameters, input map and
 * standardisation, never re-estimated. SFDOPT_EINVAL: NULLs, q = 0, n not
 * the GP's point count, the GP's dimension not n_dims, too few outputs for
 * the criterion, NaN in x or y; SFDOPT_ELINALG: a refit's matrix is not
 * positive definite; SFDOPT_ENOCONVERGE: no candidate has a finite
 * criterion away from the data; SFDOPT_ENOMEM. xnew untouched on failure. */
SFDOPT_API int sfdopt_infill_select(sfdopt_infill *h, const sfdopt_gp *gp, size_t n,
                                    const double *x, const double *y, size_t q, double *xnew);

/* ---- The loop ------------------------------------------------------------- */

/* Evaluates n_points points x (n_points x n_dims) into y (n_points x the
 * GP's outputs), e.g. on threads; non-zero stops the run (SFDOPT_ECALLBACK). */
typedef int (*sfdopt_infill_fn)(void *userdata, size_t n_points, const double *x, double *y);

SFDOPT_API int sfdopt_infill_set_objective(sfdopt_infill *h, sfdopt_infill_fn fn,
                                           void *userdata);

/* Runs the loop: a maximin LHS of SFDOPT_INFILL_INITIAL_POINTS (the seed's),
 * evaluated as one batch, then until budget evaluations or the target: fit
 * gp (with its own options), select a batch of SFDOPT_INFILL_BATCH_SIZE
 * (fewer at the end of the budget), evaluate it. x (budget x n_dims) and y
 * (budget x the GP's outputs) receive the points in evaluation order and
 * *count how many; on return gp is fitted to all of them. SFDOPT_OK
 * (budget or target reached), SFDOPT_ECALLBACK, SFDOPT_ENONFINITE (the
 * objective gave NaN or inf; that batch is not kept), or a fit's or a
 * selection's error, with *count and x, y the points evaluated so far. */
SFDOPT_API int sfdopt_infill_run(sfdopt_infill *h, sfdopt_gp *gp, size_t budget, double *x,
                                 double *y, size_t *count);

SFDOPT_EXTERN_C_END

#endif /* SFDOPT_INFILL_H */
