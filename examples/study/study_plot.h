/* The gnuplot figures of one state of the study report: spectra, orbits and
 * phase portraits, surrogate vs simulation of each output, sensitivity along
 * each variable, (states of two or more objectives) the Pareto front and
 * (states with infill rounds) the validation errors against the designs,
 * drawn from the state's CSVs and labelled with the model's own names. Each figure's script stays
 * beside its PNG so `cd DIR && gnuplot spectra.gp` redraws it. */
#ifndef ROTORSFD_STUDY_PLOT_H
#define ROTORSFD_STUDY_PLOT_H

#include <signal.h>
#include <stddef.h>

#include "gnuplot_util.h"
#include "study.h"

typedef struct study_plot_info {
  const char *dir;      /* a state's report directory, holding the CSVs below */
  const char *title;    /* e.g. "misalignment, reference model" (plain text, may contain quotes) */
  int has_pareto;       /* pareto.csv exists (two or more objectives) */
  double vc_order;      /* order of the VC line to mark on the spectra; <= 0: none */
  int direction;        /* response direction: 0 x, 1 y */
  long steps_per_rev;   /* samples per revolution of the "after" record (once-per-rev points) */
  /* a stop signal's number as a handler records it: set (non-zero) before a
   * figure, the figures stop there (STUDY_PLOT_STOPPED); NULL: never */
  const volatile sig_atomic_t *stop;
  /* the study, for the names, units and roles of its variables and outputs
   * (the CSVs' columns, study_report.h), and the state's index in it */
  const study_settings *settings;
  size_t state;
  int has_infill;       /* infill.csv exists with two rounds or more */
  long steps_per_rev_before; /* and of the "before" record (each run its own step) */
} study_plot_info;
/* study_plot_state's status when a signal stopped gnuplot (gnuplot_util.h). */
enum { STUDY_PLOT_STOPPED = -2 };
/* Draw the state's figures into info->dir (see below); 0, -1 with a message
 * on stderr, or STUDY_PLOT_STOPPED (the figures after it not drawn). */
int study_plot_state(const study_plot_info *info);
/* The state's figure scripts written into info->dir (each a figure's
 * earlier PNG removed) and their gnuplot jobs appended at jobs[*n] (room for
 * STUDY_PLOT_FIGURES), to be run with gnuplot_run_jobs (all states' at
 * once, several in parallel); 0, or -1 when a script could not be written
 * (the others' jobs are still appended). */
enum { STUDY_PLOT_FIGURES = 6 };
int study_plot_state_scripts(const study_plot_info *info, gnuplot_job *jobs, size_t *n);
/* Whether `gnuplot` can be run. */
int study_plot_have_gnuplot(void);

#endif
