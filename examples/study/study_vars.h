/* The paper's three design variables, CS, Ka and mu_s, as a study's
 * variables (study_var_def, by element parameter: the dampers' clearance,
 * the cages' stiffness, the dampers' viscosity), with every name the
 * options, the report's files and its figures give them, their units and
 * default ranges; the one map between designs and the unit cube; and the
 * conversion to the library's rsfd_reference_design. */
#ifndef ROTORSFD_STUDY_VARS_H
#define ROTORSFD_STUDY_VARS_H

#include "study.h"

enum { STUDY_PAPER_NV = 3 };

typedef struct study_var {
  const char *name;       /* options and file names: "cs" (--cs-range, --log cs, sensitivity_cs.csv) */
  const char *path;       /* the parameters it sets: "sfd*.clearance" */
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

/* CS, Ka, mu_s: in the order of rsfd_reference_design. */
extern const study_var study_vars[STUDY_PAPER_NV];

/* The paper's variable named name ("cs", "ka", "mu"), or -1. */
int study_var_find(const char *name);

/* The paper's variables resolved against m (the reference model, or one
 * with dampers sfd* and cage springs cage*) into v[0 .. 3), laid out
 * linearly as the paper's Table 2. 0, or -1 with the message in msg. */
int study_paper_vars(const rsfd_model *m, study_var_def v[STUDY_PAPER_NV], char *msg, size_t n);

/* Designs <-> the unit cube over the settings' ranges, per variable
 * linear, u = (x - lo) / (hi - lo), or where log[j] is set logarithmic,
 * u = (ln x - ln lo) / (ln hi - ln lo), j < s->nv. log NULL: every
 * variable linear (the optimisers' cube). */
void study_to_unit(const study_settings *s, const int *log, const double *x, double *u);
void study_to_physical(const study_settings *s, const int *log, const double *u, double *x);

/* A design x of the paper's variables as the library's
 * rsfd_reference_design, and back. */
rsfd_reference_design study_sfd_design(const double x[STUDY_PAPER_NV]);
void study_design_of(const rsfd_reference_design *d, double x[STUDY_PAPER_NV]);

#endif /* ROTORSFD_STUDY_VARS_H */
