/* The study report's CSV files, one directory per state (study_report.h);
 * the figures (study_plot.c) are drawn from them. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "atomic_file.h"
#include "path_util.h"
#include "study_report.h"
#include "study_vars.h"

#define ERR "rotorsfd study: "

/* DIR/name with its header line, under a temporary name until close_csv
 * (atomic_file.h). */
static FILE *open_csv(const char *dir, const char *name, const char *header, atomic_file *a) {
  if (atomic_file_open(a, dir, name, ERR)) return NULL;
  fprintf(a->f, "%s\n", header);
  return a->f;
}

static int close_csv(atomic_file *a) { return atomic_file_commit(a); }

void study_report_var_columns(char *buf, size_t n) {
  snprintf(buf, n, "%s,%s,%s", study_vars[0].key, study_vars[1].key, study_vars[2].key);
}

void study_report_sensitivity_file(int j, char *buf, size_t n) {
  snprintf(buf, n, "sensitivity_%s.csv", study_vars[j].name);
}

const char *study_report_status(int status) {
  return status == RSFD_OK ? "ok" : status == RSFD_ECANCELLED ? "not-run" : "failed";
}

/* A number, or an empty field for NaN (a failed design). */
static void num(FILE *f, double v) {
  if (isfinite(v)) fprintf(f, ",%.10g", v);
  else fputc(',', f);
}

static int designs_csv(const char *dir, const char *name, const char *pred, size_t n,
                       const study_design *d) {
  atomic_file af;
  char header[256], vars[128];
  study_report_var_columns(vars, sizeof vars);
  snprintf(header, sizeof header,
           "index,%s,status,sim_1x_m,sim_2x_m,sim_3x_m,%s_1x_m,%s_2x_m,%s_3x_m", vars, pred,
           pred, pred);
  FILE *f = open_csv(dir, name, header, &af);
  if (!f) return -1;
  for (size_t i = 0; i < n; ++i) {
    fprintf(f, "%zu,%.10g,%.10g,%.10g,%s", i, d[i].x[0], d[i].x[1], d[i].x[2],
            study_report_status(d[i].status));
    for (int k = 0; k < STUDY_NH; ++k) num(f, d[i].status == RSFD_OK ? d[i].amp[k] : NAN);
    for (int k = 0; k < STUDY_NH; ++k) num(f, d[i].status == RSFD_OK ? d[i].pred[k] : NAN);
    fputc('\n', f);
  }
  return close_csv(&af);
}

int study_report_spectrum(const study_record *rec, int direction, double max_order, double **out,
                          size_t *n_out) {
  const size_t n = rec->n, nb = n / 2 + 1;
  double *amp = malloc(sizeof(double) * nb), *o = malloc(sizeof(double) * 2 * nb);
  if (!amp || !o || rsfd_spectrum_amplitudes(rec->ch[direction], n, RSFD_WINDOW_RECTANGULAR,
                                             amp) != RSFD_OK) {
    free(amp);
    free(o);
    return -1;
  }
  size_t m = 0;
  for (size_t k = 1; k < nb; ++k) {
    const double order = rsfd_spectrum_bin_frequency(k, n, rec->dt) / rec->speed;
    if (order > max_order) break;
    o[2 * m] = order;
    o[2 * m + 1] = amp[k];
    ++m;
  }
  free(amp);
  *out = o;
  *n_out = m;
  return 0;
}

static int record_csvs(const char *dir, const char *which, const study_record *rec) {
  atomic_file af;
  char name[64];
  double *sp;
  size_t ns;
  snprintf(name, sizeof name, "spectrum_%s.csv", which);
  if (study_report_spectrum(rec, rec->direction, 6.25, &sp, &ns)) {
    fprintf(stderr, ERR "the %s spectrum could not be computed\n", which);
    return -1;
  }
  FILE *f = open_csv(dir, name, "order,amplitude_m", &af);
  for (size_t i = 0; f && i < ns; ++i) fprintf(f, "%.10g,%.10g\n", sp[2 * i], sp[2 * i + 1]);
  free(sp);
  if (!f || close_csv(&af)) return -1;
  snprintf(name, sizeof name, "timeseries_%s.csv", which);
  if (!(f = open_csv(dir, name, "t_s,x_m,y_m,vx_m_per_s,vy_m_per_s", &af)))
    return -1;
  for (size_t i = 0; i < rec->n; ++i)
    fprintf(f, "%.12g,%.10g,%.10g,%.10g,%.10g\n", rec->t0 + (double)i * rec->dt, rec->ch[0][i],
            rec->ch[1][i], rec->ch[2][i], rec->ch[3][i]);
  return close_csv(&af);
}

static int state_csvs(const char *dir, const study_state_result *R) {
  atomic_file af;
  if (designs_csv(dir, "designs.csv", "loo", R->n_designs, R->designs) ||
      designs_csv(dir, "validation.csv", "pred", R->n_validation, R->validation))
    return -1;
  if (!R->complete) return 0;
  char vars[128], header[256], name[64];
  study_report_var_columns(vars, sizeof vars);
  for (int j = 0; j < STUDY_NV; ++j) {
    study_report_sensitivity_file(j, name, sizeof name);
    FILE *f = open_csv(dir, name, "value,pred_1x_m,pred_2x_m,pred_3x_m", &af);
    if (!f) return -1;
    for (size_t i = 0; i < R->n_sens; ++i) {
      const double *row = &R->sens[j][4 * i];
      fprintf(f, "%.10g", row[0]);
      for (int k = 0; k < STUDY_NH; ++k) num(f, row[1 + k]);
      fputc('\n', f);
    }
    if (close_csv(&af)) return -1;
  }
  snprintf(header, sizeof header, "%s,pred_1x_m,pred_2x_m,pred_3x_m,sim_1x_m,sim_2x_m,sim_3x_m",
           vars);
  FILE *f = open_csv(dir, "optimum.csv", header, &af);
  if (!f) return -1;
  fprintf(f, "%.10g,%.10g,%.10g", R->optimum[0], R->optimum[1], R->optimum[2]);
  for (int k = 0; k < STUDY_NH; ++k) num(f, R->optimum_pred[k]);
  for (int k = 0; k < STUDY_NH; ++k) num(f, R->after.status == RSFD_OK ? R->after.amp[k] : NAN);
  fputc('\n', f);
  if (close_csv(&af)) return -1;
  if (R->n_front) {
    snprintf(header, sizeof header, "%s,pred_1x_m,pred_2x_m,pred_3x_m,chosen", vars);
    if (!(f = open_csv(dir, "pareto.csv", header, &af)))
      return -1;
    for (size_t i = 0; i < R->n_front; ++i) {
      const double *x = &R->front_x[STUDY_NV * i], *p = &R->front_pred[STUDY_NH * i];
      fprintf(f, "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%d\n", x[0], x[1], x[2], p[0], p[1], p[2],
              i == R->chosen);
    }
    if (close_csv(&af)) return -1;
  }
  if (R->before.status == RSFD_OK && record_csvs(dir, "before", &R->before_rec)) return -1;
  if (R->after.status == RSFD_OK && record_csvs(dir, "after", &R->after_rec)) return -1;
  return 0;
}

int study_report_csv(const char *dir, const study_result *r) {
  for (size_t i = 0; i < r->n_states; ++i) {
    const study_state_result *R = &r->st[i];
    char sub[4200];
    if (path_join(sub, sizeof sub, dir, rsfd_reference_state_name(R->state), ERR) ||
        path_make_dir(sub, "the report directory", ERR) || state_csvs(sub, R))
      return -1;
  }
  return 0;
}
