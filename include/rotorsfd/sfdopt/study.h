/* libsfdopt — the surrogate-based design study as one engine
 * (docs/sfdopt-study.md). It knows nothing of rotors: the caller's simulator
 * is a batch callback.
 *
 * A study of n_vars design variables and n_outputs outputs runs these steps:
 *   1. LHS: an optimal (maximin) Latin hypercube of SFDOPT_STUDY_SAMPLES
 *      designs, each variable laid out linearly or logarithmically;
 *   2. evaluation: the designs through the callback, in one batch (the caller
 *      decides threads, MPI or a job queue); a design the callback marks as
 *      failed is kept with its message and left out of the surrogates;
 *   3. surrogates: one per output, chosen by leave-one-out among families
 *      (RBF, and with SFDOPT_STUDY_SURROGATE_FAMILIES kriging too), kernels
 *      (RBF shape parameters by LOO too, GP hyperparameters by maximum
 *      likelihood), output transforms (the value, its logarithm, or for an
 *      output with components, the components' norm) and input maps (each
 *      variable's own layout, or all linear / all log);
 *   4. validation: a second Latin hypercube of SFDOPT_STUDY_VALIDATION
 *      designs, evaluated, its mean and largest relative errors per output;
 *      then, while an objective's largest validation error is above
 *      SFDOPT_STUDY_INFILL_TARGET and the budget SFDOPT_STUDY_INFILL_BUDGET
 *      is not spent, infill rounds: a batch of SFDOPT_STUDY_INFILL_BATCH
 *      training designs where those objectives' kriging models of ln value
 *      expect the largest errors (SFDOPT_STUDY_INFILL_CRITERION),
 *      evaluated, each surrogate refitted in the form step 3 chose, and the
 *      validation errors measured again (docs/sfdopt-study.md, "Infill");
 *   5. optimisation on the surrogates: SQP for one objective (from the start
 *      design and from the best training design; the better end kept),
 *      NSGA-II for several; constraints on the predicted outputs in both;
 *   6. choice: one design from the NSGA-II front by a rule
 *      (sfdopt_study_choice), every other rule's pick kept beside it;
 *   7. verification: the start design, the optimum and the other rules'
 *      picks evaluated, in one batch in that order (a pick equal to an
 *      earlier row is not evaluated twice), each constraint met or not;
 * and the surrogates' one-variable sensitivity through the optimum.
 * Every step's results are readable from the handle after sfdopt_study_run,
 * also when the run stopped early (up to the last step done).
 *
 * Same settings, seed and callback results give the same bytes on every run
 * and thread count: the engine is serial but for the surrogate candidates'
 * fits (SFDOPT_STUDY_THREADS), each of which is independent, and the
 * callback's rows are independent. */
#ifndef SFDOPT_STUDY_H
#define SFDOPT_STUDY_H

#include <stddef.h>
#include <stdint.h>

#include "rotorsfd/sfdopt/export.h"
#include "rotorsfd/sfdopt/status.h"

SFDOPT_EXTERN_C_BEGIN

typedef struct sfdopt_study sfdopt_study;

/* How a variable is laid out in the Latin hypercubes (and the surrogates'
 * default input map). */
typedef enum sfdopt_study_layout {
  SFDOPT_STUDY_LINEAR = 0,
  SFDOPT_STUDY_LOG = 1 /* needs lo > 0 */
} sfdopt_study_layout;

/* What an output is to the optimisation. Constraints bound the output's
 * value: value <= limit (UPPER) or value >= limit (LOWER). */
typedef enum sfdopt_study_role {
  SFDOPT_STUDY_OBJECTIVE = 0,  /* minimised */
  SFDOPT_STUDY_MONITOR = 1,    /* modelled, validated and reported only */
  SFDOPT_STUDY_UPPER = 2,      /* constraint value <= limit */
  SFDOPT_STUDY_LOWER = 3       /* constraint value >= limit */
} sfdopt_study_role;

/* The statuses the engine itself gives a design: positive, so that they
 * never collide with the callback's own codes (0 or negative). */
enum {
  SFDOPT_STUDY_NOT_EVALUATED = 1, /* its batch has not run (a stop) or was discarded */
  SFDOPT_STUDY_NOT_FINITE = 2     /* the callback reported success with a NaN or
                                     infinite value */
};

/* The batches the callback is given. */
typedef enum sfdopt_study_phase {
  SFDOPT_STUDY_PHASE_DESIGNS = 1,      /* the training designs (step 2) */
  SFDOPT_STUDY_PHASE_VALIDATION = 2,   /* step 4 */
  SFDOPT_STUDY_PHASE_VERIFICATION = 3, /* step 7: row 0 the start, row 1 the optimum,
                                          then the other rules' distinct picks */
  SFDOPT_STUDY_PHASE_INFILL = 4        /* an infill round of step 4: the callback's
                                          phase only, its designs are training designs
                                          (phase DESIGNS, rows SAMPLES on) */
} sfdopt_study_phase;

/* The steps, for progress and for how far a run got. */
typedef enum sfdopt_study_step {
  SFDOPT_STUDY_STEP_NONE = 0,
  SFDOPT_STUDY_STEP_LHS = 1,
  SFDOPT_STUDY_STEP_EVALUATION = 2,
  SFDOPT_STUDY_STEP_SURROGATES = 3,
  SFDOPT_STUDY_STEP_VALIDATION = 4,
  SFDOPT_STUDY_STEP_OPTIMISATION = 5,
  SFDOPT_STUDY_STEP_CHOICE = 6,
  SFDOPT_STUDY_STEP_VERIFICATION = 7,
  SFDOPT_STUDY_STEP_SENSITIVITY = 8   /* the last: a complete run has done it */
} sfdopt_study_step;

/* Values of SFDOPT_STUDY_OPTIMISER. */
typedef enum sfdopt_study_optimiser {
  SFDOPT_STUDY_OPTIMISER_AUTO = 0,  /* SQP for one objective, NSGA-II for more */
  SFDOPT_STUDY_OPTIMISER_SQP = 1,   /* one objective only */
  SFDOPT_STUDY_OPTIMISER_NSGA2 = 2
} sfdopt_study_optimiser;

/* Rules that pick one design from the NSGA-II front (values of
 * SFDOPT_STUDY_CHOICE). The objectives are the predicted values, scaled to
 * [0, 1] over the front; the front holds only designs predicted to meet the
 * constraints when there are such. */
typedef enum sfdopt_study_choice {
  SFDOPT_STUDY_CHOICE_IDEAL = 0,   /* nearest the ideal point, weighted Euclidean distance
                                      (sfdopt_study_set_output's weight) */
  SFDOPT_STUDY_CHOICE_IMPROVE = 1, /* as IDEAL among the designs predicted no worse than
                                      the start in every objective (all, if none is) */
  SFDOPT_STUDY_CHOICE_MIN = 2      /* least objective k (SFDOPT_STUDY_CHOICE_OBJECTIVE),
                                      then the others in their order */
} sfdopt_study_choice;

/* Surrogate forms (SFDOPT_STUDY_OUTPUT_TRANSFORM, SFDOPT_STUDY_INPUT_MAP and
 * sfdopt_study_surrogate_get); SFDOPT_STUDY_AUTO lets leave-one-out choose. */
enum {
  SFDOPT_STUDY_AUTO = -1,
  SFDOPT_STUDY_FIT_LINEAR = 0,  /* output: the value; input map: every variable linear */
  SFDOPT_STUDY_FIT_LOG = 1,     /* output: ln value (values > 0); input: every variable log */
  SFDOPT_STUDY_FIT_NORM = 2,    /* output: its components, value = their Euclidean norm */
  SFDOPT_STUDY_FIT_LAYOUT = 3   /* input map: each variable as it is laid out */
};

/* Surrogate families: SFDOPT_STUDY_SURROGATE_FAMILIES is a mask of them,
 * SFDOPT_STUDY_SURROGATE_FAMILY reports the chosen one. */
enum {
  SFDOPT_STUDY_FAMILY_RBF = 1, /* sfdopt_rbf */
  SFDOPT_STUDY_FAMILY_GP = 2   /* sfdopt_gp: kriging */
};

/* SFDOPT_STUDY_SURROGATE_KERNEL of a GP surrogate is this plus its
 * sfdopt_gp_kernel (101 squared exponential, 102 Matern 3/2, 103 Matern 5/2),
 * apart from the RBF kernels' values. */
enum { SFDOPT_STUDY_GP_KERNEL_BASE = 100 };

/* Options (sfdopt_study_set / _get / _param_bounds); defaults in brackets. */
typedef enum sfdopt_study_param {
  SFDOPT_STUDY_SAMPLES = 1,            /* training designs, [2, 1e6] [80] */
  SFDOPT_STUDY_VALIDATION = 2,         /* validation designs, [0, 1e6] [10] */
  SFDOPT_STUDY_OPTIMISER = 3,          /* sfdopt_study_optimiser [AUTO] */
  SFDOPT_STUDY_POPULATION = 4,         /* NSGA-II, even, [4, 1e5] [40] */
  SFDOPT_STUDY_GENERATIONS = 5,        /* NSGA-II, [0, 1e9] [200] */
  SFDOPT_STUDY_CROSSOVER_PROB = 6,     /* NSGA-II SBX probability, [0, 1] [0.9] */
  SFDOPT_STUDY_ETA_C = 7,              /* NSGA-II SBX index, [0, 1000] [10] */
  SFDOPT_STUDY_ETA_M = 8,              /* NSGA-II mutation index, [0, 1000] [20] */
  SFDOPT_STUDY_CHOICE = 9,             /* sfdopt_study_choice [IDEAL] */
  SFDOPT_STUDY_CHOICE_OBJECTIVE = 10,  /* for CHOICE_MIN: the objective's rank among the
                                          objectives (0 the first), [0, 1e6] [0] */
  SFDOPT_STUDY_KERNEL = 11,            /* a sfdopt_rbf_kernel, or SFDOPT_STUDY_AUTO [AUTO] */
  SFDOPT_STUDY_OUTPUT_TRANSFORM = 12,  /* FIT_LINEAR, FIT_LOG, FIT_NORM (where an output has
                                          components, else its LOO choice) or AUTO [AUTO] */
  SFDOPT_STUDY_INPUT_MAP = 13,         /* FIT_LINEAR, FIT_LOG, FIT_LAYOUT or AUTO [AUTO] */
  SFDOPT_STUDY_SENSITIVITY_POINTS = 14, /* per variable, 0 none, [0, 1e6] [41] */
  SFDOPT_STUDY_SURROGATE_FAMILIES = 15, /* the candidates' families, a mask of
                                           SFDOPT_STUDY_FAMILY_*, [1, 3] [RBF | GP];
                                           SFDOPT_STUDY_KERNEL restricts the RBF ones only */
  SFDOPT_STUDY_INFILL_BUDGET = 16,      /* infill designs at most, 0 none, [0, 1e6] [80] */
  SFDOPT_STUDY_INFILL_TARGET = 17,      /* the objectives' largest relative validation
                                           error that ends the infill, [0, 1e6] [0.1] */
  SFDOPT_STUDY_INFILL_BATCH = 18,       /* infill designs per round, [1, 1e6] [10] */
  SFDOPT_STUDY_INFILL_CRITERION = 19,   /* sfdopt_study_infill_criterion [EPE] */
  SFDOPT_STUDY_THREADS = 20             /* threads the surrogate candidates of an output
                                           are fitted on (the engine's only threads; the
                                           same bytes for any value), [1, 256] [1] */
} sfdopt_study_param;

/* Where the infill designs go (SFDOPT_STUDY_INFILL_CRITERION), on each
 * objective's kriging model of ln value (docs/sfdopt-study.md, "Infill"). */
typedef enum sfdopt_study_infill_criterion {
  SFDOPT_STUDY_INFILL_EPE = 0,     /* largest expected squared prediction error: the
                                      variance plus the nearest design's squared
                                      leave-one-out error (Liu, Cai & Ong 2017) */
  SFDOPT_STUDY_INFILL_VARIANCE = 1 /* largest variance (sfdopt_infill) */
} sfdopt_study_infill_criterion;

/* What sfdopt_study_result reports (a run must have reached the step). */
typedef enum sfdopt_study_result_id {
  SFDOPT_STUDY_RESULT_STEP = 1,                   /* the last sfdopt_study_step done */
  SFDOPT_STUDY_RESULT_LHS_MIN_DISTANCE = 2,       /* maximin criterion, unit cube */
  SFDOPT_STUDY_RESULT_VALIDATION_MIN_DISTANCE = 3,
  SFDOPT_STUDY_RESULT_FAILED_DESIGNS = 4,         /* training designs the callback failed */
  SFDOPT_STUDY_RESULT_FAILED_VALIDATION = 5,
  SFDOPT_STUDY_RESULT_ITERATIONS = 6,             /* SQP iterations (both starts) or generations */
  SFDOPT_STUDY_RESULT_SURROGATE_EVALUATIONS = 7,  /* of the optimiser */
  SFDOPT_STUDY_RESULT_OPTIMISER = 8,              /* SFDOPT_STUDY_OPTIMISER_SQP or _NSGA2 as run */
  SFDOPT_STUDY_RESULT_EVALUATIONS = 9,            /* rows given to the callback */
  SFDOPT_STUDY_RESULT_INFILL_DESIGNS = 10,        /* training designs added by infill */
  SFDOPT_STUDY_RESULT_INFILL_ROUNDS = 11,         /* infill rounds run */
  SFDOPT_STUDY_RESULT_INFILL_TARGET_MET = 12      /* 1: every objective's largest
                                                     validation error <= the target at the
                                                     end of step 4; 0: not (budget spent,
                                                     infill off, nothing validated) */
} sfdopt_study_result_id;

/* What sfdopt_study_surrogate_get reports about output k's surrogate. */
typedef enum sfdopt_study_surrogate_field {
  SFDOPT_STUDY_SURROGATE_KERNEL = 1,          /* sfdopt_rbf_kernel, or for a GP
                                                 SFDOPT_STUDY_GP_KERNEL_BASE + sfdopt_gp_kernel */
  SFDOPT_STUDY_SURROGATE_TRANSFORM = 2,       /* FIT_LINEAR, FIT_LOG or FIT_NORM */
  SFDOPT_STUDY_SURROGATE_INPUT_MAP = 3,       /* FIT_LINEAR, FIT_LOG or FIT_LAYOUT */
  SFDOPT_STUDY_SURROGATE_EPSILON = 4,         /* shape parameter (1 for shape-free kernels
                                                 and for a GP) */
  SFDOPT_STUDY_SURROGATE_CANDIDATES = 5,      /* fits compared */
  SFDOPT_STUDY_SURROGATE_LOO_MEAN = 6,        /* relative leave-one-out errors of the value */
  SFDOPT_STUDY_SURROGATE_LOO_MAX = 7,
  SFDOPT_STUDY_SURROGATE_VALIDATION_MEAN = 8, /* relative errors on the validation designs */
  SFDOPT_STUDY_SURROGATE_VALIDATION_MAX = 9,
  SFDOPT_STUDY_SURROGATE_VALIDATION_WORST = 10, /* the evaluated value where the error is largest */
  SFDOPT_STUDY_SURROGATE_FAMILY = 11           /* SFDOPT_STUDY_FAMILY_RBF or _GP */
} sfdopt_study_surrogate_field;

/* The evaluation of n designs, x row-major n x n_vars (physical values).
 * Write, for each row i:
 *   y[i * n_outputs + k]        output k's value;
 *   c[i * n_components + ...]   the components of the outputs that have them,
 *                               in output order (c is NULL when none has);
 *   status[i]                   0, or a negative code of the caller's: the
 *                               design failed (its y is ignored);
 *   why[i * why_size ...]       for a failed design, a message (0-terminated,
 *                               at most why_size bytes; the buffer is zeroed).
 * Rows are independent: evaluate them in any order or in parallel. Return 0
 * to go on, non-zero to end the run with SFDOPT_ECALLBACK (the batch is then
 * discarded). phase says which batch this is (sfdopt_study_phase). */
typedef int (*sfdopt_study_eval_fn)(void *userdata, int phase, size_t n, const double *x,
                                    double *y, double *c, int *status, char *why,
                                    size_t why_size);

/* Called as each step begins (done 0) and ends (done 1) with the step; return
 * non-zero to stop the run as sfdopt_study_force_stop does. */
typedef int (*sfdopt_study_progress_fn)(void *userdata, int step, int done);

/* n_vars in [1, 1000], n_outputs in [1, 1000]. Variables start unnamed with
 * [0, 1] linear; outputs as unnamed objectives without components. */
SFDOPT_API int sfdopt_study_create(sfdopt_study **out, size_t n_vars, size_t n_outputs);
SFDOPT_API void sfdopt_study_destroy(sfdopt_study *h); /* NULL: no-op */
SFDOPT_API size_t sfdopt_study_var_count(const sfdopt_study *h);
SFDOPT_API size_t sfdopt_study_output_count(const sfdopt_study *h);

SFDOPT_API int sfdopt_study_set(sfdopt_study *h, sfdopt_study_param p, double value);
SFDOPT_API int sfdopt_study_get(const sfdopt_study *h, sfdopt_study_param p, double *value);
SFDOPT_API int sfdopt_study_param_bounds(sfdopt_study_param p, double *lo, double *hi);
/* The last failed call's message, naming the offending argument; "" until
 * one fails; never NULL. */
SFDOPT_API const char *sfdopt_study_errmsg(const sfdopt_study *h);

/* Variable j: name (copied; NULL keeps the name it has, first "x<j>"),
 * finite lo < hi, a layout. This and sfdopt_study_set_output discard the
 * last run's results (they belong to the old bounds and components). */
SFDOPT_API int sfdopt_study_set_variable(sfdopt_study *h, size_t j, const char *name, double lo,
                                         double hi, sfdopt_study_layout layout);
SFDOPT_API int sfdopt_study_get_variable(const sfdopt_study *h, size_t j, const char **name,
                                         double *lo, double *hi, int *layout);
/* Output k: name (copied; NULL keeps "y<k>"), role, limit (constraints only;
 * finite), weight (objectives, for CHOICE_IDEAL; finite, >= 0), components
 * (0, or >= 2: the callback writes them and the value is their norm; the
 * engine takes the norm itself, hypot for two, whatever y holds). */
SFDOPT_API int sfdopt_study_set_output(sfdopt_study *h, size_t k, const char *name,
                                       sfdopt_study_role role, double limit, double weight,
                                       size_t components);
SFDOPT_API int sfdopt_study_get_output(const sfdopt_study *h, size_t k, const char **name,
                                       int *role, double *limit, double *weight,
                                       size_t *components);
/* The design the study starts from (verified beside the optimum; SQP's first
 * start; CHOICE_IMPROVE's reference), within the bounds. Default: each
 * variable's midpoint in its layout. */
SFDOPT_API int sfdopt_study_set_start(sfdopt_study *h, const double *x);
SFDOPT_API int sfdopt_study_get_start(const sfdopt_study *h, double *x);
/* Seed of the LHS (the validation hypercube uses seed + 1000) and of NSGA-II [1]. */
SFDOPT_API int sfdopt_study_set_seed(sfdopt_study *h, uint64_t seed);
SFDOPT_API int sfdopt_study_get_seed(const sfdopt_study *h, uint64_t *seed);

SFDOPT_API int sfdopt_study_set_evaluator(sfdopt_study *h, sfdopt_study_eval_fn fn,
                                          void *userdata);
SFDOPT_API int sfdopt_study_set_progress_callback(sfdopt_study *h, sfdopt_study_progress_fn fn,
                                                  void *userdata);
/* Ask a running study to stop; safe from any thread and from a signal
 * handler (an atomic flag). Seen between steps, inside the optimisers and
 * between two surrogate candidates' fits (a kriging fit runs to its end);
 * the callback's batch is not interrupted (the caller stops its own
 * simulations). Each run starts with the request cleared, so a request made
 * while no run is under way (or just as one starts) has no effect: to stop a
 * study from another thread for sure, also have the evaluator or progress
 * callback return non-zero. */
SFDOPT_API int sfdopt_study_force_stop(sfdopt_study *h);

/* Run every step. SFDOPT_OK: complete. SFDOPT_ECANCELLED: stopped (force
 * stop or progress callback), the results of the steps done readable.
 * SFDOPT_EINVAL (no evaluator, a start outside the bounds, CHOICE_MIN's
 * objective out of range, SQP with several objectives, no objective, fewer
 * SAMPLES than 2 (n_vars + 1), INPUT_MAP log with a variable's lo <= 0, SQP's
 * objective zero on every training design),
 * SFDOPT_ECALLBACK (the callback returned non-zero), SFDOPT_EINFEASIBLE
 * (too few training designs succeeded to fit a surrogate: fewer than
 * 2 (n_vars + 1)), SFDOPT_ENOMEM, an optimiser's failure, or no surrogate
 * that fits an output after an infill round (the surrogates before the round
 * kept); the message says which step. An infill round whose designs cannot
 * be chosen ends the infill only (sfdopt_study_infill_end says why). A new run discards the previous run's results. A progress
 * callback that asks to stop as the last step ends stops nothing: the run is
 * complete (SFDOPT_OK). */
SFDOPT_API int sfdopt_study_run(sfdopt_study *h);

SFDOPT_API int sfdopt_study_result(const sfdopt_study *h, sfdopt_study_result_id what,
                                   double *value);

/* Designs of a phase: the count (0 before the phase ran; the training and
 * validation designs are there from step 1 on, each with status
 * SFDOPT_STUDY_NOT_EVALUATED and message "not evaluated" until its batch
 * ran), and
 * design i's x (n_vars), y (n_outputs; NaN where it failed), components
 * (may be NULL), status and message ("" if it succeeded). Any of x, y,
 * pred, status may be NULL. pred receives the surrogates' values at the
 * design: for training designs their leave-one-out prediction (NaN for a
 * failed one, and for those of an infill round stopped before its refit),
 * else the prediction (NaN before the surrogates are fitted or where they
 * fail). A successful design whose value is NaN or infinite is
 * failed by the engine (status SFDOPT_STUDY_NOT_FINITE, the message names the
 * output). */
SFDOPT_API size_t sfdopt_study_design_count(const sfdopt_study *h, sfdopt_study_phase phase);
SFDOPT_API int sfdopt_study_design(const sfdopt_study *h, sfdopt_study_phase phase, size_t i,
                                   double *x, double *y, double *pred, int *status);
SFDOPT_API int sfdopt_study_design_components(const sfdopt_study *h, sfdopt_study_phase phase,
                                              size_t i, double *c);
SFDOPT_API const char *sfdopt_study_design_message(const sfdopt_study *h,
                                                   sfdopt_study_phase phase, size_t i);
/* Whether design i meets every constraint with its evaluated values (1 met,
 * 0 not; within a relative 1e-6 of a limit counts as met), or, if it
 * failed, unknown (-1); 1 when there are no constraints. */
SFDOPT_API int sfdopt_study_design_feasible(const sfdopt_study *h, sfdopt_study_phase phase,
                                            size_t i, int *met);

SFDOPT_API int sfdopt_study_surrogate_get(const sfdopt_study *h, size_t k,
                                          sfdopt_study_surrogate_field f, double *value);
/* The surrogates' values y[n_outputs] at a design x (after step 3). */
SFDOPT_API int sfdopt_study_predict(const sfdopt_study *h, const double *x, double *y);
/* The surrogates' predicted standard deviations sd[n_outputs] of the values
 * at x (after step 3): for a GP output the kriging standard deviation carried
 * through the output transform to first order (ln value: value x sd; a norm:
 * that of independent components, the largest component's at a zero norm);
 * NaN for an RBF output, which has none. Errors as sfdopt_study_predict. */
SFDOPT_API int sfdopt_study_predict_sd(const sfdopt_study *h, const double *x, double *sd);

/* The validation rounds of step 4: round 0 the surrogates of step 3, round
 * r > 0 after the r-th infill round. Count (0 before step 4 is done), and
 * round r's training designs (rows of phase DESIGNS then, failed ones
 * included) and each output's mean and largest relative validation errors
 * (n_outputs each; NaN where nothing was validated). Any output may be NULL. */
SFDOPT_API size_t sfdopt_study_round_count(const sfdopt_study *h);
SFDOPT_API int sfdopt_study_round(const sfdopt_study *h, size_t r, size_t *designs,
                                  double *val_mean, double *val_max);
/* Why the infill ended ("the target is met", "the budget is spent", "infill
 * is off (SFDOPT_STUDY_INFILL_BUDGET 0)", "no validation designs", or that a
 * round's designs could not be chosen, with the reason: the infill then
 * ends and the run goes on); "" before step 4 is done. */
SFDOPT_API const char *sfdopt_study_infill_end(const sfdopt_study *h);

/* The optimisation's termination ("converged (KKT tolerance)", "200
 * generations", ...; "" before step 5). */
SFDOPT_API const char *sfdopt_study_termination(const sfdopt_study *h);
/* The front (NSGA-II: its non-dominated designs, predicted feasible first;
 * SQP: the one end point kept): count, and design i's x and predicted y. */
SFDOPT_API size_t sfdopt_study_front_count(const sfdopt_study *h);
SFDOPT_API int sfdopt_study_front(const sfdopt_study *h, size_t i, double *x, double *pred);
/* The front index a rule picks (SQP: 0 for every rule); the optimum is the
 * pick of SFDOPT_STUDY_CHOICE. Rules: IDEAL, IMPROVE, and MIN of each
 * objective: rule_count = 2 + objectives, rule r < 2 the choice r, rule 2 + k
 * CHOICE_MIN of objective k. */
SFDOPT_API size_t sfdopt_study_rule_count(const sfdopt_study *h);
SFDOPT_API int sfdopt_study_rule_pick(const sfdopt_study *h, size_t rule, size_t *front_index,
                                      size_t *verification_row);
SFDOPT_API int sfdopt_study_optimum(const sfdopt_study *h, double *x, double *pred);

/* Sensitivity through the optimum along variable j: *n points, data n x
 * (1 + n_outputs) row-major (the variable's value, then the predictions; NaN
 * where a prediction fails), the variable spread over its range in its layout.
 * The pointer is valid until the next run or destroy. */
SFDOPT_API int sfdopt_study_sensitivity(const sfdopt_study *h, size_t j, size_t *n,
                                        const double **data);

/* Static names, for reports: "linear", "log", "norm", "layout", "auto";
 * "ideal", "improve", "min"; "SQP", "NSGA-II"; "lhs", "evaluation", ...
 * NULL for a value that is not one. */
SFDOPT_API const char *sfdopt_study_fit_name(int fit);
SFDOPT_API const char *sfdopt_study_choice_name(int choice);
SFDOPT_API const char *sfdopt_study_optimiser_name(int optimiser);
SFDOPT_API const char *sfdopt_study_step_name(int step);

SFDOPT_EXTERN_C_END

#endif /* SFDOPT_STUDY_H */
