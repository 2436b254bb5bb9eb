/* rotorsfd — the figures of one state of the study report, drawn by gnuplot
 * from the CSVs the report leaves in the state's directory:
 *   spectra.png      spectra before and after, 1X/2X/3X and VC marked
 *                    (the paper's Figs 6/9, 10/13, 14/17);
 *   phase.png        orbits and phase portraits, before (top), after (bottom);
 *   surrogate.png    surrogate vs simulation of 1X, 2X, 3X (Figs 7, 11, 15);
 *   sensitivity.png  the surrogate along CS, Ka, mu_s about the optimum
 *                    (Figs 8, 12, 16);
 *   pareto.png       pairwise projections of the front (faulted states).
 * The CSVs are read here only to check their columns and to find the axis
 * ranges (a log axis needs its positive range before gnuplot starts); the
 * scripts read the CSVs themselves and stay beside the figures, so
 * `cd DIR && gnuplot spectra.gp` redraws one. */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "atomic_file.h"
#include "gnuplot_util.h"
#include "path_util.h"
#include "study_plot.h"
#include "study_report.h"
#include "study_vars.h"

#define ERR "rotorsfd study: plot: "
#define PATH_LEN 4200
#define LINE_LEN 4096
#define MAX_ORDER 6.25   /* highest order of the spectra */
#define LINE_ROWS 20000L /* rows drawn as lines in the phase figure, about */

int study_plot_have_gnuplot(void) { return gnuplot_available(); }

/* ---- reading the CSVs ---- */

/* The positive and the finite values seen: lo is the least positive, hi
 * the largest of all. */
typedef struct span {
  double lo, hi;
  long pos, nonpos;
} span;

static void span_init(span *s) {
  s->lo = INFINITY;
  s->hi = -INFINITY;
  s->pos = s->nonpos = 0;
}

static void span_add(span *s, double v) {
  if (!isfinite(v)) return;
  if (v > 0) {
    ++s->pos;
    if (v < s->lo) s->lo = v;
  } else {
    ++s->nonpos;
  }
  if (v > s->hi) s->hi = v;
}

/* The number in field s[0 .. len), or NaN if it is empty or not a number
 * (a failed design's amplitudes, the status column). */
static double field_value(const char *s, size_t len) {
  char buf[64], *end;
  while (len > 0 && (s[len - 1] == ' ' || s[len - 1] == '\r')) --len;
  if (len == 0 || len >= sizeof buf) return NAN;
  memcpy(buf, s, len);
  buf[len] = '\0';
  double v = strtod(buf, &end);
  return end != buf && *end == '\0' ? v : NAN;
}

/* One line without its end; 1, 0 at the end of the file, -1 if too long. */
static int read_line(FILE *f, char *line, size_t n) {
  if (!fgets(line, (int)n, f)) return 0;
  size_t len = strlen(line);
  if (len > 0 && line[len - 1] == '\n')
    line[--len] = '\0';
  else if (!feof(f))
    return -1;
  if (len > 0 && line[len - 1] == '\r') line[--len] = '\0';
  return 1;
}

typedef void (*row_fn)(void *ctx, const double *v);

/* Read DIR/name: find the columns names[0 .. nc) in its header (their
 * 1-based numbers into col[], for the scripts), then call fn (if any) with
 * each data row's values of those columns. The number of data rows, or -1
 * with a message. */
static long scan_csv(const char *dir, const char *name, int nc, const char *const names[],
                     int col[], row_fn fn, void *ctx) {
  char path[PATH_LEN], line[LINE_LEN];
  double v[16];
  if (nc > (int)(sizeof v / sizeof v[0]) || path_join(path, sizeof path, dir, name, ERR)) return -1;
  FILE *f = fopen(path, "r");
  if (!f) {
    fprintf(stderr, ERR "cannot read %s: %s\n", path, strerror(errno));
    return -1;
  }
  long rows = 0, bad = 0;
  int got = read_line(f, line, sizeof line);
  if (got <= 0) {
    fprintf(stderr, ERR "%s: %s\n", path, got == 0 ? "empty, no header line" : "line too long");
    fclose(f);
    return -1;
  }
  for (int j = 0; j < nc; ++j) col[j] = 0;
  const char *s = line;
  for (int k = 1;; ++k) {
    size_t len = strcspn(s, ",");
    for (int j = 0; j < nc; ++j)
      if (!col[j] && strlen(names[j]) == len && strncmp(s, names[j], len) == 0) col[j] = k;
    if (!s[len]) break;
    s += len + 1;
  }
  for (int j = 0; j < nc; ++j)
    if (!col[j]) {
      fprintf(stderr, ERR "%s: no column %s in its header\n", path, names[j]);
      fclose(f);
      return -1;
    }
  while ((got = read_line(f, line, sizeof line)) > 0) {
    if (!line[strspn(line, " ")]) continue; /* gnuplot skips blank lines too */
    for (int j = 0; j < nc; ++j) v[j] = NAN;
    s = line;
    for (int k = 1;; ++k) {
      size_t len = strcspn(s, ",");
      for (int j = 0; j < nc; ++j)
        if (col[j] == k) v[j] = field_value(s, len);
      if (!s[len]) break;
      s += len + 1;
    }
    if (fn) fn(ctx, v);
    ++rows;
  }
  if (got < 0) {
    fprintf(stderr, ERR "%s: line %ld too long\n", path, rows + 2);
    bad = 1;
  } else if (ferror(f)) {
    fprintf(stderr, ERR "error reading %s\n", path);
    bad = 1;
  } else if (rows == 0) {
    fprintf(stderr, ERR "%s: no data rows\n", path);
    bad = 1;
  }
  fclose(f);
  return bad ? -1 : rows;
}

/* Row handlers: the spans the axes need. */
static void add_second(void *ctx, const double *v) { span_add(ctx, v[1]); }

/* Simulated amplitudes and their predictions (v[0..2], v[3..5]): one span
 * per harmonic over both, where both are known, and the designs a log-log
 * plot can show. */
typedef struct pair_scan {
  span s[3];
  long shown[3];
} pair_scan;

static void add_pairs(void *ctx, const double *v) {
  pair_scan *p = ctx;
  for (int h = 0; h < 3; ++h)
    if (isfinite(v[h]) && isfinite(v[h + 3])) {
      span_add(&p->s[h], v[h]);
      span_add(&p->s[h], v[h + 3]);
      p->shown[h] += v[h] > 0 && v[h + 3] > 0;
    }
}

/* A sensitivity row: the variable into s[0], the three harmonics into s[1]. */
static void add_sensitivity(void *ctx, const double *v) {
  span *s = ctx;
  span_add(&s[0], v[0]);
  for (int h = 1; h <= 3; ++h) span_add(&s[1], v[h]);
}

typedef struct pareto_scan {
  span s[3];
  long chosen;
} pareto_scan;

static void add_pareto(void *ctx, const double *v) {
  pareto_scan *p = ctx;
  for (int h = 0; h < 3; ++h) span_add(&p->s[h], v[h]);
  if (v[3] == 1) ++p->chosen;
}

/* Time-series rows whose four channels are all numbers. */
static void count_full(void *ctx, const double *v) {
  *(long *)ctx += isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]) && isfinite(v[3]);
}

typedef struct first_row {
  double v[3];
  long n;
} first_row;

static void keep_first(void *ctx, const double *v) {
  first_row *r = ctx;
  if (r->n++ == 0) memcpy(r->v, v, sizeof r->v);
}

/* ---- writing the scripts ---- */


/* s in a gnuplot double-quoted string: backslashes and quotes escaped,
 * control characters (a newline would end the command) made spaces. */
static void gp_chars(FILE *f, const char *s) {
  for (; s && *s; ++s) {
    if (*s == '"' || *s == '\\') fputc('\\', f);
    fputc((unsigned char)*s < ' ' ? ' ' : *s, f);
  }
}

/* The string literal "title: what" (either may be NULL or empty). */
static void gp_title(FILE *f, const char *title, const char *what) {
  fputc('"', f);
  gp_chars(f, title);
  if (title && *title && what && *what) fputs(": ", f);
  gp_chars(f, what);
  fputc('"', f);
}

/* `set multiplot` with the state's title over the panels. */
static void multiplot(FILE *f, int rows, int cols, const char *title) {
  fprintf(f, "set multiplot layout %d,%d title ", rows, cols);
  gp_title(f, title, NULL);
  fputs(" noenhanced\n", f);
}

/* The tics of a log axis over [lo, hi]: gnuplot's, one a decade, when
 * three decades or more are inside; else 1, 2, 5 a decade (1 .. 9 if that
 * gives fewer than three), as decades alone would label one tic or none. */
static int tics_in(double lo, double hi, const double *mant, int nm, FILE *f) {
  int count = 0;
  for (int k = (int)floor(log10(lo)); k <= (int)ceil(log10(hi)); ++k)
    for (int m = 0; m < nm; ++m) {
      const double v = mant[m] * pow(10, k);
      if (v < lo * (1 - 1e-9) || v > hi * (1 + 1e-9)) continue;
      if (f) fprintf(f, "%s%.6g", count ? ", " : "", v);
      ++count;
    }
  return count;
}

static void log_tics(FILE *f, const char *ax, double lo, double hi) {
  static const double m1[] = {1}, m3[] = {1, 2, 5}, m9[] = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  if (tics_in(lo, hi, m1, 1, NULL) >= 3) {
    fprintf(f, "set %stics autofreq\n", ax);
    return;
  }
  const int three = tics_in(lo, hi, m3, 3, NULL) >= 3;
  fprintf(f, "set %stics (", ax);
  tics_in(lo, hi, three ? m3 : m9, three ? 3 : 9, f);
  fputs(")\n", f);
}

/* Axis ax ("x", "y") of the values in s, times scale: logarithmic over the
 * positive ones, widened by the factor pad (1: exactly the data); linear
 * and autoscaled when none is positive. */
static void axis(FILE *f, const char *ax, const span *s, double scale, double pad) {
  if (s->pos > 0) {
    const double lo = s->lo * scale / pad, hi = s->hi * scale * pad;
    fprintf(f, "set logscale %s\nset %srange [%.6g:%.6g]\nset format %s \"%%g\"\n", ax, ax, lo,
            hi, ax);
    log_tics(f, ax, lo, hi);
    if (s->nonpos > 0)
      fprintf(f, "# (%ld values <= 0 left out: a log scale cannot show them)\n", s->nonpos);
  } else {
    fprintf(f, "unset logscale %s\nset %srange [*:*]\nset format %s \"%%g\"\n", ax, ax, ax);
    fprintf(f, "set %stics autofreq\n", ax);
  }
}

/* Open DIR/name.gp (under a temporary name until close_out, atomic_file.h)
 * and write its head: what it draws, the terminal, the output and the CSV
 * format. */
static FILE *script(const char *dir, const char *name, const char *about, int width, int height,
                    atomic_file *a) {
  char file[64], png[64];
  snprintf(file, sizeof file, "%s.gp", name);
  snprintf(png, sizeof png, "%s.png", name);
  if (atomic_file_open(a, dir, file, ERR)) return NULL;
  FILE *f = a->f;
  fprintf(f, "# %s\n# Written by `rotorsfd study`; rerun in this directory: gnuplot %s\n", about,
          file);
  gnuplot_terminal(f, width, height);
  gnuplot_output(f, png);
  fputs("# the CSVs: comma-separated, one header line (skip 1); an empty field\n"
        "# (a failed design's amplitudes) is missing and its row not drawn\n"
        "set datafile separator comma\n"
        "set grid lc rgb \"#dddddd\"\n",
        f);
  return f;
}

static int close_out(atomic_file *a) { return atomic_file_commit(a); }

/* Colours: before/after and the three harmonics. */
static const char *const BEFORE = "#c03020", *const AFTER = "#1f4e9c";
static const char *const HARM[3] = {"#1f4e9c", "#c03020", "#2a9d3a"};

/* ---- the figures ---- */

static int spectra(const study_plot_info *in) {
  static const char *const names[] = {"order", "amplitude_m"};
  int cb[2], ca[2];
  atomic_file af;
  span s;
  span_init(&s);
  if (scan_csv(in->dir, "spectrum_before.csv", 2, names, cb, add_second, &s) < 0 ||
      scan_csv(in->dir, "spectrum_after.csv", 2, names, ca, add_second, &s) < 0)
    return -1;
  FILE *f = script(in->dir, "spectra",
                   "Amplitude spectra of the response before and after the optimisation.\n"
                   "# Data: spectrum_before.csv, spectrum_after.csv (order, amplitude in m).",
                   1200, 500, &af);
  if (!f) return -1;
  const double top = s.pos > 0 ? s.hi : 1e-6;
  char sub[64];
  snprintf(sub, sizeof sub, "amplitude spectra, %c direction", in->direction ? 'y' : 'x');
  fputs("set title ", f);
  gp_title(f, in->title, sub);
  fprintf(f,
          " noenhanced\n"
          "# the largest amplitude of the two spectra (m); the axis shows 7 decades\n"
          "# under it, and smaller values (zeros too) are drawn at its floor so that\n"
          "# the lines do not break\n"
          "top = %.10g\n"
          "floor = top * 1e-7\n"
          "clip(a) = a > floor ? a : floor\n"
          "set xlabel \"frequency / shaft frequency (order)\"\n"
          "set ylabel \"amplitude (m)\"\n"
          "set xrange [0:%g]\n"
          "set xtics 1\n"
          "set mxtics 4\n"
          "set logscale y\n"
          "set format y \"10^{%%L}\"\n"
          "set yrange [floor:top * 5]\n"
          "set key top right opaque box\n",
          top, MAX_ORDER);
  for (int k = 1; k <= 3; ++k)
    fprintf(f,
            "set arrow from %d, graph 0 to %d, graph 1 nohead dt 2 lc rgb \"#888888\"\n"
            "set label \"%dX\" at first %d, graph 0.96 left offset 0.4,0\n",
            k, k, k, k);
  if (in->vc_order > 0 && isfinite(in->vc_order) && in->vc_order <= MAX_ORDER) {
    /* VC lies near a harmonic: its label goes on the side away from it */
    const int right = in->vc_order - floor(in->vc_order) > 0.5;
    fprintf(f,
            "# the VC line of the bearing\n"
            "set arrow from %.10g, graph 0 to %.10g, graph 1 nohead dt 3 lw 1.5 lc rgb "
            "\"#e08000\"\n"
            "set label \"VC\" at first %.10g, graph 0.89 %s offset %s,0 tc rgb \"#e08000\"\n",
            in->vc_order, in->vc_order, in->vc_order, right ? "right" : "left",
            right ? "-0.4" : "0.4");
  }
  fprintf(f,
          "plot 'spectrum_before.csv' skip 1 using %d:(clip($%d)) with lines lw 1.2 lc rgb \"%s\" "
          "title \"before (the state's start design)\", \\\n"
          "     'spectrum_after.csv' skip 1 using %d:(clip($%d)) with lines lw 1.5 lc rgb \"%s\" "
          "title \"after (optimum)\"\n",
          cb[0], cb[1], BEFORE, ca[0], ca[1], AFTER);
  return close_out(&af);
}

static int phase(const study_plot_info *in) {
  static const char *const names[] = {"x_m", "y_m", "vx_m_per_s", "vy_m_per_s"};
  static const char *const file[2] = {"timeseries_before.csv", "timeseries_after.csv"};
  static const char *const when[2] = {"before (the state's start design)", "after (optimum)"};
  int col[2][4];
  long rows[2];
  atomic_file af;
  if (in->steps_per_rev < 1) {
    fprintf(stderr, ERR "steps per revolution %ld: must be at least 1\n", in->steps_per_rev);
    return -1;
  }
  for (int i = 0; i < 2; ++i) {
    long full = 0;
    if ((rows[i] = scan_csv(in->dir, file[i], 4, names, col[i], count_full, &full)) < 0)
      return -1;
    if (full == 0) {
      fprintf(stderr, ERR "%s/%s: no row with x, y, vx, vy all numbers\n", in->dir, file[i]);
      return -1;
    }
  }
  const long most = rows[0] > rows[1] ? rows[0] : rows[1];
  const long step = (most + LINE_ROWS - 1) / LINE_ROWS;
  FILE *f = script(in->dir, "phase",
                   "Orbits and phase portraits of the response station, before (top) and\n"
                   "# after (bottom). Data: timeseries_before.csv, timeseries_after.csv\n"
                   "# (t, x, y, vx, vy in s, m, m, m/s, m/s).",
                   1000, 900, &af);
  if (!f) return -1;
  const char d = in->direction ? 'y' : 'x';
  fprintf(f,
          "# the lines use every step-th row (the records have %ld and %ld rows; 1:\n"
          "# all rows); the points are every rev-th row from the first, once per\n"
          "# revolution (a Poincare section: a few points periodic, a closed curve\n"
          "# or cloud quasi-periodic)\n"
          "step = %ld\n"
          "rev = %ld\n",
          rows[0], rows[1], step, in->steps_per_rev);
  fputs("set multiplot layout 2,2 title ", f);
  gp_title(f, in->title, "orbits and phase portraits (dots: once per revolution)");
  fputs(" noenhanced\n"
        "unset key\n"
        "# the data's ranges and a margin, so that dots on the extremes stay visible\n"
        "set autoscale fix\n"
        "set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05\n",
        f);
  for (int i = 0; i < 2; ++i) {
    const int *c = col[i];
    const int dc = c[in->direction ? 1 : 0], vc = c[in->direction ? 3 : 2];
    fprintf(f,
            "set title \"%s: orbit\"\n"
            "set size ratio -1\n"
            "set xlabel \"x (µm)\"\n"
            "set ylabel \"y (µm)\"\n"
            "plot '%s' skip 1 every step using ($%d*1e6):($%d*1e6) with lines lc rgb \"%s\" "
            "title \"orbit\", \\\n"
            "     '%s' skip 1 every rev using ($%d*1e6):($%d*1e6) with points pt 7 ps 0.7 "
            "lc rgb \"%s\" title \"once per revolution\"\n"
            "set size noratio\n"
            "set title \"%s: phase portrait of %c\"\n"
            "set xlabel \"%c (µm)\"\n"
            "set ylabel \"d%c/dt (mm/s)\"\n"
            "plot '%s' skip 1 every step using ($%d*1e6):($%d*1e3) with lines lc rgb \"%s\" "
            "title \"%c, d%c/dt\", \\\n"
            "     '%s' skip 1 every rev using ($%d*1e6):($%d*1e3) with points pt 7 ps 0.7 "
            "lc rgb \"%s\" title \"once per revolution\"\n",
            when[i], file[i], c[0], c[1], AFTER, file[i], c[0], c[1], BEFORE, when[i], d, d, d,
            file[i], dc, vc, AFTER, d, d, file[i], dc, vc, BEFORE);
  }
  fputs("unset multiplot\n", f);
  return close_out(&af);
}

static int surrogate(const study_plot_info *in) {
  static const char *const dn[] = {"sim_1x_m", "sim_2x_m", "sim_3x_m", "loo_1x_m",
                                   "loo_2x_m", "loo_3x_m", "status"};
  static const char *const vn[] = {"sim_1x_m",  "sim_2x_m",  "sim_3x_m", "pred_1x_m",
                                   "pred_2x_m", "pred_3x_m", "status"};
  int dc[7], vc[7];
  pair_scan pd, pv; /* the training and the validation designs */
  atomic_file af;
  for (int h = 0; h < 3; ++h) {
    span_init(&pd.s[h]);
    span_init(&pv.s[h]);
    pd.shown[h] = pv.shown[h] = 0;
  }
  if (scan_csv(in->dir, "designs.csv", 7, dn, dc, add_pairs, &pd) < 0 ||
      scan_csv(in->dir, "validation.csv", 7, vn, vc, add_pairs, &pv) < 0)
    return -1;
  FILE *f = script(in->dir, "surrogate",
                   "The surrogates of 1X, 2X, 3X against the simulation: the training designs\n"
                   "# at their leave-one-out predictions (designs.csv, loo_*) and the validation\n"
                   "# designs (validation.csv, pred_*). Designs whose status is not \"ok\" are\n"
                   "# left out; so are values <= 0, which the log axes cannot show.",
                   1200, 500, &af);
  if (!f) return -1;
  multiplot(f, 1, 3, in->title);
  fputs("set size square\n"
        "# a surrogate is seldom far above the simulation: the top left is free\n"
        "set key top left Left reverse samplen 1\n"
        "set xlabel \"simulated amplitude (µm)\"\n"
        "set ylabel \"surrogate prediction (µm)\"\n",
        f);
  for (int h = 0; h < 3; ++h) {
    /* the same range on both axes, so that y = x is the diagonal; a set
     * with nothing to show is left out (gnuplot would warn) */
    const long nd = pd.shown[h], nv = pv.shown[h];
    span r = pd.s[h];
    r.lo = fmin(r.lo, pv.s[h].lo);
    r.hi = fmax(r.hi, pv.s[h].hi);
    r.pos += pv.s[h].pos;
    r.nonpos += pv.s[h].nonpos;
    fprintf(f, "set title \"%dX\"\n", h + 1);
    if (nd + nv == 0) {
      r.lo = 1e-9;
      r.hi = 1e-3;
      r.pos = 1;
      fputs("set label 1 \"no design to show\" at graph 0.5,0.5 center\n", f);
    }
    axis(f, "x", &r, 1e6, 1.5);
    axis(f, "y", &r, 1e6, 1.5);
    fputs("plot x with lines dt 2 lc rgb \"#555555\" title \"y = x\"", f);
    if (nd > 0)
      fprintf(f,
              ", \\\n     'designs.csv' skip 1 "
              "using (strcol(%d) eq \"ok\" ? $%d*1e6 : NaN):($%d*1e6) "
              "with points pt 7 ps 0.6 lc rgb \"#999999\" title \"training (leave-one-out)\"",
              dc[6], dc[h], dc[h + 3]);
    if (nv > 0)
      fprintf(f,
              ", \\\n     'validation.csv' skip 1 "
              "using (strcol(%d) eq \"ok\" ? $%d*1e6 : NaN):($%d*1e6) "
              "with points pt 7 ps 1.2 lc rgb \"#c03020\" title \"validation\"",
              vc[6], vc[h], vc[h + 3]);
    fputs("\nunset label 1\n", f);
  }
  fputs("unset multiplot\n", f);
  return close_out(&af);
}

static int sensitivity(const study_plot_info *in) {
  static const char *const sn[] = {"value", "pred_1x_m", "pred_2x_m", "pred_3x_m"};
  const char *on[STUDY_NV], *label[STUDY_NV], *what[STUDY_NV];
  char file[STUDY_NV][64];
  double scale[STUDY_NV];
  for (int j = 0; j < STUDY_NV; ++j) {
    on[j] = study_vars[j].key;
    label[j] = study_vars[j].plot_label;
    what[j] = study_vars[j].plot_what;
    scale[j] = study_vars[j].plot_scale;
    study_report_sensitivity_file(j, file[j], sizeof file[j]);
  }
  int oc[3], sc[3][4];
  span s[3][2];
  first_row opt = {{0}, 0};
  atomic_file af;
  if (scan_csv(in->dir, "optimum.csv", 3, on, oc, keep_first, &opt) < 0) return -1;
  for (int i = 0; i < 3; ++i) {
    if (!isfinite(opt.v[i])) {
      fprintf(stderr, ERR "%s/optimum.csv: %s is not a number\n", in->dir, on[i]);
      return -1;
    }
    span_init(&s[i][0]);
    span_init(&s[i][1]);
    span_add(&s[i][0], opt.v[i]); /* the marker stays inside the axis */
    if (scan_csv(in->dir, file[i], 4, sn, sc[i], add_sensitivity, s[i]) < 0) return -1;
  }
  FILE *f = script(in->dir, "sensitivity",
                   "The surrogates' 1X, 2X, 3X along each variable, the other two held at\n"
                   "# the optimum (dashed line; optimum.csv). Data: sensitivity_cs.csv,\n"
                   "# sensitivity_ka.csv, sensitivity_mu.csv (value in m, N/m, Pa s;\n"
                   "# amplitudes in m).",
                   1200, 500, &af);
  if (!f) return -1;
  multiplot(f, 1, 3, in->title);
  fputs("set ylabel \"predicted amplitude (µm)\"\n"
        "set key bmargin center horizontal samplen 2\n",
        f);
  for (int i = 0; i < 3; ++i) {
    const span *x = &s[i][0];
    const double o = opt.v[i] * scale[i];
    fprintf(f, "set title \"along the %s\"\nset xlabel \"%s\"\n", what[i], label[i]);
    /* a variable over more than a decade, all positive, is shown on a log
     * axis (as a logarithmic design range would be laid out) */
    if (x->nonpos == 0 && x->pos > 0 && x->hi >= 10 * x->lo) {
      axis(f, "x", x, scale[i], 1);
    } else {
      fputs("unset logscale x\nset xrange [*:*]\nset autoscale xfix\nset format x \"%g\"\n"
            "set xtics autofreq\n",
            f);
    }
    axis(f, "y", &s[i][1], 1e6, 1.3);
    /* the optimum's label on the side with more room */
    const double mid = x->nonpos == 0 && x->pos > 0 && x->hi >= 10 * x->lo
                           ? sqrt(x->lo * x->hi) * scale[i]
                           : 0.5 * (x->lo + x->hi) * scale[i];
    fprintf(f,
            "set arrow 1 from %.10g, graph 0 to %.10g, graph 1 nohead dt 2 lw 1.5 lc rgb "
            "\"#555555\"\n"
            "set label 1 \"optimum\" at first %.10g, graph 0.04 %s offset %s,0\n",
            o, o, o, o > mid ? "right" : "left", o > mid ? "-0.5" : "0.5");
    fputs("plot ", f);
    for (int h = 0; h < 3; ++h)
      fprintf(f,
              "%s'%s' skip 1 using ($%d*%g):($%d*1e6) with lines lw 2 lc rgb \"%s\" "
              "title \"%dX\"",
              h ? ", \\\n     " : "", file[i], sc[i][0], scale[i], sc[i][h + 1], HARM[h], h + 1);
    fputs("\nunset arrow 1\nunset label 1\n", f);
  }
  fputs("unset multiplot\n", f);
  return close_out(&af);
}

static int pareto(const study_plot_info *in) {
  static const char *const pn[] = {"pred_1x_m", "pred_2x_m", "pred_3x_m", "chosen"};
  static const int pair[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  int pc[4];
  pareto_scan p;
  atomic_file af;
  for (int h = 0; h < 3; ++h) span_init(&p.s[h]);
  p.chosen = 0;
  if (scan_csv(in->dir, "pareto.csv", 4, pn, pc, add_pareto, &p) < 0) return -1;
  FILE *f = script(in->dir, "pareto",
                   "The Pareto front of the predicted 1X, 2X, 3X, projected pairwise, with\n"
                   "# the chosen design (chosen = 1). Data: pareto.csv (amplitudes in m).",
                   1200, 500, &af);
  if (!f) return -1;
  multiplot(f, 1, 3, in->title);
  fputs("set size square\nset key bmargin center horizontal samplen 1\n", f);
  for (int k = 0; k < 3; ++k) {
    const int a = pair[k][0], b = pair[k][1];
    fprintf(f,
            "set title \"Pareto front: %dX and %dX\"\n"
            "set xlabel \"predicted %dX (µm)\"\n"
            "set ylabel \"predicted %dX (µm)\"\n",
            a + 1, b + 1, a + 1, b + 1);
    axis(f, "x", &p.s[a], 1e6, 1.3);
    axis(f, "y", &p.s[b], 1e6, 1.3);
    fprintf(f,
            "plot 'pareto.csv' skip 1 using ($%d*1e6):($%d*1e6) with points pt 7 ps 0.7 "
            "lc rgb \"%s\" title \"front\"",
            pc[a], pc[b], AFTER);
    if (p.chosen > 0)
      fprintf(f,
              ", \\\n     'pareto.csv' skip 1 using ($%d == 1 ? $%d*1e6 : NaN):($%d*1e6) "
              "with points pt 6 ps 2.5 lw 2 lc rgb \"%s\" title \"chosen design\"",
              pc[3], pc[a], pc[b], BEFORE);
    fputc('\n', f);
  }
  fputs("unset multiplot\n", f);
  return close_out(&af);
}

int study_plot_state(const study_plot_info *in) {
  typedef int (*figure_fn)(const study_plot_info *);
  static const struct {
    const char *name;
    figure_fn write;
  } fig[] = {{"spectra", spectra},
             {"phase", phase},
             {"surrogate", surrogate},
             {"sensitivity", sensitivity},
             {"pareto", pareto}};
  if (!in || !in->dir || !in->dir[0]) {
    fprintf(stderr, ERR "no directory\n");
    return -1;
  }
  if (strpbrk(in->dir, "\n\r")) { /* it would end gnuplot's `cd` command */
    fprintf(stderr, ERR "a line break in the directory name: %s\n", in->dir);
    return -1;
  }
  struct stat sb;
  if (stat(in->dir, &sb) != 0 || !S_ISDIR(sb.st_mode)) {
    fprintf(stderr, ERR "no directory %s\n", in->dir);
    return -1;
  }
  if (!study_plot_have_gnuplot()) {
    fprintf(stderr, ERR "gnuplot cannot be run (is it installed and on the PATH?)\n");
    return -1;
  }
  /* every figure is tried, so that one bad CSV costs only its own */
  int rc = 0;
  for (size_t i = 0; i < sizeof fig / sizeof fig[0]; ++i) {
    char png[PATH_LEN];
    if (fig[i].write == pareto && !in->has_pareto) continue;
    if (in->stop && *in->stop) return STUDY_PLOT_STOPPED; /* between two gnuplot runs */
    if (snprintf(png, sizeof png, "%s/%s.png", in->dir, fig[i].name) >= (int)sizeof png) {
      fprintf(stderr, ERR "path too long: %s/%s.png\n", in->dir, fig[i].name);
      rc = -1;
      continue;
    }
    remove(png); /* a figure left from an earlier run must not pass for this one */
    char gp[64];
    snprintf(gp, sizeof gp, "%s.gp", fig[i].name);
    snprintf(png, sizeof png, "%s.png", fig[i].name);
    const int drawn = fig[i].write(in) != 0 ? -1 : gnuplot_run(in->dir, gp, png, ERR);
    if (drawn == GNUPLOT_STOPPED) return STUDY_PLOT_STOPPED; /* the rest too */
    if (drawn != 0) rc = -1;
  }
  return rc;
}
