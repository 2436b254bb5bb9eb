/* The paper's qualitative findings, measured on the study's results
 * (docs/study.md, "The paper's findings, measured"): the measures on the
 * verification records, the verdicts they give by stated rules, and the
 * check that the chosen design made no optimised harmonic worse.
 *
 * The measures take plain arrays, so that each can be checked on a record
 * of known form; study_findings puts them together. Nothing here prints,
 * allocates beyond one spectrum, or fails on NaN: what cannot be measured
 * is NaN, and a finding that needs it is "not comparable". */
#ifndef ROTORSFD_STUDY_FINDINGS_H
#define ROTORSFD_STUDY_FINDINGS_H

#include <stddef.h>

#include "study.h"
#include "study_ellipse.h"

/* ---- measures ---------------------------------------------------------------- */

/* The AC power of x[0 .. n): its variance about the mean. A line of
 * single-sided peak amplitude a carries a^2 / 2 of it. NaN for n < 2. */
double study_ac_power(const double *x, size_t n);

/* The smallest q <= max_q with order * q an integer (to rounding): the
 * lines of a record excited at 1X and at this order, all their
 * combinations m + n order included, are the multiples of 1/q of the shaft
 * speed (the VC order 2.8 gives q = 5). 1 for no such order (<= 0 or not
 * finite); 0 if none is found up to max_q. */
size_t study_line_denominator(double order, size_t max_q);

/* The share of x's AC power off the discrete lines. x covers a whole number
 * revs of revolutions, so that the multiples of 1/q of the shaft speed fall
 * on the bins k = m revs / q; those bins and halfwidth bins either side of
 * each count as lines, the rest as the continuous spectrum. From the
 * rectangular-window spectrum by Parseval: bin k carries amp_k^2 / 2 (the
 * Nyquist bin amp^2). NaN if q is 0 or does not divide revs, if x has no
 * AC power or a sample that is not finite. */
double study_offline_share(const double *x, size_t n, size_t revs, size_t q, size_t halfwidth);

/* The once-per-revolution points (x_j, y_j), j = 0, per_rev, 2 per_rev, ...
 * (a Poincare section, the record starting at a whole revolution): the
 * largest distance of one from their mean, in the units of x and y. 0 for
 * a motion of period one revolution (1X, 2X, 3X ... leave a single point);
 * lines off the multiples of 1X (VC, a continuous spectrum) spread them.
 * NaN for fewer than two points. */
double study_poincare_spread(const double *x, const double *y, size_t n, size_t per_rev);

/* Self-crossings of the closed curve u(th) = Re sum_k U_k e^(i (k+1) th),
 * v(th) = Re sum_k V_k e^(i (k+1) th), k = 0 .. nh-1, the phasors given as
 * (re, im) pairs one after another, th over one revolution, drawn as a
 * polygon of m points: the proper crossings of its non-adjacent edges. An
 * ellipse crosses itself never, a figure 8 once. The count does not depend
 * on the scale of either axis (each is scaled to its largest value first).
 * -1 for m < 4 or a phasor that is not finite. */
long study_curve_crossings(const double *U, const double *V, int nh, size_t m);

/* Along one sensitivity curve (np rows of value, 1X, 2X, 3X, as
 * study_state_result.sens), harmonic k's largest predicted amplitude over
 * its least: 1 where the variable has no effect. NaN if a value is not
 * finite and > 0 (a surrogate of A that dips to zero). */
double study_sensitivity_range(const double *curve, size_t np, int k);

/* What one record shows, for the findings (NaN where it cannot be
 * measured). */
enum { STUDY_FINDING_ORDERS = 5 };
typedef struct study_record_measures {
  double amp[STUDY_FINDING_ORDERS]; /* 1X .. 5X of the response direction (m) */
  double vc;            /* the VC line's amplitude (m), NaN if the model has none */
  double share_1x;      /* 1X's share of the AC power */
  double offline;       /* the share off the lines (study_offline_share) */
  double axis_ratio, major; /* of the 1X orbit (x, y); major in m */
  double spread;        /* Poincare spread over the 1X orbit's semi-major axis */
  long cross_phase, cross_orbit; /* self-crossings of the 1X+2X+3X phase portrait
                                    (response direction, its velocity) and orbit;
                                    -1 if not measured */
} study_record_measures;

/* Bins either side of each line that count as line in the off-line share:
 * none, for a record of whole revolutions puts every line on one bin, and
 * on the reference model one bin either side changes the share by nothing
 * (it stays at round-off, 1e-25, in every state): the steady state leaks
 * nothing. Points of the rebuilt curves whose crossings are counted. */
enum { STUDY_OFFLINE_HALFWIDTH = 0, STUDY_CROSSING_POINTS = 1024 };

/* The measures of rec; -1 (all NaN) if rec holds no record. */
int study_measure_record(const study_record *rec, study_record_measures *m);

/* ---- the chosen design against the start ---------------------------------------- */

/* The harmonics a state's optimiser minimised: 1 (1X, the normal state's
 * SQP) or STUDY_NH (1X, 2X, 3X, NSGA-II). */
int study_optimised_harmonics(const study_state_result *R);

/* Bit k set for each optimised harmonic k the verified optimum makes worse
 * than the start design (after.amp[k] > before.amp[k]); 0 when it makes
 * none worse or the state was not verified. */
unsigned study_worse_harmonics(const study_state_result *R);

/* Bit i set for each rule of R->alt whose simulated design makes no
 * optimised harmonic worse than the start design. */
unsigned study_rules_no_worse(const study_state_result *R);

/* The warning when the verified optimum makes an optimised harmonic worse
 * than the start design, as one line of plain text into buf[0 .. n): each
 * such harmonic with its change, and the rules of R->alt whose simulated
 * design would make none worse (or that none would). Returns 0 and writes
 * "" when there is nothing to warn of. */
int study_worse_warning(const study_state_result *R, char *buf, size_t n);

/* 1 if a validation error (mean or max, relative) is above the paper's
 * bound (study_paper_error_bound, 10%), 0 if both are within it, -1 if
 * either was not measured. */
int study_error_above_bound(double mean, double max);

/* ---- the findings ---------------------------------------------------------------- */

typedef enum study_verdict {
  STUDY_NOT_COMPARABLE = 0,
  STUDY_AGREE = 1,
  STUDY_DIFFER = 2
} study_verdict;

/* "agree", "differ", "not comparable". */
const char *study_verdict_name(study_verdict v);

enum { STUDY_FINDING_NUMS = 16, STUDY_FINDING_TEXT = 768, STUDY_MAX_FINDINGS = 24 };

typedef struct study_finding_num {
  const char *name;     /* a JSON key */
  double value;         /* NaN: not measured */
  int integer;          /* a count */
} study_finding_num;

typedef struct study_finding {
  const char *id;       /* stable, for report.json */
  const char *paper;    /* what the paper says, with its numbers */
  char rule[STUDY_FINDING_TEXT]; /* how the verdict is reached */
  char ours[STUDY_FINDING_TEXT]; /* the measured numbers, in words */
  char why[STUDY_FINDING_TEXT];  /* for differ / not comparable: why, in plain words */
  study_verdict verdict;
  size_t n_num;
  study_finding_num num[STUDY_FINDING_NUMS];
} study_finding;

/* The findings of r, in the report's order, into f[0 .. max): their
 * number. The same results give the same findings, bit for bit. */
size_t study_findings(const study_result *r, study_finding *f, size_t max);

#endif /* ROTORSFD_STUDY_FINDINGS_H */
