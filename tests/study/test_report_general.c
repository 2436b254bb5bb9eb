/* The study report for any model (examples/study/study_report.h): a study
 * result built by hand for a user's model (one variable, sfd1.clearance;
 * four outputs, a constraint eps <= 0.4 among them; one state, as-built; a
 * front of two objectives) and one for the paper's reference model, written
 * without figures into a temporary directory and read back. The user's
 * report names its own variables, outputs and state, has none of the
 * paper's title, columns or findings, and warns of what the numbers below
 * make true by construction: an objective worse than the start, a surrogate
 * error above 10%, a constraint not met, failed designs. The reference
 * report keeps its keys and columns. */
#define _POSIX_C_SOURCE 200809L
#include <jansson.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmocka.h>

#include "study_findings.h"
#include "study_report.h"

#define PI 3.14159265358979323846

/* ---- building results by hand ---- */

static void var(study_settings *s, const char *name, const char *path, const char *symbol,
                const char *symbol_md, const char *unit, const char *unit_md, const char *key,
                const char *what, double lo, double hi) {
  study_var_def *v = &s->var[s->nv++];
  memset(v, 0, sizeof *v);
  snprintf(v->name, sizeof v->name, "%s", name);
  snprintf(v->path, sizeof v->path, "%s", path);
  snprintf(v->symbol, sizeof v->symbol, "%s", symbol);
  snprintf(v->symbol_md, sizeof v->symbol_md, "%s", symbol_md);
  snprintf(v->unit, sizeof v->unit, "%s", unit);
  snprintf(v->unit_md, sizeof v->unit_md, "%s", unit_md);
  snprintf(v->key, sizeof v->key, "%s", key);
  snprintf(v->what, sizeof v->what, "%s", what);
  snprintf(v->plot_what, sizeof v->plot_what, "%s", what);
  snprintf(v->plot_label, sizeof v->plot_label, "%s (%s)", symbol, unit);
  v->plot_scale = 1;
  v->lo = lo;
  v->hi = hi;
  v->n_targets = 1;
}

static void output(study_settings *s, const char *name, const char *label, const char *unit,
                   int quantity, int role, double limit) {
  study_output_def *o = &s->out[s->nout++];
  memset(o, 0, sizeof *o);
  snprintf(o->name, sizeof o->name, "%s", name);
  snprintf(o->label, sizeof o->label, "%s", label);
  snprintf(o->unit, sizeof o->unit, "%s", unit);
  o->quantity = quantity;
  o->order = 1;
  o->station = o->direction = -1;
  o->role = role;
  o->limit = limit;
  o->weight = 1;
}

static void state(study_settings *s, const char *name, int model_state) {
  study_state_def *d = &s->state[s->n_states++];
  snprintf(d->name, sizeof d->name, "%s", name);
  d->model_state = model_state;
  for (size_t k = 0; k < s->nout; ++k) d->role[k] = s->out[k].role;
}

static void common_settings(study_settings *s) {
  s->chain = 1;
  s->samples = 4;
  s->validation = 2;
  s->seed = 1;
  s->threads = 1;
  s->kernel = s->output_transform = s->input_map = STUDY_AUTO;
  s->population = 8;
  s->generations = 5;
  s->crossover_prob = 0.9;
  s->eta_c = 10;
  s->eta_m = 20;
  s->choice = STUDY_CHOICE_IDEAL;
  s->sensitivity_points = 3;
  s->steps_per_rev = s->transient_revs = s->record_revs = -1;
}

static void design(study_design *d, size_t nv, const double *x, size_t nout, const double *y,
                   const double *pred) {
  memset(d, 0, sizeof *d);
  for (size_t j = 0; j < nv; ++j) d->x[j] = x[j];
  d->status = RSFD_OK;
  for (size_t k = 0; k < nout; ++k) {
    d->y[k] = y[k];
    d->pred[k] = pred[k];
    d->phasor[k][0] = y[k];
    d->phasor[k][1] = 0;
  }
  d->met = 1;
}

static void failed(study_design *d, size_t nv, const double *x, const char *why) {
  memset(d, 0, sizeof *d);
  for (size_t j = 0; j < nv; ++j) d->x[j] = x[j];
  d->status = RSFD_EDIVERGED;
  snprintf(d->why, sizeof d->why, "%s", why);
  for (size_t k = 0; k < STUDY_MAX_OUTPUTS; ++k) d->y[k] = d->pred[k] = NAN;
  d->met = -1;
}

/* A record of 8 revolutions of 32 steps at 100 rad/s: x = a cos th,
 * y = a sin th (a circular 1X orbit), with dampers named sfd<i>. */
static void record(study_record *rec, double a, size_t n_dampers, const double *eps) {
  memset(rec, 0, sizeof *rec);
  rec->n = 256;
  rec->speed = 100;
  rec->dt = 2 * PI / rec->speed / 32;
  rec->direction = 1;
  snprintf(rec->station, sizeof rec->station, "disk1");
  rec->steps_per_rev = 32;
  rec->transient_revs = 8;
  rec->record_revs = 8;
  for (int c = 0; c < 4; ++c) {
    rec->ch[c] = malloc(sizeof(double) * rec->n);
    assert_non_null(rec->ch[c]);
  }
  for (size_t i = 0; i < rec->n; ++i) {
    const double th = 2 * PI * (double)i / 32;
    rec->ch[0][i] = a * cos(th);
    rec->ch[1][i] = a * sin(th);
    rec->ch[2][i] = -a * rec->speed * sin(th);
    rec->ch[3][i] = a * rec->speed * cos(th);
  }
  rec->n_dampers = n_dampers;
  for (size_t i = 0; i < n_dampers; ++i) {
    rec->max_eps[i] = eps[i];
    snprintf(rec->damper[i], sizeof rec->damper[i], "sfd%zu", i + 1);
  }
}

static void sensitivity(study_state_result *R, const study_settings *s, const double *opt) {
  R->n_sens = 3;
  for (size_t j = 0; j < s->nv; ++j) {
    R->sens[j] = malloc(sizeof(double) * 3 * (1 + s->nout));
    assert_non_null(R->sens[j]);
    for (size_t i = 0; i < 3; ++i) {
      double *row = &R->sens[j][(1 + s->nout) * i];
      row[0] = s->var[j].lo + (s->var[j].hi - s->var[j].lo) * (double)i / 2;
      for (size_t k = 0; k < s->nout; ++k) row[1 + k] = opt[k] * (1 + 0.1 * (double)i);
    }
  }
}

static void free_result(study_result *r) {
  for (size_t i = 0; i < r->n_states; ++i) {
    study_state_result *R = &r->st[i];
    free(R->designs);
    free(R->validation);
    free(R->front_x);
    free(R->front_pred);
    for (int c = 0; c < 4; ++c) {
      free(R->before_rec.ch[c]);
      free(R->after_rec.ch[c]);
    }
    for (size_t j = 0; j < STUDY_MAX_VARS; ++j) free(R->sens[j]);
  }
  free(r);
}

/* The user's model. Outputs: 1X (m, objective), 2X@disk1.y (m, objective),
 * eps (constraint eps <= 0.4), ground (N, monitor). The verified optimum
 * makes 1X worse (1e-5 -> 1.2e-5 m, +20%) and 2X better, has eps 0.45
 * against 0.4 (the surrogate predicted 0.35), and the validation's largest
 * error of 2X@disk1.y is 25%. One of four training designs failed. */
static study_result *user_result(void) {
  study_result *r = calloc(1, sizeof *r);
  assert_non_null(r);
  study_settings *s = &r->settings;
  common_settings(s);
  s->model_label = "overhung test rotor";
  var(s, "sfd1_clearance", "sfd1.clearance", "sfd1.clearance", "sfd1.clearance", "m", "m",
      "sfd1_clearance_m", "sfd1.clearance", 4e-5, 2e-4);
  output(s, "1X", "1X amplitude, disk1 y", "m", STUDY_Q_HARMONIC, SFDOPT_STUDY_OBJECTIVE, 0);
  output(s, "2X@disk1.y", "2X amplitude, disk1 y", "m", STUDY_Q_HARMONIC, SFDOPT_STUDY_OBJECTIVE,
         0);
  output(s, "eps", "largest damper eccentricity ratio", "", STUDY_Q_ECCENTRICITY,
         SFDOPT_STUDY_UPPER, 0.4);
  output(s, "ground", "peak force to ground", "N", STUDY_Q_GROUND, SFDOPT_STUDY_MONITOR, 0);
  state(s, "as-built", -1);
  s->start[0] = 1e-4;
  r->n_states = 1;
  study_state_result *R = &r->st[0];
  R->state = 0;
  R->complete = 1;
  R->n_designs = 4;
  R->n_failed = 1;
  R->lhs_min_distance = 0.25;
  R->designs = calloc(4, sizeof *R->designs);
  R->validation = calloc(2, sizeof *R->validation);
  assert_true(R->designs && R->validation);
  const double x[4] = {5e-5, 9e-5, 1.3e-4, 1.8e-4};
  const double y[4][4] = {{2e-5, 1e-6, 0.6, 50}, {1.5e-5, 8e-7, 0.5, 40}, {0}, {1e-5, 5e-7, 0.3, 30}};
  for (size_t i = 0; i < 4; ++i)
    if (i == 2) failed(&R->designs[i], 1, &x[i], "the simulation diverged");
    else design(&R->designs[i], 1, &x[i], 4, y[i], y[i]);
  R->n_validation = 2;
  design(&R->validation[0], 1, &x[1], 4, y[1], y[1]);
  design(&R->validation[1], 1, &x[3], 4, y[3], y[3]);
  const double vmean[4] = {0.01, 0.08, 0.02, 0.03}, vmax[4] = {0.03, 0.25, 0.05, 0.06};
  for (size_t k = 0; k < 4; ++k) {
    R->val_mean[k] = vmean[k];
    R->val_max[k] = vmax[k];
    R->val_worst[k] = y[1][k];
    R->sur[k].kernel = 0;
    R->sur[k].output = STUDY_LOG;
    R->sur[k].epsilon = 1;
    R->sur[k].loo_mean = 0.02;
    R->sur[k].loo_max = 0.05;
    R->sur[k].candidates = 12;
  }
  snprintf(R->optimiser, sizeof R->optimiser, "NSGA-II");
  snprintf(R->termination, sizeof R->termination, "5 generations");
  R->iterations = 5;
  R->evaluations = 48;
  R->n_front = 3;
  R->front_x = malloc(sizeof(double) * 3);
  R->front_pred = malloc(sizeof(double) * 3 * 4);
  assert_true(R->front_x && R->front_pred);
  const double fp[3][4] = {{0.9e-5, 6e-7, 0.38, 35}, {1.1e-5, 4e-7, 0.35, 33}, {1.3e-5, 3e-7, 0.3, 31}};
  for (size_t i = 0; i < 3; ++i) {
    R->front_x[i] = 6e-5 + 4e-5 * (double)i;
    for (size_t k = 0; k < 4; ++k) R->front_pred[4 * i + k] = fp[i][k];
  }
  R->chosen = 1;
  R->start[0] = 1e-4;
  R->optimum[0] = R->front_x[1];
  for (size_t k = 0; k < 4; ++k) R->optimum_pred[k] = fp[1][k];
  const double yb[4] = {1e-5, 8e-7, 0.3, 40}, ya[4] = {1.2e-5, 4e-7, 0.45, 36};
  design(&R->before, 1, R->start, 4, yb, yb);
  design(&R->after, 1, R->optimum, 4, ya, fp[1]);
  R->after.met = 0;
  const double eb[1] = {0.3}, ea[1] = {0.45};
  record(&R->before_rec, 1e-5, 1, eb);
  record(&R->after_rec, 1.2e-5, 1, ea);
  /* the rules: ideal (the optimum), improve, the least of each objective */
  R->n_alt = 4;
  const study_choice rules[4] = {STUDY_CHOICE_IDEAL, STUDY_CHOICE_IMPROVE, STUDY_CHOICE_MIN,
                                 STUDY_CHOICE_MIN};
  const size_t objective[4] = {0, 0, 0, 1}, index[4] = {1, 0, 0, 2};
  for (size_t i = 0; i < 4; ++i) {
    R->alt[i].choice = rules[i];
    R->alt[i].objective = objective[i];
    R->alt[i].index = index[i];
    R->alt[i].d = R->after;
  }
  const double y0[4] = {0.95e-5, 7e-7, 0.39, 37};
  design(&R->alt[1].d, 1, &R->front_x[0], 4, y0, fp[0]);
  R->alt[2].d = R->alt[1].d;
  sensitivity(R, s, fp[1]);
  return r;
}

/* The paper's reference model, as today's defaults name it: CS, Ka, mu_s;
 * 1X, 2X, 3X; the normal state (1X its objective) and misalignment (all
 * three), chained. */
static study_result *reference_result(void) {
  study_result *r = calloc(1, sizeof *r);
  assert_non_null(r);
  study_settings *s = &r->settings;
  common_settings(s);
  s->reference = 1;
  s->model_label = "reference model";
  var(s, "cs", "sfd*.clearance", "CS", "CS", "m", "m", "cs_m", "oil film gap", 4e-5, 2e-4);
  var(s, "ka", "cage*.stiffness", "Ka", "Ka", "N/m", "N/m", "ka_n_per_m",
      "squirrel cage stiffness", 6e5, 1e7);
  var(s, "mu", "sfd*.viscosity", "mu_s", "μs", "Pa s", "Pa·s", "mu_pa_s", "oil viscosity", 0.005,
      0.05);
  output(s, "1X", "1X amplitude", "m", STUDY_Q_HARMONIC, SFDOPT_STUDY_OBJECTIVE, 0);
  output(s, "2X", "2X amplitude", "m", STUDY_Q_HARMONIC, SFDOPT_STUDY_OBJECTIVE, 0);
  output(s, "3X", "3X amplitude", "m", STUDY_Q_HARMONIC, SFDOPT_STUDY_OBJECTIVE, 0);
  state(s, "normal", 0);
  s->state[0].role[1] = s->state[0].role[2] = SFDOPT_STUDY_MONITOR;
  state(s, "misalignment", 1);
  s->start[0] = 8e-5;
  s->start[1] = 3e6;
  s->start[2] = 0.02;
  r->n_states = 2;
  for (size_t i = 0; i < 2; ++i) {
    study_state_result *R = &r->st[i];
    R->state = i;
    R->complete = 1;
    R->n_designs = 3;
    R->designs = calloc(3, sizeof *R->designs);
    R->validation = calloc(1, sizeof *R->validation);
    assert_true(R->designs && R->validation);
    const double x[3][3] = {{5e-5, 1e6, 0.01}, {1e-4, 4e6, 0.03}, {1.5e-4, 8e6, 0.045}};
    const double y[3][3] = {{1.2e-5, 3e-10, 5e-10}, {1e-5, 2e-10, 4e-10}, {9e-6, 2.5e-10, 6e-10}};
    for (size_t k = 0; k < 3; ++k) design(&R->designs[k], 3, x[k], 3, y[k], y[k]);
    R->n_validation = 1;
    design(&R->validation[0], 3, x[1], 3, y[1], y[1]);
    for (size_t k = 0; k < 3; ++k) {
      R->val_mean[k] = 0.01;
      R->val_max[k] = 0.02;
      R->val_worst[k] = y[1][k];
      R->sur[k].output = STUDY_LOG;
      R->sur[k].epsilon = 1;
      R->sur[k].candidates = 12;
    }
    for (size_t j = 0; j < 3; ++j) R->start[j] = i == 0 ? s->start[j] : r->st[0].optimum[j];
    R->optimum[0] = 4e-5 + 1e-5 * (double)i;
    R->optimum[1] = 8008000;
    R->optimum[2] = 0.038;
    for (size_t k = 0; k < 3; ++k) R->optimum_pred[k] = 0.8 * y[1][k];
    const double yb[3] = {1e-5, 2e-10, 4e-10}, ya[3] = {0.8e-5, 1.6e-10, 3.2e-10};
    design(&R->before, 3, R->start, 3, yb, yb);
    design(&R->after, 3, R->optimum, 3, ya, R->optimum_pred);
    const double eps[2] = {0.15, 0.09};
    record(&R->before_rec, 1e-5, 2, eps);
    record(&R->after_rec, 0.8e-5, 2, eps);
    sensitivity(R, s, R->optimum_pred);
    if (i == 0) {
      snprintf(R->optimiser, sizeof R->optimiser, "SQP");
      snprintf(R->termination, sizeof R->termination, "converged (KKT tolerance)");
      R->n_front = 1;
      R->front_x = malloc(sizeof(double) * 3);
      R->front_pred = malloc(sizeof(double) * 3);
      assert_true(R->front_x && R->front_pred);
      memcpy(R->front_x, R->optimum, sizeof(double) * 3);
      memcpy(R->front_pred, R->optimum_pred, sizeof(double) * 3);
      continue;
    }
    snprintf(R->optimiser, sizeof R->optimiser, "NSGA-II");
    snprintf(R->termination, sizeof R->termination, "5 generations");
    R->n_front = 2;
    R->front_x = malloc(sizeof(double) * 6);
    R->front_pred = malloc(sizeof(double) * 6);
    assert_true(R->front_x && R->front_pred);
    for (size_t j = 0; j < 6; ++j) {
      R->front_x[j] = R->optimum[j % 3];
      R->front_pred[j] = R->optimum_pred[j % 3];
    }
    R->n_alt = 2 + 3;
    R->alt[0].choice = STUDY_CHOICE_IDEAL;
    R->alt[1].choice = STUDY_CHOICE_IMPROVE;
    for (size_t k = 0; k < 3; ++k) {
      R->alt[2 + k].choice = STUDY_CHOICE_MIN;
      R->alt[2 + k].objective = k;
    }
    for (size_t a = 0; a < 5; ++a) R->alt[a].d = R->after;
  }
  return r;
}

/* ---- reading the report back ---- */

static char *slurp(const char *dir, const char *name) {
  char path[4300];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  FILE *f = fopen(path, "rb");
  if (!f) fail_msg("no %s", path);
  fseek(f, 0, SEEK_END);
  const long n = ftell(f);
  fseek(f, 0, SEEK_SET);
  char *s = malloc((size_t)n + 1);
  assert_non_null(s);
  assert_int_equal(fread(s, 1, (size_t)n, f), (size_t)n);
  s[n] = '\0';
  fclose(f);
  return s;
}

static char *first_line(const char *dir, const char *name) {
  char *s = slurp(dir, name);
  s[strcspn(s, "\n")] = '\0';
  return s;
}

static json_t *load(const char *dir) {
  char path[4300];
  json_error_t e;
  snprintf(path, sizeof path, "%s/report.json", dir);
  json_t *j = json_load_file(path, 0, &e);
  if (!j) fail_msg("report.json: %s (line %d)", e.text, e.line);
  return j;
}

static void has(const char *text, const char *what) {
  if (!strstr(text, what)) fail_msg("missing: %s", what);
}

static void lacks(const char *text, const char *what) {
  if (strstr(text, what)) fail_msg("should not be there: %s", what);
}

static void near(double got, double want, double rel) {
  if (!(fabs(got - want) <= rel * fabs(want))) fail_msg("%.17g, want %.17g", got, want);
}

static void write_report(const study_result *r, char *dir, size_t n) {
  snprintf(dir, n, "%s/rsfd-report-XXXXXX", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
  assert_non_null(mkdtemp(dir));
  const study_report_info info = {"test_report_general", 0, 1.5, NULL, 0};
  assert_int_equal(study_report_write(dir, r, &info), 0);
}

/* Remove what study_report_write wrote (its own file names only). */
static void remove_report(const char *dir, const study_result *r) {
  static const char *const top[] = {"report.json", "report.md", "timings.json"};
  static const char *const files[] = {"designs.csv", "validation.csv", "optimum.csv",
                                      "pareto.csv", "spectrum_before.csv", "spectrum_after.csv",
                                      "phase_before.csv", "phase_after.csv",
                                      "timeseries_before.csv", "timeseries_after.csv"};
  char path[4400];
  for (size_t i = 0; i < r->settings.n_states; ++i) {
    for (size_t k = 0; k < sizeof files / sizeof files[0]; ++k) {
      snprintf(path, sizeof path, "%s/%s/%s", dir, r->settings.state[i].name, files[k]);
      remove(path);
    }
    for (size_t j = 0; j < r->settings.nv; ++j) {
      snprintf(path, sizeof path, "%s/%s/sensitivity_%s.csv", dir, r->settings.state[i].name,
               r->settings.var[j].name);
      remove(path);
    }
    snprintf(path, sizeof path, "%s/%s", dir, r->settings.state[i].name);
    assert_int_equal(rmdir(path), 0);
  }
  for (size_t k = 0; k < 3; ++k) {
    snprintf(path, sizeof path, "%s/%s", dir, top[k]);
    remove(path);
  }
  assert_int_equal(rmdir(dir), 0);
}

/* ---- the tests ---- */

static void user_model_checks(void **unused) {
  (void)unused;
  study_result *r = user_result();
  const study_settings *s = &r->settings;
  const study_state_result *R = &r->st[0];
  /* the checks, by construction: 1X worse, 2X@disk1.y's error above 10%,
   * eps not met (predicted met) */
  assert_int_equal(study_objectives(s, R), 3u);
  assert_int_equal(study_has_front(s, R), 1);
  assert_int_equal(study_worse_outputs(s, R), 1u);
  assert_int_equal(study_errors_above_bound(s, R), 2u);
  assert_int_equal(study_constraints_unmet(s, R, R->after.y), 4u);
  assert_int_equal(study_constraints_unmet(s, R, R->optimum_pred), 0u);
  assert_int_equal(study_constraint_met(SFDOPT_STUDY_UPPER, 0.4, 0.4), 1);
  assert_int_equal(study_constraint_met(SFDOPT_STUDY_LOWER, 0.39, 0.4), 0);
  assert_int_equal(study_constraint_met(SFDOPT_STUDY_UPPER, NAN, 0.4), -1);
  /* the improve and min-1x rules' design makes neither objective worse */
  assert_int_equal(study_rules_no_worse(s, R), 6u);
  char w[1024];
  assert_int_equal(study_worse_warning(s, R, w, sizeof w), 1);
  has(w, "the chosen design (rule ideal) makes 1X worse than the start design: 1X 1e-05 -> "
         "1.2e-05 m (+20.0%)");
  has(w, "the rules whose design makes none worse: improve, min-1x");
  assert_int_equal(study_constraint_warning(s, R, w, sizeof w), 1);
  has(w, "eps <= 0.4: simulated 0.45, predicted 0.35 (the surrogate's error hid it)");
  study_alternative a = R->alt[3];
  study_rule_name(s, &a, w, sizeof w);
  assert_string_equal(w, "min-2x@disk1.y");
  /* no findings of the paper for a model not the paper's */
  study_finding *fd = calloc(STUDY_MAX_FINDINGS, sizeof *fd);
  assert_non_null(fd);
  assert_int_equal(study_findings(r, fd, STUDY_MAX_FINDINGS), 0);
  free(fd);
  study_warning wa[STUDY_WARNING_KINDS];
  assert_int_equal(study_warnings(r, wa, STUDY_WARNING_KINDS), 4);
  assert_int_equal(wa[0].kind, STUDY_WARN_WORSE);
  assert_int_equal(wa[1].kind, STUDY_WARN_CONSTRAINT);
  assert_int_equal(wa[2].kind, STUDY_WARN_SURROGATE);
  assert_int_equal(wa[3].kind, STUDY_WARN_FAILED);
  has(wa[2].text, "2X@disk1.y (mean 8.00%, max 25.00%)");
  has(wa[3].text, "1 of 4 training designs");
  free_result(r);
}

static void user_model_report(void **unused) {
  (void)unused;
  study_result *r = user_result();
  char dir[4096];
  write_report(r, dir, sizeof dir);
  char sub[4200];
  snprintf(sub, sizeof sub, "%s/as-built", dir);
  /* the CSVs: the model's own columns, a constraint's "met" column */
  char *h = first_line(sub, "designs.csv");
  assert_string_equal(h, "index,sfd1_clearance_m,status,sim_1x_m,sim_2x_disk1_y_m,sim_eps,"
                         "sim_ground_n,loo_1x_m,loo_2x_disk1_y_m,loo_eps,loo_ground_n,met");
  free(h);
  h = first_line(sub, "pareto.csv");
  assert_string_equal(h, "sfd1_clearance_m,pred_1x_m,pred_2x_disk1_y_m,pred_eps,pred_ground_n,"
                         "chosen");
  free(h);
  h = first_line(sub, "sensitivity_sfd1_clearance.csv");
  assert_string_equal(h, "value,pred_1x_m,pred_2x_disk1_y_m,pred_eps,pred_ground_n");
  free(h);
  char *csv = slurp(sub, "designs.csv");
  has(csv, "\n2,0.00013,failed,,,,,,,,,\n");
  has(csv, "\n3,0.00018,ok,1e-05,5e-07,0.3,30,1e-05,5e-07,0.3,30,1\n");
  free(csv);
  /* report.md: the model's title and names, none of the paper's */
  char *md = slurp(dir, "report.md");
  has(md, "# The optimisation study of overhung test rotor, by rotorsfd");
  lacks(md, "The paper's optimisation study");
  lacks(md, "paper mean");
  lacks(md, "optimum (paper)");
  lacks(md, "Summary beside the paper");
  lacks(md, "The paper's findings");
  lacks(md, "Appl. Sci.");
  has(md, "optimised against 1X and 2X@disk1.y subject to eps ≤ 0.4 in 1 state");
  has(md, "## as-built");
  has(md, "`sfd1.clearance`");
  has(md, "2X@disk1.y");
  has(md, "| eps | largest damper eccentricity ratio | – | constraint ≤ 0.4 |");
  has(md, "- **Warning (as-built):** the chosen design (rule ideal) makes 1X worse");
  has(md, "- **Warning (as-built):** the verified optimum does not meet a constraint:");
  has(md, "- **Warning (as-built):** the surrogate's validation errors are above 10%");
  has(md, "- **Warning (as-built):** 1 of 4 training designs");
  has(md, "| as-built | eps | constraint ≤ 0.4 | 0.3 → 0.45 | +50.0% | **not met** |");
  has(md, "| 2X@disk1.y | 8.00% | 25.00% † |");
  has(md, "- design 2 (0.00013 m) failed: the simulation diverged");
  has(md, "| min-2x@disk1.y |");
  has(md, "(sfd1).");
  has(md, "![surrogate](as-built/surrogate.png)\n![sensitivity](as-built/sensitivity.png)\n"
          "![pareto](as-built/pareto.png)\n");
  free(md);
  /* report.json: the model's definitions, its warnings, no paper */
  json_t *j = load(dir);
  json_t *set = json_object_get(j, "settings");
  assert_true(json_is_true(json_object_get(j, "complete")));
  assert_true(json_is_false(json_object_get(set, "reference")));
  assert_string_equal(json_string_value(json_object_get(set, "model")), "overhung test rotor");
  json_t *v0 = json_array_get(json_object_get(set, "variables"), 0);
  assert_string_equal(json_string_value(json_object_get(v0, "path")), "sfd1.clearance");
  json_t *o2 = json_array_get(json_object_get(set, "outputs"), 2);
  assert_string_equal(json_string_value(json_object_get(o2, "role")), "upper");
  near(json_real_value(json_object_get(o2, "limit")), 0.4, 1e-15);
  near(json_real_value(json_object_get(json_object_get(set, "low"), "sfd1_clearance_m")), 4e-5,
       1e-15);
  json_t *st = json_array_get(json_object_get(j, "states"), 0);
  assert_string_equal(json_string_value(json_object_get(st, "state")), "as-built");
  assert_true(json_is_null(json_object_get(st, "paper")));
  assert_int_equal(json_array_size(json_object_get(j, "findings")), 0);
  /* mixed units: the values' keys carry none */
  json_t *d3 = json_array_get(json_object_get(json_object_get(st, "designs"), "list"), 3);
  assert_non_null(json_object_get(d3, "simulated"));
  assert_null(json_object_get(d3, "simulated_m"));
  assert_true(json_is_true(json_object_get(d3, "constraints_met")));
  json_t *ver = json_object_get(st, "verification");
  near(json_real_value(json_object_get(json_object_get(ver, "change_percent"), "1X")), 20, 1e-9);
  assert_string_equal(json_string_value(json_array_get(json_object_get(ver, "worse_than_start"), 0)),
                      "1X");
  json_t *c0 = json_array_get(json_object_get(ver, "constraints"), 0);
  assert_string_equal(json_string_value(json_object_get(c0, "output")), "eps");
  assert_true(json_is_false(json_object_get(c0, "met")));
  assert_true(json_is_true(json_object_get(c0, "predicted_met")));
  assert_true(json_is_false(json_object_get(json_object_get(ver, "after"), "constraints_met")));
  near(json_real_value(
           json_object_get(json_object_get(json_object_get(ver, "after"), "max_eccentricity_ratio"),
                           "sfd1")),
       0.45, 1e-15);
  assert_true(json_is_true(
      json_object_get(json_object_get(json_object_get(st, "validation"), "above_paper_bound"),
                      "2X@disk1.y")));
  assert_non_null(json_object_get(st, "sensitivity_value_1x_2x_disk1_y_eps_ground"));
  json_t *warn = json_object_get(j, "warnings");
  assert_int_equal(json_array_size(warn), 4);
  static const char *const kinds[4] = {"worse-than-start", "constraint-not-met",
                                       "surrogate-error", "failed-designs"};
  for (size_t i = 0; i < 4; ++i)
    assert_string_equal(json_string_value(json_object_get(json_array_get(warn, i), "kind")),
                        kinds[i]);
  json_decref(j);
  remove_report(dir, r);
  free_result(r);
}

static void reference_report(void **unused) {
  (void)unused;
  study_result *r = reference_result();
  char dir[4096], sub[4200];
  write_report(r, dir, sizeof dir);
  snprintf(sub, sizeof sub, "%s/normal", dir);
  /* today's columns */
  char *h = first_line(sub, "designs.csv");
  assert_string_equal(h, "index,cs_m,ka_n_per_m,mu_pa_s,status,sim_1x_m,sim_2x_m,sim_3x_m,"
                         "loo_1x_m,loo_2x_m,loo_3x_m");
  free(h);
  h = first_line(sub, "optimum.csv");
  assert_string_equal(h, "cs_m,ka_n_per_m,mu_pa_s,pred_1x_m,pred_2x_m,pred_3x_m,sim_1x_m,"
                         "sim_2x_m,sim_3x_m");
  free(h);
  h = first_line(sub, "sensitivity_ka.csv");
  assert_string_equal(h, "value,pred_1x_m,pred_2x_m,pred_3x_m");
  free(h);
  /* SQP's single point is no front: no pareto.csv for the normal state */
  char path[4400];
  snprintf(path, sizeof path, "%s/pareto.csv", sub);
  assert_int_not_equal(access(path, F_OK), 0);
  snprintf(sub, sizeof sub, "%s/misalignment", dir);
  h = first_line(sub, "pareto.csv");
  assert_string_equal(h, "cs_m,ka_n_per_m,mu_pa_s,pred_1x_m,pred_2x_m,pred_3x_m,chosen");
  free(h);
  /* report.md: the paper's title and columns */
  char *md = slurp(dir, "report.md");
  has(md, "# The paper's optimisation study, reproduced by rotorsfd");
  has(md, "## Summary beside the paper");
  has(md, "| optimum (paper) | 4e-05 | 8.008e+06 | 0.038 |");
  has(md, "paper mean | paper max |");
  has(md, "## The paper's findings beside ours");
  has(md, "SQP on the surrogate's 1X (normal state, from the start design and from the best "
          "training design) or NSGA-II on (1X, 2X, 3X) with the design nearest the ideal point");
  has(md, "| rule | CS (m) | Ka (N/m) | μs (Pa·s) | 1X (m) | 2X (m) | 3X (m) |");
  has(md, "| min-3x |");
  has(md, "Largest damper eccentricity ratio: before 0.150 / 0.090, after 0.150 / 0.090 "
          "(sfd1 / sfd2).");
  has(md, "| choice from the front | ideal, weights 1, 1, 1 |");
  has(md, "![pareto](misalignment/pareto.png)");
  lacks(md, "![pareto](normal/pareto.png)");
  free(md);
  /* report.json: today's keys */
  json_t *j = load(dir);
  json_t *set = json_object_get(j, "settings");
  assert_true(json_is_true(json_object_get(set, "reference")));
  assert_string_equal(json_string_value(json_object_get(set, "choice")), "ideal");
  assert_int_equal(json_array_size(json_object_get(set, "weights")), 3);
  near(json_real_value(json_object_get(json_object_get(set, "high"), "ka_n_per_m")), 1e7, 1e-15);
  assert_int_equal(json_array_size(json_object_get(set, "log_layout")), 3);
  json_t *st = json_array_get(json_object_get(j, "states"), 1);
  assert_string_equal(json_string_value(json_object_get(st, "state")), "misalignment");
  json_t *d0 = json_array_get(json_object_get(json_object_get(st, "designs"), "list"), 0);
  assert_int_equal(json_array_size(json_object_get(d0, "simulated_m")), 3);
  assert_int_equal(json_array_size(json_object_get(d0, "loo_m")), 3);
  assert_int_equal(json_array_size(json_object_get(d0, "phasor_re_im_m")), 6);
  assert_null(json_object_get(d0, "constraints_met"));
  json_t *val = json_object_get(st, "validation");
  assert_non_null(json_object_get(json_object_get(val, "max_error_at_m"), "3X"));
  json_t *v1 = json_array_get(json_object_get(val, "list"), 0);
  assert_non_null(json_object_get(v1, "surrogate_m"));
  json_t *opt = json_object_get(st, "optimisation");
  assert_non_null(json_object_get(json_object_get(opt, "surrogate_m"), "2X"));
  assert_int_equal(json_array_size(json_object_get(opt, "front")), 2);
  json_t *rule = json_array_get(json_object_get(opt, "rules"), 2);
  assert_string_equal(json_string_value(json_object_get(rule, "rule")), "min-1x");
  json_t *after = json_object_get(json_object_get(st, "verification"), "after");
  near(json_real_value(json_object_get(json_object_get(after, "simulated_m"), "1X")), 0.8e-5, 1e-15);
  near(json_real_value(json_object_get(json_object_get(after, "max_eccentricity_ratio"), "sfd2")),
       0.09, 1e-15);
  assert_non_null(json_object_get(st, "sensitivity_value_1x_2x_3x"));
  json_t *paper = json_object_get(st, "paper");
  near(json_real_value(json_object_get(json_object_get(paper, "change_percent"), "1X")), -43.4,
       1e-15);
  near(json_real_value(json_object_get(json_object_get(paper, "optimum"), "cs_m")), 2e-4, 1e-15);
  assert_int_equal(json_array_size(json_object_get(j, "findings")), 20);
  /* the normal state optimised 1X alone: its JSON has no front either */
  json_t *n0 = json_object_get(json_array_get(json_object_get(j, "states"), 0), "optimisation");
  assert_null(json_object_get(n0, "front"));
  assert_int_equal(json_array_size(json_object_get(j, "warnings")), 0);
  json_decref(j);
  remove_report(dir, r);
  free_result(r);
}

static void touch(const char *dir, const char *name) {
  char path[4400];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  FILE *f = fopen(path, "w");
  assert_non_null(f);
  fputs("x\n", f);
  fclose(f);
}

static int exists(const char *dir, const char *name) {
  char path[4400];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  return access(path, F_OK) == 0;
}

/* A rerun removes what an earlier run of other states and variables left:
 * the folder of a state not run (one holding a user's file is kept, emptied
 * of the study's files), a sensitivity curve of a variable not in this run;
 * a folder without a designs.csv is not the study's and is left alone. */
static void stale_files_pruned(void **unused) {
  (void)unused;
  study_result *r = user_result();
  char dir[4096], old[4200], mine[4200], other[4200], sub[4200];
  write_report(r, dir, sizeof dir);
  snprintf(old, sizeof old, "%s/hot", dir);
  snprintf(mine, sizeof mine, "%s/warm", dir);
  snprintf(other, sizeof other, "%s/plots", dir);
  snprintf(sub, sizeof sub, "%s/as-built", dir);
  assert_int_equal(mkdir(old, 0777), 0);
  assert_int_equal(mkdir(mine, 0777), 0);
  assert_int_equal(mkdir(other, 0777), 0);
  touch(old, "designs.csv");
  touch(old, "sensitivity_cs.csv");
  touch(mine, "designs.csv");
  touch(mine, "spectra.png");
  touch(mine, "notes.txt");
  touch(other, "spectra.png");
  touch(sub, "sensitivity_cs.csv");
  touch(sub, "notes.txt");
  const study_report_info info = {"test_report_general", 0, 1.5, NULL, 0};
  assert_int_equal(study_report_write(dir, r, &info), 0);
  assert_int_not_equal(access(old, F_OK), 0);
  assert_false(exists(mine, "designs.csv") || exists(mine, "spectra.png"));
  assert_true(exists(mine, "notes.txt"));
  assert_true(exists(other, "spectra.png"));
  assert_false(exists(sub, "sensitivity_cs.csv"));
  assert_true(exists(sub, "sensitivity_sfd1_clearance.csv") && exists(sub, "notes.txt"));
  char path[4400];
  snprintf(path, sizeof path, "%s/notes.txt", mine);
  assert_int_equal(remove(path), 0);
  assert_int_equal(rmdir(mine), 0);
  snprintf(path, sizeof path, "%s/spectra.png", other);
  assert_int_equal(remove(path), 0);
  assert_int_equal(rmdir(other), 0);
  snprintf(path, sizeof path, "%s/notes.txt", sub);
  assert_int_equal(remove(path), 0);
  remove_report(dir, r);
  free_result(r);
}

/* A state's name that cannot name a folder is refused, nothing written for it. */
static void bad_state_name(void **unused) {
  (void)unused;
  study_result *r = user_result();
  snprintf(r->settings.state[0].name, sizeof r->settings.state[0].name, "../up");
  char dir[4096];
  snprintf(dir, sizeof dir, "%s/rsfd-report-XXXXXX", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
  assert_non_null(mkdtemp(dir));
  const study_report_info info = {"test_report_general", 0, 1.5, NULL, 0};
  assert_int_equal(study_report_write(dir, r, &info), -1);
  char path[4300];
  snprintf(path, sizeof path, "%s/report.json", dir);
  assert_int_not_equal(access(path, F_OK), 0);
  assert_int_equal(rmdir(dir), 0);
  free_result(r);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(user_model_checks),
      cmocka_unit_test(user_model_report),
      cmocka_unit_test(reference_report),
      cmocka_unit_test(stale_files_pruned),
      cmocka_unit_test(bad_state_name),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
