/* What the figure writers of `rotorsfd simulate --plot` (rotorsfd_plot.c)
 * and of the study report (study_plot.c) share about gnuplot. */
#ifndef ROTORSFD_GNUPLOT_UTIL_H
#define ROTORSFD_GNUPLOT_UTIL_H

#include <stddef.h>
#include <stdio.h>

/* Whether `gnuplot` can be run (found out once per process). */
int gnuplot_available(void);
/* The script's terminal: pngcairo when gnuplot has it, else libgd's png. */
void gnuplot_terminal(FILE *f, int width, int height);
/* The script's output: PNG, unless the variable rsfd_png names another file
 * (gnuplot_run sets it to a temporary name; a user's `gnuplot NAME.gp`
 * writes PNG itself). */
void gnuplot_output(FILE *f, const char *png);

/* gnuplot_run's status when SIGINT, SIGTERM or SIGHUP arrived. */
enum { GNUPLOT_STOPPED = -2 };
/* Run gnuplot on DIR/SCRIPT from DIR and rename the PNG it wrote (under a
 * temporary name, atomic_file.h) to DIR/PNG once it is complete and not
 * empty. gnuplot runs in its own process group and dies with this process
 * (PR_SET_PDEATHSIG on Linux); SIGINT, SIGTERM and SIGHUP while it runs
 * (those not ignored) kill it, remove the half-drawn PNG and are then passed
 * on to the handlers (or default actions) that were in place. An earlier DIR/PNG is
 * removed first (a figure left from an earlier run must not pass for this
 * one). Messages on stderr start with prefix. 0, -1, or GNUPLOT_STOPPED
 * (when a handler returns). */
int gnuplot_run(const char *dir, const char *script, const char *png, const char *prefix);

/* Several figures at once: each job as gnuplot_run does it, up to parallel
 * gnuplots at a time (at most GNUPLOT_MAX_PARALLEL), each job's status in
 * its rc (0, -1, GNUPLOT_STOPPED; GNUPLOT_NOT_RUN for one never started).
 * A job that cannot be started fails alone. Only its own children are
 * waited for (polled every millisecond). A stop signal kills them all and
 * starts no more. 0 when every job drew, -1 when one failed,
 * GNUPLOT_STOPPED (when a handler returns). */
enum { GNUPLOT_MAX_PARALLEL = 64, GNUPLOT_NOT_RUN = -3 };
typedef struct gnuplot_job {
  const char *dir, *script, *png;
  int rc;
} gnuplot_job;
int gnuplot_run_jobs(gnuplot_job *jobs, size_t n, int parallel, const char *prefix);

#endif /* ROTORSFD_GNUPLOT_UTIL_H */
