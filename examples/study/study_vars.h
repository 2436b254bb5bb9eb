/* The study's three design variables, CS, Ka and mu_s: one row each, in the
 * order of every design x[STUDY_NV] of the study, with every name the
 * options, the report's files and its figures give them, their units and
 * default ranges; the one map between designs and the unit cube; and the one
 * conversion to the library's rsfd_reference_design. */
#ifndef ROTORSFD_STUDY_VARS_H
#define ROTORSFD_STUDY_VARS_H

#include "study.h"

typedef struct study_var {
  const char *name;       /* options and file names: "cs" (--cs-range, --log cs, sensitivity_cs.csv) */
  const char *symbol;     /* plain text: "CS" */
  const char *symbol_md;  /* report.md: "CS", "μs" */
  const char *unit;       /* plain text: "m", "Pa s" */
  const char *unit_md;    /* report.md: "m", "Pa·s" */
  const char *key;        /* JSON key and CSV column, the unit in it: "cs_m" */
  const char *what;       /* "oil film gap" */
  const char *plot_what;  /* a figure's title: "clearance C_S" */
  const char *plot_label; /* a figure's axis, scaled: "C_S (µm)" */
  double plot_scale;      /* the axis's unit per SI unit: 1e6 for µm */
  double lo, hi;          /* the default range (docs/model.md, the paper's Table 2) */
} study_var;

extern const study_var study_vars[STUDY_NV];

/* The variable named name ("cs", "ka", "mu"), or -1. */
int study_var_find(const char *name);

/* Designs <-> the unit cube over the settings' ranges, per variable
 * linear, u = (x - lo) / (hi - lo), or where log[j] is set logarithmic,
 * u = (ln x - ln lo) / (ln hi - ln lo). log NULL: every variable linear
 * (the optimisers' cube). */
void study_to_unit(const study_settings *s, const int log[STUDY_NV], const double x[STUDY_NV],
                   double u[STUDY_NV]);
void study_to_physical(const study_settings *s, const int log[STUDY_NV], const double u[STUDY_NV],
                       double x[STUDY_NV]);

/* A design x as the library's rsfd_reference_design, and back. */
rsfd_reference_design study_sfd_design(const double x[STUDY_NV]);
void study_design_of(const rsfd_reference_design *d, double x[STUDY_NV]);

#endif /* ROTORSFD_STUDY_VARS_H */
