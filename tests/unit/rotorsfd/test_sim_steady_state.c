/* RSFD_SIM_TRANSIENT_AUTO (docs/simulation.md, "Steady state detected")
 * against closed forms: a Jeffcott rotor (one station of mass M on a spring
 * k and a dashpot c to ground, an unbalance F0 = m e w^2) obeys, in
 * z = x + i y, M z'' + c z' + k z = F0 e^(i w t): its steady state is
 * Z e^(i w t), Z = F0 / (k - M w^2 + i c w), and any other start adds the
 * free motion A e^(s1 t) + B e^(s2 t), s = -zeta wn +- i wd, whose size
 * (|A| + |B|) e^(-zeta wn t) says how settled the run is at any time.
 *   - well damped from rest: it settles where the free motion is down to
 *     the tolerance, not much later, and records what a fixed run of that
 *     many transient revolutions records, bit for bit;
 *   - a slow decay of a small free motion (its window drift far below the
 *     tolerance, its size above it) is not taken for a steady state;
 *   - undamped, a persistent free motion at an irrational ratio of the
 *     speed (quasi-periodic) of 1% of the response is steady: it settles at
 *     the first check although its once-per-revolution samples never
 *     converge; of the whole response's size it does not settle (reported);
 *   - the reference model in its three states: the harmonics of the fixed
 *     200-revolution run. */
#include <complex.h>
#include <math.h>
#include <string.h>

#include "rotorsfd/reference.h"
#include "rotorsfd/sim.h"
#include "rotorsfd/status.h"
#include "test_sim_util.h"

#define W 1000.0 /* the model's default speed, rad/s */
#define FORCE 10.0 /* 1 kg x 1e-5 m x W^2 */

typedef struct jeffcott {
  double wn, zeta;
  double complex Z, A, s1, B, s2; /* steady phasor, free motion */
} jeffcott;

static rsfd_sim *jeffcott_sim(jeffcott *j, double wn, double zeta) {
  j->wn = wn;
  j->zeta = zeta;
  j->Z = FORCE / (wn * wn - W * W + I * 2 * zeta * wn * W);
  const double wd = wn * sqrt(1 - zeta * zeta);
  j->s1 = -zeta * wn + I * wd;
  j->s2 = -zeta * wn - I * wd;
  return sim_jeffcott(wn, zeta);
}

/* The free motion of the start z(0) = z0, z'(0) = v0. */
static void free_motion(jeffcott *j, double complex z0, double complex v0) {
  const double complex a = z0 - j->Z, b = v0 - I * W * j->Z; /* A + B, s1 A + s2 B */
  j->A = (b - j->s2 * a) / (j->s1 - j->s2);
  j->B = a - j->A;
}

static double free_size(const jeffcott *j, double t) {
  return (cabs(j->A) + cabs(j->B)) * exp(-j->zeta * j->wn * t);
}

static void options(void **state) {
  (void)state;
  jeffcott j;
  rsfd_sim *s = jeffcott_sim(&j, 600, 0.05);
  double v, lo, hi;
  assert_int_equal(rsfd_sim_get(s, RSFD_SIM_TRANSIENT_AUTO, &v), RSFD_OK);
  assert_true(v == 0);
  assert_int_equal(rsfd_sim_get(s, RSFD_SIM_STEADY_TOL, &v), RSFD_OK);
  assert_true(v == 1e-5);
  assert_int_equal(rsfd_sim_get(s, RSFD_SIM_STEADY_WINDOW, &v), RSFD_OK);
  assert_true(v == 10);
  assert_int_equal(rsfd_sim_param_bounds(RSFD_SIM_STEADY_TOL, &lo, &hi), RSFD_OK);
  assert_true(lo == 1e-12 && hi == 0.1);
  static const struct { rsfd_sim_param p; double v; } BAD[] = {
      {RSFD_SIM_TRANSIENT_AUTO, 2}, {RSFD_SIM_TRANSIENT_AUTO, 0.5}, {RSFD_SIM_STEADY_TOL, 0},
      {RSFD_SIM_STEADY_TOL, 0.2},   {RSFD_SIM_STEADY_TOL, NAN},     {RSFD_SIM_STEADY_WINDOW, 0},
      {RSFD_SIM_STEADY_WINDOW, 2.5}};
  for (size_t i = 0; i < sizeof BAD / sizeof BAD[0]; ++i) {
    assert_int_equal(rsfd_sim_set(s, BAD[i].p, BAD[i].v), RSFD_EINVAL);
    assert_contains(rsfd_sim_errmsg(s), i < 2 ? "RSFD_SIM_TRANSIENT_AUTO"
                                        : i < 5 ? "RSFD_SIM_STEADY_TOL"
                                                : "RSFD_SIM_STEADY_WINDOW");
  }
  /* off: the setting's transient, "not asked" */
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_TRANSIENT_REVS, 7), RSFD_OK);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_RECORD_REVS, 3), RSFD_OK);
  assert_int_equal(rsfd_sim_run(s), RSFD_OK);
  assert_true(sim_stat(s, RSFD_SIM_STAT_TRANSIENT_REVS) == 7);
  assert_true(sim_stat(s, RSFD_SIM_STAT_SETTLED) == -1);
  rsfd_sim_destroy(s);
}

/* Well damped, from rest: settled where the free motion has decayed to the
 * tolerance of the response, within three windows of the first revolution
 * where it has; the record that of a fixed run of as many transient
 * revolutions, bit for bit; 1X the exact steady amplitude. */
static void damped_settles_when_decayed(void **state) {
  (void)state;
  const double tol = 1e-5, T = 2 * TEST_PI / W;
  const int w = 10;
  jeffcott j;
  rsfd_sim *s = jeffcott_sim(&j, 600, 0.05);
  free_motion(&j, 0, 0);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_START, RSFD_START_REST), RSFD_OK);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_TRANSIENT_AUTO, 1), RSFD_OK);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_STEADY_TOL, tol), RSFD_OK);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_RECORD_REVS, 50), RSFD_OK);
  assert_int_equal(rsfd_sim_run(s), RSFD_OK);
  assert_true(sim_stat(s, RSFD_SIM_STAT_SETTLED) == 1);
  const double kt = sim_stat(s, RSFD_SIM_STAT_TRANSIENT_REVS);
  const double zs = cabs(j.Z);
  long need = 0;
  while (free_size(&j, (double)need * T) > tol * zs) ++need;
  print_message("settled after %g revolutions; the free motion is below %g of |Z| from %ld on "
                "(there %.2e)\n",
                kt, tol, need, free_size(&j, kt * T) / zs);
  assert_true(free_size(&j, kt * T) <= 10 * tol * zs);
  assert_true(kt <= (double)(need + 3 * w));
  double t0;
  assert_int_equal(rsfd_sim_record_timing(s, 0, &t0, NULL), RSFD_OK);
  assert_close(t0, kt * T, 1e-12, 0);
  assert_close(sim_harmonic(s, 1), zs, 1e-5, 0);
  /* the same record as a fixed run of kt transient revolutions */
  const double *xa, *xb;
  size_t na, nb;
  assert_int_equal(rsfd_sim_record_data(s, 0, RSFD_CHANNEL_X, &xa, &na), RSFD_OK);
  rsfd_sim *f = jeffcott_sim(&j, 600, 0.05);
  assert_int_equal(rsfd_sim_set(f, RSFD_SIM_START, RSFD_START_REST), RSFD_OK);
  assert_int_equal(rsfd_sim_set(f, RSFD_SIM_TRANSIENT_REVS, kt), RSFD_OK);
  assert_int_equal(rsfd_sim_set(f, RSFD_SIM_RECORD_REVS, 50), RSFD_OK);
  assert_int_equal(rsfd_sim_run(f), RSFD_OK);
  assert_int_equal(rsfd_sim_record_data(f, 0, RSFD_CHANNEL_X, &xb, &nb), RSFD_OK);
  assert_int_equal(na, nb);
  assert_memory_equal(xa, xb, sizeof *xa * na);
  /* and it did less work than the default 200 revolutions would */
  assert_true(kt < 200);
  rsfd_sim_destroy(f);
  rsfd_sim_destroy(s);
}

/* The progress fraction never goes back when a run settles and ends sooner
 * than its most transient revolutions, with the adaptive integrator whose
 * progress is also reported between grid points (by the step budget's span),
 * and it ends at 1; RKF45 settles where the free motion has decayed too. */
typedef struct fractions {
  double last;
  int back, calls;
} fractions;

static int on_progress(void *ud, double f) {
  fractions *p = ud;
  p->back += f < p->last;
  p->last = f;
  ++p->calls;
  return 0;
}

static void progress_with_adaptive(void **state) {
  (void)state;
  jeffcott j;
  rsfd_sim *s = jeffcott_sim(&j, 600, 0.05);
  fractions p = {0, 0, 0};
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_START, RSFD_START_REST), RSFD_OK);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_INTEGRATOR, RSFD_INTEGRATOR_RKF45), RSFD_OK);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_TRANSIENT_AUTO, 1), RSFD_OK);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_RECORD_REVS, 10), RSFD_OK);
  assert_int_equal(rsfd_sim_set_progress_callback(s, on_progress, &p), RSFD_OK);
  assert_int_equal(rsfd_sim_run(s), RSFD_OK);
  assert_true(sim_stat(s, RSFD_SIM_STAT_SETTLED) == 1);
  assert_true(sim_stat(s, RSFD_SIM_STAT_TRANSIENT_REVS) < 200);
  assert_true(p.calls > 10);
  assert_int_equal(p.back, 0);
  assert_true(p.last == 1.0);
  rsfd_sim_destroy(s);
}

/* The exact steady state at t = 0 plus a free motion of size delta |Z|
 * along x: z0 = Z + delta |Z|, z'(0) = i W Z. */
static void start_near_steady(rsfd_sim *s, jeffcott *j, double delta) {
  const double complex z0 = j->Z + delta * cabs(j->Z), v0 = I * W * j->Z;
  free_motion(j, z0, v0);
  const double q[2] = {creal(z0), cimag(z0)}, v[2] = {creal(v0), cimag(v0)};
  assert_int_equal(rsfd_sim_set_initial_state(s, q, v, 2), RSFD_OK);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_START, RSFD_START_GIVEN), RSFD_OK);
}

/* A free motion of 5e-4 |Z| that decays by 1% per window of 10
 * revolutions: its window drift (about 5e-6 of the response) is below the
 * tolerance 1e-4, its size above it, and stays so over 200 revolutions:
 * not settled, recorded after the 200. */
static void slow_decay_is_not_steady(void **state) {
  (void)state;
  const double T = 2 * TEST_PI / W, wn = 600;
  const double zeta = -log(0.99) / (wn * T * 10); /* 1% per 10 revolutions */
  jeffcott j;
  rsfd_sim *s = jeffcott_sim(&j, wn, zeta);
  start_near_steady(s, &j, 5e-4);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_TRANSIENT_AUTO, 1), RSFD_OK);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_STEADY_TOL, 1e-4), RSFD_OK);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_RECORD_REVS, 5), RSFD_OK);
  assert_int_equal(rsfd_sim_run(s), RSFD_OK);
  assert_true(free_size(&j, 200 * T) > 1e-4 * cabs(j.Z));
  assert_true(sim_stat(s, RSFD_SIM_STAT_SETTLED) == 0);
  assert_true(sim_stat(s, RSFD_SIM_STAT_TRANSIENT_REVS) == 200);
  rsfd_sim_destroy(s);
}

/* Undamped, wn / W the golden ratio's 0.618: the free motion never decays
 * and the motion is quasi-periodic. Of 1% of |Z| it is a steady state to a
 * tolerance of 1e-3 with windows of 50 revolutions (the window statistics
 * scatter by about 1e-2 / (50 sin(0.618 pi)) = 2e-4): settled at the first
 * check, although the once-per-revolution samples keep spreading over 1% of
 * the response. Of the whole response's size (from rest) it is not (the
 * scatter, about 0.1, is above the tolerance): reported, recorded after the
 * maximum, the run's status OK. */
static void quasi_periodic(void **state) {
  (void)state;
  const double wn = W * (sqrt(5.0) - 1) / 2;
  const int w = 50;
  jeffcott j;
  rsfd_sim *s = jeffcott_sim(&j, wn, 0.0);
  start_near_steady(s, &j, 1e-2);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_TRANSIENT_AUTO, 1), RSFD_OK);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_STEADY_TOL, 1e-3), RSFD_OK);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_STEADY_WINDOW, w), RSFD_OK);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_TRANSIENT_REVS, 400), RSFD_OK);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_RECORD_REVS, 200), RSFD_OK);
  assert_int_equal(rsfd_sim_run(s), RSFD_OK);
  assert_true(sim_stat(s, RSFD_SIM_STAT_SETTLED) == 1);
  assert_true(sim_stat(s, RSFD_SIM_STAT_TRANSIENT_REVS) == 3 * w - 1); /* the first check */
  /* the recorded once-per-revolution samples do not converge */
  const double *x;
  size_t n;
  assert_int_equal(rsfd_sim_record_data(s, 0, RSFD_CHANNEL_X, &x, &n), RSFD_OK);
  double lo = INFINITY, hi = -INFINITY;
  for (size_t i = 0; i < n; i += 256) lo = fmin(lo, x[i]), hi = fmax(hi, x[i]);
  assert_true(hi - lo > 1e-2 * cabs(j.Z));
  /* 1X is the steady amplitude: the free line at 0.618X leaks little into it */
  assert_close(sim_harmonic(s, 1), cabs(j.Z), 1e-4, 0);
  rsfd_sim_destroy(s);

  s = jeffcott_sim(&j, wn, 0.0);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_START, RSFD_START_REST), RSFD_OK);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_TRANSIENT_AUTO, 1), RSFD_OK);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_TRANSIENT_REVS, 60), RSFD_OK);
  assert_int_equal(rsfd_sim_set(s, RSFD_SIM_RECORD_REVS, 5), RSFD_OK);
  assert_int_equal(rsfd_sim_run(s), RSFD_OK);
  assert_true(sim_stat(s, RSFD_SIM_STAT_SETTLED) == 0);
  assert_true(sim_stat(s, RSFD_SIM_STAT_TRANSIENT_REVS) == 60);
  rsfd_sim_destroy(s);
}

/* The reference model, each state from its static equilibrium: settled
 * within 60 revolutions, 1X, 2X and 3X within 1e-6 of the fixed 200-revolution
 * transient's (the VC and cage lines, 2.8X and 0.4X, make it quasi-periodic
 * with period 5 revolutions, which the default window of 10 spans). */
static void reference_model(void **state) {
  (void)state;
  for (int st = RSFD_STATE_NORMAL; st <= RSFD_STATE_MISALIGNMENT_RUBBING; ++st) {
    rsfd_model *m;
    assert_int_equal(rsfd_reference_create(&m, (rsfd_reference_state)st, NULL), RSFD_OK);
    rsfd_sim *a, *f;
    assert_int_equal(rsfd_sim_create(&a, m), RSFD_OK);
    assert_int_equal(rsfd_sim_create(&f, m), RSFD_OK);
    rsfd_model_destroy(m);
    assert_int_equal(rsfd_sim_set(a, RSFD_SIM_TRANSIENT_AUTO, 1), RSFD_OK);
    assert_int_equal(rsfd_sim_run(a), RSFD_OK);
    assert_int_equal(rsfd_sim_run(f), RSFD_OK);
    assert_true(sim_stat(a, RSFD_SIM_STAT_SETTLED) == 1);
    const double kt = sim_stat(a, RSFD_SIM_STAT_TRANSIENT_REVS);
    print_message("state %d: settled after %g revolutions\n", st, kt);
    assert_true(kt < 60);
    for (int h = 1; h <= 3; ++h) assert_close(sim_harmonic(a, h), sim_harmonic(f, h), 1e-6, 0);
    assert_true(sim_stat(a, RSFD_SIM_STAT_RHS_EVALUATIONS) < 0.7 * sim_stat(f, RSFD_SIM_STAT_RHS_EVALUATIONS));
    rsfd_sim_destroy(a);
    rsfd_sim_destroy(f);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(options),        cmocka_unit_test(damped_settles_when_decayed),
      cmocka_unit_test(slow_decay_is_not_steady), cmocka_unit_test(quasi_periodic),
      cmocka_unit_test(reference_model),  cmocka_unit_test(progress_with_adaptive),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
