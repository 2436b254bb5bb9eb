/* What the figure writers of `rotorsfd simulate --plot` (rotorsfd_plot.c)
 * and of the study report (study_plot.c) share about gnuplot. */
#ifndef ROTORSFD_GNUPLOT_UTIL_H
#define ROTORSFD_GNUPLOT_UTIL_H

#include <stdio.h>

/* Whether `gnuplot` can be run. */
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

#endif /* ROTORSFD_GNUPLOT_UTIL_H */
