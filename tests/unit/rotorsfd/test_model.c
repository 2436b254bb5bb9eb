/* The rotor model builder (model.h): parameters, stations, springs,
 * unbalances, constant forces, force elements, names, clone, argument
 * checking of the static-solve getters, and growth past the initial
 * capacities. Expected values are the ones the caller stored (round trips),
 * the defaults and rules documented in model.h, or hand-derived static
 * deflections (F / k). */
#include <float.h>

#include "rotorsfd/model.h"
#include "rotorsfd/status.h"
#include "test_util.h"

#define G 9.81

static int setup(void **state) {
  rsfd_model *m = NULL;
  assert_int_equal(rsfd_model_create(&m), RSFD_OK);
  assert_non_null(m);
  *state = m;
  return 0;
}
static int teardown(void **state) {
  rsfd_model_destroy(*state);
  return 0;
}

/* n stations of mass 1 kg, no damping. */
static void add_stations(rsfd_model *m, int n) {
  for (int i = 0; i < n; ++i) assert_int_equal(rsfd_model_add_station(m, 1.0, 0.0, NULL), RSFD_OK);
}

/* ---- create / destroy / parameters --------------------------------------- */

/* create gives an empty model; NULL out is rejected; destroy(NULL) is a
 * no-op (model.h: every handle's destroy accepts NULL). */
static void create_destroy(void **state) {
  (void)state;
  rsfd_model *m = NULL;
  assert_int_equal(rsfd_model_create(NULL), RSFD_EINVAL);
  assert_int_equal(rsfd_model_create(&m), RSFD_OK);
  assert_non_null(m);
  assert_int_equal(rsfd_model_station_count(m), 0);
  assert_int_equal(rsfd_model_spring_count(m), 0);
  assert_int_equal(rsfd_model_unbalance_count(m), 0);
  assert_int_equal(rsfd_model_element_count(m), 0);
  assert_string_equal(rsfd_model_errmsg(m), "");
  /* the counts of a NULL model are 0, its message "" */
  assert_int_equal(rsfd_model_station_count(NULL), 0);
  assert_int_equal(rsfd_model_element_count(NULL), 0);
  assert_string_equal(rsfd_model_errmsg(NULL), "");
  rsfd_model_destroy(m);
  rsfd_model_destroy(NULL);
}

/* The defaults of model.h's parameter list: speed 1000 rad/s, gravity 0,
 * response station 0, response direction 1 (y). */
static void parameter_defaults(void **state) {
  rsfd_model *m = *state;
  double v = -1;
  assert_int_equal(rsfd_model_get(m, RSFD_MODEL_SPEED, &v), RSFD_OK);
  assert_true(v == 1000.0);
  assert_int_equal(rsfd_model_get(m, RSFD_MODEL_GRAVITY, &v), RSFD_OK);
  assert_true(v == 0.0);
  assert_int_equal(rsfd_model_get(m, RSFD_MODEL_RESPONSE_STATION, &v), RSFD_OK);
  assert_true(v == 0.0);
  assert_int_equal(rsfd_model_get(m, RSFD_MODEL_RESPONSE_DIRECTION, &v), RSFD_OK);
  assert_true(v == 1.0);
  /* set/get round trip of valid values */
  assert_int_equal(rsfd_model_set(m, RSFD_MODEL_SPEED, 523.5), RSFD_OK);
  assert_int_equal(rsfd_model_set(m, RSFD_MODEL_GRAVITY, G), RSFD_OK);
  assert_int_equal(rsfd_model_set(m, RSFD_MODEL_RESPONSE_STATION, 7), RSFD_OK);
  assert_int_equal(rsfd_model_set(m, RSFD_MODEL_RESPONSE_DIRECTION, 0), RSFD_OK);
  rsfd_model_get(m, RSFD_MODEL_SPEED, &v);
  assert_true(v == 523.5);
  rsfd_model_get(m, RSFD_MODEL_GRAVITY, &v);
  assert_true(v == G);
  rsfd_model_get(m, RSFD_MODEL_RESPONSE_STATION, &v);
  assert_true(v == 7);
  rsfd_model_get(m, RSFD_MODEL_RESPONSE_DIRECTION, &v);
  assert_true(v == 0);
  /* argument errors of get */
  assert_int_equal(rsfd_model_get(m, RSFD_MODEL_SPEED, NULL), RSFD_EINVAL);
  assert_int_equal(rsfd_model_get(NULL, RSFD_MODEL_SPEED, &v), RSFD_EINVAL);
  assert_int_equal(rsfd_model_get(m, (rsfd_model_param)0, &v), RSFD_EINVAL);
  assert_int_equal(rsfd_model_get(m, (rsfd_model_param)5, &v), RSFD_EINVAL);
  assert_int_equal(rsfd_model_set(NULL, RSFD_MODEL_SPEED, 1.0), RSFD_EINVAL);
}

/* Bounds as model.h states them: speed > 0 (the smallest normal double, the
 * library's convention for strictly positive parameters, up to the largest
 * finite double), gravity >= 0, response station an integer >= 0, direction
 * in {0, 1}; the bounds themselves are accepted. Unknown ids have none. */
static void parameter_bounds(void **state) {
  rsfd_model *m = *state;
  double lo = -7, hi = -7;
  assert_int_equal(rsfd_model_param_bounds(RSFD_MODEL_SPEED, &lo, &hi), RSFD_OK);
  assert_true(lo == DBL_MIN && hi == DBL_MAX);
  assert_int_equal(rsfd_model_set(m, RSFD_MODEL_SPEED, lo), RSFD_OK);
  assert_int_equal(rsfd_model_set(m, RSFD_MODEL_SPEED, hi), RSFD_OK);
  assert_int_equal(rsfd_model_param_bounds(RSFD_MODEL_GRAVITY, &lo, &hi), RSFD_OK);
  assert_true(lo == 0.0 && hi == DBL_MAX);
  assert_int_equal(rsfd_model_set(m, RSFD_MODEL_GRAVITY, 0.0), RSFD_OK);
  assert_int_equal(rsfd_model_param_bounds(RSFD_MODEL_RESPONSE_STATION, &lo, &hi), RSFD_OK);
  assert_true(lo == 0.0 && hi >= 1e6);
  assert_int_equal(rsfd_model_set(m, RSFD_MODEL_RESPONSE_STATION, hi), RSFD_OK);
  assert_int_equal(rsfd_model_param_bounds(RSFD_MODEL_RESPONSE_DIRECTION, &lo, &hi), RSFD_OK);
  assert_true(lo == 0.0 && hi == 1.0);
  assert_int_equal(rsfd_model_param_bounds((rsfd_model_param)0, &lo, &hi), RSFD_EINVAL);
  assert_int_equal(rsfd_model_param_bounds((rsfd_model_param)99, &lo, &hi), RSFD_EINVAL);
}

/* Every rejected value returns RSFD_EINVAL, leaves the parameter at its
 * previous value and names the parameter in the message. */
static void parameter_rejects(void **state) {
  rsfd_model *m = *state;
  const struct {
    rsfd_model_param p;
    const char *name;
    double bad;
  } C[] = {
      {RSFD_MODEL_SPEED, "RSFD_MODEL_SPEED", 0.0},
      {RSFD_MODEL_SPEED, "RSFD_MODEL_SPEED", -5.0},
      {RSFD_MODEL_SPEED, "RSFD_MODEL_SPEED", NAN},
      {RSFD_MODEL_SPEED, "RSFD_MODEL_SPEED", INFINITY},
      {RSFD_MODEL_GRAVITY, "RSFD_MODEL_GRAVITY", -9.81},
      {RSFD_MODEL_GRAVITY, "RSFD_MODEL_GRAVITY", NAN},
      {RSFD_MODEL_GRAVITY, "RSFD_MODEL_GRAVITY", INFINITY},
      {RSFD_MODEL_RESPONSE_STATION, "RSFD_MODEL_RESPONSE_STATION", -1.0},
      {RSFD_MODEL_RESPONSE_STATION, "RSFD_MODEL_RESPONSE_STATION", 2.5},
      {RSFD_MODEL_RESPONSE_STATION, "RSFD_MODEL_RESPONSE_STATION", NAN},
      {RSFD_MODEL_RESPONSE_DIRECTION, "RSFD_MODEL_RESPONSE_DIRECTION", 2.0},
      {RSFD_MODEL_RESPONSE_DIRECTION, "RSFD_MODEL_RESPONSE_DIRECTION", 0.5},
      {RSFD_MODEL_RESPONSE_DIRECTION, "RSFD_MODEL_RESPONSE_DIRECTION", -1.0},
      {RSFD_MODEL_RESPONSE_DIRECTION, "RSFD_MODEL_RESPONSE_DIRECTION", NAN},
  };
  for (size_t i = 0; i < sizeof C / sizeof C[0]; ++i) {
    double before, after;
    assert_int_equal(rsfd_model_get(m, C[i].p, &before), RSFD_OK);
    assert_int_equal(rsfd_model_set(m, C[i].p, C[i].bad), RSFD_EINVAL);
    assert_contains(rsfd_model_errmsg(m), C[i].name);
    assert_int_equal(rsfd_model_get(m, C[i].p, &after), RSFD_OK);
    assert_true(after == before);
  }
  /* an unknown id: rejected, the message names the id */
  assert_int_equal(rsfd_model_set(m, (rsfd_model_param)99, 1.0), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "99");
  assert_int_equal(rsfd_model_set(m, (rsfd_model_param)0, 1.0), RSFD_EINVAL);
}

/* ---- stations ------------------------------------------------------------- */

/* Stations get consecutive indices from 0 and keep mass and damping. */
static void stations_add_get_set(void **state) {
  rsfd_model *m = *state;
  int idx = -5;
  assert_int_equal(rsfd_model_add_station(m, 2.5, 10.0, &idx), RSFD_OK);
  assert_int_equal(idx, 0);
  assert_int_equal(rsfd_model_add_station(m, 4.0, 0.0, &idx), RSFD_OK);
  assert_int_equal(idx, 1);
  assert_int_equal(rsfd_model_add_station(m, 1e-3, 3.0, NULL), RSFD_OK);
  assert_int_equal(rsfd_model_station_count(m), 3);
  double mass = 0, damp = 0;
  assert_int_equal(rsfd_model_get_station(m, 0, &mass, &damp), RSFD_OK);
  assert_true(mass == 2.5 && damp == 10.0);
  assert_int_equal(rsfd_model_get_station(m, 2, &mass, &damp), RSFD_OK);
  assert_true(mass == 1e-3 && damp == 3.0);
  /* either output may be NULL */
  assert_int_equal(rsfd_model_get_station(m, 1, &mass, NULL), RSFD_OK);
  assert_true(mass == 4.0);
  assert_int_equal(rsfd_model_get_station(m, 1, NULL, &damp), RSFD_OK);
  assert_true(damp == 0.0);
  assert_int_equal(rsfd_model_set_station(m, 1, 7.0, 0.25), RSFD_OK);
  assert_int_equal(rsfd_model_get_station(m, 1, &mass, &damp), RSFD_OK);
  assert_true(mass == 7.0 && damp == 0.25);
  /* bad index */
  assert_int_equal(rsfd_model_get_station(m, 3, &mass, &damp), RSFD_EINVAL);
  assert_int_equal(rsfd_model_get_station(m, -1, &mass, &damp), RSFD_EINVAL);
  assert_int_equal(rsfd_model_get_station(m, RSFD_GROUND, &mass, &damp), RSFD_EINVAL);
  assert_int_equal(rsfd_model_get_station(NULL, 0, &mass, &damp), RSFD_EINVAL);
  assert_int_equal(rsfd_model_set_station(m, 3, 1.0, 0.0), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "station");
  assert_int_equal(rsfd_model_set_station(m, -1, 1.0, 0.0), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "station");
  assert_int_equal(rsfd_model_add_station(NULL, 1.0, 0.0, NULL), RSFD_EINVAL);
}

/* mass must be finite and > 0, damping finite and >= 0 (model.h); a
 * rejected add adds nothing, a rejected set changes nothing, and the
 * message names the argument. */
static void stations_rejects(void **state) {
  rsfd_model *m = *state;
  assert_int_equal(rsfd_model_add_station(m, 1.0, 2.0, NULL), RSFD_OK);
  const double bad_mass[] = {0.0, -1.0, NAN, INFINITY, -INFINITY};
  for (int i = 0; i < 5; ++i) {
    int idx = 42;
    assert_int_equal(rsfd_model_add_station(m, bad_mass[i], 0.0, &idx), RSFD_EINVAL);
    assert_contains(rsfd_model_errmsg(m), "mass");
    assert_int_equal(idx, 42);
    assert_int_equal(rsfd_model_set_station(m, 0, bad_mass[i], 0.0), RSFD_EINVAL);
    assert_contains(rsfd_model_errmsg(m), "mass");
  }
  const double bad_damp[] = {-1e-9, -3.0, NAN, INFINITY};
  for (int i = 0; i < 4; ++i) {
    assert_int_equal(rsfd_model_add_station(m, 1.0, bad_damp[i], NULL), RSFD_EINVAL);
    assert_contains(rsfd_model_errmsg(m), "damping");
    assert_int_equal(rsfd_model_set_station(m, 0, 1.0, bad_damp[i]), RSFD_EINVAL);
    assert_contains(rsfd_model_errmsg(m), "damping");
  }
  assert_int_equal(rsfd_model_station_count(m), 1);
  double mass, damp;
  rsfd_model_get_station(m, 0, &mass, &damp);
  assert_true(mass == 1.0 && damp == 2.0);
}

/* Stations are not centred when added; the flag round-trips; a bad index
 * is rejected with a message naming "station". */
static void stations_centred(void **state) {
  rsfd_model *m = *state;
  add_stations(m, 2);
  int c = -1;
  assert_int_equal(rsfd_model_get_centred(m, 0, &c), RSFD_OK);
  assert_int_equal(c, 0);
  assert_int_equal(rsfd_model_set_centred(m, 1, 1), RSFD_OK);
  assert_int_equal(rsfd_model_get_centred(m, 1, &c), RSFD_OK);
  assert_int_equal(c, 1);
  assert_int_equal(rsfd_model_get_centred(m, 0, &c), RSFD_OK);
  assert_int_equal(c, 0);
  assert_int_equal(rsfd_model_set_centred(m, 0, 5), RSFD_OK); /* any non-zero: on */
  assert_int_equal(rsfd_model_get_centred(m, 0, &c), RSFD_OK);
  assert_true(c != 0);
  assert_int_equal(rsfd_model_set_centred(m, 1, 0), RSFD_OK);
  assert_int_equal(rsfd_model_get_centred(m, 1, &c), RSFD_OK);
  assert_int_equal(c, 0);
  assert_int_equal(rsfd_model_set_centred(m, 2, 1), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "station");
  assert_int_equal(rsfd_model_set_centred(m, RSFD_GROUND, 1), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "station");
  assert_int_equal(rsfd_model_get_centred(m, 2, &c), RSFD_EINVAL);
  assert_int_equal(rsfd_model_get_centred(m, -1, &c), RSFD_EINVAL);
  assert_int_equal(rsfd_model_get_centred(m, 0, NULL), RSFD_EINVAL);
  assert_int_equal(rsfd_model_set_centred(NULL, 0, 1), RSFD_EINVAL);
}

/* ---- springs ---------------------------------------------------------------- */

/* Springs between stations and to RSFD_GROUND keep their ends, stiffness and
 * damping; indices count from 0. */
static void springs_add_get_set(void **state) {
  rsfd_model *m = *state;
  add_stations(m, 3);
  int idx = -1, a = -9, b = -9;
  double k = 0, c = 0;
  assert_int_equal(rsfd_model_add_spring(m, 0, 1, 1e6, 5.0, &idx), RSFD_OK);
  assert_int_equal(idx, 0);
  assert_int_equal(rsfd_model_add_spring(m, 2, RSFD_GROUND, 3e5, 0.0, &idx), RSFD_OK);
  assert_int_equal(idx, 1);
  assert_int_equal(rsfd_model_add_spring(m, 2, 1, 0.0, 0.0, NULL), RSFD_OK); /* k = 0 allowed */
  assert_int_equal(rsfd_model_spring_count(m), 3);
  assert_int_equal(rsfd_model_get_spring(m, 0, &a, &b, &k, &c), RSFD_OK);
  assert_true(a == 0 && b == 1 && k == 1e6 && c == 5.0);
  assert_int_equal(rsfd_model_get_spring(m, 1, &a, &b, &k, &c), RSFD_OK);
  assert_true(a == 2 && b == RSFD_GROUND && k == 3e5 && c == 0.0);
  assert_int_equal(rsfd_model_get_spring(m, 2, &a, &b, NULL, NULL), RSFD_OK);
  assert_true(a == 2 && b == 1);
  assert_int_equal(rsfd_model_set_spring(m, 1, 7e5, 2.0), RSFD_OK);
  assert_int_equal(rsfd_model_get_spring(m, 1, &a, &b, &k, &c), RSFD_OK);
  assert_true(a == 2 && b == RSFD_GROUND && k == 7e5 && c == 2.0);
  assert_int_equal(rsfd_model_get_spring(m, 3, &a, &b, &k, &c), RSFD_EINVAL);
  assert_int_equal(rsfd_model_get_spring(m, -1, &a, &b, &k, &c), RSFD_EINVAL);
  assert_int_equal(rsfd_model_get_spring(NULL, 0, &a, &b, &k, &c), RSFD_EINVAL);
  assert_int_equal(rsfd_model_set_spring(m, 3, 1.0, 0.0), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "spring");
  assert_int_equal(rsfd_model_spring_count(NULL), 0);
}

/* a == b, a station that does not exist (either end; a may not be ground),
 * negative or non-finite stiffness or damping: RSFD_EINVAL, nothing added
 * or changed, the message naming the argument. */
static void springs_rejects(void **state) {
  rsfd_model *m = *state;
  add_stations(m, 2);
  assert_int_equal(rsfd_model_add_spring(m, 0, 1, 1e6, 1.0, NULL), RSFD_OK);
  int idx = 77;
  assert_int_equal(rsfd_model_add_spring(m, 1, 1, 1e6, 0.0, &idx), RSFD_EINVAL);
  assert_int_equal(idx, 77);
  assert_int_equal(rsfd_model_add_spring(m, 2, 0, 1e6, 0.0, NULL), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "a = 2");
  assert_int_equal(rsfd_model_add_spring(m, RSFD_GROUND, 0, 1e6, 0.0, NULL), RSFD_EINVAL);
  assert_int_equal(rsfd_model_add_spring(m, 0, 2, 1e6, 0.0, NULL), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "b = 2");
  assert_int_equal(rsfd_model_add_spring(m, 0, -2, 1e6, 0.0, NULL), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "b = -2");
  assert_int_equal(rsfd_model_add_spring(m, 0, 1, -1.0, 0.0, NULL), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "stiffness");
  assert_int_equal(rsfd_model_add_spring(m, 0, 1, NAN, 0.0, NULL), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "stiffness");
  assert_int_equal(rsfd_model_add_spring(m, 0, 1, INFINITY, 0.0, NULL), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "stiffness");
  assert_int_equal(rsfd_model_add_spring(m, 0, 1, 1.0, -1.0, NULL), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "damping");
  assert_int_equal(rsfd_model_add_spring(NULL, 0, 1, 1.0, 0.0, NULL), RSFD_EINVAL);
  assert_int_equal(rsfd_model_spring_count(m), 1);
  assert_int_equal(rsfd_model_set_spring(m, 0, -1.0, 0.0), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "stiffness");
  assert_int_equal(rsfd_model_set_spring(m, 0, 1.0, NAN), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "damping");
  double k, c;
  rsfd_model_get_spring(m, 0, NULL, NULL, &k, &c);
  assert_true(k == 1e6 && c == 1.0);
}

/* ---- unbalances and constant forces ---------------------------------------- */

/* Unbalances keep station, mass, eccentricity and phase; set changes the
 * three values; invalid values and indices are rejected, changing nothing. */
static void unbalances(void **state) {
  rsfd_model *m = *state;
  add_stations(m, 3);
  int idx = -1, st = -1;
  double mass, ecc, ph;
  assert_int_equal(rsfd_model_add_unbalance(m, 1, 15.0, 1e-5, 0.3, &idx), RSFD_OK);
  assert_int_equal(idx, 0);
  assert_int_equal(rsfd_model_add_unbalance(m, 2, 12.0, 5e-6, -1.0, &idx), RSFD_OK);
  assert_int_equal(idx, 1);
  assert_int_equal(rsfd_model_unbalance_count(m), 2);
  assert_int_equal(rsfd_model_get_unbalance(m, 0, &st, &mass, &ecc, &ph), RSFD_OK);
  assert_true(st == 1 && mass == 15.0 && ecc == 1e-5 && ph == 0.3);
  assert_int_equal(rsfd_model_get_unbalance(m, 1, &st, &mass, &ecc, &ph), RSFD_OK);
  assert_true(st == 2 && mass == 12.0 && ecc == 5e-6 && ph == -1.0);
  assert_int_equal(rsfd_model_set_unbalance(m, 1, 3.0, 2e-4, 2.0), RSFD_OK);
  assert_int_equal(rsfd_model_get_unbalance(m, 1, &st, &mass, &ecc, &ph), RSFD_OK);
  assert_true(st == 2 && mass == 3.0 && ecc == 2e-4 && ph == 2.0);

  assert_int_equal(rsfd_model_add_unbalance(m, 3, 1.0, 1e-5, 0.0, NULL), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "station");
  assert_int_equal(rsfd_model_add_unbalance(m, RSFD_GROUND, 1.0, 1e-5, 0.0, NULL), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "station");
  assert_int_equal(rsfd_model_add_unbalance(m, 0, -1.0, 1e-5, 0.0, NULL), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "mass");
  assert_int_equal(rsfd_model_add_unbalance(m, 0, NAN, 1e-5, 0.0, NULL), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "mass");
  assert_int_equal(rsfd_model_add_unbalance(m, 0, 1.0, -1e-5, 0.0, NULL), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "eccentricity");
  assert_int_equal(rsfd_model_add_unbalance(m, 0, 1.0, INFINITY, 0.0, NULL), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "eccentricity");
  assert_int_equal(rsfd_model_add_unbalance(m, 0, 1.0, 1e-5, NAN, NULL), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "phase");
  assert_int_equal(rsfd_model_add_unbalance(m, 0, 1.0, 1e-5, INFINITY, NULL), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "phase");
  assert_int_equal(rsfd_model_unbalance_count(m), 2);

  assert_int_equal(rsfd_model_set_unbalance(m, 2, 1.0, 1e-5, 0.0), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "index");
  assert_int_equal(rsfd_model_set_unbalance(m, 0, -2.0, 1e-5, 0.0), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "mass");
  assert_int_equal(rsfd_model_set_unbalance(m, 0, 2.0, 1e-5, -INFINITY), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "phase");
  assert_int_equal(rsfd_model_get_unbalance(m, 0, &st, &mass, &ecc, &ph), RSFD_OK);
  assert_true(st == 1 && mass == 15.0 && ecc == 1e-5 && ph == 0.3);
  assert_int_equal(rsfd_model_get_unbalance(m, 2, &st, &mass, &ecc, &ph), RSFD_EINVAL);
  assert_int_equal(rsfd_model_get_unbalance(m, -1, &st, &mass, &ecc, &ph), RSFD_EINVAL);
  assert_int_equal(rsfd_model_unbalance_count(NULL), 0);
}

/* Constant forces start at zero and add up ("added to any earlier one
 * there"): (1, 2) + (3, -5) = (4, -3); non-finite components and bad stations
 * are rejected without changing the stored force. */
static void constant_forces(void **state) {
  rsfd_model *m = *state;
  add_stations(m, 2);
  double f[2] = {9, 9};
  assert_int_equal(rsfd_model_get_force(m, 1, f), RSFD_OK);
  assert_true(f[0] == 0 && f[1] == 0);
  assert_int_equal(rsfd_model_add_force(m, 1, 1.0, 2.0), RSFD_OK);
  assert_int_equal(rsfd_model_add_force(m, 1, 3.0, -5.0), RSFD_OK);
  assert_int_equal(rsfd_model_get_force(m, 1, f), RSFD_OK);
  assert_true(f[0] == 4.0 && f[1] == -3.0);
  assert_int_equal(rsfd_model_get_force(m, 0, f), RSFD_OK);
  assert_true(f[0] == 0 && f[1] == 0);
  assert_int_equal(rsfd_model_add_force(m, 1, NAN, 0.0), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "fx");
  assert_int_equal(rsfd_model_add_force(m, 1, 0.0, INFINITY), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "fy");
  assert_int_equal(rsfd_model_add_force(m, 2, 1.0, 1.0), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "station");
  assert_int_equal(rsfd_model_add_force(m, RSFD_GROUND, 1.0, 1.0), RSFD_EINVAL);
  assert_int_equal(rsfd_model_get_force(m, 1, f), RSFD_OK);
  assert_true(f[0] == 4.0 && f[1] == -3.0);
  assert_int_equal(rsfd_model_get_force(m, 2, f), RSFD_EINVAL);
  assert_int_equal(rsfd_model_get_force(m, 0, NULL), RSFD_EINVAL);
  assert_int_equal(rsfd_model_get_force(NULL, 0, f), RSFD_EINVAL);
}

/* ---- elements -------------------------------------------------------------- */

static int zero_force(void *ud, double t, double a, int n, const double *x, const double *v,
                      double *f) {
  (void)ud, (void)t, (void)a, (void)n, (void)x, (void)v, (void)f;
  return 0;
}

/* Counts its calls through userdata; no force. */
static int count_calls(void *ud, double t, double a, int n, const double *x, const double *v,
                       double *f) {
  (void)t, (void)a, (void)n, (void)x, (void)v, (void)f;
  ++*(int *)ud;
  return 0;
}

/* Each kind is stored as a copy: changing (or destroying) the caller's handle
 * afterwards leaves the model's element as it was added, and the model's own
 * copy is changed in place through the typed accessor. */
static void elements_are_copies(void **state) {
  rsfd_model *m = *state;
  add_stations(m, 3);
  double v;
  int e;

  rsfd_bearing *b;
  assert_int_equal(rsfd_bearing_create(&b), RSFD_OK);
  rsfd_bearing_set(b, RSFD_BEARING_BALLS, 9);
  assert_int_equal(rsfd_model_add_bearing(m, b, 0, 1, &e), RSFD_OK);
  assert_int_equal(e, 0);
  rsfd_bearing_set(b, RSFD_BEARING_BALLS, 11);
  rsfd_bearing *mb = rsfd_model_bearing(m, e);
  assert_non_null(mb);
  assert_ptr_not_equal(mb, b);
  rsfd_bearing_get(mb, RSFD_BEARING_BALLS, &v);
  assert_true(v == 9);
  assert_int_equal(rsfd_bearing_set(mb, RSFD_BEARING_CB, 1e9), RSFD_OK);
  rsfd_bearing_get(rsfd_model_bearing(m, e), RSFD_BEARING_CB, &v);
  assert_true(v == 1e9);
  rsfd_bearing_get(b, RSFD_BEARING_CB, &v);
  assert_true(v == 5e9);
  rsfd_bearing_destroy(b);
  rsfd_bearing_get(rsfd_model_bearing(m, e), RSFD_BEARING_BALLS, &v);
  assert_true(v == 9);

  rsfd_sfd *s;
  assert_int_equal(rsfd_sfd_create(&s), RSFD_OK);
  rsfd_sfd_set(s, RSFD_SFD_CLEARANCE, 1e-4);
  assert_int_equal(rsfd_model_add_sfd(m, s, 1, RSFD_GROUND, &e), RSFD_OK);
  assert_int_equal(e, 1);
  rsfd_sfd_set(s, RSFD_SFD_CLEARANCE, 2e-4);
  assert_ptr_not_equal(rsfd_model_sfd(m, e), s);
  rsfd_sfd_get(rsfd_model_sfd(m, e), RSFD_SFD_CLEARANCE, &v);
  assert_true(v == 1e-4);
  rsfd_sfd_set(rsfd_model_sfd(m, e), RSFD_SFD_VISCOSITY, 0.04);
  rsfd_sfd_get(rsfd_model_sfd(m, e), RSFD_SFD_VISCOSITY, &v);
  assert_true(v == 0.04);
  rsfd_sfd_get(s, RSFD_SFD_VISCOSITY, &v);
  assert_true(v == 0.02);
  rsfd_sfd_destroy(s);

  rsfd_coupling *c;
  assert_int_equal(rsfd_coupling_create(&c), RSFD_OK);
  rsfd_coupling_set(c, RSFD_COUPLING_TEETH, 10);
  assert_int_equal(rsfd_model_add_coupling(m, c, 1, 2, &e), RSFD_OK);
  assert_int_equal(e, 2);
  rsfd_coupling_set(c, RSFD_COUPLING_TEETH, 20);
  rsfd_coupling_get(rsfd_model_coupling(m, e), RSFD_COUPLING_TEETH, &v);
  assert_true(v == 10);
  rsfd_coupling_set(rsfd_model_coupling(m, e), RSFD_COUPLING_TORQUE, 55);
  rsfd_coupling_get(rsfd_model_coupling(m, e), RSFD_COUPLING_TORQUE, &v);
  assert_true(v == 55);
  rsfd_coupling_get(c, RSFD_COUPLING_TORQUE, &v);
  assert_true(v == 1000);
  rsfd_coupling_destroy(c);

  rsfd_rub *r;
  assert_int_equal(rsfd_rub_create(&r), RSFD_OK);
  rsfd_rub_set(r, RSFD_RUB_GAP, 2e-5);
  assert_int_equal(rsfd_model_add_rub(m, r, 2, &e), RSFD_OK);
  assert_int_equal(e, 3);
  rsfd_rub_set(r, RSFD_RUB_GAP, 3e-5);
  rsfd_rub_get(rsfd_model_rub(m, e), RSFD_RUB_GAP, &v);
  assert_true(v == 2e-5);
  rsfd_rub_set(rsfd_model_rub(m, e), RSFD_RUB_FRICTION, 0.3);
  rsfd_rub_get(r, RSFD_RUB_FRICTION, &v);
  assert_true(v == 0.1);
  rsfd_rub_get(rsfd_model_rub(m, e), RSFD_RUB_FRICTION, &v);
  assert_true(v == 0.3);
  rsfd_rub_destroy(r);

  rsfd_misalign2x *x;
  assert_int_equal(rsfd_misalign2x_create(&x), RSFD_OK);
  rsfd_misalign2x_set(x, RSFD_MISALIGN2X_MASS, 2.0);
  assert_int_equal(rsfd_model_add_misalign2x(m, x, 0, &e), RSFD_OK);
  assert_int_equal(e, 4);
  rsfd_misalign2x_set(x, RSFD_MISALIGN2X_MASS, 3.0);
  rsfd_misalign2x_get(rsfd_model_misalign2x(m, e), RSFD_MISALIGN2X_MASS, &v);
  assert_true(v == 2.0);
  rsfd_misalign2x_set(rsfd_model_misalign2x(m, e), RSFD_MISALIGN2X_LENGTH, 0.5);
  rsfd_misalign2x_get(x, RSFD_MISALIGN2X_LENGTH, &v);
  assert_true(v == 0.1);
  rsfd_misalign2x_destroy(x);
  rsfd_misalign2x_get(rsfd_model_misalign2x(m, e), RSFD_MISALIGN2X_LENGTH, &v);
  assert_true(v == 0.5);

  const int us[3] = {2, RSFD_GROUND, 0};
  assert_int_equal(rsfd_model_add_user_force(m, us, 3, zero_force, NULL, &e), RSFD_OK);
  assert_int_equal(e, 5);
  assert_int_equal(rsfd_model_element_count(m), 6);
}

/* One handle of each built-in force model, at its defaults. */
static void forces_create(rsfd_bearing **b, rsfd_sfd **s, rsfd_coupling **c, rsfd_rub **r,
                          rsfd_misalign2x **x) {
  assert_int_equal(rsfd_bearing_create(b), RSFD_OK);
  assert_int_equal(rsfd_sfd_create(s), RSFD_OK);
  assert_int_equal(rsfd_coupling_create(c), RSFD_OK);
  assert_int_equal(rsfd_rub_create(r), RSFD_OK);
  assert_int_equal(rsfd_misalign2x_create(x), RSFD_OK);
}

static void forces_destroy(rsfd_bearing *b, rsfd_sfd *s, rsfd_coupling *c, rsfd_rub *r,
                           rsfd_misalign2x *x) {
  rsfd_bearing_destroy(b);
  rsfd_sfd_destroy(s);
  rsfd_coupling_destroy(c);
  rsfd_rub_destroy(r);
  rsfd_misalign2x_destroy(x);
}

/* Kind, stations (ground as RSFD_GROUND), enabled and static flags of every
 * kind, with model.h's defaults: enabled on add; static 1 for bearing, sfd,
 * coupling and user elements, 0 for rubs and 2X models, which refuse 1. The
 * typed accessors give NULL for the wrong kind or a missing index. */
static void element_kinds_and_flags(void **state) {
  rsfd_model *m = *state;
  add_stations(m, 4);
  rsfd_bearing *b;
  rsfd_sfd *s;
  rsfd_coupling *c;
  rsfd_rub *r;
  rsfd_misalign2x *x;
  forces_create(&b, &s, &c, &r, &x);
  const int us[3] = {3, 1, RSFD_GROUND}, us1[1] = {2};
  assert_int_equal(rsfd_model_add_bearing(m, b, 0, 1, NULL), RSFD_OK);
  assert_int_equal(rsfd_model_add_sfd(m, s, 1, RSFD_GROUND, NULL), RSFD_OK);
  assert_int_equal(rsfd_model_add_coupling(m, c, 2, 3, NULL), RSFD_OK);
  assert_int_equal(rsfd_model_add_rub(m, r, 2, NULL), RSFD_OK);
  assert_int_equal(rsfd_model_add_misalign2x(m, x, 3, NULL), RSFD_OK);
  assert_int_equal(rsfd_model_add_user_force(m, us, 3, zero_force, NULL, NULL), RSFD_OK);
  assert_int_equal(rsfd_model_add_user_force(m, us1, 1, zero_force, NULL, NULL), RSFD_OK);
  assert_int_equal(rsfd_model_add_bearing(m, b, 2, RSFD_GROUND, NULL), RSFD_OK);
  forces_destroy(b, s, c, r, x);
  const struct {
    int kind, s0, s1, in_static;
  } E[8] = {
      {RSFD_ELEMENT_BEARING, 0, 1, 1},      {RSFD_ELEMENT_SFD, 1, RSFD_GROUND, 1},
      {RSFD_ELEMENT_COUPLING, 2, 3, 1},     {RSFD_ELEMENT_RUB, 2, RSFD_GROUND, 0},
      {RSFD_ELEMENT_MISALIGN2X, 3, RSFD_GROUND, 0}, {RSFD_ELEMENT_USER, 3, 1, 1},
      {RSFD_ELEMENT_USER, 2, RSFD_GROUND, 1}, {RSFD_ELEMENT_BEARING, 2, RSFD_GROUND, 1},
  };
  assert_int_equal(rsfd_model_element_count(m), 8);
  for (int i = 0; i < 8; ++i) {
    int st[2] = {-9, -9}, en = -1, is = -1;
    rsfd_element_kind k = (rsfd_element_kind)0;
    assert_int_equal(rsfd_model_get_element_kind(m, i, &k), RSFD_OK);
    assert_int_equal(k, E[i].kind);
    assert_int_equal(rsfd_model_element_stations(m, i, st), RSFD_OK);
    assert_int_equal(st[0], E[i].s0);
    assert_int_equal(st[1], E[i].s1);
    assert_int_equal(rsfd_model_get_element_enabled(m, i, &en), RSFD_OK);
    assert_int_equal(en, 1);
    assert_int_equal(rsfd_model_get_element_static(m, i, &is), RSFD_OK);
    assert_int_equal(is, E[i].in_static);
    /* the accessor of the element's own kind only */
    assert_true((rsfd_model_bearing(m, i) != NULL) == (E[i].kind == RSFD_ELEMENT_BEARING));
    assert_true((rsfd_model_sfd(m, i) != NULL) == (E[i].kind == RSFD_ELEMENT_SFD));
    assert_true((rsfd_model_coupling(m, i) != NULL) == (E[i].kind == RSFD_ELEMENT_COUPLING));
    assert_true((rsfd_model_rub(m, i) != NULL) == (E[i].kind == RSFD_ELEMENT_RUB));
    assert_true((rsfd_model_misalign2x(m, i) != NULL) ==
                (E[i].kind == RSFD_ELEMENT_MISALIGN2X));
  }
  /* missing elements */
  int st[2], fl;
  rsfd_element_kind k = RSFD_ELEMENT_USER; /* untouched by every failure */
  assert_int_equal(rsfd_model_get_element_kind(m, 8, &k), RSFD_EINVAL);
  assert_int_equal(rsfd_model_get_element_kind(m, -1, &k), RSFD_EINVAL);
  assert_int_equal(rsfd_model_get_element_kind(NULL, 0, &k), RSFD_EINVAL);
  assert_int_equal(rsfd_model_get_element_kind(m, 0, NULL), RSFD_EINVAL);
  assert_int_equal(k, RSFD_ELEMENT_USER);
  assert_int_equal(rsfd_model_element_stations(m, 8, st), RSFD_EINVAL);
  assert_int_equal(rsfd_model_element_stations(m, 0, NULL), RSFD_EINVAL);
  assert_null(rsfd_model_bearing(m, 8));
  assert_null(rsfd_model_bearing(m, -1));
  assert_null(rsfd_model_bearing(NULL, 0));
  assert_null(rsfd_model_sfd(m, 8));
  assert_null(rsfd_model_rub(NULL, 3));

  /* enabled flag round trip */
  assert_int_equal(rsfd_model_set_element_enabled(m, 2, 0), RSFD_OK);
  assert_int_equal(rsfd_model_get_element_enabled(m, 2, &fl), RSFD_OK);
  assert_int_equal(fl, 0);
  assert_int_equal(rsfd_model_get_element_enabled(m, 1, &fl), RSFD_OK);
  assert_int_equal(fl, 1);
  assert_int_equal(rsfd_model_set_element_enabled(m, 2, 1), RSFD_OK);
  assert_int_equal(rsfd_model_get_element_enabled(m, 2, &fl), RSFD_OK);
  assert_int_equal(fl, 1);
  assert_int_equal(rsfd_model_set_element_enabled(m, 3, 0), RSFD_OK); /* a rub can be off */
  assert_int_equal(rsfd_model_get_element_enabled(m, 3, &fl), RSFD_OK);
  assert_int_equal(fl, 0);
  assert_int_equal(rsfd_model_set_element_enabled(m, 8, 0), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "element");
  assert_int_equal(rsfd_model_set_element_enabled(m, -1, 0), RSFD_EINVAL);
  assert_int_equal(rsfd_model_get_element_enabled(m, 8, &fl), RSFD_EINVAL);
  assert_int_equal(rsfd_model_get_element_enabled(m, 0, NULL), RSFD_EINVAL);
  assert_int_equal(rsfd_model_set_element_enabled(NULL, 0, 0), RSFD_EINVAL);

  /* static flag round trip; rubs and 2X models refuse to join the solve */
  assert_int_equal(rsfd_model_set_element_static(m, 0, 0), RSFD_OK);
  assert_int_equal(rsfd_model_get_element_static(m, 0, &fl), RSFD_OK);
  assert_int_equal(fl, 0);
  assert_int_equal(rsfd_model_set_element_static(m, 0, 1), RSFD_OK);
  assert_int_equal(rsfd_model_get_element_static(m, 0, &fl), RSFD_OK);
  assert_int_equal(fl, 1);
  assert_int_equal(rsfd_model_set_element_static(m, 5, 0), RSFD_OK);
  assert_int_equal(rsfd_model_get_element_static(m, 5, &fl), RSFD_OK);
  assert_int_equal(fl, 0);
  assert_int_equal(rsfd_model_set_element_static(m, 3, 1), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "rub");
  assert_contains(rsfd_model_errmsg(m), "static");
  assert_int_equal(rsfd_model_get_element_static(m, 3, &fl), RSFD_OK);
  assert_int_equal(fl, 0);
  assert_int_equal(rsfd_model_set_element_static(m, 4, 1), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "static");
  assert_int_equal(rsfd_model_get_element_static(m, 4, &fl), RSFD_OK);
  assert_int_equal(fl, 0);
  rsfd_model_set_element_static(m, 3, 0); /* whatever it returns, the rub stays out */
  assert_int_equal(rsfd_model_get_element_static(m, 3, &fl), RSFD_OK);
  assert_int_equal(fl, 0);
  assert_int_equal(rsfd_model_set_element_static(m, 8, 0), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "element");
  assert_int_equal(rsfd_model_get_element_static(m, 8, &fl), RSFD_EINVAL);
  assert_int_equal(rsfd_model_get_element_static(m, 0, NULL), RSFD_EINVAL);
}

/* A NULL handle, a station that does not exist, or the same station for both
 * bodies: RSFD_EINVAL, no element added, the message naming the argument. */
static void element_rejects(void **state) {
  rsfd_model *m = *state;
  add_stations(m, 2);
  rsfd_bearing *b;
  rsfd_sfd *s;
  rsfd_coupling *c;
  rsfd_rub *r;
  rsfd_misalign2x *x;
  forces_create(&b, &s, &c, &r, &x);
  int idx = 33;

  assert_int_equal(rsfd_model_add_bearing(m, NULL, 0, 1, &idx), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "NULL");
  assert_int_equal(rsfd_model_add_sfd(m, NULL, 0, RSFD_GROUND, &idx), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "NULL");
  assert_int_equal(rsfd_model_add_coupling(m, NULL, 0, 1, &idx), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "NULL");
  assert_int_equal(rsfd_model_add_rub(m, NULL, 0, &idx), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "NULL");
  assert_int_equal(rsfd_model_add_misalign2x(m, NULL, 0, &idx), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "NULL");

  assert_int_equal(rsfd_model_add_bearing(m, b, 1, 1, &idx), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "inner");
  assert_contains(rsfd_model_errmsg(m), "outer");
  assert_int_equal(rsfd_model_add_sfd(m, s, 0, 0, &idx), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "journal");
  assert_contains(rsfd_model_errmsg(m), "housing");
  assert_int_equal(rsfd_model_add_coupling(m, c, 1, 1, &idx), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "hub_a");
  assert_contains(rsfd_model_errmsg(m), "hub_b");

  assert_int_equal(rsfd_model_add_bearing(m, b, 2, 1, &idx), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "inner");
  assert_int_equal(rsfd_model_add_bearing(m, b, 0, 2, &idx), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "outer");
  assert_int_equal(rsfd_model_add_bearing(m, b, 0, -3, &idx), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "outer");
  assert_int_equal(rsfd_model_add_sfd(m, s, 5, RSFD_GROUND, &idx), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "journal");
  assert_int_equal(rsfd_model_add_sfd(m, s, 0, 2, &idx), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "housing");
  assert_int_equal(rsfd_model_add_coupling(m, c, -1, 1, &idx), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "hub_a");
  assert_int_equal(rsfd_model_add_coupling(m, c, 0, 7, &idx), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "hub_b");
  assert_int_equal(rsfd_model_add_rub(m, r, 2, &idx), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "station");
  assert_int_equal(rsfd_model_add_rub(m, r, RSFD_GROUND, &idx), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "station");
  assert_int_equal(rsfd_model_add_misalign2x(m, x, 2, &idx), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "station");
  assert_int_equal(rsfd_model_add_misalign2x(m, x, -1, &idx), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "station");

  assert_int_equal(rsfd_model_add_bearing(NULL, b, 0, 1, &idx), RSFD_EINVAL);
  assert_int_equal(rsfd_model_add_rub(NULL, r, 0, &idx), RSFD_EINVAL);
  assert_int_equal(idx, 33);
  assert_int_equal(rsfd_model_element_count(m), 0);
  forces_destroy(b, s, c, r, x);
}

/* User elements: fn non-NULL, n >= 1, stations non-NULL and every entry a
 * station or RSFD_GROUND; the message names the bad entry, e.g.
 * "stations[1]". */
static void user_element_rejects(void **state) {
  rsfd_model *m = *state;
  add_stations(m, 2);
  const int ok[2] = {0, 1}, bad1[3] = {0, 5, 1}, bad2[2] = {1, -2};
  int idx = 44;
  assert_int_equal(rsfd_model_add_user_force(m, ok, 2, NULL, NULL, &idx), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "fn");
  assert_int_equal(rsfd_model_add_user_force(m, ok, 0, zero_force, NULL, &idx), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), " n ");
  assert_int_equal(rsfd_model_add_user_force(m, ok, -1, zero_force, NULL, &idx), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), " n ");
  assert_int_equal(rsfd_model_add_user_force(m, NULL, 2, zero_force, NULL, &idx), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "stations");
  assert_int_equal(rsfd_model_add_user_force(m, bad1, 3, zero_force, NULL, &idx), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "stations[1]");
  assert_int_equal(rsfd_model_add_user_force(m, bad2, 2, zero_force, NULL, &idx), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "stations[1]");
  assert_int_equal(rsfd_model_add_user_force(NULL, ok, 2, zero_force, NULL, &idx), RSFD_EINVAL);
  assert_int_equal(idx, 44);
  assert_int_equal(rsfd_model_element_count(m), 0);
  /* only the first n entries are read: bad1 with n = 1 is fine */
  assert_int_equal(rsfd_model_add_user_force(m, bad1, 1, zero_force, NULL, &idx), RSFD_OK);
  assert_int_equal(idx, 0);
}

/* A user force of -10 N in y on its third attached station. */
static int push_third(void *ud, double t, double a, int n, const double *x, const double *v,
                      double *f) {
  (void)t, (void)a, (void)x, (void)v;
  ++*(int *)ud;
  if (n != 3) return 1;
  f[5] = -10.0;
  return 0;
}

/* "the array is copied": after the caller overwrites its station list, the
 * element still acts on the stations given when it was added. Three masses
 * on ground springs k: the third attached station (2) sags 10 / k, the
 * others stay at 0. */
static void user_stations_copied(void **state) {
  rsfd_model *m = *state;
  const double k = 1e4;
  add_stations(m, 3);
  for (int i = 0; i < 3; ++i)
    assert_int_equal(rsfd_model_add_spring(m, i, RSFD_GROUND, k, 0, NULL), RSFD_OK);
  int st[3] = {0, 1, 2}, calls = 0;
  assert_int_equal(rsfd_model_add_user_force(m, st, 3, push_third, &calls, NULL), RSFD_OK);
  st[0] = 2;
  st[1] = 2;
  st[2] = 0;
  int s2[2];
  rsfd_model_element_stations(m, 0, s2);
  assert_true(s2[0] == 0 && s2[1] == 1);
  assert_int_equal(rsfd_model_solve_static(m), RSFD_OK);
  assert_true(calls > 0);
  double q[6];
  assert_int_equal(rsfd_model_get_static(m, q, 6), RSFD_OK);
  assert_true(q[1] == 0 && q[3] == 0 && q[0] == 0 && q[2] == 0 && q[4] == 0);
  assert_close(q[5], -10.0 / k, 1e-12, 0);
}

/* ---- names ------------------------------------------------------------------ */

/* set/get/find for each kind of item; unnamed items report "", missing ones
 * NULL; find of a missing name (or "" / NULL / a bad kind) gives -1. */
static void names_set_get_find(void **state) {
  rsfd_model *m = *state;
  add_stations(m, 3);
  rsfd_model_add_spring(m, 0, 1, 1, 0, NULL);
  rsfd_model_add_spring(m, 1, 2, 1, 0, NULL);
  rsfd_rub *r;
  rsfd_rub_create(&r);
  rsfd_model_add_rub(m, r, 0, NULL);
  rsfd_model_add_rub(m, r, 1, NULL);
  rsfd_rub_destroy(r);
  assert_string_equal(rsfd_model_get_name(m, RSFD_ITEM_STATION, 0), "");
  assert_string_equal(rsfd_model_get_name(m, RSFD_ITEM_SPRING, 1), "");
  assert_string_equal(rsfd_model_get_name(m, RSFD_ITEM_ELEMENT, 1), "");
  assert_int_equal(rsfd_model_set_name(m, RSFD_ITEM_STATION, 2, "disk_1"), RSFD_OK);
  assert_int_equal(rsfd_model_set_name(m, RSFD_ITEM_STATION, 0, "Ms-1"), RSFD_OK);
  assert_int_equal(rsfd_model_set_name(m, RSFD_ITEM_SPRING, 1, "k12"), RSFD_OK);
  assert_int_equal(rsfd_model_set_name(m, RSFD_ITEM_ELEMENT, 1, "rub"), RSFD_OK);
  assert_string_equal(rsfd_model_get_name(m, RSFD_ITEM_STATION, 2), "disk_1");
  assert_string_equal(rsfd_model_get_name(m, RSFD_ITEM_STATION, 0), "Ms-1");
  assert_string_equal(rsfd_model_get_name(m, RSFD_ITEM_STATION, 1), "");
  assert_string_equal(rsfd_model_get_name(m, RSFD_ITEM_SPRING, 1), "k12");
  assert_string_equal(rsfd_model_get_name(m, RSFD_ITEM_ELEMENT, 1), "rub");
  assert_int_equal(rsfd_model_find(m, RSFD_ITEM_STATION, "disk_1"), 2);
  assert_int_equal(rsfd_model_find(m, RSFD_ITEM_STATION, "Ms-1"), 0);
  assert_int_equal(rsfd_model_find(m, RSFD_ITEM_SPRING, "k12"), 1);
  assert_int_equal(rsfd_model_find(m, RSFD_ITEM_ELEMENT, "rub"), 1);
  /* names are per kind, and case-sensitive */
  assert_int_equal(rsfd_model_find(m, RSFD_ITEM_SPRING, "disk_1"), -1);
  assert_int_equal(rsfd_model_find(m, RSFD_ITEM_ELEMENT, "k12"), -1);
  assert_int_equal(rsfd_model_find(m, RSFD_ITEM_STATION, "DISK_1"), -1);
  assert_int_equal(rsfd_model_find(m, RSFD_ITEM_STATION, "nothing"), -1);
  assert_int_equal(rsfd_model_find(m, RSFD_ITEM_STATION, ""), -1);
  assert_int_equal(rsfd_model_find(m, RSFD_ITEM_STATION, NULL), -1);
  assert_int_equal(rsfd_model_find(m, (rsfd_item)0, "disk_1"), -1);
  assert_int_equal(rsfd_model_find(m, (rsfd_item)4, "disk_1"), -1);
  assert_int_equal(rsfd_model_find(NULL, RSFD_ITEM_STATION, "disk_1"), -1);
  /* missing items */
  assert_null(rsfd_model_get_name(m, RSFD_ITEM_STATION, 3));
  assert_null(rsfd_model_get_name(m, RSFD_ITEM_STATION, -1));
  assert_null(rsfd_model_get_name(m, RSFD_ITEM_SPRING, 2));
  assert_null(rsfd_model_get_name(m, RSFD_ITEM_ELEMENT, 2));
  assert_null(rsfd_model_get_name(m, (rsfd_item)0, 0));
  assert_null(rsfd_model_get_name(m, (rsfd_item)4, 0));
  assert_null(rsfd_model_get_name(NULL, RSFD_ITEM_STATION, 0));
  assert_int_equal(rsfd_model_set_name(m, RSFD_ITEM_STATION, 3, "x"), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "station");
  assert_int_equal(rsfd_model_set_name(m, RSFD_ITEM_SPRING, 2, "x"), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "spring");
  assert_int_equal(rsfd_model_set_name(m, RSFD_ITEM_ELEMENT, -1, "x"), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "element");
  assert_int_equal(rsfd_model_set_name(m, (rsfd_item)9, 0, "x"), RSFD_EINVAL);
  assert_int_equal(rsfd_model_set_name(NULL, RSFD_ITEM_STATION, 0, "x"), RSFD_EINVAL);
  /* renaming frees the old name */
  assert_int_equal(rsfd_model_set_name(m, RSFD_ITEM_STATION, 2, "disk1"), RSFD_OK);
  assert_int_equal(rsfd_model_find(m, RSFD_ITEM_STATION, "disk_1"), -1);
  assert_int_equal(rsfd_model_find(m, RSFD_ITEM_STATION, "disk1"), 2);
  assert_int_equal(rsfd_model_set_name(m, RSFD_ITEM_STATION, 1, "disk_1"), RSFD_OK);
  assert_int_equal(rsfd_model_find(m, RSFD_ITEM_STATION, "disk_1"), 1);
}

/* Names are 1..RSFD_NAME_MAX-1 characters of [A-Za-z0-9_-], not "ground"
 * (model.h): "", RSFD_NAME_MAX characters, "ground", "a b", "é" (two
 * non-ASCII bytes) and NULL are rejected and leave the old name. */
static void names_invalid(void **state) {
  rsfd_model *m = *state;
  add_stations(m, 1);
  rsfd_model_add_spring(m, 0, RSFD_GROUND, 1, 0, NULL);
  char longest[RSFD_NAME_MAX], too_long[RSFD_NAME_MAX + 1];
  memset(longest, 'a', RSFD_NAME_MAX - 1);
  longest[RSFD_NAME_MAX - 1] = 0;
  memset(too_long, 'b', RSFD_NAME_MAX);
  too_long[RSFD_NAME_MAX] = 0;
  const char *bad[] = {"", too_long, "ground", "a b", "\xc3\xa9", "x.y", "a/b", "tab\t"};
  const rsfd_item items[2] = {RSFD_ITEM_STATION, RSFD_ITEM_SPRING};
  for (int k = 0; k < 2; ++k) {
    assert_int_equal(rsfd_model_set_name(m, items[k], 0, "old"), RSFD_OK);
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
      assert_int_equal(rsfd_model_set_name(m, items[k], 0, bad[i]), RSFD_EINVAL);
      assert_contains(rsfd_model_errmsg(m), "name");
      assert_string_equal(rsfd_model_get_name(m, items[k], 0), "old");
    }
    assert_int_equal(rsfd_model_set_name(m, items[k], 0, NULL), RSFD_EINVAL);
    assert_contains(rsfd_model_errmsg(m), "name");
    assert_string_equal(rsfd_model_get_name(m, items[k], 0), "old");
    /* RSFD_NAME_MAX - 1 characters is the longest name */
    assert_int_equal(rsfd_model_set_name(m, items[k], 0, longest), RSFD_OK);
    assert_string_equal(rsfd_model_get_name(m, items[k], 0), longest);
    assert_int_equal(rsfd_model_find(m, items[k], longest), 0);
    assert_int_equal(rsfd_model_find(m, items[k], too_long), -1);
  }
  /* "Ground" is not the reserved word */
  assert_int_equal(rsfd_model_set_name(m, RSFD_ITEM_STATION, 0, "Ground"), RSFD_OK);
}

/* Names are unique within a kind (a duplicate is refused, naming the
 * clash), free across kinds, and renaming an item to its own name is fine. */
static void names_unique_per_kind(void **state) {
  rsfd_model *m = *state;
  add_stations(m, 2);
  rsfd_model_add_spring(m, 0, 1, 1, 0, NULL);
  rsfd_model_add_spring(m, 1, RSFD_GROUND, 1, 0, NULL);
  rsfd_rub *r;
  rsfd_rub_create(&r);
  rsfd_model_add_rub(m, r, 0, NULL);
  rsfd_model_add_rub(m, r, 1, NULL);
  rsfd_rub_destroy(r);
  const rsfd_item items[3] = {RSFD_ITEM_STATION, RSFD_ITEM_SPRING, RSFD_ITEM_ELEMENT};
  for (int k = 0; k < 3; ++k) {
    assert_int_equal(rsfd_model_set_name(m, items[k], 0, "same"), RSFD_OK);
    assert_int_equal(rsfd_model_set_name(m, items[k], 1, "same"), RSFD_EINVAL);
    assert_contains(rsfd_model_errmsg(m), "same");
    assert_string_equal(rsfd_model_get_name(m, items[k], 1), "");
    assert_int_equal(rsfd_model_set_name(m, items[k], 0, "same"), RSFD_OK);
    assert_string_equal(rsfd_model_get_name(m, items[k], 0), "same");
    assert_int_equal(rsfd_model_find(m, items[k], "same"), 0);
  }
  for (int k = 0; k < 3; ++k) assert_int_equal(rsfd_model_find(m, items[k], "same"), 0);
}

/* ---- clone --------------------------------------------------------------- */

/* A small model with one of everything (and names). */
static rsfd_model *build_small(int *calls) {
  rsfd_model *m;
  assert_int_equal(rsfd_model_create(&m), RSFD_OK);
  rsfd_model_set(m, RSFD_MODEL_SPEED, 700);
  rsfd_model_set(m, RSFD_MODEL_GRAVITY, G);
  rsfd_model_add_station(m, 2.0, 1.0, NULL);
  rsfd_model_add_station(m, 3.0, 0.0, NULL);
  rsfd_model_add_station(m, 1.0, 0.0, NULL);
  rsfd_model_set_centred(m, 2, 1);
  rsfd_model_add_spring(m, 0, RSFD_GROUND, 1e6, 0, NULL);
  rsfd_model_add_spring(m, 1, 0, 2e6, 3.0, NULL);
  rsfd_model_add_spring(m, 2, RSFD_GROUND, 1e6, 0, NULL);
  rsfd_model_add_unbalance(m, 1, 1.0, 1e-5, 0.5, NULL);
  rsfd_model_add_force(m, 0, 1.0, 2.0);
  rsfd_model_set_name(m, RSFD_ITEM_STATION, 0, "s0");
  rsfd_model_set_name(m, RSFD_ITEM_SPRING, 1, "k10");
  rsfd_rub *r;
  rsfd_sfd *s;
  rsfd_rub_create(&r);
  rsfd_sfd_create(&s);
  rsfd_model_add_rub(m, r, 1, NULL);
  rsfd_model_add_sfd(m, s, 2, RSFD_GROUND, NULL);
  rsfd_rub_destroy(r);
  rsfd_sfd_destroy(s);
  rsfd_model_set_name(m, RSFD_ITEM_ELEMENT, 0, "rub");
  const int us[1] = {1};
  assert_int_equal(rsfd_model_add_user_force(m, us, 1, count_calls, calls, NULL), RSFD_OK);
  rsfd_model_set_element_enabled(m, 2, 0);
  return m;
}

/* The clone holds the same values as the original (parameters, stations,
 * springs, unbalances, forces, elements, flags, names, static solution). */
static void clone_copies_everything(void **state) {
  (void)state;
  int calls = 0;
  rsfd_model *m = build_small(&calls), *c = (rsfd_model *)&calls;
  assert_int_equal(rsfd_model_solve_static(m), RSFD_OK);
  assert_int_equal(rsfd_model_clone(m, &c), RSFD_OK);
  assert_non_null(c);
  assert_ptr_not_equal(c, m);
  double a, b;
  rsfd_model_get(c, RSFD_MODEL_SPEED, &a);
  assert_true(a == 700);
  rsfd_model_get(c, RSFD_MODEL_GRAVITY, &a);
  assert_true(a == G);
  assert_int_equal(rsfd_model_station_count(c), 3);
  assert_int_equal(rsfd_model_spring_count(c), 3);
  assert_int_equal(rsfd_model_unbalance_count(c), 1);
  assert_int_equal(rsfd_model_element_count(c), 3);
  rsfd_model_get_station(c, 1, &a, &b);
  assert_true(a == 3.0 && b == 0.0);
  int fl, sa, sb;
  rsfd_model_get_centred(c, 2, &fl);
  assert_int_equal(fl, 1);
  rsfd_model_get_spring(c, 1, &sa, &sb, &a, &b);
  assert_true(sa == 1 && sb == 0 && a == 2e6 && b == 3.0);
  double ecc, ph;
  rsfd_model_get_unbalance(c, 0, &sa, &a, &ecc, &ph);
  assert_true(sa == 1 && a == 1.0 && ecc == 1e-5 && ph == 0.5);
  double f[2];
  rsfd_model_get_force(c, 0, f);
  assert_true(f[0] == 1.0 && f[1] == 2.0);
  static const rsfd_element_kind CK[3] = {RSFD_ELEMENT_RUB, RSFD_ELEMENT_SFD, RSFD_ELEMENT_USER};
  for (int i = 0; i < 3; ++i) {
    rsfd_element_kind k;
    assert_int_equal(rsfd_model_get_element_kind(c, i, &k), RSFD_OK);
    assert_int_equal(k, CK[i]);
  }
  rsfd_model_get_element_enabled(c, 2, &fl);
  assert_int_equal(fl, 0);
  assert_string_equal(rsfd_model_get_name(c, RSFD_ITEM_STATION, 0), "s0");
  assert_string_equal(rsfd_model_get_name(c, RSFD_ITEM_SPRING, 1), "k10");
  assert_int_equal(rsfd_model_find(c, RSFD_ITEM_ELEMENT, "rub"), 0);
  assert_ptr_not_equal(rsfd_model_rub(c, 0), rsfd_model_rub(m, 0));
  assert_ptr_not_equal(rsfd_model_sfd(c, 1), rsfd_model_sfd(m, 1));
  double qm[6], qc[6], pm[2], pc[2];
  rsfd_model_get_static(m, qm, 6);
  rsfd_model_get_static(c, qc, 6);
  assert_memory_equal(qm, qc, sizeof qm);
  assert_true(qm[1] != 0); /* station 0 sags: the comparison is not of zeros */
  rsfd_model_get_preload(m, 2, pm);
  rsfd_model_get_preload(c, 2, pc);
  assert_true(pm[1] == pc[1] && pm[1] != 0);
  rsfd_model_destroy(c);
  /* argument errors: *out is NULL after a failure */
  c = (rsfd_model *)&calls;
  assert_int_equal(rsfd_model_clone(NULL, &c), RSFD_EINVAL);
  assert_null(c);
  assert_int_equal(rsfd_model_clone(m, NULL), RSFD_EINVAL);
  rsfd_model_destroy(m);
}

/* The copy is deep: changes to the clone's stations, springs, elements
 * (flags and parameters through the accessors) and names leave the original
 * as it was, and changes to the original leave the clone. */
static void clone_is_deep(void **state) {
  (void)state;
  int calls = 0;
  rsfd_model *m = build_small(&calls), *c = NULL;
  assert_int_equal(rsfd_model_clone(m, &c), RSFD_OK);
  /* change the clone */
  rsfd_model_set_station(c, 0, 9.0, 9.0);
  rsfd_model_set_centred(c, 2, 0);
  rsfd_model_set_spring(c, 1, 5.0, 5.0);
  rsfd_model_set_unbalance(c, 0, 7.0, 7.0, 7.0);
  rsfd_model_add_force(c, 0, 10.0, 10.0);
  rsfd_model_set_name(c, RSFD_ITEM_STATION, 0, "changed");
  rsfd_model_set_name(c, RSFD_ITEM_SPRING, 1, "changed");
  rsfd_model_set_name(c, RSFD_ITEM_ELEMENT, 0, "changed");
  rsfd_model_set_element_enabled(c, 0, 0);
  rsfd_model_set_element_static(c, 1, 0);
  rsfd_rub_set(rsfd_model_rub(c, 0), RSFD_RUB_GAP, 5e-5);
  rsfd_sfd_set(rsfd_model_sfd(c, 1), RSFD_SFD_CLEARANCE, 1.5e-4);
  rsfd_model_add_station(c, 1.0, 0.0, NULL);
  rsfd_model_add_spring(c, 3, 0, 1.0, 0.0, NULL);
  rsfd_model_set(c, RSFD_MODEL_SPEED, 10);
  /* the original is unchanged */
  double a, b, f[2];
  int fl;
  rsfd_model_get_station(m, 0, &a, &b);
  assert_true(a == 2.0 && b == 1.0);
  rsfd_model_get_centred(m, 2, &fl);
  assert_int_equal(fl, 1);
  rsfd_model_get_spring(m, 1, NULL, NULL, &a, &b);
  assert_true(a == 2e6 && b == 3.0);
  rsfd_model_get_unbalance(m, 0, NULL, &a, &b, NULL);
  assert_true(a == 1.0 && b == 1e-5);
  rsfd_model_get_force(m, 0, f);
  assert_true(f[0] == 1.0 && f[1] == 2.0);
  assert_string_equal(rsfd_model_get_name(m, RSFD_ITEM_STATION, 0), "s0");
  assert_string_equal(rsfd_model_get_name(m, RSFD_ITEM_SPRING, 1), "k10");
  assert_string_equal(rsfd_model_get_name(m, RSFD_ITEM_ELEMENT, 0), "rub");
  assert_int_equal(rsfd_model_find(m, RSFD_ITEM_STATION, "changed"), -1);
  rsfd_model_get_element_enabled(m, 0, &fl);
  assert_int_equal(fl, 1);
  rsfd_model_get_element_static(m, 1, &fl);
  assert_int_equal(fl, 1);
  rsfd_rub_get(rsfd_model_rub(m, 0), RSFD_RUB_GAP, &a);
  assert_true(a == 1e-5);
  rsfd_sfd_get(rsfd_model_sfd(m, 1), RSFD_SFD_CLEARANCE, &a);
  assert_true(a == 8e-5);
  assert_int_equal(rsfd_model_station_count(m), 3);
  assert_int_equal(rsfd_model_spring_count(m), 3);
  rsfd_model_get(m, RSFD_MODEL_SPEED, &a);
  assert_true(a == 700);
  /* and the other way round */
  rsfd_rub_set(rsfd_model_rub(m, 0), RSFD_RUB_FRICTION, 0.4);
  rsfd_model_set_name(m, RSFD_ITEM_ELEMENT, 1, "sfd");
  rsfd_model_set_station(m, 1, 4.0, 4.0);
  rsfd_model_set_element_enabled(m, 2, 1);
  rsfd_rub_get(rsfd_model_rub(c, 0), RSFD_RUB_FRICTION, &a);
  assert_true(a == 0.1);
  rsfd_rub_get(rsfd_model_rub(c, 0), RSFD_RUB_GAP, &a);
  assert_true(a == 5e-5);
  assert_string_equal(rsfd_model_get_name(c, RSFD_ITEM_ELEMENT, 1), "");
  rsfd_model_get_station(c, 1, &a, &b);
  assert_true(a == 3.0 && b == 0.0);
  rsfd_model_get_element_enabled(c, 2, &fl);
  assert_int_equal(fl, 0);
  assert_string_equal(rsfd_model_get_name(c, RSFD_ITEM_STATION, 0), "changed");
  rsfd_model_destroy(m);
  /* the clone survives its original */
  rsfd_sfd_get(rsfd_model_sfd(c, 1), RSFD_SFD_CLEARANCE, &a);
  assert_true(a == 1.5e-4);
  assert_int_equal(rsfd_model_station_count(c), 4);
  rsfd_model_destroy(c);
}

/* The clone shares a user element's fn and userdata (model.h): the static
 * solve evaluates user elements (static flag 1 by default), so solving the
 * clone increments the original's counter. Without the static flag the
 * solve does not call it. */
static void clone_shares_user_callback(void **state) {
  (void)state;
  int calls = 0;
  rsfd_model *m, *c;
  rsfd_model_create(&m);
  rsfd_model_set(m, RSFD_MODEL_GRAVITY, G);
  rsfd_model_add_station(m, 1.0, 0.0, NULL);
  rsfd_model_add_spring(m, 0, RSFD_GROUND, 1e5, 0.0, NULL);
  const int us[2] = {0, RSFD_GROUND};
  int e;
  assert_int_equal(rsfd_model_add_user_force(m, us, 2, count_calls, &calls, &e), RSFD_OK);
  int fl;
  rsfd_model_get_element_static(m, e, &fl);
  assert_int_equal(fl, 1);
  assert_int_equal(rsfd_model_solve_static(m), RSFD_OK);
  const int after_original = calls;
  assert_true(after_original > 0);
  assert_int_equal(rsfd_model_clone(m, &c), RSFD_OK);
  assert_int_equal(calls, after_original); /* cloning does not call it */
  assert_int_equal(rsfd_model_solve_static(c), RSFD_OK);
  assert_true(calls > after_original);
  /* the clone's solution is the original's: y = -m g / k */
  double q[2];
  rsfd_model_get_static(c, q, 2);
  assert_close(q[1], -G / 1e5, 1e-12, 0);
  /* out of the static solve: not called */
  const int before = calls;
  assert_int_equal(rsfd_model_set_element_static(c, e, 0), RSFD_OK);
  assert_int_equal(rsfd_model_solve_static(c), RSFD_OK);
  assert_int_equal(calls, before);
  /* disabled: not called either */
  assert_int_equal(rsfd_model_set_element_enabled(m, e, 0), RSFD_OK);
  assert_int_equal(rsfd_model_solve_static(m), RSFD_OK);
  assert_int_equal(calls, before);
  rsfd_model_destroy(c);
  rsfd_model_destroy(m);
}

/* ---- static-solve getters on bad input ------------------------------------- */

/* NULL model or output, n != 2 * stations, missing station or element:
 * RSFD_EINVAL; before any solve the solution and preloads are zero. */
static void static_getters_reject(void **state) {
  rsfd_model *m = *state;
  assert_int_equal(rsfd_model_solve_static(NULL), RSFD_EINVAL);
  add_stations(m, 2);
  rsfd_model_add_spring(m, 0, RSFD_GROUND, 1e3, 0, NULL);
  rsfd_model_add_spring(m, 1, RSFD_GROUND, 1e3, 0, NULL);
  rsfd_rub *r;
  rsfd_rub_create(&r);
  rsfd_model_add_rub(m, r, 0, NULL);
  rsfd_rub_destroy(r);
  double q[6] = {1, 1, 1, 1, 1, 1}, f[2] = {1, 1};
  assert_int_equal(rsfd_model_get_static(m, q, 4), RSFD_OK);
  assert_true(q[0] == 0 && q[1] == 0 && q[2] == 0 && q[3] == 0);
  assert_int_equal(rsfd_model_get_preload(m, 1, f), RSFD_OK);
  assert_true(f[0] == 0 && f[1] == 0);
  assert_int_equal(rsfd_model_get_static(NULL, q, 4), RSFD_EINVAL);
  assert_int_equal(rsfd_model_get_static(m, NULL, 4), RSFD_EINVAL);
  assert_int_equal(rsfd_model_get_static(m, q, 3), RSFD_EINVAL);
  assert_int_equal(rsfd_model_get_static(m, q, 6), RSFD_EINVAL);
  assert_int_equal(rsfd_model_get_static(m, q, 2), RSFD_EINVAL);
  assert_int_equal(rsfd_model_get_static(m, q, 0), RSFD_EINVAL);
  assert_int_equal(rsfd_model_get_static(m, q, -4), RSFD_EINVAL);
  assert_int_equal(rsfd_model_get_preload(NULL, 0, f), RSFD_EINVAL);
  assert_int_equal(rsfd_model_get_preload(m, 0, NULL), RSFD_EINVAL);
  assert_int_equal(rsfd_model_get_preload(m, 2, f), RSFD_EINVAL);
  assert_int_equal(rsfd_model_get_preload(m, RSFD_GROUND, f), RSFD_EINVAL);
  assert_int_equal(rsfd_model_get_static_element_force(NULL, 0, f), RSFD_EINVAL);
  assert_int_equal(rsfd_model_get_static_element_force(m, 0, NULL), RSFD_EINVAL);
  assert_int_equal(rsfd_model_get_static_element_force(m, 1, f), RSFD_EINVAL);
  assert_int_equal(rsfd_model_get_static_element_force(m, -1, f), RSFD_EINVAL);
  /* the valid call: the rub at rest on its stator's centre exerts nothing */
  f[0] = f[1] = 1;
  assert_int_equal(rsfd_model_get_static_element_force(m, 0, f), RSFD_OK);
  assert_true(f[0] == 0 && f[1] == 0);
}

/* A centred station's holding force becomes its preload after a solve
 * (here it carries both masses, (1.5 + 4) g, model.h's example of the
 * squirrel cage); un-centring it drops the preload to zero ("zero unless
 * centred and solved") and a new solve lets it sag instead: y0 = -5.5 g / k0. */
static void uncentring_clears_preload(void **state) {
  rsfd_model *m = *state;
  rsfd_model_set(m, RSFD_MODEL_GRAVITY, G);
  rsfd_model_add_station(m, 1.5, 0, NULL);
  rsfd_model_add_station(m, 4.0, 0, NULL);
  rsfd_model_add_spring(m, 0, RSFD_GROUND, 3e6, 0, NULL);
  rsfd_model_add_spring(m, 1, 0, 1e5, 0, NULL);
  assert_int_equal(rsfd_model_set_centred(m, 0, 1), RSFD_OK);
  assert_int_equal(rsfd_model_solve_static(m), RSFD_OK);
  double p[2], q[4];
  assert_int_equal(rsfd_model_get_preload(m, 0, p), RSFD_OK);
  assert_close(p[1], 5.5 * G, 1e-12, 0);
  assert_int_equal(rsfd_model_get_preload(m, 1, p), RSFD_OK);
  assert_true(p[0] == 0 && p[1] == 0);
  assert_int_equal(rsfd_model_set_centred(m, 0, 0), RSFD_OK);
  assert_int_equal(rsfd_model_get_preload(m, 0, p), RSFD_OK);
  assert_true(p[0] == 0 && p[1] == 0);
  assert_int_equal(rsfd_model_solve_static(m), RSFD_OK);
  assert_int_equal(rsfd_model_get_preload(m, 0, p), RSFD_OK);
  assert_true(p[0] == 0 && p[1] == 0);
  rsfd_model_get_static(m, q, 4);
  assert_close(q[1], -5.5 * G / 3e6, 1e-12, 0);
  assert_close(q[3], -5.5 * G / 3e6 - 4.0 * G / 1e5, 1e-12, 0);
}

/* ---- growth ------------------------------------------------------------------ */

/* 100 stations (mass i + 1), 100 springs (station i to ground, k = 1e5
 * (i + 1)), 50 elements of every kind, all named, grown one by one from an
 * empty model: indices, counts, names and getters stay consistent, and the
 * static solve (elements off, gravity on) gives each station its own sag
 * -m g / k = -(i + 1) g / (1e5 (i + 1)) = -g / 1e5. */
static void grows_past_capacity(void **state) {
  rsfd_model *m = *state;
  enum { NS = 100, NSP = 100, NE = 50 };
  char name[RSFD_NAME_MAX];
  int idx;
  for (int i = 0; i < NS; ++i) {
    assert_int_equal(rsfd_model_add_station(m, i + 1.0, 0.5 * i, &idx), RSFD_OK);
    assert_int_equal(idx, i);
    snprintf(name, sizeof name, "s%d", i);
    assert_int_equal(rsfd_model_set_name(m, RSFD_ITEM_STATION, i, name), RSFD_OK);
    if (i % 7 == 0) assert_int_equal(rsfd_model_add_force(m, i, i, -i), RSFD_OK);
  }
  for (int i = 0; i < NSP; ++i) {
    assert_int_equal(rsfd_model_add_spring(m, i, RSFD_GROUND, 1e5 * (i + 1), i, &idx), RSFD_OK);
    assert_int_equal(idx, i);
    snprintf(name, sizeof name, "k%d", i);
    assert_int_equal(rsfd_model_set_name(m, RSFD_ITEM_SPRING, i, name), RSFD_OK);
  }
  for (int i = 0; i < 20; ++i)
    assert_int_equal(rsfd_model_add_unbalance(m, i, i, 1e-6 * i, 0.1 * i, &idx), RSFD_OK);
  rsfd_bearing *b;
  rsfd_sfd *s;
  rsfd_coupling *c;
  rsfd_rub *r;
  rsfd_misalign2x *x;
  forces_create(&b, &s, &c, &r, &x);
  int calls = 0;
  for (int i = 0; i < NE; ++i) {
    const int st = i % NS, st2 = (i + 1) % NS;
    const int us[2] = {st, st2};
    switch (i % 6) {
      case 0:
        rsfd_bearing_set(b, RSFD_BEARING_BALLS, 1 + i);
        assert_int_equal(rsfd_model_add_bearing(m, b, st, st2, &idx), RSFD_OK);
        break;
      case 1: assert_int_equal(rsfd_model_add_sfd(m, s, st, RSFD_GROUND, &idx), RSFD_OK); break;
      case 2: assert_int_equal(rsfd_model_add_coupling(m, c, st, st2, &idx), RSFD_OK); break;
      case 3: assert_int_equal(rsfd_model_add_rub(m, r, st, &idx), RSFD_OK); break;
      case 4: assert_int_equal(rsfd_model_add_misalign2x(m, x, st, &idx), RSFD_OK); break;
      default:
        assert_int_equal(rsfd_model_add_user_force(m, us, 2, count_calls, &calls, &idx),
                         RSFD_OK);
    }
    assert_int_equal(idx, i);
    snprintf(name, sizeof name, "e%d", i);
    assert_int_equal(rsfd_model_set_name(m, RSFD_ITEM_ELEMENT, i, name), RSFD_OK);
  }
  forces_destroy(b, s, c, r, x);
  assert_int_equal(rsfd_model_station_count(m), NS);
  assert_int_equal(rsfd_model_spring_count(m), NSP);
  assert_int_equal(rsfd_model_unbalance_count(m), 20);
  assert_int_equal(rsfd_model_element_count(m), NE);
  for (int i = 0; i < NS; ++i) {
    double mass, damp, f[2];
    assert_int_equal(rsfd_model_get_station(m, i, &mass, &damp), RSFD_OK);
    assert_true(mass == i + 1.0 && damp == 0.5 * i);
    snprintf(name, sizeof name, "s%d", i);
    assert_string_equal(rsfd_model_get_name(m, RSFD_ITEM_STATION, i), name);
    assert_int_equal(rsfd_model_find(m, RSFD_ITEM_STATION, name), i);
    rsfd_model_get_force(m, i, f);
    assert_true(f[0] == (i % 7 ? 0 : i) && f[1] == (i % 7 ? 0 : -i));
  }
  for (int i = 0; i < NSP; ++i) {
    int a, bb;
    double k, cc;
    assert_int_equal(rsfd_model_get_spring(m, i, &a, &bb, &k, &cc), RSFD_OK);
    assert_true(a == i && bb == RSFD_GROUND && k == 1e5 * (i + 1) && cc == i);
    snprintf(name, sizeof name, "k%d", i);
    assert_int_equal(rsfd_model_find(m, RSFD_ITEM_SPRING, name), i);
  }
  for (int i = 0; i < 20; ++i) {
    int st;
    double um, ue, up;
    rsfd_model_get_unbalance(m, i, &st, &um, &ue, &up);
    assert_true(st == i && um == i && ue == 1e-6 * i && up == 0.1 * i);
  }
  static const int KIND[6] = {RSFD_ELEMENT_BEARING, RSFD_ELEMENT_SFD, RSFD_ELEMENT_COUPLING,
                              RSFD_ELEMENT_RUB, RSFD_ELEMENT_MISALIGN2X, RSFD_ELEMENT_USER};
  for (int i = 0; i < NE; ++i) {
    int st[2];
    rsfd_element_kind k;
    assert_int_equal(rsfd_model_get_element_kind(m, i, &k), RSFD_OK);
    assert_int_equal(k, KIND[i % 6]);
    rsfd_model_element_stations(m, i, st);
    assert_int_equal(st[0], i % NS);
    const int has_second = KIND[i % 6] == RSFD_ELEMENT_BEARING ||
                           KIND[i % 6] == RSFD_ELEMENT_COUPLING || KIND[i % 6] == RSFD_ELEMENT_USER;
    assert_int_equal(st[1], has_second ? (i + 1) % NS : RSFD_GROUND);
    snprintf(name, sizeof name, "e%d", i);
    assert_int_equal(rsfd_model_find(m, RSFD_ITEM_ELEMENT, name), i);
    if (i % 6 == 0) {
      double n;
      rsfd_bearing_get(rsfd_model_bearing(m, i), RSFD_BEARING_BALLS, &n);
      assert_true(n == 1 + i);
    }
    assert_int_equal(rsfd_model_set_element_enabled(m, i, 0), RSFD_OK);
  }
  /* the static solution has room for every station: sag -g / 1e5 plus the
   * constant force F / k at every 7th station */
  assert_int_equal(rsfd_model_set(m, RSFD_MODEL_GRAVITY, G), RSFD_OK);
  assert_int_equal(rsfd_model_solve_static(m), RSFD_OK);
  assert_int_equal(calls, 0);
  double q[2 * NS];
  assert_int_equal(rsfd_model_get_static(m, q, 2 * NS), RSFD_OK);
  for (int i = 0; i < NS; ++i) {
    const double k = 1e5 * (i + 1), fx = i % 7 ? 0 : i, fy = i % 7 ? 0 : -i;
    assert_close(q[2 * i], fx / k, 1e-10, 1e-15);
    assert_close(q[2 * i + 1], (fy - (i + 1) * G) / k, 1e-10, 0);
  }
  /* a clone of the grown model is as consistent */
  rsfd_model *cl;
  assert_int_equal(rsfd_model_clone(m, &cl), RSFD_OK);
  assert_int_equal(rsfd_model_find(cl, RSFD_ITEM_STATION, "s99"), 99);
  assert_int_equal(rsfd_model_find(cl, RSFD_ITEM_SPRING, "k99"), 99);
  assert_int_equal(rsfd_model_find(cl, RSFD_ITEM_ELEMENT, "e49"), 49);
  assert_int_equal(rsfd_model_add_station(cl, 1.0, 0.0, &idx), RSFD_OK);
  assert_int_equal(idx, NS);
  double q2[2 * NS + 2];
  assert_int_equal(rsfd_model_get_static(cl, q2, 2 * NS + 2), RSFD_OK);
  assert_memory_equal(q2, q, sizeof q);
  assert_true(q2[2 * NS] == 0 && q2[2 * NS + 1] == 0);
  rsfd_model_destroy(cl);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(create_destroy),
      cmocka_unit_test_setup_teardown(parameter_defaults, setup, teardown),
      cmocka_unit_test_setup_teardown(parameter_bounds, setup, teardown),
      cmocka_unit_test_setup_teardown(parameter_rejects, setup, teardown),
      cmocka_unit_test_setup_teardown(stations_add_get_set, setup, teardown),
      cmocka_unit_test_setup_teardown(stations_rejects, setup, teardown),
      cmocka_unit_test_setup_teardown(stations_centred, setup, teardown),
      cmocka_unit_test_setup_teardown(springs_add_get_set, setup, teardown),
      cmocka_unit_test_setup_teardown(springs_rejects, setup, teardown),
      cmocka_unit_test_setup_teardown(unbalances, setup, teardown),
      cmocka_unit_test_setup_teardown(constant_forces, setup, teardown),
      cmocka_unit_test_setup_teardown(elements_are_copies, setup, teardown),
      cmocka_unit_test_setup_teardown(element_kinds_and_flags, setup, teardown),
      cmocka_unit_test_setup_teardown(element_rejects, setup, teardown),
      cmocka_unit_test_setup_teardown(user_element_rejects, setup, teardown),
      cmocka_unit_test_setup_teardown(user_stations_copied, setup, teardown),
      cmocka_unit_test_setup_teardown(names_set_get_find, setup, teardown),
      cmocka_unit_test_setup_teardown(names_invalid, setup, teardown),
      cmocka_unit_test_setup_teardown(names_unique_per_kind, setup, teardown),
      cmocka_unit_test(clone_copies_everything),
      cmocka_unit_test(clone_is_deep),
      cmocka_unit_test(clone_shares_user_callback),
      cmocka_unit_test_setup_teardown(static_getters_reject, setup, teardown),
      cmocka_unit_test_setup_teardown(uncentring_clears_preload, setup, teardown),
      cmocka_unit_test_setup_teardown(grows_past_capacity, setup, teardown),
  };
  return cmocka_run_group_tests_name("model", tests, NULL, NULL);
}
