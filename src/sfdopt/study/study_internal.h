/* Internal to libsfdopt's study engine (rotorsfd/sfdopt/study.h,
 * docs/sfdopt-study.md): the handle, its results, and what the step files
 * share. */
#ifndef SFDOPT_STUDY_INTERNAL_H
#define SFDOPT_STUDY_INTERNAL_H

#include <math.h>
#include <signal.h>
#include <stddef.h>
#include <stdint.h>

#include "common/internal.h"
#include "rotorsfd/sfdopt/gp.h"
#include "rotorsfd/sfdopt/rbf.h"
#include "rotorsfd/sfdopt/study.h"

#define STUDY_MAX_DIM 1000   /* n_vars, n_outputs, an output's components */
#define STUDY_WHY 256        /* bytes of a failed design's message */
#define STUDY_MSG 512        /* bytes of the handle's message */
#define STUDY_N_PARAMS 21    /* options are indexed by sfdopt_study_param, 1 .. 20 */
/* A verified design meets a constraint within this fraction of |limit|: an
 * optimum on a constraint lands on either side of it, by SQP's tolerance
 * (SFDOPT_SQP_CTOL, 1e-9 of the scaled constraint) and the surrogate's
 * rounding. */
#define STUDY_FEASIBILITY_TOL 1e-6

typedef struct study_var {
  char *name;
  double lo, hi;
  int layout; /* sfdopt_study_layout */
} study_var;

typedef struct study_output {
  char *name;
  int role; /* sfdopt_study_role */
  double limit, weight;
  size_t comp;   /* components, 0 or >= 2 */
  size_t offset; /* of its first component in a row of the callback's c */
} study_output;

/* The designs of one phase (sfdopt_study_phase). */
typedef struct study_batch {
  size_t n;
  double *x;      /* n x n_vars */
  double *y;      /* n x n_outputs, NaN where failed or not evaluated */
  double *c;      /* n x n_components (NULL if none) */
  double *pred;   /* n x n_outputs */
  int *status;    /* 0, the callback's code, or the engine's (SFDOPT_STUDY_NOT_EVALUATED, _NOT_FINITE) */
  char *why;      /* n x STUDY_WHY */
} study_batch;

/* Output k's chosen surrogate: an RBF or a GP (family), the other NULL. */
typedef struct study_fit {
  int family;                       /* SFDOPT_STUDY_FAMILY_RBF or _GP */
  int kernel, transform, input_map; /* kernel: sfdopt_rbf_kernel, or for a GP
                                       SFDOPT_STUDY_GP_KERNEL_BASE + sfdopt_gp_kernel;
                                       FIT_*: transform LINEAR/LOG/NORM, map LINEAR/LOG/LAYOUT */
  double epsilon;
  size_t candidates;
  double loo_mean, loo_max, val_mean, val_max, val_worst;
  double scale;    /* the training values' largest magnitude */
  sfdopt_rbf *rbf; /* owned */
  sfdopt_gp *gp;   /* owned */
} study_fit;

typedef struct study_results {
  int step; /* the last sfdopt_study_step done */
  double lhs_dmin, val_dmin;
  size_t evaluations; /* rows given to the callback */
  size_t failed[4];   /* per phase */
  study_batch b[4];   /* indexed by sfdopt_study_phase; b[DESIGNS] has room for
                         SAMPLES + INFILL_BUDGET rows, n of them used */
  size_t infill_designs, infill_rounds;
  size_t chosen_at;           /* successful training designs at the last full choice */
  int target_met;
  char infill_end[STUDY_MSG]; /* why the infill ended (sfdopt_study_infill_end) */
  size_t n_rounds;        /* validation rounds: 1 + infill_rounds, after step 4 */
  size_t *round_designs;  /* n_rounds */
  double *round_err;      /* n_rounds x 2 n_outputs: the means, then the maxima */
  study_fit *fit;     /* n_outputs, after step 3 */
  int optimiser;      /* as run */
  size_t iterations, sur_evaluations;
  char termination[256];
  size_t n_front;
  double *front_x, *front_pred; /* n_front x n_vars, n_front x n_outputs */
  size_t n_rules;
  size_t *pick, *row; /* per rule: front index, verification row */
  size_t chosen_rule;
  size_t verify_rows; /* planned by step 6, evaluated by step 7 */
  size_t n_sens;
  double *sens; /* n_vars blocks of n_sens x (1 + n_outputs) */
} study_results;

struct sfdopt_study {
  size_t nv, no, ncomp; /* variables, outputs, components of all outputs */
  study_var *var;
  study_output *out;
  double opt[STUDY_N_PARAMS];
  double *start; /* nv */
  int start_set; /* 0: each variable's midpoint in its layout */
  uint64_t seed;
  sfdopt_study_eval_fn eval;
  void *eval_data;
  sfdopt_study_progress_fn progress;
  void *progress_data;
  volatile sig_atomic_t stop; /* read and written through study_stop_* */
  int running;
  char errmsg[STUDY_MSG];
  study_results r;
};

/* The handle's message, printf-style (truncated to STUDY_MSG). */
void study_msg(sfdopt_study *h, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* The stop request: safe from any thread and from a signal handler. */
void study_stop_set(sfdopt_study *h, int v);
int study_stop_requested(const sfdopt_study *h);

/* Option p's value as an integer (the options are doubles). */
static inline int study_opt_int(const sfdopt_study *h, sfdopt_study_param p) {
  return (int)h->opt[p];
}
static inline size_t study_opt_size(const sfdopt_study *h, sfdopt_study_param p) {
  return (size_t)h->opt[p];
}

/* The start design as a run uses it: the one set, else the midpoints. */
void study_start_of(const sfdopt_study *h, double *x);

/* ---- the unit-cube maps (study_map.c) ----------------------------------- */

/* Design x <-> the unit cube over the variables' bounds, variable j linear,
 * u = (x - lo) / (hi - lo), or, where log_[j] is set, logarithmic,
 * u = (ln x - ln lo) / (ln hi - ln lo). log_ NULL: every variable linear
 * (the optimisers' cube). */
void study_to_unit(const sfdopt_study *h, const int *log_, const double *x, double *u);
void study_to_physical(const sfdopt_study *h, const int *log_, const double *u, double *x);
/* The log flags of a surrogate input map (FIT_LINEAR, FIT_LOG, FIT_LAYOUT)
 * into log_[n_vars]; the layouts' flags for FIT_LAYOUT. */
void study_map_flags(const sfdopt_study *h, int input_map, int *log_);

/* ---- surrogates (study_surrogate.c) -------------------------------------- */

/* Output k's surrogate chosen by leave-one-out among the candidates, fitted
 * to the m designs x (m x n_vars) with values y (m x n_outputs) and
 * components c (m x n_components, or NULL); loo[m] its leave-one-out values.
 * SFDOPT_OK, or a status with the handle's message. */
int study_fit_output(sfdopt_study *h, size_t k, size_t m, const double *x, const double *y,
                     const double *c, study_fit *fit, double *loo);
/* Output k's surrogate refitted in the form fit has (family, kernel,
 * transform, input map; an RBF's shape parameter and a GP's hyperparameters
 * estimated again) to new data, as study_fit_output; fit is replaced only on
 * success. No message: the caller chooses again where the form fails (e.g.
 * SFDOPT_EINVAL, a logarithm of a new value <= 0). */
int study_refit_output(sfdopt_study *h, size_t k, size_t m, const double *x, const double *y,
                       const double *c, study_fit *fit, double *loo);
/* A GP of q outputs fitted on the unit cube to m designs z (m x n_vars,
 * coordinates as they are) with values v (m x q): sfdopt_gp_kernel kernel,
 * constant trend, the targets standardised, the nugget and the other
 * hyperparameters by maximum likelihood within sfdopt_gp's default bounds,
 * its random starts from the study's seed. On success *out owns it. */
int study_fit_gp(const sfdopt_study *h, size_t m, const double *z, const double *v, size_t q,
                 int kernel, sfdopt_gp **out);
/* The fitted values (m x q) of output k under transform t, q its
 * components for FIT_NORM, else 1; 0 when t does not apply (a logarithm of
 * a value <= 0). */
int study_fitted_values(const sfdopt_study *h, size_t k, int t, size_t m, const double *y,
                        const double *c, double *v);
/* Output k's value at design x, and where grad_u is not NULL its gradient in
 * the optimisers' (linear) unit coordinates. */
int study_predict_output(const sfdopt_study *h, size_t k, const double *x, double *value,
                         double *grad_u);
/* Output k's predicted standard deviation at x (NaN for an RBF). */
int study_predict_sd_output(const sfdopt_study *h, size_t k, const double *x, double *sd);
/* Every output's value at x (y[n_outputs]); the first failure's status. */
int study_predict_all(const sfdopt_study *h, const double *x, double *y);
void study_fit_free(study_fit *fit);
/* The relative error of prediction p of value a, as leave-one-out and
 * validation measure it: |p - a| / |a|, the denominator at least a billionth
 * of the training values' largest magnitude (fit_scale), so that an output
 * through zero still has a finite measure. */
static inline double study_rel_error(double p, double a, double fit_scale) {
  const double m = fabs(a), floor_ = fit_scale * 1e-9;
  return fabs(p - a) / (m >= floor_ ? m : floor_);
}

/* ---- optimisation and choice (study_optimise.c, study_choice.c) ---------- */

/* Step 5: SQP or NSGA-II on the surrogates; fills the results' optimiser,
 * counts, termination and front. SFDOPT_OK, SFDOPT_ECANCELLED, or an error
 * with the message. */
int study_optimise(sfdopt_study *h);
/* Constraint output o's violation at value v, scaled by |limit| (or, for a
 * zero limit, by the training values' largest magnitude, fit_scale): <= 0
 * where it is met (NSGA-II's g; SQP's c is -g). */
double study_constraint_g(const study_output *o, double fit_scale, double v);
/* Whether the values y[n_outputs] meet every constraint (within
 * STUDY_FEASIBILITY_TOL |limit|). */
int study_values_feasible(const sfdopt_study *h, const double *y);

/* The front index rule r picks among the front's predictions (n x n_outputs);
 * start[n_outputs] the start's predictions (for IMPROVE). */
int study_choose(const sfdopt_study *h, size_t rule, size_t n, const double *pred,
                 const double *start, size_t *pick);
/* The objectives' count and the output index of objective rank i. */
size_t study_objective_count(const sfdopt_study *h);
size_t study_objective_output(const sfdopt_study *h, size_t i);
size_t study_constraint_count(const sfdopt_study *h);

/* ---- threads (study_pool.c) ---------------------------------------------- */

/* task(ctx, i) for i in [0, n), on up to `threads` threads (the caller's
 * one of them); returns when all are done. Each task must write only its
 * own results. */
void study_pool_run(size_t n, int threads, void (*task)(void *ctx, size_t i), void *ctx);

/* ---- infill (study_infill.c) --------------------------------------------- */

/* Round `round`'s q infill designs (xnew: q x n_vars, physical, inside the
 * bounds) for the objectives whose largest validation error is above the
 * target (over: their output indices, the worst first, n_over >= 1), from
 * the m successful training designs x, y, c. SFDOPT_OK, or a status with
 * the handle's message. */
int study_infill_select(sfdopt_study *h, size_t round, const size_t *over, size_t n_over,
                        size_t m, const double *x, const double *y, const double *c, size_t q,
                        double *xnew);

/* ---- results (study_results.c) --------------------------------------------- */

void study_results_free(study_results *r, size_t n_outputs);
int study_batch_alloc(study_batch *b, size_t n, size_t nv, size_t no, size_t ncomp);

#endif /* SFDOPT_STUDY_INTERNAL_H */
