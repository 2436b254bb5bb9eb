/* Benchmark of the paper's study (examples/study/study.h) on the reference model
 * with its default settings: prints, as JSON, the wall time of the whole
 * study and of its parts (Latin hypercubes, simulations, surrogates,
 * optimisation), in total and per state, and the simulations' right-hand-side
 * evaluations. The report's writing and figures are not included.
 *
 *   bench_study [THREADS] [--paper-settings] [--no-kriging]   (default: one per core)
 *
 * --paper-settings: the paper's fixed 256 steps per revolution and 200 + 200
 * revolutions instead of the step and record from the harmonic tolerance;
 * --no-kriging: RBF surrogates only and no infill (0.1.0's study). */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "study.h"

int main(int argc, char **argv) {
  study_settings s;
  study_settings_default(&s);
  const long cores = sysconf(_SC_NPROCESSORS_ONLN);
  s.threads = cores > 0 ? (int)cores : 1;
  int bad = 0;
  for (int i = 1; i < argc; ++i) {
    if (strcmp(argv[i], "--paper-settings") == 0) {
      s.harmonic_tol = 0;
    } else if (strcmp(argv[i], "--no-kriging") == 0) {
      s.kriging = 0;
      s.infill_budget = 0;
    } else {
      char *end;
      s.threads = (int)strtol(argv[i], &end, 10);
      bad |= *end != '\0';
    }
  }
  char msg[256];
  if (bad || study_settings_check(&s, msg, sizeof msg)) {
    fprintf(stderr, "usage: bench_study [THREADS 1..256] [--paper-settings] [--no-kriging]\n");
    return 2;
  }
  study_result r;
  if (study_run(&s, &r) != 0) {
    fprintf(stderr, "bench_study: %s\n", r.msg);
    study_result_free(&r);
    return 1;
  }
  double doe = 0, sim = 0, sur = 0, opt = 0, rhs = 0;
  size_t runs = 0;
  for (size_t i = 0; i < r.n_states; ++i) {
    doe += r.st[i].t_design;
    sim += r.st[i].t_simulation;
    sur += r.st[i].t_surrogate;
    opt += r.st[i].t_optimisation;
    rhs += r.st[i].tally.rhs;
    runs += r.st[i].n_designs + r.st[i].n_validation + 2;
    for (size_t j = 1; j < r.st[i].n_alt; ++j) { /* the other rules' picks, each once */
      int seen = r.st[i].alt[j].index == r.st[i].alt[0].index;
      for (size_t k = 1; k < j; ++k) seen |= r.st[i].alt[k].index == r.st[i].alt[j].index;
      runs += !seen;
    }
  }
  printf("{\n  \"benchmark\": \"the paper's study, reference model, %s simulations, %s\",\n"
         "  \"rotorsfd_version\": \"%s\",\n  \"threads\": %d,\n  \"cores\": %ld,\n"
         "  \"rhs_evaluations\": %.0f,\n"
         "  \"simulations\": %zu,\n  \"study_s\": %.3f,\n  \"design_s\": %.3f,\n"
         "  \"simulation_s\": %.3f,\n"
         "  \"surrogate_s\": %.3f,\n  \"optimisation_s\": %.3f,\n"
         "  \"simulation_s_per_run_and_thread\": %.4f,\n  \"states\": [",
         s.harmonic_tol > 0 ? "the default (harmonic tolerance)" : "the paper's fixed",
         s.kriging ? "RBF and kriging surrogates with infill" : "RBF surrogates, no infill",
         rsfd_version_string(), s.threads, cores, rhs, runs, r.t_total, doe, sim, sur, opt,
         sim * s.threads / (double)runs);
  for (size_t i = 0; i < r.n_states; ++i)
    printf("%s\n    {\"state\": \"%s\", \"design_s\": %.3f, \"simulation_s\": %.3f, "
           "\"surrogate_s\": %.3f, \"optimisation_s\": %.3f}",
           i ? "," : "", rsfd_reference_state_name((rsfd_reference_state)r.st[i].state),
           r.st[i].t_design,
           r.st[i].t_simulation, r.st[i].t_surrogate, r.st[i].t_optimisation);
  printf("\n  ]\n}\n");
  study_result_free(&r);
  return 0;
}
