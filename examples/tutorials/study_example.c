/* The paper's optimisation study (docs/study.md) from C: the pipeline of
 * examples/study/study.h on the reference model, its results printed, and
 * with REPORT_DIR its report written there by the study library alone
 * (study_report.h, without the figures). `rotorsfd study` runs the same
 * pipeline and writes the same report, figures included.
 *
 *   study_example [DESIGNS (80) [VALIDATION (10) [SEED (1) [THREADS [REPORT_DIR]]]]] */
#define _POSIX_C_SOURCE 200809L /* sysconf */
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "study.h"
#include "study_report.h"

static void print_design(const study_settings *s, const char *what, const double *x) {
  printf("  %s", what);
  for (size_t j = 0; j < s->nv; ++j)
    printf("%s %s %.3g %s", j ? "," : "", s->var[j].symbol, x[j], s->var[j].unit);
  printf("\n");
}

static void print_state(const study_settings *s, const study_state_result *R) {
  printf("%s\n", s->state[R->state].name);
  printf("  %zu of %zu designs simulated (%zu failed)\n", R->n_designs - R->n_failed - R->n_cancelled,
         R->n_designs, R->n_failed);
  if (!R->complete) {
    printf("  not finished\n");
    return;
  }
  for (size_t k = 0; k < s->nout; ++k) {
    const study_surrogate *u = &R->sur[k];
    printf("  surrogate %s: %s kernel, %s output, %s inputs (best of %zu by LOO error %.2f%%); "
           "validation mean %.2f%%, max %.2f%%\n",
           s->out[k].name, study_kernel_name(u->kernel), study_output_name(u->output),
           sfdopt_study_fit_name(u->input_map), u->candidates, 100 * u->loo_mean, 100 * R->val_mean[k],
           100 * R->val_max[k]);
  }
  printf("  %s: %s, %zu surrogate evaluations", R->optimiser, R->termination, R->evaluations);
  if (R->n_front) printf(", %zu designs on the front", R->n_front);
  printf("\n");
  print_design(s, "before:", R->start);
  print_design(s, "after: ", R->optimum);
  if (R->before.status != RSFD_OK || R->after.status != RSFD_OK) {
    printf("  verification failed: %s\n",
           R->before.status != RSFD_OK ? R->before.why : R->after.why);
    return;
  }
  for (size_t k = 0; k < s->nout; ++k)
    printf("  %s: %.4g %s -> %.4g %s (%+.1f%%; surrogate %.4g %s)\n", s->out[k].name,
           R->before.y[k], s->out[k].unit, R->after.y[k], s->out[k].unit,
           100 * (R->after.y[k] - R->before.y[k]) / R->before.y[k], R->after.pred[k],
           s->out[k].unit);
}

int main(int argc, char **argv) {
  static study_settings s;
  study_settings_default(&s);
  const long cores = sysconf(_SC_NPROCESSORS_ONLN);
  s.threads = cores > 0 ? (int)cores : 1;
  if (argc > 1) s.samples = (size_t)atol(argv[1]);
  if (argc > 2) s.validation = (size_t)atol(argv[2]);
  if (argc > 3) s.seed = (uint64_t)atoll(argv[3]);
  if (argc > 4) s.threads = atoi(argv[4]);
  char msg[256];
  if (argc > 6 || study_settings_check(&s, msg, sizeof msg)) {
    if (argc <= 6) fprintf(stderr, "study_example: %s\n", msg);
    fprintf(stderr, "usage: study_example [DESIGNS [VALIDATION [SEED [THREADS [REPORT_DIR]]]]]\n");
    return 2;
  }
  static study_result r;
  const int rc = study_run(&s, &r);
  for (size_t i = 0; i < r.n_states; ++i) print_state(&s, &r.st[i]);
  if (rc != 0) fprintf(stderr, "study_example: %s\n", r.msg);
  const study_report_info info = {"study_example", 0, r.t_total, NULL, 0};
  const int wrc = argc > 5 ? study_report_write(argv[5], &r, &info) : 0;
  study_result_free(&r);
  return rc != 0 || wrc != 0;
}
