/* Peak forces of a run (RSFD_SIM_TRACK_FORCES, sim.h) against hand-derived
 * values:
 * - one station on a spring and dashpot to ground (and a user element that is
 *   a second spring to ground), driven by an unbalance: the steady orbit is a
 *   circle of radius X = m_u e w^2 / |k - m w^2 + i w (c + c_station)|, the
 *   ground receives |(k + k_u) + i w c| X at every instant (the station's
 *   damping to ground is not a support), and the user spring k_u X;
 * - a squeeze film damper on a circular centred orbit: its short-bearing
 *   pi-film force (docs/model.md) at the radius the run reached,
 *   K e/c w sqrt(I2^2 + I3^2) with K = mu Rs L^3 / c^2, I2 = 2 eps/(1-eps^2)^2,
 *   I3 = pi / (2 (1-eps^2)^(3/2)), and the ground's share with the spring;
 * - what is refused (tracking off, a disabled element, no record window);
 * - tracking changes nothing else of a run, bit for bit. */
#include <float.h>
#include <stdlib.h>

#include "rotorsfd/reference.h"
#include "rotorsfd/sim.h"
#include "rotorsfd/status.h"
#include "test_util.h"

#define W 500.0     /* rad/s */
#define MASS 1.0    /* kg */
#define K 1e6       /* N/m, spring to ground */
#define KU 2.5e5    /* N/m, the user element's spring to ground */
#define C 150.0     /* N s/m, the spring's dashpot */
#define CS 50.0     /* N s/m, the station's damping to ground */
#define MU_E 1e-4   /* kg m, unbalance */

/* a spring KU to ground as a user element on (station, ground) */
static int user_spring(void *ud, double t, double a, int n, const double *x, const double *v,
                       double *f) {
  (void)ud, (void)t, (void)a, (void)v;
  assert_int_equal(n, 2);
  f[0] = -KU * x[0];
  f[1] = -KU * x[1];
  f[2] = KU * x[0]; /* the ground's reaction */
  f[3] = KU * x[1];
  return 0;
}

/* RK8PD at tight tolerances (the steady states to ~1e-13), spr points per
 * revolution, trans + rec revolutions, from rest. */
static void precise(rsfd_sim *s, int spr, int trans, int rec) {
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_INTEGRATOR, RSFD_INTEGRATOR_RK8PD), RSFD_OK);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_RTOL, 1e-12), RSFD_OK);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_ATOL, 1e-18), RSFD_OK);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_STEPS_PER_REV, spr), RSFD_OK);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_TRANSIENT_REVS, trans), RSFD_OK);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_RECORD_REVS, rec), RSFD_OK);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_START, RSFD_START_REST), RSFD_OK);
}

static rsfd_sim *linear_sim(int *user, int *rub) {
  rsfd_model *m = NULL;
  assert_int_equal(rsfd_model_create(&m), RSFD_OK);
  assert_int_equal(rsfd_model_set(m, RSFD_MODEL_SPEED, W), RSFD_OK);
  assert_int_equal(rsfd_model_add_station(m, MASS, CS, NULL), RSFD_OK);
  assert_int_equal(rsfd_model_add_spring(m, 0, RSFD_GROUND, K, C, NULL), RSFD_OK);
  assert_int_equal(rsfd_model_add_unbalance(m, 0, 1.0, MU_E, 0.3, NULL), RSFD_OK);
  const int st[2] = {0, RSFD_GROUND};
  assert_int_equal(rsfd_model_add_user_force(m, st, 2, user_spring, NULL, user), RSFD_OK);
  rsfd_rub *r = NULL; /* disabled: no force, and no peak */
  assert_int_equal(rsfd_rub_create(&r), RSFD_OK);
  assert_int_equal(rsfd_model_add_rub(m, r, 0, rub), RSFD_OK);
  rsfd_rub_destroy(r);
  assert_int_equal(rsfd_model_set_element_enabled(m, *rub, 0), RSFD_OK);
  rsfd_sim *s = NULL;
  assert_int_equal(rsfd_sim_create(&s, m), RSFD_OK);
  rsfd_model_destroy(m);
  /* the transient decays as exp(-(c + cs) t / 2m): e^-250 over 100 revs */
  precise(s, 64, 100, 10);
  return s;
}

static void linear_ground_force(void **state) {
  (void)state;
  int user = -1, rub = -1;
  rsfd_sim *s = linear_sim(&user, &rub);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_TRACK_FORCES, 1), RSFD_OK);
  assert_int_equal(rsfd_sim_run(s), RSFD_OK);
  const double re = K + KU - MASS * W * W, im = W * (C + CS);
  const double x = MU_E * W * W / sqrt(re * re + im * im);
  double g = 0, fu = 0;
  assert_int_equal(rsfd_sim_peak_ground_force(s, &g), RSFD_OK);
  assert_close(g, sqrt((K + KU) * (K + KU) + W * W * C * C) * x, 1e-8, 0);
  assert_int_equal(rsfd_sim_peak_element_force(s, user, &fu), RSFD_OK);
  assert_close(fu, KU * x, 1e-8, 0);
  /* the disabled rub has none */
  fu = -1;
  assert_int_equal(rsfd_sim_peak_element_force(s, rub, &fu), RSFD_EINVAL);
  assert_int_equal(rsfd_sim_peak_element_force(s, 2, &fu), RSFD_EINVAL);
  assert_int_equal(rsfd_sim_peak_element_force(s, -1, &fu), RSFD_EINVAL);
  assert_true(fu == -1);
  assert_int_equal(rsfd_sim_peak_element_force(NULL, user, &fu), RSFD_EINVAL);
  assert_int_equal(rsfd_sim_peak_element_force(s, user, NULL), RSFD_EINVAL);
  assert_int_equal(rsfd_sim_peak_ground_force(s, NULL), RSFD_EINVAL);
  assert_int_equal(rsfd_sim_peak_ground_force(NULL, &g), RSFD_EINVAL);
  /* the same run with tracking off: nothing to read */
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_TRACK_FORCES, 0), RSFD_OK);
  assert_int_equal(rsfd_sim_run(s), RSFD_OK);
  assert_int_equal(rsfd_sim_peak_ground_force(s, &g), RSFD_EINVAL);
  assert_int_equal(rsfd_sim_peak_element_force(s, user, &fu), RSFD_EINVAL);
  rsfd_sim_destroy(s);
}

/* A centred station under gravity: its preload, the weight its support
 * carries, reaches the ground with the spring's force; the ground receives
 * G(t) = (k + i w c) q(t) - i m g, q = m_u e w^2 e^(i(w t + a)) / D,
 * D = k - m w^2 + i w (c + c_station), at the record's grid times
 * t_j = (transient + j) 2 pi / (w steps). */
static void centred_station_preload(void **state) {
  (void)state;
  const double grav = 9.81, a = 0.3;
  rsfd_model *m = NULL;
  assert_int_equal(rsfd_model_create(&m), RSFD_OK);
  assert_int_equal(rsfd_model_set(m, RSFD_MODEL_SPEED, W), RSFD_OK);
  assert_int_equal(rsfd_model_set(m, RSFD_MODEL_GRAVITY, grav), RSFD_OK);
  assert_int_equal(rsfd_model_add_station(m, MASS, CS, NULL), RSFD_OK);
  assert_int_equal(rsfd_model_set_centred(m, 0, 1), RSFD_OK);
  assert_int_equal(rsfd_model_add_spring(m, 0, RSFD_GROUND, K, C, NULL), RSFD_OK);
  assert_int_equal(rsfd_model_add_unbalance(m, 0, 1.0, MU_E, a, NULL), RSFD_OK);
  rsfd_sim *s = NULL;
  assert_int_equal(rsfd_sim_create(&s, m), RSFD_OK);
  rsfd_model_destroy(m);
  const int spr = 64, trans = 100, rec = 10;
  precise(s, spr, trans, rec);
  /* a centred station's run starts from the static solution (q = 0 here) */
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_START, RSFD_START_STATIC), RSFD_OK);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_TRACK_FORCES, 1), RSFD_OK);
  assert_int_equal(rsfd_sim_run(s), RSFD_OK);
  const double dr = K - MASS * W * W, di = W * (C + CS), d2 = dr * dr + di * di;
  double peak = 0;
  for (int j = 0; j < rec * spr; ++j) {
    const double t = (double)(trans * spr + j) * 2 * TEST_PI / (W * spr);
    const double f0 = MU_E * W * W, cr = f0 * cos(W * t + a), ci = f0 * sin(W * t + a);
    const double qr = (cr * dr + ci * di) / d2, qi = (ci * dr - cr * di) / d2; /* F / D */
    const double gr = K * qr - W * C * qi, gi = K * qi + W * C * qr - MASS * grav;
    const double mag = hypot(gr, gi);
    peak = mag > peak ? mag : peak;
  }
  double g = 0;
  assert_int_equal(rsfd_sim_peak_ground_force(s, &g), RSFD_OK);
  assert_close(g, peak, 1e-8, 0);
  rsfd_sim_destroy(s);
}

static int cancel_at_once(void *ud, double fraction) {
  (void)ud, (void)fraction;
  return 1;
}

/* a run that ends before the record window measures nothing */
static void no_record_window(void **state) {
  (void)state;
  int user = -1, rub = -1;
  rsfd_sim *s = linear_sim(&user, &rub);
  double g = -1;
  assert_int_equal(rsfd_sim_peak_ground_force(s, &g), RSFD_EINVAL); /* no run yet */
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_TRACK_FORCES, 1), RSFD_OK);
  assert_int_equal(rsfd_sim_set_progress_callback(s, cancel_at_once, NULL), RSFD_OK);
  assert_int_equal(rsfd_sim_run(s), RSFD_ECANCELLED);
  assert_int_equal(rsfd_sim_peak_ground_force(s, &g), RSFD_EINVAL);
  assert_int_equal(rsfd_sim_peak_element_force(s, user, &g), RSFD_EINVAL);
  assert_true(g == -1);
  rsfd_sim_destroy(s);
}

static void parameter(void **state) {
  (void)state;
  int user = -1, rub = -1;
  rsfd_sim *s = linear_sim(&user, &rub);
  double v = -1, lo, hi;
  assert_int_equal((int)RSFD_SIM_TRACK_FORCES, 11);
  assert_int_equal(rsfd_sim_get(s, RSFD_SIM_TRACK_FORCES, &v), RSFD_OK);
  assert_true(v == 0);
  assert_int_equal(rsfd_sim_param_bounds(RSFD_SIM_TRACK_FORCES, &lo, &hi), RSFD_OK);
  assert_true(lo == 0 && hi == 1);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_TRACK_FORCES, 0.5), RSFD_EINVAL);
  assert_contains(rsfd_sim_errmsg(s), "RSFD_SIM_TRACK_FORCES");
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_TRACK_FORCES, 2), RSFD_EINVAL);
  assert_int_equal(rsfd_sim_get(s, RSFD_SIM_TRACK_FORCES, &v), RSFD_OK);
  assert_true(v == 0);
  rsfd_sim_destroy(s);
}

/* ---- a damper on a circular centred orbit ------------------------------------- */

#define SW 800.0  /* rad/s */
#define SK 2e6    /* N/m */
#define SM 2.0    /* kg */
#define RS 0.03
#define SL 0.011
#define SC 8e-5
#define SMU 0.02

static void damper_circular_orbit(void **state) {
  (void)state;
  rsfd_model *m = NULL;
  assert_int_equal(rsfd_model_create(&m), RSFD_OK);
  assert_int_equal(rsfd_model_set(m, RSFD_MODEL_SPEED, SW), RSFD_OK);
  assert_int_equal(rsfd_model_add_station(m, SM, 0.0, NULL), RSFD_OK);
  assert_int_equal(rsfd_model_add_spring(m, 0, RSFD_GROUND, SK, 0.0, NULL), RSFD_OK);
  assert_int_equal(rsfd_model_add_unbalance(m, 0, 1.0, 1e-4, 0.0, NULL), RSFD_OK);
  rsfd_sfd *d = NULL;
  assert_int_equal(rsfd_sfd_create(&d), RSFD_OK);
  assert_int_equal(rsfd_sfd_set(d, RSFD_SFD_RADIUS, RS), RSFD_OK);
  assert_int_equal(rsfd_sfd_set(d, RSFD_SFD_LENGTH, SL), RSFD_OK);
  assert_int_equal(rsfd_sfd_set(d, RSFD_SFD_CLEARANCE, SC), RSFD_OK);
  assert_int_equal(rsfd_sfd_set(d, RSFD_SFD_VISCOSITY, SMU), RSFD_OK);
  int el = -1;
  assert_int_equal(rsfd_model_add_sfd(m, d, 0, RSFD_GROUND, &el), RSFD_OK);
  rsfd_sfd_destroy(d);
  rsfd_sim *s = NULL;
  assert_int_equal(rsfd_sim_create(&s, m), RSFD_OK);
  rsfd_model_destroy(m);
  precise(s, 64, 150, 5);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_TRACK_FORCES, 1), RSFD_OK);
  assert_int_equal(rsfd_sim_run(s), RSFD_OK);
  /* the orbit's radius, and that it is a centred circle */
  const double *x, *y;
  size_t n, ny;
  assert_int_equal(rsfd_sim_record_data(s, 0, RSFD_CHANNEL_X, &x, &n), RSFD_OK);
  assert_int_equal(rsfd_sim_record_data(s, 0, RSFD_CHANNEL_Y, &y, &ny), RSFD_OK);
  assert_true(n == ny && n > 100);
  double rmax = 0, rmin = DBL_MAX;
  for (size_t i = 0; i < n; ++i) {
    const double r = hypot(x[i], y[i]);
    rmax = r > rmax ? r : rmax;
    rmin = r < rmin ? r : rmin;
  }
  assert_close(rmin, rmax, 1e-9, 0);
  const double e = rmax, eps = e / SC;
  assert_true(eps > 0.2 && eps < 0.8);
  const double kk = SMU * RS * SL * SL * SL / (SC * SC);
  const double i2 = 2 * eps / ((1 - eps * eps) * (1 - eps * eps));
  const double i3 = TEST_PI / (2 * pow(1 - eps * eps, 1.5));
  const double fr = -kk * eps * SW * i2, ft = -kk * eps * SW * i3;
  double f = 0, g = 0;
  assert_int_equal(rsfd_sim_peak_element_force(s, el, &f), RSFD_OK);
  assert_close(f, hypot(fr, ft), 1e-8, 0);
  /* the ground: the spring's k q and the damper's reaction, -F */
  assert_int_equal(rsfd_sim_peak_ground_force(s, &g), RSFD_OK);
  assert_close(g, hypot(SK * e - fr, ft), 1e-8, 0);
  rsfd_sim_destroy(s);
}

/* ---- tracking changes nothing else ---------------------------------------------- */

/* every record channel and counter of two runs of the reference model in
 * its misalignment-rubbing state (every kind of element) with tracking off
 * and on: the same bits */
static void run_unchanged(rsfd_integrator integ) {
  rsfd_model *m = NULL;
  assert_int_equal(rsfd_reference_create(&m, RSFD_STATE_MISALIGNMENT_RUBBING, NULL), RSFD_OK);
  rsfd_sim *a = NULL, *b = NULL;
  assert_int_equal(rsfd_sim_create(&a, m), RSFD_OK);
  assert_int_equal(rsfd_sim_create(&b, m), RSFD_OK);
  rsfd_model_destroy(m);
  rsfd_sim *both[2] = {a, b};
  for (int i = 0; i < 2; ++i) {
    assert_int_equal(rsfd_sim_set(both[i], RSFD_SIM_INTEGRATOR, integ), RSFD_OK);
    assert_int_equal(rsfd_sim_set(both[i], RSFD_SIM_TRANSIENT_REVS, 10), RSFD_OK);
    assert_int_equal(rsfd_sim_set(both[i], RSFD_SIM_RECORD_REVS, 10), RSFD_OK);
    assert_int_equal(rsfd_sim_add_record(both[i], 8, 1, NULL), RSFD_OK);
  }
  assert_int_equal(rsfd_sim_set(b, RSFD_SIM_TRACK_FORCES, 1), RSFD_OK);
  assert_int_equal(rsfd_sim_run(a), RSFD_OK);
  assert_int_equal(rsfd_sim_run(b), RSFD_OK);
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 4; ++c) {
      const double *da, *db;
      size_t na, nb;
      assert_int_equal(rsfd_sim_record_data(a, r, (rsfd_channel)c, &da, &na), RSFD_OK);
      assert_int_equal(rsfd_sim_record_data(b, r, (rsfd_channel)c, &db, &nb), RSFD_OK);
      assert_true(na == nb && na > 0);
      assert_memory_equal(da, db, na * sizeof *da);
    }
  for (int st = RSFD_SIM_STAT_RHS_EVALUATIONS; st <= RSFD_SIM_STAT_STATUS; ++st) {
    double va, vb;
    assert_int_equal(rsfd_sim_get_stat(a, (rsfd_sim_stat)st, &va), RSFD_OK);
    assert_int_equal(rsfd_sim_get_stat(b, (rsfd_sim_stat)st, &vb), RSFD_OK);
    assert_memory_equal(&va, &vb, sizeof va);
  }
  /* every element of that state is enabled and has a finite, positive peak */
  const rsfd_model *mm = rsfd_sim_model(b);
  for (int e = 0; e < rsfd_model_element_count(mm); ++e) {
    double f = -1;
    assert_int_equal(rsfd_sim_peak_element_force(b, e, &f), RSFD_OK);
    assert_true(isfinite(f) && f > 0);
  }
  double g = -1;
  assert_int_equal(rsfd_sim_peak_ground_force(b, &g), RSFD_OK);
  assert_true(isfinite(g) && g > 0);
  rsfd_sim_destroy(a);
  rsfd_sim_destroy(b);
}

static void tracking_leaves_run_rk4(void **state) {
  (void)state;
  run_unchanged(RSFD_INTEGRATOR_RK4);
}

static void tracking_leaves_run_adaptive(void **state) {
  (void)state;
  run_unchanged(RSFD_INTEGRATOR_RKF45);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(linear_ground_force),
      cmocka_unit_test(centred_station_preload),
      cmocka_unit_test(no_record_window),
      cmocka_unit_test(parameter),
      cmocka_unit_test(damper_circular_orbit),
      cmocka_unit_test(tracking_leaves_run_rk4),
      cmocka_unit_test(tracking_leaves_run_adaptive),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
