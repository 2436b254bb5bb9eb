/* What the figure writers of `rotorsfd simulate --plot` (rotorsfd_plot.c)
 * and of the study report (study_plot.c) share about gnuplot. */
#ifndef ROTORSFD_GNUPLOT_UTIL_H
#define ROTORSFD_GNUPLOT_UTIL_H

#include <stdio.h>

/* Whether `gnuplot` can be run. */
int gnuplot_available(void);
/* The script's terminal: pngcairo when gnuplot has it, else libgd's png. */
void gnuplot_terminal(FILE *f, int width, int height);

#endif /* ROTORSFD_GNUPLOT_UTIL_H */
