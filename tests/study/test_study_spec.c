/* The study's text resolved against a model (examples/study/study_spec.h):
 * variable paths whose globs tie elements, springs and stations; outputs in
 * each form; states of a model with and without its own; the model file's
 * study section; and every bad form rejected with a message naming it and
 * the output untouched. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include <rotorsfd/model_file.h>

#include "study_spec.h"
#include "study_vars.h"

#ifndef MODELS_DIR
#error "MODELS_DIR: examples/models"
#endif

static rsfd_model *reference(void) {
  rsfd_model *m = NULL;
  assert_int_equal(rsfd_reference_create(&m, RSFD_STATE_NORMAL, NULL), RSFD_OK);
  return m;
}

static rsfd_model *from_json(const char *text) {
  rsfd_model *m = NULL;
  char msg[RSFD_MODEL_FILE_MSG_MAX];
  if (rsfd_model_load_json_string(&m, text, strlen(text), msg) != RSFD_OK) fail_msg("%s", msg);
  return m;
}

/* Two rubs r1, r2 and a spring r3 sharing "stiffness"; an unnamed spring
 * (spring 1) and an unnamed station (station 2); no bearing, no states. */
static const char SMALL[] =
    "{\"format\": \"rotorsfd-model\", \"version\": 1,"
    " \"stations\": [{\"name\": \"a\", \"mass\": 1}, {\"name\": \"b\", \"mass\": 2},"
    "                {\"mass\": 3}],"
    " \"springs\": [{\"name\": \"r3\", \"between\": [\"a\", \"ground\"], \"stiffness\": 1e6},"
    "               {\"between\": [\"b\", \"ground\"], \"stiffness\": 2e6},"
    "               {\"name\": \"k\", \"between\": [2, \"ground\"], \"stiffness\": 3e6}],"
    " \"elements\": [{\"type\": \"rub\", \"name\": \"r1\", \"station\": \"a\"},"
    "                {\"type\": \"rub\", \"name\": \"r2\", \"station\": \"b\"},"
    "                {\"type\": \"sfd\", \"name\": \"d1\", \"journal\": \"b\"}]}";

/* The expected failure: -1, the message holding every string of want
 * (NULL-terminated), the output as it was. */
static void var_fails(const rsfd_model *m, const char *text, const char *const *want) {
  study_var_def v, before;
  memset(&v, 0x5a, sizeof v);
  before = v;
  char msg[1024] = "";
  assert_int_equal(study_spec_variable(m, text, &v, msg, sizeof msg), -1);
  for (; *want; ++want)
    if (!strstr(msg, *want)) fail_msg("'%s' -> '%s', wanted '%s' in it", text, msg, *want);
  assert_memory_equal(&v, &before, sizeof v);
}
#define VAR_FAILS(m, text, ...) var_fails(m, text, (const char *const[]){__VA_ARGS__, NULL})

static void variables_reference(void **state) {
  (void)state;
  rsfd_model *m = reference();
  char msg[512];
  study_var_def v;
  assert_int_equal(study_spec_variable(m, "sfd*.clearance=4e-5:2e-4", &v, msg, sizeof msg), 0);
  assert_string_equal(v.name, "sfd_clearance");
  assert_string_equal(v.key, "sfd_clearance_m");
  assert_string_equal(v.path, "sfd*.clearance");
  assert_string_equal(v.symbol, "sfd*.clearance");
  assert_string_equal(v.unit, "m");
  assert_true(v.lo == 4e-5 && v.hi == 2e-4 && v.log == 0);
  assert_true(v.plot_scale == 1e6); /* shown in micrometres */
  assert_string_equal(v.plot_label, "sfd*.clearance (\xc2\xb5m)");
  assert_int_equal(v.n_targets, 2);
  for (int t = 0; t < 2; ++t) {
    assert_int_equal(v.target[t].item, RSFD_ITEM_ELEMENT);
    assert_int_equal(v.target[t].index, rsfd_model_find(m, RSFD_ITEM_ELEMENT, t ? "sfd2" : "sfd1"));
    assert_string_equal(v.target[t].param, "clearance");
  }
  /* the cage springs, logarithmic; the unit's slash and space in the key */
  assert_int_equal(study_spec_variable(m, "cage*.stiffness=6e5:1e7:log", &v, msg, sizeof msg), 0);
  assert_string_equal(v.name, "cage_stiffness");
  assert_string_equal(v.key, "cage_stiffness_n_per_m");
  assert_string_equal(v.unit, "N/m");
  assert_true(v.log == 1 && v.plot_scale == 1e-6);
  assert_int_equal(v.n_targets, 2);
  assert_int_equal(v.target[0].item, RSFD_ITEM_SPRING);
  assert_int_equal(v.target[0].index, rsfd_model_find(m, RSFD_ITEM_SPRING, "cage1"));
  assert_int_equal(v.target[1].index, rsfd_model_find(m, RSFD_ITEM_SPRING, "cage2"));
  assert_int_equal(study_spec_variable(m, "sfd?.viscosity=0.005:0.05:linear", &v, msg, sizeof msg), 0);
  assert_string_equal(v.key, "sfd_viscosity_pa_s");
  assert_string_equal(v.unit_md, "Pa\xc2\xb7s");
  assert_true(v.log == 0 && v.plot_scale == 1);
  /* stations: the six shaft stations Ms1..Ms6, in index order */
  assert_int_equal(study_spec_variable(m, "Ms*.mass=0.5:2", &v, msg, sizeof msg), 0);
  assert_int_equal(v.n_targets, 6);
  assert_string_equal(v.unit, "kg");
  assert_string_equal(v.key, "Ms_mass_kg");
  for (size_t t = 0; t < 6; ++t) {
    char nm[8];
    snprintf(nm, sizeof nm, "Ms%zu", t + 1);
    assert_int_equal(v.target[t].item, RSFD_ITEM_STATION);
    assert_int_equal(v.target[t].index, rsfd_model_find(m, RSFD_ITEM_STATION, nm));
  }
  /* a bracket expression: the disks */
  assert_int_equal(study_spec_variable(m, "M[d]?.damping=100:3000", &v, msg, sizeof msg), 0);
  assert_int_equal(v.n_targets, 2);
  assert_string_equal(v.name, "M_damping");
  rsfd_model_destroy(m);
}

/* One glob over elements and springs at once, and unnamed items by label. */
static void variables_tie_kinds(void **state) {
  (void)state;
  rsfd_model *m = from_json(SMALL);
  char msg[512];
  study_var_def v;
  assert_int_equal(study_spec_variable(m, "r*.stiffness=1e5:1e8:log", &v, msg, sizeof msg), 0);
  assert_int_equal(v.n_targets, 3); /* elements first, then springs */
  assert_int_equal(v.target[0].item, RSFD_ITEM_ELEMENT);
  assert_int_equal(v.target[0].index, 0);
  assert_int_equal(v.target[1].item, RSFD_ITEM_ELEMENT);
  assert_int_equal(v.target[1].index, 1);
  assert_int_equal(v.target[2].item, RSFD_ITEM_SPRING);
  assert_int_equal(v.target[2].index, 0);
  assert_string_equal(v.unit, "N/m");
  assert_string_equal(v.name, "r_stiffness");
  /* the unnamed spring 1 and station 2 by label */
  assert_int_equal(study_spec_variable(m, "spring1.stiffness=1e5:1e7", &v, msg, sizeof msg), 0);
  assert_int_equal(v.n_targets, 1);
  assert_true(v.target[0].item == RSFD_ITEM_SPRING && v.target[0].index == 1);
  assert_int_equal(study_spec_variable(m, "station2.mass=1:5", &v, msg, sizeof msg), 0);
  assert_true(v.target[0].item == RSFD_ITEM_STATION && v.target[0].index == 2);
  assert_string_equal(v.key, "station2_mass_kg");
  /* a unitless parameter: no unit in the key */
  assert_int_equal(study_spec_variable(m, "r[12].friction=0:0.3", &v, msg, sizeof msg), 0);
  assert_string_equal(v.unit, "");
  assert_string_equal(v.key, "r_friction");
  assert_string_equal(v.plot_label, "r[12].friction");
  /* set on a model: every target */
  study_settings s;
  memset(&s, 0, sizeof s);
  assert_int_equal(study_spec_variable(m, "r*.stiffness=1e5:1e8", &s.var[0], msg, sizeof msg), 0);
  s.nv = 1;
  rsfd_model *c;
  assert_int_equal(rsfd_model_clone(m, &c), RSFD_OK);
  assert_int_equal(study_spec_apply(&s, c, (const double[]){4.5e6}, msg, sizeof msg), 0);
  double k;
  assert_int_equal(rsfd_model_get_param_by_name(c, RSFD_ITEM_ELEMENT, 0, "stiffness", &k), RSFD_OK);
  assert_true(k == 4.5e6);
  assert_int_equal(rsfd_model_get_param_by_name(c, RSFD_ITEM_ELEMENT, 1, "stiffness", &k), RSFD_OK);
  assert_true(k == 4.5e6);
  double sk, sc;
  assert_int_equal(rsfd_model_get_spring(c, 0, NULL, NULL, &sk, &sc), RSFD_OK);
  assert_true(sk == 4.5e6 && sc == 0);
  assert_int_equal(rsfd_model_get_spring(c, 1, NULL, NULL, &sk, NULL), RSFD_OK);
  assert_true(sk == 2e6); /* not matched */
  /* a value the parameter refuses: the path and the library's words */
  assert_int_not_equal(study_spec_apply(&s, c, (const double[]){-1}, msg, sizeof msg), 0);
  assert_non_null(strstr(msg, "r*.stiffness = -1"));
  rsfd_model_destroy(c);
  rsfd_model_destroy(m);
}

static void variables_rejected(void **state) {
  (void)state;
  rsfd_model *m = reference();
  VAR_FAILS(m, "sfd*.clearance", "sfd*.clearance", "PATH=LO:HI");
  VAR_FAILS(m, "=1:2", "=1:2: the path", "empty");
  VAR_FAILS(m, "clearance=1:2", "clearance=1:2", "ITEMS.parameter");
  VAR_FAILS(m, "sfd*.=1:2", "ITEMS.parameter");
  /* no match: the glob named, the model's names listed */
  VAR_FAILS(m, "damper*.clearance=4e-5:2e-4", "'damper*'", "sfd1", "cage2", "Md1", "coupling");
  /* a match without the parameter */
  VAR_FAILS(m, "bearing*.viscosity=0.005:0.05", "element bearing1", "'viscosity'");
  VAR_FAILS(m, "cage*.clearance=1e-5:1e-4", "spring cage1", "'clearance'");
  VAR_FAILS(m, "*.stiffness=1e6:2e6", "no parameter 'stiffness'");
  /* numbers, order, layout */
  VAR_FAILS(m, "sfd*.clearance=abc:2e-4", "'abc'", "not a finite number");
  VAR_FAILS(m, "sfd*.clearance=4e-5:0x10", "'0x10'");
  VAR_FAILS(m, "sfd*.clearance=4e-5:inf", "'inf'");
  VAR_FAILS(m, "sfd*.clearance=4e-5", "LO:HI");
  VAR_FAILS(m, "sfd*.clearance=4e-5:2e-4:log:x", "LO:HI");
  VAR_FAILS(m, "sfd*.clearance=4e-5:2e-4:cubic", "'cubic'", "log or linear");
  VAR_FAILS(m, "sfd*.clearance=2e-4:4e-5", "low end 0.0002 must be below the high end 4e-05");
  VAR_FAILS(m, "sfd*.clearance=1e-4:1e-4", "0.0001", "below");
  VAR_FAILS(m, "rub.friction=0:0.5:log", "log", "> 0", "rub.friction");
  /* outside the parameter's bounds: which end, which item, the library's bound */
  VAR_FAILS(m, "sfd*.clearance=-1e-5:2e-4", "low end -1e-05", "sfd1.clearance", "must be > 0");
  VAR_FAILS(m, "bearing*.contact_angle=0:2", "high end 2", "bearing1.contact_angle");
  rsfd_model_destroy(m);
}

static void out_ok(const rsfd_model *m, const char *text, int role, study_output_def *o) {
  char msg[512] = "";
  if (study_spec_output(m, text, role, o, msg, sizeof msg) != 0) fail_msg("'%s': %s", text, msg);
}

static void out_fails(const rsfd_model *m, const char *text, int role, const char *const *want) {
  study_output_def o, before;
  memset(&o, 0x5a, sizeof o);
  before = o;
  char msg[1024] = "";
  assert_int_equal(study_spec_output(m, text, role, &o, msg, sizeof msg), -1);
  for (; *want; ++want)
    if (!strstr(msg, *want)) fail_msg("'%s' -> '%s', wanted '%s' in it", text, msg, *want);
  assert_memory_equal(&o, &before, sizeof o);
}
#define OUT_FAILS(m, text, role, ...) \
  out_fails(m, text, role, (const char *const[]){__VA_ARGS__, NULL})

static void outputs_each_form(void **state) {
  (void)state;
  rsfd_model *m = reference();
  const int md1 = rsfd_model_find(m, RSFD_ITEM_STATION, "Md1");
  const int ms2 = rsfd_model_find(m, RSFD_ITEM_STATION, "Ms2");
  study_output_def o;
  out_ok(m, "1X", SFDOPT_STUDY_OBJECTIVE, &o);
  assert_string_equal(o.name, "1X");
  assert_int_equal(o.quantity, STUDY_Q_HARMONIC);
  assert_true(o.order == 1 && o.vc == 0 && o.station == -1 && o.direction == -1);
  assert_true(o.role == SFDOPT_STUDY_OBJECTIVE && o.weight == 1);
  assert_string_equal(o.unit, "m");
  assert_string_equal(o.label, "1X amplitude, Md1 y"); /* the response, named */
  out_ok(m, "0.5X@Ms2.x", SFDOPT_STUDY_MONITOR, &o);
  assert_true(o.order == 0.5 && o.station == ms2 && o.direction == 0);
  assert_int_equal(o.role, SFDOPT_STUDY_MONITOR);
  assert_string_equal(o.label, "0.5X amplitude, Ms2 x");
  out_ok(m, "3X@Md1", SFDOPT_STUDY_OBJECTIVE, &o);
  assert_true(o.order == 3 && o.station == md1 && o.direction == -1);
  /* the VC line: balls x cage ratio, 7 x Ri / (Ri + Ro) = 7 x 0.02 / 0.05 */
  out_ok(m, "VC", SFDOPT_STUDY_OBJECTIVE, &o);
  assert_true(o.vc == 1 && fabs(o.order - 2.8) < 1e-12);
  out_ok(m, "VC@Ms2.y", SFDOPT_STUDY_OBJECTIVE, &o);
  assert_true(o.vc == 1 && o.station == ms2 && o.direction == 1);
  out_ok(m, "orbit1X@Md2", SFDOPT_STUDY_OBJECTIVE, &o);
  assert_int_equal(o.quantity, STUDY_Q_ORBIT);
  assert_true(o.order == 1 && o.station == rsfd_model_find(m, RSFD_ITEM_STATION, "Md2"));
  assert_string_equal(o.unit, "m");
  out_ok(m, "orbit2X", SFDOPT_STUDY_OBJECTIVE, &o);
  assert_true(o.quantity == STUDY_Q_ORBIT && o.order == 2 && o.station == -1);
  /* eccentricity: every damper by default, or those matched */
  out_ok(m, "eps", SFDOPT_STUDY_MONITOR, &o);
  assert_int_equal(o.quantity, STUDY_Q_ECCENTRICITY);
  assert_int_equal(o.n_elements, 2);
  assert_int_equal(o.element[0], rsfd_model_find(m, RSFD_ITEM_ELEMENT, "sfd1"));
  assert_int_equal(o.element[1], rsfd_model_find(m, RSFD_ITEM_ELEMENT, "sfd2"));
  assert_string_equal(o.unit, "");
  assert_string_equal(o.label, "largest eccentricity ratio, sfd1, sfd2");
  out_ok(m, "eps@sfd2", SFDOPT_STUDY_OBJECTIVE, &o);
  assert_int_equal(o.n_elements, 1);
  assert_int_equal(o.element[0], rsfd_model_find(m, RSFD_ITEM_ELEMENT, "sfd2"));
  /* constraints set their role from the limit, whatever role was passed */
  out_ok(m, "eps<=0.4", SFDOPT_STUDY_OBJECTIVE, &o);
  assert_string_equal(o.name, "eps");
  assert_true(o.role == SFDOPT_STUDY_UPPER && o.limit == 0.4 && o.n_elements == 2);
  out_ok(m, "eps@sfd* <= 0.35", SFDOPT_STUDY_UPPER, &o);
  assert_string_equal(o.name, "eps@sfd*");
  assert_true(o.role == SFDOPT_STUDY_UPPER && o.limit == 0.35);
  out_ok(m, "1X>=1e-6", SFDOPT_STUDY_LOWER, &o);
  assert_true(o.role == SFDOPT_STUDY_LOWER && o.limit == 1e-6 && o.quantity == STUDY_Q_HARMONIC);
  /* forces */
  out_ok(m, "force@bearing*", SFDOPT_STUDY_OBJECTIVE, &o);
  assert_int_equal(o.quantity, STUDY_Q_FORCE);
  assert_int_equal(o.n_elements, 2);
  assert_int_equal(o.element[0], rsfd_model_find(m, RSFD_ITEM_ELEMENT, "bearing1"));
  assert_string_equal(o.unit, "N");
  assert_string_equal(o.label, "peak force, bearing1, bearing2");
  out_ok(m, "force@*", SFDOPT_STUDY_MONITOR, &o);
  assert_int_equal(o.n_elements, rsfd_model_element_count(m));
  out_ok(m, "ground<=2000", SFDOPT_STUDY_MONITOR, &o);
  assert_true(o.quantity == STUDY_Q_GROUND && o.role == SFDOPT_STUDY_UPPER && o.limit == 2000);
  assert_string_equal(o.name, "ground");
  assert_string_equal(o.unit, "N");
  rsfd_model_destroy(m);
}

static void outputs_rejected(void **state) {
  (void)state;
  rsfd_model *m = reference();
  const int O = SFDOPT_STUDY_OBJECTIVE;
  OUT_FAILS(m, "4Y", O, "'4Y'", "is no output");
  OUT_FAILS(m, "X", O, "'X'", "is no output");
  OUT_FAILS(m, "-1X", O, "'-1'", "> 0");
  OUT_FAILS(m, "0X", O, "'0'", "> 0");
  OUT_FAILS(m, "abcX", O, "'abc'");
  OUT_FAILS(m, "orbit", O, "orbit", "is no output");
  OUT_FAILS(m, "1X@nowhere", O, "'nowhere'", "Md1", "Mo2");
  OUT_FAILS(m, "1X@", O, "no station");
  OUT_FAILS(m, "1X@Md1.z", O, "'z'", ".x or .y");
  OUT_FAILS(m, "orbit1X@Md1.x", O, "orbit", "no direction");
  OUT_FAILS(m, "eps@bearing1", O, "'bearing1'", "not dampers", "sfd1, sfd2");
  OUT_FAILS(m, "eps@zzz", O, "no dampers matches 'zzz'", "sfd1, sfd2");
  OUT_FAILS(m, "force", O, "force@bearing*");
  OUT_FAILS(m, "force@zzz", O, "'zzz'", "bearing1");
  OUT_FAILS(m, "ground@x", O, "ground takes no");
  OUT_FAILS(m, "eps<=abc", O, "'abc'", "limit");
  OUT_FAILS(m, "eps<=", O, "limit");
  OUT_FAILS(m, "eps<=0.4>=0.1", O, "one limit");
  OUT_FAILS(m, "<=0.4", O, "no output");
  OUT_FAILS(m, "eps", SFDOPT_STUDY_UPPER, "eps", "needs a limit");
  OUT_FAILS(m, "1X", 7, "role 7");
  OUT_FAILS(m, "1X @Md1", O, "space");
  OUT_FAILS(m, "1X@AVeryLongStationNameThatGoesOnAndOnPastTheLimitOfANam", O, "no station");
  OUT_FAILS(m, "1X@AVeryLongStationNameThatGoesOnAndOnPastTheLimitOfANameAndMore", O,
            "longer than 63");
  rsfd_model_destroy(m);
  /* no bearing: no VC line; no damper: no eps */
  m = from_json("{\"format\": \"rotorsfd-model\", \"version\": 1,"
                " \"stations\": [{\"name\": \"a\", \"mass\": 1}],"
                " \"springs\": [{\"between\": [\"a\", \"ground\"], \"stiffness\": 1e6}]}");
  OUT_FAILS(m, "VC", O, "no bearing");
  OUT_FAILS(m, "eps", O, "no dampers", "none");
  rsfd_model_destroy(m);
}

static void states_of_models(void **state) {
  (void)state;
  char msg[512];
  study_settings s;
  memset(&s, 0, sizeof s);
  s.nout = 2;
  s.out[0].role = SFDOPT_STUDY_OBJECTIVE;
  s.out[1].role = SFDOPT_STUDY_UPPER;
  rsfd_model *m = reference();
  /* all the model's states, in its order */
  assert_int_equal(study_spec_states(m, NULL, 0, &s, msg, sizeof msg), 0);
  assert_int_equal(s.n_states, 3);
  static const char *const REF[3] = {"normal", "misalignment", "misalignment-rubbing"};
  for (int i = 0; i < 3; ++i) {
    assert_string_equal(s.state[i].name, REF[i]);
    assert_int_equal(s.state[i].model_state, i);
    assert_int_equal(s.state[i].role[0], SFDOPT_STUDY_OBJECTIVE);
    assert_int_equal(s.state[i].role[1], SFDOPT_STUDY_UPPER);
  }
  /* selected and ordered; a state's row of roles goes with it */
  s.state[0].role[0] = SFDOPT_STUDY_MONITOR;
  const char *pick[2] = {"misalignment-rubbing", "normal"};
  assert_int_equal(study_spec_states(m, pick, 2, &s, msg, sizeof msg), 0);
  assert_int_equal(s.n_states, 2);
  assert_string_equal(s.state[0].name, "misalignment-rubbing");
  assert_int_equal(s.state[0].model_state, 2);
  assert_int_equal(s.state[0].role[0], SFDOPT_STUDY_OBJECTIVE);
  assert_string_equal(s.state[1].name, "normal");
  assert_int_equal(s.state[1].model_state, 0);
  assert_int_equal(s.state[1].role[0], SFDOPT_STUDY_MONITOR);
  /* unknown and repeated names: the model's states listed, s untouched */
  study_settings before = s;
  const char *bad[2] = {"normal", "rubbing"};
  assert_int_equal(study_spec_states(m, bad, 2, &s, msg, sizeof msg), -1);
  assert_non_null(strstr(msg, "'rubbing'"));
  assert_non_null(strstr(msg, "normal, misalignment, misalignment-rubbing"));
  const char *twice[2] = {"normal", "normal"};
  assert_int_equal(study_spec_states(m, twice, 2, &s, msg, sizeof msg), -1);
  assert_non_null(strstr(msg, "'normal' is given twice"));
  assert_memory_equal(&s, &before, sizeof s);
  rsfd_model_destroy(m);
  /* a model without states runs as built */
  m = from_json(SMALL);
  s.n_states = 0;
  assert_int_equal(study_spec_states(m, NULL, 0, &s, msg, sizeof msg), 0);
  assert_int_equal(s.n_states, 1);
  assert_string_equal(s.state[0].name, "as-built");
  assert_int_equal(s.state[0].model_state, -1);
  const char *asb[1] = {"as-built"};
  assert_int_equal(study_spec_states(m, asb, 1, &s, msg, sizeof msg), 0);
  assert_int_equal(s.n_states, 1);
  const char *normal[1] = {"normal"};
  assert_int_equal(study_spec_states(m, normal, 1, &s, msg, sizeof msg), -1);
  assert_non_null(strstr(msg, "'normal'"));
  assert_non_null(strstr(msg, "its states: as-built"));
  rsfd_model_destroy(m);
  /* a model file's own states */
  char mm[RSFD_MODEL_FILE_MSG_MAX];
  assert_int_equal(rsfd_model_load_json(&m, MODELS_DIR "/one-damper.json", mm), RSFD_OK);
  s.n_states = 0;
  assert_int_equal(study_spec_states(m, NULL, 0, &s, msg, sizeof msg), 0);
  assert_int_equal(s.n_states, 2);
  assert_string_equal(s.state[0].name, "normal");
  assert_string_equal(s.state[1].name, "rubbing");
  assert_int_equal(s.state[1].model_state, 1);
  rsfd_model_destroy(m);
}

/* A model file's study section, as the shipped models write it. */
static void study_section_of_models(void **state) {
  (void)state;
  char mm[RSFD_MODEL_FILE_MSG_MAX], msg[1024];
  rsfd_model *m;
  study_settings s;
  study_settings_default(&s);
  assert_int_equal(rsfd_model_load_json(&m, MODELS_DIR "/one-damper.json", mm), RSFD_OK);
  s.model = m;
  s.reference = 0;
  assert_int_equal(study_spec_from_file(MODELS_DIR "/one-damper.json", m, &s, msg, sizeof msg), 0);
  assert_int_equal(s.nv, 3);
  assert_string_equal(s.var[0].name, "sfd1_clearance");
  assert_string_equal(s.var[1].name, "cage1_stiffness");
  assert_true(s.var[1].log == 1 && s.var[0].log == 0);
  assert_string_equal(s.var[2].name, "sfd1_viscosity");
  /* the start: the model's own values */
  assert_true(s.start[0] == 8e-5 && s.start[1] == 3e6 && s.start[2] == 0.02);
  /* objectives, constraints, monitors, in that order */
  static const char *const OUT[4] = {"1X", "force@bearing1", "eps", "2X"};
  static const int ROLE[4] = {SFDOPT_STUDY_OBJECTIVE, SFDOPT_STUDY_OBJECTIVE, SFDOPT_STUDY_UPPER,
                              SFDOPT_STUDY_MONITOR};
  assert_int_equal(s.nout, 4);
  for (int k = 0; k < 4; ++k) {
    assert_string_equal(s.out[k].name, OUT[k]);
    assert_int_equal(s.out[k].role, ROLE[k]);
  }
  assert_true(s.out[2].limit == 0.4);
  /* the states; in the normal state only 1X is optimised */
  assert_int_equal(s.n_states, 2);
  assert_string_equal(s.state[0].name, "normal");
  assert_string_equal(s.state[1].name, "rubbing");
  static const int NORMAL[4] = {SFDOPT_STUDY_OBJECTIVE, SFDOPT_STUDY_MONITOR, SFDOPT_STUDY_UPPER,
                                SFDOPT_STUDY_MONITOR};
  for (int k = 0; k < 4; ++k) {
    assert_int_equal(s.state[0].role[k], NORMAL[k]);
    assert_int_equal(s.state[1].role[k], ROLE[k]);
  }
  assert_int_equal(study_settings_check(&s, msg, sizeof msg), 0);
  rsfd_model_destroy(m);

  /* the overhung rotor: a start given for one variable, the other the model's */
  study_settings_default(&s);
  assert_int_equal(rsfd_model_load_json(&m, MODELS_DIR "/overhung.json", mm), RSFD_OK);
  s.model = m;
  assert_int_equal(study_spec_from_file(MODELS_DIR "/overhung.json", m, &s, msg, sizeof msg), 0);
  assert_int_equal(s.nv, 2);
  assert_true(s.start[0] == 1e-4 && s.start[1] == 3e6);
  assert_int_equal(s.n_states, 2);
  assert_int_equal(study_settings_check(&s, msg, sizeof msg), 0);
  rsfd_model_destroy(m);

  /* three dampers, tied: three targets a variable */
  study_settings_default(&s);
  assert_int_equal(rsfd_model_load_json(&m, MODELS_DIR "/three-dampers.json", mm), RSFD_OK);
  s.model = m;
  assert_int_equal(study_spec_from_file(MODELS_DIR "/three-dampers.json", m, &s, msg, sizeof msg), 0);
  assert_int_equal(s.nv, 3);
  for (int j = 0; j < 3; ++j) assert_int_equal(s.var[j].n_targets, 3);
  assert_int_equal(s.out[2].n_elements, 3); /* eps over sfd1..3 */
  assert_int_equal(study_settings_check(&s, msg, sizeof msg), 0);
  rsfd_model_destroy(m);

  /* the reference model's file: its section is the paper's study, the same
   * paths, ranges, start, outputs and roles as the built-in defaults */
  study_settings_default(&s);
  study_settings before = s;
  assert_int_equal(rsfd_model_load_json(&m, MODELS_DIR "/reference.json", mm), RSFD_OK);
  s.model = m;
  assert_int_equal(study_spec_from_file(MODELS_DIR "/reference.json", m, &s, msg, sizeof msg), 0);
  assert_int_equal(s.nv, before.nv);
  for (size_t j = 0; j < s.nv; ++j) {
    assert_string_equal(s.var[j].path, before.var[j].path);
    assert_true(s.var[j].lo == before.var[j].lo && s.var[j].hi == before.var[j].hi);
    assert_int_equal(s.var[j].log, before.var[j].log);
    assert_true(s.start[j] == before.start[j]);
  }
  assert_int_equal(s.nout, before.nout);
  for (size_t k = 0; k < s.nout; ++k) assert_string_equal(s.out[k].name, before.out[k].name);
  assert_int_equal(s.n_states, before.n_states);
  for (size_t i = 0; i < s.n_states; ++i) {
    assert_string_equal(s.state[i].name, before.state[i].name);
    assert_memory_equal(s.state[i].role, before.state[i].role, sizeof(int) * s.nout);
  }
  rsfd_model_destroy(m);
}

/* A study section with one bad entry: the message names the file and the
 * JSON path, and the settings are untouched. */
static void section_fails(const char *study, const char *const *want) {
  char path[] = "/tmp/test_study_spec_XXXXXX";
  const int fd = mkstemp(path);
  assert_true(fd >= 0);
  FILE *f = fdopen(fd, "w");
  assert_non_null(f);
  fprintf(f,
          "{\"format\": \"rotorsfd-model\", \"version\": 1,\n"
          " \"stations\": [{\"name\": \"a\", \"mass\": 1}, {\"name\": \"b\", \"mass\": 1}],\n"
          " \"springs\": [{\"name\": \"k\", \"between\": [\"a\", \"ground\"], \"stiffness\": 1e6},\n"
          "             {\"name\": \"kb\", \"between\": [\"b\", \"a\"], \"stiffness\": 1e6}],\n"
          " \"elements\": [{\"type\": \"sfd\", \"name\": \"d\", \"journal\": \"b\"},\n"
          "              {\"type\": \"rub\", \"name\": \"r\", \"station\": \"a\", \"enabled\": false}],\n"
          " \"states\": {\"normal\": {\"off\": [\"r\"]}, \"rubbing\": {\"on\": [\"r\"]}},\n"
          " \"study\": %s}\n",
          study);
  fclose(f);
  char mm[RSFD_MODEL_FILE_MSG_MAX], msg[1024] = "";
  rsfd_model *m = NULL;
  const int lrc = rsfd_model_load_json(&m, path, mm);
  if (lrc != RSFD_OK) { /* a syntax error the library finds first: the study's own read */
    m = from_json("{\"format\": \"rotorsfd-model\", \"version\": 1,"
                  " \"stations\": [{\"name\": \"a\", \"mass\": 1}]}");
  }
  study_settings s, before;
  study_settings_default(&s);
  before = s;
  assert_int_equal(study_spec_from_file(path, m, &s, msg, sizeof msg), -1);
  assert_memory_equal(&s, &before, sizeof s);
  assert_int_equal(strncmp(msg, path, strlen(path)), 0);
  for (; *want; ++want)
    if (!strstr(msg, *want)) fail_msg("%s -> '%s', wanted '%s' in it", study, msg, *want);
  rsfd_model_destroy(m);
  remove(path);
}
#define SECTION_FAILS(study, ...) section_fails(study, (const char *const[]){__VA_ARGS__, NULL})

static void study_section_rejected(void **state) {
  (void)state;
  SECTION_FAILS("[1]", "study: must be an object");
  SECTION_FAILS("{\"variabels\": []}", "study.variabels: unknown key");
  SECTION_FAILS("{\"variables\": \"k.stiffness=1:2\"}", "study.variables: must be an array");
  SECTION_FAILS("{\"variables\": []}", "study.variables: no variable");
  SECTION_FAILS("{\"variables\": [\"k.stiffness=1e5:1e7\", \"q.stiffness=1e5:1e7\"]}",
                "study.variables[1]: q.stiffness=1e5:1e7: no element, spring or station matches 'q'");
  SECTION_FAILS("{\"variables\": [\"k.stiffness=1e5:1e7\", 3]}", "study.variables[1]: must be a string");
  SECTION_FAILS("{\"variables\": [\"k.stiffness=1e5:1e7\", \"k.stiffness=1e6:1e7\"]}",
                "study.variables[1]", "a second variable named k_stiffness");
  SECTION_FAILS("{\"objectives\": [\"1X@c\"]}", "study.objectives[0]: 1X@c", "'c'");
  SECTION_FAILS("{\"objectives\": [\"eps<=0.4\"]}", "study.objectives[0]", "study.constraints");
  SECTION_FAILS("{\"objectives\": [\"1X\"], \"constraints\": [\"eps\"]}", "study.constraints[0]",
                "needs a limit");
  SECTION_FAILS("{\"objectives\": [\"1X\"], \"monitors\": [\"1X\"]}", "study.monitors[0]",
                "1X is given twice");
  SECTION_FAILS("{\"objectives\": [\"1X\"], \"states\": [\"normal\", \"faulty\"]}",
                "study.states: the model has no state 'faulty'", "normal, rubbing");
  SECTION_FAILS("{\"objectives\": [\"1X\"], \"state_objectives\": {\"faulty\": [\"1X\"]}}",
                "study.state_objectives.faulty: is not a state");
  SECTION_FAILS("{\"objectives\": [\"1X\"], \"monitors\": [\"2X\"],"
                " \"state_objectives\": {\"normal\": [\"2X\"]}}",
                "study.state_objectives.normal[0]: 2X is not one of study.objectives");
  SECTION_FAILS("{\"variables\": [\"k.stiffness=1e5:1e7\"], \"start\": {\"k.stiffness\": 1e8}}",
                "study.start.k.stiffness: 1e+08 is outside", "[100000, 1e+07]");
  SECTION_FAILS("{\"variables\": [\"k.stiffness=1e5:1e7\"], \"start\": {\"kb.stiffness\": 1e6}}",
                "study.start.kb.stiffness: is not a variable");
  SECTION_FAILS("{\"variables\": [\"k.stiffness=1e5:1e7\"], \"start\": {\"k_stiffness\": \"1e6\"}}",
                "study.start.k_stiffness: must be a number");
  SECTION_FAILS("{\"objectives\": [\"1X\"],}", ":8:", "study"); /* JSON syntax: the line */
}

/* The defaults on a user's model: the paper's variables where the model has
 * their items, its own states, every output an objective; then its file. */
static void settings_for_models(void **state) {
  (void)state;
  char mm[RSFD_MODEL_FILE_MSG_MAX], msg[1024];
  rsfd_model *m;
  study_settings s;
  assert_int_equal(rsfd_model_load_json(&m, MODELS_DIR "/overhung.json", mm), RSFD_OK);
  /* without its study section: cs, ka, mu on sfd1 and cage1, from the model */
  assert_int_equal(study_settings_for_model(&s, m, NULL, "overhung", msg, sizeof msg), 0);
  assert_true(s.model == m && s.reference == 0);
  assert_string_equal(s.model_label, "overhung");
  assert_int_equal(s.nv, 3);
  assert_string_equal(s.var[0].name, "cs");
  assert_int_equal(s.var[0].n_targets, 1);
  assert_true(s.start[0] == 8e-5 && s.start[1] == 3e6 && s.start[2] == 0.02);
  assert_int_equal(s.nout, 3);
  assert_int_equal(s.n_states, 2);
  for (int i = 0; i < 2; ++i)
    for (int k = 0; k < 3; ++k) assert_int_equal(s.state[i].role[k], SFDOPT_STUDY_OBJECTIVE);
  assert_true(s.samples == 80 && s.threads == 2);
  assert_int_equal(study_settings_check(&s, msg, sizeof msg), 0);
  /* with it */
  assert_int_equal(study_settings_for_model(&s, m, MODELS_DIR "/overhung.json", NULL, msg,
                                            sizeof msg), 0);
  assert_string_equal(s.model_label, MODELS_DIR "/overhung.json");
  assert_int_equal(s.nv, 2);
  assert_string_equal(s.var[0].name, "sfd1_clearance");
  assert_string_equal(s.out[1].name, "ground");
  assert_int_equal(s.state[0].role[1], SFDOPT_STUDY_MONITOR);
  assert_int_equal(s.state[1].role[1], SFDOPT_STUDY_OBJECTIVE);
  assert_int_equal(study_settings_check(&s, msg, sizeof msg), 0);
  rsfd_model_destroy(m);
  /* no cages, no states: no variables (the check says so), as built */
  m = from_json(SMALL);
  assert_int_equal(study_settings_for_model(&s, m, NULL, "small", msg, sizeof msg), 0);
  assert_int_equal(s.nv, 0);
  assert_int_equal(s.n_states, 1);
  assert_string_equal(s.state[0].name, "as-built");
  assert_int_equal(study_settings_check(&s, msg, sizeof msg), -1);
  assert_non_null(strstr(msg, "variables: 0"));
  /* a file the study cannot use: s as it was */
  study_settings before = s;
  assert_int_equal(study_settings_for_model(&s, m, MODELS_DIR "/no-such-file.json", NULL, msg,
                                            sizeof msg), -1);
  assert_non_null(strstr(msg, "no-such-file.json"));
  assert_memory_equal(&s, &before, sizeof s);
  rsfd_model_destroy(m);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(variables_reference),   cmocka_unit_test(variables_tie_kinds),
      cmocka_unit_test(variables_rejected),    cmocka_unit_test(outputs_each_form),
      cmocka_unit_test(outputs_rejected),      cmocka_unit_test(states_of_models),
      cmocka_unit_test(study_section_of_models), cmocka_unit_test(study_section_rejected),
      cmocka_unit_test(settings_for_models),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
