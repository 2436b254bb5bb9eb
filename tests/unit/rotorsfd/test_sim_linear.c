/* The simulator against the exact linear steady state.
 *
 * The reference rotor with its nonlinear elements replaced by linear ones
 * (each ball bearing by a spring between inner and outer ring, each damper by
 * its e -> 0 linear dashpot), gravity off: its steady response to the two
 * unbalances is x(t) = Re(X e^(i w t)) with (K - w^2 M + i w C) X = F, solved
 * here by LAPACKE's complex solver from matrices this test assembles itself
 * from the numbers of docs/model.md. RK4 must match it to 1e-6 and converge at
 * fourth order; the adaptive integrators must match it too. The same rotor
 * excited by the gear coupling alone (its floating sleeve, docs/model.md
 * rev 3) against its periodic steady state by harmonic balance. */
#include <lapacke.h>
#include <stdlib.h>

#include "rotorsfd/reference.h"
#include "rotorsfd/sim.h"
#include "rotorsfd/spectrum.h"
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

static const double MASS[NS] = {1, 15, 1, 1, 1, 1, 12, 1, 1, 1};

/* The linearised rotor's stiffness and damping per direction (x and y
 * alike), assembled from docs/model.md's table, not from the library. */
static void linear_matrices(double K[NS][NS], double C[NS][NS]) {
  const double damp[NS] = {2100, 1500, 2100, 0, 0, 2100, 1500, 2100, 0, 0};
  memset(K, 0, sizeof(double) * NS * NS);
  memset(C, 0, sizeof(double) * NS * NS);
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
}

/* X for the x direction (y is -i X: the unbalance force turns a quarter
 * period later in y). */
static void exact_phasors(lapack_complex_double X[NS]) {
  double K[NS][NS], C[NS][NS];
  linear_matrices(K, C);
  lapack_complex_double A[NS * NS];
  for (int i = 0; i < NS; ++i)
    for (int j = 0; j < NS; ++j)
      A[j * NS + i] = lapack_make_complex_double(K[i][j] - (i == j ? W * W * MASS[i] : 0.0),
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

/* The phasor of a recorded harmonic against the closed form: the linear
 * rotor's steady response at the response station is a pure sinusoid,
 * Re(X e^(i w t)) in x and Re(-i X e^(i w t)) in y, of known amplitude and
 * phase; the record starts after a whole number of revolutions, so its phase
 * from the record's start is X's. The phasor is rsfd_spectrum_phasor_at's on
 * the same channel bit for bit, and its modulus rsfd_sim_harmonic's. */
static void harmonic_phasor_matches_exact(void **state) {
  (void)state;
  lapack_complex_double X[NS];
  exact_phasors(X);
  rsfd_sim *s = run_linear(RSFD_INTEGRATOR_RK4, 256, 200, 10);
  double dir = -1, station = -1, c[2] = {0, 0}, a = 0, ref[2], t0, dt;
  rsfd_model *m = rsfd_sim_model(s);
  rsfd_model_get(m, RSFD_MODEL_RESPONSE_DIRECTION, &dir);
  rsfd_model_get(m, RSFD_MODEL_RESPONSE_STATION, &station);
  const int st = (int)station;
  const double re = lapack_complex_double_real(X[st]), im = lapack_complex_double_imag(X[st]);
  const double want[2] = {dir == 1 ? im : re, dir == 1 ? -re : im}; /* -i X for y */
  assert_int_equal(rsfd_sim_harmonic_phasor(s, 1.0, RSFD_WINDOW_RECTANGULAR, c), RSFD_OK);
  const double A = hypot(re, im);
  assert_true(fabs(c[0] - want[0]) <= 1e-6 * A && fabs(c[1] - want[1]) <= 1e-6 * A);
  const double *x;
  size_t n;
  double w = 0;
  rsfd_model_get(m, RSFD_MODEL_SPEED, &w);
  assert_int_equal(rsfd_sim_record_data(s, 0, (rsfd_channel)(int)dir, &x, &n), RSFD_OK);
  assert_int_equal(rsfd_sim_record_timing(s, 0, &t0, &dt), RSFD_OK);
  assert_int_equal(rsfd_spectrum_phasor_at(x, n, dt, 1.0 * w, RSFD_WINDOW_RECTANGULAR, ref),
                   RSFD_OK);
  assert_true(c[0] == ref[0] && c[1] == ref[1]);
  assert_int_equal(rsfd_sim_harmonic(s, 1.0, RSFD_WINDOW_RECTANGULAR, &a), RSFD_OK);
  assert_true(a == hypot(c[0], c[1]));
  /* and any order, the Hann window too: one sum for both calls */
  for (int k = 0; k < 2; ++k) {
    const rsfd_window win = k ? RSFD_WINDOW_HANN : RSFD_WINDOW_RECTANGULAR;
    assert_int_equal(rsfd_sim_harmonic_phasor(s, 2.7, win, c), RSFD_OK);
    assert_int_equal(rsfd_sim_harmonic(s, 2.7, win, &a), RSFD_OK);
    assert_true(a == hypot(c[0], c[1]));
  }
  /* the amplitude's rules: bad arguments leave re_im as it was */
  c[0] = c[1] = 7;
  assert_int_equal(rsfd_sim_harmonic_phasor(s, -1.0, RSFD_WINDOW_RECTANGULAR, c), RSFD_EINVAL);
  assert_int_equal(rsfd_sim_harmonic_phasor(NULL, 1.0, RSFD_WINDOW_RECTANGULAR, c), RSFD_EINVAL);
  assert_int_equal(rsfd_sim_harmonic_phasor(s, 1.0, RSFD_WINDOW_RECTANGULAR, NULL), RSFD_EINVAL);
  assert_true(c[0] == 7 && c[1] == 7);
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

/* The shaft chain alone (stations 0..7 of docs/model.md) on two bearing springs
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

/* ---- the coupling alone: harmonic balance ---------------------------------
 * The sleeve's stiffness turns with the shaft: with identical teeth the
 * coupling adds between hub A (station 3) and hub B (4) the force
 * -Kc(t) (qA - qB + e0) on A (+ on B), Kc(t) = (z/2) KL n n^T and
 * n = (cos(w t + b0), sin(w t + b0)). Since n n^T = I/2 + P e^(2i(wt + b0))
 * + conj(P) e^(-2i(wt + b0)), P = [[1, -i], [-i, -1]] / 4, the periodic steady
 * state holds only the even harmonics q(t) = sum_m Q_m e^(2 i m w t), and
 * harmonic m of the equations of motion couples Q_m to Q_(m-1) and Q_(m+1):
 *   (K - (2mw)^2 M + 2imw C) Q_m + B [K0 B^T Q_m + Kp B^T Q_(m-1) + Km B^T Q_(m+1)]
 *       = -B [K0 e0 d_m0 + Kp e0 d_m1 + Km e0 d_m,-1],
 * K0 = (z/4) KL I, Kp = (z/2) KL e^(2 i b0) P, Km = conj(Kp). Truncated at
 * |m| <= HB_N and solved by zgesv. Gear coupling defaults from docs/model.md:
 * z = 14, KL = 1e5 N/m, e0 = (0, 3e-4) m, b0 = pi/2. */
#define HB_N 8
#define HB_DIM ((2 * HB_N + 1) * 2 * NS)

/* Unknown index of harmonic m, station i, direction d (0 x, 1 y). */
static int hb_index(int m, int i, int d) { return ((m + HB_N) * NS + i) * 2 + d; }

static void harmonic_balance(int nh, lapack_complex_double *Q /* HB_DIM */) {
  double K[NS][NS], C[NS][NS];
  linear_matrices(K, C);
  const double kc = 0.25 * 14 * 1e5, e0[2] = {0, 3e-4}, b0 = TEST_PI / 2;
  /* K0 = kc I; Kp = 2 kc e^(2 i b0) P */
  const double cb = cos(2 * b0), sb = sin(2 * b0);
  lapack_complex_double kp[2][2], km[2][2];
  const double pr[2][2] = {{0.25, 0}, {0, -0.25}}, pi_[2][2] = {{0, -0.25}, {-0.25, 0}};
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) {
      /* 2 kc (cb + i sb)(pr + i pi) */
      const double re = 2 * kc * (cb * pr[a][b] - sb * pi_[a][b]);
      const double im = 2 * kc * (cb * pi_[a][b] + sb * pr[a][b]);
      kp[a][b] = lapack_make_complex_double(re, im);
      km[a][b] = lapack_make_complex_double(re, -im);
    }
  const int n = HB_DIM;
  lapack_complex_double *A = calloc((size_t)n * n, sizeof *A);
  assert_non_null(A);
#define AT(r, c) A[(size_t)(c) * n + (r)]
#define CADD(z, re, im) \
  (z) = lapack_make_complex_double(lapack_complex_double_real(z) + (re), \
                                   lapack_complex_double_imag(z) + (im))
  for (int r = 0; r < n; ++r) Q[r] = lapack_make_complex_double(0, 0);
  const int hub[2] = {3, 4};
  const double sgn[2] = {1, -1}; /* B: +1 on hub A, -1 on hub B */
  for (int m = -nh; m <= nh; ++m) {
    const double nu = 2.0 * m * W;
    for (int d = 0; d < 2; ++d)
      for (int i = 0; i < NS; ++i)
        for (int j = 0; j < NS; ++j)
          CADD(AT(hb_index(m, i, d), hb_index(m, j, d)),
               K[i][j] - (i == j ? nu * nu * MASS[i] : 0.0), nu * C[i][j]);
    for (int ra = 0; ra < 2; ++ra)
      for (int ca = 0; ca < 2; ++ca)
        for (int a = 0; a < 2; ++a)
          for (int b = 0; b < 2; ++b) {
            const double s_ = sgn[ra] * sgn[ca];
            /* K0 on Q_m, Kp on Q_(m-1), Km on Q_(m+1) */
            if (a == b) CADD(AT(hb_index(m, hub[ra], a), hb_index(m, hub[ca], b)), s_ * kc, 0);
            if (m - 1 >= -nh)
              CADD(AT(hb_index(m, hub[ra], a), hb_index(m - 1, hub[ca], b)),
                   s_ * lapack_complex_double_real(kp[a][b]),
                   s_ * lapack_complex_double_imag(kp[a][b]));
            if (m + 1 <= nh)
              CADD(AT(hb_index(m, hub[ra], a), hb_index(m + 1, hub[ca], b)),
                   s_ * lapack_complex_double_real(km[a][b]),
                   s_ * lapack_complex_double_imag(km[a][b]));
          }
    for (int ra = 0; ra < 2; ++ra)
      for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b) {
          const int r = hb_index(m, hub[ra], a);
          if (m == 0 && a == b) CADD(Q[r], -sgn[ra] * kc * e0[b], 0);
          if (m == 1)
            CADD(Q[r], -sgn[ra] * lapack_complex_double_real(kp[a][b]) * e0[b],
                 -sgn[ra] * lapack_complex_double_imag(kp[a][b]) * e0[b]);
          if (m == -1)
            CADD(Q[r], -sgn[ra] * lapack_complex_double_real(km[a][b]) * e0[b],
                 -sgn[ra] * lapack_complex_double_imag(km[a][b]) * e0[b]);
        }
  }
  /* harmonics beyond nh: identity rows, zero unknowns */
  for (int m = -HB_N; m <= HB_N; ++m)
    if (m < -nh || m > nh)
      for (int i = 0; i < NS; ++i)
        for (int d = 0; d < 2; ++d) AT(hb_index(m, i, d), hb_index(m, i, d)) =
            lapack_make_complex_double(1, 0);
#undef AT
#undef CADD
  lapack_int *ipiv = malloc(sizeof *ipiv * (size_t)n);
  assert_non_null(ipiv);
  assert_int_equal(LAPACKE_zgesv(LAPACK_COL_MAJOR, n, 1, A, n, ipiv, Q, n), 0);
  free(ipiv);
  free(A);
}

/* q_(i,d)(t) from the harmonics */
static double hb_value(const lapack_complex_double *Q, int i, int d, double t) {
  double v = 0;
  for (int m = -HB_N; m <= HB_N; ++m) {
    const lapack_complex_double z = Q[hb_index(m, i, d)];
    v += lapack_complex_double_real(z) * cos(2 * m * W * t) -
         lapack_complex_double_imag(z) * sin(2 * m * W * t);
  }
  return v;
}

/* The linearised rotor with no unbalance, excited by the coupling alone:
 * the simulated records of disk 1 and hub A match the harmonic-balance
 * steady state within RK4's error, which falls at fourth order, and the 2X
 * line of disk 1 y is 2 |Q_1|. The truncation is checked too: 4 and 8
 * harmonics agree. (For this isotropic rotor they agree exactly: the forward
 * 2X response is annihilated by P, so only m = -1, 0, 1 are excited — which
 * the solve finds, it does not assume it.) */
static void sleeve_coupling_matches_harmonic_balance(void **state) {
  (void)state;
  lapack_complex_double *Q = malloc(sizeof *Q * HB_DIM), *Q4 = malloc(sizeof *Q4 * HB_DIM);
  assert_non_null(Q);
  assert_non_null(Q4);
  harmonic_balance(HB_N, Q);
  harmonic_balance(4, Q4);
  double dq = 0, qmax = 0;
  for (int r = 0; r < HB_DIM; ++r) {
    const double re = lapack_complex_double_real(Q[r]), im = lapack_complex_double_imag(Q[r]);
    dq = fmax(dq, hypot(re - lapack_complex_double_real(Q4[r]),
                        im - lapack_complex_double_imag(Q4[r])));
    qmax = fmax(qmax, hypot(re, im));
  }
  print_message("harmonic balance: 4 against 8 harmonics differ by %.2e of the largest\n",
                dq / qmax);
  assert_true(dq < 1e-12 * qmax);

  double err[2][2]; /* [steps: 256, 512][station: disk 1, hub A] */
  for (int h = 0; h < 2; ++h) {
    rsfd_model *m = linear_model();
    const int cp = rsfd_model_find(m, RSFD_ITEM_ELEMENT, "coupling");
    assert_true(cp >= 0);
    assert_int_equal(rsfd_model_set_element_enabled(m, cp, 1), RSFD_OK);
    for (int u = 0; u < rsfd_model_unbalance_count(m); ++u) {
      int st;
      double mass, ecc, ph;
      assert_int_equal(rsfd_model_get_unbalance(m, u, &st, &mass, &ecc, &ph), RSFD_OK);
      assert_int_equal(rsfd_model_set_unbalance(m, u, mass, 0.0, ph), RSFD_OK);
    }
    rsfd_sim *s;
    assert_int_equal(rsfd_sim_create(&s, m), RSFD_OK);
    rsfd_model_destroy(m);
    rsfd_sim_set(s, RSFD_SIM_RECORD_REVS, 10);
    rsfd_sim_set(s, RSFD_SIM_STEPS_PER_REV, 256 << h);
    int r3;
    assert_int_equal(rsfd_sim_add_record(s, 3, 1, &r3), RSFD_OK);
    assert_int_equal(rsfd_sim_run(s), RSFD_OK);
    const int rec[2] = {0, r3}, st[2] = {1, 3};
    for (int k = 0; k < 2; ++k) {
      const double *ch[2];
      size_t n;
      double t0, dt, e = 0, amp = 0;
      assert_int_equal(rsfd_sim_record_data(s, rec[k], RSFD_CHANNEL_X, &ch[0], &n), RSFD_OK);
      assert_int_equal(rsfd_sim_record_data(s, rec[k], RSFD_CHANNEL_Y, &ch[1], &n), RSFD_OK);
      assert_int_equal(rsfd_sim_record_timing(s, rec[k], &t0, &dt), RSFD_OK);
      for (int d = 0; d < 2; ++d) {
        const lapack_complex_double z = Q[hb_index(1, st[k], d)];
        amp = fmax(amp, hypot(lapack_complex_double_real(z), lapack_complex_double_imag(z)));
        for (size_t j = 0; j < n; ++j)
          e = fmax(e, fabs(ch[d][j] - hb_value(Q, st[k], d, t0 + (double)j * dt)));
      }
      err[h][k] = e / amp;
      print_message("%d steps/rev, station %d: largest deviation %.2e of the 2X phasor %.3e m\n",
                    256 << h, st[k], err[h][k], amp);
    }
    if (h == 0) {
      /* the spectrum's 2X line of the response (disk 1, y) */
      const lapack_complex_double z = Q[hb_index(1, 1, 1)];
      const double want = 2 * hypot(lapack_complex_double_real(z), lapack_complex_double_imag(z));
      double a2;
      assert_int_equal(rsfd_sim_harmonic(s, 2.0, RSFD_WINDOW_RECTANGULAR, &a2), RSFD_OK);
      print_message("disk 1 y 2X: simulated %.9e m, harmonic balance %.9e m\n", a2, want);
      assert_close(a2, want, 1e-6, 0);
      assert_true(want > 1e-8); /* the 2X forcing moves the disk: not a test of zeros */
    }
    rsfd_sim_destroy(s);
  }
  /* within RK4's error at 256 steps, which falls at fourth order */
  for (int k = 0; k < 2; ++k) {
    assert_true(err[0][k] < 1e-5);
    assert_true(err[1][k] < err[0][k] / 10);
  }
  free(Q);
  free(Q4);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(rk4_matches_exact_steady_state),
      cmocka_unit_test(harmonic_phasor_matches_exact),
      cmocka_unit_test(rk4_fourth_order),
      cmocka_unit_test(adaptive_match_exact),
      cmocka_unit_test(banded_chain_matches_exact),
      cmocka_unit_test(sleeve_coupling_matches_harmonic_balance),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
