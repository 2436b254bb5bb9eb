/* The study handle: creation, options, variables, outputs, start, seed,
 * callbacks, the stop request and the static names (rotorsfd/sfdopt/study.h;
 * the steps are study_run.c's). */
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rotorsfd/sfdopt/rbf.h"
#include "study/study_internal.h"

static const sfdopt_param_spec study_params[] = {
    {SFDOPT_STUDY_SAMPLES, "SFDOPT_STUDY_SAMPLES", "training designs", 2, 1e6, 1},
    {SFDOPT_STUDY_VALIDATION, "SFDOPT_STUDY_VALIDATION", "validation designs", 0, 1e6, 1},
    {SFDOPT_STUDY_OPTIMISER, "SFDOPT_STUDY_OPTIMISER", "optimiser: 0 auto, 1 SQP, 2 NSGA-II", 0,
     2, 1},
    {SFDOPT_STUDY_POPULATION, "SFDOPT_STUDY_POPULATION", "NSGA-II population size, even", 4, 1e5,
     1},
    {SFDOPT_STUDY_GENERATIONS, "SFDOPT_STUDY_GENERATIONS", "NSGA-II generations", 0, 1e9, 1},
    {SFDOPT_STUDY_CROSSOVER_PROB, "SFDOPT_STUDY_CROSSOVER_PROB", "NSGA-II SBX probability", 0, 1,
     0},
    {SFDOPT_STUDY_ETA_C, "SFDOPT_STUDY_ETA_C", "NSGA-II SBX distribution index", 0, 1000, 0},
    {SFDOPT_STUDY_ETA_M, "SFDOPT_STUDY_ETA_M", "NSGA-II mutation distribution index", 0, 1000,
     0},
    {SFDOPT_STUDY_CHOICE, "SFDOPT_STUDY_CHOICE", "choice rule: 0 ideal, 1 improve, 2 min", 0, 2,
     1},
    {SFDOPT_STUDY_CHOICE_OBJECTIVE, "SFDOPT_STUDY_CHOICE_OBJECTIVE",
     "objective rank of the min rule", 0, 1e6, 1},
    {SFDOPT_STUDY_KERNEL, "SFDOPT_STUDY_KERNEL", "RBF kernel, -1 auto", -1, 6, 1},
    {SFDOPT_STUDY_OUTPUT_TRANSFORM, "SFDOPT_STUDY_OUTPUT_TRANSFORM",
     "output transform: -1 auto, 0 linear, 1 log, 2 norm", -1, 2, 1},
    {SFDOPT_STUDY_INPUT_MAP, "SFDOPT_STUDY_INPUT_MAP",
     "input map: -1 auto, 0 linear, 1 log, 3 layout", -1, 3, 1},
    {SFDOPT_STUDY_SENSITIVITY_POINTS, "SFDOPT_STUDY_SENSITIVITY_POINTS",
     "sensitivity points per variable", 0, 1e6, 1},
    {SFDOPT_STUDY_SURROGATE_FAMILIES, "SFDOPT_STUDY_SURROGATE_FAMILIES",
     "surrogate families: a mask, 1 RBF, 2 GP", 1, 3, 1},
    {SFDOPT_STUDY_INFILL_BUDGET, "SFDOPT_STUDY_INFILL_BUDGET", "infill designs at most", 0, 1e6,
     1},
    {SFDOPT_STUDY_INFILL_TARGET, "SFDOPT_STUDY_INFILL_TARGET",
     "largest relative validation error that ends the infill", 0, 1e6, 0},
    {SFDOPT_STUDY_INFILL_BATCH, "SFDOPT_STUDY_INFILL_BATCH", "infill designs per round", 1, 1e6,
     1},
    {SFDOPT_STUDY_INFILL_CRITERION, "SFDOPT_STUDY_INFILL_CRITERION",
     "infill criterion: 0 expected prediction error, 1 variance", 0, 1, 1},
    {SFDOPT_STUDY_THREADS, "SFDOPT_STUDY_THREADS", "threads of the surrogate fits", 1, 256, 1},
};
#define N_SPECS (sizeof study_params / sizeof study_params[0])

void study_msg(sfdopt_study *h, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(h->errmsg, sizeof h->errmsg, fmt, ap);
  va_end(ap);
}

/* The flag is written by a signal handler or another thread and read by the
 * run: with GCC/Clang atomic accesses, else the volatile sig_atomic_t. */
void study_stop_set(sfdopt_study *h, int v) {
#if defined(__GNUC__) || defined(__clang__)
  __atomic_store_n(&h->stop, (sig_atomic_t)v, __ATOMIC_SEQ_CST);
#else
  h->stop = (sig_atomic_t)v;
#endif
}

int study_stop_requested(const sfdopt_study *h) {
#if defined(__GNUC__) || defined(__clang__)
  return __atomic_load_n(&h->stop, __ATOMIC_SEQ_CST) != 0;
#else
  return h->stop != 0;
#endif
}

/* A malloc'ed copy of s, or NULL. */
static char *str_dup(const char *s) {
  const size_t n = strlen(s) + 1;
  char *d = malloc(n);
  if (d) memcpy(d, s, n);
  return d;
}

int sfdopt_study_create(sfdopt_study **out, size_t n_vars, size_t n_outputs) {
  if (!out) return SFDOPT_EINVAL;
  *out = NULL;
  if (n_vars < 1 || n_vars > STUDY_MAX_DIM || n_outputs < 1 || n_outputs > STUDY_MAX_DIM)
    return SFDOPT_EINVAL;
  sfdopt_study *h = calloc(1, sizeof *h);
  if (!h) return SFDOPT_ENOMEM;
  h->nv = n_vars;
  h->no = n_outputs;
  h->var = calloc(n_vars, sizeof *h->var);
  h->out = calloc(n_outputs, sizeof *h->out);
  h->start = calloc(n_vars, sizeof *h->start);
  int ok = h->var && h->out && h->start;
  for (size_t j = 0; ok && j < n_vars; ++j) {
    char name[32];
    snprintf(name, sizeof name, "x%zu", j);
    h->var[j] = (study_var){str_dup(name), 0, 1, SFDOPT_STUDY_LINEAR};
    ok = h->var[j].name != NULL;
  }
  for (size_t k = 0; ok && k < n_outputs; ++k) {
    char name[32];
    snprintf(name, sizeof name, "y%zu", k);
    h->out[k] = (study_output){str_dup(name), SFDOPT_STUDY_OBJECTIVE, 0, 1, 0, 0};
    ok = h->out[k].name != NULL;
  }
  if (!ok) {
    sfdopt_study_destroy(h);
    return SFDOPT_ENOMEM;
  }
  h->opt[SFDOPT_STUDY_SAMPLES] = 80;
  h->opt[SFDOPT_STUDY_VALIDATION] = 10;
  h->opt[SFDOPT_STUDY_OPTIMISER] = SFDOPT_STUDY_OPTIMISER_AUTO;
  h->opt[SFDOPT_STUDY_POPULATION] = 40;
  h->opt[SFDOPT_STUDY_GENERATIONS] = 200;
  h->opt[SFDOPT_STUDY_CROSSOVER_PROB] = 0.9;
  h->opt[SFDOPT_STUDY_ETA_C] = 10;
  h->opt[SFDOPT_STUDY_ETA_M] = 20;
  h->opt[SFDOPT_STUDY_CHOICE] = SFDOPT_STUDY_CHOICE_IDEAL;
  h->opt[SFDOPT_STUDY_CHOICE_OBJECTIVE] = 0;
  h->opt[SFDOPT_STUDY_KERNEL] = SFDOPT_STUDY_AUTO;
  h->opt[SFDOPT_STUDY_OUTPUT_TRANSFORM] = SFDOPT_STUDY_AUTO;
  h->opt[SFDOPT_STUDY_INPUT_MAP] = SFDOPT_STUDY_AUTO;
  h->opt[SFDOPT_STUDY_SENSITIVITY_POINTS] = 41;
  h->opt[SFDOPT_STUDY_SURROGATE_FAMILIES] = SFDOPT_STUDY_FAMILY_RBF | SFDOPT_STUDY_FAMILY_GP;
  h->opt[SFDOPT_STUDY_INFILL_BUDGET] = 80;
  h->opt[SFDOPT_STUDY_INFILL_TARGET] = 0.1;
  h->opt[SFDOPT_STUDY_INFILL_BATCH] = 10;
  h->opt[SFDOPT_STUDY_INFILL_CRITERION] = SFDOPT_STUDY_INFILL_EPE;
  h->opt[SFDOPT_STUDY_THREADS] = 1;
  h->seed = 1;
  *out = h;
  return SFDOPT_OK;
}

void sfdopt_study_destroy(sfdopt_study *h) {
  if (!h) return;
  study_results_free(&h->r, h->no);
  for (size_t j = 0; h->var && j < h->nv; ++j) free(h->var[j].name);
  for (size_t k = 0; h->out && k < h->no; ++k) free(h->out[k].name);
  free(h->var);
  free(h->out);
  free(h->start);
  free(h);
}

size_t sfdopt_study_var_count(const sfdopt_study *h) { return h ? h->nv : 0; }
size_t sfdopt_study_output_count(const sfdopt_study *h) { return h ? h->no : 0; }

const char *sfdopt_study_errmsg(const sfdopt_study *h) { return h ? h->errmsg : ""; }

/* Setters refuse to change a running study (only force_stop may be called
 * from its callbacks). */
static int refuse_running(sfdopt_study *h, const char *fn) {
  if (!h->running) return 0;
  study_msg(h, "%s: the study is running (a callback may only call sfdopt_study_force_stop "
               "and the getters)", fn);
  return 1;
}

int sfdopt_study_set(sfdopt_study *h, sfdopt_study_param p, double value) {
  if (!h) return SFDOPT_EINVAL;
  if (refuse_running(h, "sfdopt_study_set")) return SFDOPT_EINVAL;
  char msg[SFDOPT_ERRMSG_LEN];
  if (sfdopt_param_check(study_params, N_SPECS, (int)p, value, "sfdopt_study_set", msg)) {
    study_msg(h, "%s", msg);
    return SFDOPT_EINVAL;
  }
  const char *bad = NULL;
  if (p == SFDOPT_STUDY_POPULATION && fmod(value, 2.0) != 0.0)
    bad = "is odd (it must be even, in [4, 1e5])";
  else if (p == SFDOPT_STUDY_KERNEL && value == 0)
    bad = "is not a kernel (1 to 6, a sfdopt_rbf_kernel, or -1 auto)";
  else if (p == SFDOPT_STUDY_INPUT_MAP && value == SFDOPT_STUDY_FIT_NORM)
    bad = "is not an input map (-1 auto, 0 linear, 1 log, 3 layout)";
  if (bad) {
    const sfdopt_param_spec *s = sfdopt_param_find(study_params, N_SPECS, (int)p);
    study_msg(h, "sfdopt_study_set: %s (%s) = %g %s", s->name, s->what, value, bad);
    return SFDOPT_EINVAL;
  }
  h->opt[p] = value;
  return SFDOPT_OK;
}

int sfdopt_study_get(const sfdopt_study *h, sfdopt_study_param p, double *value) {
  if (!h || !value || !sfdopt_param_find(study_params, N_SPECS, (int)p)) return SFDOPT_EINVAL;
  *value = h->opt[p];
  return SFDOPT_OK;
}

int sfdopt_study_param_bounds(sfdopt_study_param p, double *lo, double *hi) {
  return sfdopt_param_bounds(study_params, N_SPECS, (int)p, lo, hi);
}

int sfdopt_study_set_variable(sfdopt_study *h, size_t j, const char *name, double lo, double hi,
                              sfdopt_study_layout layout) {
  static const char *const fn = "sfdopt_study_set_variable";
  if (!h) return SFDOPT_EINVAL;
  if (refuse_running(h, fn)) return SFDOPT_EINVAL;
  if (j >= h->nv) {
    study_msg(h, "%s: variable %zu does not exist (the study has %zu)", fn, j, h->nv);
    return SFDOPT_EINVAL;
  }
  const char *who = name ? name : h->var[j].name;
  if (!isfinite(lo) || !isfinite(hi)) {
    study_msg(h, "%s: variable %zu (%s): bounds [%g, %g] are not finite", fn, j, who, lo, hi);
    return SFDOPT_EINVAL;
  }
  if (!(lo < hi)) {
    study_msg(h, "%s: variable %zu (%s): bounds [%g, %g] need lo < hi", fn, j, who, lo, hi);
    return SFDOPT_EINVAL;
  }
  if (layout != SFDOPT_STUDY_LINEAR && layout != SFDOPT_STUDY_LOG) {
    study_msg(h, "%s: variable %zu (%s): layout %d is neither SFDOPT_STUDY_LINEAR (0) nor "
                 "SFDOPT_STUDY_LOG (1)", fn, j, who, (int)layout);
    return SFDOPT_EINVAL;
  }
  if (layout == SFDOPT_STUDY_LOG && !(lo > 0)) {
    study_msg(h, "%s: variable %zu (%s): a log layout needs lo > 0, lo = %g", fn, j, who, lo);
    return SFDOPT_EINVAL;
  }
  if (name) {
    char *copy = str_dup(name);
    if (!copy) {
      study_msg(h, "%s: out of memory for the name of variable %zu (%zu bytes)", fn, j,
                strlen(name) + 1);
      return SFDOPT_ENOMEM;
    }
    free(h->var[j].name);
    h->var[j].name = copy;
  }
  h->var[j].lo = lo;
  h->var[j].hi = hi;
  h->var[j].layout = (int)layout;
  /* the last run's surrogates and designs belong to the old bounds */
  study_results_free(&h->r, h->no);
  return SFDOPT_OK;
}

int sfdopt_study_get_variable(const sfdopt_study *h, size_t j, const char **name, double *lo,
                              double *hi, int *layout) {
  if (!h || j >= h->nv) return SFDOPT_EINVAL;
  if (name) *name = h->var[j].name;
  if (lo) *lo = h->var[j].lo;
  if (hi) *hi = h->var[j].hi;
  if (layout) *layout = h->var[j].layout;
  return SFDOPT_OK;
}

int sfdopt_study_set_output(sfdopt_study *h, size_t k, const char *name, sfdopt_study_role role,
                            double limit, double weight, size_t components) {
  static const char *const fn = "sfdopt_study_set_output";
  if (!h) return SFDOPT_EINVAL;
  if (refuse_running(h, fn)) return SFDOPT_EINVAL;
  if (k >= h->no) {
    study_msg(h, "%s: output %zu does not exist (the study has %zu)", fn, k, h->no);
    return SFDOPT_EINVAL;
  }
  const char *who = name ? name : h->out[k].name;
  const int constraint = role == SFDOPT_STUDY_UPPER || role == SFDOPT_STUDY_LOWER;
  if (role < SFDOPT_STUDY_OBJECTIVE || role > SFDOPT_STUDY_LOWER) {
    study_msg(h, "%s: output %zu (%s): role %d is not a sfdopt_study_role (0 objective, "
                 "1 monitor, 2 upper, 3 lower)", fn, k, who, (int)role);
    return SFDOPT_EINVAL;
  }
  if (constraint && !isfinite(limit)) {
    study_msg(h, "%s: output %zu (%s): limit = %g, must be finite", fn, k, who, limit);
    return SFDOPT_EINVAL;
  }
  if (!(isfinite(weight) && weight >= 0)) {
    study_msg(h, "%s: output %zu (%s): weight = %g, must be finite and >= 0", fn, k, who,
              weight);
    return SFDOPT_EINVAL;
  }
  if (components == 1 || components > STUDY_MAX_DIM) {
    study_msg(h, "%s: output %zu (%s): components = %zu, must be 0 or 2 to %d", fn, k, who,
              components, STUDY_MAX_DIM);
    return SFDOPT_EINVAL;
  }
  if (name) {
    char *copy = str_dup(name);
    if (!copy) {
      study_msg(h, "%s: out of memory for the name of output %zu (%zu bytes)", fn, k,
                strlen(name) + 1);
      return SFDOPT_ENOMEM;
    }
    free(h->out[k].name);
    h->out[k].name = copy;
  }
  h->out[k].role = (int)role;
  h->out[k].limit = constraint ? limit : 0;
  h->out[k].weight = weight;
  h->out[k].comp = components;
  /* the last run's batches are laid out for the old components */
  study_results_free(&h->r, h->no);
  h->ncomp = 0;
  for (size_t i = 0; i < h->no; ++i) {
    h->out[i].offset = h->ncomp;
    h->ncomp += h->out[i].comp;
  }
  return SFDOPT_OK;
}

int sfdopt_study_get_output(const sfdopt_study *h, size_t k, const char **name, int *role,
                            double *limit, double *weight, size_t *components) {
  if (!h || k >= h->no) return SFDOPT_EINVAL;
  if (name) *name = h->out[k].name;
  if (role) *role = h->out[k].role;
  if (limit) *limit = h->out[k].limit;
  if (weight) *weight = h->out[k].weight;
  if (components) *components = h->out[k].comp;
  return SFDOPT_OK;
}

void study_start_of(const sfdopt_study *h, double *x) {
  if (h->start_set) {
    memcpy(x, h->start, sizeof *x * h->nv);
    return;
  }
  for (size_t j = 0; j < h->nv; ++j) { /* the midpoint in its layout */
    const double lo = h->var[j].lo, hi = h->var[j].hi;
    x[j] = h->var[j].layout == SFDOPT_STUDY_LOG ? exp(log(lo) + 0.5 * (log(hi) - log(lo)))
                                                : lo + 0.5 * (hi - lo);
  }
}

int sfdopt_study_set_start(sfdopt_study *h, const double *x) {
  static const char *const fn = "sfdopt_study_set_start";
  if (!h) return SFDOPT_EINVAL;
  if (refuse_running(h, fn)) return SFDOPT_EINVAL;
  if (!x) {
    study_msg(h, "%s: x is NULL", fn);
    return SFDOPT_EINVAL;
  }
  for (size_t j = 0; j < h->nv; ++j)
    if (!(x[j] >= h->var[j].lo && x[j] <= h->var[j].hi)) {
      study_msg(h, "%s: x[%zu] (%s) = %g is outside its bounds [%g, %g]", fn, j, h->var[j].name,
                x[j], h->var[j].lo, h->var[j].hi);
      return SFDOPT_EINVAL;
    }
  memcpy(h->start, x, sizeof *x * h->nv);
  h->start_set = 1;
  return SFDOPT_OK;
}

int sfdopt_study_get_start(const sfdopt_study *h, double *x) {
  if (!h || !x) return SFDOPT_EINVAL;
  study_start_of(h, x);
  return SFDOPT_OK;
}

int sfdopt_study_set_seed(sfdopt_study *h, uint64_t seed) {
  if (!h) return SFDOPT_EINVAL;
  if (refuse_running(h, "sfdopt_study_set_seed")) return SFDOPT_EINVAL;
  h->seed = seed;
  return SFDOPT_OK;
}

int sfdopt_study_get_seed(const sfdopt_study *h, uint64_t *seed) {
  if (!h || !seed) return SFDOPT_EINVAL;
  *seed = h->seed;
  return SFDOPT_OK;
}

int sfdopt_study_set_evaluator(sfdopt_study *h, sfdopt_study_eval_fn fn, void *userdata) {
  if (!h) return SFDOPT_EINVAL;
  if (refuse_running(h, "sfdopt_study_set_evaluator")) return SFDOPT_EINVAL;
  h->eval = fn;
  h->eval_data = userdata;
  return SFDOPT_OK;
}

int sfdopt_study_set_progress_callback(sfdopt_study *h, sfdopt_study_progress_fn fn,
                                       void *userdata) {
  if (!h) return SFDOPT_EINVAL;
  if (refuse_running(h, "sfdopt_study_set_progress_callback")) return SFDOPT_EINVAL;
  h->progress = fn;
  h->progress_data = userdata;
  return SFDOPT_OK;
}

int sfdopt_study_force_stop(sfdopt_study *h) {
  if (!h) return SFDOPT_EINVAL;
  study_stop_set(h, 1);
  return SFDOPT_OK;
}

/* ---- static names ------------------------------------------------------------ */

const char *sfdopt_study_fit_name(int fit) {
  switch (fit) {
  case SFDOPT_STUDY_AUTO: return "auto";
  case SFDOPT_STUDY_FIT_LINEAR: return "linear";
  case SFDOPT_STUDY_FIT_LOG: return "log";
  case SFDOPT_STUDY_FIT_NORM: return "norm";
  case SFDOPT_STUDY_FIT_LAYOUT: return "layout";
  }
  return NULL;
}

const char *sfdopt_study_choice_name(int choice) {
  switch (choice) {
  case SFDOPT_STUDY_CHOICE_IDEAL: return "ideal";
  case SFDOPT_STUDY_CHOICE_IMPROVE: return "improve";
  case SFDOPT_STUDY_CHOICE_MIN: return "min";
  }
  return NULL;
}

const char *sfdopt_study_optimiser_name(int optimiser) {
  switch (optimiser) {
  case SFDOPT_STUDY_OPTIMISER_AUTO: return "auto";
  case SFDOPT_STUDY_OPTIMISER_SQP: return "SQP";
  case SFDOPT_STUDY_OPTIMISER_NSGA2: return "NSGA-II";
  }
  return NULL;
}

const char *sfdopt_study_step_name(int step) {
  static const char *const NAMES[] = {"none",         "lhs",    "evaluation",   "surrogates",
                                      "validation",   "optimisation", "choice", "verification",
                                      "sensitivity"};
  return step >= 0 && step <= SFDOPT_STUDY_STEP_SENSITIVITY ? NAMES[step] : NULL;
}
