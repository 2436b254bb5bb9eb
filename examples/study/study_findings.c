/* The paper's findings measured on the study's results (study_findings.h,
 * docs/study.md). */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "study_findings.h"
#include "study_paper.h"

#define PI 3.14159265358979323846

/* ---- measures ---------------------------------------------------------------- */

double study_ac_power(const double *x, size_t n) {
  if (!x || n < 2) return NAN;
  double mean = 0, p = 0;
  for (size_t j = 0; j < n; ++j) mean += x[j];
  mean /= (double)n;
  for (size_t j = 0; j < n; ++j) p += (x[j] - mean) * (x[j] - mean);
  return p / (double)n;
}

size_t study_line_denominator(double order, size_t max_q) {
  if (!(order > 0) || !isfinite(order)) return 1;
  for (size_t q = 1; q <= max_q; ++q) {
    const double v = order * (double)q;
    if (fabs(v - round(v)) <= 1e-9 * fmax(1, v)) return q;
  }
  return 0;
}

double study_offline_share(const double *x, size_t n, size_t revs, size_t q, size_t halfwidth) {
  if (!x || n < 2 || q == 0 || revs == 0 || revs % q) return NAN;
  const size_t nb = n / 2 + 1, gap = revs / q; /* bins from one line to the next */
  double *amp = malloc(sizeof(double) * nb);
  if (!amp || rsfd_spectrum_amplitudes(x, n, RSFD_WINDOW_RECTANGULAR, amp) != RSFD_OK) {
    free(amp);
    return NAN;
  }
  double total = 0, off = 0;
  for (size_t k = 1; k < nb; ++k) {
    const double p = (n % 2 == 0 && k == n / 2) ? amp[k] * amp[k] : amp[k] * amp[k] / 2;
    const size_t r = k % gap;
    total += p;
    if (r > halfwidth && gap - r > halfwidth) off += p;
  }
  free(amp);
  return total > 0 ? off / total : NAN;
}

double study_poincare_spread(const double *x, const double *y, size_t n, size_t per_rev) {
  if (!x || !y || per_rev == 0 || n <= per_rev) return NAN;
  double cx = 0, cy = 0, far = 0;
  size_t m = 0;
  for (size_t j = 0; j < n; j += per_rev, ++m) cx += x[j], cy += y[j];
  cx /= (double)m;
  cy /= (double)m;
  for (size_t j = 0; j < n; j += per_rev) {
    const double d = hypot(x[j] - cx, y[j] - cy);
    if (!(d <= far)) far = d; /* a NaN sample makes the spread NaN */
  }
  return far;
}

/* Twice the signed area of the triangle a, b, c. */
static double orient(const double *a, const double *b, const double *c) {
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

static int opposite(double s, double t) { return (s > 0 && t < 0) || (s < 0 && t > 0); }

long study_curve_crossings(const double *U, const double *V, int nh, size_t m) {
  if (!U || !V || m < 4 || nh < 1) return -1;
  for (int k = 0; k < 2 * nh; ++k)
    if (!isfinite(U[k]) || !isfinite(V[k])) return -1;
  double *p = malloc(sizeof(double) * 2 * m), su = 0, sv = 0;
  if (!p) return -1;
  for (size_t i = 0; i < m; ++i) {
    /* half a step off th = 0, so that a symmetric curve's crossing does
     * not fall on a vertex */
    const double th = 2 * PI * ((double)i + 0.5) / (double)m;
    double u = 0, v = 0;
    for (int k = 0; k < nh; ++k) {
      const double c = cos((k + 1) * th), s = sin((k + 1) * th);
      u += U[2 * k] * c - U[2 * k + 1] * s;
      v += V[2 * k] * c - V[2 * k + 1] * s;
    }
    p[2 * i] = u;
    p[2 * i + 1] = v;
    su = fmax(su, fabs(u));
    sv = fmax(sv, fabs(v));
  }
  for (size_t i = 0; i < m; ++i) {
    if (su > 0) p[2 * i] /= su;
    if (sv > 0) p[2 * i + 1] /= sv;
  }
  long count = 0;
  for (size_t i = 0; i < m; ++i) {
    const double *a = &p[2 * i], *b = &p[2 * ((i + 1) % m)];
    for (size_t j = i + 2; j < m; ++j) {
      if (i == 0 && j == m - 1) continue; /* adjacent through the closing edge */
      const double *c = &p[2 * j], *d = &p[2 * ((j + 1) % m)];
      if (opposite(orient(c, d, a), orient(c, d, b)) && opposite(orient(a, b, c), orient(a, b, d)))
        ++count;
    }
  }
  free(p);
  return count;
}

double study_sensitivity_range(const double *curve, size_t np, size_t nout, size_t k) {
  if (!curve || np < 1 || k >= nout) return NAN;
  double lo = INFINITY, hi = 0;
  for (size_t i = 0; i < np; ++i) {
    const double v = curve[(1 + nout) * i + 1 + k];
    if (!(v > 0) || !isfinite(v)) return NAN;
    lo = fmin(lo, v);
    hi = fmax(hi, v);
  }
  return hi / lo;
}

static void measures_none(study_record_measures *m) {
  for (int o = 0; o < STUDY_FINDING_ORDERS; ++o) m->amp[o] = NAN;
  m->vc = m->share_1x = m->offline = m->axis_ratio = m->major = m->spread = NAN;
  m->cross_phase = m->cross_orbit = -1;
}

static double amplitude(const study_record *rec, int c, double order) {
  double a;
  return rsfd_spectrum_amplitude_at(rec->ch[c], rec->n, rec->dt, order * rec->speed,
                                    RSFD_WINDOW_RECTANGULAR, &a) == RSFD_OK ? a : NAN;
}

int study_measure_record(const study_record *rec, study_record_measures *m) {
  measures_none(m);
  if (!rec || rec->n < 2 || rec->direction < 0 || rec->direction > 1) return -1;
  for (int c = 0; c < 4; ++c)
    if (!rec->ch[c]) return -1;
  const int d = rec->direction;
  for (int o = 0; o < STUDY_FINDING_ORDERS; ++o) m->amp[o] = amplitude(rec, d, o + 1.0);
  if (rec->vc_order > 0) m->vc = amplitude(rec, d, rec->vc_order);
  m->share_1x = m->amp[0] * m->amp[0] / 2 / study_ac_power(rec->ch[d], rec->n);
  /* the bins fall on the lines only if the record is the revolutions it says */
  if (rec->record_revs > 0 && rec->steps_per_rev > 0 &&
      rec->n == (size_t)rec->record_revs * (size_t)rec->steps_per_rev)
    m->offline = study_offline_share(rec->ch[d], rec->n, (size_t)rec->record_revs,
                                     study_line_denominator(rec->vc_order, 20),
                                     STUDY_OFFLINE_HALFWIDTH);
  double P[4][STUDY_PAPER_NH][2]; /* phasors of x, y, vx, vy at 1X, 2X, 3X */
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k < STUDY_PAPER_NH; ++k)
      if (rsfd_spectrum_phasor_at(rec->ch[c], rec->n, rec->dt, (k + 1.0) * rec->speed,
                                  RSFD_WINDOW_RECTANGULAR, P[c][k]) != RSFD_OK)
        P[c][k][0] = P[c][k][1] = NAN;
  m->axis_ratio = study_ellipse_axis_ratio(P[0][0], P[1][0], &m->major);
  if (rec->steps_per_rev > 0)
    m->spread = study_poincare_spread(rec->ch[0], rec->ch[1], rec->n, (size_t)rec->steps_per_rev) /
                m->major;
  m->cross_phase = study_curve_crossings(&P[d][0][0], &P[d + 2][0][0], STUDY_PAPER_NH,
                                         STUDY_CROSSING_POINTS);
  m->cross_orbit = study_curve_crossings(&P[0][0][0], &P[1][0][0], STUDY_PAPER_NH,
                                         STUDY_CROSSING_POINTS);
  return 0;
}

/* ---- the checks of every model's study ------------------------------------------ */

static int verified(const study_state_result *R) {
  return R && R->complete && R->before.status == RSFD_OK && R->after.status == RSFD_OK;
}

int study_output_role(const study_settings *s, const study_state_result *R, size_t k) {
  if (k >= s->nout) return SFDOPT_STUDY_MONITOR;
  return R->state < s->n_states ? s->state[R->state].role[k] : s->out[k].role;
}

unsigned study_objectives(const study_settings *s, const study_state_result *R) {
  unsigned o = 0;
  for (size_t k = 0; k < s->nout; ++k)
    if (study_output_role(s, R, k) == SFDOPT_STUDY_OBJECTIVE) o |= 1u << k;
  return o;
}

size_t study_objective_count(const study_settings *s, const study_state_result *R) {
  size_t n = 0;
  for (unsigned o = study_objectives(s, R); o; o &= o - 1) ++n;
  return n;
}

int study_is_constraint(int role) {
  return role == SFDOPT_STUDY_UPPER || role == SFDOPT_STUDY_LOWER;
}

int study_has_constraints(const study_settings *s, const study_state_result *R) {
  for (size_t k = 0; k < s->nout; ++k)
    if (study_is_constraint(study_output_role(s, R, k))) return 1;
  return 0;
}

const char *study_state_name(const study_settings *s, const study_state_result *R) {
  return R->state < s->n_states ? s->state[R->state].name : "?";
}

int study_has_front(const study_settings *s, const study_state_result *R) {
  return R->n_front > 0 && study_objective_count(s, R) >= 2;
}

void study_rule_name(const study_settings *s, const study_alternative *a, char *buf, size_t n) {
  if (n == 0) return;
  if (a->choice != STUDY_CHOICE_MIN || a->objective >= s->nout) {
    const char *c = study_choice_name(a->choice);
    snprintf(buf, n, "%s", c ? c : "?");
    return;
  }
  snprintf(buf, n, "min-%s", s->out[a->objective].name);
  for (char *p = buf; *p; ++p)
    if (*p >= 'A' && *p <= 'Z') *p = (char)(*p - 'A' + 'a');
}

/* Bit k for each objective of d above the start's; ~0u if d is not a
 * simulated design. */
static unsigned worse_than_start(const study_settings *s, const study_state_result *R,
                                 const study_design *d) {
  if (d->status != RSFD_OK) return ~0u;
  const unsigned obj = study_objectives(s, R);
  unsigned w = 0;
  for (size_t k = 0; k < s->nout; ++k)
    if ((obj & (1u << k)) && !(d->y[k] <= R->before.y[k])) w |= 1u << k;
  return w;
}

unsigned study_worse_outputs(const study_settings *s, const study_state_result *R) {
  return verified(R) ? worse_than_start(s, R, &R->after) : 0;
}

unsigned study_rules_no_worse(const study_settings *s, const study_state_result *R) {
  unsigned ok = 0;
  for (size_t i = 0; verified(R) && i < R->n_alt; ++i)
    if (worse_than_start(s, R, &R->alt[i].d) == 0) ok |= 1u << i;
  return ok;
}

static size_t bits(unsigned v) {
  size_t n = 0;
  for (; v; v &= v - 1) ++n;
  return n;
}

/* " m", or "" for an output without a unit */
static const char *unit_of(const study_settings *s, size_t k, char *buf, size_t n) {
  snprintf(buf, n, "%s%s", s->out[k].unit[0] ? " " : "", s->out[k].unit);
  return buf;
}

int study_worse_warning(const study_settings *s, const study_state_result *R, char *buf,
                        size_t n) {
  const unsigned worse = study_worse_outputs(s, R), obj = study_objectives(s, R);
  if (n) buf[0] = '\0';
  if (!worse || n == 0) return 0;
  size_t len = 0;
  char rule[STUDY_NAME + 8], u[24];
#define PUT(...) (len += (size_t)snprintf(buf + len, len < n ? n - len : 0, __VA_ARGS__))
  if (R->n_alt) {
    study_rule_name(s, &R->alt[0], rule, sizeof rule);
    PUT("the chosen design (rule %s) makes", rule);
  } else {
    PUT("the optimum makes");
  }
  const size_t nw = bits(worse);
  for (size_t k = 0, i = 0; k < s->nout; ++k)
    if (worse & (1u << k)) {
      ++i;
      PUT("%s%s", i == 1 ? " " : i == nw ? " and " : ", ", s->out[k].name);
    }
  PUT(" worse than the start design:");
  for (size_t k = 0, i = 0; k < s->nout; ++k)
    if (worse & (1u << k))
      PUT("%s %s %.4g -> %.4g%s (%+.1f%%)", i++ ? "," : "", s->out[k].name, R->before.y[k],
          R->after.y[k], unit_of(s, k, u, sizeof u),
          100 * (R->after.y[k] - R->before.y[k]) / R->before.y[k]);
  const unsigned ok = study_rules_no_worse(s, R);
  if (!R->n_alt) {
    PUT("; %s offers no other design", R->optimiser[0] ? R->optimiser : "the optimiser");
  } else if (!ok) {
    if (bits(obj) == 1) {
      PUT("; every rule's design makes them worse");
    } else {
      PUT("; every rule's design makes one of");
      for (size_t k = 0, i = 0; k < s->nout; ++k)
        if (obj & (1u << k)) PUT("%s %s", i++ ? "," : "", s->out[k].name);
      PUT(" worse");
    }
  } else {
    PUT("; %s whose design makes none worse:", (ok & (ok - 1)) ? "the rules" : "the rule");
    for (size_t i = 0, first = 1; i < R->n_alt; ++i)
      if (ok & (1u << i)) {
        study_rule_name(s, &R->alt[i], rule, sizeof rule);
        PUT("%s %s", first ? "" : ",", rule);
        first = 0;
      }
  }
#undef PUT
  if (len >= n) buf[n - 1] = '\0';
  return 1;
}

int study_error_above_bound(double mean, double max) {
  if (!isfinite(mean) || !isfinite(max)) return -1;
  return mean > study_paper_error_bound || max > study_paper_error_bound;
}

unsigned study_errors_above_bound(const study_settings *s, const study_state_result *R) {
  unsigned a = 0;
  for (size_t k = 0; k < s->nout; ++k)
    if (study_error_above_bound(R->val_mean[k], R->val_max[k]) == 1) a |= 1u << k;
  return a;
}

int study_constraint_met(int role, double value, double limit) {
  if (role != SFDOPT_STUDY_UPPER && role != SFDOPT_STUDY_LOWER) return 1;
  if (!isfinite(value)) return -1;
  return role == SFDOPT_STUDY_UPPER ? value <= limit : value >= limit;
}

unsigned study_constraints_unmet(const study_settings *s, const study_state_result *R,
                                 const double *y) {
  unsigned u = 0;
  for (size_t k = 0; k < s->nout; ++k)
    if (study_constraint_met(study_output_role(s, R, k), y[k], s->out[k].limit) != 1)
      u |= 1u << k;
  return u;
}

int study_constraint_warning(const study_settings *s, const study_state_result *R, char *buf,
                             size_t n) {
  if (n) buf[0] = '\0';
  if (!verified(R) || n == 0) return 0;
  const unsigned unmet = study_constraints_unmet(s, R, R->after.y);
  if (!unmet) return 0;
  size_t len = 0;
  char u[24];
#define PUT(...) (len += (size_t)snprintf(buf + len, len < n ? n - len : 0, __VA_ARGS__))
  PUT("the verified optimum does not meet %s:", bits(unmet) == 1 ? "a constraint" : "its constraints");
  for (size_t k = 0, i = 0; k < s->nout; ++k)
    if (unmet & (1u << k)) {
      const int up = study_output_role(s, R, k) == SFDOPT_STUDY_UPPER;
      unit_of(s, k, u, sizeof u);
      PUT("%s %s %s %.4g%s: simulated %.4g%s, predicted %.4g%s", i++ ? ";" : "", s->out[k].name,
          up ? "<=" : ">=", s->out[k].limit, u, R->after.y[k], u, R->optimum_pred[k], u);
      if (study_constraint_met(up ? SFDOPT_STUDY_UPPER : SFDOPT_STUDY_LOWER, R->optimum_pred[k],
                               s->out[k].limit) == 1)
        PUT(" (the surrogate's error hid it)");
    }
#undef PUT
  if (len >= n) buf[n - 1] = '\0';
  return 1;
}

const char *study_warning_kind_name(study_warning_kind k) {
  switch (k) {
  case STUDY_WARN_WORSE: return "worse-than-start";
  case STUDY_WARN_SURROGATE: return "surrogate-error";
  case STUDY_WARN_CONSTRAINT: return "constraint-not-met";
  case STUDY_WARN_FAILED: return "failed-designs";
  case STUDY_WARN_VERIFICATION: return "verification-failed";
  }
  return "?";
}

/* The surrogates above the bound, in words. */
static void surrogate_text(const study_settings *s, const study_state_result *R, unsigned above,
                           char *buf, size_t n) {
  size_t len = 0;
  const size_t na = bits(above);
#define PUT(...) (len += (size_t)snprintf(buf + len, len < n ? n - len : 0, __VA_ARGS__))
  PUT("the surrogate%s validation errors are above %g%% for", na == 1 ? "'s" : "s'",
      100 * study_paper_error_bound);
  for (size_t k = 0, i = 0; k < s->nout; ++k)
    if (above & (1u << k)) {
      ++i;
      PUT("%s%s (mean %.2f%%, max %.2f%%)", i == 1 ? " " : i == na ? " and " : ", ",
          s->out[k].name, 100 * R->val_mean[k], 100 * R->val_max[k]);
    }
  PUT(": %s", na == 1 ? "its predictions, and the optimum found on them, are uncertain"
                      : "their predictions, and the optimum found on them, are uncertain");
#undef PUT
  if (n && len >= n) buf[n - 1] = '\0';
}

size_t study_warnings(const study_result *r, study_warning *w, size_t max) {
  const study_settings *s = &r->settings;
  size_t n = 0;
#define NEXT(k, o)                                                                               \
  (n < max ? (w[n].state = i, w[n].kind = (k), w[n].outputs = (o), w[n].text[0] = '\0', &w[n++]) \
           : NULL)
  for (size_t i = 0; i < r->n_states; ++i) {
    const study_state_result *R = &r->st[i];
    study_warning *x;
    if (verified(R)) {
      const unsigned worse = study_worse_outputs(s, R);
      const unsigned unmet = study_constraints_unmet(s, R, R->after.y);
      if (worse && (x = NEXT(STUDY_WARN_WORSE, worse)) != NULL)
        study_worse_warning(s, R, x->text, sizeof x->text);
      if (unmet && (x = NEXT(STUDY_WARN_CONSTRAINT, unmet)) != NULL)
        study_constraint_warning(s, R, x->text, sizeof x->text);
    } else if (R->complete && (x = NEXT(STUDY_WARN_VERIFICATION, 0)) != NULL) {
      snprintf(x->text, sizeof x->text, "the %s could not be simulated again: %s",
               R->before.status != RSFD_OK ? "start design" : "optimum",
               R->before.status != RSFD_OK ? R->before.why : R->after.why);
    }
    const unsigned above = R->complete ? study_errors_above_bound(s, R) : 0;
    if (above && (x = NEXT(STUDY_WARN_SURROGATE, above)) != NULL)
      surrogate_text(s, R, above, x->text, sizeof x->text);
    if ((R->n_failed || R->n_validation_failed) && (x = NEXT(STUDY_WARN_FAILED, 0)) != NULL)
      snprintf(x->text, sizeof x->text, "%zu of %zu training designs and %zu of %zu "
               "validation designs failed (left out of the surrogates; each with its reason "
               "in designs.csv and validation.csv)",
               R->n_failed, R->n_designs, R->n_validation_failed, R->n_validation);
  }
#undef NEXT
  return n;
}

/* ---- the findings ---------------------------------------------------------------- */

const char *study_verdict_name(study_verdict v) {
  return v == STUDY_AGREE ? "agree" : v == STUDY_DIFFER ? "differ" : "not comparable";
}

/* The rules' thresholds (docs/study.md gives each). */
#define MAINLY 0.10      /* "mainly 1X": 2X and 3X below this fraction of 1X ... */
#define MAINLY_SHARE 0.9 /* ... and 1X this share of the AC power */
#define ELLIPSE 0.1      /* an ellipse, not a line: minor / major axis at least */
#define SINGLE 0.01      /* single-period: once-per-revolution points within this of 1X */
#define ADDS 2.0         /* "adds": the component at least doubles at the same design */
#define MAGNITUDE 3.16227766016838 /* "as the paper's": within a factor sqrt(10) */
#define GROWS 1.25       /* "grows": up by a quarter */
#define A_LOT 1.5        /* "raises a lot": up by half */
#define LITTLE 0.25      /* "a little": a change below this fraction of 1X's change */
#define CONT_LOW 0.05    /* a continuous spectrum "of low energy": below this share ... */
#define CONT_NEW 10.0    /* ... and brought by rubbing: this many times the share without it */
#define CONT_MIN 1e-4    /* ... and there at all: at least this share */
#define ORDER_TOL 0.1    /* optima "equal": within this fraction of the variable's range */

static const char *const H[STUDY_FINDING_ORDERS] = {"1X", "2X", "3X", "4X", "5X"};

/* The paper's states, by rsfd_reference_state. */
enum { N_REF = 3 };

typedef struct ctx {
  const study_result *r;
  const study_state_result *st[N_REF]; /* by rsfd_reference_state; NULL if not run */
  study_record_measures before[N_REF], after[N_REF];
  study_finding *f, scratch;
  size_t n, max;
} ctx;

static const char *state_name(int st) {
  return rsfd_reference_state_name((rsfd_reference_state)st);
}

/* Append to buf (of STUDY_FINDING_TEXT). */
static void add(char *buf, const char *fmt, ...) {
  const size_t len = strlen(buf);
  if (len + 1 >= STUDY_FINDING_TEXT) return;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(buf + len, STUDY_FINDING_TEXT - len, fmt, ap);
  va_end(ap);
}

static study_finding *begin(ctx *c, const char *id, const char *paper) {
  study_finding *f = c->n < c->max ? &c->f[c->n] : &c->scratch;
  ++c->n;
  memset(f, 0, sizeof *f);
  f->id = id;
  f->paper = paper;
  f->verdict = STUDY_NOT_COMPARABLE;
  return f;
}

static void num(study_finding *f, const char *name, double v) {
  if (f->n_num < STUDY_FINDING_NUMS) f->num[f->n_num++] = (study_finding_num){name, v, 0};
}

static void count(study_finding *f, const char *name, long v) {
  if (f->n_num < STUDY_FINDING_NUMS)
    f->num[f->n_num++] = (study_finding_num){name, v < 0 ? NAN : (double)v, 1};
}

/* A verdict from a test that may involve NaNs: agree if ok, differ if it
 * could be measured, else not comparable. */
static void judge(study_finding *f, int measured, int ok) {
  f->verdict = !measured ? STUDY_NOT_COMPARABLE : ok ? STUDY_AGREE : STUDY_DIFFER;
}

/* Why state st cannot be used: into f->why; 0 if it can. */
static int need(ctx *c, study_finding *f, int st) {
  const study_state_result *R = c->st[st];
  if (verified(R)) return 0;
  add(f->why, "Needs the %s state, which %s. ", state_name(st),
      !R ? "this study did not run" : !R->complete ? "was not finished"
                                                   : "could not be verified by simulation");
  return -1;
}

/* Records of states a and b at one design: the chained states' (a's
 * optimum is b's start), else any pair at the same design. */
typedef struct pair {
  const study_record_measures *a, *b;
  const double *x;
  const char *how;
} pair;

static int same_design(ctx *c, study_finding *f, int a, int b, pair *p) {
  const int na = need(c, f, a), nb = need(c, f, b);
  if (na || nb) return -1;
  const study_state_result *A = c->st[a], *B = c->st[b];
  const struct {
    const study_design *da, *db;
    const study_record_measures *ma, *mb;
    const char *how;
  } cand[4] = {
      {&A->after, &B->before, &c->after[a], &c->before[b], "the %s optimum = the %s start"},
      {&A->before, &B->before, &c->before[a], &c->before[b], "both states' start design"},
      {&A->after, &B->after, &c->after[a], &c->after[b], "both states' optimum"},
      {&A->before, &B->after, &c->before[a], &c->after[b], "the %s start = the %s optimum"},
  };
  for (int i = 0; i < 4; ++i)
    if (memcmp(cand[i].da->x, cand[i].db->x, sizeof cand[i].da->x) == 0) {
      *p = (pair){cand[i].ma, cand[i].mb, cand[i].da->x, cand[i].how};
      return 0;
    }
  add(f->why, "No design was simulated in both the %s and the %s states, so a fault's "
              "effect cannot be isolated. ",
      state_name(a), state_name(b));
  return -1;
}

/* " at one design (the normal optimum, the misalignment start)" */
static void at_design(study_finding *f, const pair *p, int a, int b) {
  char how[128];
  snprintf(how, sizeof how, p->how, state_name(a), state_name(b));
  add(f->ours, " at one design (%s)", how);
}

/* 1. The normal spectrum is mainly 1X. */
static void normal_mainly_1x(ctx *c) {
  study_finding *f = begin(c, "normal-mainly-1x",
                           "Normal state: the spectrum is mainly 1X, from the unbalance "
                           "(Sec. 3.2, Fig. 6).");
  snprintf(f->rule, sizeof f->rule, "agree if, at the normal state's start design, 2X and 3X are "
           "below %g%% of 1X and 1X carries at least %g%% of the AC power (the record's variance)",
           100 * MAINLY, 100 * MAINLY_SHARE);
  if (need(c, f, RSFD_STATE_NORMAL)) return;
  const study_record_measures *m = &c->before[RSFD_STATE_NORMAL];
  const double r2 = m->amp[1] / m->amp[0], r3 = m->amp[2] / m->amp[0];
  num(f, "ratio_2x_1x", r2);
  num(f, "ratio_3x_1x", r3);
  num(f, "share_1x", m->share_1x);
  snprintf(f->ours, sizeof f->ours, "2X/1X = %.2g, 3X/1X = %.2g; 1X carries %.4g%% of the AC "
           "power (the rest: %.2g)", r2, r3, 100 * m->share_1x, 1 - m->share_1x);
  judge(f, isfinite(r2) && isfinite(r3) && isfinite(m->share_1x),
        r2 < MAINLY && r3 < MAINLY && m->share_1x >= MAINLY_SHARE);
  if (f->verdict == STUDY_DIFFER)
    add(f->why, "Here 1X does not dominate the normal state's spectrum as the rule asks. ");
}

/* 2. The normal orbit is an ellipse, single-period motion. */
static void normal_ellipse(ctx *c) {
  study_finding *f = begin(c, "normal-ellipse",
                           "Normal state: the orbit is an ellipse, a single-period motion "
                           "(Sec. 3.2).");
  snprintf(f->rule, sizeof f->rule, "agree if, at the normal state's start design, the 1X orbit's "
           "axis ratio (minor / major, from the x and y 1X phasors) is at least %g (an ellipse, "
           "not a line), the once-per-revolution points lie within %g%% of its semi-major axis "
           "(single-period) and the orbit rebuilt from 1X, 2X and 3X never crosses itself",
           ELLIPSE, 100 * SINGLE);
  if (need(c, f, RSFD_STATE_NORMAL)) return;
  const study_record_measures *m = &c->before[RSFD_STATE_NORMAL];
  num(f, "axis_ratio", m->axis_ratio);
  num(f, "semi_major_m", m->major);
  num(f, "poincare_spread", m->spread);
  count(f, "orbit_crossings", m->cross_orbit);
  snprintf(f->ours, sizeof f->ours, "1X orbit axis ratio %.3g (semi-major axis %.3g m); "
           "once-per-revolution points spread over %.2g%% of it; the 1X+2X+3X orbit crosses "
           "itself %ld times", m->axis_ratio, m->major, 100 * m->spread, m->cross_orbit);
  judge(f, isfinite(m->axis_ratio) && isfinite(m->spread) && m->cross_orbit >= 0,
        m->axis_ratio >= ELLIPSE && m->spread < SINGLE && m->cross_orbit == 0);
  if (f->verdict != STUDY_DIFFER) return;
  if (m->axis_ratio < ELLIPSE) add(f->why, "The 1X orbit is nearly a line. ");
  if (m->spread >= SINGLE)
    add(f->why, "The once-per-revolution points spread: the motion is not of one period. ");
  if (m->cross_orbit > 0) add(f->why, "The orbit has loops (self-crossings). ");
}

/* 3, 4. Misalignment adds 2X (k = 1) or 3X (k = 2), of the paper's size. */
static void misalignment_adds(ctx *c, int k) {
  static const char *const ID[3] = {"", "misalignment-adds-2x", "misalignment-adds-3x"};
  static const char *const PAPER[3] = {
      "", "Misalignment adds 2X (Sec. 3.3, Fig. 10a: 2X/1X = 0.0766/0.6916 = 0.111).",
      "Misalignment adds 3X (Sec. 3.3, Fig. 10a: 3X/1X = 0.2591/0.6916 = 0.375)."};
  study_finding *f = begin(c, ID[k], PAPER[k]);
  const study_paper_state *p = study_paper_of(RSFD_STATE_MISALIGNMENT);
  const double paper = p->before[k] / p->before[0];
  snprintf(f->rule, sizeof f->rule, "agree if, at one design simulated in both states, "
           "misalignment multiplies %s by at least %g against the normal state and %s/1X is of "
           "the paper's order of magnitude (%.3g, within a factor √10)",
           H[k], ADDS, H[k], paper);
  pair q;
  if (same_design(c, f, RSFD_STATE_NORMAL, RSFD_STATE_MISALIGNMENT, &q)) return;
  const double up = q.b->amp[k] / q.a->amp[k], frac = q.b->amp[k] / q.b->amp[0];
  num(f, "ratio_to_normal", up);
  num(f, "fraction_of_1x", frac);
  num(f, "paper_fraction_of_1x", paper);
  snprintf(f->ours, sizeof f->ours, "%s ×%.3g the normal state's", H[k], up);
  at_design(f, &q, RSFD_STATE_NORMAL, RSFD_STATE_MISALIGNMENT);
  add(f->ours, "; %s/1X = %.2g", H[k], frac);
  const int sized = fabs(log10(frac / paper)) <= log10(MAGNITUDE);
  judge(f, isfinite(up) && isfinite(frac), up >= ADDS && sized);
  if (f->verdict != STUDY_DIFFER) return;
  if (up < ADDS)
    add(f->why, "Misalignment multiplies %s by only %.3g at the same design. ", H[k], up);
  if (!sized)
    add(f->why, "%s is %.2g of 1X, %.2g times the paper's %.3g. ", H[k], frac, frac / paper, paper);
  if (k == 2 && frac < paper / MAGNITUDE)
    add(f->why, "The paper's 3X is comparable to its 2X (3X/1X ≈ 0.37); no reading of its "
                "equations gives that: it needs a mechanism or a parameter the paper does not "
                "give. ");
}

/* 5. ... and higher components. */
static void misalignment_higher(ctx *c) {
  study_finding *f = begin(c, "misalignment-adds-higher",
                           "Misalignment adds other high-frequency components (Sec. 3.3, "
                           "Fig. 10a; no numbers).");
  snprintf(f->rule, sizeof f->rule, "agree if, at one design simulated in both states, "
           "misalignment multiplies 4X and 5X each by at least %g against the normal state",
           ADDS);
  pair q;
  if (same_design(c, f, RSFD_STATE_NORMAL, RSFD_STATE_MISALIGNMENT, &q)) return;
  const double u4 = q.b->amp[3] / q.a->amp[3], u5 = q.b->amp[4] / q.a->amp[4];
  num(f, "ratio_4x_to_normal", u4);
  num(f, "ratio_5x_to_normal", u5);
  num(f, "fraction_4x_of_1x", q.b->amp[3] / q.b->amp[0]);
  num(f, "fraction_5x_of_1x", q.b->amp[4] / q.b->amp[0]);
  snprintf(f->ours, sizeof f->ours, "4X ×%.3g, 5X ×%.3g the normal state's", u4, u5);
  at_design(f, &q, RSFD_STATE_NORMAL, RSFD_STATE_MISALIGNMENT);
  add(f->ours, "; 4X/1X = %.2g, 5X/1X = %.2g", q.b->amp[3] / q.b->amp[0],
      q.b->amp[4] / q.b->amp[0]);
  judge(f, isfinite(u4) && isfinite(u5), u4 >= ADDS && u5 >= ADDS);
  if (f->verdict == STUDY_DIFFER)
    add(f->why, "Misalignment does not double the harmonics above 3X here. ");
}

/* 6. ... and the VC line grows. */
static void misalignment_vc(ctx *c) {
  study_finding *f = begin(c, "misalignment-vc-grows",
                           "Misalignment: the ball bearing's varying-compliance (VC) line "
                           "grows (Sec. 3.3, Fig. 10a).");
  snprintf(f->rule, sizeof f->rule, "agree if, at one design simulated in both states, the "
           "amplitude at the VC order is up by at least %g%% with misalignment",
           100 * (GROWS - 1));
  pair q;
  if (same_design(c, f, RSFD_STATE_NORMAL, RSFD_STATE_MISALIGNMENT, &q)) return;
  const study_record *rec = &c->st[RSFD_STATE_MISALIGNMENT]->before_rec;
  const double up = q.b->vc / q.a->vc;
  num(f, "vc_order", rec->vc_order > 0 ? rec->vc_order : NAN);
  num(f, "ratio_to_normal", up);
  num(f, "vc_m", q.b->vc);
  if (!(rec->vc_order > 0)) {
    add(f->why, "The model has no ball bearing, so no VC line. ");
    return;
  }
  snprintf(f->ours, sizeof f->ours, "the VC line (%.3gX) ×%.3g the normal state's", rec->vc_order,
           up);
  at_design(f, &q, RSFD_STATE_NORMAL, RSFD_STATE_MISALIGNMENT);
  add(f->ours, " (%.3g m)", q.b->vc);
  judge(f, isfinite(up), up >= GROWS);
  if (f->verdict == STUDY_DIFFER) add(f->why, "The VC line does not grow as the rule asks. ");
}

/* 7. Rubbing raises 1X a lot. */
static void rubbing_1x(ctx *c) {
  study_finding *f = begin(c, "rubbing-raises-1x",
                           "Rubbing raises 1X a lot (Sec. 3.4, Fig. 14a; at one design its "
                           "numbers give 0.3913 → 1.116, ×2.85).");
  snprintf(f->rule, sizeof f->rule, "agree if, at one design simulated in both states, 1X with "
           "misalignment–rubbing is at least ×%g that with misalignment alone", A_LOT);
  pair q;
  if (same_design(c, f, RSFD_STATE_MISALIGNMENT, RSFD_STATE_MISALIGNMENT_RUBBING, &q)) return;
  const double up = q.b->amp[0] / q.a->amp[0];
  num(f, "ratio_to_misalignment", up);
  snprintf(f->ours, sizeof f->ours, "1X ×%.3g the misalignment state's", up);
  at_design(f, &q, RSFD_STATE_MISALIGNMENT, RSFD_STATE_MISALIGNMENT_RUBBING);
  judge(f, isfinite(up), up >= A_LOT);
  if (f->verdict == STUDY_DIFFER)
    add(f->why, "The rub raises 1X by %.0f%% here, less than the rule's %g%%. ", 100 * (up - 1),
        100 * (A_LOT - 1));
}

/* 8. ... and changes 2X and 3X a little: in the paper's own numbers, a
 * change small beside 1X's (6% and 18% of it), though 2X and 3X grow ×1.8
 * and ×2.5; so the rule compares metres, not ratios. */
static void rubbing_2x_3x(ctx *c) {
  study_finding *f = begin(c, "rubbing-changes-2x-3x-little",
                           "Rubbing changes 2X and 3X a small amount (Sec. 3.4; its numbers: "
                           "2X 0.0555 → 0.099, 3X 0.0863 → 0.214, changes of 6% and 18% of "
                           "1X's change).");
  snprintf(f->rule, sizeof f->rule, "agree if, at one design simulated in both states, the change "
           "of 2X and that of 3X (in metres) are each below %g%% of the change of 1X, rubbing "
           "against misalignment alone", 100 * LITTLE);
  pair q;
  if (same_design(c, f, RSFD_STATE_MISALIGNMENT, RSFD_STATE_MISALIGNMENT_RUBBING, &q)) return;
  const double d1 = fabs(q.b->amp[0] - q.a->amp[0]);
  double rel[3], up[3];
  for (int k = 1; k < 3; ++k) {
    up[k] = q.b->amp[k] / q.a->amp[k];
    rel[k] = fabs(q.b->amp[k] - q.a->amp[k]) / d1;
  }
  num(f, "ratio_2x_to_misalignment", up[1]);
  num(f, "ratio_3x_to_misalignment", up[2]);
  num(f, "change_2x_over_change_1x", rel[1]);
  num(f, "change_3x_over_change_1x", rel[2]);
  snprintf(f->ours, sizeof f->ours, "2X ×%.3g and 3X ×%.3g the misalignment state's, changes of "
           "%.2g%% and %.2g%% of 1X's change", up[1], up[2], 100 * rel[1], 100 * rel[2]);
  at_design(f, &q, RSFD_STATE_MISALIGNMENT, RSFD_STATE_MISALIGNMENT_RUBBING);
  judge(f, isfinite(rel[1]) && isfinite(rel[2]), rel[1] < LITTLE && rel[2] < LITTLE);
  for (int k = 1; f->verdict == STUDY_DIFFER && k < 3; ++k)
    if (!(rel[k] < LITTLE))
      add(f->why, "The rub changes %s by %.2g%% of its change of 1X. ", H[k], 100 * rel[k]);
}

/* 9. ... and brings a continuous spectrum of low energy. */
static void rubbing_continuous(ctx *c) {
  study_finding *f = begin(c, "rubbing-continuous-spectrum",
                           "Rubbing brings a continuous spectrum, of low energy (Sec. 3.4, "
                           "Fig. 14a).");
  char lines[64] = "each line its own bin";
  if (STUDY_OFFLINE_HALFWIDTH > 0)
    snprintf(lines, sizeof lines, "each line with %d bin%s either side", STUDY_OFFLINE_HALFWIDTH,
             STUDY_OFFLINE_HALFWIDTH == 1 ? "" : "s");
  snprintf(f->rule, sizeof f->rule, "the AC power off the discrete lines (the multiples of 1/q "
           "of 1X, q making the VC order a multiple of 1/q: 0.2X for 2.8X, which holds every "
           "combination of 1X and VC; %s), at one design simulated in both states: agree if "
           "with rubbing it is at least %g%% of the record's AC power, at least ×%g that of "
           "misalignment alone, and below %g%% (low energy)",
           lines, 100 * CONT_MIN, CONT_NEW, 100 * CONT_LOW);
  /* every state's start-design share, so that the comparison is visible */
  for (int st = 0; st < N_REF; ++st) {
    static const char *const KEY[N_REF] = {"offline_share_normal_start",
                                                      "offline_share_misalignment_start",
                                                      "offline_share_rubbing_start"};
    const double v = verified(c->st[st]) ? c->before[st].offline : NAN;
    num(f, KEY[st], v);
    if (verified(c->st[st]))
      add(f->ours, "%s%s start %.2g%%", f->ours[0] ? ", " : "off-line share of the AC power: ",
          state_name(st), 100 * v);
  }
  pair q;
  if (same_design(c, f, RSFD_STATE_MISALIGNMENT, RSFD_STATE_MISALIGNMENT_RUBBING, &q)) return;
  const double up = q.b->offline / q.a->offline;
  num(f, "offline_share_misalignment", q.a->offline);
  num(f, "offline_share_rubbing", q.b->offline);
  add(f->ours, "; %.2g%% with rubbing against %.2g%% without", 100 * q.b->offline,
      100 * q.a->offline);
  at_design(f, &q, RSFD_STATE_MISALIGNMENT, RSFD_STATE_MISALIGNMENT_RUBBING);
  judge(f, isfinite(q.a->offline) && isfinite(q.b->offline),
        q.b->offline >= CONT_MIN && up >= CONT_NEW && q.b->offline < CONT_LOW);
  if (f->verdict == STUDY_NOT_COMPARABLE)
    add(f->why, "The lines fall on exact bins only if the record is a whole number of VC "
                "periods (a multiple of q revolutions). ");
  if (f->verdict != STUDY_DIFFER) return;
  if (q.b->offline < CONT_MIN || up < CONT_NEW)
    add(f->why, "The rub adds no continuous spectrum the rule can see: the motion stays on "
                "discrete lines%s. ",
        q.b->offline < 1e-12 ? " (what is off them is round-off: the motion is periodic)" : "");
  if (q.b->offline >= CONT_LOW) add(f->why, "The continuous spectrum is not of low energy. ");
}

/* 10, 11. The faulted phase diagrams are 8-shaped (quasi-periodic). */
static void eight_shaped(ctx *c, int st) {
  const int mis = st == RSFD_STATE_MISALIGNMENT;
  study_finding *f = begin(c, mis ? "misalignment-8-shaped" : "rubbing-8-shaped",
                           mis ? "Misalignment: the phase diagram is an 8-shaped figure, a "
                                 "quasi-periodic motion (Sec. 3.3, Fig. 10b)."
                               : "Misalignment–rubbing: the phase diagram is an 8-shaped "
                                 "figure, a quasi-periodic motion (Sec. 3.4, Fig. 14b).");
  snprintf(f->rule, sizeof f->rule, "at the state's start design (the paper's figure is before "
           "optimisation), one revolution of the response rebuilt from its 1X, 2X and 3X "
           "phasors: agree if its phase portrait (response direction, its velocity) or its orbit "
           "(x, y) crosses itself (an 8 crosses once, an ellipse never) and the "
           "once-per-revolution points spread over at least %g%% of the 1X orbit's semi-major "
           "axis (not single-period)", 100 * SINGLE);
  if (need(c, f, st)) return;
  const study_record_measures *m = &c->before[st];
  count(f, "phase_portrait_crossings", m->cross_phase);
  count(f, "orbit_crossings", m->cross_orbit);
  num(f, "poincare_spread", m->spread);
  num(f, "ratio_2x_1x", m->amp[1] / m->amp[0]);
  num(f, "ratio_3x_1x", m->amp[2] / m->amp[0]);
  snprintf(f->ours, sizeof f->ours, "the 1X+2X+3X phase portrait crosses itself %ld times, the "
           "orbit %ld times; once-per-revolution points spread over %.2g%% of the 1X orbit's "
           "semi-major axis", m->cross_phase, m->cross_orbit, 100 * m->spread);
  const int crosses = m->cross_phase > 0 || m->cross_orbit > 0;
  judge(f, m->cross_phase >= 0 && m->cross_orbit >= 0 && isfinite(m->spread),
        crosses && m->spread >= SINGLE);
  if (f->verdict != STUDY_DIFFER) return;
  if (!crosses)
    add(f->why, "With 2X and 3X at %.2g and %.2g of 1X the synchronous curves stay single "
                "loops (with 1X and 2X alone a phase portrait cannot cross itself unless 2X "
                "exceeds a quarter of 1X). The paper's 8-shaped figure is not reproduced by any "
                "reading of its equations: it needs a mechanism or a parameter the paper does "
                "not give. ",
        m->amp[1] / m->amp[0], m->amp[2] / m->amp[0]);
  if (!(m->spread >= SINGLE))
    add(f->why, "The once-per-revolution points spread over only %.2g%% of the 1X orbit: the "
                "motion is close to periodic with one revolution, not quasi-periodic. ",
        100 * m->spread);
}

/* 12, 13. Conclusion (1): the strongest variable per harmonic, by the
 * sensitivity curves' range. */
static void sensitivity(ctx *c, int st) {
  const int mis = st == RSFD_STATE_MISALIGNMENT;
  static const int PAPER_MIS[STUDY_PAPER_NH] = {1, 1, 1}, PAPER_RUB[STUDY_PAPER_NH] = {0, 2, 1};
  const int *want = mis ? PAPER_MIS : PAPER_RUB;
  study_finding *f =
      begin(c, mis ? "sensitivity-misalignment" : "sensitivity-rubbing",
            mis ? "Conclusion (1), misalignment: Ka has the obvious impact on 1X, 2X and 3X, CS "
                  "and μs weak (its Sec. 3.3 reads Fig. 12 otherwise: CS for 1X and 3X, Ka for "
                  "2X)."
                : "Conclusion (1), misalignment–rubbing: CS has a remarkable effect on 1X; μs and "
                  "Ka are sensitive to 2X and 3X respectively (Fig. 16).");
  snprintf(f->rule, sizeof f->rule, "along the one-parameter curves of the surrogates through the "
           "state's optimum (each variable over its range, the others held), each variable's "
           "effect on a harmonic is the curve's largest over its least value; agree if the "
           "strongest variable is the paper's for each of 1X, 2X and 3X");
  const study_state_result *R = c->st[st];
  if (!R || !R->complete || R->n_sens < 2) {
    add(f->why, "Needs the %s state's sensitivity curves: %s. ", state_name(st),
        !R ? "this study did not run that state" : "the state was not finished");
    return;
  }
  static const char *const KEY[STUDY_PAPER_NV][STUDY_PAPER_NH] = {
      {"range_cs_1x", "range_cs_2x", "range_cs_3x"},
      {"range_ka_1x", "range_ka_2x", "range_ka_3x"},
      {"range_mu_1x", "range_mu_2x", "range_mu_3x"}};
  int measured = 1, all = 1;
  char differ[64] = "";
  for (int k = 0; k < STUDY_PAPER_NH; ++k) {
    double g[STUDY_PAPER_NV];
    int best = 0;
    for (int j = 0; j < STUDY_PAPER_NV; ++j) {
      g[j] = study_sensitivity_range(R->sens[j], R->n_sens, c->r->settings.nout, (size_t)k);
      num(f, KEY[j][k], g[j]);
      if (!isfinite(g[j])) measured = 0;
      if (g[j] > g[best]) best = j;
    }
    add(f->ours, "%s%s: %s ×%.3g (", k ? "; " : "", H[k], c->r->settings.var[best].symbol_md, g[best]);
    for (int j = 0, first = 1; j < STUDY_PAPER_NV; ++j)
      if (j != best) add(f->ours, "%s%s ×%.3g", first ? "" : ", ", c->r->settings.var[j].symbol_md, g[j]), first = 0;
    add(f->ours, ")%s", best == want[k] ? "" : " ≠ the paper's");
    if (best != want[k]) {
      all = 0;
      snprintf(differ + strlen(differ), sizeof differ - strlen(differ), "%s%s (%s, the paper %s)",
               differ[0] ? ", " : "", H[k], c->r->settings.var[best].symbol_md, c->r->settings.var[want[k]].symbol_md);
    }
  }
  judge(f, measured, all);
  if (f->verdict == STUDY_NOT_COMPARABLE)
    add(f->why, "A surrogate's curve is not positive everywhere (a fit of A that dips to zero), "
                "so its range is not defined. ");
  if (f->verdict == STUDY_DIFFER)
    add(f->why, "The strongest variable differs for %s: our surrogates of our model, through our "
                "optimum, not the paper's. ", differ);
}

/* 14-16. Conclusion (2): the optimisation lowers the optimised harmonics. */
static void lowers(ctx *c, int st) {
  static const char *const ID[3] = {"optimisation-lowers-normal",
                                    "optimisation-lowers-misalignment",
                                    "optimisation-lowers-rubbing"};
  static const char *const PAPER[3] = {
      "Conclusion (2): the optimisation lowers 1X with no fault (−23%).",
      "Conclusion (2): with misalignment it lowers 1X, 2X and 3X (−43.4%, −27.5%, −66.7%).",
      "Conclusion (2): with misalignment–rubbing it lowers 1X, 2X and 3X (−7.4%, −51.5%, "
      "−16.8%)."};
  study_finding *f = begin(c, ID[st], PAPER[st]);
  snprintf(f->rule, sizeof f->rule, "agree if the verified optimum is below the state's start "
           "design in every harmonic the state optimised (1X with no fault, 1X, 2X and 3X "
           "otherwise), by simulation");
  if (need(c, f, st)) return;
  const study_state_result *R = c->st[st];
  static const char *const KEY[STUDY_PAPER_NH] = {"change_1x_percent", "change_2x_percent",
                                            "change_3x_percent"};
  const study_settings *s = &c->r->settings;
  const unsigned obj = study_objectives(s, R);
  int measured = 1;
  for (int k = 0, first = 1; k < STUDY_PAPER_NH; ++k) {
    if (!(obj & (1u << k))) continue;
    const double ch = 100 * (R->after.y[k] - R->before.y[k]) / R->before.y[k];
    num(f, KEY[k], ch);
    measured &= isfinite(ch);
    add(f->ours, "%s%s %+.1f%%", first ? "" : ", ", H[k], ch);
    first = 0;
  }
  const unsigned worse = study_worse_outputs(s, R);
  judge(f, measured, worse == 0);
  if (f->verdict != STUDY_DIFFER) return;
  add(f->why, "The chosen design makes");
  for (int k = 0, first = 1; k < STUDY_PAPER_NH; ++k)
    if (worse & (1u << k)) add(f->why, "%s %s", first ? "" : " and", H[k]), first = 0;
  add(f->why, " worse than the start design: %s (the warning in the %s section says more). ",
      study_has_front(s, R) ? "the rule trades it for the other harmonics on the front"
                 : "the surrogate's optimum is not the model's",
      state_name(st));
}

/* -1, 0, 1: a below, equal to (within the tolerance), above b. */
static int relation(double a, double b, double tol) { return a < b - tol ? -1 : a > b + tol; }

/* 17-19. Sec. 3.5, Table 3: how the optimum moves between the states. */
static void optimum_order(ctx *c, int j) {
  static const char *const ID[STUDY_PAPER_NV] = {"optimum-order-cs", "optimum-order-ka",
                                           "optimum-order-mu"};
  static const char *const PAPER[STUDY_PAPER_NV] = {
      "Sec. 3.5, Table 3: the optimum CS is least in the normal state and largest with "
      "misalignment (normal < misalignment–rubbing < misalignment).",
      "Sec. 3.5, Table 3: the optimum Ka is largest in the normal state and the same in the "
      "two faulted states.",
      "Sec. 3.5, Table 3: the optimum μs is largest with misalignment–rubbing and least with "
      "misalignment (misalignment < normal < misalignment–rubbing)."};
  /* the paper's relations of (normal, misalignment), (normal, rubbing), (misalignment, rubbing) */
  static const int WANT[STUDY_PAPER_NV][3] = {{-1, -1, 1}, {1, 1, 0}, {1, -1, -1}};
  static const int PA[3] = {0, 0, 1}, PB[3] = {1, 2, 2};
  study_finding *f = begin(c, ID[j], PAPER[j]);
  const double tol = ORDER_TOL * (c->r->settings.var[j].hi - c->r->settings.var[j].lo);
  snprintf(f->rule, sizeof f->rule, "the three states' optima of %s compared pairwise, equal "
           "when within %g%% of its range (%.3g): agree if every pair is ordered as in the "
           "paper", c->r->settings.var[j].symbol_md, 100 * ORDER_TOL, tol);
  static const char *const KEY[N_REF] = {"normal", "misalignment",
                                                    "misalignment_rubbing"};
  int ok = 1;
  for (int st = 0; st < N_REF; ++st) {
    const study_state_result *R = c->st[st];
    if (!R || !R->complete) {
      add(f->why, "Needs the %s state's optimum: %s. ", state_name(st),
          !R ? "this study did not run it" : "it was not finished");
      ok = 0;
    }
  }
  if (!ok) return;
  double v[N_REF];
  int idx[N_REF] = {0, 1, 2};
  for (int st = 0; st < N_REF; ++st) num(f, KEY[st], v[st] = c->st[st]->optimum[j]);
  for (int a = 0; a < 2; ++a) /* ascending, for the text */
    for (int b = 0; b < 2 - a; ++b)
      if (v[idx[b]] > v[idx[b + 1]]) {
        const int t = idx[b];
        idx[b] = idx[b + 1];
        idx[b + 1] = t;
      }
  for (int i = 0; i < N_REF; ++i)
    add(f->ours, "%s%s %.3g", i == 0 ? "" : relation(v[idx[i - 1]], v[idx[i]], tol) ? " < " : " ≈ ",
        state_name(idx[i]), v[idx[i]]);
  int all = 1;
  for (int i = 0; i < 3; ++i) {
    const int got = relation(v[PA[i]], v[PB[i]], tol);
    if (got == WANT[j][i]) continue;
    static const char *const REL[3] = {"<", "≈", ">"};
    all = 0;
    add(f->why, "%s %s %s here, %s in the paper. ", state_name(PA[i]), REL[got + 1],
        state_name(PB[i]), REL[WANT[j][i] + 1]);
  }
  judge(f, isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]), all);
  if (f->verdict == STUDY_AGREE) f->why[0] = '\0';
}

/* 20. Conclusion (3). */
static void experiment(ctx *c) {
  study_finding *f = begin(c, "experimental-validation",
                           "Conclusion (3): the results will be validated by experiments, the "
                           "next planned step.");
  snprintf(f->rule, sizeof f->rule, "not comparable: a numerical study has no experiment");
  snprintf(f->ours, sizeof f->ours, "no experiment");
  add(f->why, "This study is numerical only. ");
}

size_t study_findings(const study_result *r, study_finding *f, size_t max) {
  if (!r->settings.reference || r->settings.nout < STUDY_PAPER_NH ||
      r->settings.nv < STUDY_PAPER_NV)
    return 0; /* the paper's findings are of its own model */
  ctx *c = calloc(1, sizeof *c);
  if (!c) return 0;
  c->r = r;
  c->f = f;
  c->max = max;
  for (size_t i = 0; i < r->n_states; ++i) {
    const size_t k = r->st[i].state;
    const int st = k < r->settings.n_states ? study_paper_state_of(r->settings.state[k].name) : -1;
    if (st < 0 || st >= N_REF) continue;
    c->st[st] = &r->st[i];
  }
  for (int st = 0; st < N_REF; ++st) {
    const study_state_result *R = c->st[st];
    study_measure_record(verified(R) ? &R->before_rec : NULL, &c->before[st]);
    study_measure_record(verified(R) ? &R->after_rec : NULL, &c->after[st]);
  }
  normal_mainly_1x(c);
  normal_ellipse(c);
  misalignment_adds(c, 1);
  misalignment_adds(c, 2);
  misalignment_higher(c);
  misalignment_vc(c);
  rubbing_1x(c);
  rubbing_2x_3x(c);
  rubbing_continuous(c);
  eight_shaped(c, RSFD_STATE_MISALIGNMENT);
  eight_shaped(c, RSFD_STATE_MISALIGNMENT_RUBBING);
  sensitivity(c, RSFD_STATE_MISALIGNMENT);
  sensitivity(c, RSFD_STATE_MISALIGNMENT_RUBBING);
  for (int st = 0; st < N_REF; ++st) lowers(c, st);
  for (int j = 0; j < STUDY_PAPER_NV; ++j) optimum_order(c, j);
  experiment(c);
  const size_t n = c->n < max ? c->n : max;
  for (size_t i = 0; i < n; ++i) { /* the sentences' last space */
    size_t len = strlen(f[i].why);
    while (len && f[i].why[len - 1] == ' ') f[i].why[--len] = '\0';
  }
  free(c);
  return n;
}
