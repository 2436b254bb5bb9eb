/* rotorsfd — the figures of one state of the study report, drawn by gnuplot
 * from the CSVs the report leaves in the state's directory:
 *   spectra.png      spectra before and after, 1X/2X/3X and VC marked
 *                    (the paper's Figs 6/9, 10/13, 14/17);
 *   phase.png        orbits and phase portraits, before (top), after (bottom);
 *   surrogate.png    surrogate vs simulation, a panel per output (Figs 7, 11, 15);
 *   sensitivity.png  the surrogates along each variable about the optimum, a
 *                    column per variable, a row per unit of the outputs
 *                    (Figs 8, 12, 16);
 *   pareto.png       pairwise projections of the front (two or more
 *                    objectives; of the first four when there are more).
 * Every axis and legend takes the model's own names and units
 * (study_var_def, study_output_def); lengths in metres are drawn in µm.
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
  double v[2 * STUDY_MAX_OUTPUTS + 8];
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

/* A simulated value and its prediction (v[0], v[1]): one span over both,
 * where both are known, and the designs a log-log plot can show. */
typedef struct pair_scan {
  span s;
  long shown;
} pair_scan;

static void add_pair(void *ctx, const double *v) {
  pair_scan *p = ctx;
  if (isfinite(v[0]) && isfinite(v[1])) {
    span_add(&p->s, v[0]);
    span_add(&p->s, v[1]);
    p->shown += v[0] > 0 && v[1] > 0;
  }
}

/* A sensitivity row: the variable into s[0], the n outputs drawn into s[1]. */
typedef struct sens_scan {
  span s[2];
  int n;
} sens_scan;

static void add_sensitivity(void *ctx, const double *v) {
  sens_scan *c = ctx;
  span_add(&c->s[0], v[0]);
  for (int h = 1; h <= c->n; ++h) span_add(&c->s[1], v[h]);
}

typedef struct pareto_scan {
  span s[STUDY_MAX_OUTPUTS];
  int n;        /* objectives, then "chosen" in v[n] */
  long chosen;
} pareto_scan;

static void add_pareto(void *ctx, const double *v) {
  pareto_scan *p = ctx;
  for (int h = 0; h < p->n; ++h) span_add(&p->s[h], v[h]);
  if (v[p->n] == 1) ++p->chosen;
}

/* Time-series rows whose four channels are all numbers. */
static void count_full(void *ctx, const double *v) {
  *(long *)ctx += isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]) && isfinite(v[3]);
}

typedef struct first_row {
  double v[STUDY_MAX_VARS];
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

/* Colours: before/after and the outputs (the first three the harmonics'). */
static const char *const BEFORE = "#c03020", *const AFTER = "#1f4e9c";
enum { N_COLOURS = 8 };
static const char *const HARM[N_COLOURS] = {"#1f4e9c", "#c03020", "#2a9d3a", "#e08000",
                                            "#7b3294", "#008080", "#8c510a", "#555555"};

/* Output k on an axis: its scale (µm for metres) and its unit as the axis
 * says it, "(µm)", "(N)", or "" for none. */
static double out_scale(const study_output_def *o) { return strcmp(o->unit, "m") == 0 ? 1e6 : 1; }

static void out_unit(const study_output_def *o, char *buf, size_t n) {
  if (strcmp(o->unit, "m") == 0) snprintf(buf, n, " (µm)");
  else if (o->unit[0]) snprintf(buf, n, " (%s)", o->unit);
  else if (n) buf[0] = '\0';
}

/* What an output's axis calls its values: "amplitude" for a harmonic or an
 * orbit, else "value". */
static const char *out_what(const study_output_def *o) {
  return o->quantity == STUDY_Q_HARMONIC || o->quantity == STUDY_Q_ORBIT ? "amplitude" : "value";
}

/* Panels in rows of at most three. */
static int panel_cols(int n) { return n < 3 ? (n < 1 ? 1 : n) : 3; }
static int panel_rows(int n) { return (n + 2) / 3 < 1 ? 1 : (n + 2) / 3; }
static int fig_width(int cols) { return cols * 400 < 600 ? 600 : cols * 400; }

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
  static const char *const file[2] = {"phase_before.csv", "phase_after.csv"};
  static const char *const when[2] = {"before (the state's start design)", "after (optimum)"};
  int col[2][4];
  long rows[2];
  atomic_file af;
  const long spr[2] = {in->steps_per_rev_before, in->steps_per_rev};
  for (int i = 0; i < 2; ++i)
    if (spr[i] < 1) {
      fprintf(stderr, ERR "steps per revolution %ld: must be at least 1\n", spr[i]);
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
                   "# after (bottom). Data: phase_before.csv, phase_after.csv, the\n"
                   "# records' last revolutions (t, x, y, vx, vy in s, m, m, m/s, m/s).",
                   1000, 900, &af);
  if (!f) return -1;
  const char d = in->direction ? 'y' : 'x';
  fprintf(f,
          "# the lines use every step-th row (the records have %ld and %ld rows; 1:\n"
          "# all rows); the points are every rev-th row from the first, once per\n"
          "# revolution (a Poincare section: a few points periodic, a closed curve\n"
          "# or cloud quasi-periodic), each record at its own step\n"
          "step = %ld\n"
          "rev0 = %ld\n"
          "rev1 = %ld\n",
          rows[0], rows[1], step, spr[0], spr[1]);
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
            "     '%s' skip 1 every rev%d using ($%d*1e6):($%d*1e6) with points pt 7 ps 0.7 "
            "lc rgb \"%s\" title \"once per revolution\"\n"
            "set size noratio\n"
            "set title \"%s: phase portrait of %c\"\n"
            "set xlabel \"%c (µm)\"\n"
            "set ylabel \"d%c/dt (mm/s)\"\n"
            "plot '%s' skip 1 every step using ($%d*1e6):($%d*1e3) with lines lc rgb \"%s\" "
            "title \"%c, d%c/dt\", \\\n"
            "     '%s' skip 1 every rev%d using ($%d*1e6):($%d*1e3) with points pt 7 ps 0.7 "
            "lc rgb \"%s\" title \"once per revolution\"\n",
            when[i], file[i], c[0], c[1], AFTER, file[i], i, c[0], c[1], BEFORE, when[i], d, d, d,
            file[i], dc, vc, AFTER, d, d, file[i], i, dc, vc, BEFORE);
  }
  fputs("unset multiplot\n", f);
  return close_out(&af);
}

static int surrogate(const study_plot_info *in) {
  const study_settings *st = in->settings;
  const int n = (int)st->nout;
  pair_scan pd[STUDY_MAX_OUTPUTS], pv[STUDY_MAX_OUTPUTS]; /* the training and validation designs */
  int dc[STUDY_MAX_OUTPUTS][3], vc[STUDY_MAX_OUTPUTS][3];
  char col[6][160], unit[40];
  atomic_file af;
  for (int h = 0; h < n; ++h) {
    const char *dn[3] = {col[0], col[1], "status"}, *vn[3] = {col[2], col[3], "status"};
    study_report_output_column(st, (size_t)h, "sim", col[0], sizeof col[0]);
    study_report_output_column(st, (size_t)h, "loo", col[1], sizeof col[1]);
    study_report_output_column(st, (size_t)h, "sim", col[2], sizeof col[2]);
    study_report_output_column(st, (size_t)h, "pred", col[3], sizeof col[3]);
    span_init(&pd[h].s);
    span_init(&pv[h].s);
    pd[h].shown = pv[h].shown = 0;
    if (scan_csv(in->dir, "designs.csv", 3, dn, dc[h], add_pair, &pd[h]) < 0 ||
        scan_csv(in->dir, "validation.csv", 3, vn, vc[h], add_pair, &pv[h]) < 0)
      return -1;
  }
  const int cols = panel_cols(n), rows = panel_rows(n);
  FILE *f = script(in->dir, "surrogate",
                   "The surrogates of the outputs against the simulation: the training designs\n"
                   "# at their leave-one-out predictions (designs.csv, loo_*) and the validation\n"
                   "# designs (validation.csv, pred_*). Designs whose status is not \"ok\" are\n"
                   "# left out; so are values <= 0, which the log axes cannot show.",
                   fig_width(cols), 500 * rows, &af);
  if (!f) return -1;
  multiplot(f, rows, cols, in->title);
  fputs("set size square\n"
        "# a surrogate is seldom far above the simulation: the top left is free\n"
        "set key top left Left reverse samplen 1\n",
        f);
  for (int h = 0; h < n; ++h) {
    const study_output_def *o = &st->out[h];
    const double sc = out_scale(o);
    /* the same range on both axes, so that y = x is the diagonal; a set
     * with nothing to show is left out (gnuplot would warn) */
    const long nd = pd[h].shown, nv = pv[h].shown;
    span r = pd[h].s;
    r.lo = fmin(r.lo, pv[h].s.lo);
    r.hi = fmax(r.hi, pv[h].s.hi);
    r.pos += pv[h].s.pos;
    r.nonpos += pv[h].s.nonpos;
    out_unit(o, unit, sizeof unit);
    fputs("set title ", f);
    gp_title(f, o->name, NULL);
    fputs(" noenhanced\nset xlabel ", f);
    fprintf(f, "\"simulated %s", out_what(o));
    gp_chars(f, unit);
    fprintf(f, "\" noenhanced\nset ylabel \"surrogate prediction");
    gp_chars(f, unit);
    fputs("\" noenhanced\n", f);
    if (nd + nv == 0) {
      r.lo = 1e-9;
      r.hi = 1e-3;
      r.pos = 1;
      fputs("set label 1 \"no design to show\" at graph 0.5,0.5 center\n", f);
    }
    axis(f, "x", &r, sc, 1.5);
    axis(f, "y", &r, sc, 1.5);
    fputs("plot x with lines dt 2 lc rgb \"#555555\" title \"y = x\"", f);
    if (nd > 0)
      fprintf(f,
              ", \\\n     'designs.csv' skip 1 "
              "using (strcol(%d) eq \"ok\" ? $%d*%g : NaN):($%d*%g) "
              "with points pt 7 ps 0.6 lc rgb \"#999999\" title \"training (leave-one-out)\"",
              dc[h][2], dc[h][0], sc, dc[h][1], sc);
    if (nv > 0)
      fprintf(f,
              ", \\\n     'validation.csv' skip 1 "
              "using (strcol(%d) eq \"ok\" ? $%d*%g : NaN):($%d*%g) "
              "with points pt 7 ps 1.2 lc rgb \"#c03020\" title \"validation\"",
              vc[h][2], vc[h][0], sc, vc[h][1], sc);
    fputs("\nunset label 1\n", f);
  }
  fputs("unset multiplot\n", f);
  return close_out(&af);
}

/* The outputs in groups of one unit, in their order: group[k] for output k;
 * the number of groups. */
static int unit_groups(const study_settings *st, int group[STUDY_MAX_OUTPUTS]) {
  int ng = 0;
  for (size_t k = 0; k < st->nout; ++k) {
    group[k] = -1;
    for (size_t j = 0; j < k && group[k] < 0; ++j)
      if (strcmp(st->out[j].unit, st->out[k].unit) == 0) group[k] = group[j];
    if (group[k] < 0) group[k] = ng++;
  }
  return ng;
}

static int sensitivity(const study_plot_info *in) {
  const study_settings *st = in->settings;
  const int nv = (int)st->nv, no = (int)st->nout;
  int group[STUDY_MAX_OUTPUTS];
  const int ng = unit_groups(st, group);
  const char *on[STUDY_MAX_VARS] = {0};
  char file[STUDY_MAX_VARS][STUDY_NAME + 32];
  for (int j = 0; j < nv; ++j) {
    on[j] = st->var[j].key;
    study_report_sensitivity_file(st, (size_t)j, file[j], sizeof file[j]);
  }
  /* the columns of each group: "value", then its outputs' predictions */
  char colname[STUDY_MAX_OUTPUTS][160];
  const char *sn[STUDY_MAX_OUTPUTS][STUDY_MAX_OUTPUTS + 1];
  int members[STUDY_MAX_OUTPUTS][STUDY_MAX_OUTPUTS], nm[STUDY_MAX_OUTPUTS] = {0};
  for (int k = 0; k < no; ++k) {
    study_report_output_column(st, (size_t)k, "pred", colname[k], sizeof colname[k]);
    members[group[k]][nm[group[k]]++] = k;
  }
  for (int g = 0; g < ng; ++g) {
    sn[g][0] = "value";
    for (int m = 0; m < nm[g]; ++m) sn[g][1 + m] = colname[members[g][m]];
  }
  int sc[STUDY_MAX_VARS][STUDY_MAX_OUTPUTS][STUDY_MAX_OUTPUTS + 1];
  sens_scan ss[STUDY_MAX_VARS][STUDY_MAX_OUTPUTS];
  first_row opt = {{0}, 0};
  int oc[STUDY_MAX_VARS];
  atomic_file af;
  if (scan_csv(in->dir, "optimum.csv", nv, on, oc, keep_first, &opt) < 0) return -1;
  for (int i = 0; i < nv; ++i) {
    if (!isfinite(opt.v[i])) {
      fprintf(stderr, ERR "%s/optimum.csv: %s is not a number\n", in->dir, on[i]);
      return -1;
    }
    for (int g = 0; g < ng; ++g) {
      span_init(&ss[i][g].s[0]);
      span_init(&ss[i][g].s[1]);
      ss[i][g].n = nm[g];
      span_add(&ss[i][g].s[0], opt.v[i]); /* the marker stays inside the axis */
      if (scan_csv(in->dir, file[i], 1 + nm[g], sn[g], sc[i][g], add_sensitivity, &ss[i][g]) < 0)
        return -1;
    }
  }
  FILE *f = script(in->dir, "sensitivity",
                   "The surrogates' outputs along each variable, the others held at the\n"
                   "# optimum (dashed line; optimum.csv); a column per variable, a row per\n"
                   "# unit of the outputs. Data: sensitivity_<variable>.csv (the value in the\n"
                   "# variable's SI unit, then each output's prediction in its own).",
                   fig_width(nv), 500 * ng, &af);
  if (!f) return -1;
  multiplot(f, ng, nv, in->title);
  fputs("set key bmargin center horizontal samplen 2\n", f);
  for (int g = 0; g < ng; ++g) {
    const study_output_def *o0 = &st->out[members[g][0]];
    const double ys = out_scale(o0);
    int amp = 1;
    for (int m = 0; m < nm[g]; ++m) amp &= strcmp(out_what(&st->out[members[g][m]]), "amplitude") == 0;
    char unit[40];
    out_unit(o0, unit, sizeof unit);
    fprintf(f, "set ylabel \"predicted %s", amp ? "amplitude" : "value");
    gp_chars(f, unit);
    fputs("\" noenhanced\n", f);
    for (int i = 0; i < nv; ++i) {
      const span *x = &ss[i][g].s[0];
      const double scale = st->var[i].plot_scale > 0 ? st->var[i].plot_scale : 1;
      const double o = opt.v[i] * scale;
      fputs("set title \"along the ", f);
      gp_chars(f, st->var[i].plot_what[0] ? st->var[i].plot_what : st->var[i].symbol);
      fputs("\" noenhanced\nset xlabel \"", f);
      if (st->var[i].plot_label[0]) gp_chars(f, st->var[i].plot_label);
      else {
        gp_chars(f, st->var[i].symbol);
        if (st->var[i].unit[0]) fputs(" (", f), gp_chars(f, st->var[i].unit), fputs(")", f);
      }
      fputs("\" noenhanced\n", f);
      /* a variable over more than a decade, all positive, is shown on a log
       * axis (as a logarithmic design range would be laid out) */
      const int logx = x->nonpos == 0 && x->pos > 0 && x->hi >= 10 * x->lo;
      if (logx) {
        axis(f, "x", x, scale, 1);
      } else {
        fputs("unset logscale x\nset xrange [*:*]\nset autoscale xfix\nset format x \"%g\"\n"
              "set xtics autofreq\n",
              f);
      }
      axis(f, "y", &ss[i][g].s[1], ys, 1.3);
      /* the optimum's label on the side with more room */
      const double mid = logx ? sqrt(x->lo * x->hi) * scale : 0.5 * (x->lo + x->hi) * scale;
      fprintf(f,
              "set arrow 1 from %.10g, graph 0 to %.10g, graph 1 nohead dt 2 lw 1.5 lc rgb "
              "\"#555555\"\n"
              "set label 1 \"optimum\" at first %.10g, graph 0.04 %s offset %s,0\n",
              o, o, o, o > mid ? "right" : "left", o > mid ? "-0.5" : "0.5");
      fputs("plot ", f);
      for (int m = 0; m < nm[g]; ++m) {
        const int k = members[g][m];
        fprintf(f, "%s'", m ? ", \\\n     " : "");
        gp_chars(f, file[i]);
        fprintf(f, "' skip 1 using ($%d*%g):($%d*%g) with lines lw 2 lc rgb \"%s\" title ",
                sc[i][g][0], scale, sc[i][g][1 + m], ys, HARM[k % N_COLOURS]);
        gp_title(f, st->out[k].name, NULL);
        fputs(" noenhanced", f);
      }
      fputs("\nunset arrow 1\nunset label 1\n", f);
    }
  }
  fputs("unset multiplot\n", f);
  return close_out(&af);
}

/* The outputs that are the state's objectives, in their order: obj[], their
 * count. */
static int objectives_of(const study_plot_info *in, int obj[STUDY_MAX_OUTPUTS]) {
  const study_settings *st = in->settings;
  int n = 0;
  for (size_t k = 0; k < st->nout; ++k)
    if ((in->state < st->n_states ? st->state[in->state].role[k] : st->out[k].role) ==
        SFDOPT_STUDY_OBJECTIVE)
      obj[n++] = (int)k;
  return n;
}

/* Pairs of the first four objectives at most (six panels). */
enum { PARETO_MAX = 4 };

static int pareto(const study_plot_info *in) {
  const study_settings *st = in->settings;
  int obj[STUDY_MAX_OUTPUTS];
  const int nobj = objectives_of(in, obj);
  if (nobj < 2) {
    fprintf(stderr, ERR "%s: a Pareto front needs two objectives\n", in->dir);
    return -1;
  }
  const int shown = nobj < PARETO_MAX ? nobj : PARETO_MAX;
  char cols[PARETO_MAX][160];
  const char *pn[PARETO_MAX + 1];
  for (int h = 0; h < shown; ++h) {
    study_report_output_column(st, (size_t)obj[h], "pred", cols[h], sizeof cols[h]);
    pn[h] = cols[h];
  }
  pn[shown] = "chosen";
  int pc[PARETO_MAX + 1];
  pareto_scan p;
  atomic_file af;
  for (int h = 0; h < shown; ++h) span_init(&p.s[h]);
  p.n = shown;
  p.chosen = 0;
  if (scan_csv(in->dir, "pareto.csv", shown + 1, pn, pc, add_pareto, &p) < 0) return -1;
  const int npairs = shown * (shown - 1) / 2, ncol = panel_cols(npairs), nrow = panel_rows(npairs);
  FILE *f = script(in->dir, "pareto",
                   "The Pareto front of the predicted objectives, projected pairwise, with\n"
                   "# the chosen design (chosen = 1). Data: pareto.csv (each output in its unit).",
                   fig_width(ncol), 500 * nrow, &af);
  if (!f) return -1;
  char title[512];
  if (nobj > PARETO_MAX)
    snprintf(title, sizeof title, "%s (the first %d of %d objectives; pareto.csv has all)",
             in->title ? in->title : "", PARETO_MAX, nobj);
  else
    snprintf(title, sizeof title, "%s", in->title ? in->title : "");
  multiplot(f, nrow, ncol, title);
  fputs("set size square\nset key bmargin center horizontal samplen 1\n", f);
  for (int a = 0; a < shown; ++a)
    for (int b = a + 1; b < shown; ++b) {
      const study_output_def *oa = &st->out[obj[a]], *ob = &st->out[obj[b]];
      const double sa = out_scale(oa), sb = out_scale(ob);
      char ua[40], ub[40];
      out_unit(oa, ua, sizeof ua);
      out_unit(ob, ub, sizeof ub);
      fputs("set title \"Pareto front: ", f);
      gp_chars(f, oa->name);
      fputs(" and ", f);
      gp_chars(f, ob->name);
      fputs("\" noenhanced\nset xlabel \"predicted ", f);
      gp_chars(f, oa->name);
      gp_chars(f, ua);
      fputs("\" noenhanced\nset ylabel \"predicted ", f);
      gp_chars(f, ob->name);
      gp_chars(f, ub);
      fputs("\" noenhanced\n", f);
      axis(f, "x", &p.s[a], sa, 1.3);
      axis(f, "y", &p.s[b], sb, 1.3);
      fprintf(f,
              "plot 'pareto.csv' skip 1 using ($%d*%g):($%d*%g) with points pt 7 ps 0.7 "
              "lc rgb \"%s\" title \"front\"",
              pc[a], sa, pc[b], sb, AFTER);
      if (p.chosen > 0)
        fprintf(f,
                ", \\\n     'pareto.csv' skip 1 using ($%d == 1 ? $%d*%g : NaN):($%d*%g) "
                "with points pt 6 ps 2.5 lw 2 lc rgb \"%s\" title \"chosen design\"",
                pc[shown], pc[a], sa, pc[b], sb, BEFORE);
      fputc('\n', f);
    }
  fputs("unset multiplot\n", f);
  return close_out(&af);
}

/* The objectives' largest validation errors against the training designs,
 * round by round (infill.csv), with the target. */
static int infill(const study_plot_info *in) {
  const study_settings *st = in->settings;
  int obj[STUDY_MAX_OUTPUTS];
  const int nobj = objectives_of(in, obj);
  char cols[STUDY_MAX_OUTPUTS][160];
  const char *names[1 + STUDY_MAX_OUTPUTS] = {"designs"};
  for (int h = 0; h < nobj; ++h) {
    study_report_error_column(st, (size_t)obj[h], cols[h], sizeof cols[h]);
    names[1 + h] = cols[h];
  }
  int c[1 + STUDY_MAX_OUTPUTS];
  if (scan_csv(in->dir, "infill.csv", 1 + nobj, names, c, NULL, NULL) < 0) return -1;
  atomic_file af;
  FILE *f = script(in->dir, "infill",
                   "The objectives' largest relative validation errors against the number of\n"
                   "# training designs: the first hypercube, then each infill round (infill.csv,\n"
                   "# max_error_*, fractions), and the target (dashed).",
                   700, 500, &af);
  if (!f) return -1;
  fputs("set title ", f);
  gp_title(f, in->title, "validation error against the designs");
  fprintf(f, " noenhanced\nset xlabel \"training designs\"\n"
             "set ylabel \"largest relative validation error (%%)\"\n"
             "set logscale y\nset format y \"%%g\"\nset key outside right top samplen 2\n"
             "plot %.10g with lines dt 2 lw 1.5 lc rgb \"#555555\" title \"target\"",
          100 * st->infill_target);
  for (int h = 0; h < nobj; ++h) {
    /* a zero error has no place on the log axis */
    fprintf(f, ", \\\n     'infill.csv' skip 1 using %d:($%d > 0 ? 100*$%d : NaN) "
               "with linespoints pt 7 ps 0.8 lw 2 lc rgb \"%s\" title ",
            c[0], c[1 + h], c[1 + h], HARM[obj[h] % N_COLOURS]);
    gp_title(f, st->out[obj[h]].name, NULL);
    fputs(" noenhanced", f);
  }
  fputc('\n', f);
  return close_out(&af);
}

int study_plot_state_scripts(const study_plot_info *in, gnuplot_job *jobs, size_t *n) {
  typedef int (*figure_fn)(const study_plot_info *);
  static const struct {
    const char *name, *gp, *png;
    figure_fn write;
  } fig[STUDY_PLOT_FIGURES] = {{"spectra", "spectra.gp", "spectra.png", spectra},
                               {"phase", "phase.gp", "phase.png", phase},
                               {"surrogate", "surrogate.gp", "surrogate.png", surrogate},
                               {"sensitivity", "sensitivity.gp", "sensitivity.png", sensitivity},
                               {"pareto", "pareto.gp", "pareto.png", pareto},
                               {"infill", "infill.gp", "infill.png", infill}};
  if (!in || !in->dir || !in->dir[0]) {
    fprintf(stderr, ERR "no directory\n");
    return -1;
  }
  if (!in->settings || in->settings->nv < 1 || in->settings->nv > STUDY_MAX_VARS ||
      in->settings->nout < 1 || in->settings->nout > STUDY_MAX_OUTPUTS) {
    fprintf(stderr, ERR "no study settings (variables and outputs) to label the figures\n");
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
  for (size_t i = 0; i < STUDY_PLOT_FIGURES; ++i) {
    char png[PATH_LEN];
    if (fig[i].write == pareto && !in->has_pareto) continue;
    if (fig[i].write == infill && !in->has_infill) continue;
    if (snprintf(png, sizeof png, "%s/%s", in->dir, fig[i].png) >= (int)sizeof png) {
      fprintf(stderr, ERR "path too long: %s/%s\n", in->dir, fig[i].png);
      rc = -1;
      continue;
    }
    remove(png); /* a figure left from an earlier run must not pass for this one */
    if (fig[i].write(in) != 0) {
      rc = -1;
      continue;
    }
    jobs[*n].dir = in->dir;
    jobs[*n].script = fig[i].gp;
    jobs[*n].png = fig[i].png;
    jobs[*n].rc = GNUPLOT_NOT_RUN;
    ++*n;
  }
  return rc;
}

int study_plot_state(const study_plot_info *in) {
  gnuplot_job jobs[STUDY_PLOT_FIGURES];
  size_t n = 0;
  if (in && in->stop && *in->stop) return STUDY_PLOT_STOPPED;
  int rc = study_plot_state_scripts(in, jobs, &n);
  const int drawn = gnuplot_run_jobs(jobs, n, 1, ERR);
  if (drawn == GNUPLOT_STOPPED) return STUDY_PLOT_STOPPED;
  return drawn != 0 ? -1 : rc;
}
