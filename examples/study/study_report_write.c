/* study_report_write: the study's report directory (study_report.h), every
 * part in order, and whether the study finished. */
#include <signal.h>
#include <stdio.h>
#include <string.h>

#include "path_util.h"
#include "study_findings.h"
#include "study_plot.h"
#include "study_report.h"

#define ERR "rotorsfd study: "

/* " by SIGTERM", or "" when the signal is not known */
static const char *by_signal(const study_report_info *info) {
  const int sig = info && info->signal ? (int)*info->signal : 0;
  return sig == SIGINT ? " by SIGINT" : sig == SIGTERM ? " by SIGTERM" : sig == SIGHUP ? " by SIGHUP" : "";
}

int study_report_complete(const study_result *r, const study_report_info *info, char *buf,
                          size_t n) {
  if (r->msg[0]) {
    snprintf(buf, n, "the study ended with an error: %s", r->msg);
    return 0;
  }
  if (r->stopped || r->n_states < r->settings.n_states) {
    snprintf(buf, n, "the study was stopped%s before it finished", by_signal(info));
    return 0;
  }
  for (size_t i = 0; i < r->n_states; ++i)
    if (!r->st[i].complete) {
      snprintf(buf, n, "the state %s did not finish",
               r->st[i].state < r->settings.n_states ? r->settings.state[r->st[i].state].name
                                                      : "?");
      return 0;
    }
  if (info && info->figures_stopped) {
    snprintf(buf, n, "the figures were stopped%s before all were drawn", by_signal(info));
    return 0;
  }
  if (n) buf[0] = '\0';
  return 1;
}

int study_report_write(const char *dir, const study_result *r, const study_report_info *info) {
  int drawn[STUDY_MAX_STATES] = {0};
  study_report_info in = *info;
  in.figures_stopped = 0;
  if (path_make_dir(dir, "the report directory", ERR) || study_report_csv(dir, r)) return -1;
  int rc = 0;
  /* every state's scripts first, then all their figures drawn together on
   * the study's threads (a gnuplot each) */
  char sub[STUDY_MAX_STATES][4200];
  gnuplot_job jobs[STUDY_MAX_STATES * STUDY_PLOT_FIGURES];
  size_t nj = 0;
  for (size_t i = 0; in.plots && i < r->n_states; ++i) {
    const study_state_result *R = &r->st[i];
    if (!R->complete || R->before.status != RSFD_OK || R->after.status != RSFD_OK) continue;
    char title[256];
    if (study_report_state_dir(dir, &r->settings, R->state, sub[i], sizeof sub[i])) return -1;
    snprintf(title, sizeof title, "%s, %s", r->settings.state[R->state].name,
             r->settings.model_label ? r->settings.model_label : "the model");
    const study_plot_info pi = {sub[i],
                                title,
                                study_has_front(&r->settings, R),
                                R->after_rec.vc_order,
                                R->after_rec.direction,
                                R->after_rec.steps_per_rev,
                                in.signal,
                                &r->settings,
                                R->state,
                                R->n_rounds > 1,
                                R->before_rec.steps_per_rev};
    if (study_plot_state_scripts(&pi, jobs, &nj) != 0) rc = -1;
    drawn[i] = 1; /* a failed figure removed its PNG; the others stand */
  }
  if (nj && !(in.signal && *in.signal)) {
    const int pr = gnuplot_run_jobs(jobs, nj, r->settings.threads, ERR);
    if (pr == GNUPLOT_STOPPED) in.figures_stopped = 1;
    else if (pr != 0) rc = -1; /* report.md is still written */
  } else if (nj) {
    in.figures_stopped = 1;
  }
  if (in.figures_stopped)
    for (size_t i = 0; i < r->n_states; ++i) drawn[i] = 0;
  /* after the figures: whether they were all drawn belongs to "complete" */
  if (study_report_json(dir, r, &in) || study_report_timings(dir, r, &in) ||
      study_report_markdown(dir, r, &in) || study_report_prune(dir, r, drawn))
    return -1;
  return rc ? rc : in.figures_stopped ? STUDY_REPORT_STOPPED : 0;
}
