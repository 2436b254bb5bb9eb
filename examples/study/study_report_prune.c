/* study_report_prune (study_report.h): what an earlier run left in the
 * report directory and this run did not write. Only the file names the
 * study writes are removed, so a user's own files in --out survive. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "path_util.h"
#include "study_report.h"

#define ERR "rotorsfd study: "

/* The files of a state's folder (study_report_csv.c, study_plot.c). */
enum { N_FIGURES = 5 };
static const char *const FIGURES[N_FIGURES] = {"spectra", "phase", "surrogate", "sensitivity",
                                               "pareto"};
static const char *const RECORDS[] = {"spectrum_before.csv", "timeseries_before.csv",
                                      "spectrum_after.csv", "timeseries_after.csv"};

/* Remove DIR/name unless keep; -1 only for a failure other than "no such file". */
static int drop(const char *dir, const char *name, int keep) {
  char path[4400];
  if (keep) return 0;
  if (path_join(path, sizeof path, dir, name, ERR)) return -1;
  if (unlink(path) != 0 && errno != ENOENT) {
    fprintf(stderr, ERR "cannot remove the stale %s: %s\n", path, strerror(errno));
    return -1;
  }
  return 0;
}

/* The study's files in dir that state R (NULL: a state not in this run)
 * did not write. */
static int prune_state(const char *dir, const study_state_result *R, int drawn) {
  const int done = R && R->complete;
  const int before = done && R->before.status == RSFD_OK, after = done && R->after.status == RSFD_OK;
  const int front = done && R->n_front > 0;
  int rc = 0;
  rc |= drop(dir, "designs.csv", R != NULL);
  rc |= drop(dir, "validation.csv", R != NULL);
  rc |= drop(dir, "optimum.csv", done);
  rc |= drop(dir, "pareto.csv", front);
  for (int j = 0; j < STUDY_NV; ++j) {
    char name[64];
    study_report_sensitivity_file(j, name, sizeof name);
    rc |= drop(dir, name, done);
  }
  for (int k = 0; k < 4; ++k) rc |= drop(dir, RECORDS[k], k < 2 ? before : after);
  for (int k = 0; k < N_FIGURES; ++k) {
    char name[64];
    const int kept = drawn && (strcmp(FIGURES[k], "pareto") != 0 || front);
    snprintf(name, sizeof name, "%s.gp", FIGURES[k]);
    rc |= drop(dir, name, kept);
    snprintf(name, sizeof name, "%s.png", FIGURES[k]);
    rc |= drop(dir, name, kept);
  }
  return rc ? -1 : 0;
}

int study_report_prune(const char *dir, const study_result *r, const int *figures_drawn) {
  int rc = 0;
  for (int st = 0; st < STUDY_MAX_STATES; ++st) { /* the states, by value */
    const char *name = rsfd_reference_state_name((rsfd_reference_state)st);
    const study_state_result *R = NULL;
    int drawn = 0;
    for (size_t i = 0; i < r->n_states; ++i)
      if ((int)r->st[i].state == st) {
        R = &r->st[i];
        drawn = figures_drawn[i];
      }
    char sub[4200];
    if (!name || path_join(sub, sizeof sub, dir, name, ERR)) return -1;
    if (access(sub, F_OK) != 0) continue;
    if (prune_state(sub, R, drawn)) rc = -1;
    if (R || rmdir(sub) == 0 || errno == ENOENT) continue;
    if (errno == ENOTEMPTY || errno == EEXIST)
      fprintf(stderr, ERR "warning: kept %s (not in this run): it holds files the study did "
                      "not write\n", sub);
    else if (errno != ENOTDIR) {
      fprintf(stderr, ERR "cannot remove the stale %s: %s\n", sub, strerror(errno));
      rc = -1;
    }
  }
  return rc;
}
