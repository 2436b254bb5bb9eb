/* The paper's design variables and the study's settings
 * (examples/study/study_vars.h, study.h): the one unit-cube map against
 * hand values and round trips; the paper's three variables as element
 * parameters with the names the options and the report's files use; the
 * defaults (the paper's variables, outputs and states) and every check's
 * message naming what is wrong. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "study_spec.h"
#include "study_vars.h"

/* Linear and log layouts over the default ranges (CS 4e-5..2e-4 m,
 * Ka 6e5..1e7 N/m, mu_s 0.005..0.05 Pa s), by hand. */
static void unit_map_hand_values(void **state) {
  (void)state;
  study_settings s;
  study_settings_default(&s);
  assert_int_equal(s.nv, 3);
  const int lin[3] = {0, 0, 0}, log_[3] = {1, 1, 1};
  double u[3], x[3];
  /* linear: the midpoints, and NULL means linear too */
  const double mid[3] = {1.2e-4, 5.3e6, 0.0275};
  for (int k = 0; k < 2; ++k) {
    study_to_unit(&s, k ? NULL : lin, mid, u);
    for (int j = 0; j < 3; ++j) assert_true(fabs(u[j] - 0.5) < 1e-15);
  }
  /* log: the geometric midpoints; CS at a quarter: 4e-5 * 5^(1/4) */
  const double gmid[3] = {sqrt(4e-5 * 2e-4), sqrt(6e5 * 1e7), sqrt(0.005 * 0.05)};
  study_to_unit(&s, log_, gmid, u);
  for (int j = 0; j < 3; ++j) assert_true(fabs(u[j] - 0.5) < 1e-14);
  const double q[3] = {0.25, 0, 1};
  study_to_physical(&s, log_, q, x);
  assert_true(fabs(x[0] - 4e-5 * pow(5.0, 0.25)) < 1e-15 * 4e-5 * 5);
  assert_true(fabs(x[1] - 6e5) < 1e-9 && fabs(x[2] - 0.05) < 1e-17);
  /* per variable: CS log, Ka linear, mu_s log */
  const int mixed[3] = {1, 0, 1};
  const double xm[3] = {gmid[0], mid[1], gmid[2]};
  study_to_unit(&s, mixed, xm, u);
  for (int j = 0; j < 3; ++j) assert_true(fabs(u[j] - 0.5) < 1e-14);
  /* the ends map to the cube's corners exactly */
  const double lo[3] = {s.var[0].lo, s.var[1].lo, s.var[2].lo};
  study_to_unit(&s, lin, lo, u);
  for (int j = 0; j < 3; ++j) assert_true(u[j] == 0);
  study_to_unit(&s, log_, lo, u);
  for (int j = 0; j < 3; ++j) assert_true(u[j] == 0);
  /* only s.nv variables are touched */
  s.nv = 1;
  double v[3] = {-7, -7, -7};
  study_to_unit(&s, NULL, mid, v);
  assert_true(fabs(v[0] - 0.5) < 1e-15 && v[1] == -7 && v[2] == -7);
}

/* u -> x -> u and x -> u -> x round trips, either layout, over the cube. */
static void unit_map_round_trip(void **state) {
  (void)state;
  study_settings s;
  study_settings_default(&s);
  for (int layout = 0; layout < 2; ++layout) {
    const int lg[3] = {layout, layout, !layout};
    for (int i = 0; i <= 20; ++i) {
      const double u[3] = {i / 20.0, fmod(0.37 * i, 1.0), fmod(0.61 * i + 0.1, 1.0)};
      double x[3], v[3], y[3];
      study_to_physical(&s, lg, u, x);
      for (int j = 0; j < 3; ++j)
        assert_true(x[j] >= s.var[j].lo * (1 - 1e-15) && x[j] <= s.var[j].hi * (1 + 1e-15));
      study_to_unit(&s, lg, x, v);
      study_to_physical(&s, lg, v, y);
      for (int j = 0; j < 3; ++j) {
        assert_true(fabs(v[j] - u[j]) < 1e-14);
        assert_true(fabs(y[j] - x[j]) <= 1e-14 * x[j]);
      }
    }
  }
}

/* The paper's variables: the dampers' clearance and viscosity, the cages'
 * stiffness, each tying both of the reference model's; the table's names,
 * keys and labels; the library's rsfd_reference_design in the same order. */
static void paper_variables(void **state) {
  (void)state;
  static const char *const NAME[3] = {"cs", "ka", "mu"};
  static const char *const KEY[3] = {"cs_m", "ka_n_per_m", "mu_pa_s"};
  static const char *const PATH[3] = {"sfd*.clearance", "cage*.stiffness", "sfd*.viscosity"};
  static const char *const T[3][2] = {{"sfd1", "sfd2"}, {"cage1", "cage2"}, {"sfd1", "sfd2"}};
  study_settings s;
  study_settings_default(&s);
  rsfd_model *m;
  assert_int_equal(rsfd_reference_create(&m, RSFD_STATE_NORMAL, NULL), RSFD_OK);
  for (int j = 0; j < 3; ++j) {
    const study_var_def *v = &s.var[j];
    assert_string_equal(v->name, NAME[j]);
    assert_int_equal(study_var_find(v->name), j);
    assert_string_equal(v->key, KEY[j]);
    assert_string_equal(v->path, PATH[j]);
    assert_string_equal(v->symbol, study_vars[j].symbol);
    assert_string_equal(v->unit, study_vars[j].unit);
    assert_true(v->lo == study_vars[j].lo && v->hi == study_vars[j].hi && v->log == 0);
    assert_true(v->plot_scale == study_vars[j].plot_scale);
    assert_int_equal(v->n_targets, 2);
    for (int t = 0; t < 2; ++t) {
      const int item = j == 1 ? RSFD_ITEM_SPRING : RSFD_ITEM_ELEMENT;
      assert_int_equal(v->target[t].item, item);
      assert_int_equal(v->target[t].index, rsfd_model_find(m, (rsfd_item)item, T[j][t]));
    }
  }
  assert_int_equal(study_var_find("none"), -1);
  /* the start is the paper's initial design, in rsfd_reference_design's order */
  const rsfd_reference_design d0 = rsfd_reference_initial_design();
  double x[3];
  study_design_of(&d0, x);
  assert_true(x[0] == d0.clearance && x[1] == d0.cage_stiffness && x[2] == d0.viscosity);
  assert_memory_equal(s.start, x, sizeof x);
  const rsfd_reference_design d = study_sfd_design((const double[3]){1e-4, 2e6, 0.03});
  assert_true(d.clearance == 1e-4 && d.cage_stiffness == 2e6 && d.viscosity == 0.03);
  /* setting a design by the variables is the library's reference design */
  char msg[256];
  assert_int_equal(study_spec_apply(&s, m, (const double[3]){1e-4, 2e6, 0.03}, msg, sizeof msg), 0);
  rsfd_reference_design got;
  assert_int_equal(rsfd_reference_get_design(m, &got), RSFD_OK);
  assert_true(got.clearance == 1e-4 && got.cage_stiffness == 2e6 && got.viscosity == 0.03);
  double c2, k2;
  rsfd_model_get_param_by_name(m, RSFD_ITEM_ELEMENT, rsfd_model_find(m, RSFD_ITEM_ELEMENT, "sfd2"),
                               "clearance", &c2);
  rsfd_model_get_spring(m, rsfd_model_find(m, RSFD_ITEM_SPRING, "cage2"), NULL, NULL, &k2, NULL);
  assert_true(c2 == 1e-4 && k2 == 2e6);
  rsfd_model_destroy(m);
}

/* The defaults: the paper's settings, outputs and states. */
static void defaults(void **state) {
  (void)state;
  study_settings s;
  char msg[256];
  study_settings_default(&s);
  assert_int_equal(study_settings_check(&s, msg, sizeof msg), 0);
  assert_null(s.model);
  assert_int_equal(s.reference, 1);
  assert_true(s.samples == 80 && s.validation == 10 && s.seed == 1 && s.threads == 2);
  assert_true(s.population == 40 && s.generations == 200 && s.crossover_prob == 0.9 &&
              s.eta_c == 10 && s.eta_m == 20 && s.sensitivity_points == 41);
  assert_true(s.chain == 1 && s.choice == STUDY_CHOICE_IDEAL);
  assert_true(s.kernel == STUDY_AUTO && s.output_transform == STUDY_AUTO && s.input_map == STUDY_AUTO);
  assert_true(s.steps_per_rev == -1 && s.transient_revs == -1 && s.record_revs == -1);
  assert_int_equal(s.nout, 3);
  for (int k = 0; k < 3; ++k) {
    char nm[4];
    snprintf(nm, sizeof nm, "%dX", k + 1);
    assert_string_equal(s.out[k].name, nm);
    assert_int_equal(s.out[k].quantity, STUDY_Q_HARMONIC);
    assert_true(s.out[k].order == k + 1 && s.out[k].station == -1 && s.out[k].direction == -1);
    assert_true(s.out[k].weight == 1 && s.out[k].role == SFDOPT_STUDY_OBJECTIVE);
  }
  static const char *const ST[3] = {"normal", "misalignment", "misalignment-rubbing"};
  assert_int_equal(s.n_states, 3);
  for (int i = 0; i < 3; ++i) {
    assert_string_equal(s.state[i].name, ST[i]);
    assert_int_equal(s.state[i].model_state, i);
    for (int k = 0; k < 3; ++k)
      assert_int_equal(s.state[i].role[k],
                       i == 0 && k > 0 ? SFDOPT_STUDY_MONITOR : SFDOPT_STUDY_OBJECTIVE);
  }
}

/* One change to the defaults; the check fails naming what. */
typedef void (*change_fn)(study_settings *s);
static void check_fails(change_fn change, const char *want) {
  study_settings s;
  char msg[256] = "";
  study_settings_default(&s);
  change(&s);
  assert_int_equal(study_settings_check(&s, msg, sizeof msg), -1);
  if (!strstr(msg, want)) fail_msg("'%s': wanted '%s' in it", msg, want);
}
static void no_vars(study_settings *s) { s->nv = 0; }
static void flat_range(study_settings *s) { s->var[1].lo = s->var[1].hi; }
static void log_from_zero(study_settings *s) { s->var[2].lo = 0, s->var[2].log = 1, s->start[2] = 0; }
static void start_out(study_settings *s) { s->start[0] = 1; }
static void twin_vars(study_settings *s) { memcpy(s->var[2].name, "cs", 3); }
static void shared_param(study_settings *s) { s->var[2] = s->var[0], memcpy(s->var[2].name, "c2", 3), memcpy(s->var[2].key, "c2", 3); }
static void no_target(study_settings *s) { s->var[0].n_targets = 0; }
static void far_target(study_settings *s) { s->var[0].target[1].index = 99; }
static void bad_order(study_settings *s) { s->out[1].order = -1; }
static void bad_station(study_settings *s) { s->out[2].station = 10; }
static void bad_direction(study_settings *s) { s->out[0].direction = 2; }
static void twin_outputs(study_settings *s) { memcpy(s->out[2].name, "2X", 3); }
static void bad_quantity(study_settings *s) { s->out[1].quantity = 9; }
static void no_elements(study_settings *s) {
  s->out[1].quantity = STUDY_Q_FORCE, s->out[1].n_elements = 0;
}
static void not_damper(study_settings *s) {
  s->out[1].quantity = STUDY_Q_ECCENTRICITY, s->out[1].n_elements = 1, s->out[1].element[0] = 0;
}
static void bad_limit(study_settings *s) {
  s->out[2].role = SFDOPT_STUDY_UPPER, s->out[2].limit = NAN;
  for (int i = 0; i < 3; ++i) s->state[i].role[2] = SFDOPT_STUDY_UPPER;
}
static void bad_weight(study_settings *s) { s->out[0].weight = -1; }
static void zero_weight(study_settings *s) { s->out[0].weight = 0; }
static void no_states(study_settings *s) { s->n_states = 0; }
static void twin_states(study_settings *s) { s->state[1] = s->state[0]; }
static void far_state(study_settings *s) { s->state[2].model_state = 3; }
static void no_objective(study_settings *s) { s->state[1].role[0] = s->state[1].role[1] = s->state[1].role[2] = SFDOPT_STUDY_MONITOR; }
static void role_not_constraint(study_settings *s) { s->state[1].role[1] = SFDOPT_STUDY_LOWER; }
static void min_out_of_range(study_settings *s) { s->choice = STUDY_CHOICE_MIN, s->choice_objective = 3; }
static void few_samples(study_settings *s) { s->samples = 7; }
static void few_for_five(study_settings *s) {
  rsfd_model *m;
  char msg[256];
  rsfd_reference_create(&m, RSFD_STATE_NORMAL, NULL);
  study_spec_variable(m, "Md*.damping=1000:2000", &s->var[3], msg, sizeof msg);
  study_spec_variable(m, "Ms1.mass=0.5:2", &s->var[4], msg, sizeof msg);
  rsfd_model_destroy(m);
  s->start[3] = 1500, s->start[4] = 1;
  s->nv = 5, s->samples = 11;
}
static void log_map_from_zero(study_settings *s) {
  s->input_map = STUDY_LOG, s->var[1].lo = 0;
}
static void odd_population(study_settings *s) { s->population = 41; }
static void bad_choice(study_settings *s) { s->choice = (study_choice)7; }
static void bad_sim(study_settings *s) { s->record_revs = -2; }
static void no_label(study_settings *s) { s->model_label = NULL; }

static void checks_name_the_setting(void **state) {
  (void)state;
  check_fails(no_vars, "variables: 0");
  check_fails(flat_range, "range of Ka");
  check_fails(log_from_zero, "logarithmically");
  check_fails(start_out, "start design: CS = 1");
  check_fails(twin_vars, "cs is given twice");
  check_fails(shared_param, "CS and CS both set sfd1.clearance");
  check_fails(no_target, "variable CS: sets 0 parameters");
  check_fails(far_target, "variable CS: target 1");
  check_fails(bad_order, "output 2X: order -1");
  check_fails(bad_station, "output 3X: station 10");
  check_fails(bad_direction, "output 1X: direction 2");
  check_fails(twin_outputs, "2X is given twice");
  check_fails(bad_quantity, "output 2X: quantity 9");
  check_fails(no_elements, "output 2X: 0 elements");
  check_fails(not_damper, "output 2X: element 0 is not a damper");
  check_fails(bad_limit, "output 3X: limit nan");
  check_fails(bad_weight, "weight of 1X = -1");
  check_fails(zero_weight, "state normal: weights");
  check_fails(no_states, "states: 0");
  check_fails(twin_states, "normal is given twice");
  check_fails(far_state, "state misalignment-rubbing: the model has no state 3");
  check_fails(no_objective, "state misalignment: no objective");
  check_fails(role_not_constraint, "state misalignment: 2X");
  check_fails(min_out_of_range, "objective 3, but the study has 3");
  check_fails(few_samples, "samples = 7: must be 8");
  check_fails(few_for_five, "samples = 11: must be 12");
  check_fails(log_map_from_zero, "input map log: the range of Ka");
  check_fails(odd_population, "population = 41");
  check_fails(bad_choice, "choice = 7");
  check_fails(bad_sim, "simulation settings");
  check_fails(no_label, "model label");
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(unit_map_hand_values), cmocka_unit_test(unit_map_round_trip),
      cmocka_unit_test(paper_variables),      cmocka_unit_test(defaults),
      cmocka_unit_test(checks_name_the_setting),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
