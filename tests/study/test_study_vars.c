/* The study's design variables (examples/study/study_vars.h): the one
 * unit-cube map against hand values and round trips, and the one table of
 * names as the settings and the report's files use it. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "study_report.h"
#include "study_vars.h"

/* Linear and log layouts over the default ranges (CS 4e-5..2e-4 m,
 * Ka 6e5..1e7 N/m, mu_s 0.005..0.05 Pa s), by hand. */
static void unit_map_hand_values(void **state) {
  (void)state;
  study_settings s;
  study_settings_default(&s);
  const int lin[STUDY_NV] = {0, 0, 0}, log_[STUDY_NV] = {1, 1, 1};
  double u[STUDY_NV], x[STUDY_NV];
  /* linear: the midpoints, and NULL means linear too */
  const double mid[STUDY_NV] = {1.2e-4, 5.3e6, 0.0275};
  for (int k = 0; k < 2; ++k) {
    study_to_unit(&s, k ? NULL : lin, mid, u);
    for (int j = 0; j < STUDY_NV; ++j) assert_true(fabs(u[j] - 0.5) < 1e-15);
  }
  /* log: the geometric midpoints; CS at a quarter: 4e-5 * 5^(1/4) */
  const double gmid[STUDY_NV] = {sqrt(4e-5 * 2e-4), sqrt(6e5 * 1e7), sqrt(0.005 * 0.05)};
  study_to_unit(&s, log_, gmid, u);
  for (int j = 0; j < STUDY_NV; ++j) assert_true(fabs(u[j] - 0.5) < 1e-14);
  const double q[STUDY_NV] = {0.25, 0, 1};
  study_to_physical(&s, log_, q, x);
  assert_true(fabs(x[0] - 4e-5 * pow(5.0, 0.25)) < 1e-15 * 4e-5 * 5);
  assert_true(fabs(x[1] - 6e5) < 1e-9 && fabs(x[2] - 0.05) < 1e-17);
  /* per variable: CS log, Ka linear, mu_s log */
  const int mixed[STUDY_NV] = {1, 0, 1};
  const double xm[STUDY_NV] = {gmid[0], mid[1], gmid[2]};
  study_to_unit(&s, mixed, xm, u);
  for (int j = 0; j < STUDY_NV; ++j) assert_true(fabs(u[j] - 0.5) < 1e-14);
  /* the ends map to the cube's corners exactly */
  study_to_unit(&s, lin, s.lo, u);
  for (int j = 0; j < STUDY_NV; ++j) assert_true(u[j] == 0);
  study_to_unit(&s, log_, s.lo, u);
  for (int j = 0; j < STUDY_NV; ++j) assert_true(u[j] == 0);
}

/* u -> x -> u and x -> u -> x round trips, either layout, over the cube. */
static void unit_map_round_trip(void **state) {
  (void)state;
  study_settings s;
  study_settings_default(&s);
  for (int layout = 0; layout < 2; ++layout) {
    const int lg[STUDY_NV] = {layout, layout, !layout};
    for (int i = 0; i <= 20; ++i) {
      const double u[STUDY_NV] = {i / 20.0, fmod(0.37 * i, 1.0), fmod(0.61 * i + 0.1, 1.0)};
      double x[STUDY_NV], v[STUDY_NV], y[STUDY_NV];
      study_to_physical(&s, lg, u, x);
      for (int j = 0; j < STUDY_NV; ++j)
        assert_true(x[j] >= s.lo[j] * (1 - 1e-15) && x[j] <= s.hi[j] * (1 + 1e-15));
      study_to_unit(&s, lg, x, v);
      study_to_physical(&s, lg, v, y);
      for (int j = 0; j < STUDY_NV; ++j) {
        assert_true(fabs(v[j] - u[j]) < 1e-14);
        assert_true(fabs(y[j] - x[j]) <= 1e-14 * x[j]);
      }
    }
  }
}

/* One table: the settings' defaults, the options' names, the report's keys,
 * columns and files, and the library's rsfd_reference_design all follow it. */
static void names_table(void **state) {
  (void)state;
  static const char *const NAME[STUDY_NV] = {"cs", "ka", "mu"};
  study_settings s;
  study_settings_default(&s);
  const rsfd_reference_design d0 = rsfd_reference_initial_design();
  char buf[128];
  for (int j = 0; j < STUDY_NV; ++j) {
    const study_var *v = &study_vars[j];
    assert_string_equal(v->name, NAME[j]);
    assert_int_equal(study_var_find(v->name), j);
    assert_true(s.lo[j] == v->lo && s.hi[j] == v->hi && v->lo < v->hi);
    /* the key is the name and the unit: cs_m, ka_n_per_m, mu_pa_s */
    assert_int_equal(strncmp(v->key, v->name, strlen(v->name)), 0);
    assert_int_equal(v->key[strlen(v->name)], '_');
    assert_true(v->symbol[0] && v->symbol_md[0] && v->unit[0] && v->unit_md[0] && v->what[0] &&
                v->plot_what[0] && v->plot_label[0] && v->plot_scale > 0);
    study_report_sensitivity_file(j, buf, sizeof buf);
    char want[64];
    snprintf(want, sizeof want, "sensitivity_%s.csv", NAME[j]);
    assert_string_equal(buf, want);
  }
  assert_int_equal(study_var_find("none"), -1);
  study_report_var_columns(buf, sizeof buf);
  assert_string_equal(buf, "cs_m,ka_n_per_m,mu_pa_s");
  /* the table's order is rsfd_reference_design's */
  double x[STUDY_NV];
  study_design_of(&d0, x);
  assert_true(x[0] == d0.clearance && x[1] == d0.cage_stiffness && x[2] == d0.viscosity);
  assert_memory_equal(s.start, x, sizeof x);
  const rsfd_reference_design d = study_sfd_design((const double[STUDY_NV]){1e-4, 2e6, 0.03});
  assert_true(d.clearance == 1e-4 && d.cage_stiffness == 2e6 && d.viscosity == 0.03);
  /* and the settings' messages name the variable by its symbol */
  char msg[256];
  s.lo[2] = -1;
  assert_int_equal(study_settings_check(&s, msg, sizeof msg), -1);
  assert_non_null(strstr(msg, study_vars[2].symbol));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(unit_map_hand_values),
      cmocka_unit_test(unit_map_round_trip),
      cmocka_unit_test(names_table),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
