/* The paper's design variables (study_vars.h). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "study_spec.h"
#include "study_vars.h"

const study_var study_vars[STUDY_PAPER_NV] = {
    {"cs", "sfd*.clearance", "CS", "CS", "m", "m", "cs_m", "oil film gap", "clearance C_S",
     "C_S (µm)", 1e6, 4e-5, 2e-4},
    {"ka", "cage*.stiffness", "Ka", "Ka", "N/m", "N/m", "ka_n_per_m", "squirrel cage stiffness",
     "stiffness K_a", "K_a (MN/m)", 1e-6, 6e5, 1e7},
    {"mu", "sfd*.viscosity", "mu_s", "μs", "Pa s", "Pa·s", "mu_pa_s", "oil viscosity",
     "viscosity μ_s", "μ_s (Pa s)", 1, 0.005, 0.05},
};

int study_var_find(const char *name) {
  for (int j = 0; j < STUDY_PAPER_NV; ++j)
    if (strcmp(study_vars[j].name, name) == 0) return j;
  return -1;
}

int study_paper_vars(const rsfd_model *m, study_var_def v[STUDY_PAPER_NV], char *msg, size_t n) {
  study_var_def w[STUDY_PAPER_NV];
  for (int j = 0; j < STUDY_PAPER_NV; ++j) {
    const study_var *p = &study_vars[j];
    char text[128];
    snprintf(text, sizeof text, "%s=%.17g:%.17g", p->path, p->lo, p->hi);
    if (study_spec_variable(m, text, &w[j], msg, n)) return -1;
    /* the table's names over those made from the path */
    snprintf(w[j].name, sizeof w[j].name, "%s", p->name);
    snprintf(w[j].symbol, sizeof w[j].symbol, "%s", p->symbol);
    snprintf(w[j].symbol_md, sizeof w[j].symbol_md, "%s", p->symbol_md);
    snprintf(w[j].unit, sizeof w[j].unit, "%s", p->unit);
    snprintf(w[j].unit_md, sizeof w[j].unit_md, "%s", p->unit_md);
    snprintf(w[j].key, sizeof w[j].key, "%s", p->key);
    snprintf(w[j].what, sizeof w[j].what, "%s", p->what);
    snprintf(w[j].plot_what, sizeof w[j].plot_what, "%s", p->plot_what);
    snprintf(w[j].plot_label, sizeof w[j].plot_label, "%s", p->plot_label);
    w[j].plot_scale = p->plot_scale;
    w[j].lo = p->lo;
    w[j].hi = p->hi;
    w[j].log = 0; /* the paper's Table 2 lays the designs out linearly */
  }
  memcpy(v, w, sizeof w);
  return 0;
}

void study_to_unit(const study_settings *s, const int *log_, const double *x, double *u) {
  for (size_t j = 0; j < s->nv; ++j) {
    const double lo = s->var[j].lo, hi = s->var[j].hi;
    u[j] = log_ && log_[j] ? (log(x[j]) - log(lo)) / (log(hi) - log(lo)) : (x[j] - lo) / (hi - lo);
  }
}

void study_to_physical(const study_settings *s, const int *log_, const double *u, double *x) {
  for (size_t j = 0; j < s->nv; ++j) {
    const double lo = s->var[j].lo, hi = s->var[j].hi;
    x[j] = log_ && log_[j] ? exp(log(lo) + u[j] * (log(hi) - log(lo))) : lo + u[j] * (hi - lo);
  }
}

rsfd_reference_design study_sfd_design(const double x[STUDY_PAPER_NV]) {
  const rsfd_reference_design d = {x[0], x[1], x[2]};
  return d;
}

void study_design_of(const rsfd_reference_design *d, double x[STUDY_PAPER_NV]) {
  x[0] = d->clearance;
  x[1] = d->cage_stiffness;
  x[2] = d->viscosity;
}
