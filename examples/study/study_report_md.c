/* report.md: the study's report, readable on its own (study_report.h). */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "atomic_file.h"
#include "study_findings.h"
#include "study_paper.h"
#include "study_report.h"
#include "study_vars.h"

static const char *const H[STUDY_NH] = {"1X", "2X", "3X"};

/* A percentage cell, "–" for none. */
static void pct(FILE *f, double v, int sign) {
  if (!isfinite(v)) fputs(" – |", f);
  else fprintf(f, sign ? " %+.1f%% |" : " %.2f%% |", v);
}

/* The mark of a validation error above the paper's bound, and its legend. */
#define ABOVE " †"
#define ABOVE_LEGEND "† above the 10% the paper asks of its surrogates' errors.\n"

/* A validation error (relative), marked if above the paper's bound. */
static void err_cell(FILE *f, double e) {
  if (!isfinite(e)) fputs(" – |", f);
  else fprintf(f, " %.2f%%%s |", 100 * e, e > study_paper_error_bound ? ABOVE : "");
}

/* " ours% / paper% |", a dash for what is not there; ours marked if above
 * the paper's bound. */
static void pair_cell(FILE *f, double ours, double paper) {
  if (isfinite(ours))
    fprintf(f, " %.2f%%%s / ", ours, ours > 100 * study_paper_error_bound ? ABOVE : "");
  else fputs(" – / ", f);
  if (isfinite(paper)) fprintf(f, "%.2f%% |", paper);
  else fputs("– |", f);
}

/* "VAR1 a UNIT1, VAR2 b UNIT2, VAR3 c UNIT3" of three values per variable
 * (the format fmt is one variable's, e.g. "%s %g %s"). */
static void var_list(FILE *f, const char *fmt, const double x[STUDY_NV]) {
  for (int j = 0; j < STUDY_NV; ++j) {
    if (j) fputs(", ", f);
    fprintf(f, fmt, study_vars[j].symbol_md, x[j], study_vars[j].unit_md);
  }
}

/* The design columns' headers: " CS (m) | Ka (N/m) | μs (Pa·s) |". */
static void design_headers(FILE *f) {
  for (int j = 0; j < STUDY_NV; ++j)
    fprintf(f, " %s (%s) |", study_vars[j].symbol_md, study_vars[j].unit_md);
}

static void design_cells(FILE *f, const double x[STUDY_NV]) {
  fprintf(f, " %.3g | %.4g | %.3g |", x[0], x[1], x[2]);
}

/* Harmonic k's cells: ours before -> after, our change, the paper's. */
static void change_cells(FILE *f, const study_state_result *R, const study_paper_state *p,
                         int k) {
  fprintf(f, " %.4g → %.4g |", R->before.amp[k], R->after.amp[k]);
  pct(f, 100 * (R->after.amp[k] - R->before.amp[k]) / R->before.amp[k], 1);
  if (p && isfinite(p->before[k]))
    fprintf(f, " %.4g → %.4g |", p->before[k], p->after[k]);
  else
    fputs(" – (not optimised) |", f);
  pct(f, p ? p->change[k] : NAN, 1);
}

/* The rule of --choice, in words. */
static const char *choice_text(study_choice c) {
  switch (c) {
  case STUDY_CHOICE_IDEAL: return "the design nearest the ideal point";
  case STUDY_CHOICE_IMPROVE:
    return "the design nearest the ideal point among those predicted no worse than the start";
  case STUDY_CHOICE_MIN_1X: return "the design of least 1X";
  case STUDY_CHOICE_MIN_2X: return "the design of least 2X";
  case STUDY_CHOICE_MIN_3X: return "the design of least 3X";
  }
  return "?";
}

/* The simulation run, from the first record there is. */
static const study_record *first_record(const study_result *r) {
  for (size_t i = 0; i < r->n_states; ++i)
    if (r->st[i].after_rec.n) return &r->st[i].after_rec;
    else if (r->st[i].before_rec.n) return &r->st[i].before_rec;
  return NULL;
}

/* The opening paragraph: the method, as these settings ran it. */
static void method_md(FILE *f, const study_result *r) {
  const study_settings *s = &r->settings;
  const study_record *rec = first_record(r);
  int normal = 0, faulted = 0;
  for (size_t i = 0; i < s->n_states; ++i) {
    if (s->states[i] == RSFD_STATE_NORMAL) normal = 1;
    else faulted = 1;
  }
  fputs("The damper design (", f);
  for (int j = 0; j < STUDY_NV; ++j)
    fprintf(f, "%s%s %s", j ? ", " : "", study_vars[j].what, study_vars[j].symbol_md);
  fprintf(f, ") of the rotor–ball bearing–squeeze film damper system of Appl. Sci. 2019, 9, 3628 "
             "(%s), optimised against its 1X, 2X and 3X vibration amplitudes in %zu fault "
             "state%s (docs/study.md). For each state: an optimal (maximin) Latin hypercube of "
             "designs; one RK4 simulation per design",
          s->model_label, s->n_states, s->n_states == 1 ? "" : "s");
  if (rec)
    fprintf(f, " (%s, %c, %ld + %ld revolutions, %ld steps per revolution)", rec->station,
            rec->direction ? 'y' : 'x', rec->transient_revs, rec->record_revs, rec->steps_per_rev);
  fprintf(f, "; an RBF surrogate of each amplitude, its kernel, fitted quantity (ln A, A, or the "
             "phasor's real and imaginary parts) and input map (ln x or x) chosen by "
             "leave-one-out error; validation on a second hypercube; ");
  if (normal) fprintf(f, "SQP on the surrogate's 1X (normal state, from the start design and from "
                         "the best training design)%s", faulted ? " or " : "");
  if (faulted) fprintf(f, "NSGA-II on (1X, 2X, 3X) with %s taken from the front",
                       choice_text(s->choice));
  fprintf(f, "; the start design and the optimum simulated again. %s%s\n\n",
          s->n_states < 2 ? "" : s->chain ? "The states are chained as in the paper: each "
                                            "starts from the previous state's optimum."
                                          : "Each state starts from the same start design "
                                            "(not chained).",
          r->stopped ? " **This study was stopped before the end: the report keeps what was "
                       "done.**"
                     : "");
}

static void settings_md(FILE *f, const study_result *r, const study_report_info *info) {
  const study_settings *s = &r->settings;
  static const char *const TRI[3] = {"auto (leave-one-out)", "linear", "log"};
  fprintf(f, "## Settings\n\n| setting | value |\n|---|---|\n");
  const char *kin = study_report_coupling(s);
  fprintf(f, "| model | %s; gear coupling: %s%s |\n| states | ", s->model_label, kin,
          strcmp(kin, "sleeve") == 0       ? " (the floating sleeve, docs/model.md rev 3)"
          : strcmp(kin, "projection") == 0 ? " (the isotropic spring of rev 2, docs/model.md)"
                                           : "");
  for (size_t i = 0; i < s->n_states; ++i)
    fprintf(f, "%s%s", i ? ", " : "", rsfd_reference_state_name(s->states[i]));
  fprintf(f, "%s |\n", s->chain ? " (chained: each starts from the previous optimum)" : "");
  fputs("| start design | ", f);
  var_list(f, "%s %g %s", s->start);
  fputs(" |\n", f);
  fprintf(f, "| designs | %zu training + %zu validation per state, maximin Latin hypercubes "
             "(seeds %llu and %llu) |\n",
          s->samples, s->validation, (unsigned long long)s->seed,
          (unsigned long long)s->seed + 1000);
  fputs("| ranges |", f);
  for (int j = 0; j < STUDY_NV; ++j)
    fprintf(f, "%s %s %g–%g %s", j ? "," : "", study_vars[j].symbol_md, s->lo[j], s->hi[j],
            study_vars[j].unit_md);
  fputs(" |\n| layout |", f);
  for (int j = 0; j < STUDY_NV; ++j)
    fprintf(f, "%s %s %s", j ? "," : "", study_vars[j].symbol_md, s->lhs_log[j] ? "log" : "linear");
  fputs(" |\n", f);
  fprintf(f, "| surrogate | kernel %s, output %s, inputs %s |\n",
          s->kernel == STUDY_AUTO ? "auto (leave-one-out)" : study_kernel_name(s->kernel),
          s->output_transform == STUDY_AUTO ? TRI[0] : study_output_name(s->output_transform),
          TRI[s->input_map + 1]);
  fprintf(f, "| NSGA-II | population %zu, %zu generations, pc %g, ηc %g, ηm %g |\n", s->population,
          s->generations, s->crossover_prob, s->eta_c, s->eta_m);
  fprintf(f, "| choice from the front | %s, weights %g, %g, %g |\n", study_choice_name(s->choice),
          s->weights[0], s->weights[1], s->weights[2]);
  /* as run: -1 in the settings stands for the simulation's defaults */
  const study_record *rec = first_record(r);
  if (rec)
    fprintf(f, "| simulation | RK4, %ld steps/rev, %ld + %ld revolutions |\n", rec->steps_per_rev,
            rec->transient_revs, rec->record_revs);
  char machine[1024];
  study_report_machine(machine, sizeof machine);
  fprintf(f, "| command | `%s` |\n| machine | %s |\n| wall time | %.1f s on %d threads "
             "(timings.json) |\n\n",
          info->command, machine, info->wall_seconds, s->threads);
}

/* How far each harmonic moves across the designs that were simulated. */
static void span_md(FILE *f, const study_state_result *R) {
  fputs("Across them", f);
  for (int k = 0; k < STUDY_NH; ++k) {
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < R->n_designs; ++i)
      if (R->designs[i].status == RSFD_OK) {
        lo = fmin(lo, R->designs[i].amp[k]);
        hi = fmax(hi, R->designs[i].amp[k]);
      }
    if (!(lo <= hi)) {
      fputs(" nothing was simulated.\n", f);
      return;
    }
    fprintf(f, "%s %s spans %.3g to %.3g m (a factor %.3g)", k ? (k == 2 ? " and" : ",") : "",
            H[k], lo, hi, hi / lo);
  }
  fputs(".\n", f);
}

/* Whether a validation error of R is above the paper's bound. */
static int any_above(const study_state_result *R) {
  for (int k = 0; k < STUDY_NH; ++k)
    if (study_error_above_bound(R->val_mean[k], R->val_max[k]) == 1) return 1;
  return 0;
}

/* The warning of a verified optimum that makes an optimised harmonic worse. */
static void warning_md(FILE *f, const study_state_result *R, int with_state) {
  char w[1024];
  if (!study_worse_warning(R, w, sizeof w)) return;
  if (with_state) fprintf(f, "- **Warning (%s):** %s.\n", rsfd_reference_state_name(R->state), w);
  else fprintf(f, "\n**Warning:** %s.\n", w);
}

static void state_md(FILE *f, const study_result *r, const study_state_result *R) {
  const char *name = rsfd_reference_state_name(R->state);
  const study_paper_state *p = study_paper(R->state);
  fprintf(f, "## %s\n\n", name);
  fprintf(f, "%zu designs simulated, %zu failed, %zu not run (the Latin hypercube's minimum "
             "distance in the unit cube: %.3f).\n",
          R->n_designs - R->n_failed - R->n_cancelled, R->n_failed, R->n_cancelled,
          R->lhs_min_distance);
  for (size_t i = 0; i < R->n_designs; ++i)
    if (R->designs[i].status != RSFD_OK && R->designs[i].status != RSFD_ECANCELLED)
      fprintf(f, "- design %zu (%g %s, %g %s, %g %s) failed: %s\n", i, R->designs[i].x[0],
              study_vars[0].unit_md, R->designs[i].x[1], study_vars[1].unit_md,
              R->designs[i].x[2], study_vars[2].unit_md, R->designs[i].why);
  span_md(f, R);
  fputc('\n', f);
  if (!R->complete) {
    fprintf(f, "This state was not finished%s.\n\n", r->stopped ? " (the study was stopped)" : "");
    return;
  }
  fprintf(f, "**Surrogates** (each chosen by leave-one-out error among %zu candidates) and their "
             "errors on %zu validation designs (%zu failed):\n\n",
          R->sur[0].candidates, R->n_validation, R->n_validation_failed);
  fprintf(f, "| output | kernel | fitted | inputs | LOO mean | validation mean | validation max | "
             "where the max is (m) | paper mean | paper max |\n"
             "|---|---|---|---|---|---|---|---|---|---|\n");
  for (int k = 0; k < STUDY_NH; ++k) {
    const study_surrogate *u = &R->sur[k];
    fprintf(f, "| %s | %s | %s | %s |", H[k], study_kernel_name(u->kernel),
            u->output == STUDY_LOG ? "ln A" : u->output == STUDY_PHASOR ? "phasor (Re, Im)" : "A",
            u->input_log ? "ln x" : "x");
    pct(f, 100 * u->loo_mean, 0);
    err_cell(f, R->val_mean[k]);
    err_cell(f, R->val_max[k]);
    if (isfinite(R->val_worst[k])) fprintf(f, " %.3g |", R->val_worst[k]);
    else fputs(" – |", f);
    pct(f, p ? p->err_mean[k] : NAN, 0);
    pct(f, p ? p->err_max[k] : NAN, 0);
    fputc('\n', f);
  }
  if (any_above(R)) fputs("\n" ABOVE_LEGEND, f);
  fprintf(f, "\n**Optimisation**: %s on the surrogate (%s; %zu surrogate evaluations)",
          R->optimiser, R->termination, R->evaluations);
  if (R->n_front)
    fprintf(f, "; %zu designs on the first front, design %zu chosen (%s)", R->n_front, R->chosen,
            study_choice_name(r->settings.choice));
  fputs(".\n\n| design |", f);
  design_headers(f);
  fputs("\n|---|---|---|---|\n| start |", f);
  design_cells(f, R->start);
  fprintf(f, "\n| optimum (ours) |");
  design_cells(f, R->optimum);
  if (p) {
    fprintf(f, "\n| optimum (paper) |");
    design_cells(f, p->optimum);
  }
  fprintf(f, "\n\n**Verification** by simulation (%s %c, single-sided peak amplitudes):\n\n",
          R->after_rec.n ? R->after_rec.station : "the response station",
          R->after_rec.direction ? 'y' : 'x');
  if (R->before.status != RSFD_OK || R->after.status != RSFD_OK) {
    fprintf(f, "The verification failed: %s\n\n",
            R->before.status != RSFD_OK ? R->before.why : R->after.why);
    return;
  }
  fprintf(f, "| harmonic | before → after (m) | change | paper: before → after | paper: change "
             "| surrogate at the optimum (m) |\n|---|---|---|---|---|---|\n");
  for (int k = 0; k < STUDY_NH; ++k) {
    fprintf(f, "| %s |", H[k]);
    change_cells(f, R, p, k);
    fprintf(f, " %.4g |\n", R->optimum_pred[k]);
  }
  if (R->n_alt) {
    fputs("\nWhat each rule takes from the front, simulated (the first is the one verified above):"
          "\n\n| rule |", f);
    design_headers(f);
    fputs(" 1X (m) | 2X (m) | 3X (m) |\n|---|---|---|---|---|---|---|\n", f);
    for (size_t i = 0; i < R->n_alt; ++i) {
      const study_design *d = &R->alt[i].d;
      fprintf(f, "| %s |", study_choice_name(R->alt[i].choice));
      design_cells(f, d->x);
      for (int k = 0; k < STUDY_NH; ++k) {
        if (d->status != RSFD_OK) {
          fputs(" failed |", f);
          continue;
        }
        fprintf(f, " %.4g (%+.1f%%) |", d->amp[k],
                100 * (d->amp[k] - R->before.amp[k]) / R->before.amp[k]);
      }
      fputc('\n', f);
    }
  }
  warning_md(f, R, 0);
  fprintf(f, "\nLargest damper eccentricity ratio: before %.3f / %.3f, after %.3f / %.3f "
             "(sfd1 / sfd2).\n\n",
          R->before_rec.max_eps[0], R->before_rec.max_eps[1], R->after_rec.max_eps[0],
          R->after_rec.max_eps[1]);
  if (r->settings.n_states && R->before_rec.n) {
    fprintf(f, "![spectra](%s/spectra.png)\n![phase](%s/phase.png)\n", name, name);
    fprintf(f, "![surrogate](%s/surrogate.png)\n![sensitivity](%s/sensitivity.png)\n", name, name);
    if (R->n_front) fprintf(f, "![pareto](%s/pareto.png)\n", name);
    fputc('\n', f);
  }
}

static int verified(const study_state_result *R) {
  return R->complete && R->before.status == RSFD_OK && R->after.status == RSFD_OK;
}

/* The paper's three result tables (its Tables 4-7, docs/study.md), ours beside them: the changes, the optimum
 * designs, the surrogate errors. */
static void summary_md(FILE *f, const study_result *r) {
  fprintf(f, "## Summary beside the paper\n\n"
             "The paper's amplitudes carry no unit: compare the changes.\n\n"
             "| state | quantity | ours: before → after (m) | ours: change | paper: before → after "
             "| paper: change |\n|---|---|---|---|---|---|\n");
  for (size_t i = 0; i < r->n_states; ++i) {
    const study_state_result *R = &r->st[i];
    const study_paper_state *p = study_paper(R->state);
    if (!verified(R)) continue;
    for (int k = 0; k < STUDY_NH; ++k) {
      fprintf(f, "| %s | %s |", rsfd_reference_state_name(R->state), H[k]);
      change_cells(f, R, p, k);
      fputc('\n', f);
    }
  }
  int warned = 0;
  for (size_t i = 0; i < r->n_states; ++i)
    if (study_worse_harmonics(&r->st[i])) {
      fputs(warned++ ? "" : "\n", f);
      warning_md(f, &r->st[i], 1);
    }
  fputs("\n| state |", f);
  for (int j = 0; j < STUDY_NV; ++j)
    fprintf(f, " %s%s (%s) ours / paper |", j ? "" : "optimum ", study_vars[j].symbol_md,
            study_vars[j].unit_md);
  fprintf(f, "\n|---|---|---|---|\n| before optimisation | %.3g / %.3g | %.4g / %.4g | %.3g / %.3g |\n",
          r->settings.start[0], study_paper_initial[0], r->settings.start[1],
          study_paper_initial[1], r->settings.start[2], study_paper_initial[2]);
  for (size_t i = 0; i < r->n_states; ++i) {
    const study_state_result *R = &r->st[i];
    const study_paper_state *p = study_paper(R->state);
    if (!R->complete || !p) continue;
    fprintf(f, "| %s |", rsfd_reference_state_name(R->state));
    for (int j = 0; j < STUDY_NV; ++j)
      fprintf(f, j == 1 ? " %.4g / %.4g |" : " %.3g / %.3g |", R->optimum[j], p->optimum[j]);
    fputc('\n', f);
  }
  fprintf(f, "\n| state | output | surrogate mean error ours / paper | max error ours / paper "
             "|\n|---|---|---|---|\n");
  int above = 0;
  for (size_t i = 0; i < r->n_states; ++i) {
    const study_state_result *R = &r->st[i];
    const study_paper_state *p = study_paper(R->state);
    if (!R->complete) continue;
    for (int k = 0; k < STUDY_NH; ++k) {
      fprintf(f, "| %s | %s |", rsfd_reference_state_name(R->state), H[k]);
      pair_cell(f, 100 * R->val_mean[k], p ? p->err_mean[k] : NAN);
      pair_cell(f, 100 * R->val_max[k], p ? p->err_max[k] : NAN);
      fputc('\n', f);
      above |= study_error_above_bound(R->val_mean[k], R->val_max[k]) == 1;
    }
  }
  if (above) fputs("\n" ABOVE_LEGEND, f);
  fputc('\n', f);
}

/* Which variables of our optimum lie within 10% of their range of the paper's. */
static void agreement(FILE *f, const study_result *r) {
  for (size_t i = 0; i < r->n_states; ++i) {
    const study_state_result *R = &r->st[i];
    const study_paper_state *p = study_paper(R->state);
    if (!R->complete || !p) continue;
    char yes[64] = "", no[64] = "";
    for (int j = 0; j < STUDY_NV; ++j) {
      const int agree =
          fabs(R->optimum[j] - p->optimum[j]) <= 0.1 * (r->settings.hi[j] - r->settings.lo[j]);
      char *list = agree ? yes : no;
      if (list[0]) strncat(list, ", ", 63 - strlen(list));
      strncat(list, study_vars[j].symbol_md, 63 - strlen(list));
    }
    fprintf(f, "- %s: %s%s%s%s%s.\n", rsfd_reference_state_name(R->state), yes[0] ? yes : "",
            yes[0] ? " as the paper's (within 10% of its range)" : "",
            yes[0] && no[0] ? "; " : "", no[0] ? no : "", no[0] ? " away from the paper's" : "");
  }
}

/* The paper's qualitative findings beside ours, each judged by the rule
 * listed under the table (study_findings.h). */
static void findings_md(FILE *f, const study_result *r) {
  study_finding *fd = malloc(sizeof *fd * STUDY_MAX_FINDINGS);
  if (!fd) {
    fputs("## The paper's findings beside ours\n\n(out of memory: not measured)\n\n", f);
    return;
  }
  const size_t n = study_findings(r, fd, STUDY_MAX_FINDINGS);
  size_t tally[3] = {0, 0, 0};
  for (size_t i = 0; i < n; ++i) ++tally[fd[i].verdict];
  fprintf(f, "## The paper's findings beside ours\n\n"
             "Each qualitative finding of the paper (Sections 3.2–3.5 and its conclusions), what "
             "our model gives, measured, and a verdict computed from those numbers by the rule "
             "listed under the table (docs/study.md): %zu agree, %zu differ, %zu not comparable. "
             "Spectra and shapes are the response station's at each state's start design, as the "
             "paper's Figs. 6, 10 and 14; a fault's effect is measured at one design simulated in "
             "both states (%s).\n\n"
             "| # | the paper | ours | verdict |\n|---|---|---|---|\n",
          tally[STUDY_AGREE], tally[STUDY_DIFFER], tally[STUDY_NOT_COMPARABLE],
          r->settings.chain ? "chained, one state's optimum is the next one's start"
                            : "not chained, every state's start design is the same");
  for (size_t i = 0; i < n; ++i)
    fprintf(f, "| %zu | %s | %s | %s |\n", i + 1, fd[i].paper, fd[i].ours[0] ? fd[i].ours : "–",
            fd[i].verdict == STUDY_DIFFER ? "**differ**" : study_verdict_name(fd[i].verdict));
  fputs("\nThe rules:\n\n", f);
  for (size_t i = 0, first = 0; i < n; ++i) /* rows of one rule refer to its first */
    if (i && strcmp(fd[i].rule, fd[first].rule) == 0) fprintf(f, "%zu. As %zu.\n", i + 1, first + 1);
    else fprintf(f, "%zu. %s.\n", i + 1, fd[first = i].rule);
  if (tally[STUDY_DIFFER] + tally[STUDY_NOT_COMPARABLE]) {
    fputs("\nWhere we differ or cannot compare, and why:\n\n", f);
    for (size_t i = 0; i < n; ++i)
      if (fd[i].verdict != STUDY_AGREE && fd[i].why[0])
        fprintf(f, "- %zu (%s): %s\n", i + 1, study_verdict_name(fd[i].verdict), fd[i].why);
  }
  fputc('\n', f);
  free(fd);
}

int study_report_markdown(const char *dir, const study_result *r, const study_report_info *info) {
  atomic_file af;
  if (atomic_file_open(&af, dir, "report.md", "rotorsfd study: ")) return -1;
  FILE *f = af.f;
  fprintf(f, "# The paper's optimisation study, reproduced by rotorsfd %s\n\n",
          rsfd_version_string());
  char why[1024];
  if (!study_report_complete(r, info, why, sizeof why))
    fprintf(f, "**This report is incomplete:** %s; it keeps what was done "
               "(report.json: `\"complete\": false`).\n\n", why);
  method_md(f, r);
  settings_md(f, r, info);
  summary_md(f, r);
  fprintf(f, "### Why the numbers differ from the paper's\n\n"
             "The paper's amplitudes carry no unit and its model leaves gaps (bearing and shaft "
             "data, the fault forces' parameters, the measured station) that "
             "the project's reading of it fills with stated assumptions (docs/model.md marks each); "
             "our model is that reading, "
             "not tuned to the paper's numbers. So the changes (%%) are compared, and they can "
             "differ because the two models respond to the damper design differently: each "
             "state's section below gives how far 1X, 2X and 3X move across its designs. A "
             "harmonic that is tiny at the start design (orders of magnitude below 1X) "
             "can change by a large percentage while changing little in metres: read the "
             "absolute amplitudes beside the percentages. The paper does not say how it picked "
             "its design from the Pareto front; this study took %s (option --choice), and the "
             "rules table of each faulted state shows what the others take. Where the optima "
             "agree:\n\n",
          choice_text(r->settings.choice));
  agreement(f, r);
  fputc('\n', f);
  findings_md(f, r);
  for (size_t i = 0; i < r->n_states; ++i) state_md(f, r, &r->st[i]);
  fprintf(f, "## Files\n\n`report.json` holds every number (the same bytes for the same seed and "
             "settings, on any number of threads); `timings.json` the wall times and the machine; "
             "each state's directory the designs, validation, front, sensitivity curves, "
             "spectra and time series as CSV, and the figures with their gnuplot scripts.\n");
  return atomic_file_commit(&af);
}
