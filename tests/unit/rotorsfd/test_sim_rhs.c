/* The public right-hand side (sim.h): a host integrator over rsfd_sim_rhs
 * reproduces rsfd_sim_run's records (hand-written RK4, GSL's odeiv2), the
 * Jacobian against differences of the right-hand side and the closed form
 * of a linear model, and bad input. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <stdlib.h>

#include "rotorsfd/reference.h"
#include "rotorsfd/sim.h"
#include "rotorsfd/status.h"
#include "test_util.h"

static rsfd_sim *sim_of(rsfd_model *m) {
  rsfd_sim *s;
  assert_int_equal(rsfd_sim_create(&s, m), RSFD_OK);
  rsfd_model_destroy(m);
  return s;
}

static rsfd_sim *reference_sim(rsfd_reference_state st) {
  rsfd_model *m;
  assert_int_equal(rsfd_reference_create(&m, st, NULL), RSFD_OK);
  return sim_of(m);
}

/* A model whose forces do not depend on the shaft angle (no unbalance,
 * bearing, coupling or 2X element), nonlinear through a damper and a rub:
 * a disk on a shaft to a journal in a squeeze film damper on a cage, falling
 * from rest under gravity onto the rub's stator. */
static rsfd_model *angle_free(void) {
  rsfd_model *m;
  rsfd_sfd *f;
  rsfd_rub *r;
  assert_int_equal(rsfd_model_create(&m), RSFD_OK);
  rsfd_model_set(m, RSFD_MODEL_GRAVITY, 9.81);
  rsfd_model_add_station(m, 10.0, 500.0, NULL);
  rsfd_model_add_station(m, 1.0, 0.0, NULL);
  rsfd_model_add_spring(m, 0, 1, 1e6, 0.0, NULL);
  rsfd_model_add_spring(m, 1, RSFD_GROUND, 3e6, 0.0, NULL);
  assert_int_equal(rsfd_sfd_create(&f), RSFD_OK);
  assert_int_equal(rsfd_model_add_sfd(m, f, 1, RSFD_GROUND, NULL), RSFD_OK);
  assert_int_equal(rsfd_rub_create(&r), RSFD_OK);
  /* the disk overshoots its equilibrium by about its static deflection,
   * 1.3e-4 m, into a stator 1e-4 m away */
  rsfd_rub_set(r, RSFD_RUB_GAP, 1e-4);
  rsfd_rub_set(r, RSFD_RUB_STIFFNESS, 1e6);
  assert_int_equal(rsfd_model_add_rub(m, r, 0, NULL), RSFD_OK);
  rsfd_sfd_destroy(f);
  rsfd_rub_destroy(r);
  return m;
}

/* One classical RK4 step over the public right-hand side, written in the
 * order of integrator_rk4.c: k1 + 2 k2 + 2 k3 accumulated as computed, the
 * end time t1 itself (not t + h). */
static int rk4_step(rsfd_sim *s, double t, double t1, double *y, size_t n) {
  double *k = malloc(n * sizeof *k), *acc = malloc(n * sizeof *acc);
  double *yt = malloc(n * sizeof *yt);
  assert_true(k && acc && yt);
  const double h = t1 - t, h2 = 0.5 * h, tm = t + h2;
  int rc = rsfd_sim_rhs(s, t, y, k, n);
  for (size_t i = 0; rc == RSFD_OK && i < n; ++i) acc[i] = k[i], yt[i] = y[i] + h2 * k[i];
  if (rc == RSFD_OK) rc = rsfd_sim_rhs(s, tm, yt, k, n);
  for (size_t i = 0; rc == RSFD_OK && i < n; ++i) acc[i] += 2.0 * k[i], yt[i] = y[i] + h2 * k[i];
  if (rc == RSFD_OK) rc = rsfd_sim_rhs(s, tm, yt, k, n);
  for (size_t i = 0; rc == RSFD_OK && i < n; ++i) acc[i] += 2.0 * k[i], yt[i] = y[i] + h * k[i];
  if (rc == RSFD_OK) rc = rsfd_sim_rhs(s, t1, yt, k, n);
  for (size_t i = 0; rc == RSFD_OK && i < n; ++i) y[i] += h / 6.0 * (acc[i] + k[i]);
  free(k);
  free(acc);
  free(yt);
  return rc;
}

/* The response record a host gets: the response station's x, y, vx, vy at
 * every grid point of the record window, integrated by RK4 (adaptive = 0) or
 * by GSL's rkf45 with the run's control (adaptive = 1). out[c] holds
 * channel c, RECORD * spr samples. */
typedef struct host_gsl {
  rsfd_sim *s;
  size_t n;
} host_gsl;

static int gsl_f(double t, const double y[], double dydt[], void *params) {
  const host_gsl *h = params;
  const int rc = rsfd_sim_rhs(h->s, t, y, dydt, h->n);
  return rc == RSFD_OK ? GSL_SUCCESS : rc == RSFD_ECALLBACK ? GSL_EBADFUNC : GSL_EDOM;
}

static void host_record(rsfd_sim *s, int adaptive, double *out[4]) {
  rsfd_model *m = rsfd_sim_model(s);
  double w, spr_d, trans_d, rec_d, resp_d, rtol, atol;
  rsfd_model_get(m, RSFD_MODEL_SPEED, &w);
  rsfd_model_get(m, RSFD_MODEL_RESPONSE_STATION, &resp_d);
  rsfd_sim_get(s, RSFD_SIM_STEPS_PER_REV, &spr_d);
  rsfd_sim_get(s, RSFD_SIM_TRANSIENT_REVS, &trans_d);
  rsfd_sim_get(s, RSFD_SIM_RECORD_REVS, &rec_d);
  rsfd_sim_get(s, RSFD_SIM_RTOL, &rtol);
  rsfd_sim_get(s, RSFD_SIM_ATOL, &atol);
  const long long spr = (long long)spr_d, ktrans = (long long)trans_d * spr;
  const long long ktotal = ktrans + (long long)rec_d * spr;
  const double dt = 2 * TEST_PI / (w * (double)spr);
  size_t n;
  assert_int_equal(rsfd_sim_state_size(s, &n), RSFD_OK);
  const size_t nd = n / 2, d = 2 * (size_t)resp_d;
  double *y = malloc(n * sizeof *y);
  assert_non_null(y);
  assert_int_equal(rsfd_sim_initial_state(s, y, n), RSFD_OK);
  host_gsl hg = {s, n};
  gsl_odeiv2_system sys = {gsl_f, NULL, n, &hg};
  gsl_odeiv2_step *st = NULL;
  gsl_odeiv2_control *c = NULL;
  gsl_odeiv2_evolve *e = NULL;
  if (adaptive) {
    st = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rkf45, n);
    c = gsl_odeiv2_control_standard_new(atol, rtol, 1.0, 0.0);
    e = gsl_odeiv2_evolve_alloc(n);
    assert_true(st && c && e);
  }
  double h = dt;
  for (long long k = 0; k < ktotal; ++k) {
    if (k >= ktrans) {
      const long long j = k - ktrans;
      out[0][j] = y[d], out[1][j] = y[d + 1], out[2][j] = y[nd + d], out[3][j] = y[nd + d + 1];
    }
    const double t = (double)k * dt, t1 = (double)(k + 1) * dt;
    if (!adaptive) {
      assert_int_equal(rk4_step(s, t, t1, y, n), RSFD_OK);
      continue;
    }
    double tt = t;
    while (tt < t1) assert_int_equal(gsl_odeiv2_evolve_apply(e, c, st, &sys, &tt, t1, &h, y), 0);
  }
  if (adaptive) {
    gsl_odeiv2_evolve_free(e);
    gsl_odeiv2_control_free(c);
    gsl_odeiv2_step_free(st);
  }
  free(y);
}

/* The largest |host - run| over the record's four channels, relative to the
 * channel's largest |run| (0: the same bits); *nsamples the record's length. */
static double record_difference(rsfd_sim *s, int adaptive, size_t *nsamples) {
  const double *run[4];
  size_t len = 0;
  for (int ch = 0; ch < 4; ++ch)
    assert_int_equal(rsfd_sim_record_data(s, 0, (rsfd_channel)ch, &run[ch], &len), RSFD_OK);
  assert_true(len > 0);
  double *host[4];
  for (int ch = 0; ch < 4; ++ch) assert_non_null(host[ch] = malloc(len * sizeof *host[ch]));
  host_record(s, adaptive, host);
  double worst = 0;
  for (int ch = 0; ch < 4; ++ch) {
    double scale = 0, diff = 0;
    for (size_t j = 0; j < len; ++j) {
      scale = fmax(scale, fabs(run[ch][j]));
      if (memcmp(&run[ch][j], &host[ch][j], sizeof(double)) != 0)
        diff = fmax(diff, fabs(run[ch][j] - host[ch][j]));
    }
    if (diff > 0) worst = fmax(worst, scale > 0 ? diff / scale : INFINITY);
    free(host[ch]);
  }
  *nsamples = len;
  return worst;
}

/* With forces that do not depend on the shaft angle, a host's RK4 over the
 * public right-hand side at the run's step is rsfd_sim_run's RK4, bit for
 * bit: the same function, the same operations in the same order. */
static void rk4_reproduces_run_bit_for_bit(void **state) {
  (void)state;
  rsfd_sim *s = sim_of(angle_free());
  rsfd_sim_set(s, RSFD_SIM_START, RSFD_START_REST);
  rsfd_sim_set(s, RSFD_SIM_TRANSIENT_REVS, 0);
  rsfd_sim_set(s, RSFD_SIM_RECORD_REVS, 8);
  if (rsfd_sim_run(s) != RSFD_OK) fail_msg("%s", rsfd_sim_errmsg(s));
  /* both nonlinearities are at work: the damper's journal moves far from its
   * centre, the disk starts beyond the stator's gap and swings past it */
  double eps, q[4];
  assert_int_equal(rsfd_sim_max_eccentricity(s, 0, &eps), RSFD_OK);
  assert_true(eps > 0.3);
  assert_int_equal(rsfd_model_get_static(rsfd_sim_model(s), q, 4), RSFD_OK);
  const double *ry;
  size_t len;
  assert_int_equal(rsfd_sim_record_data(s, 0, RSFD_CHANNEL_Y, &ry, &len), RSFD_OK);
  size_t past = 0;
  for (size_t j = 0; j < len; ++j) past += fabs(ry[j] - q[1]) > 1e-4;
  assert_true(past > 10);
  const double d = record_difference(s, 0, &len);
  assert_true(len == 8 * 256);
  if (d != 0) fail_msg("host RK4 differs from the run by %.3g (relative)", d);
  rsfd_sim_destroy(s);
}

/* The reference model's unbalance, bearings and coupling turn with the shaft:
 * the run's RK4 turns their angles' cosines and sines by the step's rotation
 * (reseeded every 64 steps), the public right-hand side evaluates them at
 * each time, and the two differ by rounding (up to 64 ulps of the forcing).
 * Over 20 revolutions the records agree to 1e-12 of their amplitude
 * (measured: 1.4e-14 in the misalignment-rubbing state). */
static void rk4_reference_model_differs_by_angle_rounding(void **state) {
  (void)state;
  rsfd_sim *s = reference_sim(RSFD_STATE_MISALIGNMENT_RUBBING);
  rsfd_sim_set(s, RSFD_SIM_TRANSIENT_REVS, 10);
  rsfd_sim_set(s, RSFD_SIM_RECORD_REVS, 10);
  assert_int_equal(rsfd_sim_run(s), RSFD_OK);
  size_t len;
  const double d = record_difference(s, 0, &len);
  print_message("reference model, host RK4 vs run: %.3g of the amplitude\n", d);
  assert_true(d <= 1e-12);
  rsfd_sim_destroy(s);
}

/* GSL's rkf45 driven through the public right-hand side, with the run's
 * control (the standard one on y, rtol and atol), first trial step (the grid
 * step) and stops (every grid point), is the run's RSFD_INTEGRATOR_RKF45, bit
 * for bit: the adaptive integrators call this very function. */
static void odeiv2_reproduces_adaptive_run(void **state) {
  (void)state;
  rsfd_sim *s = reference_sim(RSFD_STATE_MISALIGNMENT);
  rsfd_sim_set(s, RSFD_SIM_INTEGRATOR, RSFD_INTEGRATOR_RKF45);
  rsfd_sim_set(s, RSFD_SIM_TRANSIENT_REVS, 2);
  rsfd_sim_set(s, RSFD_SIM_RECORD_REVS, 3);
  assert_int_equal(rsfd_sim_run(s), RSFD_OK);
  size_t len;
  const double d = record_difference(s, 1, &len);
  assert_true(len == 3 * 256);
  if (d != 0) fail_msg("host odeiv2 differs from the run by %.3g (relative)", d);
  rsfd_sim_destroy(s);
}

/* The start state is the run's: the static solution and zero velocity by
 * default (the record's first sample with no transient), and the
 * right-hand side keeps the model it was prepared from until prepared again. */
static void initial_state_and_model_changes(void **state) {
  (void)state;
  rsfd_sim *s = reference_sim(RSFD_STATE_NORMAL);
  size_t n;
  assert_int_equal(rsfd_sim_state_size(s, &n), RSFD_OK);
  assert_true(n == 40);
  double y[40], q[20], dy[40], dy2[40];
  assert_int_equal(rsfd_sim_initial_state(s, y, n), RSFD_OK);
  assert_int_equal(rsfd_model_get_static(rsfd_sim_model(s), q, 20), RSFD_OK);
  assert_memory_equal(y, q, sizeof q);
  for (int i = 20; i < 40; ++i) assert_true(y[i] == 0);
  rsfd_sim_set(s, RSFD_SIM_TRANSIENT_REVS, 0);
  rsfd_sim_set(s, RSFD_SIM_RECORD_REVS, 1);
  assert_int_equal(rsfd_sim_run(s), RSFD_OK);
  const double *x;
  size_t len;
  int resp;
  assert_int_equal(rsfd_sim_record_station(s, 0, &resp), RSFD_OK);
  assert_int_equal(rsfd_sim_record_data(s, 0, RSFD_CHANNEL_Y, &x, &len), RSFD_OK);
  assert_true(x[0] == y[2 * resp + 1]);
  /* at static equilibrium only the unbalance accelerates the disks at t = 0 */
  assert_int_equal(rsfd_sim_rhs(s, 0.0, y, dy, n), RSFD_OK);
  for (int i = 0; i < 20; ++i) assert_true(dy[i] == 0);
  /* a heavier disk changes nothing until the system is prepared again */
  rsfd_model *m = rsfd_sim_model(s);
  const int md1 = rsfd_model_find(m, RSFD_ITEM_STATION, "Md1");
  assert_int_equal(rsfd_model_set_station(m, md1, 30.0, 1500.0), RSFD_OK);
  assert_int_equal(rsfd_sim_rhs(s, 1e-3, y, dy, n), RSFD_OK);
  assert_int_equal(rsfd_sim_rhs(s, 1e-3, y, dy2, n), RSFD_OK);
  assert_memory_equal(dy, dy2, sizeof dy);
  assert_int_equal(rsfd_sim_initial_state(s, y, n), RSFD_OK);
  assert_int_equal(rsfd_sim_rhs(s, 1e-3, y, dy2, n), RSFD_OK);
  assert_true(memcmp(dy, dy2, sizeof dy) != 0);
  /* in place: y and dydt the same array */
  memcpy(dy, y, sizeof y);
  assert_int_equal(rsfd_sim_rhs(s, 1e-3, dy, dy, n), RSFD_OK);
  assert_memory_equal(dy, dy2, sizeof dy);
  rsfd_sim_destroy(s);
}

/* One station on a spring and dashpot to ground with damping to ground and an
 * unbalance: f is linear in y, with
 *     df/dy = [[0, I], [-K/m, -C/m]],  K = k I, C = (c + cg) I,
 *     df/dt = (0, 0, -u w^3 sin(w t + a) / m, u w^3 cos(w t + a) / m), u = m_u e. */
static void jacobian_of_linear_model(void **state) {
  (void)state;
  const double mass = 2.0, k = 5e6, c = 300.0, cg = 40.0, mu = 2.0, e = 1e-5, a = 0.3;
  rsfd_model *m;
  assert_int_equal(rsfd_model_create(&m), RSFD_OK);
  rsfd_model_add_station(m, mass, cg, NULL);
  rsfd_model_add_spring(m, 0, RSFD_GROUND, k, c, NULL);
  rsfd_model_add_unbalance(m, 0, mu, e, a, NULL);
  rsfd_sim *s = sim_of(m);
  double y[4], J[16], dfdt[4];
  assert_int_equal(rsfd_sim_initial_state(s, y, 4), RSFD_OK);
  const double yy[4] = {3e-6, -2e-6, 4e-3, 1e-3}, t = 0.37, w = 1000.0;
  assert_int_equal(rsfd_sim_jacobian(s, t, yy, J, dfdt, 4), RSFD_OK);
  const double K[16] = {0, 0, 1, 0, 0, 0, 0, 1, -k / mass, 0, -(c + cg) / mass, 0,
                        0, -k / mass, 0, -(c + cg) / mass};
  for (int i = 0; i < 16; ++i) {
    if (K[i] == 0 || K[i] == 1)
      assert_true(J[i] == K[i]); /* exact: dq/dt = v, no cross coupling */
    else
      assert_close(J[i], K[i], 1e-9, 0);
  }
  const double ut = mu * e * w * w * w / mass;
  assert_true(dfdt[0] == 0 && dfdt[1] == 0);
  assert_close(dfdt[2], -ut * sin(w * t + a), 1e-7, ut);
  assert_close(dfdt[3], ut * cos(w * t + a), 1e-7, ut);
  /* dfdt may be NULL */
  double J2[16];
  assert_int_equal(rsfd_sim_jacobian(s, t, yy, J2, NULL, 4), RSFD_OK);
  assert_memory_equal(J, J2, sizeof J);
  rsfd_sim_destroy(s);
}

/* The reference model's Jacobian against central differences of the public
 * right-hand side with three times the steps: each entry to 1e-5 of its
 * column's largest (the forces are smooth at the static state; the two
 * steps' truncation errors differ by (3^2 - 1) (step / e)^2 relative, e the
 * clearances and contact deflections of 1e-6 m and more). */
static void jacobian_against_rhs_differences(void **state) {
  (void)state;
  rsfd_sim *s = reference_sim(RSFD_STATE_MISALIGNMENT_RUBBING);
  enum { N = 40, ND = 20 };
  double y[N], yp[N], ym[N], fp[N], fm[N], dfdt[N];
  double *J = malloc(N * N * sizeof *J);
  assert_non_null(J);
  assert_int_equal(rsfd_sim_initial_state(s, y, N), RSFD_OK);
  const double t = 0.01;
  for (int i = ND; i < N; ++i) y[i] = 1e-3 * sin(i); /* a moving state */
  assert_int_equal(rsfd_sim_jacobian(s, t, y, J, dfdt, N), RSFD_OK);
  for (int j = 0; j < N; ++j) {
    const double d = j < ND ? 3e-9 : 3e-6;
    memcpy(yp, y, sizeof y);
    memcpy(ym, y, sizeof y);
    yp[j] += d;
    ym[j] -= d;
    assert_int_equal(rsfd_sim_rhs(s, t, yp, fp, N), RSFD_OK);
    assert_int_equal(rsfd_sim_rhs(s, t, ym, fm, N), RSFD_OK);
    double col = 0;
    for (int i = 0; i < N; ++i) col = fmax(col, fabs(J[i * N + j]));
    for (int i = 0; i < N; ++i) {
      const double fd = (fp[i] - fm[i]) / (yp[j] - ym[j]);
      if (i < ND)
        assert_true(J[i * N + j] == (j == ND + i ? 1.0 : 0.0));
      else
        assert_close(J[i * N + j], fd, 1e-5, col);
    }
  }
  /* df/dt against a step of three microradians */
  const double dt = 3e-6 / 1000.0;
  assert_int_equal(rsfd_sim_rhs(s, t + dt, y, fp, N), RSFD_OK);
  assert_int_equal(rsfd_sim_rhs(s, t - dt, y, fm, N), RSFD_OK);
  double big = 0;
  for (int i = 0; i < N; ++i) big = fmax(big, fabs(dfdt[i]));
  assert_true(big > 0);
  for (int i = 0; i < N; ++i) {
    if (i < ND) assert_true(dfdt[i] == 0);
    assert_close(dfdt[i], (fp[i] - fm[i]) / ((t + dt) - (t - dt)), 1e-5, big);
  }
  free(J);
  rsfd_sim_destroy(s);
}

/* NULL, a wrong size, a call before the system is prepared, a non-finite
 * time or state: RSFD_EINVAL / RSFD_ENONFINITE with a message naming the
 * argument, outputs untouched. A damper out of its clearance: RSFD_ETOUCH
 * naming the element. */
static void bad_input(void **state) {
  (void)state;
  rsfd_sim *s = reference_sim(RSFD_STATE_NORMAL);
  double y[40], dy[40], J[1600];
  size_t n = 7;
  for (int i = 0; i < 40; ++i) dy[i] = -1.0;
  assert_int_equal(rsfd_sim_state_size(NULL, &n), RSFD_EINVAL);
  assert_int_equal(rsfd_sim_state_size(s, NULL), RSFD_EINVAL);
  assert_true(n == 7);
  assert_int_equal(rsfd_sim_rhs(NULL, 0, y, dy, 40), RSFD_EINVAL);
  assert_int_equal(rsfd_sim_initial_state(NULL, y, 40), RSFD_EINVAL);
  assert_int_equal(rsfd_sim_jacobian(NULL, 0, y, J, NULL, 40), RSFD_EINVAL);
  memset(y, 0, sizeof y);
  assert_int_equal(rsfd_sim_rhs(s, 0, y, dy, 40), RSFD_EINVAL);
  assert_contains(rsfd_sim_errmsg(s), "rsfd_sim_rhs: no system prepared");
  assert_contains(rsfd_sim_errmsg(s), "rsfd_sim_initial_state");
  assert_int_equal(rsfd_sim_jacobian(s, 0, y, J, NULL, 40), RSFD_EINVAL);
  assert_contains(rsfd_sim_errmsg(s), "rsfd_sim_jacobian: no system prepared");
  assert_int_equal(rsfd_sim_initial_state(s, NULL, 40), RSFD_EINVAL);
  assert_contains(rsfd_sim_errmsg(s), "rsfd_sim_initial_state: y is NULL");
  assert_int_equal(rsfd_sim_initial_state(s, y, 20), RSFD_EINVAL);
  assert_contains(rsfd_sim_errmsg(s), "n = 20 is not the state size 40 (4 x 10 stations)");
  rsfd_sim_set(s, RSFD_SIM_START, RSFD_START_GIVEN);
  assert_int_equal(rsfd_sim_initial_state(s, y, 40), RSFD_EINVAL);
  assert_contains(rsfd_sim_errmsg(s), "rsfd_sim_initial_state: RSFD_START_GIVEN");
  rsfd_sim_set(s, RSFD_SIM_START, RSFD_START_STATIC);
  for (int i = 0; i < 40; ++i) assert_true(y[i] == 0 && dy[i] == -1.0);
  assert_int_equal(rsfd_sim_initial_state(s, y, 40), RSFD_OK);
  /* the last failure's message stays until the next one */
  assert_contains(rsfd_sim_errmsg(s), "RSFD_START_GIVEN");
  assert_int_equal(rsfd_sim_rhs(s, 0, NULL, dy, 40), RSFD_EINVAL);
  assert_contains(rsfd_sim_errmsg(s), "rsfd_sim_rhs: y is NULL");
  assert_int_equal(rsfd_sim_rhs(s, 0, y, NULL, 40), RSFD_EINVAL);
  assert_contains(rsfd_sim_errmsg(s), "rsfd_sim_rhs: dydt is NULL");
  assert_int_equal(rsfd_sim_jacobian(s, 0, y, NULL, dy, 40), RSFD_EINVAL);
  assert_contains(rsfd_sim_errmsg(s), "rsfd_sim_jacobian: dfdy is NULL");
  assert_int_equal(rsfd_sim_rhs(s, 0, y, dy, 39), RSFD_EINVAL);
  assert_contains(rsfd_sim_errmsg(s), "rsfd_sim_rhs: n = 39 is not the state size 40");
  assert_int_equal(rsfd_sim_jacobian(s, 0, y, J, NULL, 41), RSFD_EINVAL);
  assert_contains(rsfd_sim_errmsg(s), "rsfd_sim_jacobian: n = 41 is not the state size 40");
  assert_int_equal(rsfd_sim_rhs(s, NAN, y, dy, 40), RSFD_EINVAL);
  assert_contains(rsfd_sim_errmsg(s), "rsfd_sim_rhs: t = nan is not finite");
  const double y5 = y[5];
  y[5] = INFINITY;
  assert_int_equal(rsfd_sim_rhs(s, 0, y, dy, 40), RSFD_ENONFINITE);
  assert_contains(rsfd_sim_errmsg(s), "rsfd_sim_rhs: y[5] = inf is not finite");
  y[5] = y5;
  for (int i = 0; i < 40; ++i) assert_true(dy[i] == -1.0);
  /* sfd1's journal (station Mo1) pushed beyond its 8e-5 m clearance */
  rsfd_model *m = rsfd_sim_model(s);
  const int mo1 = rsfd_model_find(m, RSFD_ITEM_STATION, "Mo1");
  y[2 * mo1] = 9e-5;
  assert_int_equal(rsfd_sim_rhs(s, 0, y, dy, 40), RSFD_ETOUCH);
  assert_contains(rsfd_sim_errmsg(s), "rsfd_sim_rhs: element 2 \"sfd1\": ");
  for (int i = 0; i < 40; ++i) assert_true(dy[i] == -1.0);
  assert_int_equal(rsfd_sim_jacobian(s, 0, y, J, NULL, 40), RSFD_ETOUCH);
  assert_contains(rsfd_sim_errmsg(s), "rsfd_sim_jacobian: element 2 \"sfd1\": ");
  rsfd_sim_destroy(s);
  /* a model without stations */
  rsfd_model *e;
  assert_int_equal(rsfd_model_create(&e), RSFD_OK);
  s = sim_of(e);
  assert_int_equal(rsfd_sim_state_size(s, &n), RSFD_OK);
  assert_true(n == 0);
  assert_int_equal(rsfd_sim_initial_state(s, y, 0), RSFD_EINVAL);
  assert_contains(rsfd_sim_errmsg(s), "the model has no stations");
  rsfd_sim_destroy(s);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(rk4_reproduces_run_bit_for_bit),
      cmocka_unit_test(rk4_reference_model_differs_by_angle_rounding),
      cmocka_unit_test(odeiv2_reproduces_adaptive_run),
      cmocka_unit_test(initial_state_and_model_changes),
      cmocka_unit_test(jacobian_of_linear_model),
      cmocka_unit_test(jacobian_against_rhs_differences),
      cmocka_unit_test(bad_input),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
