/* The study's settings: the paper's defaults (docs/study.md; the ranges are
 * study_vars.c's) and their checks. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "study_vars.h"

void study_settings_default(study_settings *s) {
  memset(s, 0, sizeof *s);
  s->model_label = "reference model";
  s->states[0] = RSFD_STATE_NORMAL;
  s->states[1] = RSFD_STATE_MISALIGNMENT;
  s->states[2] = RSFD_STATE_MISALIGNMENT_RUBBING;
  s->n_states = 3;
  s->chain = 1;
  s->samples = 80;
  s->validation = 10;
  s->seed = 1;
  s->threads = 2;
  const rsfd_reference_design d = rsfd_reference_initial_design();
  study_design_of(&d, s->start);
  for (int j = 0; j < STUDY_NV; ++j) {
    s->lo[j] = study_vars[j].lo;
    s->hi[j] = study_vars[j].hi;
    s->lhs_log[j] = 0; /* the paper's Table 2 lays the designs out linearly */
  }
  s->kernel = STUDY_AUTO;
  s->output_transform = STUDY_AUTO;
  s->input_map = STUDY_AUTO;
  s->population = 40;
  s->generations = 200;
  s->crossover_prob = 0.9;
  s->eta_c = 10;
  s->eta_m = 20;
  s->choice = STUDY_CHOICE_IDEAL;
  for (int k = 0; k < STUDY_NH; ++k) s->weights[k] = 1;
  s->sensitivity_points = 41;
  s->steps_per_rev = s->transient_revs = s->record_revs = -1;
}

int study_settings_check(const study_settings *s, char *msg, size_t n) {
#define BAD(...) return snprintf(msg, n, __VA_ARGS__), -1
  if (s->n_states < 1 || s->n_states > STUDY_MAX_STATES) BAD("states: 1 to 3 fault states");
  for (size_t i = 0; i < s->n_states; ++i) {
    if (!rsfd_reference_state_name((rsfd_reference_state)s->states[i]))
      BAD("states: %d is not a fault state", s->states[i]);
    for (size_t j = 0; j < i; ++j)
      if (s->states[j] == s->states[i])
        BAD("states: %s is given twice", rsfd_reference_state_name((rsfd_reference_state)s->states[i]));
  }
  /* the LHS wants n >= 2; an RBF with a linear tail in 3-D wants at least
   * 4 points, and leave-one-out one more */
  if (s->samples < 8 || s->samples > 100000) BAD("samples = %zu: must be 8 to 100000", s->samples);
  if (s->validation < 2 || s->validation > 100000)
    BAD("validation = %zu: must be 2 to 100000", s->validation);
  if (s->threads < 1 || s->threads > 256) BAD("threads = %d: must be 1 to 256", s->threads);
  for (int j = 0; j < STUDY_NV; ++j) {
    if (!(isfinite(s->lo[j]) && isfinite(s->hi[j]) && s->lo[j] > 0 && s->lo[j] < s->hi[j]))
      BAD("range of %s: [%g, %g] must be finite with 0 < low < high", study_vars[j].symbol, s->lo[j], s->hi[j]);
    if (!(s->start[j] >= s->lo[j] && s->start[j] <= s->hi[j]))
      BAD("start design: %s = %g is outside its range [%g, %g]", study_vars[j].symbol, s->start[j], s->lo[j],
          s->hi[j]);
  }
  if (s->kernel != STUDY_AUTO && !study_kernel_name(s->kernel)) BAD("kernel = %d is unknown", s->kernel);
  if (s->output_transform < STUDY_AUTO || s->output_transform > STUDY_PHASOR)
    BAD("output transform = %d is unknown", s->output_transform);
  if (s->input_map < STUDY_AUTO || s->input_map > STUDY_LOG)
    BAD("input map = %d is unknown", s->input_map);
  if (s->population < 4 || s->population % 2 != 0 || s->population > 100000)
    BAD("population = %zu: must be even, 4 to 100000", s->population);
  if (s->generations < 1 || s->generations > 1000000)
    BAD("generations = %zu: must be 1 to 1000000", s->generations);
  if (!(s->crossover_prob >= 0 && s->crossover_prob <= 1))
    BAD("crossover probability = %g: must be in [0, 1]", s->crossover_prob);
  if (!(s->eta_c >= 0 && s->eta_c <= 1000)) BAD("eta_c = %g: must be in [0, 1000]", s->eta_c);
  if (!(s->eta_m >= 0 && s->eta_m <= 1000)) BAD("eta_m = %g: must be in [0, 1000]", s->eta_m);
  if (!study_choice_name(s->choice)) BAD("choice = %d is unknown", (int)s->choice);
  double wsum = 0;
  for (int k = 0; k < STUDY_NH; ++k) {
    if (!(isfinite(s->weights[k]) && s->weights[k] >= 0))
      BAD("weight of %dX = %g: must be finite and >= 0", k + 1, s->weights[k]);
    wsum += s->weights[k];
  }
  if (!(wsum > 0)) BAD("weights: at least one must be > 0");
  if (s->sensitivity_points < 2 || s->sensitivity_points > 10000)
    BAD("sensitivity points = %zu: must be 2 to 10000", s->sensitivity_points);
  /* the simulation checks the values themselves (rsfd_sim_param_bounds) */
  if (s->steps_per_rev < -1 || s->transient_revs < -1 || s->record_revs < -1)
    BAD("simulation settings must be >= 0, or -1 for the simulation's default");
  return 0;
#undef BAD
}

static const struct {
  int kernel;
  const char *name;
} KERNELS[] = {{SFDOPT_RBF_THIN_PLATE_SPLINE, "thin-plate"},
               {SFDOPT_RBF_CUBIC, "cubic"},
               {SFDOPT_RBF_LINEAR, "linear"},
               {SFDOPT_RBF_MULTIQUADRIC, "multiquadric"},
               {SFDOPT_RBF_INVERSE_MULTIQUADRIC, "inverse-multiquadric"},
               {SFDOPT_RBF_GAUSSIAN, "gaussian"}};

const char *study_kernel_name(int kernel) {
  for (size_t i = 0; i < sizeof KERNELS / sizeof KERNELS[0]; ++i)
    if (KERNELS[i].kernel == kernel) return KERNELS[i].name;
  return NULL;
}

int study_kernel_from_name(const char *name) {
  for (size_t i = 0; i < sizeof KERNELS / sizeof KERNELS[0]; ++i)
    if (strcmp(KERNELS[i].name, name) == 0) return KERNELS[i].kernel;
  return -1;
}

const char *study_output_name(int output) {
  switch (output) {
  case STUDY_AUTO: return "auto";
  case STUDY_LINEAR: return "linear";
  case STUDY_LOG: return "log";
  case STUDY_PHASOR: return "phasor";
  }
  return NULL;
}

const char *study_choice_name(study_choice c) {
  switch (c) {
  case STUDY_CHOICE_IDEAL: return "ideal";
  case STUDY_CHOICE_MIN_1X: return "min-1x";
  case STUDY_CHOICE_MIN_2X: return "min-2x";
  case STUDY_CHOICE_MIN_3X: return "min-3x";
  case STUDY_CHOICE_IMPROVE: return "improve";
  }
  return NULL;
}

int study_stop_requested(const study_settings *s) {
  if (!s->stop) return 0;
#if defined(__GNUC__) || defined(__clang__)
  return __atomic_load_n(s->stop, __ATOMIC_RELAXED) != 0;
#else
  return *s->stop != 0;
#endif
}
