/* The paper's qualitative findings, measured on the study's results
 * (docs/study.md, "The paper's findings, measured"): the measures on the
 * verification records and the verdicts they give by stated rules (the
 * reference model only); and the checks the report makes of every model's
 * study: the chosen design against the start in each objective, the
 * surrogates' errors against 10%, the constraints at the verified design.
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

/* Along one sensitivity curve (np rows of the value and nout outputs, as
 * study_state_result.sens), output k's largest predicted value over its
 * least: 1 where the variable has no effect. NaN if a value is not finite
 * and > 0 (a surrogate of A that dips to zero). */
double study_sensitivity_range(const double *curve, size_t np, size_t nout, size_t k);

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

/* ---- the checks of every model's study ------------------------------------------ */

/* The roles of the outputs in state R (study_state_def.role): bit k set for
 * each output k that is an objective; the number of objectives. */
unsigned study_objectives(const study_settings *s, const study_state_result *R);
size_t study_objective_count(const study_settings *s, const study_state_result *R);
/* Output k's sfdopt_study_role in state R. */
int study_output_role(const study_settings *s, const study_state_result *R, size_t k);
/* Whether a role is a constraint (SFDOPT_STUDY_UPPER or _LOWER), and whether
 * state R has one. */
int study_is_constraint(int role);
int study_has_constraints(const study_settings *s, const study_state_result *R);
/* State R's name (study_state_def), "?" if its index is not a state's. */
const char *study_state_name(const study_settings *s, const study_state_result *R);
/* Whether the state's optimiser gave a front to choose from (NSGA-II on two
 * or more objectives): its pareto.csv, figure and rules. */
int study_has_front(const study_settings *s, const study_state_result *R);

/* A rule of the front as the report names it: "ideal", "improve", or
 * "min-<objective>" in lower case ("min-1x"), into buf[0 .. n). */
void study_rule_name(const study_settings *s, const study_alternative *a, char *buf, size_t n);

/* Bit k set for each objective k of the state that the verified optimum
 * makes worse than the start design (after.y[k] > before.y[k]); 0 when it
 * makes none worse or the state was not verified. */
unsigned study_worse_outputs(const study_settings *s, const study_state_result *R);

/* Bit i set for each rule of R->alt whose simulated design makes no
 * objective worse than the start design. */
unsigned study_rules_no_worse(const study_settings *s, const study_state_result *R);

/* The warning when the verified optimum makes an objective worse than the
 * start design, as one line of plain text into buf[0 .. n): each such
 * objective with its change, and the rules of R->alt whose simulated design
 * would make none worse (or that none would). Returns 0 and writes "" when
 * there is nothing to warn of. */
int study_worse_warning(const study_settings *s, const study_state_result *R, char *buf,
                        size_t n);

/* 1 if a validation error (mean or max, relative) is above the paper's
 * bound (study_paper_error_bound, 10%), 0 if both are within it, -1 if
 * either was not measured. */
int study_error_above_bound(double mean, double max);
/* Bit k set for each output whose validation error is above the bound. */
unsigned study_errors_above_bound(const study_settings *s, const study_state_result *R);

/* Whether value meets a constraint of role (SFDOPT_STUDY_UPPER: value <=
 * limit, SFDOPT_STUDY_LOWER: value >= limit): 1, 0, or -1 if value is not
 * finite; 1 for a role that is not a constraint. */
int study_constraint_met(int role, double value, double limit);
/* Bit k set for each constraint of state R that the values y[] do not meet
 * (a value that is not finite does not meet it). */
unsigned study_constraints_unmet(const study_settings *s, const study_state_result *R,
                                 const double *y);
/* The warning when the verified optimum does not meet a constraint, as one
 * line into buf[0 .. n): each constraint, its limit, the simulated value
 * and what the surrogate predicted. 0 and "" when there is nothing to warn
 * of (also when the state was not verified). */
int study_constraint_warning(const study_settings *s, const study_state_result *R, char *buf,
                             size_t n);

/* Every warning of a study's report, for any model, state by state in the
 * order of r->st: a chosen design worse than its start in an objective
 * (simulated), surrogates whose validation errors are above 10%, a
 * constraint the verified optimum does not meet, failed designs, a failed
 * verification. */
typedef enum study_warning_kind {
  STUDY_WARN_WORSE = 0,
  STUDY_WARN_SURROGATE = 1,
  STUDY_WARN_CONSTRAINT = 2,
  STUDY_WARN_FAILED = 3,
  STUDY_WARN_VERIFICATION = 4
} study_warning_kind;
enum { STUDY_WARNING_TEXT = 1024, STUDY_WARNING_KINDS = 5 };
typedef struct study_warning {
  size_t state;         /* index in r->st */
  study_warning_kind kind;
  unsigned outputs;     /* bit k: output k concerned (WORSE, SURROGATE, CONSTRAINT) */
  char text[STUDY_WARNING_TEXT]; /* one sentence, without its full stop */
} study_warning;
/* The warnings of r into w[0 .. max): their number (at most
 * STUDY_WARNING_KINDS per state begun). */
size_t study_warnings(const study_result *r, study_warning *w, size_t max);
/* "worse-than-start", "surrogate-error", "constraint-not-met",
 * "failed-designs", "verification-failed". */
const char *study_warning_kind_name(study_warning_kind k);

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
 * number; 0 unless r is the reference study (settings.reference), whose
 * outputs 0, 1, 2 are 1X, 2X, 3X and whose states are found by name. The
 * same results give the same findings, bit for bit. */
size_t study_findings(const study_result *r, study_finding *f, size_t max);

#endif /* ROTORSFD_STUDY_FINDINGS_H */
