/* Tests of the study pipeline (examples/study/study.h): study_run as a
 * client of libsfdopt's study engine. What the engine computes is tested in
 * tests/unit/sfdopt/test_sfdopt_study*.c and the simulator in
 * test_study_outputs.c; here, that the pipeline hands the engine the
 * settings' variables, outputs and roles, chains the states, and copies every
 * result into study_result where it belongs. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "study_internal.h"
#include "study_spec.h"

/* A small study: the tests are about the pipeline, not the physics. */
static void small(study_settings *s) {
  s->samples = 10;
  s->validation = 2;
  s->population = 8;
  s->generations = 4;
  s->sensitivity_points = 5;
  s->transient_revs = 10;
  s->record_revs = 10;
  s->threads = 2;
  s->infill_budget = 4; /* two rounds at most */
  s->infill_batch = 2;
}

static int same_design(const double *a, const double *b, size_t n) {
  for (size_t j = 0; j < n; ++j)
    if (a[j] != b[j]) return 0;
  return 1;
}

/* The reference study: the normal state by SQP on 1X, the faulted ones by
 * NSGA-II on 1X, 2X, 3X, chained; every result in its place. */
static void reference_study(void **state) {
  (void)state;
  static study_settings s;
  static study_result r;
  study_settings_default(&s);
  small(&s);
  assert_int_equal(study_run(&s, &r), 0);
  assert_int_equal(r.n_states, 3);
  for (size_t i = 0; i < 3; ++i) {
    const study_state_result *R = &r.st[i];
    assert_true(R->complete);
    /* the infill rounds' designs join the training designs, each round's
     * errors copied */
    assert_true(R->n_infill <= 4 && R->n_infill % 2 == 0);
    assert_int_equal(R->n_designs, 10 + R->n_infill);
    assert_int_equal(R->n_rounds, 1 + R->n_infill / 2);
    assert_int_equal(R->round_designs[0], 10);
    assert_int_equal(R->round_designs[R->n_rounds - 1], R->n_designs);
    for (size_t k = 0; k < s.nout; ++k)
      assert_true(R->round_max[s.nout * (R->n_rounds - 1) + k] == R->val_max[k]);
    /* the rule: stopped on the target, or with the budget spent */
    int over = 0;
    for (size_t k = 0; k < s.nout; ++k)
      over |= s.state[i].role[k] == SFDOPT_STUDY_OBJECTIVE && R->val_max[k] > 0.1;
    assert_int_equal(R->target_met, !over);
    if (over) assert_int_equal(R->n_infill, 4);
    assert_int_equal(R->n_validation, 2);
    /* chained: each state starts where the previous one ended */
    assert_true(same_design(R->start, i ? r.st[i - 1].optimum : s.start, s.nv));
    assert_true(same_design(R->before.x, R->start, s.nv));
    assert_true(same_design(R->after.x, R->optimum, s.nv));
    for (size_t k = 0; k < s.nout; ++k) {
      assert_true(R->after.y[k] > 0 && R->before.y[k] > 0);
      /* the harmonic outputs' phasors came through: y = |phasor| */
      assert_true(R->after.y[k] == hypot(R->after.phasor[k][0], R->after.phasor[k][1]));
      assert_true(R->sur[k].candidates > 0);
    }
    for (size_t j = 0; j < s.nv; ++j) {
      assert_true(R->optimum[j] >= s.var[j].lo && R->optimum[j] <= s.var[j].hi);
      assert_non_null(R->sens[j]);
    }
    assert_int_equal(R->n_sens, 5);
    assert_non_null(R->before_rec.ch[0]);
    assert_non_null(R->after_rec.ch[0]);
    if (i == 0) {
      assert_string_equal(R->optimiser, "SQP");
      assert_int_equal(R->n_front, 0);
      assert_int_equal(R->n_alt, 0);
    } else {
      assert_string_equal(R->optimiser, "NSGA-II");
      assert_true(R->n_front > 0 && R->chosen < R->n_front);
      assert_true(same_design(&R->front_x[s.nv * R->chosen], R->optimum, s.nv));
      /* rules: the settings' own (ideal) first, then min of each objective, improve */
      assert_int_equal(R->n_alt, 5);
      assert_int_equal(R->alt[0].choice, STUDY_CHOICE_IDEAL);
      assert_int_equal(R->alt[4].choice, STUDY_CHOICE_IMPROVE);
      for (size_t a = 1; a < 4; ++a) {
        assert_int_equal(R->alt[a].choice, STUDY_CHOICE_MIN);
        assert_int_equal(R->alt[a].objective, a - 1);
        /* MIN of objective k takes the front's least predicted k */
        for (size_t f = 0; f < R->n_front; ++f)
          assert_true(R->alt[a].d.pred[a - 1] <= R->front_pred[s.nout * f + a - 1]);
      }
      for (size_t a = 0; a < R->n_alt; ++a) {
        assert_true(same_design(R->alt[a].d.x, &R->front_x[s.nv * R->alt[a].index], s.nv));
        /* the same design simulated gives the same outputs, bit for bit */
        if (same_design(R->alt[a].d.x, R->after.x, s.nv))
          assert_true(same_design(R->alt[a].d.y, R->after.y, s.nout));
      }
    }
  }
  study_result_free(&r);
}

/* A user's model: two variables by path (one a glob over nothing but its own
 * damper), a constraint, one state as built; the constraint's verdict is the
 * one the simulated value gives. */
static void user_model_with_constraint(void **state) {
  (void)state;
  static study_settings s;
  static study_result r;
  char msg[512];
  rsfd_model *m;
  assert_int_equal(rsfd_model_load_json(&m, MODELS_DIR "/one-damper.json", msg), RSFD_OK);
  assert_int_equal(study_settings_for_model(&s, m, NULL, "one-damper", msg, sizeof msg), 0);
  small(&s);
  s.nv = 0;
  assert_int_equal(study_spec_variable(m, "sfd*.clearance=4e-5:2e-4", &s.var[s.nv++], msg,
                                       sizeof msg), 0);
  assert_int_equal(study_spec_variable(m, "cage1.stiffness=6e5:1e7:log", &s.var[s.nv++], msg,
                                       sizeof msg), 0);
  s.nout = 0;
  assert_int_equal(study_spec_output(m, "1X", SFDOPT_STUDY_OBJECTIVE, &s.out[s.nout++], msg,
                                     sizeof msg), 0);
  assert_int_equal(study_spec_output(m, "eps<=0.3", SFDOPT_STUDY_UPPER, &s.out[s.nout++], msg,
                                     sizeof msg), 0);
  s.n_states = 0;
  const char *only[1] = {"normal"};
  assert_int_equal(study_spec_states(m, only, 1, &s, msg, sizeof msg), 0);
  assert_int_equal(study_spec_model_start(&s, m, s.start, msg, sizeof msg), 0);
  assert_int_equal(study_settings_check(&s, msg, sizeof msg), 0);
  assert_int_equal(study_run(&s, &r), 0);
  const study_state_result *R = &r.st[0];
  assert_true(R->complete);
  assert_string_equal(R->optimiser, "SQP");
  assert_true(R->after.y[1] > 0 && R->after.y[1] < 1);
  assert_int_equal(R->after.met, R->after.y[1] <= 0.3 ? 1 : 0);
  assert_int_equal(R->before.met, R->before.y[1] <= 0.3 ? 1 : 0);
  /* no phasor for an output that is not a harmonic */
  assert_true(isnan(R->after.phasor[1][0]));
  for (size_t i = 0; i < R->n_designs; ++i)
    if (R->designs[i].status == RSFD_OK)
      assert_int_equal(R->designs[i].met, R->designs[i].y[1] <= 0.3 ? 1 : 0);
  study_result_free(&r);
  rsfd_model_destroy(m);
}

/* A stop before the study begins: nothing run, the result says stopped. */
static void stop_before_start(void **state) {
  (void)state;
  static study_settings s;
  static study_result r;
  volatile sig_atomic_t stop = 1;
  study_settings_default(&s);
  small(&s);
  s.stop = &stop;
  assert_int_equal(study_run(&s, &r), 0);
  assert_true(r.stopped);
  assert_int_equal(r.n_states, 0);
  study_result_free(&r);
}

/* Bad settings are refused before anything runs, the message naming them. */
static void bad_settings_refused(void **state) {
  (void)state;
  static study_settings s;
  static study_result r;
  study_settings_default(&s);
  s.var[1].lo = s.var[1].hi;
  assert_int_equal(study_run(&s, &r), -1);
  assert_non_null(strstr(r.msg, s.var[1].symbol));
  assert_int_equal(r.n_states, 0);
  study_result_free(&r);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(reference_study),
      cmocka_unit_test(user_model_with_constraint),
      cmocka_unit_test(stop_before_start),
      cmocka_unit_test(bad_settings_refused),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
