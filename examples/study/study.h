/* The paper's optimisation study (its Section 4; docs/study.md) as a
 * pipeline shared by `rotorsfd study` and examples/tutorials/study_example.c.
 *
 * For each fault state, chained as in the paper (a state starts from the
 * previous state's optimum):
 *   1. an optimal (maximin) Latin hypercube of designs (CS, Ka, mu_s), linear
 *      or logarithmic per variable;
 *   2. one RK4 simulation per design, on all cores, through a libsfdopt
 *      batch callback (study_simulate_batch, a sfdopt_nsga2_batch_fn, so the
 *      same simulator can drive NSGA-II directly); a design that fails is
 *      kept with its reason and left out of the surrogate;
 *   3. RBF surrogates of 1X, 2X and 3X, each chosen by leave-one-out error
 *      among kernels, output transforms (log or linear) and input maps (log
 *      or linear);
 *   4. validation on a second Latin hypercube: mean and maximum relative error;
 *   5. the optimum on the surrogate: SQP on 1X for the normal state, NSGA-II
 *      on (1X, 2X, 3X) for the faulted ones, one design chosen from the front
 *      by a documented rule (study_choice);
 *   6. verification: the design the state started from and its optimum both
 *      simulated again, with their records for the spectra and phase diagrams.
 * Everything the report needs is in study_result; no part prints. */
#ifndef ROTORSFD_STUDY_H
#define ROTORSFD_STUDY_H

#include <signal.h>
#include <stddef.h>
#include <stdint.h>

#include <rotorsfd/rotorsfd.h>
#include <rotorsfd/sfdopt/sfdopt.h>

enum { STUDY_NV = 3, STUDY_NH = 3, STUDY_MAX_STATES = 3, STUDY_WHY = 256 };

/* How the design is picked from an NSGA-II front; the objectives are the
 * predicted amplitudes, scaled to [0, 1] over the front. */
typedef enum study_choice {
  STUDY_CHOICE_IDEAL = 0, /* nearest the ideal point (weighted Euclidean distance) */
  STUDY_CHOICE_MIN_1X = 1, /* least predicted 1X (then 2X, 3X) */
  STUDY_CHOICE_MIN_2X = 2,
  STUDY_CHOICE_MIN_3X = 3,
  STUDY_CHOICE_IMPROVE = 4 /* as IDEAL among the designs predicted no worse than the
                              start design in every harmonic (all, if there are none) */
} study_choice;

/* Surrogate settings: STUDY_AUTO lets leave-one-out choose. */
enum { STUDY_AUTO = -1, STUDY_LINEAR = 0, STUDY_LOG = 1, STUDY_PHASOR = 2 };

/* Called as designs finish (from worker threads, one at a time, under a
 * lock): the state's name, the phase ("designs", "validation",
 * "verification"), designs done and the total of the phase. */
typedef void (*study_progress_fn)(void *userdata, const char *state, const char *phase,
                                  size_t done, size_t total);

typedef struct study_settings {
  const rsfd_model *model; /* NULL: the reference model; else a model with its names
                              (sfd1, sfd2, cage1, cage2, coupling, rub) */
  const char *model_label; /* how the report names the model */
  int states[STUDY_MAX_STATES]; /* rsfd_reference_state values, run in this order */
  size_t n_states;
  int chain;               /* 1: each state starts from the previous optimum */
  size_t samples, validation;
  uint64_t seed;
  int threads;             /* simulations in parallel; >= 1 */
  double lo[STUDY_NV], hi[STUDY_NV]; /* ranges of CS (m), Ka (N/m), mu_s (Pa s) */
  double start[STUDY_NV];  /* the design the first state starts from */
  int lhs_log[STUDY_NV];   /* 1: the designs are laid out logarithmically */
  int kernel;              /* a sfdopt_rbf_kernel or STUDY_AUTO */
  int output_transform;    /* STUDY_LOG, STUDY_LINEAR, STUDY_PHASOR or STUDY_AUTO */
  int input_map;           /* STUDY_LOG, STUDY_LINEAR or STUDY_AUTO */
  size_t population, generations;
  double crossover_prob, eta_c, eta_m;
  study_choice choice;
  double weights[STUDY_NH]; /* of the ideal-point distance */
  size_t sensitivity_points;
  long steps_per_rev, transient_revs, record_revs; /* -1: the simulation's defaults */
  study_progress_fn progress;
  void *progress_data;
  volatile sig_atomic_t *stop; /* non-NULL and set: stop soon, keep what was done */
} study_settings;

/* The paper's settings (docs/study.md, "What it does") on the reference model, 2 threads. */
void study_settings_default(study_settings *s);
/* 0, or -1 with a message naming the bad setting in msg[0 .. n). */
int study_settings_check(const study_settings *s, char *msg, size_t n);

typedef struct study_design {
  double x[STUDY_NV];   /* CS (m), Ka (N/m), mu_s (Pa s) */
  int status;           /* RSFD_OK, or why it failed (RSFD_ECANCELLED: not run) */
  char why[STUDY_WHY];  /* the failure's message */
  double amp[STUDY_NH]; /* simulated 1X, 2X, 3X (m); NaN if failed */
  double phasor[STUDY_NH][2]; /* their phasors (m): amp = |phasor|, phase from the
                                 record's start (a whole number of revolutions) */
  double pred[STUDY_NH]; /* surrogate: LOO prediction (training) or prediction */
} study_design;

/* A surrogate of one output, as chosen. */
typedef struct study_surrogate {
  int kernel;           /* sfdopt_rbf_kernel */
  int output;           /* what is fitted: STUDY_LINEAR A, STUDY_LOG ln A, or
                           STUDY_PHASOR the phasor's (Re, Im), A = |phasor| */
  int input_log;        /* inputs ln x rather than x */
  double epsilon;       /* shape (1 for shape-free kernels) */
  double loo_mean, loo_max; /* relative LOO errors of the amplitude */
  size_t candidates;    /* fits compared */
  sfdopt_rbf *rbf;      /* owned */
} study_surrogate;

/* What another rule would have taken from the front, simulated. */
typedef struct study_alternative {
  study_choice choice;
  size_t index;          /* in the front */
  study_design d;        /* its design, simulated and predicted amplitudes */
} study_alternative;
enum { STUDY_N_CHOICES = 5 };

/* A steady-state record of the response station. */
typedef struct study_record {
  size_t n;
  double t0, dt, speed; /* s, s, rad/s */
  int direction;        /* the model's response direction: 0 x, 1 y */
  char station[RSFD_NAME_MAX + 16]; /* the response station's name, or "station<i>" */
  long steps_per_rev, transient_revs, record_revs; /* as run */
  double *ch[4];        /* x, y, vx, vy (m, m/s); owned */
  double vc_order;      /* the bearing's VC line, <= 0 if none */
  double max_eps[2];    /* of sfd1, sfd2 */
} study_record;

typedef struct study_state_result {
  int state;            /* rsfd_reference_state */
  int complete;         /* all six steps done */
  size_t n_designs, n_failed, n_cancelled;
  double lhs_min_distance, validation_min_distance; /* maximin criterion, unit cube */
  study_design *designs;
  size_t n_validation, n_validation_failed;
  study_design *validation;
  double val_mean[STUDY_NH], val_max[STUDY_NH]; /* relative errors */
  double val_worst[STUDY_NH]; /* the simulated amplitude where the error is largest (m) */
  study_surrogate sur[STUDY_NH];
  /* optimisation */
  char optimiser[64];   /* "SQP" or "NSGA-II" */
  char termination[160];
  size_t iterations, evaluations;
  size_t n_front;
  double *front_x, *front_pred; /* n_front x 3 each, physical and amplitudes; owned */
  size_t chosen;        /* index in the front, or 0 for SQP */
  size_t n_alt;         /* NSGA-II: every rule's choice (the settings' first) */
  study_alternative alt[STUDY_N_CHOICES];
  double start[STUDY_NV], optimum[STUDY_NV];
  double optimum_pred[STUDY_NH];
  /* verification */
  study_design before, after;
  study_record before_rec, after_rec;
  /* sensitivity: points x (value, 1X, 2X, 3X) per variable; owned */
  size_t n_sens;
  double *sens[STUDY_NV];
  /* wall seconds of the parts (not in report.json: see timings.json) */
  double t_design, t_simulation, t_surrogate, t_optimisation;
} study_state_result;

typedef struct study_result {
  study_settings settings;
  size_t n_states;      /* states begun */
  study_state_result st[STUDY_MAX_STATES];
  int stopped;          /* settings.stop was set */
  double t_total;
  char msg[512];        /* why study_run failed */
} study_result;

/* Simulations a study with settings s runs at most (for progress totals: the
 * progress callback is called this many times when the study completes). */
size_t study_simulation_count(const study_settings *s);

/* Whether s->stop is set. The flag is written by a signal handler and read by
 * the worker threads: with GCC/Clang an atomic load (a plain volatile read
 * covers only the thread the signal interrupts), else the volatile read. */
int study_stop_requested(const study_settings *s);

/* Run the study; r receives everything (free with study_result_free).
 * 0: done (or stopped: r->stopped); -1: an error (r->msg says what). */
int study_run(const study_settings *s, study_result *r);
void study_result_free(study_result *r);

/* Wall-clock seconds (CLOCK_MONOTONIC), for timings and progress. */
double study_now(void);

/* Name of a kernel as the command line spells it, and back (-1 unknown). */
const char *study_kernel_name(int kernel);
int study_kernel_from_name(const char *name);
const char *study_choice_name(study_choice c);
/* "linear", "log", "phasor" for what a surrogate fits (STUDY_LINEAR ...); "auto" for STUDY_AUTO. */
const char *study_output_name(int output);

#endif /* ROTORSFD_STUDY_H */
