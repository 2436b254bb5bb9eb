/* The step and the record length from the accuracy wanted on the harmonics
 * (RSFD_SIM_HARMONIC_TOL; docs/simulation.md, "Step and record from the
 * accuracy wanted").
 *
 * A run is made of stages (sim.c, rsfd_sim_stage_run), each ending its
 * transient when the motion has settled. Two estimates decide:
 *   - the record's: the lines by the rectangular window (the ones the run
 *     gives) against the same record's by the Hann window. For a periodic
 *     motion whose lines all fall on bins at least two apart the two are
 *     the same (sim.h, spectrum.h: Hann keeps a bin-centred line and moves
 *     nothing into a bin two or more away); a line off its bin (a
 *     non-synchronous motion) leaks into the rectangular window's lines as
 *     1 / (pi d) at d bins, into Hann's as about 1 / (pi d^3), and a motion
 *     that has not settled weighs differently in the two, so their
 *     difference is about the rectangular window's error;
 *   - the step's: RK4's global error goes as h^4, so with the lines A(N) at
 *     N steps per revolution and A(2N) at 2N, A(2N)'s error is about
 *     |A(2N) - A(N)| / 15 (Richardson).
 * Each stage goes on from the last one's end state at a whole revolution,
 * where the shaft angle and the time are the same, so only the change of
 * orbit with the step is a transient for the next stage. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/mathconst.h"
#include "model/model_internal.h"
#include "rotorsfd/bearing.h"
#include "rotorsfd/spectrum.h"
#include "rotorsfd/status.h"
#include "sim_internal.h"

#define MAX_LINES 16        /* 1X, 2X, 3X and up to 13 distinct VC orders */
#define BIN_OFFSET 1e-3     /* a VC line counts as on a bin within this fraction of one */
#define RICHARDSON 15.0     /* 2^4 - 1: RK4's error ratio when the step halves, less one */
#define MAX_STEPS_PER_REV 65536

/* The lines: orders 1, 2, 3, then each enabled ball bearing's VC order
 * (balls x cage ratio) once. */
static int line_orders(rsfd_model *m, double *order) {
  int n = 0;
  for (int k = 1; k <= 3; ++k) order[n++] = k;
  for (int i = 0; i < m->nel && n < MAX_LINES; ++i) {
    if (!m->el[i].enabled || m->el[i].kind != RSFD_ELEMENT_BEARING) continue;
    const rsfd_bearing *b = rsfd_model_bearing(m, i);
    double balls = 0, ratio = 0;
    if (!b || rsfd_bearing_get(b, RSFD_BEARING_BALLS, &balls) != RSFD_OK ||
        rsfd_bearing_get_cage_ratio(b, &ratio) != RSFD_OK)
      continue;
    const double v = balls * ratio;
    int seen = !(v > 0) || !isfinite(v);
    for (int j = 0; j < n && !seen; ++j) seen = fabs(order[j] - v) <= 1e-12 * v;
    if (!seen) order[n++] = v;
  }
  return n;
}

/* The fewest revolutions q (1 .. qmax) in which order v makes a whole number
 * of periods to within BIN_OFFSET, or where none does, the q with the
 * smallest offset. */
static long long bin_revs(double v, long long qmax) {
  long long best = 1;
  double off_best = 1;
  for (long long q = 1; q <= qmax; ++q) {
    const double f = (double)q * v, off = fabs(f - nearbyint(f));
    if (off <= BIN_OFFSET) return q;
    if (off < off_best) off_best = off, best = q;
  }
  return best;
}

static long long gcd_ll(long long a, long long b) {
  while (b) {
    const long long t = a % b;
    a = b;
    b = t;
  }
  return a;
}

/* The fewest revolutions that put every line on a bin (their least common
 * multiple, kept to at most qmax) and the lines at least two bins apart (so
 * that the Hann window mixes none of them), a multiple of the first. */
static long long record_base(const double *order, int n, long long qmax) {
  long long q = 1;
  for (int i = 0; i < n; ++i) {
    const long long qi = bin_revs(order[i], qmax);
    const long long l = q / gcd_ll(q, qi) * qi;
    if (l > qmax) break;
    q = l;
  }
  double gap = INFINITY;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) gap = fmin(gap, fabs(order[i] - order[j]));
  const double need = isfinite(gap) && gap > 0 ? ceil(2.0 / gap - 1e-9) : 1;
  const double reps = ceil(need / (double)q);
  return reps * (double)q <= (double)qmax ? (long long)reps * q : q;
}

/* The lines' phasors in both directions of record 0 over its first n
 * samples by the window, referred to t = 0 (the phasor from the record's start t0 turned
 * back by order w t0), so that records of different stages compare:
 * c[2 (2 l + d) + 0..1]. */
static int line_phasors(const rsfd_sim *s, const double *order, int nl, size_t n,
                        rsfd_window window, double *c) {
  const double w = s->m->v[RSFD_MODEL_SPEED];
  for (int d = 0; d < 2; ++d) {
    const double *x = NULL;
    size_t have = 0;
    double t0 = 0, dt = 0;
    int rc = rsfd_sim_record_data(s, 0, (rsfd_channel)d, &x, &have);
    if (rc == RSFD_OK) rc = rsfd_sim_record_timing(s, 0, &t0, &dt);
    if (rc != RSFD_OK || have < n) return RSFD_EINVAL;
    for (int l = 0; l < nl; ++l) {
      double p[2];
      if ((rc = rsfd_spectrum_phasor_at(x, n, dt, order[l] * w, window, p)) != RSFD_OK)
        return rc;
      const double ph = -fmod(order[l] * w * t0, RSFD_TWO_PI), cs = cos(ph), sn = sin(ph);
      double *o = &c[2 * (2 * l + d)];
      o[0] = p[0] * cs - p[1] * sn;
      o[1] = p[0] * sn + p[1] * cs;
    }
  }
  return RSFD_OK;
}

/* The largest |a - b| (complex, n phasors) over its allowed error
 * max(tol |a|, floor), divided by div. */
static double worst(const double *a, const double *b, int n, double tol, double floor,
                    double div) {
  double e = 0;
  for (int i = 0; i < n; ++i) {
    const double allow = fmax(tol * hypot(a[2 * i], a[2 * i + 1]), floor);
    const double r = hypot(a[2 * i] - b[2 * i], a[2 * i + 1] - b[2 * i + 1]) / div;
    const double q = allow > 0 ? r / allow : (r > 0 ? INFINITY : 0);
    if (!(q <= e)) e = q;
  }
  return e;
}

int rsfd_sim_run_accurate(rsfd_sim *s, double wall0) {
  rsfd_model *m = s->m;
  const double tol = s->v[RSFD_SIM_HARMONIC_TOL], floor = s->v[RSFD_SIM_HARMONIC_FLOOR];
  const long long rmin = (long long)s->v[RSFD_SIM_RECORD_REVS];
  long long rmax = (long long)s->v[RSFD_SIM_HARMONIC_MAX_REVS];
  const long long tmax = (long long)s->v[RSFD_SIM_TRANSIENT_REVS];
  long long spr = (long long)s->v[RSFD_SIM_STEPS_PER_REV];
  double order[MAX_LINES];
  const int nl = line_orders(m, order), na = 2 * nl;
  const long long q = record_base(order, nl, rmax);
  long long revs = q * ((rmin + q - 1) / q); /* >= rmin, a multiple of q */
  if (revs > rmax) rmax = revs; /* the fewest asked for win over the bound */
  const size_t ny = (size_t)(4 * m->nst);
  double *y = malloc(ny * sizeof *y);
  if (!y) {
    rsfd_errmsg_set(s->msg, "rsfd_sim_run: out of memory");
    return RSFD_ENOMEM;
  }
  double a[4 * MAX_LINES], hann[4 * MAX_LINES], prev[4 * MAX_LINES];
  const double auto_was = s->v[RSFD_SIM_TRANSIENT_AUTO];
  s->v[RSFD_SIM_TRANSIENT_AUTO] = 1; /* the stages end their transients when settled */
  int rc = RSFD_OK, have_prev = 0, longer = 0;
  long long rev = 0; /* the revolution the next stage starts at (0: the start state) */
  double err = INFINITY, pf = 0, settled = -1, transient = 0;
  for (;;) {
    const double pf1 = 1.0 - 0.5 * (1.0 - pf); /* each stage takes half of what is left */
    /* a longer record at the same step goes on from a motion already settled
     * (or at its most transient revolutions): no new transient */
    const rsfd_sim_stage st = {spr, rev, longer ? 0 : tmax, revs, pf, pf1, wall0};
    pf = pf1;
    rc = rsfd_sim_stage_run(s, &st, y);
    if (rc == RSFD_ETOUCH || rc == RSFD_EDIVERGED) {
      /* too coarse a step can throw the motion off. A stage from the start
       * state has had the step check (sim.h): afresh with the steps it
       * suggests, at least twice these, or the failure stands. A stage that
       * went on from an earlier one has not: once afresh at the same step,
       * for the check to decide */
      const double sug = s->stat[RSFD_SIM_STAT_SUGGESTED_STEPS_PER_REV];
      const long long next = rev > 0 ? spr : sug > 2 * spr ? (long long)sug : 2 * spr;
      if ((rev > 0 || sug > 0) && next <= MAX_STEPS_PER_REV) {
        spr = next;
        rev = 0;
        have_prev = longer = 0;
        continue;
      }
    }
    if (rc != RSFD_OK) break;
    if (longer) { /* the run's transient is the one before the shorter record */
      s->stat[RSFD_SIM_STAT_SETTLED] = settled;
      s->stat[RSFD_SIM_STAT_TRANSIENT_REVS] = transient;
    }
    settled = s->stat[RSFD_SIM_STAT_SETTLED];
    transient = s->stat[RSFD_SIM_STAT_TRANSIENT_REVS];
    rev += (longer ? 0 : (long long)transient) + revs;
    longer = 0;
    const size_t n = (size_t)(revs * spr);
    if ((rc = line_phasors(s, order, nl, n, RSFD_WINDOW_RECTANGULAR, a)) != RSFD_OK ||
        (rc = line_phasors(s, order, nl, n, RSFD_WINDOW_HANN, hann)) != RSFD_OK) {
      rsfd_errmsg_set(s->msg, "rsfd_sim_run: the harmonics of the record: %s",
                      rsfd_strerror(rc));
      break;
    }
    const double erec = worst(a, hann, na, tol, floor, 1.0);
    if (erec > 1 && 2 * revs <= rmax) {
      /* the record is too short for the motion: twice as long, same step */
      revs *= 2;
      have_prev = 0;
      longer = 1;
      continue;
    }
    const double estep = have_prev ? worst(a, prev, na, tol, floor, RICHARDSON) : INFINITY;
    err = fmax(estep, erec);
    if (estep <= 1 || 2 * spr > MAX_STEPS_PER_REV) break;
    memcpy(prev, a, (size_t)(2 * na) * sizeof *prev);
    have_prev = 1;
    spr *= 2;
  }
  s->v[RSFD_SIM_TRANSIENT_AUTO] = auto_was;
  free(y);
  if (rc == RSFD_OK) {
    s->stat[RSFD_SIM_STAT_HARMONIC_ERROR] = err;
    if (s->progress) (void)s->progress(s->progress_ud, 1.0); /* the run is done either way */
  }
  return rc;
}
