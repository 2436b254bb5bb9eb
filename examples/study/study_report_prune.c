/* study_report_prune (study_report.h): what an earlier run left in the
 * report directory and this run did not write. Only the file names the
 * study writes are removed, so a user's own files in --out survive. A
 * folder is taken for an earlier run's state when it holds a designs.csv
 * (every state's folder does); the states' names are the model's, so the
 * folders are found by looking, not by a list of names. */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "study_findings.h"

#include "path_util.h"
#include "study_report.h"

#define ERR "rotorsfd study: "

/* The files of a state's folder (study_report_csv.c, study_plot.c). */
enum { N_FIGURES = 6 };
static const char *const FIGURES[N_FIGURES] = {"spectra", "phase",  "surrogate", "sensitivity",
                                               "pareto",  "infill"};
static const char *const RECORDS[] = {"spectrum_before.csv", "phase_before.csv",
                                      "timeseries_before.csv", "spectrum_after.csv",
                                      "phase_after.csv", "timeseries_after.csv"};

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

/* Whether name is sensitivity_<var>.csv of a variable of s. */
static int own_sensitivity(const study_settings *s, const char *name) {
  char mine[STUDY_NAME + 32];
  for (size_t j = 0; s && j < s->nv; ++j) {
    study_report_sensitivity_file(s, j, mine, sizeof mine);
    if (strcmp(mine, name) == 0) return 1;
  }
  return 0;
}

/* The sensitivity curves in dir of variables s does not have (an earlier
 * run's, of other variables; all of them when R did not write its own). */
static int drop_sensitivity(const char *dir, const study_settings *s, int done) {
  DIR *d = opendir(dir);
  if (!d) return errno == ENOENT ? 0 : -1;
  int rc = 0;
  const struct dirent *e;
  char name[256][64];
  size_t n = 0;
  while ((e = readdir(d)) != NULL && n < 256) {
    const size_t len = strlen(e->d_name);
    if (len < 64 && len > 16 && strncmp(e->d_name, "sensitivity_", 12) == 0 &&
        strcmp(e->d_name + len - 4, ".csv") == 0)
      memcpy(name[n++], e->d_name, len + 1);
  }
  closedir(d);
  for (size_t i = 0; i < n; ++i) rc |= drop(dir, name[i], done && own_sensitivity(s, name[i]));
  return rc;
}

/* The study's files in dir that state R (NULL: a state not in this run)
 * did not write. */
static int prune_state(const char *dir, const study_settings *s, const study_state_result *R,
                       int drawn) {
  const int done = R && R->complete;
  const int before = done && R->before.status == RSFD_OK, after = done && R->after.status == RSFD_OK;
  const int front = done && study_has_front(s, R);
  const int infill = R && R->n_rounds > 0, rounds = done && R->n_rounds > 1;
  int rc = 0;
  rc |= drop(dir, "designs.csv", R != NULL);
  rc |= drop(dir, "validation.csv", R != NULL);
  rc |= drop(dir, "optimum.csv", done);
  rc |= drop(dir, "pareto.csv", front);
  rc |= drop(dir, "infill.csv", infill);
  rc |= drop_sensitivity(dir, s, done);
  for (int k = 0; k < 6; ++k) /* the whole records only when asked for */
    rc |= drop(dir, RECORDS[k], (k < 3 ? before : after) && (k % 3 != 2 || s->timeseries));
  for (int k = 0; k < N_FIGURES; ++k) {
    char name[64];
    const int kept = drawn && (strcmp(FIGURES[k], "pareto") != 0 || front) &&
                     (strcmp(FIGURES[k], "infill") != 0 || rounds);
    snprintf(name, sizeof name, "%s.gp", FIGURES[k]);
    rc |= drop(dir, name, kept);
    snprintf(name, sizeof name, "%s.png", FIGURES[k]);
    rc |= drop(dir, name, kept);
  }
  return rc ? -1 : 0;
}

/* A folder of dir an earlier run wrote: a directory holding designs.csv. */
static int earlier_state(const char *sub) {
  struct stat sb;
  char csv[4400];
  if (stat(sub, &sb) != 0 || !S_ISDIR(sb.st_mode)) return 0;
  if (snprintf(csv, sizeof csv, "%s/designs.csv", sub) >= (int)sizeof csv) return 0;
  return access(csv, F_OK) == 0;
}

int study_report_prune(const char *dir, const study_result *r, const int *figures_drawn) {
  const study_settings *s = &r->settings;
  int rc = 0;
  for (size_t i = 0; i < r->n_states; ++i) { /* this run's states */
    char sub[4200];
    if (study_report_state_dir(dir, s, r->st[i].state, sub, sizeof sub)) return -1;
    if (access(sub, F_OK) == 0 && prune_state(sub, s, &r->st[i], figures_drawn[i])) rc = -1;
  }
  DIR *d = opendir(dir); /* and the folders of the states it did not run */
  if (!d) {
    fprintf(stderr, ERR "cannot read %s: %s\n", dir, strerror(errno));
    return -1;
  }
  char stale[64][256];
  size_t n = 0;
  const struct dirent *e;
  while ((e = readdir(d)) != NULL && n < 64) {
    if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0 || strlen(e->d_name) >= 256)
      continue;
    int ours = 0;
    for (size_t i = 0; i < r->n_states && !ours; ++i)
      ours = r->st[i].state < s->n_states && strcmp(s->state[r->st[i].state].name, e->d_name) == 0;
    if (!ours) snprintf(stale[n++], sizeof stale[0], "%s", e->d_name);
  }
  closedir(d);
  for (size_t i = 0; i < n; ++i) {
    char sub[4200];
    if (path_join(sub, sizeof sub, dir, stale[i], ERR)) return -1;
    if (!earlier_state(sub)) continue;
    if (prune_state(sub, s, NULL, 0)) rc = -1;
    if (rmdir(sub) == 0 || errno == ENOENT) continue;
    if (errno == ENOTEMPTY || errno == EEXIST)
      fprintf(stderr, ERR "warning: kept %s (not in this run): it holds files the study did "
                      "not write\n", sub);
    else {
      fprintf(stderr, ERR "cannot remove the stale %s: %s\n", sub, strerror(errno));
      rc = -1;
    }
  }
  return rc;
}
