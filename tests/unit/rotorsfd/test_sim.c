/* The simulation handle: options, callbacks, records and the ways a run
 * ends, on small models whose answers are known by hand. */
#include <float.h>

#include "rotorsfd/reference.h"
#include "rotorsfd/sim.h"
#include "rotorsfd/status.h"
#include "test_util.h"

/* one mass on a spring and dashpot to ground, unbalanced */
static rsfd_model *oscillator(void) {
  rsfd_model *m;
  assert_int_equal(rsfd_model_create(&m), RSFD_OK);
  rsfd_model_add_station(m, 2.0, 0.0, NULL);
  rsfd_model_add_spring(m, 0, RSFD_GROUND, 5e6, 300.0, NULL);
  rsfd_model_add_unbalance(m, 0, 2.0, 1e-5, 0.3, NULL);
  return m;
}

static rsfd_sim *sim_of(rsfd_model *m) {
  rsfd_sim *s;
  assert_int_equal(rsfd_sim_create(&s, m), RSFD_OK);
  rsfd_model_destroy(m);
  return s;
}

/* Defaults (docs/simulation.md's response measure), bounds and rejected values. */
static void options(void **state) {
  (void)state;
  rsfd_sim *s = sim_of(oscillator());
  double v, lo, hi;
  rsfd_sim_get(s, RSFD_SIM_STEPS_PER_REV, &v);
  assert_true(v == 256);
  rsfd_sim_get(s, RSFD_SIM_TRANSIENT_REVS, &v);
  assert_true(v == 200);
  rsfd_sim_get(s, RSFD_SIM_RECORD_REVS, &v);
  assert_true(v == 200);
  rsfd_sim_get(s, RSFD_SIM_INTEGRATOR, &v);
  assert_true(v == RSFD_INTEGRATOR_RK4);
  assert_int_equal(rsfd_sim_param_bounds(RSFD_SIM_STEPS_PER_REV, &lo, &hi), RSFD_OK);
  assert_true(lo == 4 && hi == 65536);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_STEPS_PER_REV, 3), RSFD_EINVAL);
  assert_contains(rsfd_sim_errmsg(s), "RSFD_SIM_STEPS_PER_REV");
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_RECORD_REVS, 2.5), RSFD_EINVAL);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_INTEGRATOR, 3), RSFD_EINVAL);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_RTOL, NAN), RSFD_EINVAL);
  assert_int_equal(rsfd_sim_set(s, (rsfd_sim_param)99, 1), RSFD_EINVAL);
  rsfd_sim_get(s, RSFD_SIM_STEPS_PER_REV, &v);
  assert_true(v == 256);
  rsfd_sim_destroy(s);
  assert_int_equal(rsfd_sim_create(&s, NULL), RSFD_EINVAL);
  assert_null(s);
  rsfd_sim_destroy(NULL);
  assert_int_equal(rsfd_sim_add_record(NULL, 0, 1, NULL), RSFD_EINVAL);
  rsfd_sim *t = sim_of(oscillator());
  assert_int_equal(rsfd_sim_add_record(t, 1, 1, NULL), RSFD_EINVAL);
  assert_contains(rsfd_sim_errmsg(t), "station");
  assert_int_equal(rsfd_sim_add_record(t, 0, 0, NULL), RSFD_EINVAL);
  rsfd_sim_destroy(t);
}

/* The one-mass steady state: amplitude m e w^2 / |k - M w^2 + i w c|, to
 * RK4's accuracy at 256 steps per revolution (w_n h = 0.039: an amplitude
 * error of order (w_n h)^4 / 100 ~ 2e-8). The run also sets its counters,
 * and a second run gives the same result. */
static void oscillator_steady_state(void **state) {
  (void)state;
  rsfd_sim *s = sim_of(oscillator());
  rsfd_sim_set(s, RSFD_SIM_TRANSIENT_REVS, 100);
  rsfd_sim_set(s, RSFD_SIM_RECORD_REVS, 10);
  assert_int_equal(rsfd_sim_run(s), RSFD_OK);
  const double w = 1000, re = 5e6 - 2.0 * w * w, im = w * 300.0;
  const double amp = 2.0 * 1e-5 * w * w / hypot(re, im);
  double a, b, n, st;
  assert_int_equal(rsfd_sim_harmonic(s, 1.0, RSFD_WINDOW_RECTANGULAR, &a), RSFD_OK);
  assert_close(a, amp, 1e-7, 0);
  assert_int_equal(rsfd_sim_harmonic(s, 1.0, RSFD_WINDOW_HANN, &b), RSFD_OK);
  assert_close(b, amp, 1e-7, 0);
  rsfd_sim_get_stat(s, RSFD_SIM_STAT_RHS_EVALUATIONS, &n);
  assert_true(n == 4.0 * 110 * 256);
  rsfd_sim_get_stat(s, RSFD_SIM_STAT_STEPS, &st);
  assert_true(st == 110 * 256);
  rsfd_sim_get_stat(s, RSFD_SIM_STAT_END_TIME, &st);
  assert_close(st, 110 * 2 * TEST_PI / w, 1e-14, 0);
  const double *x;
  size_t len;
  double t0, dt;
  assert_int_equal(rsfd_sim_record_data(s, 0, RSFD_CHANNEL_Y, &x, &len), RSFD_OK);
  assert_true(len == 10 * 256);
  rsfd_sim_record_timing(s, 0, &t0, &dt);
  assert_close(t0, 100 * 2 * TEST_PI / w, 1e-14, 0);
  assert_close(dt, 2 * TEST_PI / w / 256, 1e-14, 0);
  const double x5 = x[5];
  assert_int_equal(rsfd_sim_run(s), RSFD_OK);
  assert_int_equal(rsfd_sim_record_data(s, 0, RSFD_CHANNEL_Y, &x, &len), RSFD_OK);
  assert_true(x[5] == x5);
  rsfd_sim_destroy(s);
}

typedef struct counter {
  long n;
  double last_t;
  long stop_at; /* 0: never */
} counter;

static int count_samples(void *ud, double t, const double *q, const double *v, int ndof) {
  counter *c = ud;
  (void)q;
  (void)v;
  assert_int_equal(ndof, 2);
  if (c->n > 0) assert_true(t > c->last_t);
  c->last_t = t;
  return ++c->n == c->stop_at;
}

static int count_progress(void *ud, double fraction) {
  counter *c = ud;
  assert_true(fraction > 0 && fraction <= 1);
  c->last_t = fraction;
  return ++c->n == c->stop_at;
}

/* The sample callback sees every grid point, transient included (plus the
 * end state); the progress callback every revolution; each can end the run
 * with its own status, at the time it did. */
static void callbacks(void **state) {
  (void)state;
  rsfd_sim *s = sim_of(oscillator());
  rsfd_sim_set(s, RSFD_SIM_TRANSIENT_REVS, 3);
  rsfd_sim_set(s, RSFD_SIM_RECORD_REVS, 2);
  rsfd_sim_set(s, RSFD_SIM_STEPS_PER_REV, 16);
  counter cs = {0, 0, 0}, cp = {0, 0, 0};
  rsfd_sim_set_sample_callback(s, count_samples, &cs);
  rsfd_sim_set_progress_callback(s, count_progress, &cp);
  assert_int_equal(rsfd_sim_run(s), RSFD_OK);
  assert_int_equal(cs.n, 5 * 16 + 1);
  assert_int_equal(cp.n, 5);
  assert_true(cp.last_t == 1.0);
  /* a sample callback's error */
  cs.n = 0;
  cs.stop_at = 20;
  assert_int_equal(rsfd_sim_run(s), RSFD_ECALLBACK);
  assert_contains(rsfd_sim_errmsg(s), "sample callback");
  double t, st;
  rsfd_sim_get_stat(s, RSFD_SIM_STAT_END_TIME, &t);
  assert_close(t, 19 * 2 * TEST_PI / 1000 / 16, 1e-12, 0);
  rsfd_sim_get_stat(s, RSFD_SIM_STAT_STATUS, &st);
  assert_true(st == RSFD_ECALLBACK);
  /* cancelled after two revolutions: the records hold nothing yet */
  cs.n = 0;
  cs.stop_at = 0;
  cp.n = 0;
  cp.stop_at = 2;
  assert_int_equal(rsfd_sim_run(s), RSFD_ECANCELLED);
  rsfd_sim_get_stat(s, RSFD_SIM_STAT_END_TIME, &t);
  assert_close(t, 2 * 2 * TEST_PI / 1000, 1e-12, 0);
  const double *x;
  size_t n;
  rsfd_sim_record_data(s, 0, RSFD_CHANNEL_X, &x, &n);
  assert_true(n == 0);
  /* removing the callbacks */
  rsfd_sim_set_sample_callback(s, NULL, NULL);
  rsfd_sim_set_progress_callback(s, NULL, NULL);
  assert_int_equal(rsfd_sim_run(s), RSFD_OK);
  rsfd_sim_destroy(s);
}

/* a user element: a linear spring k to ground written by hand */
static int user_spring(void *ud, double t, double angle, int n, const double *x, const double *v,
                       double *f) {
  const double k = *(const double *)ud;
  (void)t;
  (void)angle;
  (void)v;
  for (int i = 0; i < 2 * n; ++i) f[i] = -k * x[i];
  return 0;
}

static int user_fails(void *ud, double t, double angle, int n, const double *x, const double *v,
                      double *f) {
  (void)ud;
  (void)angle;
  (void)n;
  (void)x;
  (void)v;
  (void)f;
  return t > 0.01;
}

static int user_nan(void *ud, double t, double angle, int n, const double *x, const double *v,
                    double *f) {
  (void)ud;
  (void)angle;
  (void)n;
  (void)x;
  (void)v;
  f[0] = t > 0.005 ? NAN : 0.0;
  return 0;
}

/* A user element equal to a built-in spring gives the same motion (to
 * rounding); a failing one ends the run with RSFD_ECALLBACK and names
 * itself; a NaN force is divergence. */
static void user_elements(void **state) {
  (void)state;
  static double k = 5e6;
  rsfd_model *a = oscillator(), *b;
  rsfd_model_create(&b);
  rsfd_model_add_station(b, 2.0, 0.0, NULL);
  rsfd_model_add_spring(b, 0, RSFD_GROUND, 0.0, 300.0, NULL);
  rsfd_model_add_unbalance(b, 0, 2.0, 1e-5, 0.3, NULL);
  const int st[1] = {0};
  int e;
  assert_int_equal(rsfd_model_add_user_force(b, st, 1, user_spring, &k, &e), RSFD_OK);
  rsfd_sim *sa = sim_of(a), *sb = sim_of(b);
  rsfd_sim_set(sa, RSFD_SIM_TRANSIENT_REVS, 2);
  rsfd_sim_set(sb, RSFD_SIM_TRANSIENT_REVS, 2);
  rsfd_sim_set(sa, RSFD_SIM_RECORD_REVS, 2);
  rsfd_sim_set(sb, RSFD_SIM_RECORD_REVS, 2);
  assert_int_equal(rsfd_sim_run(sa), RSFD_OK);
  assert_int_equal(rsfd_sim_run(sb), RSFD_OK);
  const double *xa, *xb;
  size_t na, nb;
  rsfd_sim_record_data(sa, 0, RSFD_CHANNEL_X, &xa, &na);
  rsfd_sim_record_data(sb, 0, RSFD_CHANNEL_X, &xb, &nb);
  assert_true(na == nb && na == 512);
  for (size_t i = 0; i < na; ++i) assert_close(xb[i], xa[i], 1e-12, 1e-9);
  rsfd_sim_destroy(sa);
  rsfd_sim_destroy(sb);

  rsfd_model *c = oscillator();
  assert_int_equal(rsfd_model_add_user_force(c, st, 1, user_fails, NULL, &e), RSFD_OK);
  rsfd_model_set_name(c, RSFD_ITEM_ELEMENT, e, "probe");
  rsfd_sim *sc = sim_of(c);
  assert_int_equal(rsfd_sim_run(sc), RSFD_ECALLBACK);
  double fe, t;
  rsfd_sim_get_stat(sc, RSFD_SIM_STAT_FAILED_ELEMENT, &fe);
  assert_true(fe == e);
  rsfd_sim_get_stat(sc, RSFD_SIM_STAT_END_TIME, &t);
  assert_true(t > 0.01 && t < 0.0101);
  assert_contains(rsfd_sim_errmsg(sc), "probe");
  rsfd_sim_destroy(sc);

  rsfd_model *d = oscillator();
  rsfd_model_add_user_force(d, st, 1, user_nan, NULL, NULL);
  rsfd_sim *sd = sim_of(d);
  assert_int_equal(rsfd_sim_run(sd), RSFD_EDIVERGED);
  assert_contains(rsfd_sim_errmsg(sd), "non-finite");
  rsfd_sim_destroy(sd);
}

/* A displacement bound below the motion ends the run as divergence and
 * names the station. An unbalance 200 times the reference one drives the
 * rings towards their dampers' walls: RK4's stages overshoot into the wall
 * (RSFD_ETOUCH, the element named), while the adaptive integrator follows
 * the exact motion, which the film's force (growing without bound as
 * eps -> 1) keeps off the wall. */
static void divergence_and_touch(void **state) {
  (void)state;
  rsfd_sim *s = sim_of(oscillator());
  rsfd_sim_set(s, RSFD_SIM_MAX_DISPLACEMENT, 1e-7);
  assert_int_equal(rsfd_sim_run(s), RSFD_EDIVERGED);
  assert_contains(rsfd_sim_errmsg(s), "station 0");
  rsfd_sim_destroy(s);

  rsfd_model *m;
  assert_int_equal(rsfd_reference_create(&m, RSFD_STATE_NORMAL, NULL), RSFD_OK);
  assert_int_equal(rsfd_model_set_unbalance(m, 0, 15.0, 2e-3, 0.0), RSFD_OK);
  rsfd_sim *t = sim_of(m);
  rsfd_sim_set(t, RSFD_SIM_TRANSIENT_REVS, 2);
  rsfd_sim_set(t, RSFD_SIM_RECORD_REVS, 2);
  assert_int_equal(rsfd_sim_run(t), RSFD_ETOUCH);
  double fe, tend, eps;
  rsfd_sim_get_stat(t, RSFD_SIM_STAT_FAILED_ELEMENT, &fe);
  assert_true(fe == 2 || fe == 3); /* sfd1 or sfd2 */
  rsfd_sim_get_stat(t, RSFD_SIM_STAT_END_TIME, &tend);
  assert_true(tend > 0 && tend < 4 * 2 * TEST_PI / 1000);
  assert_contains(rsfd_sim_errmsg(t), "sfd");
  assert_contains(rsfd_sim_errmsg(t), "touches");
  rsfd_sim_set(t, RSFD_SIM_INTEGRATOR, RSFD_INTEGRATOR_RKF45);
  assert_int_equal(rsfd_sim_run(t), RSFD_OK);
  assert_int_equal(rsfd_sim_max_eccentricity(t, 2, &eps), RSFD_OK);
  assert_true(eps > 0.9 && eps < 1.0);
  rsfd_sim_destroy(t);
}

/* Start states: from rest, from a given state (a free vibration of the
 * oscillator decaying from a known displacement), and an error when the
 * given state is missing or of the wrong size. */
static void start_states(void **state) {
  (void)state;
  rsfd_model *m;
  rsfd_model_create(&m);
  rsfd_model_add_station(m, 1.0, 0.0, NULL);
  rsfd_model_add_spring(m, 0, RSFD_GROUND, 1e6, 0.0, NULL); /* w_n = 1000 = shaft speed */
  rsfd_sim *s = sim_of(m);
  rsfd_sim_set(s, RSFD_SIM_TRANSIENT_REVS, 0);
  rsfd_sim_set(s, RSFD_SIM_RECORD_REVS, 1);
  rsfd_sim_set(s, RSFD_SIM_START, RSFD_START_GIVEN);
  assert_int_equal(rsfd_sim_run(s), RSFD_EINVAL);
  assert_contains(rsfd_sim_errmsg(s), "RSFD_START_GIVEN");
  const double q[2] = {1e-5, 0}, v[2] = {0, 1e-2};
  assert_int_equal(rsfd_sim_set_initial_state(s, q, v, 2), RSFD_OK);
  assert_int_equal(rsfd_sim_run(s), RSFD_OK);
  /* x = 1e-5 cos(w t), y = 1e-5 sin(w t): a circle at the natural frequency
   * (RK4's phase error over the revolution: 256 (w h)^5 / 120 ~ 2e-8) */
  int r;
  rsfd_sim_add_record(s, 0, 64, &r);
  assert_int_equal(rsfd_sim_run(s), RSFD_OK);
  const double *x, *y;
  size_t n;
  rsfd_sim_record_data(s, 0, RSFD_CHANNEL_X, &x, &n);
  rsfd_sim_record_data(s, 0, RSFD_CHANNEL_Y, &y, &n);
  for (size_t i = 0; i < n; ++i) {
    const double wt = 2 * TEST_PI * (double)i / 256;
    assert_close(x[i], 1e-5 * cos(wt), 1e-7, 1e-5);
    assert_close(y[i], 1e-5 * sin(wt), 1e-7, 1e-5);
  }
  rsfd_sim_record_data(s, r, RSFD_CHANNEL_X, &x, &n);
  assert_true(n == 4);
  const double bad[1] = {NAN};
  assert_int_equal(rsfd_sim_set_initial_state(s, bad, v, 1), RSFD_EINVAL);
  rsfd_sim_set(s, RSFD_SIM_START, RSFD_START_REST);
  assert_int_equal(rsfd_sim_run(s), RSFD_OK);
  rsfd_sim_record_data(s, 0, RSFD_CHANNEL_X, &x, &n);
  assert_true(x[0] == 0 && x[n - 1] == 0); /* no load: it stays at rest */
  rsfd_sim_destroy(s);
}

/* The simulation owns its model: changing it between runs changes the
 * next run, not the caller's model; an invalid response station fails the
 * run with a message. */
static void own_model(void **state) {
  (void)state;
  rsfd_model *m = oscillator();
  rsfd_sim *s;
  rsfd_sim_create(&s, m);
  rsfd_model *own = rsfd_sim_model(s);
  assert_non_null(own);
  assert_true(own != m);
  rsfd_model_set(own, RSFD_MODEL_RESPONSE_STATION, 3);
  assert_int_equal(rsfd_sim_run(s), RSFD_EINVAL);
  assert_contains(rsfd_sim_errmsg(s), "RSFD_MODEL_RESPONSE_STATION");
  double v;
  rsfd_model_get(m, RSFD_MODEL_RESPONSE_STATION, &v);
  assert_true(v == 0);
  double amp;
  assert_int_equal(rsfd_sim_harmonic(s, 1.0, RSFD_WINDOW_RECTANGULAR, &amp), RSFD_EINVAL);
  assert_int_equal(rsfd_sim_max_eccentricity(s, 0, &amp), RSFD_EINVAL);
  rsfd_sim_destroy(s);
  rsfd_model_destroy(m);
}

/* a ring on a spring and a damper, unbalanced: copies index .. index+n */
static void add_ring(rsfd_model *m, double unbalance) {
  rsfd_sfd *d;
  int st;
  assert_int_equal(rsfd_sfd_create(&d), RSFD_OK);
  rsfd_model_add_station(m, 1.0, 0.0, &st);
  rsfd_model_add_spring(m, st, RSFD_GROUND, 3e6, 0.0, NULL);
  rsfd_model_add_unbalance(m, st, 1.0, unbalance, 0.0, NULL);
  assert_int_equal(rsfd_model_add_sfd(m, d, st, RSFD_GROUND, NULL), RSFD_OK);
  rsfd_sfd_destroy(d);
}

/* The right-hand side evaluates dampers two at a time; a damper's force
 * must not depend on its company. Two uncoupled rings, each on its own
 * damper (evaluated as a pair), move exactly as each ring alone (its damper
 * evaluated alone), bit for bit. */
static void damper_pairs_equal_singles(void **state) {
  (void)state;
  rsfd_model *two, *one;
  rsfd_model_create(&two);
  rsfd_model_create(&one);
  add_ring(two, 2e-5);
  add_ring(two, 3e-5);
  add_ring(one, 2e-5);
  rsfd_sim *a = sim_of(two), *b = sim_of(one);
  for (int k = 0; k < 2; ++k) {
    rsfd_sim *s = k ? b : a;
    rsfd_sim_set(s, RSFD_SIM_TRANSIENT_REVS, 5);
    rsfd_sim_set(s, RSFD_SIM_RECORD_REVS, 5);
    assert_int_equal(rsfd_sim_run(s), RSFD_OK);
  }
  const double *xa, *xb;
  size_t na, nb;
  rsfd_sim_record_data(a, 0, RSFD_CHANNEL_X, &xa, &na);
  rsfd_sim_record_data(b, 0, RSFD_CHANNEL_X, &xb, &nb);
  assert_true(na == nb && na > 0);
  double ea;
  assert_int_equal(rsfd_sim_max_eccentricity(a, 0, &ea), RSFD_OK);
  assert_true(ea > 0.05 && ea < 0.9); /* the damper's regular regime */
  for (size_t i = 0; i < na; ++i)
    if (xa[i] != xb[i]) fail_msg("sample %zu: %.17g paired, %.17g alone", i, xa[i], xb[i]);
  rsfd_sim_destroy(a);
  rsfd_sim_destroy(b);
}

/* A damper's largest eccentricity exists only once the record window was
 * reached: not after a run cancelled in the transient, not for a disabled
 * damper, not for an element that is not a damper. */
static void eccentricity_only_when_measured(void **state) {
  (void)state;
  rsfd_model *m;
  assert_int_equal(rsfd_reference_create(&m, RSFD_STATE_NORMAL, NULL), RSFD_OK);
  rsfd_model_set_element_enabled(m, 3, 0); /* sfd2 off */
  rsfd_sim *s = sim_of(m);
  rsfd_sim_set(s, RSFD_SIM_TRANSIENT_REVS, 5);
  rsfd_sim_set(s, RSFD_SIM_RECORD_REVS, 5);
  counter cp = {0, 0, 2};
  rsfd_sim_set_progress_callback(s, count_progress, &cp);
  double eps;
  assert_int_equal(rsfd_sim_run(s), RSFD_ECANCELLED);
  assert_int_equal(rsfd_sim_max_eccentricity(s, 2, &eps), RSFD_EINVAL);
  rsfd_sim_set_progress_callback(s, NULL, NULL);
  assert_int_equal(rsfd_sim_run(s), RSFD_OK);
  assert_int_equal(rsfd_sim_max_eccentricity(s, 2, &eps), RSFD_OK);
  assert_true(eps > 0 && eps < 1);
  assert_int_equal(rsfd_sim_max_eccentricity(s, 3, &eps), RSFD_EINVAL); /* disabled */
  assert_int_equal(rsfd_sim_max_eccentricity(s, 0, &eps), RSFD_EINVAL); /* a bearing */
  rsfd_sim_destroy(s);
}

/* The message is the last failed call's (docs/api-conventions.md): a failed
 * run then a successful one keeps it, a successful setter too; the next
 * failure replaces it. */
static void message_lifetime(void **state) {
  (void)state;
  rsfd_sim *s = sim_of(oscillator());
  assert_string_equal(rsfd_sim_errmsg(s), "");
  rsfd_sim_set(s, RSFD_SIM_TRANSIENT_REVS, 0);
  rsfd_sim_set(s, RSFD_SIM_RECORD_REVS, 2);
  assert_string_equal(rsfd_sim_errmsg(s), "");
  rsfd_sim_set(s, RSFD_SIM_START, RSFD_START_GIVEN);
  assert_int_equal(rsfd_sim_run(s), RSFD_EINVAL);
  const char *msg = rsfd_sim_errmsg(s);
  assert_contains(msg, "rsfd_sim_run: RSFD_START_GIVEN");
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_START, RSFD_START_REST), RSFD_OK);
  assert_int_equal(rsfd_sim_run(s), RSFD_OK);
  assert_ptr_equal(rsfd_sim_errmsg(s), msg);
  assert_contains(rsfd_sim_errmsg(s), "rsfd_sim_run: RSFD_START_GIVEN");
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_STEPS_PER_REV, 3), RSFD_EINVAL);
  assert_contains(rsfd_sim_errmsg(s), "rsfd_sim_set: RSFD_SIM_STEPS_PER_REV");
  assert_int_equal(rsfd_sim_run(s), RSFD_OK);
  assert_contains(rsfd_sim_errmsg(s), "rsfd_sim_set: RSFD_SIM_STEPS_PER_REV");
  rsfd_sim_destroy(s);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(message_lifetime),
      cmocka_unit_test(options),          cmocka_unit_test(oscillator_steady_state),
      cmocka_unit_test(callbacks),        cmocka_unit_test(user_elements),
      cmocka_unit_test(divergence_and_touch), cmocka_unit_test(start_states),
      cmocka_unit_test(own_model),
      cmocka_unit_test(damper_pairs_equal_singles),
      cmocka_unit_test(eccentricity_only_when_measured),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
