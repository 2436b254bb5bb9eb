/* libsfdopt — random and optimal Latin hypercube designs (docs/sfdopt-lhs.md).
 *
 * A design of n points in d variables: every column, divided into n equal
 * strata, has exactly one point in each stratum (McKay, Beckman & Conover
 * 1979). An optimal design maximises the space filling over all such designs:
 *   - maximin: the largest minimum pairwise Euclidean distance d_min
 *     (Johnson, Moore & Ylvisaker 1990);
 *   - phi_p:   the smallest phi_p = (sum_{i<j} d_ij^-p)^(1/p) (Morris &
 *     Mitchell 1995, eq. 4), which for large p orders designs as maximin does.
 * Both are searched by the enhanced stochastic evolutionary algorithm (ESE) of
 * Jin, Chen & Sudjianto (2005), which minimises phi_p by column-wise element
 * exchanges; under "maximin" the design kept is the one of largest d_min met
 * during the search (ties: smaller phi_p).
 *
 * Designs are written row-major, n x d, in the unit cube [0, 1]^d; scale them
 * to the variables' bounds (linear or logarithmic per variable) with
 * sfdopt_lhs_scale. The same seed and options give bit-identical designs on
 * every run and thread count, unless a time limit is set. */
#ifndef SFDOPT_LHS_H
#define SFDOPT_LHS_H

#include <stddef.h>
#include <stdint.h>

#include "rotorsfd/sfdopt/export.h"
#include "rotorsfd/sfdopt/status.h"

SFDOPT_EXTERN_C_BEGIN

typedef struct sfdopt_lhs sfdopt_lhs;

/* Values of SFDOPT_LHS_CRITERION. */
typedef enum sfdopt_lhs_criterion {
  SFDOPT_LHS_CRITERION_NONE = 0,     /* a random Latin hypercube, no search */
  SFDOPT_LHS_CRITERION_MAXIMIN = 1,  /* largest minimum distance (default) */
  SFDOPT_LHS_CRITERION_PHI_P = 2     /* smallest phi_p */
} sfdopt_lhs_criterion;

/* Values of SFDOPT_LHS_PLACEMENT: where a point sits inside its stratum. */
typedef enum sfdopt_lhs_placement {
  SFDOPT_LHS_PLACEMENT_CENTRED = 0,  /* (i + 0.5) / n, the strata's midpoints (default) */
  SFDOPT_LHS_PLACEMENT_RANDOM = 1    /* (i + U) / n, U uniform in [0, 1) per stratum */
} sfdopt_lhs_placement;

/* Options (sfdopt_lhs_set / _get / _param_bounds); defaults in brackets.
 * ESE's own options follow Jin, Chen & Sudjianto (2005), sect. 4. */
typedef enum sfdopt_lhs_param {
  SFDOPT_LHS_CRITERION = 1,        /* sfdopt_lhs_criterion [MAXIMIN] */
  SFDOPT_LHS_P = 2,                /* exponent p of phi_p, [1, 1000] [50] */
  SFDOPT_LHS_PLACEMENT = 3,        /* sfdopt_lhs_placement [CENTRED] */
  SFDOPT_LHS_OUTER_ITERATIONS = 4, /* ESE outer iterations, [1, 1e9] [20] */
  SFDOPT_LHS_INNER_ITERATIONS = 5, /* M, exchanges accepted or not per outer iteration;
                                      0: min(2 ne d / J, 100), ne = n (n-1) / 2 [0] */
  SFDOPT_LHS_CANDIDATES = 6,       /* J, exchanges tried per inner iteration;
                                      0: min(ne / 5, 50), at least 1 [0] */
  SFDOPT_LHS_THRESHOLD_INIT = 7,   /* initial threshold / phi_p of the start, [0, 1] [0.005] */
  SFDOPT_LHS_ALPHA1 = 8,           /* threshold factor while improving, [0.01, 0.99] [0.8] */
  SFDOPT_LHS_ALPHA2 = 9,           /* slow decrease while exploring, [0.01, 0.99] [0.9] */
  SFDOPT_LHS_ALPHA3 = 10,          /* fast increase while exploring, [0.01, 0.99] [0.7] */
  SFDOPT_LHS_TOLERANCE = 11,       /* relative decrease of the best phi_p that counts as
                                      an improvement of an outer iteration, [0, 1] [1e-6] */
  SFDOPT_LHS_TIME_LIMIT = 12       /* CPU seconds of the calling thread for the search
                                      (POSIX CLOCK_THREAD_CPUTIME_ID; the process's
                                      clock() where that is missing), 0: none, [0, 1e9]
                                      [0]; checked every inner iteration and every 256
                                      candidate exchanges; ends the search normally.
                                      A limit makes the result depend on the machine */
} sfdopt_lhs_param;

/* What sfdopt_lhs_result reports about the last generated design. Distances
 * and phi_p (with the handle's p) are in the unit cube. */
typedef enum sfdopt_lhs_result_id {
  SFDOPT_LHS_RESULT_MIN_DISTANCE = 1,        /* d_min of the design */
  SFDOPT_LHS_RESULT_PHI_P = 2,               /* phi_p of the design */
  SFDOPT_LHS_RESULT_START_MIN_DISTANCE = 3,  /* d_min of the random start */
  SFDOPT_LHS_RESULT_START_PHI_P = 4,         /* phi_p of the random start */
  SFDOPT_LHS_RESULT_OUTER_ITERATIONS = 5,    /* outer iterations done */
  SFDOPT_LHS_RESULT_EXCHANGES_TRIED = 6      /* candidate exchanges evaluated */
} sfdopt_lhs_result_id;

/* Progress, once per ESE outer iteration (1, 2, ...) with the best values met
 * so far (unit cube). Non-zero stops the search: sfdopt_lhs_generate then
 * writes the design kept so far and returns SFDOPT_ECANCELLED. */
typedef int (*sfdopt_lhs_progress_fn)(void *userdata, size_t outer_iteration,
                                      double best_min_distance, double best_phi_p);

/* n_points >= 1, n_dims >= 1; the variables start as [0, 1], linear. */
SFDOPT_API int sfdopt_lhs_create(sfdopt_lhs **out, size_t n_points, size_t n_dims);
SFDOPT_API void sfdopt_lhs_destroy(sfdopt_lhs *h);
SFDOPT_API int sfdopt_lhs_clone(const sfdopt_lhs *h, sfdopt_lhs **out);
/* n_points and n_dims of sfdopt_lhs_create (0 for a NULL h). */
SFDOPT_API size_t sfdopt_lhs_point_count(const sfdopt_lhs *h);
SFDOPT_API size_t sfdopt_lhs_dim_count(const sfdopt_lhs *h);

SFDOPT_API int sfdopt_lhs_set(sfdopt_lhs *h, sfdopt_lhs_param p, double value);
SFDOPT_API int sfdopt_lhs_get(const sfdopt_lhs *h, sfdopt_lhs_param p, double *value);
SFDOPT_API int sfdopt_lhs_param_bounds(sfdopt_lhs_param p, double *lo, double *hi);
/* The message of the last call on h that failed, whatever its status
 * (SFDOPT_ECANCELLED and SFDOPT_ENOMEM included); a call that succeeds leaves it
 * as it was; "" until a call fails; never NULL. */
SFDOPT_API const char *sfdopt_lhs_errmsg(const sfdopt_lhs *h);

/* Seed of the generator [1]. */
SFDOPT_API int sfdopt_lhs_set_seed(sfdopt_lhs *h, uint64_t seed);
SFDOPT_API int sfdopt_lhs_get_seed(const sfdopt_lhs *h, uint64_t *seed);

/* Variable j (0-based): finite lo <= hi; log_scale non-zero maps the unit
 * coordinate u to exp(log lo + u (log hi - log lo)) and needs lo > 0. */
SFDOPT_API int sfdopt_lhs_set_bounds(sfdopt_lhs *h, size_t j, double lo, double hi,
                                     int log_scale);
SFDOPT_API int sfdopt_lhs_get_bounds(const sfdopt_lhs *h, size_t j, double *lo, double *hi,
                                     int *log_scale);

/* fn NULL removes the callback. */
SFDOPT_API int sfdopt_lhs_set_progress_callback(sfdopt_lhs *h, sfdopt_lhs_progress_fn fn,
                                                void *userdata);
/* Ask a running sfdopt_lhs_generate to stop (as NLopt's force_stop). It only
 * sets a volatile sig_atomic_t flag, so it may be called from the progress
 * callback or from a signal handler (Ctrl-C), not from another thread. The
 * search sees it at its next check (every inner iteration and every 256
 * candidate exchanges) and generate returns SFDOPT_ECANCELLED with the best
 * design so far written. Each generate call starts with the request cleared,
 * so a request made while no search runs has no effect. */
SFDOPT_API int sfdopt_lhs_force_stop(sfdopt_lhs *h);

/* Writes the design, n_points x n_dims row-major in [0, 1]^d, to unit.
 * SFDOPT_OK, or SFDOPT_ECANCELLED (callback / force stop) with the best design
 * found so far written and its sfdopt_lhs_result values, or SFDOPT_EINVAL /
 * SFDOPT_ENOMEM with unit untouched and the previous results still readable
 * (all of one earlier run). Memory: two n x n matrices of doubles while it
 * runs (SFDOPT_ENOMEM also when their size overflows). */
SFDOPT_API int sfdopt_lhs_generate(sfdopt_lhs *h, double *unit);
/* Maps n_rows x n_dims unit-cube points (each in [0, 1]) to the variables'
 * bounds; x may be unit itself. SFDOPT_EINVAL (x untouched): NULLs, a value
 * outside [0, 1] or NaN, or n_rows x n_dims doubles overflowing a size. */
SFDOPT_API int sfdopt_lhs_scale(sfdopt_lhs *h, size_t n_rows, const double *unit, double *x);
/* SFDOPT_EINVAL before the first successful (or cancelled) generate. */
SFDOPT_API int sfdopt_lhs_result(const sfdopt_lhs *h, sfdopt_lhs_result_id what,
                                 double *value);

/* The criteria of any design x (n x d, row-major, Euclidean distances):
 * d_min, and phi_p = (sum_{i<j} d_ij^-p)^(1/p) for p > 0 (computed relative
 * to d_min, so p = 50 neither overflows nor underflows). One point gives
 * d_min = +inf and phi_p = 0; coincident points d_min = 0 and phi_p = +inf.
 * SFDOPT_EINVAL for n = 0, d = 0, n x d doubles overflowing a size, NULL
 * pointers, p <= 0 or a non-finite coordinate; SFDOPT_ENONFINITE when every
 * squared distance of finite points overflows (coordinates beyond ~1e154).
 * On failure *out is untouched. */
SFDOPT_API int sfdopt_lhs_min_distance(size_t n, size_t d, const double *x, double *out);
SFDOPT_API int sfdopt_lhs_phi_p(size_t n, size_t d, const double *x, double p, double *out);

/* ---- Deprecated names, kept through 0.x (exported, same behaviour; calls
 * warn). docs/api-conventions.md gives the naming rules. */
SFDOPT_DEPRECATED("use sfdopt_lhs_point_count")
SFDOPT_API size_t sfdopt_lhs_n_points(const sfdopt_lhs *h);
SFDOPT_DEPRECATED("use sfdopt_lhs_dim_count")
SFDOPT_API size_t sfdopt_lhs_n_dims(const sfdopt_lhs *h);
SFDOPT_DEPRECATED("use sfdopt_lhs_set_progress_callback")
SFDOPT_API int sfdopt_lhs_set_progress(sfdopt_lhs *h, sfdopt_lhs_progress_fn fn,
                                       void *userdata);

SFDOPT_EXTERN_C_END

#endif /* SFDOPT_LHS_H */
