/* API conventions shared by every handle: versions, status strings,
 * create/destroy/clone, NULL safety, bounds. */
#include "rotorsfd/rotorsfd.h"
#include "rotorsfd/sfdopt/sfdopt.h"
#include "test_util.h"

static void versions_match(void **state) {
  (void)state;
  assert_int_equal(rsfd_version_number(), RSFD_VERSION_NUMBER);
  assert_string_equal(rsfd_version_string(), RSFD_VERSION_STRING);
  assert_int_equal(sfdopt_version_number(), SFDOPT_VERSION_NUMBER);
  assert_string_equal(sfdopt_version_string(), SFDOPT_VERSION_STRING);
  char buf[32];
  snprintf(buf, sizeof buf, "%d.%d.%d", RSFD_VERSION_MAJOR, RSFD_VERSION_MINOR,
           RSFD_VERSION_PATCH);
  assert_string_equal(buf, RSFD_VERSION_STRING);
}

static void status_strings(void **state) {
  (void)state;
  const int codes[] = {RSFD_OK, RSFD_EINVAL, RSFD_ENOMEM, RSFD_ENONFINITE, RSFD_ETOUCH,
                       RSFD_ERANGE};
  for (int i = 0; i < 6; ++i) {
    assert_non_null(rsfd_strerror(codes[i]));
    assert_string_not_equal(rsfd_strerror(codes[i]), "unknown status");
    for (int j = 0; j < i; ++j)
      assert_string_not_equal(rsfd_strerror(codes[i]), rsfd_strerror(codes[j]));
  }
  assert_string_equal(rsfd_strerror(-999), "unknown status");
  assert_string_equal(sfdopt_strerror(-999), "unknown status");
  for (int c = SFDOPT_OK; c >= SFDOPT_EINFEASIBLE; --c)
    assert_string_not_equal(sfdopt_strerror(c), "unknown status");
}

static void destroy_null_is_noop(void **state) {
  (void)state;
  rsfd_bearing_destroy(NULL);
  rsfd_sfd_destroy(NULL);
  rsfd_coupling_destroy(NULL);
  rsfd_misalign2x_destroy(NULL);
  rsfd_rub_destroy(NULL);
  assert_int_equal(rsfd_bearing_create(NULL), RSFD_EINVAL);
  assert_int_equal(rsfd_sfd_create(NULL), RSFD_EINVAL);
  assert_int_equal(rsfd_coupling_create(NULL), RSFD_EINVAL);
  assert_int_equal(rsfd_misalign2x_create(NULL), RSFD_EINVAL);
  assert_int_equal(rsfd_rub_create(NULL), RSFD_EINVAL);
  double f[2];
  assert_int_equal(rsfd_bearing_force(NULL, 0, 0, 0, f), RSFD_EINVAL);
  assert_int_equal(rsfd_sfd_force(NULL, 0, 0, 0, 0, f), RSFD_EINVAL);
  assert_int_equal(rsfd_rub_force(NULL, 0, 0, f), RSFD_EINVAL);
  assert_int_equal(rsfd_rub_set(NULL, RSFD_RUB_GAP, 1), RSFD_EINVAL);
  assert_string_equal(rsfd_rub_errmsg(NULL), "");
  double v = 0;
  assert_int_equal(rsfd_bearing_get_cage_ratio(NULL, &v), RSFD_EINVAL);
  assert_int_equal(rsfd_bearing_get_vc_frequency(NULL, 1.0, &v), RSFD_EINVAL);
  assert_int_equal(rsfd_coupling_get_deflection_angle(NULL, &v), RSFD_EINVAL);
  assert_int_equal(rsfd_misalign2x_get_radius(NULL, &v), RSFD_EINVAL);
  assert_true(v == 0);
}

/* A clone is independent of its original, and a fresh handle has no message. */
static void clone_is_independent(void **state) {
  (void)state;
  rsfd_bearing *a, *b;
  assert_int_equal(rsfd_bearing_create(&a), RSFD_OK);
  assert_string_equal(rsfd_bearing_errmsg(a), "");
  assert_int_equal(rsfd_bearing_clone(a, &b), RSFD_OK);
  assert_int_equal(rsfd_bearing_set(b, RSFD_BEARING_BALLS, 9), RSFD_OK);
  double na, nb;
  rsfd_bearing_get(a, RSFD_BEARING_BALLS, &na);
  rsfd_bearing_get(b, RSFD_BEARING_BALLS, &nb);
  assert_true(na == 7 && nb == 9);
  rsfd_bearing_destroy(a);
  rsfd_bearing_destroy(b);
  rsfd_rub *r, *r2;
  rsfd_rub_create(&r);
  assert_int_equal(rsfd_rub_clone(r, &r2), RSFD_OK);
  rsfd_rub_set(r2, RSFD_RUB_GAP, 2e-5);
  double g;
  rsfd_rub_get(r, RSFD_RUB_GAP, &g);
  assert_true(g == 1e-5);
  rsfd_rub_destroy(r);
  rsfd_rub_destroy(r2);
}

/* Every parameter's default lies inside its own bounds, and unknown ids are
 * rejected by get and bounds alike. */
#define CHECK_DEFAULTS(type, first, last)                                  \
  do {                                                                     \
    rsfd_##type *h;                                                        \
    assert_int_equal(rsfd_##type##_create(&h), RSFD_OK);                   \
    for (int p = first; p <= last; ++p) {                                  \
      double v, lo, hi;                                                    \
      assert_int_equal(rsfd_##type##_get(h, p, &v), RSFD_OK);              \
      assert_int_equal(rsfd_##type##_param_bounds(p, &lo, &hi), RSFD_OK);  \
      assert_true(lo <= v && v <= hi);                                     \
      assert_int_equal(rsfd_##type##_set(h, p, v), RSFD_OK);               \
    }                                                                      \
    double v;                                                              \
    assert_int_equal(rsfd_##type##_get(h, last + 1, &v), RSFD_EINVAL);     \
    assert_int_equal(rsfd_##type##_get(h, 0, &v), RSFD_EINVAL);            \
    assert_int_equal(rsfd_##type##_param_bounds(last + 1, &v, &v), RSFD_EINVAL); \
    rsfd_##type##_destroy(h);                                              \
  } while (0)

static void defaults_within_bounds(void **state) {
  (void)state;
  CHECK_DEFAULTS(bearing, RSFD_BEARING_BALLS, RSFD_BEARING_R_OUTER);
  CHECK_DEFAULTS(sfd, RSFD_SFD_RADIUS, RSFD_SFD_FILM);
  CHECK_DEFAULTS(coupling, RSFD_COUPLING_TEETH, RSFD_COUPLING_SLEEVE_PHASE_FROM_OFFSET);
  CHECK_DEFAULTS(misalign2x, RSFD_MISALIGN2X_MASS, RSFD_MISALIGN2X_LENGTH);
  CHECK_DEFAULTS(rub, RSFD_RUB_STIFFNESS, RSFD_RUB_FRICTION);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(versions_match),       cmocka_unit_test(status_strings),
      cmocka_unit_test(destroy_null_is_noop), cmocka_unit_test(clone_is_independent),
      cmocka_unit_test(defaults_within_bounds),
  };
  return cmocka_run_group_tests_name("api", tests, NULL, NULL);
}
