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
#include "study_findings.h"

#define ERR "rotorsfd study: "

/* DIR/name with its header line, under a temporary name until close_csv
 * (atomic_file.h). */
static FILE *open_csv(const char *dir, const char *name, const char *header, atomic_file *a) {
  if (atomic_file_open(a, dir, name, ERR)) return NULL;
  fprintf(a->f, "%s\n", header);
  return a->f;
}

static int close_csv(atomic_file *a) { return atomic_file_commit(a); }

void study_report_var_columns(const study_settings *s, char *buf, size_t n) {
  size_t len = 0;
  if (n) buf[0] = '\0';
  for (size_t j = 0; j < s->nv && len < n; ++j)
    len += (size_t)snprintf(buf + len, n - len, "%s%s", j ? "," : "", s->var[j].key);
}

void study_report_sensitivity_file(const study_settings *s, size_t j, char *buf, size_t n) {
  snprintf(buf, n, "sensitivity_%s.csv", s->var[j].name);
}

/* text in lower case into buf at *len, each run of other characters than
 * letters and digits one "_" ("/" reads "_per_": "m/s" -> "m_per_s") */
static void token(const char *text, char *buf, size_t n, size_t *len) {
  int gap = *len > 0 && buf[*len - 1] != '_';
  for (const char *p = text; *p && *len + 7 < n; ++p) {
    const char c = *p;
    const int alnum = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    if (!alnum) {
      if (c == '/') {
        memcpy(buf + *len, gap ? "_per_" : "per_", gap ? 5 : 4);
        *len += gap ? 5 : 4;
        gap = 0;
      } else if (gap) {
        buf[(*len)++] = '_';
        gap = 0;
      }
      continue;
    }
    buf[(*len)++] = (char)(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    gap = 1;
  }
  while (*len > 0 && buf[*len - 1] == '_') --*len;
  buf[*len] = '\0';
}

void study_report_unit_token(const char *unit, char *buf, size_t n) {
  size_t len = 0;
  if (n) buf[0] = '\0';
  if (n >= 8) token(unit, buf, n, &len);
}

/* Output k's column without its "_<k>" for a repeat. */
static void column_of(const study_settings *s, size_t k, const char *prefix, char *buf, size_t n) {
  size_t len = 0;
  if (n < 8) {
    if (n) buf[0] = '\0';
    return;
  }
  buf[0] = '\0';
  token(prefix, buf, n, &len);
  if (len) buf[len++] = '_';
  buf[len] = '\0';
  token(s->out[k].name, buf, n, &len);
  if (s->out[k].unit[0]) {
    buf[len++] = '_';
    buf[len] = '\0';
    token(s->out[k].unit, buf, n, &len);
  }
}

void study_report_error_column(const study_settings *s, size_t k, char *buf, size_t n) {
  char name[128];
  study_report_output_column(s, k, "", name, sizeof name);
  snprintf(buf, n, "max_error_%s", name[0] ? name : "output");
}

void study_report_output_column(const study_settings *s, size_t k, const char *prefix, char *buf,
                                size_t n) {
  char other[160];
  if (prefix[0] == '\0') { /* the name's part alone */
    size_t len = 0;
    if (n) buf[0] = '\0';
    if (n >= 8) token(s->out[k].name, buf, n, &len);
    return;
  }
  column_of(s, k, prefix, buf, n);
  for (size_t j = 0; j < k; ++j) {
    column_of(s, j, prefix, other, sizeof other);
    if (strcmp(other, buf) == 0) {
      const size_t len = strlen(buf);
      snprintf(buf + len, len < n ? n - len : 0, "_%zu", k);
      return;
    }
  }
}

int study_report_state_dir(const char *dir, const study_settings *s, size_t state, char *buf,
                           size_t n) {
  const char *name = state < s->n_states ? s->state[state].name : "";
  if (!name[0] || strcmp(name, ".") == 0 || strcmp(name, "..") == 0 || strchr(name, '/')) {
    fprintf(stderr, ERR "the state \"%s\" cannot name a folder of the report\n", name);
    return -1;
  }
  return path_join(buf, n, dir, name, ERR);
}

/* ",<prefix>_<output>" for every output, into buf at *len */
static void output_columns(const study_settings *s, const char *prefix, char *buf, size_t n,
                           size_t *len) {
  char col[160];
  for (size_t k = 0; k < s->nout && *len < n; ++k) {
    study_report_output_column(s, k, prefix, col, sizeof col);
    *len += (size_t)snprintf(buf + *len, n - *len, ",%s", col);
  }
}

/* "1", "0" or "" (unknown) for a design's constraints */
static const char *met_field(int met) { return met == 1 ? "1" : met == 0 ? "0" : ""; }

const char *study_report_status(int status) {
  return status == RSFD_OK ? "ok" : status == RSFD_ECANCELLED ? "not-run" : "failed";
}

/* A number, or an empty field for NaN (a failed design). */
static void num(FILE *f, double v) {
  if (isfinite(v)) fprintf(f, ",%.10g", v);
  else fputc(',', f);
}

static int designs_csv(const char *dir, const char *name, const char *pred,
                       const study_settings *s, const study_state_result *R, size_t n,
                       const study_design *d) {
  atomic_file af;
  char header[8192];
  size_t len = (size_t)snprintf(header, sizeof header, "index,");
  study_report_var_columns(s, header + len, sizeof header - len);
  len = strlen(header);
  len += (size_t)snprintf(header + len, sizeof header - len, ",status");
  output_columns(s, "sim", header, sizeof header, &len);
  output_columns(s, pred, header, sizeof header, &len);
  const int met = study_has_constraints(s, R);
  if (met && len < sizeof header) snprintf(header + len, sizeof header - len, ",met");
  FILE *f = open_csv(dir, name, header, &af);
  if (!f) return -1;
  for (size_t i = 0; i < n; ++i) {
    fprintf(f, "%zu", i);
    for (size_t j = 0; j < s->nv; ++j) fprintf(f, ",%.10g", d[i].x[j]);
    fprintf(f, ",%s", study_report_status(d[i].status));
    for (size_t k = 0; k < s->nout; ++k) num(f, d[i].status == RSFD_OK ? d[i].y[k] : NAN);
    for (size_t k = 0; k < s->nout; ++k) num(f, d[i].status == RSFD_OK ? d[i].pred[k] : NAN);
    if (met) fprintf(f, ",%s", met_field(d[i].status == RSFD_OK ? d[i].met : -1));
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

static int record_csvs(const char *dir, const char *which, const study_record *rec,
                       int timeseries) {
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
  /* the phase figure's data: the record's last STUDY_PHASE_REVS revolutions
   * (from a revolution boundary, so that its once-per-revolution dots are
   * the Poincare section); the whole record only when asked for */
  const size_t spr = rec->steps_per_rev > 0 ? (size_t)rec->steps_per_rev : 1;
  const size_t keep = STUDY_PHASE_REVS * spr, first = rec->n > keep ? rec->n - keep : 0;
  for (int whole = 0; whole <= timeseries; ++whole) {
    snprintf(name, sizeof name, "%s_%s.csv", whole ? "timeseries" : "phase", which);
    if (!(f = open_csv(dir, name, "t_s,x_m,y_m,vx_m_per_s,vy_m_per_s", &af))) return -1;
    for (size_t i = whole ? 0 : first; i < rec->n; ++i)
      fprintf(f, "%.12g,%.10g,%.10g,%.10g,%.10g\n", rec->t0 + (double)i * rec->dt, rec->ch[0][i],
              rec->ch[1][i], rec->ch[2][i], rec->ch[3][i]);
    if (close_csv(&af)) return -1;
  }
  return 0;
}

/* The validation rounds: the training designs then and each output's
 * largest relative validation error (a fraction). */
static int infill_csv(const char *dir, const study_settings *s, const study_state_result *R) {
  if (R->n_rounds == 0) return 0;
  char header[8192];
  size_t len = (size_t)snprintf(header, sizeof header, "designs");
  for (size_t k = 0; k < s->nout && len < sizeof header; ++k) {
    char col[160];
    study_report_error_column(s, k, col, sizeof col);
    len += (size_t)snprintf(header + len, sizeof header - len, ",%s", col);
  }
  atomic_file af;
  FILE *f = open_csv(dir, "infill.csv", header, &af);
  if (!f) return -1;
  for (size_t r = 0; r < R->n_rounds; ++r) {
    fprintf(f, "%zu", R->round_designs[r]);
    for (size_t k = 0; k < s->nout; ++k) num(f, R->round_max[s->nout * r + k]);
    fputc('\n', f);
  }
  return close_csv(&af);
}

static int state_csvs(const char *dir, const study_settings *s, const study_state_result *R) {
  atomic_file af;
  if (designs_csv(dir, "designs.csv", "loo", s, R, R->n_designs, R->designs) ||
      designs_csv(dir, "validation.csv", "pred", s, R, R->n_validation, R->validation) ||
      infill_csv(dir, s, R))
    return -1;
  if (!R->complete) return 0;
  char vars[4096], header[8192], name[STUDY_NAME + 32];
  size_t len;
  study_report_var_columns(s, vars, sizeof vars);
  for (size_t j = 0; j < s->nv; ++j) {
    study_report_sensitivity_file(s, j, name, sizeof name);
    len = (size_t)snprintf(header, sizeof header, "value");
    output_columns(s, "pred", header, sizeof header, &len);
    FILE *f = open_csv(dir, name, header, &af);
    if (!f) return -1;
    for (size_t i = 0; i < R->n_sens; ++i) {
      const double *row = &R->sens[j][(1 + s->nout) * i];
      fprintf(f, "%.10g", row[0]);
      for (size_t k = 0; k < s->nout; ++k) num(f, row[1 + k]);
      fputc('\n', f);
    }
    if (close_csv(&af)) return -1;
  }
  const int met = study_has_constraints(s, R);
  len = (size_t)snprintf(header, sizeof header, "%s", vars);
  output_columns(s, "pred", header, sizeof header, &len);
  output_columns(s, "sim", header, sizeof header, &len);
  if (met && len < sizeof header) snprintf(header + len, sizeof header - len, ",met");
  FILE *f = open_csv(dir, "optimum.csv", header, &af);
  if (!f) return -1;
  for (size_t j = 0; j < s->nv; ++j) fprintf(f, j ? ",%.10g" : "%.10g", R->optimum[j]);
  for (size_t k = 0; k < s->nout; ++k) num(f, R->optimum_pred[k]);
  for (size_t k = 0; k < s->nout; ++k) num(f, R->after.status == RSFD_OK ? R->after.y[k] : NAN);
  if (met) fprintf(f, ",%s", met_field(R->after.status == RSFD_OK ? R->after.met : -1));
  fputc('\n', f);
  if (close_csv(&af)) return -1;
  if (study_has_front(s, R)) {
    len = (size_t)snprintf(header, sizeof header, "%s", vars);
    output_columns(s, "pred", header, sizeof header, &len);
    if (len < sizeof header) snprintf(header + len, sizeof header - len, ",chosen");
    if (!(f = open_csv(dir, "pareto.csv", header, &af)))
      return -1;
    for (size_t i = 0; i < R->n_front; ++i) {
      const double *x = &R->front_x[s->nv * i], *p = &R->front_pred[s->nout * i];
      for (size_t j = 0; j < s->nv; ++j) fprintf(f, j ? ",%.10g" : "%.10g", x[j]);
      for (size_t k = 0; k < s->nout; ++k) fprintf(f, ",%.10g", p[k]);
      fprintf(f, ",%d\n", i == R->chosen);
    }
    if (close_csv(&af)) return -1;
  }
  const int ts = s->timeseries;
  if (R->before.status == RSFD_OK && record_csvs(dir, "before", &R->before_rec, ts)) return -1;
  if (R->after.status == RSFD_OK && record_csvs(dir, "after", &R->after_rec, ts)) return -1;
  return 0;
}

int study_report_csv(const char *dir, const study_result *r) {
  for (size_t i = 0; i < r->n_states; ++i) {
    const study_state_result *R = &r->st[i];
    char sub[4200];
    if (study_report_state_dir(dir, &r->settings, R->state, sub, sizeof sub) ||
        path_make_dir(sub, "the report directory", ERR) || state_csvs(sub, &r->settings, R))
      return -1;
  }
  return 0;
}
