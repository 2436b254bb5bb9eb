/* The study's simulator (examples/study/study_outputs.h), the engine's batch
 * callback: outputs of short simulations against closed forms (a linear
 * rotor's unbalance orbit, a 2X force of known size) and against values the
 * test computes on its own from the library (the dampers' eccentricity and
 * film force, from the journals' records);
 * the reference model's 1X, 2X, 3X bit for bit as the paper's measure; the
 * same bits on any thread count and from a reused simulation; failures,
 * stops, progress and the verification records. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include <rotorsfd/model_file.h>

#include "study_ellipse.h"
#include "study_outputs.h"
#include "study_spec.h"

#define PI 3.14159265358979323846

static rsfd_model *from_json(const char *text) {
  rsfd_model *m = NULL;
  char msg[RSFD_MODEL_FILE_MSG_MAX];
  if (rsfd_model_load_json_string(&m, text, strlen(text), msg) != RSFD_OK) fail_msg("%s", msg);
  return m;
}

/* Settings on model m: the variables and outputs given, m's states (or as
 * built), short runs. */
static void settings_on(study_settings *s, const rsfd_model *m, const char *const *vars,
                        size_t nv, const char *const *outs, size_t nout) {
  char msg[512];
  study_settings_default(s);
  s->harmonic_tol = 0; /* the fixed settings below */
  s->model = m;
  s->reference = 0;
  s->nv = nv;
  for (size_t j = 0; j < nv; ++j)
    if (study_spec_variable(m, vars[j], &s->var[j], msg, sizeof msg)) fail_msg("%s", msg);
  s->nout = nout;
  for (size_t k = 0; k < nout; ++k)
    if (study_spec_output(m, outs[k], SFDOPT_STUDY_OBJECTIVE, &s->out[k], msg, sizeof msg))
      fail_msg("%s", msg);
  s->n_states = 0;
  if (study_spec_states(m, NULL, 0, s, msg, sizeof msg)) fail_msg("%s", msg);
  if (study_spec_model_start(s, m, s->start, msg, sizeof msg)) fail_msg("%s", msg);
  s->threads = 1;
}

static size_t state_index(const study_settings *s, const char *name) {
  for (size_t i = 0; i < s->n_states; ++i)
    if (strcmp(s->state[i].name, name) == 0) return i;
  fail_msg("no state %s", name);
  return 0;
}

/* A linear rotor: mass M = 1 kg on a spring k with dashpot c to ground,
 * unbalance U = 1e-5 kg m at w = 400 rad/s, no gravity; a 2X force
 * (misalign2x, sleeve 1 kg, dE = dY / 2 = 1e-4 m) switched on in the state
 * "misaligned". */
static const char LINEAR[] =
    "{\"format\": \"rotorsfd-model\", \"version\": 1, \"speed\": 400,"
    " \"response\": {\"station\": \"m\", \"direction\": \"y\"},"
    " \"stations\": [{\"name\": \"m\", \"mass\": 1}],"
    " \"springs\": [{\"name\": \"k\", \"between\": [\"m\", \"ground\"],"
    "                \"stiffness\": 1e6, \"damping\": 200}],"
    " \"unbalances\": [{\"station\": \"m\", \"mass\": 1, \"eccentricity\": 1e-5}],"
    " \"elements\": [{\"type\": \"misalign2x\", \"name\": \"mis\", \"station\": \"m\","
    "                 \"enabled\": false, \"mass\": 1, \"parallel\": 2e-4, \"length\": 0.1}],"
    " \"states\": {\"balanced\": {\"off\": [\"mis\"]}, \"misaligned\": {\"on\": [\"mis\"]}}}";
enum { LIN_OUT = 7 };
static const char *const LIN_OUTS[LIN_OUT] = {"1X",     "1X@m.x",     "orbit1X@m", "2X",
                                              "ground", "force@mis", "orbit2X"};

/* The steady unbalance orbit of the linear rotor is a forward circle of
 * radius r = U w^2 / |k - M w^2 + i c w|, lagging the force by
 * th = atan2(c w, k - M w^2): x = r cos(w t - th), y = r sin(w t - th), t
 * from the record's start (a whole number of revolutions). Its force to
 * ground |k q + c q'| = r |k + i c w|. Two designs, k = 1e6 and 2e6. */
static void linear_rotor_closed_form(void **state) {
  (void)state;
  rsfd_model *m = from_json(LINEAR);
  const char *vars[1] = {"k.stiffness=5e5:4e6"};
  study_settings s;
  settings_on(&s, m, vars, 1, LIN_OUTS, LIN_OUT);
  s.transient_revs = 100;
  s.record_revs = 20;
  s.steps_per_rev = 1024;
  assert_int_equal(study_outputs_component_count(&s), 6); /* the harmonics 1X, 1X@m.x, 2X */
  const double X[2] = {1e6, 2e6}, w = 400, c = 200, U = 1e-5;
  double y[2 * LIN_OUT], ph[2 * 6];
  int status[2];
  char why[2 * 256];
  study_eval_ctx ctx = {&s, state_index(&s, "balanced"), {NULL, NULL}, NULL};
  assert_int_equal(study_evaluate(&ctx, SFDOPT_STUDY_PHASE_DESIGNS, 2, X, y, ph, status, why, 256),
                   0);
  for (int i = 0; i < 2; ++i) {
    const double k = X[i], re = k - w * w, r = U * w * w / hypot(re, c * w);
    const double th = atan2(c * w, re);
    if (status[i] != RSFD_OK) fail_msg("%s", &why[256 * i]);
    const double *yi = &y[i * LIN_OUT], *ci = &ph[i * 6];
    assert_true(fabs(yi[0] - r) < 1e-6 * r);  /* 1X, y */
    assert_true(fabs(yi[1] - r) < 1e-6 * r);  /* 1X, x */
    assert_true(fabs(yi[2] - r) < 1e-6 * r);  /* the orbit: a circle of radius r */
    assert_true(yi[3] < 1e-9 * r);            /* 2X: none */
    assert_true(fabs(yi[4] - r * hypot(k, c * w)) < 1e-5 * r * hypot(k, c * w)); /* ground */
    assert_true(yi[5] == 0);                  /* the 2X element is off: no force */
    assert_true(yi[6] < 1e-9 * r);
    /* phasors (Re, Im): y = Re((-r sin th - i r cos th) e^(i w t)),
     * x = Re((r cos th - i r sin th) e^(i w t)) */
    assert_true(fabs(ci[0] + r * sin(th)) < 1e-6 * r && fabs(ci[1] + r * cos(th)) < 1e-6 * r);
    assert_true(fabs(ci[2] - r * cos(th)) < 1e-6 * r && fabs(ci[3] + r * sin(th)) < 1e-6 * r);
    assert_true(hypot(ci[0], ci[1]) == yi[0]); /* the value is the phasor's modulus */
  }
  rsfd_model_destroy(m);
}

/* The 2X force F = 2 m dE w^2 = 32 N turns backwards at 2 w, (x, y) =
 * -F (sin 2wt, cos 2wt): its response is a backward circle of radius
 * F / |k - 4 M w^2 + 2 i c w|, beside the 1X circle, which it leaves alone. */
static void linear_rotor_2x_force(void **state) {
  (void)state;
  rsfd_model *m = from_json(LINEAR);
  const char *vars[1] = {"k.stiffness=5e5:4e6"};
  study_settings s;
  settings_on(&s, m, vars, 1, LIN_OUTS, LIN_OUT);
  s.transient_revs = 100;
  s.record_revs = 20;
  s.steps_per_rev = 1024;
  const double X[1] = {1e6}, w = 400, c = 200, k = 1e6, U = 1e-5;
  const double F = 2 * 1 * 1e-4 * w * w, r1 = U * w * w / hypot(k - w * w, c * w);
  const double r2 = F / hypot(k - 4 * w * w, 2 * c * w);
  double y[LIN_OUT], ph[6];
  int status;
  char why[256];
  study_eval_ctx ctx = {&s, state_index(&s, "misaligned"), {NULL, NULL}, NULL};
  assert_int_equal(study_evaluate(&ctx, SFDOPT_STUDY_PHASE_DESIGNS, 1, X, y, ph, &status, why,
                                  sizeof why), 0);
  if (status != RSFD_OK) fail_msg("%s", why);
  assert_true(fabs(y[0] - r1) < 1e-6 * r1);
  assert_true(fabs(y[3] - r2) < 1e-6 * r2);  /* 2X, y */
  assert_true(fabs(y[6] - r2) < 1e-6 * r2);  /* the 2X orbit: a circle too */
  assert_true(fabs(y[5] - F) < 1e-12 * F);   /* the element's peak force */
  rsfd_model_destroy(m);
}

/* The ellipse's major semi-axis from two phasors, against closed forms. */
static void orbit_axis_closed_form(void **state) {
  (void)state;
  double a;
  /* a circle of radius r: x = r cos, y = r sin -> X = r, Y = -i r */
  study_ellipse_axis_ratio((const double[2]){2.5, 0}, (const double[2]){0, -2.5}, &a);
  assert_true(fabs(a - 2.5) < 1e-15);
  /* a line along x of amplitude 3 */
  assert_true(study_ellipse_axis_ratio((const double[2]){3, 0}, (const double[2]){0, 0}, &a) == 0);
  assert_true(a == 3);
  /* x = 3 cos, y = 1 sin rotated by 30 degrees, any phase: semi-axes 3 and 1 */
  const double ca = cos(PI / 6), sa = sin(PI / 6), p = 0.7;
  /* u = 3 cos(t + p), v = sin(t + p): U = 3 e^(ip), V = -i e^(ip) */
  const double U[2] = {3 * cos(p), 3 * sin(p)}, V[2] = {sin(p), -cos(p)};
  const double X[2] = {ca * U[0] - sa * V[0], ca * U[1] - sa * V[1]};
  const double Y[2] = {sa * U[0] + ca * V[0], sa * U[1] + ca * V[1]};
  const double ratio = study_ellipse_axis_ratio(X, Y, &a);
  assert_true(fabs(a - 3) < 1e-14 && fabs(ratio - 1.0 / 3) < 1e-14);
}

/* Two journals on springs to ground, each in its damper (clearances 1e-4
 * and 5e-5 m), unbalanced; the second switched off in the state "one". */
static const char DAMPERS[] =
    "{\"format\": \"rotorsfd-model\", \"version\": 1, \"speed\": 600,"
    " \"response\": {\"station\": \"j1\", \"direction\": \"x\"},"
    " \"stations\": [{\"name\": \"j1\", \"mass\": 1, \"damping\": 50},"
    "                {\"name\": \"j2\", \"mass\": 2, \"damping\": 50}],"
    " \"springs\": [{\"name\": \"k1\", \"between\": [\"j1\", \"ground\"], \"stiffness\": 1e6},"
    "               {\"name\": \"k2\", \"between\": [\"j2\", \"ground\"], \"stiffness\": 2e6}],"
    " \"unbalances\": [{\"station\": \"j1\", \"mass\": 1, \"eccentricity\": 4e-5},"
    "                  {\"station\": \"j2\", \"mass\": 1, \"eccentricity\": 1e-4}],"
    " \"elements\": [{\"type\": \"sfd\", \"name\": \"d1\", \"journal\": \"j1\", \"clearance\": 1e-4},"
    "                {\"type\": \"sfd\", \"name\": \"d2\", \"journal\": \"j2\", \"clearance\": 5e-5}],"
    " \"states\": {\"both\": {}, \"one\": {\"off\": [\"d2\"]}}}";

/* The largest eccentricity ratio of each damper, computed here from the
 * journals' records of a separate run: max |q| / c over the record; and
 * d1's peak film force, rsfd_sfd_force at each recorded point. */
static void eps_by_hand(const rsfd_model *m, const study_settings *s, int model_state, double x,
                        double eps[2], double *force1) {
  rsfd_model *c;
  rsfd_sim *sim;
  char msg[256];
  assert_int_equal(rsfd_model_clone(m, &c), RSFD_OK);
  assert_int_equal(rsfd_model_apply_state(c, model_state), RSFD_OK);
  assert_int_equal(study_spec_apply(s, c, &x, msg, sizeof msg), 0);
  assert_int_equal(rsfd_sim_create(&sim, c), RSFD_OK);
  rsfd_sim_set(sim, RSFD_SIM_TRANSIENT_REVS, (double)s->transient_revs);
  rsfd_sim_set(sim, RSFD_SIM_RECORD_REVS, (double)s->record_revs);
  int rec[2];
  assert_int_equal(rsfd_sim_add_record(sim, 0, 1, &rec[0]), RSFD_OK);
  assert_int_equal(rsfd_sim_add_record(sim, 1, 1, &rec[1]), RSFD_OK);
  assert_int_equal(rsfd_sim_run(sim), RSFD_OK);
  const double clearance[2] = {x, 5e-5};
  for (int j = 0; j < 2; ++j) {
    const double *qx, *qy;
    size_t n;
    assert_int_equal(rsfd_sim_record_data(sim, rec[j], RSFD_CHANNEL_X, &qx, &n), RSFD_OK);
    assert_int_equal(rsfd_sim_record_data(sim, rec[j], RSFD_CHANNEL_Y, &qy, &n), RSFD_OK);
    double e = 0;
    for (size_t i = 0; i < n; ++i) e = fmax(e, hypot(qx[i], qy[i]) / clearance[j]);
    eps[j] = e;
    if (j > 0) continue;
    /* d1's film force at the same grid points, through the public force call */
    const double *vx, *vy;
    assert_int_equal(rsfd_sim_record_data(sim, rec[j], RSFD_CHANNEL_VX, &vx, &n), RSFD_OK);
    assert_int_equal(rsfd_sim_record_data(sim, rec[j], RSFD_CHANNEL_VY, &vy, &n), RSFD_OK);
    const rsfd_sfd *d = rsfd_model_sfd(c, 0);
    double f = 0, fxy[2];
    for (size_t i = 0; i < n; ++i) {
      assert_int_equal(rsfd_sfd_force(d, qx[i], qy[i], vx[i], vy[i], fxy), RSFD_OK);
      f = fmax(f, hypot(fxy[0], fxy[1]));
    }
    *force1 = f;
  }
  rsfd_sim_destroy(sim);
  rsfd_model_destroy(c);
}

static void eccentricity_of_dampers(void **state) {
  (void)state;
  rsfd_model *m = from_json(DAMPERS);
  const char *vars[1] = {"d1.clearance=6e-5:2e-4"};
  const char *outs[5] = {"eps", "eps@d1", "eps@d2", "eps@d*<=0.9", "force@d1"};
  study_settings s;
  settings_on(&s, m, vars, 1, outs, 5);
  s.transient_revs = 40;
  s.record_revs = 10;
  assert_int_equal(study_outputs_component_count(&s), 0);
  const double X[2] = {1e-4, 7e-5};
  double y[10], e[2], f1 = 0;
  int status[2];
  char why[2 * 256];
  study_record rec[2];
  study_eval_ctx ctx = {&s, state_index(&s, "both"), {&rec[0], &rec[1]}, NULL};
  assert_int_equal(study_evaluate(&ctx, SFDOPT_STUDY_PHASE_VERIFICATION, 2, X, y, NULL, status,
                                  why, 256), 0);
  for (int i = 0; i < 2; ++i) {
    assert_int_equal(status[i], RSFD_OK);
    eps_by_hand(m, &s, 0, X[i], e, &f1);
    if (!(e[0] > 0.05 && e[1] > 0.05)) fail_msg("eps %g %g", e[0], e[1]); /* the films work */
    const double *yi = &y[5 * i];
    assert_true(fabs(yi[1] - e[0]) < 1e-12 * e[0]);
    assert_true(fabs(yi[2] - e[1]) < 1e-12 * e[1]);
    assert_true(yi[0] == fmax(yi[1], yi[2]));
    assert_true(yi[3] == yi[0]);
    assert_true(f1 > 1 && fabs(yi[4] - f1) < 1e-12 * f1); /* the peak film force */
    /* the records name each damper with its eccentricity */
    assert_int_equal(rec[i].n_dampers, 2);
    assert_string_equal(rec[i].damper[0], "d1");
    assert_string_equal(rec[i].damper[1], "d2");
    assert_true(rec[i].max_eps[0] == yi[1] && rec[i].max_eps[1] == yi[2]);
    assert_string_equal(rec[i].station, "j1");
    assert_int_equal(rec[i].direction, 0);
    assert_true(rec[i].n == 10 * 256 && rec[i].speed == 600);
    study_record_free(&rec[i]);
  }
  /* with d2 off: eps is d1's, eps@d2 has no damper on, and says so */
  ctx.state = state_index(&s, "one");
  ctx.rec[0] = ctx.rec[1] = NULL;
  assert_int_equal(study_evaluate(&ctx, SFDOPT_STUDY_PHASE_DESIGNS, 1, X, y, NULL, status, why,
                                  256), 0);
  assert_int_not_equal(status[0], RSFD_OK);
  assert_non_null(strstr(why, "eps@d2"));
  assert_non_null(strstr(why, "switched on"));
  assert_true(isnan(y[0]) && isnan(y[1]));
  rsfd_model_destroy(m);
}

/* Short simulations on the reference model. */
static void short_settings(study_settings *s) {
  study_settings_default(s);
  s->harmonic_tol = 0; /* fixed */
  s->transient_revs = 10;
  s->record_revs = 10;
}

/* The default outputs 1X, 2X, 3X are the paper's measure, bit for bit: the
 * reference model built in the state, the design set, one run, and
 * rsfd_sim_harmonic_phasor; the phasors are the components. */
static void reference_outputs_bit_for_bit(void **state) {
  (void)state;
  study_settings s;
  short_settings(&s);
  assert_int_equal(study_outputs_component_count(&s), 6);
  for (int k = 0; k < 3; ++k) assert_int_equal(study_outputs_components(&s, (size_t)k), 2);
  const rsfd_reference_state ST[3] = {RSFD_STATE_NORMAL, RSFD_STATE_MISALIGNMENT,
                                      RSFD_STATE_MISALIGNMENT_RUBBING};
  const double X[3] = {1.2e-4, 2e6, 0.03};
  for (int i = 0; i < 3; ++i) {
    double y[3], c[6];
    int status;
    char why[256];
    study_eval_ctx ctx = {&s, (size_t)i, {NULL, NULL}, NULL};
    assert_string_equal(s.state[i].name, rsfd_reference_state_name(ST[i]));
    assert_int_equal(study_evaluate(&ctx, SFDOPT_STUDY_PHASE_DESIGNS, 1, X, y, c, &status, why,
                                    sizeof why), 0);
    assert_int_equal(status, RSFD_OK);
    const rsfd_reference_design d = {X[0], X[1], X[2]};
    rsfd_model *m;
    rsfd_sim *sim;
    assert_int_equal(rsfd_reference_create(&m, ST[i], &d), RSFD_OK);
    assert_int_equal(rsfd_sim_create(&sim, m), RSFD_OK);
    rsfd_sim_set(sim, RSFD_SIM_TRANSIENT_REVS, 10);
    rsfd_sim_set(sim, RSFD_SIM_RECORD_REVS, 10);
    assert_int_equal(rsfd_sim_run(sim), RSFD_OK);
    for (int k = 0; k < 3; ++k) {
      double p[2];
      assert_int_equal(rsfd_sim_harmonic_phasor(sim, k + 1.0, RSFD_WINDOW_RECTANGULAR, p), RSFD_OK);
      const double a = hypot(p[0], p[1]);
      assert_memory_equal(&y[k], &a, sizeof a);
      assert_memory_equal(&c[2 * k], p, sizeof p);
    }
    rsfd_sim_destroy(sim);
    rsfd_model_destroy(m);
  }
}

/* The study's default simulations choose their step and record for the
 * harmonic tolerance (STUDY_HARMONIC_TOL, from STUDY_START_STEPS steps per
 * revolution and STUDY_MIN_RECORD revolutions): the outputs those of a run so
 * set, bit for bit; and with the fixed settings (harmonic_tol 0, the
 * simulation's defaults), the paper's 256 steps per revolution and 200 + 200
 * revolutions. */
static void accuracy_and_paper_settings(void **state) {
  (void)state;
  const double X[3] = {4e-5, 3e6, 0.05}; /* a heavy film: the step is refined */
  for (int paper = 0; paper <= 1; ++paper) {
    study_settings s;
    study_settings_default(&s);
    if (paper) s.harmonic_tol = 0;
    double y[3], c[6];
    int status;
    char why[256];
    study_eval_ctx ctx = {&s, 0, {NULL, NULL}, NULL};
    assert_int_equal(study_evaluate(&ctx, SFDOPT_STUDY_PHASE_DESIGNS, 1, X, y, c, &status, why,
                                    sizeof why), 0);
    assert_int_equal(status, RSFD_OK);
    const rsfd_reference_design d = {X[0], X[1], X[2]};
    rsfd_model *m;
    rsfd_sim *sim;
    assert_int_equal(rsfd_reference_create(&m, RSFD_STATE_NORMAL, &d), RSFD_OK);
    assert_int_equal(rsfd_sim_create(&sim, m), RSFD_OK);
    if (!paper) {
      rsfd_sim_set(sim, RSFD_SIM_HARMONIC_TOL, STUDY_HARMONIC_TOL);
      rsfd_sim_set(sim, RSFD_SIM_HARMONIC_FLOOR, STUDY_HARMONIC_FLOOR);
      rsfd_sim_set(sim, RSFD_SIM_STEPS_PER_REV, STUDY_START_STEPS);
      rsfd_sim_set(sim, RSFD_SIM_RECORD_REVS, STUDY_MIN_RECORD);
    }
    assert_int_equal(rsfd_sim_run(sim), RSFD_OK);
    double used = 0;
    rsfd_sim_get_stat(sim, RSFD_SIM_STAT_STEPS_PER_REV_USED, &used);
    assert_true(paper ? used == 256 : used >= 128);
    for (int k = 0; k < 3; ++k) {
      double p[2];
      assert_int_equal(rsfd_sim_harmonic_phasor(sim, k + 1.0, RSFD_WINDOW_RECTANGULAR, p), RSFD_OK);
      const double a = hypot(p[0], p[1]);
      assert_memory_equal(&y[k], &a, sizeof a);
    }
    rsfd_sim_destroy(sim);
    rsfd_model_destroy(m);
  }
}

/* The tally's bins (study_sim_tally): distinct values in increasing order
 * with their counts, whatever the order the counts come in, also past the
 * last bin (counted in it under the least value it holds). */
static void tally_bins_independent_of_order(void **state) {
  (void)state;
  enum { N = STUDY_TALLY_BINS + 6 };
  study_tally_bin up[STUDY_TALLY_BINS], down[STUDY_TALLY_BINS], mixed[STUDY_TALLY_BINS];
  memset(up, 0, sizeof up);
  memset(down, 0, sizeof down);
  memset(mixed, 0, sizeof mixed);
  for (long v = 1; v <= N; ++v) study_tally_count(up, 32 * v, (size_t)v);
  for (long v = N; v >= 1; --v) study_tally_count(down, 32 * v, (size_t)v);
  for (long i = 0; i < N; ++i) { /* a permutation of 1..N */
    const long v = 1 + (7 * i) % N;
    study_tally_count(mixed, 32 * v, (size_t)v);
  }
  assert_memory_equal(up, down, sizeof up);
  assert_memory_equal(up, mixed, sizeof up);
  for (int k = 0; k < STUDY_TALLY_BINS - 1; ++k) {
    assert_int_equal(up[k].value, 32 * (k + 1));
    assert_int_equal(up[k].count, k + 1);
  }
  /* the last bin: values 24 .. 30, counted 24 + ... + 30 */
  assert_int_equal(up[STUDY_TALLY_BINS - 1].value, 32 * STUDY_TALLY_BINS);
  size_t rest = 0;
  for (long v = STUDY_TALLY_BINS; v <= N; ++v) rest += (size_t)v;
  assert_int_equal(up[STUDY_TALLY_BINS - 1].count, rest);
}

typedef struct calls {
  size_t n, last_done, last_total;
  char state[64], phase[64];
} calls;

static void count_progress(void *userdata, const char *st, const char *phase, size_t done,
                           size_t total) {
  calls *c = userdata;
  ++c->n;
  c->last_done = done > c->last_done ? done : c->last_done;
  c->last_total = total;
  snprintf(c->state, sizeof c->state, "%s", st);
  snprintf(c->phase, sizeof c->phase, "%s", phase);
}

/* 1 and 3 threads give the same bits, a failing design included (its
 * outputs NaN, its status and reason kept, the reason with the step
 * check's suggestion in the study's words). */
static void independent_of_threads(void **state) {
  (void)state;
  enum { N = 5 };
  study_settings s;
  short_settings(&s);
  const double X[N * 3] = {8e-5, 3e6, 0.02, 4e-5, 6e5, 0.05, 2e-4, 1e7, 0.005,
                           3e-6, 6e5, 0.005, /* the damper touches its housing */
                           1.2e-4, 5e6, 0.03};
  double y[2][N * 3], c[2][N * 6];
  int status[2][N];
  char why[2][N * 256];
  for (int t = 0; t < 2; ++t) {
    calls seen = {0};
    s.threads = t ? 3 : 1;
    s.progress = count_progress;
    s.progress_data = &seen;
    study_eval_ctx ctx = {&s, 2, {NULL, NULL}, NULL};
    memset(why[t], 0, sizeof why[t]);
    assert_int_equal(study_evaluate(&ctx, SFDOPT_STUDY_PHASE_VALIDATION, N, X, y[t], c[t],
                                    status[t], why[t], 256), 0);
    assert_int_equal(seen.n, N);
    assert_true(seen.last_done == N && seen.last_total == N);
    assert_string_equal(seen.state, "misalignment-rubbing");
    assert_string_equal(seen.phase, "validation");
  }
  assert_memory_equal(y[0], y[1], sizeof y[0]);
  assert_memory_equal(c[0], c[1], sizeof c[0]);
  assert_memory_equal(status[0], status[1], sizeof status[0]);
  assert_memory_equal(why[0], why[1], sizeof why[0]);
  for (int i = 0; i < N; ++i) {
    assert_int_equal(status[0][i] == RSFD_OK, i != 3);
    for (int k = 0; k < 3; ++k) assert_int_equal(isnan(y[0][3 * i + k]), i == 3);
    assert_int_equal(why[0][256 * i] == '\0', i != 3);
  }
  const char *w = &why[0][3 * 256], *tail = " or more steps per revolution)";
  assert_non_null(strstr(w, "touches its housing"));
  assert_non_null(strstr(w, "; the step is too coarse for this model (try "));
  assert_true(strlen(w) > strlen(tail) && strcmp(w + strlen(w) - strlen(tail), tail) == 0);
}

/* One simulation reused from design to design (one thread) gives each
 * design the bits of a run of it alone, also after a design that failed
 * mid-run; a design the model refuses fails with the path named. */
static void reused_matches_alone(void **state) {
  (void)state;
  enum { N = 5 };
  study_settings s;
  short_settings(&s);
  const double X[N * 3] = {2e-4, 1e7, 0.005, 3e-6, 6e5, 0.005, /* fails */
                           8e-5, 3e6, 0.02,  -1,   3e6, 0.02,  /* refused */
                           8e-5, 3e6, 0.02};
  double y[N * 3], c[N * 6];
  int status[N];
  char why[N * 256];
  study_eval_ctx ctx = {&s, 2, {NULL, NULL}, NULL};
  assert_int_equal(study_evaluate(&ctx, SFDOPT_STUDY_PHASE_DESIGNS, N, X, y, c, status, why, 256), 0);
  assert_int_not_equal(status[1], RSFD_OK);
  assert_int_equal(status[3], RSFD_EINVAL);
  assert_non_null(strstr(&why[3 * 256], "sfd*.clearance = -1"));
  for (int i = 0; i < N; ++i) {
    double yi[3], ci[6];
    int si;
    char wi[256] = "";
    assert_int_equal(study_evaluate(&ctx, SFDOPT_STUDY_PHASE_DESIGNS, 1, &X[3 * i], yi, ci, &si,
                                    wi, sizeof wi), 0);
    assert_int_equal(si, status[i]);
    assert_string_equal(wi, &why[256 * i]);
    assert_memory_equal(yi, &y[3 * i], sizeof yi);
    if (si == RSFD_OK) assert_memory_equal(ci, &c[6 * i], sizeof ci);
  }
  assert_memory_equal(&y[6], &y[12], 3 * sizeof(double)); /* the same design twice */
}

/* Once a stop is requested, no design runs: each is marked not run, and
 * the progress callback is not called for it. */
static void stop_marks_not_run(void **state) {
  (void)state;
  study_settings s;
  short_settings(&s);
  volatile sig_atomic_t stop = 1;
  calls seen = {0};
  s.stop = &stop;
  s.threads = 2;
  s.progress = count_progress;
  s.progress_data = &seen;
  const double X[6] = {8e-5, 3e6, 0.02, 1e-4, 2e6, 0.03};
  double y[6], c[12];
  int status[2];
  char why[2 * 256];
  study_eval_ctx ctx = {&s, 0, {NULL, NULL}, NULL};
  assert_int_equal(study_evaluate(&ctx, SFDOPT_STUDY_PHASE_DESIGNS, 2, X, y, c, status, why, 256), 0);
  for (int i = 0; i < 2; ++i) {
    assert_int_equal(status[i], RSFD_ECANCELLED);
    assert_string_equal(&why[256 * i], "not run: the study was stopped");
    assert_true(isnan(y[3 * i]) && isnan(c[6 * i]));
  }
  assert_int_equal(seen.n, 0);
  /* a bad context is the callback's own failure */
  assert_int_not_equal(study_evaluate(NULL, 1, 1, X, y, c, status, why, 256), 0);
  study_eval_ctx bad = {&s, 7, {NULL, NULL}, NULL};
  assert_int_not_equal(study_evaluate(&bad, 1, 1, X, y, c, status, why, 256), 0);
}

/* The verification batch keeps rows 0 and 1's records (the response
 * station's x, y, vx, vy): its 1X is the output's, bit for bit; a third
 * row is not recorded, and other batches leave the records alone. */
static void verification_records(void **state) {
  (void)state;
  study_settings s;
  short_settings(&s);
  s.threads = 2;
  const double X[9] = {8e-5, 3e6, 0.02, 1e-4, 2e6, 0.03, 1.5e-4, 1e6, 0.01};
  double y[9], c[18];
  int status[3];
  char why[3 * 256];
  study_record rec[2];
  study_eval_ctx ctx = {&s, 1, {&rec[0], &rec[1]}, NULL};
  assert_int_equal(study_evaluate(&ctx, SFDOPT_STUDY_PHASE_VERIFICATION, 3, X, y, c, status, why,
                                  256), 0);
  for (int i = 0; i < 2; ++i) {
    assert_int_equal(status[i], RSFD_OK);
    assert_int_equal(rec[i].n, 10 * 256);
    assert_string_equal(rec[i].station, "Md1");
    assert_int_equal(rec[i].direction, 1);
    assert_true(rec[i].steps_per_rev == 256 && rec[i].transient_revs == 10 &&
                rec[i].record_revs == 10);
    assert_true(fabs(rec[i].vc_order - 2.8) < 1e-12);
    assert_int_equal(rec[i].n_dampers, 2);
    assert_string_equal(rec[i].damper[0], "sfd1");
    assert_string_equal(rec[i].damper[1], "sfd2");
    assert_true(rec[i].max_eps[0] > 0 && rec[i].max_eps[0] < 1);
    double p[2];
    assert_int_equal(rsfd_spectrum_phasor_at(rec[i].ch[1], rec[i].n, rec[i].dt, rec[i].speed,
                                             RSFD_WINDOW_RECTANGULAR, p), RSFD_OK);
    const double a = hypot(p[0], p[1]);
    assert_memory_equal(&a, &y[3 * i], sizeof a);
  }
  study_record keep = rec[0];
  assert_int_equal(study_evaluate(&ctx, SFDOPT_STUDY_PHASE_DESIGNS, 1, X, y, c, status, why, 256), 0);
  assert_memory_equal(&keep, &rec[0], sizeof keep);
  study_record_free(&rec[0]);
  study_record_free(&rec[1]);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(linear_rotor_closed_form),
      cmocka_unit_test(linear_rotor_2x_force),
      cmocka_unit_test(orbit_axis_closed_form),
      cmocka_unit_test(eccentricity_of_dampers),
      cmocka_unit_test(reference_outputs_bit_for_bit),
      cmocka_unit_test(accuracy_and_paper_settings),
      cmocka_unit_test(tally_bins_independent_of_order),
      cmocka_unit_test(independent_of_threads),
      cmocka_unit_test(reused_matches_alone),
      cmocka_unit_test(stop_marks_not_run),
      cmocka_unit_test(verification_records),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
