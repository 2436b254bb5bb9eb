/* The study's settings: the paper's defaults (docs/study.md; the ranges are
 * study_vars.c's) and their checks. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "study_spec.h"
#include "study_spec_items.h"
#include "study_vars.h"

/* The reference model's outputs and states as the paper has them: 1X, 2X, 3X
 * of the response; in the normal state SQP on 1X alone. */
static void paper_outputs_states(study_settings *s, const rsfd_model *m) {
  static const char *const OUT[3] = {"1X", "2X", "3X"};
  static const char *const STATES[3] = {"normal", "misalignment", "misalignment-rubbing"};
  char msg[256];
  s->nout = 0;
  for (int k = 0; k < 3; ++k)
    if (study_spec_output(m, OUT[k], SFDOPT_STUDY_OBJECTIVE, &s->out[k], msg, sizeof msg) == 0)
      s->nout = (size_t)k + 1;
  s->n_states = 0;
  if (study_spec_states(m, STATES, 3, s, msg, sizeof msg) == 0)
    for (size_t k = 1; k < s->nout; ++k) s->state[0].role[k] = SFDOPT_STUDY_MONITOR;
}

void study_settings_default(study_settings *s) {
  memset(s, 0, sizeof *s);
  s->model_label = "reference model";
  s->reference = 1;
  rsfd_model *m = NULL;
  char msg[256];
  if (rsfd_reference_create(&m, RSFD_STATE_NORMAL, NULL) == RSFD_OK) {
    if (study_paper_vars(m, s->var, msg, sizeof msg) == 0) s->nv = STUDY_PAPER_NV;
    paper_outputs_states(s, m);
  }
  rsfd_model_destroy(m);
  s->chain = 1;
  s->samples = 80;
  s->validation = 10;
  s->seed = 1;
  s->threads = 2;
  const rsfd_reference_design d = rsfd_reference_initial_design();
  study_design_of(&d, s->start);
  s->kernel = STUDY_AUTO;
  s->output_transform = STUDY_AUTO;
  s->input_map = STUDY_AUTO;
  s->population = 40;
  s->generations = 200;
  s->crossover_prob = 0.9;
  s->eta_c = 10;
  s->eta_m = 20;
  s->choice = STUDY_CHOICE_IDEAL;
  s->choice_objective = 0;
  s->sensitivity_points = 41;
  s->kriging = 1;
  s->infill_budget = 80; /* the paper's 80 designs at most doubled */
  s->infill_target = 0.1; /* the paper's 10% */
  s->infill_batch = 10;
  s->infill_criterion = SFDOPT_STUDY_INFILL_EPE;
  s->harmonic_tol = STUDY_HARMONIC_TOL;
  s->harmonic_floor = STUDY_HARMONIC_FLOOR;
  s->steps_per_rev = s->transient_revs = s->record_revs = -1;
}

int study_settings_for_model(study_settings *s, const rsfd_model *m, const char *path,
                             const char *label, char *msg, size_t n) {
  static const char *const OUT[3] = {"1X", "2X", "3X"};
  study_settings *w = malloc(sizeof *w);
  if (!w) return snprintf(msg, n, "settings: out of memory (%zu bytes)", sizeof *w), -1;
  study_settings_default(w);
  w->model = m;
  w->model_label = label ? label : path ? path : "the model";
  w->reference = 0;
  char why[256];
  w->nv = study_paper_vars(m, w->var, why, sizeof why) == 0 ? STUDY_PAPER_NV : 0;
  int rc = 0;
  w->nout = 0;
  for (int k = 0; rc == 0 && k < 3; ++k, ++w->nout)
    rc = study_spec_output(m, OUT[k], SFDOPT_STUDY_OBJECTIVE, &w->out[k], msg, n);
  w->n_states = 0;
  if (rc == 0) rc = study_spec_states(m, NULL, 0, w, msg, n);
  if (rc == 0) rc = study_spec_model_start(w, m, w->start, msg, n);
  if (rc == 0 && path) rc = study_spec_from_file(path, m, w, msg, n);
  if (rc == 0) *s = *w;
  free(w);
  return rc;
}

static const char *role_name(int role) {
  switch (role) {
  case SFDOPT_STUDY_OBJECTIVE: return "objective";
  case SFDOPT_STUDY_MONITOR: return "monitor";
  case SFDOPT_STUDY_UPPER: return "constraint <=";
  case SFDOPT_STUDY_LOWER: return "constraint >=";
  }
  return NULL;
}

/* Whether variable j sets a parameter an earlier one sets: that one in
 * *other, j's target in *t. */
static int shared_target(const study_settings *s, size_t j, size_t *other, size_t *t) {
  for (size_t i = 0; i < j; ++i)
    for (size_t a = 0; a < s->var[j].n_targets; ++a)
      for (size_t b = 0; b < s->var[i].n_targets; ++b) {
        const study_target *x = &s->var[j].target[a], *y = &s->var[i].target[b];
        if (x->item == y->item && x->index == y->index && strcmp(x->param, y->param) == 0) {
          *other = i;
          *t = a;
          return 1;
        }
      }
  return 0;
}

static int check_vars(const study_settings *s, const rsfd_model *m, char *msg, size_t n) {
  const int nst = rsfd_model_station_count(m), nsp = rsfd_model_spring_count(m),
            nel = rsfd_model_element_count(m);
#define BAD(...) return snprintf(msg, n, __VA_ARGS__), -1
  if (s->nv < 1 || s->nv > STUDY_MAX_VARS)
    BAD("variables: %zu, must be 1 to %d", s->nv, (int)STUDY_MAX_VARS);
  for (size_t j = 0; j < s->nv; ++j) {
    const study_var_def *v = &s->var[j];
    if (!v->name[0] || !v->key[0] || !v->symbol[0]) BAD("variable %zu: no name, key or symbol", j);
    for (size_t i = 0; i < j; ++i) {
      if (strcmp(s->var[i].name, v->name) == 0) BAD("variables: %s is given twice", v->name);
      if (strcmp(s->var[i].key, v->key) == 0)
        BAD("variables: %s and %s have one key, %s", s->var[i].name, v->name, v->key);
    }
    if (!(isfinite(v->lo) && isfinite(v->hi) && v->lo < v->hi))
      BAD("range of %s: [%g, %g] must be finite with low < high", v->symbol, v->lo, v->hi);
    if (v->log && !(v->lo > 0))
      BAD("range of %s: [%g, %g] laid out logarithmically needs low > 0", v->symbol, v->lo, v->hi);
    if (!(v->plot_scale > 0 && isfinite(v->plot_scale)))
      BAD("variable %s: plot scale %g must be > 0", v->symbol, v->plot_scale);
    if (v->n_targets < 1 || v->n_targets > STUDY_MAX_TARGETS)
      BAD("variable %s: sets %zu parameters, must be 1 to %d", v->symbol, v->n_targets,
          (int)STUDY_MAX_TARGETS);
    for (size_t t = 0; t < v->n_targets; ++t) {
      const study_target *g = &v->target[t];
      const int count = g->item == RSFD_ITEM_ELEMENT   ? nel
                        : g->item == RSFD_ITEM_SPRING  ? nsp
                        : g->item == RSFD_ITEM_STATION ? nst
                                                       : -1;
      if (count < 0 || g->index < 0 || g->index >= count || !g->param[0])
        BAD("variable %s: target %zu (%s %d, '%s') is not in the model", v->symbol, t,
            spec_item_word(g->item), g->index, g->param);
    }
    size_t other, t;
    if (shared_target(s, j, &other, &t)) {
      char label[SPEC_LABEL];
      spec_item_label(m, v->target[t].item, v->target[t].index, label);
      BAD("variables %s and %s both set %s.%s", s->var[other].symbol, v->symbol, label,
          v->target[t].param);
    }
    if (!(s->start[j] >= v->lo && s->start[j] <= v->hi))
      BAD("start design: %s = %g is outside its range [%g, %g]", v->symbol, s->start[j], v->lo,
          v->hi);
  }
  return 0;
}

static int check_outputs(const study_settings *s, const rsfd_model *m, char *msg, size_t n) {
  const int nst = rsfd_model_station_count(m), nel = rsfd_model_element_count(m);
  if (s->nout < 1 || s->nout > STUDY_MAX_OUTPUTS)
    BAD("outputs: %zu, must be 1 to %d", s->nout, (int)STUDY_MAX_OUTPUTS);
  for (size_t k = 0; k < s->nout; ++k) {
    const study_output_def *o = &s->out[k];
    if (!o->name[0]) BAD("output %zu: no name", k);
    for (size_t i = 0; i < k; ++i)
      if (strcmp(s->out[i].name, o->name) == 0) BAD("outputs: %s is given twice", o->name);
    switch (o->quantity) {
    case STUDY_Q_HARMONIC:
    case STUDY_Q_ORBIT:
      if (!(o->order > 0 && isfinite(o->order)))
        BAD("output %s: order %g must be > 0", o->name, o->order);
      if (o->station < -1 || o->station >= nst)
        BAD("output %s: station %d is not in the model", o->name, o->station);
      if (o->quantity == STUDY_Q_HARMONIC && (o->direction < -1 || o->direction > 1))
        BAD("output %s: direction %d must be 0 (x), 1 (y) or -1 (the response's)", o->name,
            o->direction);
      break;
    case STUDY_Q_ECCENTRICITY:
    case STUDY_Q_FORCE:
      if (o->n_elements < 1 || o->n_elements > STUDY_MAX_TARGETS)
        BAD("output %s: %zu elements, must be 1 to %d", o->name, o->n_elements,
            (int)STUDY_MAX_TARGETS);
      for (size_t i = 0; i < o->n_elements; ++i) {
        rsfd_element_kind kind = (rsfd_element_kind)0;
        if (o->element[i] < 0 || o->element[i] >= nel)
          BAD("output %s: element %d is not in the model", o->name, o->element[i]);
        if (o->quantity == STUDY_Q_ECCENTRICITY &&
            (rsfd_model_get_element_kind(m, o->element[i], &kind) != RSFD_OK ||
             kind != RSFD_ELEMENT_SFD))
          BAD("output %s: element %d is not a damper", o->name, o->element[i]);
      }
      break;
    case STUDY_Q_GROUND: break;
    default: BAD("output %s: quantity %d is unknown", o->name, o->quantity);
    }
    if (!role_name(o->role)) BAD("output %s: role %d is unknown", o->name, o->role);
    if ((o->role == SFDOPT_STUDY_UPPER || o->role == SFDOPT_STUDY_LOWER) && !isfinite(o->limit))
      BAD("output %s: limit %g must be finite", o->name, o->limit);
    if (!(isfinite(o->weight) && o->weight >= 0))
      BAD("weight of %s = %g: must be finite and >= 0", o->name, o->weight);
  }
  return 0;
}

static int check_states(const study_settings *s, int n_model_states, char *msg, size_t n) {
  if (s->n_states < 1 || s->n_states > STUDY_MAX_STATES)
    BAD("states: %zu, must be 1 to %d", s->n_states, (int)STUDY_MAX_STATES);
  for (size_t i = 0; i < s->n_states; ++i) {
    const study_state_def *st = &s->state[i];
    if (!st->name[0]) BAD("state %zu: no name", i);
    for (size_t j = 0; j < i; ++j)
      if (strcmp(s->state[j].name, st->name) == 0) BAD("states: %s is given twice", st->name);
    if (st->model_state < -1 || st->model_state >= n_model_states)
      BAD("state %s: the model has no state %d", st->name, st->model_state);
    size_t objectives = 0;
    double wsum = 0;
    for (size_t k = 0; k < s->nout; ++k) {
      const int r = st->role[k];
      if (!role_name(r)) BAD("state %s: role %d of %s is unknown", st->name, r, s->out[k].name);
      const int constraint = s->out[k].role == SFDOPT_STUDY_UPPER || s->out[k].role == SFDOPT_STUDY_LOWER;
      if ((r == SFDOPT_STUDY_UPPER || r == SFDOPT_STUDY_LOWER) && r != s->out[k].role)
        BAD("state %s: %s is a %s, not a %s", st->name, s->out[k].name,
            constraint ? role_name(s->out[k].role) : "constraint-free output", role_name(r));
      if (r == SFDOPT_STUDY_OBJECTIVE) ++objectives, wsum += s->out[k].weight;
    }
    if (objectives == 0) BAD("state %s: no objective", st->name);
    if (!(wsum > 0)) BAD("state %s: weights: at least one objective's must be > 0", st->name);
  }
  if (s->choice == STUDY_CHOICE_MIN) {
    size_t objectives = 0;
    for (size_t k = 0; k < s->nout; ++k) objectives += s->out[k].role == SFDOPT_STUDY_OBJECTIVE;
    if (s->choice_objective >= objectives)
      BAD("choice min: objective %zu, but the study has %zu", s->choice_objective, objectives);
  }
  return 0;
}

int study_settings_check(const study_settings *s, char *msg, size_t n) {
  if (!s) BAD("settings: NULL");
  if (!s->model_label) BAD("model label: NULL");
  rsfd_model *ref = NULL;
  const rsfd_model *m = s->model;
  if (!m) {
    if (rsfd_reference_create(&ref, RSFD_STATE_NORMAL, NULL) != RSFD_OK)
      BAD("the reference model cannot be built");
    m = ref;
  }
  int rc = check_vars(s, m, msg, n);
  if (rc == 0) rc = check_outputs(s, m, msg, n);
  if (rc == 0) rc = check_states(s, rsfd_model_state_count(m), msg, n);
  rsfd_model_destroy(ref);
  if (rc) return rc;
  /* an RBF with a linear tail in d dimensions wants d + 1 points; the
   * engine asks for twice that (sfdopt_study_run), the paper's study 8 */
  const size_t min_samples = 2 * (s->nv + 1) > 8 ? 2 * (s->nv + 1) : 8;
  if (s->samples < min_samples || s->samples > 100000)
    BAD("samples = %zu: must be %zu to 100000", s->samples, min_samples);
  if (s->validation < 2 || s->validation > 100000)
    BAD("validation = %zu: must be 2 to 100000", s->validation);
  if (s->threads < 1 || s->threads > 256) BAD("threads = %d: must be 1 to 256", s->threads);
  if (s->kernel != STUDY_AUTO && (s->kernel >= SFDOPT_STUDY_GP_KERNEL_BASE || !study_kernel_name(s->kernel)))
    BAD("kernel = %d is not an RBF kernel", s->kernel);
  if (s->kriging != 0 && s->kriging != 1) BAD("kriging = %d: must be 0 or 1", s->kriging);
  if (s->infill_budget > 100000) BAD("infill budget = %zu: must be 0 to 100000", s->infill_budget);
  if (!(s->infill_target >= 0 && s->infill_target <= 1e6))
    BAD("infill target = %g: must be in [0, 1e6]", s->infill_target);
  if (s->infill_batch < 1 || s->infill_batch > 100000)
    BAD("infill batch = %zu: must be 1 to 100000", s->infill_batch);
  if (s->infill_criterion != SFDOPT_STUDY_INFILL_EPE &&
      s->infill_criterion != SFDOPT_STUDY_INFILL_VARIANCE)
    BAD("infill criterion = %d is unknown", s->infill_criterion);
  if (s->output_transform < STUDY_AUTO || s->output_transform > STUDY_PHASOR)
    BAD("output transform = %d is unknown", s->output_transform);
  if (s->input_map < STUDY_AUTO || s->input_map > STUDY_LOG)
    BAD("input map = %d is unknown", s->input_map);
  for (size_t j = 0; s->input_map == STUDY_LOG && j < s->nv; ++j)
    if (!(s->var[j].lo > 0))
      BAD("input map log: the range of %s starts at %g, not above 0", s->var[j].symbol,
          s->var[j].lo);
  if (s->population < 4 || s->population % 2 != 0 || s->population > 100000)
    BAD("population = %zu: must be even, 4 to 100000", s->population);
  if (s->generations < 1 || s->generations > 1000000)
    BAD("generations = %zu: must be 1 to 1000000", s->generations);
  if (!(s->crossover_prob >= 0 && s->crossover_prob <= 1))
    BAD("crossover probability = %g: must be in [0, 1]", s->crossover_prob);
  if (!(s->eta_c >= 0 && s->eta_c <= 1000)) BAD("eta_c = %g: must be in [0, 1000]", s->eta_c);
  if (!(s->eta_m >= 0 && s->eta_m <= 1000)) BAD("eta_m = %g: must be in [0, 1000]", s->eta_m);
  if (!study_choice_name(s->choice)) BAD("choice = %d is unknown", (int)s->choice);
  if (s->sensitivity_points < 2 || s->sensitivity_points > 10000)
    BAD("sensitivity points = %zu: must be 2 to 10000", s->sensitivity_points);
  /* the simulation checks the values themselves (rsfd_sim_param_bounds) */
  if (s->steps_per_rev < -1 || s->transient_revs < -1 || s->record_revs < -1)
    BAD("simulation settings must be >= 0, or -1 for the simulation's default");
  if (!(s->harmonic_tol >= 0 && s->harmonic_tol <= 0.1))
    BAD("harmonic tolerance = %g: must be in [0, 0.1] (0: the fixed settings)", s->harmonic_tol);
  if (!(s->harmonic_floor >= 0 && s->harmonic_floor <= 1))
    BAD("harmonic floor = %g m: must be in [0, 1]", s->harmonic_floor);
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
  switch (kernel - SFDOPT_STUDY_GP_KERNEL_BASE) { /* a GP surrogate's kernel */
  case SFDOPT_GP_SQUARED_EXPONENTIAL: return "gp-squared-exponential";
  case SFDOPT_GP_MATERN32: return "gp-matern32";
  case SFDOPT_GP_MATERN52: return "gp-matern52";
  }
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
  case STUDY_CHOICE_IMPROVE: return "improve";
  case STUDY_CHOICE_MIN: return "min";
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
