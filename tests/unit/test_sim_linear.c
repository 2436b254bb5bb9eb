/* The simulator against the exact linear steady state.
 *
 * The reference rotor with its nonlinear elements replaced by linear ones
 * (each ball bearing by a spring between inner and outer ring, each damper by
 * its e -> 0 linear dashpot), gravity off: its steady response to the two
 * unbalances is x(t) = Re(X e^(i w t)) with (K - w^2 M + i w C) X = F, solved
 * here by LAPACKE's complex solver from matrices this test assembles itself
 * from the numbers of MODEL.md. RK4 must match it to 1e-6 and converge at
 * fourth order; the adaptive integrators must match it too. */
#include <lapacke.h>
#include <stdlib.h>

#include "rotorsfd/reference.h"
#include "rotorsfd/sim.h"
#include "rotorsfd/status.h"
#include "test_util.h"

#define NS 10
#define ND 20
#define W 1000.0
#define KB 5e7 /* linear bearing stiffness, N/m */

/* the damper's e -> 0 limit: (pi/2) mu Rs L^3 / c^3 */
static double damper_coefficient(void) {
  const double mu = 0.02, rs = 0.03, l = 0.011, c = 8e-5;
  return 0.5 * TEST_PI * mu * rs * l * l * l / (c * c * c);
}

/* the reference model, linearised */
static rsfd_model *linear_model(void) {
  rsfd_model *m;
  assert_int_equal(rsfd_reference_create(&m, RSFD_STATE_NORMAL, NULL), RSFD_OK);
  rsfd_model_set(m, RSFD_MODEL_GRAVITY, 0.0);
  for (int e = 0; e < rsfd_model_element_count(m); ++e)
    assert_int_equal(rsfd_model_set_element_enabled(m, e, 0), RSFD_OK);
  assert_int_equal(rsfd_model_add_spring(m, 0, 8, KB, 0, NULL), RSFD_OK);
  assert_int_equal(rsfd_model_add_spring(m, 7, 9, KB, 0, NULL), RSFD_OK);
  const double d = damper_coefficient();
  assert_int_equal(rsfd_model_add_spring(m, 8, RSFD_GROUND, 0, d, NULL), RSFD_OK);
  assert_int_equal(rsfd_model_add_spring(m, 9, RSFD_GROUND, 0, d, NULL), RSFD_OK);
  return m;
}

/* X for the x direction (y is -i X: the unbalance force turns a quarter
 * period later in y). Assembled from MODEL.md, not from the library. */
static void exact_phasors(lapack_complex_double X[NS]) {
  const double mass[NS] = {1, 15, 1, 1, 1, 1, 12, 1, 1, 1};
  const double damp[NS] = {2100, 1500, 2100, 0, 0, 2100, 1500, 2100, 0, 0};
  double K[NS][NS] = {{0}}, C[NS][NS] = {{0}};
  for (int i = 0; i < 7; ++i) { /* shaft springs */
    K[i][i] += 2.5e7, K[i + 1][i + 1] += 2.5e7, K[i][i + 1] -= 2.5e7, K[i + 1][i] -= 2.5e7;
  }
  const int in[2] = {0, 7}, out[2] = {8, 9};
  for (int b = 0; b < 2; ++b) {
    const int i = in[b], o = out[b];
    K[i][i] += KB, K[o][o] += KB, K[i][o] -= KB, K[o][i] -= KB;
    K[o][o] += 3e6; /* squirrel cage */
    C[o][o] += damper_coefficient();
  }
  for (int i = 0; i < NS; ++i) C[i][i] += damp[i];
  lapack_complex_double A[NS * NS];
  for (int i = 0; i < NS; ++i)
    for (int j = 0; j < NS; ++j)
      A[j * NS + i] = lapack_make_complex_double(K[i][j] - (i == j ? W * W * mass[i] : 0.0),
                                                 W * C[i][j]);
  for (int i = 0; i < NS; ++i) X[i] = lapack_make_complex_double(0, 0);
  X[1] = lapack_make_complex_double(15 * 1e-5 * W * W, 0);
  X[6] = lapack_make_complex_double(12 * 5e-6 * W * W, 0);
  lapack_int ipiv[NS];
  assert_int_equal(LAPACKE_zgesv(LAPACK_COL_MAJOR, NS, 1, A, NS, ipiv, X, NS), 0);
}

/* Largest deviation of station s's x and y records from the exact response,
 * relative to the exact amplitude. */
static double record_error(const rsfd_sim *s, int rec, int station,
                           const lapack_complex_double X[NS]) {
  const double *x, *y;
  size_t n, ny;
  double t0, dt;
  assert_int_equal(rsfd_sim_record_data(s, rec, RSFD_CHANNEL_X, &x, &n), RSFD_OK);
  assert_int_equal(rsfd_sim_record_data(s, rec, RSFD_CHANNEL_Y, &y, &ny), RSFD_OK);
  assert_int_equal(rsfd_sim_record_timing(s, rec, &t0, &dt), RSFD_OK);
  assert_true(n > 0 && n == ny);
  const double re = lapack_complex_double_real(X[station]);
  const double im = lapack_complex_double_imag(X[station]);
  const double amp = hypot(re, im);
  double err = 0;
  for (size_t j = 0; j < n; ++j) {
    const double wt = W * (t0 + (double)j * dt);
    const double xe = re * cos(wt) - im * sin(wt);
    const double ye = re * sin(wt) + im * cos(wt); /* Re(-i X e^(i w t)) */
    err = fmax(err, fmax(fabs(x[j] - xe), fabs(y[j] - ye)));
  }
  return err / amp;
}

static rsfd_sim *run_linear(int integrator, int spr, int transient, int record) {
  rsfd_model *m = linear_model();
  rsfd_sim *s;
  assert_int_equal(rsfd_sim_create(&s, m), RSFD_OK);
  rsfd_model_destroy(m);
  rsfd_sim_set(s, RSFD_SIM_INTEGRATOR, integrator);
  rsfd_sim_set(s, RSFD_SIM_STEPS_PER_REV, spr);
  rsfd_sim_set(s, RSFD_SIM_TRANSIENT_REVS, transient);
  rsfd_sim_set(s, RSFD_SIM_RECORD_REVS, record);
  int rc = rsfd_sim_run(s);
  if (rc != RSFD_OK) fail_msg("run: %s", rsfd_sim_errmsg(s));
  return s;
}

/* RK4 at the default 256 steps per revolution, after the default 200
 * transient revolutions, matches the exact steady state to 1e-6 at the disks
 * and the outer rings; the harmonic amplitude from the spectrum too. */
static void rk4_matches_exact_steady_state(void **state) {
  (void)state;
  lapack_complex_double X[NS];
  exact_phasors(X);
  rsfd_sim *s = run_linear(RSFD_INTEGRATOR_RK4, 256, 200, 10);
  int r8, r6;
  assert_int_equal(rsfd_sim_add_record(s, 8, 1, &r8), RSFD_OK);
  assert_int_equal(rsfd_sim_add_record(s, 6, 2, &r6), RSFD_OK);
  assert_int_equal(rsfd_sim_run(s), RSFD_OK);
  const double e1 = record_error(s, 0, 1, X), e8 = record_error(s, r8, 8, X);
  const double e6 = record_error(s, r6, 6, X);
  print_message("RK4 256/rev: relative error disk 1 %.2e, outer ring 1 %.2e, disk 2 %.2e\n", e1,
                e8, e6);
  assert_true(e1 < 1e-6 && e8 < 1e-6 && e6 < 1e-6);
  double a1;
  assert_int_equal(rsfd_sim_harmonic(s, 1.0, RSFD_WINDOW_RECTANGULAR, &a1), RSFD_OK);
  assert_close(a1, hypot(lapack_complex_double_real(X[1]), lapack_complex_double_imag(X[1])),
               1e-6, 0);
  rsfd_sim_destroy(s);
}

/* Halving the step divides the error by ~16. Short transients would leave
 * the free vibration in the error, so the error is taken against the exact
 * steady state after 200 revolutions, where the transient is below 1e-20. */
static void rk4_fourth_order(void **state) {
  (void)state;
  lapack_complex_double X[NS];
  exact_phasors(X);
  double err[3];
  const int spr[3] = {48, 96, 192};
  for (int i = 0; i < 3; ++i) {
    rsfd_sim *s = run_linear(RSFD_INTEGRATOR_RK4, spr[i], 200, 2);
    err[i] = record_error(s, 0, 1, X);
    rsfd_sim_destroy(s);
  }
  const double o1 = log2(err[0] / err[1]), o2 = log2(err[1] / err[2]);
  print_message("RK4 errors %.3e %.3e %.3e: orders %.3f %.3f\n", err[0], err[1], err[2], o1, o2);
  assert_true(o1 > 3.8 && o1 < 4.2);
  assert_true(o2 > 3.8 && o2 < 4.2);
}

/* The adaptive integrators reach the exact steady state as well. */
static void adaptive_match_exact(void **state) {
  (void)state;
  lapack_complex_double X[NS];
  exact_phasors(X);
  const int kinds[2] = {RSFD_INTEGRATOR_RKF45, RSFD_INTEGRATOR_RK8PD};
  for (int k = 0; k < 2; ++k) {
    rsfd_sim *s = run_linear(kinds[k], 64, 200, 5);
    const double e = record_error(s, 0, 1, X);
    double steps;
    rsfd_sim_get_stat(s, RSFD_SIM_STAT_STEPS, &steps);
    print_message("%s: relative error %.2e in %.0f steps\n", k ? "rk8pd" : "rkf45", e, steps);
    assert_true(e < 1e-6);
    rsfd_sim_destroy(s);
  }
}

/* The shaft chain alone (stations 0..7 of MODEL.md) on two bearing springs
 * to ground, with or without dashpots between the stations: its springs join
 * neighbours only, so the simulator takes its banded path (one pass without
 * dashpots, two with them) instead of the rows the model above needs. Exact
 * steady state by zgesv as above. */
static void chain_case(double shaft_damping) {
  enum { N = 8 };
  const double mass[N] = {1, 15, 1, 1, 1, 1, 12, 1};
  const double damp[N] = {2100, 1500, 2100, 0, 0, 2100, 1500, 2100};
  rsfd_model *m;
  assert_int_equal(rsfd_model_create(&m), RSFD_OK);
  for (int i = 0; i < N; ++i) rsfd_model_add_station(m, mass[i], damp[i], NULL);
  for (int i = 0; i + 1 < N; ++i) rsfd_model_add_spring(m, i, i + 1, 2.5e7, shaft_damping, NULL);
  rsfd_model_add_spring(m, 0, RSFD_GROUND, KB, 800, NULL);
  rsfd_model_add_spring(m, N - 1, RSFD_GROUND, KB, 800, NULL);
  rsfd_model_add_unbalance(m, 1, 15, 1e-5, 0.0, NULL);
  rsfd_model_add_unbalance(m, 6, 12, 5e-6, 1.0, NULL);
  rsfd_model_set(m, RSFD_MODEL_RESPONSE_STATION, 6);
  rsfd_sim *s;
  assert_int_equal(rsfd_sim_create(&s, m), RSFD_OK);
  rsfd_model_destroy(m);
  rsfd_sim_set(s, RSFD_SIM_RECORD_REVS, 5);
  assert_int_equal(rsfd_sim_run(s), RSFD_OK);

  double K[N][N] = {{0}}, C[N][N] = {{0}};
  for (int i = 0; i + 1 < N; ++i) {
    K[i][i] += 2.5e7, K[i + 1][i + 1] += 2.5e7, K[i][i + 1] -= 2.5e7, K[i + 1][i] -= 2.5e7;
    C[i][i] += shaft_damping, C[i + 1][i + 1] += shaft_damping;
    C[i][i + 1] -= shaft_damping, C[i + 1][i] -= shaft_damping;
  }
  K[0][0] += KB, K[N - 1][N - 1] += KB, C[0][0] += 800, C[N - 1][N - 1] += 800;
  lapack_complex_double A[N * N], X[N];
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j)
      A[j * N + i] = lapack_make_complex_double(K[i][j] - (i == j ? W * W * mass[i] : 0.0),
                                                W * (C[i][j] + (i == j ? damp[i] : 0.0)));
  for (int i = 0; i < N; ++i) X[i] = lapack_make_complex_double(0, 0);
  X[1] = lapack_make_complex_double(15 * 1e-5 * W * W, 0);
  X[6] = lapack_make_complex_double(12 * 5e-6 * W * W * cos(1.0), 12 * 5e-6 * W * W * sin(1.0));
  lapack_int ipiv[N];
  assert_int_equal(LAPACKE_zgesv(LAPACK_COL_MAJOR, N, 1, A, N, ipiv, X, N), 0);
  lapack_complex_double Xp[NS];
  for (int i = 0; i < NS; ++i) Xp[i] = i < N ? X[i] : lapack_make_complex_double(0, 0);
  const double e = record_error(s, 0, 6, Xp);
  print_message("chain, shaft dashpots %g N s/m: relative error at disk 2 %.2e\n", shaft_damping,
                e);
  assert_true(e < 1e-6);
  rsfd_sim_destroy(s);
}

static void banded_chain_matches_exact(void **state) {
  (void)state;
  chain_case(0.0);
  chain_case(300.0);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(rk4_matches_exact_steady_state),
      cmocka_unit_test(rk4_fourth_order),
      cmocka_unit_test(adaptive_match_exact),
      cmocka_unit_test(banded_chain_matches_exact),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
