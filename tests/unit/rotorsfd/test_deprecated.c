/* The names deprecated in 0.2.0 (docs/api-conventions.md, "Deprecated
 * names") still compile, link and agree with the names that replace them.
 * Built with -Wno-deprecated-declarations: using them is the point. */
#include <float.h>

#include "rotorsfd/bearing.h"
#include "rotorsfd/coupling.h"
#include "rotorsfd/misalign2x.h"
#include "rotorsfd/model.h"
#include "rotorsfd/reference.h"
#include "rotorsfd/status.h"
#include "test_util.h"

/* rsfd_fault_state_name is rsfd_reference_state_name, unknown states included. */
static void fault_state_name(void **state) {
  (void)state;
  for (int st = -2; st <= 4; ++st) {
    const char *a = rsfd_fault_state_name((rsfd_fault_state)st);
    const char *b = rsfd_reference_state_name((rsfd_reference_state)st);
    if (st >= 0 && st <= 2)
      assert_string_equal(a, b);
    else
      assert_true(a == NULL && b == NULL);
  }
}

/* rsfd_fault_state and rsfd_sfd_design are the new types under their old
 * names: values and pointers pass between them without a cast. */
static void old_type_names(void **state) {
  (void)state;
  rsfd_sfd_design d = rsfd_reference_initial_design();
  const rsfd_reference_design *p = &d;
  rsfd_fault_state st = RSFD_STATE_MISALIGNMENT;
  rsfd_reference_state *ps = &st;
  assert_true(sizeof d == sizeof(rsfd_reference_design));
  assert_true(p->clearance == 8e-5 && p->cage_stiffness == 3e6 && p->viscosity == 0.02);
  rsfd_model *m;
  assert_int_equal(rsfd_reference_create(&m, *ps, &d), RSFD_OK);
  rsfd_sfd_design g = {0, 0, 0};
  assert_int_equal(rsfd_reference_get_design(m, &g), RSFD_OK);
  assert_true(g.clearance == d.clearance && g.cage_stiffness == d.cage_stiffness &&
              g.viscosity == d.viscosity);
  rsfd_model_destroy(m);
}

/* rsfd_model_element_kind gives the kind rsfd_model_get_element_kind does,
 * and 0 where the new call fails. */
static void element_kind(void **state) {
  (void)state;
  rsfd_model *m;
  assert_int_equal(rsfd_reference_create(&m, RSFD_STATE_MISALIGNMENT_RUBBING, NULL), RSFD_OK);
  const int n = rsfd_model_element_count(m);
  assert_true(n == 6);
  for (int i = -1; i <= n; ++i) {
    rsfd_element_kind k = (rsfd_element_kind)0;
    const int rc = rsfd_model_get_element_kind(m, i, &k);
    assert_int_equal(rc, i >= 0 && i < n ? RSFD_OK : RSFD_EINVAL);
    assert_int_equal(rsfd_model_element_kind(m, i), rc == RSFD_OK ? (int)k : 0);
  }
  assert_int_equal(rsfd_model_element_kind(NULL, 0), 0);
  rsfd_model_destroy(m);
}

/* The bare-double getters give bit for bit what the status-returning ones
 * do where those succeed, and NaN for NULL. */
static void bare_double_getters(void **state) {
  (void)state;
  double v = 0;
  rsfd_bearing *b;
  assert_int_equal(rsfd_bearing_create(&b), RSFD_OK);
  assert_int_equal(rsfd_bearing_set(b, RSFD_BEARING_R_INNER, 0.021), RSFD_OK);
  assert_int_equal(rsfd_bearing_get_cage_ratio(b, &v), RSFD_OK);
  assert_true(v == rsfd_bearing_cage_ratio(b));
  assert_int_equal(rsfd_bearing_get_vc_frequency(b, 1234.5, &v), RSFD_OK);
  assert_true(v == rsfd_bearing_vc_frequency(b, 1234.5));
  assert_true(isnan(rsfd_bearing_cage_ratio(NULL)) && isnan(rsfd_bearing_vc_frequency(NULL, 1)));
  rsfd_bearing_destroy(b);

  rsfd_coupling *c;
  assert_int_equal(rsfd_coupling_create(&c), RSFD_OK);
  assert_int_equal(rsfd_coupling_set_tooth_stiffness(c, 3, 3e5), RSFD_OK);
  assert_int_equal(rsfd_coupling_get_deflection_angle(c, &v), RSFD_OK);
  assert_true(v == rsfd_coupling_deflection_angle(c));
  assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_TOOTH_STIFFNESS, DBL_MIN), RSFD_OK);
  assert_true(isinf(rsfd_coupling_deflection_angle(c))); /* the old call, unchanged */
  assert_true(isnan(rsfd_coupling_deflection_angle(NULL)));
  rsfd_coupling_destroy(c);

  rsfd_misalign2x *m;
  assert_int_equal(rsfd_misalign2x_create(&m), RSFD_OK);
  assert_int_equal(rsfd_misalign2x_set(m, RSFD_MISALIGN2X_ANGULAR, 0.01), RSFD_OK);
  assert_int_equal(rsfd_misalign2x_get_radius(m, &v), RSFD_OK);
  assert_true(v == rsfd_misalign2x_radius(m));
  assert_true(isnan(rsfd_misalign2x_radius(NULL)));
  rsfd_misalign2x_destroy(m);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(fault_state_name),
      cmocka_unit_test(old_type_names),
      cmocka_unit_test(element_kind),
      cmocka_unit_test(bare_double_getters),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
