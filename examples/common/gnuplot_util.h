/* What the figure writers of `rotorsfd simulate --plot` (rotorsfd_plot.c)
 * and of the study report (study_plot.c) share about gnuplot. */
#ifndef ROTORSFD_GNUPLOT_UTIL_H
#define ROTORSFD_GNUPLOT_UTIL_H

#include <stdio.h>

/* Whether `gnuplot` can be run. */
int gnuplot_available(void);
/* The script's terminal: pngcairo when gnuplot has it, else libgd's png. */
void gnuplot_terminal(FILE *f, int width, int height);
/* Run gnuplot on DIR/SCRIPT from DIR and check that DIR/PNG was written and
 * is not empty. The PNG is removed first (a figure left from an earlier run
 * must not pass for this one) and after a failure (a half-drawn multiplot).
 * Messages on stderr start with prefix. 0 or -1. */
int gnuplot_run(const char *dir, const char *script, const char *png, const char *prefix);

#endif /* ROTORSFD_GNUPLOT_UTIL_H */
