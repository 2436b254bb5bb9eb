/* Tests of the study pipeline (examples/study/study.h): the threaded simulator as
 * libsfdopt's batch callback, its independence of the thread count, the
 * surrogate choice on a response of known form, the design-choice rules,
 * and the settings' checks. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "study_internal.h"

/* Short simulations: the tests are about the pipeline, not the physics. */
static void short_settings(study_settings *s) {
  study_settings_default(s);
  s->transient_revs = 10;
  s->record_revs = 10;
}

/* The batch simulator drives NSGA-II directly (a sfdopt_nsga2_batch_fn), and
 * what NSGA-II holds for each individual is that design's own simulation. */
static void batch_drives_nsga2(void **state) {
  (void)state;
  study_settings s;
  short_settings(&s);
  s.threads = 2;
  study_sim_ctx c = {&s, RSFD_STATE_MISALIGNMENT, "designs", NULL, NAN};
  sfdopt_nsga2 *g;
  assert_int_equal(sfdopt_nsga2_create(&g, STUDY_NV, STUDY_NH, 0), SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_set(g, SFDOPT_NSGA2_POPULATION, 4), SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_set(g, SFDOPT_NSGA2_GENERATIONS, 1), SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_set_bounds(g, s.lo, s.hi), SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_set_batch_objective(g, study_simulate_batch, &c), SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_run(g), SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_evaluation_count(g), 8);
  const double *X = sfdopt_nsga2_population_x(g), *F = sfdopt_nsga2_population_f(g);
  for (size_t i = 0; i < 4; ++i) {
    study_design d;
    study_record rec;
    memcpy(d.x, &X[STUDY_NV * i], sizeof d.x);
    assert_int_equal(study_simulate_record(&s, RSFD_STATE_MISALIGNMENT, &d, &rec), RSFD_OK);
    for (int k = 0; k < STUDY_NH; ++k) {
      assert_true(d.amp[k] > 0);
      assert_true(F[STUDY_NH * i + k] == d.amp[k]); /* the same run, bit for bit */
    }
    study_record_free(&rec);
  }
  sfdopt_nsga2_destroy(g);
}

/* A design that fails stops NSGA-II (a NaN objective) unless the simulator
 * gives it a finite penalty; then it is ranked like any other. */
static void batch_penalty_for_failures(void **state) {
  (void)state;
  study_settings s;
  short_settings(&s);
  s.threads = 2;
  s.lo[0] = 3e-6; /* down to a clearance at which the dampers touch */
  const double X0[4 * STUDY_NV] = {3e-6, 6e5, 0.005, 8e-5, 3e6, 0.02, 1.5e-4, 1e6, 0.01,
                                   5e-5, 8e6, 0.04};
  for (int penalty = 0; penalty < 2; ++penalty) {
    study_sim_ctx c = {&s, RSFD_STATE_MISALIGNMENT_RUBBING, "designs", NULL, penalty ? 1.0 : NAN};
    sfdopt_nsga2 *g;
    assert_int_equal(sfdopt_nsga2_create(&g, STUDY_NV, STUDY_NH, 0), SFDOPT_OK);
    assert_int_equal(sfdopt_nsga2_set(g, SFDOPT_NSGA2_POPULATION, 4), SFDOPT_OK);
    assert_int_equal(sfdopt_nsga2_set(g, SFDOPT_NSGA2_GENERATIONS, 1), SFDOPT_OK);
    assert_int_equal(sfdopt_nsga2_set_bounds(g, s.lo, s.hi), SFDOPT_OK);
    assert_int_equal(sfdopt_nsga2_set_initial_population(g, 4, X0), SFDOPT_OK);
    assert_int_equal(sfdopt_nsga2_set_batch_objective(g, study_simulate_batch, &c), SFDOPT_OK);
    if (!penalty) {
      assert_int_equal(sfdopt_nsga2_run(g), SFDOPT_ENONFINITE);
    } else {
      assert_int_equal(sfdopt_nsga2_run(g), SFDOPT_OK);
      const double *F = sfdopt_nsga2_population_f(g);
      for (size_t i = 0; i < 4 * STUDY_NH; ++i) assert_true(F[i] > 0 && F[i] <= 1.0);
    }
    sfdopt_nsga2_destroy(g);
  }
}

/* 1 and 3 threads give the same bits, a failing design included (its
 * amplitudes NaN, its status and reason kept, the reason with the step
 * check's suggestion). */
static void batch_independent_of_threads(void **state) {
  (void)state;
  enum { N = 5 };
  study_settings s;
  short_settings(&s);
  const double X[N * STUDY_NV] = {8e-5, 3e6, 0.02, 4e-5, 6e5, 0.05, 2e-4, 1e7, 0.005,
                                  3e-6, 6e5, 0.005, /* the damper touches its housing */
                                  1.2e-4, 5e6, 0.03};
  double F[2][N * STUDY_NH];
  study_design d[2][N];
  for (int t = 0; t < 2; ++t) {
    s.threads = t ? 3 : 1;
    study_sim_ctx c = {&s, RSFD_STATE_MISALIGNMENT_RUBBING, "designs", d[t], NAN};
    assert_int_equal(study_simulate_batch(&c, N, X, F[t], NULL), SFDOPT_OK);
  }
  assert_memory_equal(F[0], F[1], sizeof F[0]);
  for (int i = 0; i < N; ++i) {
    assert_int_equal(d[0][i].status, d[1][i].status);
    assert_string_equal(d[0][i].why, d[1][i].why);
    assert_int_equal(d[0][i].status == RSFD_OK, i != 3);
    for (int k = 0; k < STUDY_NH; ++k) {
      const double a = F[0][STUDY_NH * i + k];
      assert_int_equal(isnan(a), i == 3);
      /* the phasor's modulus is the amplitude: one sum gives both */
      if (i != 3) assert_true(hypot(d[0][i].phasor[k][0], d[0][i].phasor[k][1]) == a);
      assert_memory_equal(d[0][i].phasor, d[1][i].phasor, sizeof d[0][i].phasor);
    }
  }
  assert_non_null(strstr(d[0][3].why, "touches its housing"));
  /* at the step's fault (the 3 um film's damping makes a mode of 1e7 1/s),
   * with the suggestion in the study's terms */
  const char *why = d[0][3].why, *tail = " or more steps per revolution)";
  assert_non_null(strstr(why, "; the step is too coarse for this model (try "));
  assert_true(strlen(why) > strlen(tail) &&
              strcmp(why + strlen(why) - strlen(tail), tail) == 0);
}

/* One simulation reused from design to design (one thread) gives each
 * design the bits of a fresh simulation of it alone, also after a design
 * that failed mid-run: nothing of one run (its state, records, statistics,
 * static solution) leaks into the next. */
static void reused_simulation_matches_fresh(void **state) {
  (void)state;
  enum { N = 4 };
  study_settings s;
  short_settings(&s);
  s.threads = 1;
  study_design d[N];
  const double X[N][STUDY_NV] = {{2e-4, 1e7, 0.005}, {3e-6, 6e5, 0.005}, /* fails */
                                 {8e-5, 3e6, 0.02}, {8e-5, 3e6, 0.02}};
  for (int i = 0; i < N; ++i) memcpy(d[i].x, X[i], sizeof d[i].x);
  const study_sim_ctx c = {&s, RSFD_STATE_MISALIGNMENT_RUBBING, "designs", NULL, NAN};
  assert_int_equal(study_simulate_designs(&c, N, d), SFDOPT_OK);
  assert_int_not_equal(d[1].status, RSFD_OK);
  for (int i = 0; i < N; ++i) {
    study_design f;
    study_record rec;
    memcpy(f.x, X[i], sizeof f.x);
    const int rc = study_simulate_record(&s, RSFD_STATE_MISALIGNMENT_RUBBING, &f, &rec);
    assert_int_equal(rc, d[i].status);
    assert_string_equal(f.why, d[i].why);
    if (rc == RSFD_OK) {
      assert_memory_equal(f.amp, d[i].amp, sizeof f.amp);
      assert_memory_equal(f.phasor, d[i].phasor, sizeof f.phasor);
    }
    study_record_free(&rec);
  }
  assert_memory_equal(d[2].amp, d[3].amp, sizeof d[2].amp); /* the same design twice */
}

/* A power law A = a CS^p Ka^q mu^r is linear in ln A and ln x: the candidate
 * fitted to ln A on ln x reproduces it (linear tail) and must win, with
 * leave-one-out and predictions exact to rounding. A harmonic whose phasor is
 * linear in x and passes through zero (A = |phasor| has a V-shaped minimum)
 * is reproduced by the phasor candidate alone. */
static void surrogate_finds_power_law(void **state) {
  (void)state;
  enum { N = 20 };
  study_settings s;
  study_settings_default(&s);
  double x[N * STUDY_NV], amp[N * STUDY_NH], ph[N * STUDY_NH * 2];
  for (int i = 0; i < N; ++i) {
    const double u[STUDY_NV] = {fmod(0.37 * i + 0.1, 1.0), fmod(0.61 * i + 0.3, 1.0),
                                fmod(0.83 * i + 0.7, 1.0)};
    study_to_physical(&s, NULL, u, &x[STUDY_NV * i]);
    const double *xi = &x[STUDY_NV * i];
    amp[STUDY_NH * i + 0] = 1e-5 * pow(xi[0] / 1e-4, -0.7) * pow(xi[1] / 3e6, 0.3) * pow(xi[2] / 0.02, 1.5);
    /* 2X: the phasor (1e-9 (x_cs - 1.2e-4) / 1e-4, 2e-10 (mu - 0.02) / 0.01), zero at
     * (1.2e-4, any, 0.02), linear in x */
    ph[6 * i + 2] = 1e-9 * (xi[0] - 1.2e-4) / 1e-4;
    ph[6 * i + 3] = 2e-10 * (xi[2] - 0.02) / 0.01;
    amp[STUDY_NH * i + 1] = hypot(ph[6 * i + 2], ph[6 * i + 3]);
    amp[STUDY_NH * i + 2] = 1e-8 * pow(xi[2] / 0.02, -2.0);
    for (int k = 0; k < STUDY_NH; k += 2) { /* the others: real phasors */
      ph[6 * i + 2 * k] = amp[STUDY_NH * i + k];
      ph[6 * i + 2 * k + 1] = 0;
    }
  }
  char msg[256];
  for (int k = 0; k < STUDY_NH; ++k) {
    study_surrogate sur;
    assert_int_equal(study_surrogate_fit(&s, N, x, amp, ph, k, &sur, msg, sizeof msg), SFDOPT_OK);
    assert_int_equal(sur.candidates, 36);
    assert_true(sur.loo_max < 1e-8);
    assert_int_equal(sur.output, k == 1 ? STUDY_PHASOR : STUDY_LOG);
    if (k != 1) assert_int_equal(sur.input_log, 1);
    const double xt[STUDY_NV] = {1.3e-4, 2e6, 0.011};
    const double want[STUDY_NH] = {1e-5 * pow(1.3, -0.7) * pow(2.0 / 3.0, 0.3) * pow(0.55, 1.5),
                                   hypot(1e-10, 2e-10 * -0.9), 1e-8 * pow(0.55, -2.0)};
    double a, g[STUDY_NV];
    assert_int_equal(study_surrogate_predict(&s, &sur, xt, &a, g), SFDOPT_OK);
    assert_true(fabs(a - want[k]) <= 1e-9 * want[k]);
    if (k == 2) { /* dA/du_mu = -2 A / mu (hi - lo); the others vanish */
      assert_true(fabs(g[0]) <= 1e-9 * a && fabs(g[1]) <= 1e-9 * a);
      assert_true(fabs(g[2] - (-2 * a / xt[2]) * (s.hi[2] - s.lo[2])) <= 1e-7 * fabs(g[2]));
    }
    if (k == 1) { /* dA/du = (re dre/du + im dim/du) / A */
      const double re = 1e-10, im = -1.8e-10;
      const double g0 = re * 1e-9 / 1e-4 * (s.hi[0] - s.lo[0]) / a;
      const double g2 = im * 2e-10 / 0.01 * (s.hi[2] - s.lo[2]) / a;
      assert_true(fabs(g[0] - g0) <= 1e-6 * fabs(g0) && fabs(g[2] - g2) <= 1e-6 * fabs(g2));
      assert_true(fabs(g[1]) <= 1e-6 * fabs(g0));
    }
    study_surrogate_free(&sur);
  }
}

/* The design taken from the front follows the documented rule. */
static void choice_rules(void **state) {
  (void)state;
  static const study_choice RULES[] = {STUDY_CHOICE_IDEAL, STUDY_CHOICE_MIN_1X,
                                       STUDY_CHOICE_MIN_3X, STUDY_CHOICE_IMPROVE};
  for (size_t t = 0; t < sizeof RULES / sizeof RULES[0]; ++t) {
    study_settings s;
    short_settings(&s);
    s.samples = 10;
    s.validation = 2;
    s.population = 12;
    s.generations = 10;
    s.sensitivity_points = 3;
    s.states[0] = RSFD_STATE_MISALIGNMENT;
    s.n_states = 1;
    s.choice = RULES[t];
    if (RULES[t] == STUDY_CHOICE_IDEAL) s.weights[0] = 4;
    study_result r;
    assert_int_equal(study_run(&s, &r), 0);
    const study_state_result *R = &r.st[0];
    assert_true(R->complete && R->n_front > 0 && R->chosen < R->n_front);
    double lo[STUDY_NH], hi[STUDY_NH];
    for (int k = 0; k < STUDY_NH; ++k) {
      lo[k] = INFINITY;
      hi[k] = -INFINITY;
      for (size_t i = 0; i < R->n_front; ++i) {
        lo[k] = fmin(lo[k], R->front_pred[STUDY_NH * i + k]);
        hi[k] = fmax(hi[k], R->front_pred[STUDY_NH * i + k]);
      }
    }
    /* improve: the designs predicted no worse than the start, if any */
    double a0[STUDY_NH];
    for (int k = 0; k < STUDY_NH; ++k)
      assert_int_equal(study_surrogate_predict(&s, &R->sur[k], R->start, &a0[k], NULL), SFDOPT_OK);
    int any = 0;
    for (size_t i = 0; i < R->n_front; ++i) {
      const double *f = &R->front_pred[STUDY_NH * i];
      any |= f[0] <= a0[0] && f[1] <= a0[1] && f[2] <= a0[2];
    }
    if (RULES[t] == STUDY_CHOICE_IMPROVE && any) {
      const double *c = &R->front_pred[STUDY_NH * R->chosen];
      assert_true(c[0] <= a0[0] && c[1] <= a0[1] && c[2] <= a0[2]);
    }
    for (size_t i = 0; i < R->n_front; ++i) {
      const double *f = &R->front_pred[STUDY_NH * i], *c = &R->front_pred[STUDY_NH * R->chosen];
      if (RULES[t] == STUDY_CHOICE_IMPROVE && any && !(f[0] <= a0[0] && f[1] <= a0[1] && f[2] <= a0[2]))
        continue;
      if (RULES[t] == STUDY_CHOICE_IDEAL || RULES[t] == STUDY_CHOICE_IMPROVE) {
        double di = 0, dc = 0;
        for (int k = 0; k < STUDY_NH; ++k) {
          const double span = hi[k] > lo[k] ? hi[k] - lo[k] : 1;
          di += s.weights[k] * pow((f[k] - lo[k]) / span, 2);
          dc += s.weights[k] * pow((c[k] - lo[k]) / span, 2);
        }
        assert_true(dc <= di);
      } else {
        const int k = RULES[t] == STUDY_CHOICE_MIN_1X ? 0 : 2;
        assert_true(c[k] <= f[k]);
      }
    }
    assert_memory_equal(R->optimum, &R->front_x[STUDY_NV * R->chosen], sizeof R->optimum);
    /* every rule's pick, simulated: the settings' own is the verified design */
    assert_int_equal(R->n_alt, STUDY_N_CHOICES);
    assert_int_equal(R->alt[0].choice, RULES[t]);
    assert_int_equal(R->alt[0].index, R->chosen);
    assert_memory_equal(R->alt[0].d.amp, R->after.amp, sizeof R->after.amp);
    for (size_t i = 0; i < R->n_alt; ++i) {
      for (size_t j = 0; j < i; ++j) assert_int_not_equal(R->alt[i].choice, R->alt[j].choice);
      assert_int_equal(R->alt[i].d.status, RSFD_OK);
      assert_memory_equal(R->alt[i].d.x, &R->front_x[STUDY_NV * R->alt[i].index], sizeof R->optimum);
      if (R->alt[i].choice == STUDY_CHOICE_MIN_2X)
        for (size_t j = 0; j < R->n_front; ++j)
          assert_true(R->front_pred[STUDY_NH * R->alt[i].index + 1] <= R->front_pred[STUDY_NH * j + 1]);
    }
    study_result_free(&r);
  }
}

static void settings_checked(void **state) {
  (void)state;
  char msg[256];
  study_settings s;
  study_settings_default(&s);
  assert_int_equal(study_settings_check(&s, msg, sizeof msg), 0);
  s.population = 41;
  assert_int_equal(study_settings_check(&s, msg, sizeof msg), -1);
  assert_non_null(strstr(msg, "population"));
  study_settings_default(&s);
  s.weights[0] = s.weights[1] = s.weights[2] = 0;
  assert_int_equal(study_settings_check(&s, msg, sizeof msg), -1);
  assert_non_null(strstr(msg, "weights"));
  study_settings_default(&s);
  s.states[1] = s.states[0];
  assert_int_equal(study_settings_check(&s, msg, sizeof msg), -1);
  assert_non_null(strstr(msg, "twice"));
  study_settings_default(&s);
  s.lo[1] = s.hi[1];
  assert_int_equal(study_settings_check(&s, msg, sizeof msg), -1);
  assert_non_null(strstr(msg, "Ka"));
  study_settings_default(&s);
  s.samples = 7;
  study_result r;
  assert_int_equal(study_run(&s, &r), -1); /* study_run checks them too */
  assert_non_null(strstr(r.msg, "samples"));
  study_result_free(&r);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(batch_drives_nsga2),
      cmocka_unit_test(batch_penalty_for_failures),
      cmocka_unit_test(batch_independent_of_threads),
      cmocka_unit_test(reused_simulation_matches_fresh),
      cmocka_unit_test(surrogate_finds_power_law),
      cmocka_unit_test(choice_rules),
      cmocka_unit_test(settings_checked),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
