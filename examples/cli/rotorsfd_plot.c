/* rotorsfd — the figures of `rotorsfd simulate --plot DIR`, drawn by gnuplot
 * like the paper's Figures 6, 10 and 14:
 *   spectrum.png  amplitude spectrum of the response up to 6X, with the 1X,
 *                 2X, 3X and VC lines marked (spectrum.gp, spectrum.dat);
 *   phase.png     the orbit x-y of the response station and the phase
 *                 portrait of the response direction over the record's last
 *                 20 revolutions (phase.gp, phase.dat).
 * The scripts and data files stay in DIR and are self-contained: edit a
 * script and rerun `cd DIR && gnuplot spectrum.gp` to restyle a figure. */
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
#include "rotorsfd_cli.h"

/* Highest order in the spectrum figure. */
#define PLOT_MAX_ORDER 6.25
/* Revolutions the phase figure shows, the record's last: a steady orbit
 * repeats, and gnuplot over a long record's millions of points takes minutes
 * (20,000 revolutions: over 10 minutes at 2.8 GB) for the same picture. */
#define PLOT_PHASE_REVS 20

int cli_have_gnuplot(void) { return gnuplot_available(); }


/* A gnuplot double-quoted string literal of s (backslashes and quotes escaped). */
static void gp_string(FILE *f, const char *s) {
  fputc('"', f);
  for (; *s; ++s) {
    if (*s == '"' || *s == '\\') fputc('\\', f);
    fputc(*s, f);
  }
  fputc('"', f);
}

static void title(FILE *f, const cli_report *r, const char *what) {
  char t[512];
  snprintf(t, sizeof t, "%s, %s %s - %s%s%s", what, r->station_name, r->direction ? "y" : "x",
           r->opt->model_path ? r->opt->model_path : "reference model",
           r->state_name ? ", " : "", r->state_name ? r->state_name : "");
  fputs("set title ", f);
  gp_string(f, t);
  fputs(" noenhanced\n", f);
}

#define PREFIX "rotorsfd simulate: --plot: "

/* DIR/name under a temporary name until close_out (atomic_file.h). */
static FILE *open_out(const char *dir, const char *name, atomic_file *a) {
  return atomic_file_open(a, dir, name, PREFIX) ? NULL : a->f;
}

static int close_out(atomic_file *a) { return atomic_file_commit(a); }

/* spectrum.dat and spectrum.gp */
static int spectrum_files(const cli_report *r, const char *dir, const double *y, size_t n,
                          double dt) {
  atomic_file af;
  const size_t nb = n / 2 + 1;
  double *amp = malloc(nb * sizeof *amp);
  if (!amp) {
    fprintf(stderr, PREFIX "out of memory\n");
    return -1;
  }
  int rc = rsfd_spectrum_amplitudes(y, n, (rsfd_window)r->opt->window, amp);
  if (rc != RSFD_OK) {
    fprintf(stderr, PREFIX "the spectrum: %s\n", rsfd_strerror(rc));
    free(amp);
    return -1;
  }
  FILE *f = open_out(dir, "spectrum.dat", &af);
  if (!f) {
    free(amp);
    return -1;
  }
  double top = 0;
  fputs("# order (frequency / shaft frequency), amplitude (m): single-sided peak, mean removed\n",
        f);
  for (size_t k = 1; k < nb; ++k) {
    const double order = rsfd_spectrum_bin_frequency(k, n, dt) / r->speed;
    if (order > PLOT_MAX_ORDER) break;
    fprintf(f, "%.10g %.10g\n", order, amp[k]);
    if (amp[k] > top) top = amp[k];
  }
  free(amp);
  if (close_out(&af)) return -1;
  if (!(top > 0)) top = 1e-6;

  if (!(f = open_out(dir, "spectrum.gp", &af))) return -1;
  fputs("# Amplitude spectrum of the response, written by `rotorsfd simulate --plot`.\n"
        "# Data: spectrum.dat (order, amplitude in m). Rerun: gnuplot spectrum.gp\n",
        f);
  gnuplot_terminal(f, 1000, 600);
  gnuplot_output(f, "spectrum.png");
  title(f, r, "Amplitude spectrum");
  fprintf(f,
          "set xlabel \"frequency / shaft frequency (order)\"\n"
          "set ylabel \"amplitude (m)\"\n"
          "set xrange [0:%g]\n"
          "set xtics 1\n"
          "set mxtics 2\n"
          "# a logarithmic amplitude axis shows 2X, 3X and VC beside 1X;\n"
          "# 'unset logscale y; set yrange [0:*]; set format y \"%%g\"' gives a linear one\n"
          "set logscale y\n"
          "set format y \"10^{%%L}\"\n"
          "set yrange [%.3g:%.3g]\n"
          "set grid xtics ytics lc rgb \"#dddddd\"\n"
          "set key top right\n",
          PLOT_MAX_ORDER, top * 1e-7, top * 5);
  /* the marked lines: 1X, 2X, 3X and VC (labelled to its left: it lies
   * close to 3X) */
  const int vc = r->bearing >= 0 && isfinite(r->vc_order) && r->vc_order <= PLOT_MAX_ORDER;
  fputs("$harmonics << EOD\n", f);
  for (int k = 0; k < 3; ++k) fprintf(f, "%d %.10g \"%dX\"\n", k + 1, r->harmonic[k], k + 1);
  fputs("EOD\n$vc << EOD\n", f);
  if (vc) fprintf(f, "%.10g %.10g \"VC %.3gX\"\n", r->vc_order, r->vc_amplitude, r->vc_order);
  fputs("EOD\n", f);
  for (int k = 0; k < 3; ++k)
    fprintf(f, "set arrow from %d, graph 0 to %d, graph 1 nohead dt 2 lc rgb \"#999999\"\n",
            k + 1, k + 1);
  if (vc)
    fprintf(f, "set arrow from %.10g, graph 0 to %.10g, graph 1 nohead dt 3 lc rgb \"#c03020\"\n",
            r->vc_order, r->vc_order);
  fputs("plot 'spectrum.dat' using 1:2 with lines lw 1.5 lc rgb \"#1f4e9c\" title \"amplitude\", \\\n"
        "     $harmonics using 1:2 with points pt 7 ps 1.2 lc rgb \"#c03020\" title \"1X, 2X, 3X\", \\\n"
        "     $harmonics using 1:2:3 with labels offset 0,1.2 notitle",
        f);
  if (vc)
    fputs(", \\\n"
          "     $vc using 1:2 with points pt 5 ps 1.2 lc rgb \"#e08000\" title \"VC\", \\\n"
          "     $vc using 1:2:3 with labels right offset -1,0.8 notitle",
          f);
  fputc('\n', f);
  return close_out(&af);
}

/* phase.dat and phase.gp */
static int phase_files(const cli_report *r, const char *dir, const double *const ch[4], size_t n,
                       double t0, double dt) {
  atomic_file af;
  FILE *f = open_out(dir, "phase.dat", &af);
  if (!f) return -1;
  /* the last PLOT_PHASE_REVS revolutions, from a revolution boundary of the
   * record (which starts on one), so that `every rev` marks the section */
  const size_t spr = r->steps_per_rev > 0 ? (size_t)r->steps_per_rev : 1;
  const size_t keep = (size_t)PLOT_PHASE_REVS * spr;
  const size_t first = n > keep ? (n - keep) / spr * spr : 0;
  fprintf(f, "# t (s), x (m), y (m), vx (m/s), vy (m/s) of the response station: the last %zu "
             "of %zu recorded revolutions\n",
          (n - first) / spr, n / spr);
  for (size_t i = first; i < n; ++i)
    fprintf(f, "%.12g %.10g %.10g %.10g %.10g\n", t0 + (double)i * dt, ch[0][i], ch[1][i],
            ch[2][i], ch[3][i]);
  if (close_out(&af)) return -1;

  const char d = r->direction ? 'y' : 'x';
  const int col = r->direction ? 3 : 2, vcol = r->direction ? 5 : 4;
  if (!(f = open_out(dir, "phase.gp", &af))) return -1;
  fputs("# Orbit and phase portrait of the response station, written by\n"
        "# `rotorsfd simulate --plot`. Data: phase.dat (t, x, y, vx, vy in s, m, m/s).\n"
        "# Rerun: gnuplot phase.gp\n",
        f);
  gnuplot_terminal(f, 1200, 600);
  gnuplot_output(f, "phase.png");
  fprintf(f, "# points once per revolution (a Poincare section): every %ld samples\n"
             "rev = %ld\n",
          r->steps_per_rev, r->steps_per_rev);
  fputs("set multiplot layout 1,2\n", f);
  title(f, r, "Orbit");
  fputs("set size ratio -1\n"
        "set xlabel \"x (µm)\"\n"
        "set ylabel \"y (µm)\"\n"
        "set grid lc rgb \"#dddddd\"\n"
        "set key tmargin right horizontal\n"
        "plot 'phase.dat' using ($2*1e6):($3*1e6) with lines lc rgb \"#1f4e9c\" title \"orbit\", \\\n"
        "     '' every rev using ($2*1e6):($3*1e6) with points pt 7 ps 0.8 lc rgb \"#c03020\" "
        "title \"once per revolution\"\n"
        "set size noratio\n",
        f);
  title(f, r, "Phase portrait");
  fprintf(f,
          "set xlabel \"%c (µm)\"\n"
          "set ylabel \"d%c/dt (mm/s)\"\n"
          "plot 'phase.dat' using ($%d*1e6):($%d*1e3) with lines lc rgb \"#1f4e9c\" title \"%c, d%c/dt\", \\\n"
          "     '' every rev using ($%d*1e6):($%d*1e3) with points pt 7 ps 0.8 lc rgb \"#c03020\" "
          "title \"once per revolution\"\n"
          "unset multiplot\n",
          d, d, col, vcol, d, d, col, vcol);
  return close_out(&af);
}

int cli_write_plots(const cli_report *r, const char *dir) {
  const double *ch[4];
  size_t n = 0;
  double t0 = 0, dt = 0;
  for (int c = 0; c < 4; ++c)
    if (rsfd_sim_record_data(r->sim, 0, (rsfd_channel)c, &ch[c], &n) != RSFD_OK || !ch[c] ||
        n < 2) {
      fprintf(stderr, PREFIX "the run recorded nothing\n");
      return -1;
    }
  rsfd_sim_record_timing(r->sim, 0, &t0, &dt);
  if (spectrum_files(r, dir, ch[r->direction], n, dt) || phase_files(r, dir, ch, n, t0, dt))
    return -1;
  if (gnuplot_run(dir, "spectrum.gp", "spectrum.png", PREFIX) ||
      gnuplot_run(dir, "phase.gp", "phase.png", PREFIX))
    return -1;
  return 0;
}
