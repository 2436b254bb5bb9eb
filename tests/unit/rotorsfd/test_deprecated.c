/* The names deprecated in 0.2.0 (docs/api-conventions.md, "Deprecated
 * names") still compile, link and agree with the names that replace them.
 * Built with -Wno-deprecated-declarations: using them is the point. */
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

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(fault_state_name),
      cmocka_unit_test(old_type_names),
      cmocka_unit_test(element_kind),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
