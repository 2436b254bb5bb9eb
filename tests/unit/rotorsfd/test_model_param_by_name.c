/* A model's parameters by name (model.h): every name of docs/model-file.md
 * against the item's own setter and getter, the messages of an unknown name
 * and of a rejected value (the setter's, nothing changed), and the units. */
#include <float.h>

#include "rotorsfd/model.h"
#include "rotorsfd/reference.h"
#include "rotorsfd/status.h"
#include "test_util.h"

/* An element parameter by its model-file name, the handle's enum and a
 * value inside its bounds that is not its default, and its unit. */
typedef struct named {
  rsfd_element_kind kind;
  const char *name;
  int id;
  double value;
  const char *unit;
} named;

static const named ELEMENT_PARAMS[] = {
    {RSFD_ELEMENT_BEARING, "balls", RSFD_BEARING_BALLS, 11, ""},
    {RSFD_ELEMENT_BEARING, "cb", RSFD_BEARING_CB, 7e9, "N/m^1.5"},
    {RSFD_ELEMENT_BEARING, "clearance", RSFD_BEARING_CLEARANCE, 4e-6, "m"},
    {RSFD_ELEMENT_BEARING, "contact_angle", RSFD_BEARING_CONTACT_ANGLE, 0.2, "rad"},
    {RSFD_ELEMENT_BEARING, "r_inner", RSFD_BEARING_R_INNER, 0.021, "m"},
    {RSFD_ELEMENT_BEARING, "r_outer", RSFD_BEARING_R_OUTER, 0.031, "m"},
    {RSFD_ELEMENT_SFD, "radius", RSFD_SFD_RADIUS, 0.04, "m"},
    {RSFD_ELEMENT_SFD, "length", RSFD_SFD_LENGTH, 0.012, "m"},
    {RSFD_ELEMENT_SFD, "clearance", RSFD_SFD_CLEARANCE, 1.2e-4, "m"},
    {RSFD_ELEMENT_SFD, "viscosity", RSFD_SFD_VISCOSITY, 0.035, "Pa s"},
    {RSFD_ELEMENT_SFD, "method", RSFD_SFD_METHOD, 1, ""},
    {RSFD_ELEMENT_SFD, "quad_order", RSFD_SFD_QUAD_ORDER, 24, ""},
    {RSFD_ELEMENT_SFD, "quad_split", RSFD_SFD_QUAD_SPLIT, 0, ""},
    {RSFD_ELEMENT_SFD, "film", RSFD_SFD_FILM, 1, ""},
    {RSFD_ELEMENT_COUPLING, "teeth", RSFD_COUPLING_TEETH, 12, ""},
    {RSFD_ELEMENT_COUPLING, "arm", RSFD_COUPLING_ARM, 4e-3, "m"},
    {RSFD_ELEMENT_COUPLING, "root_radius", RSFD_COUPLING_ROOT_RADIUS, 0.05, "m"},
    {RSFD_ELEMENT_COUPLING, "torque", RSFD_COUPLING_TORQUE, 800, "N m"},
    {RSFD_ELEMENT_COUPLING, "offset_x", RSFD_COUPLING_OFFSET_X, 1e-4, "m"},
    {RSFD_ELEMENT_COUPLING, "offset_y", RSFD_COUPLING_OFFSET_Y, 2e-4, "m"},
    {RSFD_ELEMENT_COUPLING, "tooth_stiffness", RSFD_COUPLING_TOOTH_STIFFNESS, 2e5, "N/m"},
    {RSFD_ELEMENT_COUPLING, "kinematics", RSFD_COUPLING_KINEMATICS, 1, ""},
    {RSFD_ELEMENT_COUPLING, "sleeve_phase", RSFD_COUPLING_SLEEVE_PHASE, 0.5, "rad"},
    {RSFD_ELEMENT_COUPLING, "sleeve_phase_from_offset", RSFD_COUPLING_SLEEVE_PHASE_FROM_OFFSET, 0,
     ""},
    {RSFD_ELEMENT_RUB, "stiffness", RSFD_RUB_STIFFNESS, 6e7, "N/m"},
    {RSFD_ELEMENT_RUB, "gap", RSFD_RUB_GAP, 2e-5, "m"},
    {RSFD_ELEMENT_RUB, "friction", RSFD_RUB_FRICTION, 0.2, ""},
    {RSFD_ELEMENT_MISALIGN2X, "mass", RSFD_MISALIGN2X_MASS, 2, "kg"},
    {RSFD_ELEMENT_MISALIGN2X, "parallel", RSFD_MISALIGN2X_PARALLEL, 1e-4, "m"},
    {RSFD_ELEMENT_MISALIGN2X, "angular", RSFD_MISALIGN2X_ANGULAR, 0.01, "rad"},
    {RSFD_ELEMENT_MISALIGN2X, "length", RSFD_MISALIGN2X_LENGTH, 0.2, "m"},
};
#define NPARAMS (sizeof ELEMENT_PARAMS / sizeof ELEMENT_PARAMS[0])

/* Two stations, a spring to ground, and one element of each kind with a
 * handle, in the order of rsfd_element_kind (index kind - 1), and a user
 * element (index 5). */
static int no_force(void *ud, double t, double a, int n, const double *x, const double *v,
                    double *f) {
  (void)ud, (void)t, (void)a, (void)n, (void)x, (void)v, (void)f;
  return 0;
}

static rsfd_model *every_kind(void) {
  rsfd_model *m = NULL;
  assert_int_equal(rsfd_model_create(&m), RSFD_OK);
  assert_int_equal(rsfd_model_add_station(m, 1.5, 10, NULL), RSFD_OK);
  assert_int_equal(rsfd_model_add_station(m, 2.5, 20, NULL), RSFD_OK);
  assert_int_equal(rsfd_model_add_spring(m, 0, RSFD_GROUND, 1e6, 5, NULL), RSFD_OK);
  assert_int_equal(rsfd_model_add_spring(m, 0, 1, 2e6, 0, NULL), RSFD_OK);
  rsfd_bearing *b;
  rsfd_sfd *s;
  rsfd_coupling *c;
  rsfd_rub *r;
  rsfd_misalign2x *x;
  assert_int_equal(rsfd_bearing_create(&b), RSFD_OK);
  assert_int_equal(rsfd_sfd_create(&s), RSFD_OK);
  assert_int_equal(rsfd_coupling_create(&c), RSFD_OK);
  assert_int_equal(rsfd_rub_create(&r), RSFD_OK);
  assert_int_equal(rsfd_misalign2x_create(&x), RSFD_OK);
  assert_int_equal(rsfd_model_add_bearing(m, b, 0, 1, NULL), RSFD_OK);
  assert_int_equal(rsfd_model_add_sfd(m, s, 1, RSFD_GROUND, NULL), RSFD_OK);
  assert_int_equal(rsfd_model_add_coupling(m, c, 0, 1, NULL), RSFD_OK);
  assert_int_equal(rsfd_model_add_rub(m, r, 0, NULL), RSFD_OK);
  assert_int_equal(rsfd_model_add_misalign2x(m, x, 1, NULL), RSFD_OK);
  const int st[1] = {0};
  assert_int_equal(rsfd_model_add_user_force(m, st, 1, no_force, NULL, NULL), RSFD_OK);
  rsfd_bearing_destroy(b);
  rsfd_sfd_destroy(s);
  rsfd_coupling_destroy(c);
  rsfd_rub_destroy(r);
  rsfd_misalign2x_destroy(x);
  return m;
}

/* the handle's own getter on element `el` of kind k */
static int handle_get(rsfd_model *m, rsfd_element_kind k, int el, int id, double *v) {
  switch (k) {
    case RSFD_ELEMENT_BEARING: return rsfd_bearing_get(rsfd_model_bearing(m, el), id, v);
    case RSFD_ELEMENT_SFD: return rsfd_sfd_get(rsfd_model_sfd(m, el), id, v);
    case RSFD_ELEMENT_COUPLING: return rsfd_coupling_get(rsfd_model_coupling(m, el), id, v);
    case RSFD_ELEMENT_RUB: return rsfd_rub_get(rsfd_model_rub(m, el), id, v);
    case RSFD_ELEMENT_MISALIGN2X:
      return rsfd_misalign2x_get(rsfd_model_misalign2x(m, el), id, v);
    default: return RSFD_EINVAL;
  }
}

static int handle_set(rsfd_model *m, rsfd_element_kind k, int el, int id, double v) {
  switch (k) {
    case RSFD_ELEMENT_BEARING: return rsfd_bearing_set(rsfd_model_bearing(m, el), id, v);
    case RSFD_ELEMENT_SFD: return rsfd_sfd_set(rsfd_model_sfd(m, el), id, v);
    case RSFD_ELEMENT_COUPLING: return rsfd_coupling_set(rsfd_model_coupling(m, el), id, v);
    case RSFD_ELEMENT_RUB: return rsfd_rub_set(rsfd_model_rub(m, el), id, v);
    case RSFD_ELEMENT_MISALIGN2X:
      return rsfd_misalign2x_set(rsfd_model_misalign2x(m, el), id, v);
    default: return RSFD_EINVAL;
  }
}

/* Each name sets what the kind's own setter sets: the parameter itself, and
 * every other parameter of the element (side effects included, e.g. a set
 * sleeve phase) the same as on a twin model set through the handle. */
static void elements_by_name_equal_setter(void **state) {
  (void)state;
  for (size_t i = 0; i < NPARAMS; ++i) {
    const named *p = &ELEMENT_PARAMS[i];
    const int el = (int)p->kind - 1;
    rsfd_model *a = every_kind(), *b = every_kind();
    assert_int_equal(rsfd_model_set_param_by_name(a, RSFD_ITEM_ELEMENT, el, p->name, p->value),
                     RSFD_OK);
    assert_int_equal(handle_set(b, p->kind, el, p->id, p->value), RSFD_OK);
    double v = -1;
    assert_int_equal(rsfd_model_get_param_by_name(a, RSFD_ITEM_ELEMENT, el, p->name, &v),
                     RSFD_OK);
    if (v != p->value) fail_msg("%s: got %.17g, set %.17g", p->name, v, p->value);
    for (int id = 1; id <= 32; ++id) {
      double va = 0, vb = 0;
      const int ra = handle_get(a, p->kind, el, id, &va);
      assert_int_equal(ra, handle_get(b, p->kind, el, id, &vb));
      if (ra == RSFD_OK && va != vb) fail_msg("%s: parameter %d differs", p->name, id);
    }
    rsfd_model_destroy(a);
    rsfd_model_destroy(b);
  }
}

/* the names cover every parameter of every kind (the handles' ids 1..n) */
static void every_parameter_named(void **state) {
  (void)state;
  rsfd_model *m = every_kind();
  for (int kind = RSFD_ELEMENT_BEARING; kind <= RSFD_ELEMENT_MISALIGN2X; ++kind) {
    int n = 0, listed = 0;
    for (int id = 1; id <= 32; ++id) {
      double v;
      if (handle_get(m, (rsfd_element_kind)kind, kind - 1, id, &v) == RSFD_OK) ++n;
    }
    for (size_t i = 0; i < NPARAMS; ++i) listed += (int)ELEMENT_PARAMS[i].kind == kind;
    assert_int_equal(n, listed);
  }
  rsfd_model_destroy(m);
}

static void stations_springs_model(void **state) {
  (void)state;
  rsfd_model *m = every_kind();
  double mass, damp, k, c, v;
  assert_int_equal(rsfd_model_set_param_by_name(m, RSFD_ITEM_STATION, 1, "mass", 3.25), RSFD_OK);
  assert_int_equal(rsfd_model_set_param_by_name(m, RSFD_ITEM_STATION, 0, "damping", 42), RSFD_OK);
  assert_int_equal(rsfd_model_get_station(m, 1, &mass, &damp), RSFD_OK);
  assert_true(mass == 3.25 && damp == 20);
  assert_int_equal(rsfd_model_get_station(m, 0, &mass, &damp), RSFD_OK);
  assert_true(mass == 1.5 && damp == 42);
  assert_int_equal(rsfd_model_get_param_by_name(m, RSFD_ITEM_STATION, 1, "mass", &v), RSFD_OK);
  assert_true(v == 3.25);
  assert_int_equal(rsfd_model_set_param_by_name(m, RSFD_ITEM_SPRING, 0, "stiffness", 7e6),
                   RSFD_OK);
  assert_int_equal(rsfd_model_set_param_by_name(m, RSFD_ITEM_SPRING, 1, "damping", 3), RSFD_OK);
  assert_int_equal(rsfd_model_get_spring(m, 0, NULL, NULL, &k, &c), RSFD_OK);
  assert_true(k == 7e6 && c == 5);
  assert_int_equal(rsfd_model_get_spring(m, 1, NULL, NULL, &k, &c), RSFD_OK);
  assert_true(k == 2e6 && c == 3);
  assert_int_equal(rsfd_model_get_param_by_name(m, RSFD_ITEM_SPRING, 1, "damping", &v), RSFD_OK);
  assert_true(v == 3);
  /* the model's own, index ignored */
  assert_int_equal(rsfd_model_set_param_by_name(m, RSFD_ITEM_MODEL, 0, "speed", 1234.5), RSFD_OK);
  assert_int_equal(rsfd_model_set_param_by_name(m, RSFD_ITEM_MODEL, 99, "gravity", 9.81), RSFD_OK);
  assert_int_equal(rsfd_model_get(m, RSFD_MODEL_SPEED, &v), RSFD_OK);
  assert_true(v == 1234.5);
  assert_int_equal(rsfd_model_get_param_by_name(m, RSFD_ITEM_MODEL, 0, "gravity", &v), RSFD_OK);
  assert_true(v == 9.81);
  rsfd_model_destroy(m);
}

/* the reference model's design variables by name are the design's */
static void reference_design_by_name(void **state) {
  (void)state;
  rsfd_model *m = NULL;
  assert_int_equal(rsfd_reference_create(&m, RSFD_STATE_NORMAL, NULL), RSFD_OK);
  const int s1 = rsfd_model_find(m, RSFD_ITEM_ELEMENT, "sfd1");
  const int s2 = rsfd_model_find(m, RSFD_ITEM_ELEMENT, "sfd2");
  const int c1 = rsfd_model_find(m, RSFD_ITEM_SPRING, "cage1");
  const int c2 = rsfd_model_find(m, RSFD_ITEM_SPRING, "cage2");
  for (int i = 0; i < 2; ++i) {
    assert_int_equal(
        rsfd_model_set_param_by_name(m, RSFD_ITEM_ELEMENT, i ? s2 : s1, "clearance", 1.5e-4),
        RSFD_OK);
    assert_int_equal(
        rsfd_model_set_param_by_name(m, RSFD_ITEM_ELEMENT, i ? s2 : s1, "viscosity", 0.03),
        RSFD_OK);
    assert_int_equal(
        rsfd_model_set_param_by_name(m, RSFD_ITEM_SPRING, i ? c2 : c1, "stiffness", 5e6),
        RSFD_OK);
  }
  rsfd_reference_design d;
  assert_int_equal(rsfd_reference_get_design(m, &d), RSFD_OK);
  assert_true(d.clearance == 1.5e-4 && d.viscosity == 0.03 && d.cage_stiffness == 5e6);
  rsfd_model_destroy(m);
}

/* an unknown name: RSFD_EINVAL, the name and the valid ones in the message,
 * nothing changed */
static void unknown_names(void **state) {
  (void)state;
  rsfd_model *m = every_kind();
  const char *msg = rsfd_model_errmsg(m);
  double v = 7;
  assert_int_equal(rsfd_model_set_param_by_name(m, RSFD_ITEM_ELEMENT, 1, "clearence", 1e-4),
                   RSFD_EINVAL);
  assert_contains(msg, "rsfd_model_set_param_by_name: param \"clearence\" is not a parameter of "
                       "element 1 (sfd) (one of: radius, length, clearance, viscosity, method, "
                       "quad_order, quad_split, film)");
  assert_int_equal(rsfd_model_get_param_by_name(m, RSFD_ITEM_ELEMENT, 1, "clearence", &v),
                   RSFD_EINVAL);
  assert_true(v == 7);
  assert_int_equal(rsfd_model_set_param_by_name(m, RSFD_ITEM_ELEMENT, 2, "radius", 1),
                   RSFD_EINVAL);
  assert_contains(msg, "element 2 (coupling) (one of: teeth, arm, root_radius, torque, offset_x, "
                       "offset_y, tooth_stiffness, kinematics, sleeve_phase, "
                       "sleeve_phase_from_offset)");
  assert_int_equal(rsfd_model_set_param_by_name(m, RSFD_ITEM_STATION, 0, "stiffness", 1),
                   RSFD_EINVAL);
  assert_contains(msg, "param \"stiffness\" is not a parameter of station 0 (one of: mass, "
                       "damping)");
  assert_int_equal(rsfd_model_set_param_by_name(m, RSFD_ITEM_SPRING, 1, "mass", 1), RSFD_EINVAL);
  assert_contains(msg, "of spring 1 (one of: stiffness, damping)");
  assert_int_equal(rsfd_model_set_param_by_name(m, RSFD_ITEM_MODEL, 0, "response", 1),
                   RSFD_EINVAL);
  assert_contains(msg, "of the model (one of: speed, gravity)");
  assert_int_equal(rsfd_model_set_param_by_name(m, RSFD_ITEM_ELEMENT, 5, "gain", 1), RSFD_EINVAL);
  assert_contains(msg, "element 5 is a user element, which has no parameters");
  assert_int_equal(rsfd_model_set_param_by_name(m, RSFD_ITEM_ELEMENT, 6, "gap", 1), RSFD_EINVAL);
  assert_contains(msg, "index = 6 is not an element (0..5)");
  assert_int_equal(rsfd_model_set_param_by_name(m, RSFD_ITEM_STATION, -1, "mass", 1), RSFD_EINVAL);
  assert_contains(msg, "index = -1 is not a station (0..1)");
  assert_int_equal(rsfd_model_set_param_by_name(m, (rsfd_item)9, 0, "mass", 1), RSFD_EINVAL);
  assert_contains(msg, "item = 9 is not an rsfd_item");
  assert_int_equal(rsfd_model_set_param_by_name(m, RSFD_ITEM_STATION, 0, NULL, 1), RSFD_EINVAL);
  assert_contains(msg, "param is NULL");
  assert_int_equal(rsfd_model_set_param_by_name(NULL, RSFD_ITEM_STATION, 0, "mass", 1),
                   RSFD_EINVAL);
  assert_int_equal(rsfd_model_get_param_by_name(m, RSFD_ITEM_STATION, 0, "mass", NULL),
                   RSFD_EINVAL);
  /* the model file's other keys are not scalar parameters */
  assert_int_equal(rsfd_model_get_param_by_name(m, RSFD_ITEM_ELEMENT, 2, "tooth_stiffnesses", &v),
                   RSFD_EINVAL);
  assert_int_equal(rsfd_model_get_param_by_name(m, RSFD_ITEM_ELEMENT, 1, "journal", &v),
                   RSFD_EINVAL);
  assert_int_equal(rsfd_model_get_param_by_name(m, RSFD_ITEM_STATION, 0, "centred", &v),
                   RSFD_EINVAL);
  double c;
  assert_int_equal(rsfd_sfd_get(rsfd_model_sfd(m, 1), RSFD_SFD_CLEARANCE, &c), RSFD_OK);
  assert_true(c == 8e-5); /* the default, unchanged */
  rsfd_model_destroy(m);
}

/* a rejected value: the setter's own message, nothing changed */
static void rejected_values(void **state) {
  (void)state;
  rsfd_model *m = every_kind();
  const char *msg = rsfd_model_errmsg(m);
  double v;
  assert_int_equal(rsfd_model_set_param_by_name(m, RSFD_ITEM_ELEMENT, 1, "clearance", -1e-5),
                   RSFD_EINVAL);
  assert_string_equal(msg, "rsfd_sfd_set: RSFD_SFD_CLEARANCE (radial clearance c (m)) = -1e-05, "
                           "must be > 0");
  assert_int_equal(rsfd_model_get_param_by_name(m, RSFD_ITEM_ELEMENT, 1, "clearance", &v),
                   RSFD_OK);
  assert_true(v == 8e-5);
  assert_int_equal(rsfd_model_set_param_by_name(m, RSFD_ITEM_ELEMENT, 0, "balls", 7.5),
                   RSFD_EINVAL);
  assert_contains(msg, "rsfd_bearing_set: RSFD_BEARING_BALLS");
  assert_int_equal(rsfd_model_set_param_by_name(m, RSFD_ITEM_STATION, 0, "mass", 0), RSFD_EINVAL);
  assert_contains(msg, "rsfd_model_set_station: mass = 0 must be finite and > 0");
  assert_int_equal(rsfd_model_get_param_by_name(m, RSFD_ITEM_STATION, 0, "mass", &v), RSFD_OK);
  assert_true(v == 1.5);
  assert_int_equal(rsfd_model_set_param_by_name(m, RSFD_ITEM_SPRING, 0, "damping", NAN),
                   RSFD_EINVAL);
  assert_contains(msg, "rsfd_model_set_spring: damping = nan");
  assert_int_equal(rsfd_model_get_param_by_name(m, RSFD_ITEM_SPRING, 0, "damping", &v), RSFD_OK);
  assert_true(v == 5);
  assert_int_equal(rsfd_model_set_param_by_name(m, RSFD_ITEM_MODEL, 0, "speed", -1), RSFD_EINVAL);
  assert_contains(msg, "rsfd_model_set: RSFD_MODEL_SPEED");
  assert_int_equal(rsfd_model_get(m, RSFD_MODEL_SPEED, &v), RSFD_OK);
  assert_true(v == 1000);
  rsfd_model_destroy(m);
}

static void units(void **state) {
  (void)state;
  for (size_t i = 0; i < NPARAMS; ++i) {
    const named *p = &ELEMENT_PARAMS[i];
    const char *u = rsfd_model_param_unit(RSFD_ITEM_ELEMENT, p->kind, p->name);
    if (!u || strcmp(u, p->unit) != 0)
      fail_msg("%s: unit \"%s\", expected \"%s\"", p->name, u ? u : "(null)", p->unit);
  }
  assert_string_equal(rsfd_model_param_unit(RSFD_ITEM_STATION, 0, "mass"), "kg");
  assert_string_equal(rsfd_model_param_unit(RSFD_ITEM_STATION, 0, "damping"), "N s/m");
  assert_string_equal(rsfd_model_param_unit(RSFD_ITEM_SPRING, 0, "stiffness"), "N/m");
  assert_string_equal(rsfd_model_param_unit(RSFD_ITEM_SPRING, 0, "damping"), "N s/m");
  assert_string_equal(rsfd_model_param_unit(RSFD_ITEM_MODEL, 0, "speed"), "rad/s");
  assert_string_equal(rsfd_model_param_unit(RSFD_ITEM_MODEL, 0, "gravity"), "m/s^2");
  assert_null(rsfd_model_param_unit(RSFD_ITEM_ELEMENT, RSFD_ELEMENT_SFD, "gap"));
  assert_null(rsfd_model_param_unit(RSFD_ITEM_ELEMENT, RSFD_ELEMENT_USER, "gap"));
  assert_null(rsfd_model_param_unit(RSFD_ITEM_ELEMENT, 0, "gap"));
  assert_null(rsfd_model_param_unit(RSFD_ITEM_STATION, 0, "stiffness"));
  assert_null(rsfd_model_param_unit((rsfd_item)9, 0, "mass"));
  assert_null(rsfd_model_param_unit(RSFD_ITEM_STATION, 0, NULL));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(elements_by_name_equal_setter),
      cmocka_unit_test(every_parameter_named),
      cmocka_unit_test(stations_springs_model),
      cmocka_unit_test(reference_design_by_name),
      cmocka_unit_test(unknown_names),
      cmocka_unit_test(rejected_values),
      cmocka_unit_test(units),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
