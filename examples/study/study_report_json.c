/* report.json (every number of the study, the same bytes for the same seed
 * and settings whatever the thread count) and timings.json (what varies from
 * run to run: wall times, threads, the command line, the machine). */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/utsname.h>
#include <unistd.h>

#include "atomic_file.h"
#include "model_util.h"
#include "path_util.h"
#include "study_findings.h"
#include "study_paper.h"
#include "study_report.h"
#include "study_vars.h"

static const char *const H[STUDY_NH] = {"1X", "2X", "3X"};

/* A number; NaN and infinities (which JSON lacks) become null. */
static json_t *num(double v) { return isfinite(v) ? json_real(v) : json_null(); }

static json_t *nums(const double *v, size_t n) {
  json_t *a = json_array();
  for (size_t i = 0; i < n; ++i) json_array_append_new(a, num(v[i]));
  return a;
}

/* A design by its variables' keys (study_vars.h). */
static json_t *design_obj(const double x[STUDY_NV]) {
  json_t *o = json_object();
  for (int j = 0; j < STUDY_NV; ++j) json_object_set_new(o, study_vars[j].key, num(x[j]));
  return o;
}

static json_t *harmonics(const double a[STUDY_NH]) {
  return json_pack("{s:o, s:o, s:o}", H[0], num(a[0]), H[1], num(a[1]), H[2], num(a[2]));
}

static json_t *designs(size_t n, const study_design *d, const char *pred) {
  json_t *a = json_array();
  for (size_t i = 0; i < n; ++i) {
    json_t *o = json_object();
    json_object_set_new(o, "design", nums(d[i].x, STUDY_NV));
    json_object_set_new(o, "status", json_string(study_report_status(d[i].status)));
    if (d[i].status == RSFD_OK) {
      json_object_set_new(o, "simulated_m", nums(d[i].amp, STUDY_NH));
      json_object_set_new(o, "phasor_re_im_m", nums(&d[i].phasor[0][0], 2 * STUDY_NH));
      json_object_set_new(o, pred, nums(d[i].pred, STUDY_NH));
    } else {
      json_object_set_new(o, "reason", json_string(d[i].why));
    }
    json_array_append_new(a, o);
  }
  return a;
}

static json_t *verification(const study_design *d, const study_record *rec) {
  json_t *o = json_pack("{s:o, s:s}", "design", design_obj(d->x), "status", study_report_status(d->status));
  if (d->status == RSFD_OK) {
    json_object_set_new(o, "simulated_m", harmonics(d->amp));
    json_object_set_new(o, "surrogate_m", harmonics(d->pred));
    json_object_set_new(o, "simulation",
                        json_pack("{s:I, s:I, s:I}", "steps_per_rev", (json_int_t)rec->steps_per_rev,
                                  "transient_revs", (json_int_t)rec->transient_revs,
                                  "record_revs", (json_int_t)rec->record_revs));
    json_object_set_new(o, "max_eccentricity_ratio", json_pack("{s:o, s:o}", "sfd1",
                                                              num(rec->max_eps[0]), "sfd2",
                                                              num(rec->max_eps[1])));
  } else {
    json_object_set_new(o, "reason", json_string(d->why));
  }
  return o;
}

static json_t *paper(int st) {
  const study_paper_state *p = study_paper(st);
  if (!p) return json_null();
  return json_pack("{s:o, s:o, s:o, s:o, s:o, s:o}", "before", harmonics(p->before), "after",
                   harmonics(p->after), "change_percent", harmonics(p->change), "optimum",
                   design_obj(p->optimum), "surrogate_mean_error_percent",
                   harmonics(p->err_mean), "surrogate_max_error_percent", harmonics(p->err_max));
}

static json_t *state_obj(const study_settings *s, const study_state_result *R) {
  json_t *o = json_object();
  json_object_set_new(o, "state", json_string(rsfd_reference_state_name(R->state)));
  json_object_set_new(o, "complete", json_boolean(R->complete));
  json_object_set_new(o, "start", design_obj(R->start));
  json_object_set_new(o, "designs", json_pack("{s:I, s:I, s:I, s:o, s:o}", "count",
                                              (json_int_t)R->n_designs, "failed",
                                              (json_int_t)R->n_failed, "not_run",
                                              (json_int_t)R->n_cancelled, "min_distance_unit",
                                              num(R->lhs_min_distance), "list",
                                              designs(R->n_designs, R->designs, "loo_m")));
  json_t *sur = json_array();
  for (int k = 0; R->complete && k < STUDY_NH; ++k) {
    const study_surrogate *u = &R->sur[k];
    json_array_append_new(
        sur, json_pack("{s:s, s:s, s:s, s:s, s:o, s:I, s:o, s:o}", "output", H[k], "kernel",
                       study_kernel_name(u->kernel), "output_transform",
                       study_output_name(u->output), "input_map",
                       u->input_log ? "log" : "linear", "epsilon", num(u->epsilon), "candidates",
                       (json_int_t)u->candidates, "loo_mean_error", num(u->loo_mean),
                       "loo_max_error", num(u->loo_max)));
  }
  json_object_set_new(o, "surrogates", sur);
  json_object_set_new(
      o, "validation",
      json_pack("{s:I, s:I, s:o, s:o, s:o, s:o, s:o}", "count", (json_int_t)R->n_validation, "failed",
                (json_int_t)R->n_validation_failed, "min_distance_unit",
                num(R->validation_min_distance), "mean_error", harmonics(R->val_mean),
                "max_error", harmonics(R->val_max), "max_error_at_m", harmonics(R->val_worst), "list",
                designs(R->n_validation, R->validation, "surrogate_m")));
  /* the paper asks < 10%: true where the mean or the max error is above it */
  json_t *above = json_object();
  for (int k = 0; k < STUDY_NH; ++k) {
    const int a = study_error_above_bound(R->val_mean[k], R->val_max[k]);
    json_object_set_new(above, H[k], a < 0 ? json_null() : json_boolean(a));
  }
  json_object_set_new(json_object_get(o, "validation"), "above_paper_bound", above);
  if (!R->complete) return o;
  json_t *opt = json_pack("{s:s, s:s, s:I, s:I, s:o, s:o}", "method", R->optimiser,
                          "termination", R->termination, "iterations", (json_int_t)R->iterations,
                          "surrogate_evaluations", (json_int_t)R->evaluations, "optimum",
                          design_obj(R->optimum), "surrogate_m", harmonics(R->optimum_pred));
  if (R->n_front) {
    json_t *f = json_array();
    for (size_t i = 0; i < R->n_front; ++i)
      json_array_append_new(f, json_pack("{s:o, s:o}", "design",
                                         nums(&R->front_x[STUDY_NV * i], STUDY_NV), "surrogate_m",
                                         nums(&R->front_pred[STUDY_NH * i], STUDY_NH)));
    json_object_set_new(opt, "front", f);
    json_object_set_new(opt, "chosen", json_integer((json_int_t)R->chosen));
    json_object_set_new(opt, "choice", json_string(study_choice_name(s->choice)));
    json_t *alt = json_array();
    for (size_t i = 0; i < R->n_alt; ++i) {
      const study_design *d = &R->alt[i].d;
      json_t *a = json_pack("{s:s, s:I, s:o, s:s, s:o}", "rule", study_choice_name(R->alt[i].choice),
                            "front_index", (json_int_t)R->alt[i].index, "design", design_obj(d->x),
                            "status", study_report_status(d->status), "surrogate_m", harmonics(d->pred));
      if (d->status == RSFD_OK) json_object_set_new(a, "simulated_m", harmonics(d->amp));
      else json_object_set_new(a, "reason", json_string(d->why));
      json_array_append_new(alt, a);
    }
    json_object_set_new(opt, "rules", alt);
  }
  json_object_set_new(o, "optimisation", opt);
  json_t *ver = json_pack("{s:o, s:o}", "before", verification(&R->before, &R->before_rec),
                          "after", verification(&R->after, &R->after_rec));
  if (R->before.status == RSFD_OK && R->after.status == RSFD_OK) {
    double ch[STUDY_NH];
    for (int k = 0; k < STUDY_NH; ++k)
      ch[k] = 100 * (R->after.amp[k] - R->before.amp[k]) / R->before.amp[k];
    json_object_set_new(ver, "change_percent", harmonics(ch));
    /* the optimised harmonics the optimum makes worse, and the rules that would not */
    const unsigned worse = study_worse_harmonics(R), ok = study_rules_no_worse(R);
    json_t *w = json_array(), *rules = json_array();
    for (int k = 0; k < STUDY_NH; ++k)
      if (worse & (1u << k)) json_array_append_new(w, json_string(H[k]));
    for (size_t i = 0; i < R->n_alt; ++i)
      if (ok & (1u << i)) json_array_append_new(rules, json_string(study_choice_name(R->alt[i].choice)));
    json_object_set_new(ver, "worse_than_start", w);
    if (R->n_alt) json_object_set_new(ver, "rules_no_worse", rules);
    else json_decref(rules);
  }
  json_object_set_new(o, "verification", ver);
  json_t *sens = json_object();
  for (int j = 0; j < STUDY_NV; ++j) {
    json_t *rows = json_array();
    for (size_t i = 0; i < R->n_sens; ++i) json_array_append_new(rows, nums(&R->sens[j][4 * i], 4));
    json_object_set_new(sens, study_vars[j].key, rows);
  }
  json_object_set_new(o, "sensitivity_value_1x_2x_3x", sens);
  json_object_set_new(o, "paper", paper(R->state));
  return o;
}

static json_t *settings_obj(const study_settings *s) {
  json_t *st = json_array();
  for (size_t i = 0; i < s->n_states; ++i)
    json_array_append_new(st, json_string(rsfd_reference_state_name(s->states[i])));
  json_t *lhs_log = json_array();
  for (int j = 0; j < STUDY_NV; ++j) json_array_append_new(lhs_log, json_boolean(s->lhs_log[j]));
  const char *tri[3] = {"auto", "linear", "log"};
  /* no thread count: the results do not depend on it (timings.json has it);
   * simulation settings -1: the simulation's default (each verification
   * gives the values run) */
  return json_pack(
      "{s:s, s:s, s:o, s:b, s:o, s:I, s:I, s:I, s:o, s:o, s:o, s:s, s:s, s:s, s:I, s:I, s:o, "
      "s:o, s:o, s:s, s:o, s:I, s:I, s:I, s:I}",
      "model", s->model_label, "coupling", study_report_coupling(s), "states", st, "chain", s->chain, "start", design_obj(s->start),
      "samples", (json_int_t)s->samples, "validation", (json_int_t)s->validation, "seed",
      (json_int_t)s->seed, "low", design_obj(s->lo), "high", design_obj(s->hi), "log_layout",
      lhs_log, "kernel", s->kernel == STUDY_AUTO ? "auto" : study_kernel_name(s->kernel),
      "output_transform", study_output_name(s->output_transform), "input_map", tri[s->input_map + 1],
      "population", (json_int_t)s->population, "generations", (json_int_t)s->generations,
      "crossover_prob", num(s->crossover_prob), "eta_c", num(s->eta_c), "eta_m", num(s->eta_m),
      "choice", study_choice_name(s->choice), "weights", nums(s->weights, STUDY_NH),
      "sensitivity_points", (json_int_t)s->sensitivity_points, "steps_per_rev",
      (json_int_t)s->steps_per_rev, "transient_revs", (json_int_t)s->transient_revs,
      "record_revs", (json_int_t)s->record_revs);
}

static int dump(json_t *root, const char *dir, const char *name) {
  atomic_file af;
  if (!root) {
    fprintf(stderr, "rotorsfd study: could not build %s (out of memory?)\n", name);
    return -1;
  }
  if (atomic_file_open(&af, dir, name, "rotorsfd study: ")) {
    json_decref(root);
    return -1;
  }
  const int rc = json_dumpf(root, af.f, JSON_INDENT(1) | JSON_REAL_PRECISION(12) | JSON_PRESERVE_ORDER);
  json_decref(root);
  if (rc != 0 && !ferror(af.f)) { /* not a write error, which the commit reports */
    fprintf(stderr, "rotorsfd study: could not write %s (out of memory?)\n", af.path);
    atomic_file_abort(&af);
    return -1;
  }
  return atomic_file_commit(&af);
}

/* The paper's findings with our numbers and the verdicts (study_findings.h). */
static json_t *findings(const study_result *r) {
  study_finding *fd = malloc(sizeof *fd * STUDY_MAX_FINDINGS);
  json_t *a = json_array();
  const size_t n = fd ? study_findings(r, fd, STUDY_MAX_FINDINGS) : 0;
  for (size_t i = 0; i < n; ++i) {
    json_t *ours = json_object();
    for (size_t j = 0; j < fd[i].n_num; ++j) {
      const study_finding_num *v = &fd[i].num[j];
      json_object_set_new(ours, v->name, v->integer && isfinite(v->value)
                                             ? json_integer((json_int_t)v->value)
                                             : num(v->value));
    }
    json_array_append_new(a, json_pack("{s:s, s:s, s:s, s:o, s:s, s:o}", "id", fd[i].id, "paper",
                                       fd[i].paper, "rule", fd[i].rule, "ours", ours, "verdict",
                                       study_verdict_name(fd[i].verdict), "why",
                                       fd[i].why[0] ? json_string(fd[i].why) : json_null()));
  }
  free(fd);
  return a;
}

int study_report_json(const char *dir, const study_result *r, const study_report_info *info) {
  char why[1024];
  const int complete = study_report_complete(r, info, why, sizeof why);
  json_t *states = json_array();
  for (size_t i = 0; i < r->n_states; ++i)
    json_array_append_new(states, state_obj(&r->settings, &r->st[i]));
  json_t *root = json_pack("{s:s, s:s, s:s, s:b, s:o, s:o, s:b, s:o, s:o, s:o}", "report",
                           "rotorsfd study", "rotorsfd_version", rsfd_version_string(),
                           "sfdopt_version", sfdopt_version_string(), "complete", complete,
                           "incomplete_reason", complete ? json_null() : json_string(why),
                           "settings", settings_obj(&r->settings),
                           "stopped", r->stopped, "error",
                           r->msg[0] ? json_string(r->msg) : json_null(), "states", states,
                           "findings", findings(r));
  return dump(root, dir, "report.json");
}

const char *study_report_coupling(const study_settings *s) {
  if (s->model) {
    const int k = model_coupling_of(s->model);
    return k < 0 ? "none" : model_coupling_kind_name(k);
  }
  rsfd_coupling *c = NULL;
  double v = -1;
  if (rsfd_coupling_create(&c) == RSFD_OK) rsfd_coupling_get(c, RSFD_COUPLING_KINEMATICS, &v);
  rsfd_coupling_destroy(c);
  return model_coupling_kind_name((int)v);
}

void study_report_machine(char *buf, size_t n) {
  char cpu[256] = "unknown CPU", line[512];
  FILE *f = fopen("/proc/cpuinfo", "r");
  while (f && fgets(line, sizeof line, f))
    if (strncmp(line, "model name", 10) == 0) {
      const char *c = strchr(line, ':');
      if (c) snprintf(cpu, sizeof cpu, "%s", c + 2 + (c[1] != ' ' ? -1 : 0));
      cpu[strcspn(cpu, "\n")] = '\0';
      break;
    }
  if (f) fclose(f);
  struct utsname u;
  const long cores = sysconf(_SC_NPROCESSORS_ONLN);
  if (uname(&u) == 0)
    snprintf(buf, n, "%s, %ld cores, %s %s %s", cpu, cores, u.sysname, u.release, u.machine);
  else
    snprintf(buf, n, "%s, %ld cores", cpu, cores);
}

int study_report_timings(const char *dir, const study_result *r, const study_report_info *info) {
  char machine[1024];
  study_report_machine(machine, sizeof machine);
  const long cores = sysconf(_SC_NPROCESSORS_ONLN);
  json_t *st = json_array();
  double doe = 0, sim = 0, sur = 0, opt = 0;
  for (size_t i = 0; i < r->n_states; ++i) {
    const study_state_result *R = &r->st[i];
    doe += R->t_design;
    sim += R->t_simulation;
    sur += R->t_surrogate;
    opt += R->t_optimisation;
    json_array_append_new(st, json_pack("{s:s, s:f, s:f, s:f, s:f}", "state",
                                        rsfd_reference_state_name(R->state), "design_s",
                                        R->t_design,
                                        "simulation_s",
                                        R->t_simulation, "surrogate_s", R->t_surrogate,
                                        "optimisation_s", R->t_optimisation));
  }
  json_t *root = json_pack("{s:s, s:s, s:i, s:I, s:f, s:f, s:f, s:f, s:f, s:f, s:o}", "command",
                           info->command, "machine", machine, "threads", r->settings.threads,
                           "cores", (json_int_t)cores, "study_s", r->t_total, "design_s", doe,
                           "simulation_s", sim,
                           "surrogate_s", sur, "optimisation_s", opt, "command_s",
                           info->wall_seconds, "states", st);
  return dump(root, dir, "timings.json");
}
