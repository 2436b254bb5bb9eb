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
#include <rotorsfd/sfdopt/study.h>

enum {
  STUDY_MAX_VARS = 16,     /* design variables */
  STUDY_MAX_OUTPUTS = 16,  /* objectives, constraints and monitored outputs */
  STUDY_MAX_STATES = 16,
  STUDY_MAX_TARGETS = 32,  /* model parameters one variable sets, elements one output reads */
  STUDY_WHY = 256,
  STUDY_NAME = 64
};

/* The study's default simulation accuracy (docs/study.md, "Simulation"):
 * the harmonics to 1e-4 of their amplitude or 1e-11 m, the step found from
 * 32 steps per revolution up, at least 2 revolutions recorded. */
#define STUDY_HARMONIC_TOL 1e-4
#define STUDY_HARMONIC_FLOOR 1e-11
enum { STUDY_START_STEPS = 32, STUDY_MIN_RECORD = 2 };
/* Revolutions of each record the phase figure draws (phase_*.csv). */
enum { STUDY_PHASE_REVS = 20 };

/* How the design is picked from an NSGA-II front (sfdopt_study_choice), with
 * STUDY_CHOICE_MIN's objective in study_settings.choice_objective. */
typedef enum study_choice {
  STUDY_CHOICE_IDEAL = SFDOPT_STUDY_CHOICE_IDEAL,
  STUDY_CHOICE_IMPROVE = SFDOPT_STUDY_CHOICE_IMPROVE,
  STUDY_CHOICE_MIN = SFDOPT_STUDY_CHOICE_MIN
} study_choice;

/* Surrogate settings: STUDY_AUTO lets leave-one-out choose (sfdopt_study's values). */
enum {
  STUDY_AUTO = SFDOPT_STUDY_AUTO,
  STUDY_LINEAR = SFDOPT_STUDY_FIT_LINEAR,
  STUDY_LOG = SFDOPT_STUDY_FIT_LOG,
  STUDY_PHASOR = SFDOPT_STUDY_FIT_NORM /* a harmonic's phasor (Re, Im), value |phasor| */
};

/* Called as designs finish (from worker threads, one at a time, under a
 * lock): the state's name, the phase ("designs", "validation",
 * "verification"), designs done and the total of the phase. */
typedef void (*study_progress_fn)(void *userdata, const char *state, const char *phase,
                                  size_t done, size_t total);

/* One model parameter a design variable sets: rsfd_model_set_param_by_name's
 * item, index and parameter name. */
typedef struct study_target {
  int item;                 /* rsfd_item */
  int index;
  char param[STUDY_NAME];   /* "clearance", "stiffness", ... */
} study_target;

/* A design variable: one value set on every model parameter its path matches
 * ("sfd*.clearance" ties sfd1.clearance and sfd2.clearance). */
typedef struct study_var_def {
  char name[STUDY_NAME];      /* files and options: "cs", or from the path: "sfd_clearance" */
  char path[128];             /* as given: "sfd*.clearance" */
  char symbol[STUDY_NAME];    /* plain text: "CS", or the path */
  char symbol_md[STUDY_NAME]; /* report.md: "CS", "μs" */
  char unit[16], unit_md[16]; /* "m", "Pa s" / "Pa·s"; "" if unknown */
  char key[STUDY_NAME + 16];  /* JSON key and CSV column, the unit in it: "cs_m" */
  char what[96];              /* "oil film gap", or the path */
  char plot_what[96];         /* a figure's title: "clearance C_S" */
  char plot_label[96];        /* a figure's axis, scaled: "C_S (µm)" */
  double plot_scale;          /* the axis's unit per SI unit: 1e6 for µm */
  double lo, hi;              /* range, SI */
  int log;                    /* 1: laid out logarithmically */
  size_t n_targets;
  study_target target[STUDY_MAX_TARGETS];
} study_var_def;

/* What an output measures on a simulation's record window. */
typedef enum study_quantity {
  STUDY_Q_HARMONIC = 0,     /* single-sided amplitude at order * w of a station's x or y (m) */
  STUDY_Q_ORBIT = 1,        /* the major semi-axis of the ellipse at order * w of a station (m) */
  STUDY_Q_ECCENTRICITY = 2, /* the largest eccentricity ratio of the dampers (-) */
  STUDY_Q_FORCE = 3,        /* the peak force magnitude of the elements (N) */
  STUDY_Q_GROUND = 4        /* the peak force transmitted to ground (N) */
} study_quantity;

/* One output of every simulation: an objective, a constraint or a monitor
 * (sfdopt_study_role), the role per state in study_state_def. */
typedef struct study_output_def {
  char name[STUDY_NAME];    /* as given, the report's key: "1X", "2X@disk1.y", "eps@sfd*" */
  char label[96];           /* plain text: "1X amplitude, disk2 y" */
  char unit[16];            /* "m", "N", "" */
  int quantity;             /* study_quantity */
  double order;             /* HARMONIC, ORBIT: 1 for 1X; the VC line's order for "VC" */
  int vc;                   /* 1: order is the bearing's VC order, found per design */
  int station;              /* HARMONIC, ORBIT: -1 the model's response station */
  int direction;            /* HARMONIC: 0 x, 1 y, -1 the model's response direction */
  size_t n_elements;        /* ECCENTRICITY, FORCE: the elements matched */
  int element[STUDY_MAX_TARGETS];
  int role;                 /* sfdopt_study_role: the default for every state */
  double limit;             /* constraints */
  double weight;            /* objectives: of the ideal-point distance */
} study_output_def;

/* A fault state: the model's own state (rsfd_model_apply_state), or as built. */
typedef struct study_state_def {
  char name[STUDY_NAME];    /* "normal", "as-built" */
  int model_state;          /* index in the model's states, -1: the model as built */
  int role[STUDY_MAX_OUTPUTS]; /* each output's sfdopt_study_role in this state */
} study_state_def;

typedef struct study_settings {
  const rsfd_model *model;  /* NULL: the reference model */
  const char *model_label;  /* how the report names the model */
  int reference;            /* 1: the paper's reference model, variables, outputs and states:
                               the report sets the paper's columns beside ours */
  size_t nv;
  study_var_def var[STUDY_MAX_VARS];
  size_t nout;
  study_output_def out[STUDY_MAX_OUTPUTS];
  size_t n_states;          /* run in this order */
  study_state_def state[STUDY_MAX_STATES];
  int chain;                /* 1: each state starts from the previous optimum */
  size_t samples, validation;
  uint64_t seed;
  int threads;              /* simulations in parallel; >= 1 */
  double start[STUDY_MAX_VARS]; /* the design the first state starts from */
  int kernel;               /* a sfdopt_rbf_kernel or STUDY_AUTO */
  int output_transform;     /* STUDY_LOG, STUDY_LINEAR, STUDY_PHASOR or STUDY_AUTO */
  int input_map;            /* STUDY_LOG, STUDY_LINEAR or STUDY_AUTO */
  int kriging;              /* 1: GP candidates beside the RBFs (SFDOPT_STUDY_SURROGATE_FAMILIES) */
  size_t infill_budget;     /* infill designs per state at most, 0 none (SFDOPT_STUDY_INFILL_*) */
  double infill_target;     /* the objectives' largest validation error that ends the infill */
  size_t infill_batch;      /* infill designs per round */
  int infill_criterion;     /* an sfdopt_study_infill_criterion */
  size_t population, generations;
  double crossover_prob, eta_c, eta_m;
  study_choice choice;
  size_t choice_objective;  /* STUDY_CHOICE_MIN: which objective (its rank among the outputs
                               whose role is objective); a state in which that output is
                               not optimised takes the ideal rule */
  size_t sensitivity_points;
  /* > 0: each simulation's step and record are chosen for this relative
   * tolerance on its harmonics, with an absolute floor (m)
   * (RSFD_SIM_HARMONIC_TOL, _FLOOR; docs/simulation.md); steps_per_rev is
   * then the first step count tried (-1: STUDY_START_STEPS), record_revs the
   * fewest revolutions recorded (-1: STUDY_MIN_RECORD), transient_revs the
   * most per stage (-1: the simulation's 200). 0: the fixed settings (-1:
   * the simulation's defaults, the paper's 256 steps/rev, 200 + 200). */
  double harmonic_tol, harmonic_floor;
  int timeseries;           /* the report writes the whole records (timeseries_*.csv) */
  long steps_per_rev, transient_revs, record_revs;
  study_progress_fn progress;
  void *progress_data;
  volatile sig_atomic_t *stop; /* non-NULL and set: stop soon, keep what was done */
} study_settings;

/* The paper's settings (docs/study.md, "What it does") on the reference model:
 * its three variables, 1X, 2X, 3X, its three states, 2 threads. */
void study_settings_default(study_settings *s);
/* 0, or -1 with a message naming the bad setting in msg[0 .. n). */
int study_settings_check(const study_settings *s, char *msg, size_t n);

typedef struct study_design {
  double x[STUDY_MAX_VARS];    /* physical values of the variables */
  int status;                  /* RSFD_OK, or why it failed (RSFD_ECANCELLED: not run) */
  char why[STUDY_WHY];         /* the failure's message */
  double y[STUDY_MAX_OUTPUTS]; /* simulated outputs; NaN if failed */
  double phasor[STUDY_MAX_OUTPUTS][2]; /* HARMONIC outputs: the phasor (m), y = |phasor|,
                                          phase from the record's start; else NaN */
  double pred[STUDY_MAX_OUTPUTS]; /* surrogate: LOO prediction (training) or prediction */
  int met;                     /* every constraint met by y: 1, 0, or -1 if failed */
} study_design;

/* A surrogate of one output, as chosen (sfdopt_study_surrogate_get). */
typedef struct study_surrogate {
  int kernel;           /* sfdopt_rbf_kernel, or SFDOPT_STUDY_GP_KERNEL_BASE + sfdopt_gp_kernel */
  int output;           /* STUDY_LINEAR, STUDY_LOG or STUDY_PHASOR */
  int input_map;        /* STUDY_LINEAR: every input x; STUDY_LOG: every input ln x;
                           SFDOPT_STUDY_FIT_LAYOUT: each as its variable is laid out */
  int input_log;        /* input_map == STUDY_LOG */
  double epsilon;       /* shape (1 for shape-free kernels) */
  double loo_mean, loo_max; /* relative LOO errors */
  size_t candidates;    /* fits compared */
} study_surrogate;

/* What a rule picks from the front, simulated. */
typedef struct study_alternative {
  study_choice choice;
  size_t objective;      /* STUDY_CHOICE_MIN: the objective's output index */
  size_t index;          /* in the front */
  study_design d;        /* its design, simulated and predicted outputs */
} study_alternative;
enum { STUDY_MAX_RULES = 2 + STUDY_MAX_OUTPUTS };

/* A steady-state record of the response station. */
typedef struct study_record {
  size_t n;
  double t0, dt, speed; /* s, s, rad/s */
  int direction;        /* the model's response direction: 0 x, 1 y */
  char station[RSFD_NAME_MAX + 16]; /* the response station's name, or "station<i>" */
  long steps_per_rev, transient_revs, record_revs; /* as run */
  double *ch[4];        /* x, y, vx, vy (m, m/s); owned */
  double vc_order;      /* the bearing's VC line, <= 0 if none */
  size_t n_dampers;
  double max_eps[STUDY_MAX_TARGETS]; /* of the model's dampers, in element order */
  char damper[STUDY_MAX_TARGETS][RSFD_NAME_MAX + 16];
} study_record;

/* What the simulations of a state did: the step counts and record lengths
 * the harmonic tolerance chose, each distinct value with the number of
 * designs that used it (in increasing order, so that the counts do not
 * depend on the order the designs finish in; values beyond the last bin are
 * counted in it, labelled by the least value it holds), how many missed the
 * tolerance, and their right-hand-side evaluations. */
enum { STUDY_TALLY_BINS = 24 };
typedef struct study_tally_bin {
  long value;
  size_t count;
} study_tally_bin;
typedef struct study_sim_tally {
  size_t runs;  /* simulations that succeeded */
  size_t unmet; /* of them, the harmonic tolerance not met */
  study_tally_bin steps[STUDY_TALLY_BINS], revs[STUDY_TALLY_BINS];
  double rhs;   /* right-hand-side evaluations, all stages */
} study_sim_tally;

/* Count value in bins (study_sim_tally's rule). */
void study_tally_count(study_tally_bin *bins, long value, size_t count);

typedef struct study_state_result {
  size_t state;         /* index in settings.state */
  int complete;         /* all steps done */
  size_t n_designs, n_failed, n_cancelled;
  double lhs_min_distance, validation_min_distance; /* maximin criterion, unit cube */
  study_design *designs;
  size_t n_validation, n_validation_failed, n_validation_cancelled;
  study_design *validation;
  double val_mean[STUDY_MAX_OUTPUTS], val_max[STUDY_MAX_OUTPUTS]; /* relative errors */
  double val_worst[STUDY_MAX_OUTPUTS]; /* the simulated value where the error is largest */
  /* infill: designs[n_designs - n_infill ..] are its designs; round r of
   * n_rounds (0: before any infill) had round_designs[r] training designs
   * and the outputs' largest validation errors round_max[r * nout + k] */
  size_t n_infill, n_rounds;
  int target_met;
  char infill_end[256];  /* why the infill ended (sfdopt_study_infill_end) */
  size_t *round_designs; /* owned */
  double *round_max;     /* owned */
  study_surrogate sur[STUDY_MAX_OUTPUTS];
  /* optimisation */
  char optimiser[64];   /* "SQP" or "NSGA-II" */
  char termination[160];
  size_t iterations, evaluations;
  size_t n_front;
  double *front_x, *front_pred; /* n_front x nv and n_front x nout; owned */
  size_t chosen;        /* index in the front, or 0 for SQP */
  size_t n_alt;         /* NSGA-II: every rule's choice (the settings' first) */
  study_alternative alt[STUDY_MAX_RULES];
  double start[STUDY_MAX_VARS], optimum[STUDY_MAX_VARS];
  double optimum_pred[STUDY_MAX_OUTPUTS];
  /* verification */
  study_design before, after;
  study_record before_rec, after_rec;
  /* sensitivity: points x (value, outputs ...) per variable; owned */
  size_t n_sens;
  double *sens[STUDY_MAX_VARS];
  sfdopt_study *engine; /* the state's study, for predictions; owned */
  /* wall seconds of the parts (not in report.json: see timings.json) */
  double t_design, t_simulation, t_surrogate, t_optimisation;
  study_sim_tally tally; /* the state's simulations */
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

/* Name of a kernel as the command line spells it (a GP's as the report
 * does: "gp-matern52", ...), and back (-1 unknown; RBF kernels only). */
const char *study_kernel_name(int kernel);
int study_kernel_from_name(const char *name);
const char *study_choice_name(study_choice c);
/* "linear", "log", "phasor" for what a surrogate fits (STUDY_LINEAR ...); "auto" for STUDY_AUTO. */
const char *study_output_name(int output);

#endif /* ROTORSFD_STUDY_H */
