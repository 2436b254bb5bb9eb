/* Benchmark of the study's simulation settings (docs/benchmarks.md): the
 * default study (each simulation's step and record chosen for the harmonic
 * tolerance, docs/simulation.md) against the same study at the paper's fixed
 * settings (256 steps per revolution, 200 + 200 revolutions), on every
 * design both simulate alike: each state's Latin hypercube and validation
 * designs (the seed makes them the same; the infill designs follow the
 * surrogates, so they differ). Prints, as JSON, per state and output the
 * largest relative and absolute deviation of the default's values from the
 * paper settings' and where, the optima of both as the report prints them
 * (3 significant digits, Ka 4) and whether they agree, the right-hand-side
 * evaluations and the wall time of both studies.
 *
 *   bench_study_settings [THREADS] [--no-kriging]   (default: one per core) */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "study.h"

static int run(study_settings *s, double tol, study_result *r) {
  s->harmonic_tol = tol;
  const int rc = study_run(s, r);
  if (rc != 0) fprintf(stderr, "bench_study_settings: %s\n", r->msg);
  return rc;
}

/* The deviation of a from b over the designs both simulated. */
typedef struct dev {
  double rel, abs_at_rel, abs, rel_at_abs, value_at_rel;
  size_t n, where_rel;
} dev;

static void compare(const study_design *a, const study_design *b, size_t n, size_t k, size_t off,
                    dev *d) {
  for (size_t i = 0; i < n; ++i) {
    if (a[i].status != 0 || b[i].status != 0) continue;
    const double x = a[i].y[k], y = b[i].y[k], e = fabs(x - y), rel = y != 0 ? e / fabs(y) : 0;
    d->n++;
    if (rel > d->rel) d->rel = rel, d->abs_at_rel = e, d->where_rel = off + i, d->value_at_rel = y;
    if (e > d->abs) d->abs = e, d->rel_at_abs = rel;
  }
}

static int same_printed(double a, double b, int digits) {
  char x[64], y[64];
  snprintf(x, sizeof x, "%.*g", digits, a);
  snprintf(y, sizeof y, "%.*g", digits, b);
  return strcmp(x, y) == 0;
}

int main(int argc, char **argv) {
  study_settings s;
  study_settings_default(&s);
  const long cores = sysconf(_SC_NPROCESSORS_ONLN);
  s.threads = cores > 0 ? (int)cores : 1;
  for (int i = 1; i < argc; ++i) {
    if (strcmp(argv[i], "--no-kriging") == 0) {
      s.kriging = 0;
      s.infill_budget = 0;
    } else {
      s.threads = atoi(argv[i]);
    }
  }
  char msg[256];
  if (study_settings_check(&s, msg, sizeof msg)) {
    fprintf(stderr, "usage: bench_study_settings [THREADS 1..256] [--no-kriging]\n");
    return 2;
  }
  study_result fast, paper;
  const double t0 = study_now();
  if (run(&s, STUDY_HARMONIC_TOL, &fast)) return 1;
  const double t1 = study_now();
  if (run(&s, 0, &paper)) return 1;
  const double t2 = study_now();
  double rhs[2] = {0, 0}, sim[2] = {0, 0};
  for (size_t i = 0; i < fast.n_states; ++i) rhs[0] += fast.st[i].tally.rhs, sim[0] += fast.st[i].t_simulation;
  for (size_t i = 0; i < paper.n_states; ++i) rhs[1] += paper.st[i].tally.rhs, sim[1] += paper.st[i].t_simulation;
  printf("{\n  \"benchmark\": \"the default study's simulations (harmonic tolerance %g, floor "
         "%g m) against the paper's fixed settings, on every design both simulate\",\n"
         "  \"rotorsfd_version\": \"%s\",\n  \"threads\": %d,\n  \"cores\": %ld,\n"
         "  \"kriging\": %s,\n  \"study_s\": {\"default\": %.3f, \"paper_settings\": %.3f},\n"
         "  \"simulation_s\": {\"default\": %.3f, \"paper_settings\": %.3f},\n"
         "  \"rhs_evaluations\": {\"default\": %.0f, \"paper_settings\": %.0f, \"ratio\": %.2f},\n"
         "  \"states\": [",
         STUDY_HARMONIC_TOL, STUDY_HARMONIC_FLOOR, rsfd_version_string(), s.threads, cores,
         s.kriging ? "true" : "false", t1 - t0, t2 - t1, sim[0], sim[1], rhs[0], rhs[1],
         rhs[0] > 0 ? rhs[1] / rhs[0] : 0.0);
  int all_same = 1;
  for (size_t i = 0; i < fast.n_states && i < paper.n_states; ++i) {
    const study_state_result *A = &fast.st[i], *B = &paper.st[i];
    const size_t na = A->n_designs - A->n_infill, nb = B->n_designs - B->n_infill;
    const size_t n = na < nb ? na : nb;
    printf("%s\n    {\"state\": \"%s\", \"designs\": %zu, \"outputs\": {", i ? "," : "",
           s.state[A->state].name, n + A->n_validation);
    for (size_t k = 0; k < s.nout; ++k) {
      dev d;
      memset(&d, 0, sizeof d);
      compare(A->designs, B->designs, n, k, 0, &d);
      compare(A->validation, B->validation, A->n_validation, k, n, &d);
      printf("%s\n      \"%s\": {\"compared\": %zu, \"max_rel\": %.3g, \"abs_there_m\": %.3g, "
             "\"value_there_m\": %.4g, \"design\": %zu, \"max_abs_m\": %.3g, \"rel_there\": %.3g}",
             k ? "," : "", s.out[k].name, d.n, d.rel, d.abs_at_rel, d.value_at_rel, d.where_rel,
             d.abs, d.rel_at_abs);
    }
    int same = A->complete && B->complete;
    printf("\n    },\n    \"optimum\": {\"default\": [");
    for (size_t j = 0; j < s.nv; ++j) printf("%s%.*g", j ? ", " : "", j == 1 ? 4 : 3, A->optimum[j]);
    printf("], \"paper_settings\": [");
    for (size_t j = 0; j < s.nv; ++j) {
      printf("%s%.*g", j ? ", " : "", j == 1 ? 4 : 3, B->optimum[j]);
      same &= same_printed(A->optimum[j], B->optimum[j], j == 1 ? 4 : 3);
    }
    all_same &= same;
    printf("], \"same_to_printed_digits\": %s},\n", same ? "true" : "false");
    /* the optima simulated (the verification): how far apart they are in what they do */
    printf("    \"verified_at_optimum\": {");
    for (size_t k = 0; k < s.nout; ++k) {
      const double a = A->after.status == 0 ? A->after.y[k] : NAN;
      const double b = B->after.status == 0 ? B->after.y[k] : NAN;
      printf("%s\"%s\": {\"default\": %.4g, \"paper_settings\": %.4g, \"rel\": %.3g}",
             k ? ", " : "", s.out[k].name, a, b, fabs(a - b) / fabs(b));
    }
    printf("},\n");
    printf("    \"infill_designs\": {\"default\": %zu, \"paper_settings\": %zu}}", A->n_infill,
           B->n_infill);
  }
  printf("\n  ],\n  \"optima_same_to_printed_digits\": %s\n}\n", all_same ? "true" : "false");
  study_result_free(&fast);
  study_result_free(&paper);
  return 0;
}
