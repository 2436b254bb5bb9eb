/* Static equilibrium against hand-derived values: springs under gravity,
 * a centred station's preload, a Hertz contact's closed form, and the
 * reference model's force balance. */
#include <float.h>

#include "rotorsfd/bearing.h"
#include "rotorsfd/model.h"
#include "rotorsfd/reference.h"
#include "rotorsfd/status.h"
#include "test_util.h"

#define G 9.81

/* m on a spring k to ground: y = -m g / k, x = 0. */
static void spring_under_gravity(void **state) {
  (void)state;
  rsfd_model *m;
  assert_int_equal(rsfd_model_create(&m), RSFD_OK);
  assert_int_equal(rsfd_model_set(m, RSFD_MODEL_GRAVITY, G), RSFD_OK);
  assert_int_equal(rsfd_model_add_station(m, 3.0, 0.0, NULL), RSFD_OK);
  assert_int_equal(rsfd_model_add_spring(m, 0, RSFD_GROUND, 2e5, 0.0, NULL), RSFD_OK);
  assert_int_equal(rsfd_model_solve_static(m), RSFD_OK);
  double q[2];
  assert_int_equal(rsfd_model_get_static(m, q, 2), RSFD_OK);
  assert_true(q[0] == 0.0);
  assert_close(q[1], -3.0 * G / 2e5, 1e-12, 0);
  rsfd_model_destroy(m);
}

/* Two masses in series, m1 - k1 - ground, m2 - k2 - m1, plus a constant
 * force on m2: y1 = -(m1 + m2) g / k1 + F/k1, y2 = y1 + (-m2 g + F) / k2. */
static void chain_with_force(void **state) {
  (void)state;
  rsfd_model *m;
  const double m1 = 2, m2 = 5, k1 = 1e6, k2 = 4e5, F = 30;
  assert_int_equal(rsfd_model_create(&m), RSFD_OK);
  rsfd_model_set(m, RSFD_MODEL_GRAVITY, G);
  rsfd_model_add_station(m, m1, 0, NULL);
  rsfd_model_add_station(m, m2, 0, NULL);
  rsfd_model_add_spring(m, 0, RSFD_GROUND, k1, 0, NULL);
  rsfd_model_add_spring(m, 1, 0, k2, 0, NULL);
  assert_int_equal(rsfd_model_add_force(m, 1, 7.0, F), RSFD_OK);
  assert_int_equal(rsfd_model_solve_static(m), RSFD_OK);
  double q[4];
  rsfd_model_get_static(m, q, 4);
  const double y1 = (-(m1 + m2) * G + F) / k1, y2 = y1 + (-m2 * G + F) / k2;
  assert_close(q[1], y1, 1e-12, 0);
  assert_close(q[3], y2, 1e-12, 0);
  assert_close(q[0], 7.0 / k1, 1e-12, 0);
  assert_close(q[2], 7.0 / k1 + 7.0 / k2, 1e-12, 0);
  rsfd_model_destroy(m);
}

/* A centred station carries the whole weight above it as its preload and
 * stays at 0; the station hanging from it sags by m2 g / k. */
static void centred_preload(void **state) {
  (void)state;
  rsfd_model *m;
  rsfd_model_create(&m);
  rsfd_model_set(m, RSFD_MODEL_GRAVITY, G);
  rsfd_model_add_station(m, 1.5, 0, NULL);
  rsfd_model_add_station(m, 4.0, 0, NULL);
  rsfd_model_add_spring(m, 0, RSFD_GROUND, 3e6, 0, NULL);
  rsfd_model_add_spring(m, 1, 0, 1e5, 0, NULL);
  assert_int_equal(rsfd_model_set_centred(m, 0, 1), RSFD_OK);
  assert_int_equal(rsfd_model_solve_static(m), RSFD_OK);
  double q[4], p[2];
  rsfd_model_get_static(m, q, 4);
  assert_true(q[0] == 0 && q[1] == 0);
  assert_close(q[3], -4.0 * G / 1e5, 1e-12, 0);
  assert_int_equal(rsfd_model_get_preload(m, 0, p), RSFD_OK);
  assert_close(p[1], 5.5 * G, 1e-12, 0);
  assert_true(fabs(p[0]) < 1e-12);
  rsfd_model_destroy(m);
}

/* A ring of mass m on a 4-ball bearing (balls at 0, 90, 180, 270 degrees at
 * t = 0) under gravity: only the ball at 270 degrees carries the load,
 * Cb (|y| - gamma)^1.5 = m g, so y = -(gamma + (m g / Cb)^(2/3)); the
 * solve starts inside the clearance, where the Jacobian is singular. */
static void hertz_contact_closed_form(void **state) {
  (void)state;
  rsfd_model *m;
  rsfd_bearing *b;
  rsfd_model_create(&m);
  rsfd_model_set(m, RSFD_MODEL_GRAVITY, G);
  rsfd_model_add_station(m, 20.0, 0, NULL);
  assert_int_equal(rsfd_bearing_create(&b), RSFD_OK);
  rsfd_bearing_set(b, RSFD_BEARING_BALLS, 4);
  int e;
  assert_int_equal(rsfd_model_add_bearing(m, b, 0, RSFD_GROUND, &e), RSFD_OK);
  rsfd_bearing_destroy(b);
  assert_int_equal(rsfd_model_solve_static(m), RSFD_OK);
  double q[2], f[2];
  rsfd_model_get_static(m, q, 2);
  const double delta = pow(20.0 * G / 5e9, 2.0 / 3.0);
  assert_close(q[1], -(3e-6 + delta), 1e-12, 0);
  /* no ball touches in x: any |x| below the clearance is an equilibrium */
  assert_true(fabs(q[0]) < 3e-6);
  /* the bearing's static load on the ring balances its weight */
  assert_int_equal(rsfd_model_get_static_element_force(m, e, f), RSFD_OK);
  assert_close(f[1], 20.0 * G, 1e-10, 0);
  rsfd_model_destroy(m);
}

/* The reference model: the two cage preloads carry the weight of all 35 kg
 * (force balance), the rings sit at the damper centres, and the figures of
 * docs/model.md (180.3 N, 163.1 N, disk 1 sagging 1.77e-5 m) are reproduced. */
static void reference_equilibrium(void **state) {
  (void)state;
  rsfd_model *m;
  assert_int_equal(rsfd_reference_create(&m, RSFD_STATE_MISALIGNMENT_RUBBING, NULL), RSFD_OK);
  assert_int_equal(rsfd_model_solve_static(m), RSFD_OK);
  double p1[2], p2[2], q[20];
  rsfd_model_get_preload(m, 8, p1);
  rsfd_model_get_preload(m, 9, p2);
  assert_close(p1[1] + p2[1], 35.0 * G, 1e-10, 0);
  assert_true(fabs(p1[0] + p2[0]) < 1e-9);
  assert_close(p1[1], 180.3, 5e-4, 0);
  assert_close(p2[1], 163.1, 5e-4, 0);
  rsfd_model_get_static(m, q, 20);
  assert_close(q[3], -1.77e-5, 3e-3, 0);
  assert_true(q[16] == 0 && q[17] == 0 && q[18] == 0 && q[19] == 0);
  /* moment balance about station 0 would need the shaft's geometry; the
   * chain's own balance is exact instead: each bearing's load equals its
   * cage preload minus the ring's weight */
  double fb1[2];
  assert_int_equal(rsfd_model_get_static_element_force(m, rsfd_model_find(m, RSFD_ITEM_ELEMENT,
                                                                          "bearing1"), fb1),
                   RSFD_OK);
  assert_close(fb1[1], p1[1] - G, 1e-9, 0);
  rsfd_model_destroy(m);
}

/* Light loads on bearings with clearance (found by review: the decrease of
 * |R| then lies in a band narrower than a factor of 2 of the step, and with
 * one ball touching the Jacobian is nearly singular sideways). A ring of
 * 0.1 .. 40 kg on the default 7-ball bearing, and the reference model at a
 * tenth and a twentieth of gravity, all reach equilibrium: the bearing
 * carries the weight, the cages carry all 35 kg. */
static void light_loads_converge(void **state) {
  (void)state;
  for (double mass = 0.1; mass < 40; mass *= 1.7) {
    rsfd_model *m;
    rsfd_bearing *b;
    int e;
    rsfd_model_create(&m);
    rsfd_model_set(m, RSFD_MODEL_GRAVITY, G);
    rsfd_model_add_station(m, mass, 0, NULL);
    rsfd_bearing_create(&b);
    rsfd_model_add_bearing(m, b, 0, RSFD_GROUND, &e);
    rsfd_bearing_destroy(b);
    if (rsfd_model_solve_static(m) != RSFD_OK)
      fail_msg("mass %g: %s", mass, rsfd_model_errmsg(m));
    double f[2];
    rsfd_model_get_static_element_force(m, e, f);
    assert_close(f[1], mass * G, 1e-10, 0);
    assert_true(fabs(f[0]) < 1e-10 * mass * G);
    rsfd_model_destroy(m);
  }
  const double gs[2] = {0.05 * G, 0.1 * G};
  for (int i = 0; i < 2; ++i) {
    rsfd_model *m;
    rsfd_reference_create(&m, RSFD_STATE_NORMAL, NULL);
    rsfd_model_set(m, RSFD_MODEL_GRAVITY, gs[i]);
    if (rsfd_model_solve_static(m) != RSFD_OK)
      fail_msg("reference at g = %g: %s", gs[i], rsfd_model_errmsg(m));
    double p1[2], p2[2];
    rsfd_model_get_preload(m, 8, p1);
    rsfd_model_get_preload(m, 9, p2);
    assert_close(p1[1] + p2[1], 35.0 * gs[i], 1e-10, 0);
    rsfd_model_destroy(m);
  }
}

/* A non-finite load is named, not mistaken for a singular problem. */
static int nan_force(void *ud, double t, double angle, int n, const double *x, const double *v,
                     double *f) {
  (void)ud, (void)t, (void)angle, (void)n, (void)x, (void)v;
  f[1] = NAN;
  return 0;
}

static void nonfinite_load_named(void **state) {
  (void)state;
  rsfd_model *m;
  rsfd_model_create(&m);
  rsfd_model_add_station(m, 1.0, 0.0, NULL);
  rsfd_model_add_spring(m, 0, RSFD_GROUND, 1e6, 0, NULL);
  const int st[1] = {0};
  int e;
  rsfd_model_add_user_force(m, st, 1, nan_force, NULL, &e);
  assert_int_equal(rsfd_model_solve_static(m), RSFD_ENONFINITE);
  assert_contains(rsfd_model_errmsg(m), "element 0");
  rsfd_model_destroy(m);
  /* and an empty model is at rest at once */
  rsfd_model_create(&m);
  assert_int_equal(rsfd_model_solve_static(m), RSFD_OK);
  rsfd_model_destroy(m);
}

/* A free mass under gravity has no equilibrium: RSFD_ESINGULAR, with a
 * message, and the stored solution untouched. */
static void free_body_is_singular(void **state) {
  (void)state;
  rsfd_model *m;
  rsfd_model_create(&m);
  rsfd_model_set(m, RSFD_MODEL_GRAVITY, G);
  rsfd_model_add_station(m, 1.0, 10.0, NULL);
  assert_int_equal(rsfd_model_solve_static(m), RSFD_ESINGULAR);
  assert_contains(rsfd_model_errmsg(m), "singular");
  double q[2];
  rsfd_model_get_static(m, q, 2);
  assert_true(q[0] == 0 && q[1] == 0);
  /* without load the same model is at rest at 0 */
  rsfd_model_set(m, RSFD_MODEL_GRAVITY, 0);
  assert_int_equal(rsfd_model_solve_static(m), RSFD_OK);
  rsfd_model_destroy(m);
}

/* A user element that turns NaN mid-solve (finite at the start, NaN once
 * the shaft sags 1 um, short of the 9.8 um the spring would give) is named as
 * the element that returned a non-finite value, not taken for a singular
 * problem at the station it acts on. */
static int nan_below(void *ud, double t, double angle, int n, const double *x, const double *v,
                     double *f) {
  (void)ud, (void)t, (void)angle, (void)n, (void)v;
  f[0] = 0;
  f[1] = x[1] < -1e-6 ? NAN : 0.0;
  return 0;
}

static void nonfinite_mid_solve_named(void **state) {
  (void)state;
  rsfd_model *m;
  rsfd_model_create(&m);
  rsfd_model_set(m, RSFD_MODEL_GRAVITY, G);
  rsfd_model_add_station(m, 1.0, 0.0, NULL);
  rsfd_model_set_name(m, RSFD_ITEM_STATION, 0, "Ms1");
  rsfd_model_add_spring(m, 0, RSFD_GROUND, 1e6, 0, NULL);
  const int st[1] = {0};
  int e;
  rsfd_model_add_user_force(m, st, 1, nan_below, NULL, &e);
  rsfd_model_set_name(m, RSFD_ITEM_ELEMENT, e, "probe");
  const int rc = rsfd_model_solve_static(m);
  if (rc != RSFD_ENONFINITE) fail_msg("status %d: %s", rc, rsfd_model_errmsg(m));
  assert_contains(rsfd_model_errmsg(m), "element 0 \"probe\"");
  assert_contains(rsfd_model_errmsg(m), "non-finite");
  if (strstr(rsfd_model_errmsg(m), "singular")) fail_msg("%s", rsfd_model_errmsg(m));
  double q[2];
  rsfd_model_get_static(m, q, 2);
  assert_true(q[0] == 0 && q[1] == 0); /* the stored solution untouched */
  rsfd_model_destroy(m);
}

/* The reference rotor's supports without its shaft springs: stations Ms1
 * and Ms6 on ball bearings (clearance 3e-6 m, and c2 at bearing 2) whose
 * outer rings are held centred on their cage springs, and the disks and shaft
 * stations between them tied to nothing. Whatever the clearances, the disk hangs under gravity with
 * no equilibrium: a free rigid mode under load, named at the disk and found
 * before any Newton iteration (at c2 = 6e-6 the iteration, its Jacobian
 * singular at every step, used to creep on for its 200 iterations and report
 * "did not converge"). */
static void free_mode_behind_clearance(void **state) {
  (void)state;
  const double c2[3] = {3e-6, 6e-6, 2e-5};
  for (int i = 0; i < 3; ++i) {
    rsfd_model *m;
    rsfd_bearing *b;
    rsfd_model_create(&m);
    rsfd_model_set(m, RSFD_MODEL_GRAVITY, G);
    /* the reference's stations, in its order: Ms1 Md1 Ms2..Ms5 Md2 Ms6 Mo1 Mo2 */
    const double mass[10] = {1, 15, 1, 1, 1, 1, 12, 1, 1, 1};
    for (int k = 0; k < 10; ++k) rsfd_model_add_station(m, mass[k], 0.0, NULL);
    rsfd_model_set_name(m, RSFD_ITEM_STATION, 1, "Md1");
    rsfd_model_add_spring(m, 8, RSFD_GROUND, 3e6, 0, NULL);
    rsfd_model_add_spring(m, 9, RSFD_GROUND, 3e6, 0, NULL);
    rsfd_model_set_centred(m, 8, 1); /* the outer rings held centred (the cage preload) */
    rsfd_model_set_centred(m, 9, 1);
    assert_int_equal(rsfd_bearing_create(&b), RSFD_OK);
    assert_int_equal(rsfd_bearing_set(b, RSFD_BEARING_CLEARANCE, 3e-6), RSFD_OK);
    rsfd_model_add_bearing(m, b, 0, 8, NULL);
    assert_int_equal(rsfd_bearing_set(b, RSFD_BEARING_CLEARANCE, c2[i]), RSFD_OK);
    rsfd_model_add_bearing(m, b, 7, 9, NULL);
    rsfd_bearing_destroy(b);
    const int rc = rsfd_model_solve_static(m);
    if (rc != RSFD_ESINGULAR) fail_msg("c2 = %g: status %d: %s", c2[i], rc, rsfd_model_errmsg(m));
    assert_contains(rsfd_model_errmsg(m), "free rigid mode under load");
    assert_contains(rsfd_model_errmsg(m), "station 1 \"Md1\"");
    /* the disk on its shaft springs: an equilibrium with both bearings in contact */
    for (int k = 0; k < 7; ++k) rsfd_model_add_spring(m, k, k + 1, 2.5e7, 0, NULL);
    if (rsfd_model_solve_static(m) != RSFD_OK)
      fail_msg("c2 = %g with springs: %s", c2[i], rsfd_model_errmsg(m));
    rsfd_model_destroy(m);
  }
}

/* Argument errors of the static calls. */
static void static_arguments(void **state) {
  (void)state;
  rsfd_model *m;
  double q[2], f[2];
  rsfd_model_create(&m);
  assert_int_equal(rsfd_model_solve_static(NULL), RSFD_EINVAL);
  rsfd_model_add_station(m, 1.0, 0.0, NULL);
  assert_int_equal(rsfd_model_get_static(m, q, 4), RSFD_EINVAL);
  assert_int_equal(rsfd_model_get_preload(m, 1, f), RSFD_EINVAL);
  assert_int_equal(rsfd_model_get_static_element_force(m, 0, f), RSFD_EINVAL);
  rsfd_model_destroy(m);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(spring_under_gravity),      cmocka_unit_test(chain_with_force),
      cmocka_unit_test(centred_preload),           cmocka_unit_test(hertz_contact_closed_form),
      cmocka_unit_test(reference_equilibrium),     cmocka_unit_test(free_body_is_singular),
      cmocka_unit_test(static_arguments),   cmocka_unit_test(light_loads_converge),
      cmocka_unit_test(nonfinite_load_named),
      cmocka_unit_test(nonfinite_mid_solve_named),
      cmocka_unit_test(free_mode_behind_clearance),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
