/* Tests of the study's findings (examples/study/study_findings.h): each measure
 * on a record or curve of known form, against values derived by hand; the
 * warning of an optimum that makes a harmonic worse; and the findings of
 * results that lack states, which must be "not comparable", not crashes. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "study_findings.h"

#define PI 3.14159265358979323846

/* A record of revs revolutions, per samples each: x = sum of the terms
 * a cos(order th + phase), th = 2 pi j / per, plus an offset. */
typedef struct term {
  double a, order, phase;
} term;

static double *record_of(size_t revs, size_t per, double offset, const term *t, int nt) {
  const size_t n = revs * per;
  double *x = malloc(sizeof(double) * n);
  assert_non_null(x);
  for (size_t j = 0; j < n; ++j) {
    const double th = 2 * PI * (double)j / (double)per;
    x[j] = offset;
    for (int i = 0; i < nt; ++i) x[j] += t[i].a * cos(t[i].order * th + t[i].phase);
  }
  return x;
}

static void near(double got, double want, double tol) {
  if (!(fabs(got - want) <= tol)) fail_msg("%.17g, want %.17g (tolerance %g)", got, want, tol);
}

/* The lines of 1X and VC 2.8X are the multiples of 0.2X; a 1.3X line is off
 * them. 10 revolutions put bin k at order k/10: 1X, 2.8X and 1.3X each on
 * one bin (10, 28, 13), the lines on the even bins. Powers a^2/2: 0.5,
 * 0.125, 0.045 of 0.67; the 1.3X line's share 0.045/0.67. */
static void offline_share_of_known_lines(void **state) {
  (void)state;
  assert_int_equal(study_line_denominator(2.8000000000000003, 20), 5);
  assert_int_equal(study_line_denominator(3, 20), 1);
  assert_int_equal(study_line_denominator(0, 20), 1);   /* no VC line: the multiples of 1X */
  assert_int_equal(study_line_denominator(sqrt(2), 20), 0); /* no grid */
  const term t[3] = {{1, 1, 0.3}, {0.5, 2.8, -1}, {0.3, 1.3, 2}};
  double *x = record_of(10, 64, 7e-3, t, 3);
  near(study_ac_power(x, 640), 0.67, 1e-12);
  near(study_offline_share(x, 640, 10, 5, 0), 0.045 / 0.67, 1e-12);
  /* one bin either side of each 0.2X line covers every bin */
  near(study_offline_share(x, 640, 10, 5, 1), 0, 1e-15);
  /* without the 1.3X line nothing is off the lines but round-off */
  double *y = record_of(10, 64, 7e-3, t, 2);
  near(study_offline_share(y, 640, 10, 5, 0), 0, 1e-20);
  /* the multiples of 1X alone: 2.8X is off them too */
  near(study_offline_share(y, 640, 10, 1, 0), 0.125 / 0.625, 1e-12);
  /* 7 revolutions are no whole number of VC periods (5): no measure */
  assert_true(isnan(study_offline_share(x, 7 * 64, 7, 5, 0)));
  assert_true(isnan(study_offline_share(x, 640, 10, 0, 0)));
  double *c = record_of(10, 64, 1, t, 0); /* a constant: no AC power */
  assert_true(isnan(study_offline_share(c, 640, 10, 5, 0)));
  free(x);
  free(y);
  free(c);
}

/* x = A cos b cos th - B sin b sin th, y = A sin b cos th + B cos b sin th
 * is the ellipse of semi-axes A, B turned by b: phasors X = A cos b +
 * i B sin b, Y = A sin b - i B cos b. */
static void ellipse_of_known_axes(void **state) {
  (void)state;
  const double A = 3, B = 1, b = 0.7;
  const double X[2] = {A * cos(b), B * sin(b)}, Y[2] = {A * sin(b), -B * cos(b)};
  double major = 0;
  near(study_ellipse_axis_ratio(X, Y, &major), B / A, 1e-14);
  near(major, A, 1e-14);
  const double Xc[2] = {2, 0}, Yc[2] = {0, -2}; /* a circle, (2 cos, 2 sin) */
  near(study_ellipse_axis_ratio(Xc, Yc, &major), 1, 1e-15);
  near(major, 2, 1e-15);
  const double Xl[2] = {1, 0.5}, Yl[2] = {2, 1}; /* y = 2x: a line */
  near(study_ellipse_axis_ratio(Xl, Yl, NULL), 0, 1e-15);
  const double Z[2] = {0, 0};
  assert_true(isnan(study_ellipse_axis_ratio(Z, Z, &major)));
}

/* Once per revolution a pure 1X motion is one point; a 0.5X term b cos(th/2)
 * in x puts the points at 1 + b and 1 - b in turn: spread b about their mean
 * (an even number of them). */
static void poincare_spread_of_known_records(void **state) {
  (void)state;
  const term cx[1] = {{1, 1, 0}}, sy[1] = {{1, 1, -PI / 2}};
  double *x = record_of(8, 64, 0, cx, 1), *y = record_of(8, 64, 0, sy, 1);
  near(study_poincare_spread(x, y, 512, 64), 0, 1e-14);
  const term half[2] = {{1, 1, 0}, {0.1, 0.5, 0}};
  double *xh = record_of(8, 64, 0, half, 2);
  near(study_poincare_spread(xh, y, 512, 64), 0.1, 1e-14);
  assert_true(isnan(study_poincare_spread(x, y, 64, 64))); /* one point */
  free(x);
  free(y);
  free(xh);
}

/* The phase portrait (y, dy/dth) of y = cos th + a cos(2 th + phi). Two
 * angles m +- d (0 < d < pi) meet where
 *   sin m = -2 a cos d sin(2m + phi),  cos m = -4 a cos d cos(2m + phi);
 * squared and added: 1 = 4 c^2 (1 + 3 cos^2(2m + phi)), c = a cos d, so
 * |a| > |c| >= 1/4 is needed for any crossing. For phi = pi/2 the ratio of
 * the two gives tan m tan 2m = -1/2, which has no real root (3 tan^2 m = -1),
 * so cos m = 0 = cos(2m + phi): m = pi/2, c = 1/2, and the one crossing (at
 * y = 0, th = pi/2 +- d, cos d = 1/(2a)) exists exactly when |a| > 1/2. */
static long phase_portrait_crossings(double a) {
  const double Y[4] = {1, 0, 0, a};       /* 1, a e^(i pi/2) */
  const double V[4] = {0, 1, -2 * a, 0};  /* i k Y_k */
  return study_curve_crossings(Y, V, 2, STUDY_CROSSING_POINTS);
}

static void crossings_of_known_curves(void **state) {
  (void)state;
  assert_int_equal(phase_portrait_crossings(0), 0);
  assert_int_equal(phase_portrait_crossings(0.3), 0);
  assert_int_equal(phase_portrait_crossings(0.45), 0);
  assert_int_equal(phase_portrait_crossings(0.55), 1);
  assert_int_equal(phase_portrait_crossings(0.7), 1);
  assert_int_equal(phase_portrait_crossings(-0.7), 1);
  assert_int_equal(phase_portrait_crossings(3), 1);
  /* an ellipse never crosses itself; the figure 8 (cos th, sin 2th) once */
  const double ex[2] = {1, 0}, ey[2] = {0, -0.5};
  assert_int_equal(study_curve_crossings(ex, ey, 1, STUDY_CROSSING_POINTS), 0);
  const double u8[4] = {1, 0, 0, 0}, v8[4] = {0, 0, 0, -1};
  assert_int_equal(study_curve_crossings(u8, v8, 2, STUDY_CROSSING_POINTS), 1);
  assert_int_equal(study_curve_crossings(u8, v8, 2, 64), 1); /* coarse or fine, the same */
  /* the count does not depend on the axes' scales */
  const double v8s[4] = {0, 0, 0, -1e-9};
  assert_int_equal(study_curve_crossings(u8, v8s, 2, STUDY_CROSSING_POINTS), 1);
  const double bad[4] = {NAN, 0, 0, 0};
  assert_int_equal(study_curve_crossings(bad, v8, 2, STUDY_CROSSING_POINTS), -1);
  assert_int_equal(study_curve_crossings(u8, v8, 2, 3), -1);
}

/* The same through a record: x = cos th, y = cos th + a cos(2th + pi/2) at
 * w rad/s, with their velocities, 10 revolutions of 64 steps. */
static void record_measures(void **state) {
  (void)state;
  enum { REVS = 10, PER = 64, N = REVS * PER };
  const double w = 100, a[2] = {0.3, 0.7};
  for (int i = 0; i < 2; ++i) {
    study_record rec;
    memset(&rec, 0, sizeof rec);
    rec.n = N;
    rec.dt = 2 * PI / w / PER;
    rec.speed = w;
    rec.direction = 1;
    rec.steps_per_rev = PER;
    rec.record_revs = REVS;
    rec.vc_order = 2.8;
    const term x[1] = {{1, 1, 0}}, y[2] = {{1, 1, 0}, {a[i], 2, PI / 2}};
    const term vx[1] = {{w, 1, PI / 2}}, vy[2] = {{w, 1, PI / 2}, {2 * w * a[i], 2, PI}};
    rec.ch[0] = record_of(REVS, PER, 0, x, 1);
    rec.ch[1] = record_of(REVS, PER, 0, y, 2);
    rec.ch[2] = record_of(REVS, PER, 0, vx, 1);
    rec.ch[3] = record_of(REVS, PER, 0, vy, 2);
    study_record_measures m;
    assert_int_equal(study_measure_record(&rec, &m), 0);
    near(m.amp[0], 1, 1e-12);
    near(m.amp[1], a[i], 1e-12);
    near(m.amp[2], 0, 1e-12);
    near(m.vc, 0, 1e-12);
    near(m.share_1x, 0.5 / (0.5 + a[i] * a[i] / 2), 1e-12);
    near(m.offline, 0, 1e-20);
    /* the 1X orbit is the line y = x: axis ratio 0, semi-major sqrt 2 */
    near(m.axis_ratio, 0, 1e-12);
    near(m.major, sqrt(2), 1e-12);
    near(m.spread, 0, 1e-12);
    assert_int_equal(m.cross_phase, i); /* |a| > 1/2 */
    for (int c = 0; c < 4; ++c) free(rec.ch[c]);
  }
  study_record_measures m;
  assert_int_equal(study_measure_record(NULL, &m), -1);
  assert_true(isnan(m.amp[0]) && isnan(m.spread) && m.cross_phase == -1);
}

static void sensitivity_ranges(void **state) {
  (void)state;
  /* rows (value, 1X, 2X, 3X): 1X flat, 2X from 1 to 4, 3X down to 0 */
  const double curve[12] = {1, 2, 1, 1, 2, 2, 4, 0.5, 3, 2, 2, 0};
  near(study_sensitivity_range(curve, 3, 3, 0), 1, 0);
  near(study_sensitivity_range(curve, 3, 3, 1), 4, 0);
  assert_true(isnan(study_sensitivity_range(curve, 3, 3, 2))); /* not > 0 */
  near(study_sensitivity_range(curve, 2, 3, 2), 2, 0);
  assert_true(isnan(study_sensitivity_range(curve, 3, 3, 3))); /* no such output */
  /* one output: rows (value, y), y from 2 to 8 */
  const double one[4] = {1, 2, 2, 8};
  near(study_sensitivity_range(one, 2, 1, 0), 4, 0);
}

static void error_bound(void **state) {
  (void)state;
  assert_int_equal(study_error_above_bound(0.05, 0.08), 0);
  assert_int_equal(study_error_above_bound(0.05, 0.10), 0);
  assert_int_equal(study_error_above_bound(0.05, 0.2), 1);
  assert_int_equal(study_error_above_bound(0.11, 0.2), 1);
  assert_int_equal(study_error_above_bound(NAN, 0.01), -1);
}

static void set_amp(study_design *d, double a1, double a2, double a3) {
  d->status = RSFD_OK;
  d->y[0] = a1;
  d->y[1] = a2;
  d->y[2] = a3;
}

/* Outputs 1X, 2X, 3X (m); state 0 "misalignment" minimises all three,
 * state 1 "normal" 1X alone (2X and 3X monitored), as the paper's. */
static void three_harmonics(study_settings *s) {
  static const char *const name[3] = {"1X", "2X", "3X"};
  memset(s, 0, sizeof *s);
  s->nout = 3;
  for (int k = 0; k < 3; ++k) {
    snprintf(s->out[k].name, sizeof s->out[k].name, "%s", name[k]);
    snprintf(s->out[k].unit, sizeof s->out[k].unit, "m");
    s->out[k].role = SFDOPT_STUDY_OBJECTIVE;
  }
  s->n_states = 2;
  snprintf(s->state[0].name, sizeof s->state[0].name, "misalignment");
  snprintf(s->state[1].name, sizeof s->state[1].name, "normal");
  for (int k = 0; k < 3; ++k) {
    s->state[0].role[k] = SFDOPT_STUDY_OBJECTIVE;
    s->state[1].role[k] = k ? SFDOPT_STUDY_MONITOR : SFDOPT_STUDY_OBJECTIVE;
  }
}

/* The warning names the optimised harmonics made worse and the rules whose
 * design makes none worse (ties are no worse). */
static void worse_than_start(void **state) {
  (void)state;
  study_state_result *R = calloc(1, sizeof *R);
  study_settings *st = calloc(1, sizeof *st);
  assert_non_null(R);
  assert_non_null(st);
  three_harmonics(st);
  R->state = 0;
  R->complete = 1;
  snprintf(R->optimiser, sizeof R->optimiser, "NSGA-II");
  set_amp(&R->before, 1, 1, 1);
  set_amp(&R->after, 1.1, 0.5, 0.5);
  R->n_alt = 4;
  R->alt[0].choice = STUDY_CHOICE_IDEAL;
  R->alt[0].d = R->after;
  R->alt[1].choice = STUDY_CHOICE_MIN;
  R->alt[1].objective = 0;
  set_amp(&R->alt[1].d, 0.9, 1.2, 1);
  R->alt[2].choice = STUDY_CHOICE_IMPROVE;
  set_amp(&R->alt[2].d, 0.95, 0.9, 1);
  R->alt[3].choice = STUDY_CHOICE_MIN;
  R->alt[3].objective = 2;
  R->alt[3].d.status = RSFD_EDIVERGED; /* failed: no design to offer */
  assert_int_equal(study_objective_count(st, R), 3);
  assert_int_equal(study_worse_outputs(st, R), 1);
  assert_int_equal(study_rules_no_worse(st, R), 1u << 2);
  char w[512];
  assert_int_equal(study_worse_warning(st, R, w, sizeof w), 1);
  assert_non_null(strstr(w, "(rule ideal) makes 1X worse"));
  assert_non_null(strstr(w, "+10.0%"));
  assert_non_null(strstr(w, "the rule whose design makes none worse: improve"));
  assert_null(strstr(w, "min-1x"));
  assert_null(strstr(w, "2X"));
  /* a short buffer is cut, not overrun */
  char s[16];
  assert_int_equal(study_worse_warning(st, R, s, sizeof s), 1);
  assert_int_equal(strlen(s), sizeof s - 1);
  /* no rule better: said so */
  set_amp(&R->alt[2].d, 0.95, 1.1, 1);
  assert_int_equal(study_worse_warning(st, R, w, sizeof w), 1);
  assert_non_null(strstr(w, "every rule's design makes one of 1X, 2X, 3X worse"));
  /* 2X and 3X worse */
  set_amp(&R->after, 0.9, 1.5, 2);
  R->alt[0].d = R->after;
  assert_int_equal(study_worse_outputs(st, R), 6);
  assert_int_equal(study_worse_warning(st, R, w, sizeof w), 1);
  assert_non_null(strstr(w, "makes 2X and 3X worse than the start design: 2X"));
  /* the normal state optimises 1X alone: 2X and 3X may grow */
  R->state = 1;
  R->n_alt = 0;
  snprintf(R->optimiser, sizeof R->optimiser, "SQP");
  assert_int_equal(study_objective_count(st, R), 1);
  assert_int_equal(study_worse_outputs(st, R), 0);
  assert_int_equal(study_worse_warning(st, R, w, sizeof w), 0);
  assert_string_equal(w, "");
  set_amp(&R->after, 1.2, 1.5, 2);
  assert_int_equal(study_worse_outputs(st, R), 1);
  assert_int_equal(study_worse_warning(st, R, w, sizeof w), 1);
  assert_non_null(strstr(w, "the optimum makes 1X worse than the start design: 1X 1 -> 1.2 m"));
  assert_non_null(strstr(w, "(+20.0%); SQP offers no other design"));
  /* a failed verification warns of nothing */
  R->after.status = RSFD_EDIVERGED;
  assert_int_equal(study_worse_outputs(st, R), 0);
  assert_int_equal(study_worse_warning(st, R, w, sizeof w), 0);
  free(R);
  free(st);
}

/* Results without states, or with states not verified, give every finding,
 * each "not comparable" with its reason; none crashes on the NaNs. */
static void findings_without_results(void **state) {
  (void)state;
  study_result *r = calloc(1, sizeof *r);
  study_finding *f = calloc(STUDY_MAX_FINDINGS, sizeof *f);
  assert_non_null(r);
  assert_non_null(f);
  study_settings_default(&r->settings);
  size_t n = study_findings(r, f, STUDY_MAX_FINDINGS);
  assert_int_equal(n, 20);
  for (size_t i = 0; i < n; ++i) {
    assert_int_equal(f[i].verdict, STUDY_NOT_COMPARABLE);
    assert_true(strlen(f[i].why) > 0 && strlen(f[i].rule) > 0 && strlen(f[i].paper) > 0);
    for (size_t j = 0; j < i; ++j) assert_string_not_equal(f[i].id, f[j].id);
  }
  /* three states begun, one finished but not verified */
  r->n_states = 3;
  for (int s = 0; s < 3; ++s) {
    r->st[s].state = s;
    for (int k = 0; k < 3; ++k) r->st[s].val_mean[k] = r->st[s].val_max[k] = NAN;
  }
  r->st[1].complete = 1;
  r->st[1].before.status = RSFD_OK;
  r->st[1].after.status = RSFD_EDIVERGED;
  n = study_findings(r, f, STUDY_MAX_FINDINGS);
  assert_int_equal(n, 20);
  for (size_t i = 0; i < n; ++i) assert_int_equal(f[i].verdict, STUDY_NOT_COMPARABLE);
  assert_non_null(strstr(f[2].why, "could not be verified"));
  /* a model not the paper's has none of its findings */
  r->settings.reference = 0;
  assert_int_equal(study_findings(r, f, STUDY_MAX_FINDINGS), 0);
  r->settings.reference = 1;
  /* fewer slots than findings: the first ones, the same */
  study_finding g[3];
  assert_int_equal(study_findings(r, g, 3), 3);
  assert_string_equal(g[2].id, f[2].id);
  free(r);
  free(f);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(offline_share_of_known_lines),
      cmocka_unit_test(ellipse_of_known_axes),
      cmocka_unit_test(poincare_spread_of_known_records),
      cmocka_unit_test(crossings_of_known_curves),
      cmocka_unit_test(record_measures),
      cmocka_unit_test(sensitivity_ranges),
      cmocka_unit_test(error_bound),
      cmocka_unit_test(worse_than_start),
      cmocka_unit_test(findings_without_results),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
