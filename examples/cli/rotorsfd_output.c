/* rotorsfd — the JSON object and the CSV files of `rotorsfd simulate`
 * (docs/cli.md lists every key and column). */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <jansson.h>

#include "atomic_file.h"
#include "model_util.h"
#include "path_util.h"
#include "rotorsfd_cli.h"
#include "study_vars.h"

/* ---- JSON -------------------------------------------------------------------- */

/* A number, or null when it is not finite (JSON has no NaN). */
static json_t *num(double x) { return isfinite(x) ? json_real(x) : json_null(); }
/* A string, or null when it is not UTF-8. */
static json_t *str(const char *s) {
  json_t *j = s ? json_string(s) : NULL;
  return j ? j : json_null();
}

int cli_write_json(const cli_report *r) {
  const cli_options *o = r->opt;
  const int ok = r->status == RSFD_OK;
  int bad = 0;
  json_t *root = json_object();
  if (!root) goto oom;
#define PUT(obj, key, value) bad |= json_object_set_new((obj), (key), (value))

  PUT(root, "rotorsfd_version", json_string(rsfd_version_string()));
  PUT(root, "status", json_integer(r->status));
  PUT(root, "status_text", json_string(rsfd_strerror(r->status)));
  if (!ok) {
    PUT(root, "error", str(rsfd_sim_errmsg(r->sim)));
    PUT(root, "end_time", num(r->end_time));
    char buf[CLI_NAME_LEN];
    PUT(root, "failed_element",
        r->failed_element >= 0 ? str(cli_element_label(r->model, r->failed_element, buf))
                               : json_null());
  }
  PUT(root, "model", o->model_path ? str(o->model_path) : json_string("reference"));
  PUT(root, "state", r->state_name ? json_string(r->state_name) : json_null());
  PUT(root, "coupling", r->coupling >= 0 ? json_string(model_coupling_kind_name(r->coupling)) : json_null());
  json_t *design = r->have_design ? json_object() : json_null();
  if (r->have_design) {
    double x[STUDY_PAPER_NV];
    study_design_of(&r->design, x);
    for (int j = 0; j < STUDY_PAPER_NV; ++j) PUT(design, study_vars[j].name, json_real(x[j]));
  }
  PUT(root, "design", design);
  PUT(root, "speed", num(r->speed));
  PUT(root, "gravity", num(r->gravity));
  PUT(root, "integrator", json_string(cli_integrator_name(r->integrator)));
  PUT(root, "steps_per_rev", json_integer(r->steps_per_rev));
  PUT(root, "transient_revs", json_integer(r->transient_revs));
  PUT(root, "transient", json_string(r->transient_auto ? "auto" : "fixed"));
  if (r->transient_auto) {
    PUT(root, "transient_max_revs", json_integer(r->transient_max));
    PUT(root, "settled", r->settled < 0 ? json_null() : json_boolean(r->settled));
    PUT(root, "steady_tol", num(r->steady_tol));
    PUT(root, "steady_window", json_integer(r->steady_window));
  }
  PUT(root, "record_revs", json_integer(r->record_revs));
  PUT(root, "step_and_record", json_string(r->harmonic_tol > 0 ? "accuracy" : "fixed"));
  if (r->harmonic_tol > 0) {
    PUT(root, "harmonic_tol", num(r->harmonic_tol));
    PUT(root, "harmonic_floor", num(r->harmonic_floor));
    PUT(root, "harmonic_error", num(r->harmonic_error));
    PUT(root, "stages", json_integer(r->stages));
  }
  PUT(root, "suggested_steps_per_rev",
      r->suggested_steps_per_rev > 0 ? json_integer(r->suggested_steps_per_rev) : json_null());
  PUT(root, "rtol", num(r->rtol));
  PUT(root, "atol", num(r->atol));
  PUT(root, "station", str(r->station_name));
  PUT(root, "station_index", json_integer(r->station));
  PUT(root, "direction", json_string(r->direction ? "y" : "x"));
  PUT(root, "window", json_string(cli_window_name(o->window)));
  PUT(root, "samples", json_integer((json_int_t)r->samples));

  if (ok) {
    PUT(root, "harmonics",
        json_pack("{s:o,s:o,s:o}", "1X", num(r->harmonic[0]), "2X", num(r->harmonic[1]), "3X",
                  num(r->harmonic[2])));
    char buf[CLI_NAME_LEN];
    if (r->bearing >= 0) {
      const double c = r->clearance;
      PUT(root, "bearing", str(cli_element_label(r->model, r->bearing, buf)));
      PUT(root, "bearing_clearance", num(c));
      PUT(root, "harmonics_over_clearance",
          c > 0 ? json_pack("{s:o,s:o,s:o}", "1X", num(r->harmonic[0] / c), "2X",
                            num(r->harmonic[1] / c), "3X", num(r->harmonic[2] / c))
                : json_null());
      PUT(root, "vc",
          json_pack("{s:o,s:o,s:o,s:o}", "order", num(r->vc_order), "frequency_rad_s",
                    num(r->vc_frequency), "amplitude", num(r->vc_amplitude),
                    "amplitude_over_clearance",
                    c > 0 ? num(r->vc_amplitude / c) : json_null()));
    } else {
      PUT(root, "bearing", json_null());
      PUT(root, "bearing_clearance", json_null());
      PUT(root, "harmonics_over_clearance", json_null());
      PUT(root, "vc", json_null());
    }
    json_t *eps = json_object();
    const int nel = rsfd_model_element_count(r->model);
    for (int i = 0; eps && i < nel; ++i) {
      double e;
      rsfd_element_kind k;
      if (rsfd_model_get_element_kind(r->model, i, &k) != RSFD_OK || k != RSFD_ELEMENT_SFD ||
          rsfd_sim_max_eccentricity(r->sim, i, &e) != RSFD_OK)
        continue;
      PUT(eps, cli_element_label(r->model, i, buf), num(e));
    }
    PUT(root, "max_eccentricity_ratio", eps);
  }
  PUT(root, "rhs_evaluations", json_integer((json_int_t)r->rhs_evaluations));
  PUT(root, "steps", json_integer((json_int_t)r->steps));
  PUT(root, "rejected_steps", json_integer((json_int_t)r->rejected_steps));
  PUT(root, "seconds", num(r->seconds));
  PUT(root, "csv", o->csv_dir ? str(o->csv_dir) : json_null());
  PUT(root, "plot", o->plot_dir ? str(o->plot_dir) : json_null());
#undef PUT
  if (bad) goto oom;
  char *text = json_dumps(root, JSON_REAL_PRECISION(10));
  json_decref(root);
  if (!text) goto oom;
  int rc = puts(text) < 0 ? -1 : 0;
  free(text);
  if (rc) fprintf(stderr, "rotorsfd simulate: cannot write to stdout\n");
  return rc;
oom:
  json_decref(root);
  fprintf(stderr, "rotorsfd simulate: cannot build the JSON output (out of memory)\n");
  return -1;
}

/* ---- CSV --------------------------------------------------------------------- */

/* DIR/name under a temporary name until close_out (atomic_file.h). */
static FILE *open_out(const char *dir, const char *name, atomic_file *a) {
  return atomic_file_open(a, dir, name, "rotorsfd simulate: --csv: ") ? NULL : a->f;
}

static int close_out(atomic_file *a) { return atomic_file_commit(a); }

int cli_write_csv(const cli_report *r, const char *dir) {
  const double *ch[4];
  size_t n = 0;
  double t0 = 0, dt = 0;
  for (int c = 0; c < 4; ++c)
    if (rsfd_sim_record_data(r->sim, 0, (rsfd_channel)c, &ch[c], &n) != RSFD_OK || !ch[c]) {
      fprintf(stderr, "rotorsfd simulate: --csv: the run recorded nothing\n");
      return -1;
    }
  rsfd_sim_record_timing(r->sim, 0, &t0, &dt);
  atomic_file af;
  FILE *f;

  if (!(f = open_out(dir, "timeseries.csv", &af))) return -1;
  fputs("t,x,y,vx,vy\n", f);
  for (size_t i = 0; i < n; ++i)
    fprintf(f, "%.12g,%.12g,%.12g,%.12g,%.12g\n", t0 + (double)i * dt, ch[0][i], ch[1][i],
            ch[2][i], ch[3][i]);
  if (close_out(&af)) return -1;

  if (!(f = open_out(dir, "orbit.csv", &af))) return -1;
  fputs("x,y\n", f);
  for (size_t i = 0; i < n; ++i) fprintf(f, "%.12g,%.12g\n", ch[0][i], ch[1][i]);
  if (close_out(&af)) return -1;

  const size_t nb = n / 2 + 1;
  double *amp = malloc(nb * sizeof *amp);
  if (!amp) {
    fprintf(stderr, "rotorsfd simulate: --csv: out of memory\n");
    return -1;
  }
  int rc = rsfd_spectrum_amplitudes(ch[r->direction], n, (rsfd_window)r->opt->window, amp);
  if (rc != RSFD_OK) {
    fprintf(stderr, "rotorsfd simulate: --csv: the spectrum: %s\n", rsfd_strerror(rc));
    free(amp);
    return -1;
  }
  if (!(f = open_out(dir, "spectrum.csv", &af))) {
    free(amp);
    return -1;
  }
  fputs("order,frequency_rad_s,amplitude_m\n", f);
  for (size_t k = 0; k < nb; ++k) {
    const double w = rsfd_spectrum_bin_frequency(k, n, dt);
    fprintf(f, "%.12g,%.12g,%.12g\n", w / r->speed, w, amp[k]);
  }
  free(amp);
  return close_out(&af);
}
