/* The study's design variables (study_vars.h). */
#include <math.h>
#include <string.h>

#include "study_vars.h"

const study_var study_vars[STUDY_NV] = {
    {"cs", "CS", "CS", "m", "m", "cs_m", "oil film gap", "clearance C_S", "C_S (µm)", 1e6,
     4e-5, 2e-4},
    {"ka", "Ka", "Ka", "N/m", "N/m", "ka_n_per_m", "squirrel cage stiffness", "stiffness K_a",
     "K_a (MN/m)", 1e-6, 6e5, 1e7},
    {"mu", "mu_s", "μs", "Pa s", "Pa·s", "mu_pa_s", "oil viscosity", "viscosity μ_s",
     "μ_s (Pa s)", 1, 0.005, 0.05},
};

int study_var_find(const char *name) {
  for (int j = 0; j < STUDY_NV; ++j)
    if (strcmp(study_vars[j].name, name) == 0) return j;
  return -1;
}

void study_to_unit(const study_settings *s, const int log_[STUDY_NV], const double x[STUDY_NV],
                   double u[STUDY_NV]) {
  for (int j = 0; j < STUDY_NV; ++j)
    u[j] = log_ && log_[j] ? (log(x[j]) - log(s->lo[j])) / (log(s->hi[j]) - log(s->lo[j]))
                           : (x[j] - s->lo[j]) / (s->hi[j] - s->lo[j]);
}

void study_to_physical(const study_settings *s, const int log_[STUDY_NV], const double u[STUDY_NV],
                       double x[STUDY_NV]) {
  for (int j = 0; j < STUDY_NV; ++j)
    x[j] = log_ && log_[j] ? exp(log(s->lo[j]) + u[j] * (log(s->hi[j]) - log(s->lo[j])))
                           : s->lo[j] + u[j] * (s->hi[j] - s->lo[j]);
}

rsfd_reference_design study_sfd_design(const double x[STUDY_NV]) {
  const rsfd_reference_design d = {x[0], x[1], x[2]};
  return d;
}

void study_design_of(const rsfd_reference_design *d, double x[STUDY_NV]) {
  x[0] = d->clearance;
  x[1] = d->cage_stiffness;
  x[2] = d->viscosity;
}
