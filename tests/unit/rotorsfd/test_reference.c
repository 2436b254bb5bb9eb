/* The paper's reference model (reference.h) against the table of
 * docs/model.md ("Table of values"): its stations, springs, unbalances,
 * parameters and elements in each fault state, the damper design calls, and
 * the static preloads docs/model.md quotes. Items are found by the names
 * reference.h documents, so the checks do not depend on the order elements
 * and springs were added in. */
#include "rotorsfd/model.h"
#include "rotorsfd/reference.h"
#include "rotorsfd/status.h"
#include "test_util.h"

#define G 9.81

static const rsfd_reference_state STATES[3] = {RSFD_STATE_NORMAL, RSFD_STATE_MISALIGNMENT,
                                               RSFD_STATE_MISALIGNMENT_RUBBING};

static rsfd_model *make(rsfd_reference_state s, const rsfd_reference_design *d) {
  rsfd_model *m = NULL;
  assert_int_equal(rsfd_reference_create(&m, s, d), RSFD_OK);
  assert_non_null(m);
  return m;
}

static int elem(const rsfd_model *m, const char *name) {
  const int i = rsfd_model_find(m, RSFD_ITEM_ELEMENT, name);
  if (i < 0) fail_msg("the reference model has no element \"%s\"", name);
  return i;
}
static int spring(const rsfd_model *m, const char *name) {
  const int i = rsfd_model_find(m, RSFD_ITEM_SPRING, name);
  if (i < 0) fail_msg("the reference model has no spring \"%s\"", name);
  return i;
}

/* docs/model.md's station table ("Rotor"): names in the order of the paper's M and C
 * (indices 0..9), masses 1, 15, 1, 1, 1, 1, 12, 1, 1, 1 kg, damping to
 * ground Cz = 2100 at the shaft stations, Cp = 1500 at the disks, 0 at the
 * coupling hubs and outer rings; only the outer rings Mo1, Mo2 are centred
 * ("the dampers stay centred"). No constant forces of the caller's. The same
 * in every fault state. */
static void stations(void **state) {
  (void)state;
  static const char *NAME[10] = {"Ms1", "Md1", "Ms2", "Ms3", "Ms4",
                                 "Ms5", "Md2", "Ms6", "Mo1", "Mo2"};
  static const double MASS[10] = {1, 15, 1, 1, 1, 1, 12, 1, 1, 1};
  static const double DAMP[10] = {2100, 1500, 2100, 0, 0, 2100, 1500, 2100, 0, 0};
  for (int s = 0; s < 3; ++s) {
    rsfd_model *m = make(STATES[s], NULL);
    assert_int_equal(rsfd_model_station_count(m), 10);
    for (int i = 0; i < 10; ++i) {
      double mass, damp, f[2];
      int c;
      assert_string_equal(rsfd_model_get_name(m, RSFD_ITEM_STATION, i), NAME[i]);
      assert_int_equal(rsfd_model_find(m, RSFD_ITEM_STATION, NAME[i]), i);
      assert_int_equal(rsfd_model_get_station(m, i, &mass, &damp), RSFD_OK);
      assert_true(mass == MASS[i]);
      assert_true(damp == DAMP[i]);
      assert_int_equal(rsfd_model_get_centred(m, i, &c), RSFD_OK);
      assert_int_equal(c, i >= 8);
      assert_int_equal(rsfd_model_get_force(m, i, f), RSFD_OK);
      assert_true(f[0] == 0 && f[1] == 0);
    }
    rsfd_model_destroy(m);
  }
}

/* docs/model.md ("Rotor", below the table): shaft springs k = 2.5e7 N/m between consecutive
 * stations 0-1, ..., 6-7 (k01 .. k67), squirrel cages Ka = 3e6 N/m from Mo1
 * (8) and Mo2 (9) to ground (cage1, cage2), nothing else; C is diagonal, so
 * the springs carry no dashpot. Unbalances: 15 kg x 1e-5 m at Md1 and
 * 12 kg x 5e-6 m at Md2, phase 0. Speed 1000 rad/s, gravity 9.81 m/s^2,
 * response disk 1 (station 1) in y. */
static void springs_unbalances_parameters(void **state) {
  (void)state;
  for (int s = 0; s < 3; ++s) {
    rsfd_model *m = make(STATES[s], NULL);
    assert_int_equal(rsfd_model_spring_count(m), 9);
    for (int i = 0; i < 7; ++i) {
      char name[4] = {'k', (char)('0' + i), (char)('1' + i), 0};
      int a, b;
      double k, c;
      assert_int_equal(rsfd_model_get_spring(m, spring(m, name), &a, &b, &k, &c), RSFD_OK);
      assert_int_equal(a, i);
      assert_int_equal(b, i + 1);
      assert_true(k == 2.5e7);
      assert_true(c == 0.0);
    }
    const char *cage[2] = {"cage1", "cage2"};
    for (int i = 0; i < 2; ++i) {
      int a, b;
      double k, c;
      assert_int_equal(rsfd_model_get_spring(m, spring(m, cage[i]), &a, &b, &k, &c), RSFD_OK);
      assert_int_equal(a, 8 + i);
      assert_int_equal(b, RSFD_GROUND);
      assert_true(k == 3e6);
      assert_true(c == 0.0);
    }
    assert_int_equal(rsfd_model_unbalance_count(m), 2);
    int seen1 = 0, seen6 = 0;
    for (int i = 0; i < 2; ++i) {
      int st;
      double um, ue, up;
      assert_int_equal(rsfd_model_get_unbalance(m, i, &st, &um, &ue, &up), RSFD_OK);
      assert_true(up == 0.0);
      if (st == 1) {
        seen1++;
        assert_true(um == 15.0 && ue == 1e-5);
      } else {
        assert_int_equal(st, 6);
        seen6++;
        assert_true(um == 12.0 && ue == 5e-6);
      }
    }
    assert_true(seen1 == 1 && seen6 == 1);
    double v;
    rsfd_model_get(m, RSFD_MODEL_SPEED, &v);
    assert_true(v == 1000.0);
    rsfd_model_get(m, RSFD_MODEL_GRAVITY, &v);
    assert_true(v == 9.81);
    rsfd_model_get(m, RSFD_MODEL_RESPONSE_STATION, &v);
    assert_true(v == 1);
    rsfd_model_get(m, RSFD_MODEL_RESPONSE_DIRECTION, &v);
    assert_true(v == 1);
    rsfd_model_destroy(m);
  }
}

/* The six elements, between the stations docs/model.md gives: ball bearings
 * Ms1-Mo1 and Ms6-Mo2, dampers Mo1 and Mo2 in grounded housings, the gear
 * coupling Ms3 (hub A) - Ms4 (hub B), the rub at Md1. The static solve is
 * the gravity-only equilibrium without the misalignment preload: bearings
 * and dampers take part, the coupling (static flag 0) and rub do not. The
 * fault state switches only the coupling and the rub (docs/model.md, "Force elements"). */
static void elements_per_state(void **state) {
  (void)state;
  const struct {
    const char *name;
    int kind, s0, s1, in_static;
    int on[3]; /* enabled in normal, misalignment, misalignment-rubbing */
  } E[6] = {
      {"bearing1", RSFD_ELEMENT_BEARING, 0, 8, 1, {1, 1, 1}},
      {"bearing2", RSFD_ELEMENT_BEARING, 7, 9, 1, {1, 1, 1}},
      {"sfd1", RSFD_ELEMENT_SFD, 8, RSFD_GROUND, 1, {1, 1, 1}},
      {"sfd2", RSFD_ELEMENT_SFD, 9, RSFD_GROUND, 1, {1, 1, 1}},
      {"coupling", RSFD_ELEMENT_COUPLING, 3, 4, 0, {0, 1, 1}},
      {"rub", RSFD_ELEMENT_RUB, 1, RSFD_GROUND, 0, {0, 0, 1}},
  };
  for (int s = 0; s < 3; ++s) {
    rsfd_model *m = make(STATES[s], NULL);
    assert_int_equal(rsfd_model_element_count(m), 6);
    for (int i = 0; i < 6; ++i) {
      const int e = elem(m, E[i].name);
      int st[2], en, is;
      rsfd_element_kind k;
      assert_int_equal(rsfd_model_get_element_kind(m, e, &k), RSFD_OK);
      assert_int_equal(k, E[i].kind);
      assert_int_equal(rsfd_model_element_stations(m, e, st), RSFD_OK);
      assert_int_equal(st[0], E[i].s0);
      assert_int_equal(st[1], E[i].s1);
      assert_int_equal(rsfd_model_get_element_static(m, e, &is), RSFD_OK);
      assert_int_equal(is, E[i].in_static);
      assert_int_equal(rsfd_model_get_element_enabled(m, e, &en), RSFD_OK);
      if (en != E[i].on[s])
        fail_msg("state %s: element %s enabled = %d, expected %d",
                 rsfd_reference_state_name(STATES[s]),
                 E[i].name, en, E[i].on[s]);
    }
    /* set_state moves an existing model through the other states */
    for (int t = 0; t < 3; ++t) {
      assert_int_equal(rsfd_reference_set_state(m, STATES[t]), RSFD_OK);
      for (int i = 0; i < 6; ++i) {
        int en;
        rsfd_model_get_element_enabled(m, elem(m, E[i].name), &en);
        assert_int_equal(en, E[i].on[t]);
      }
    }
    rsfd_model_destroy(m);
  }
}

/* Every element's parameters are docs/model.md's defaults: bearing n = 7,
 * Cb = 5e9 N/m^1.5, gamma = 3e-6 m, alpha = 0, Ri = 0.02 m, Ro = 0.03 m;
 * damper Rs = 0.03 m, L = 0.011 m, c = 8e-5 m, mu = 0.02 Pa s; coupling
 * z = 14, Li = 3.07e-3 m, R = 6.95e-2 m, T = 1000 N m, e0 = (0, 3e-4) m,
 * KLi = 1e5 N/m; rub ks = 5e7 N/m, delta = 1e-5 m, f = 0.1. */
static void element_parameters(void **state) {
  (void)state;
  rsfd_model *m = make(RSFD_STATE_MISALIGNMENT_RUBBING, NULL);
  double v;
  const char *bearings[2] = {"bearing1", "bearing2"}, *sfds[2] = {"sfd1", "sfd2"};
  for (int i = 0; i < 2; ++i) {
    const rsfd_bearing *b = rsfd_model_bearing(m, elem(m, bearings[i]));
    assert_non_null(b);
    rsfd_bearing_get(b, RSFD_BEARING_BALLS, &v);
    assert_true(v == 7);
    rsfd_bearing_get(b, RSFD_BEARING_CB, &v);
    assert_true(v == 5e9);
    rsfd_bearing_get(b, RSFD_BEARING_CLEARANCE, &v);
    assert_true(v == 3e-6);
    rsfd_bearing_get(b, RSFD_BEARING_CONTACT_ANGLE, &v);
    assert_true(v == 0);
    rsfd_bearing_get(b, RSFD_BEARING_R_INNER, &v);
    assert_true(v == 0.02);
    rsfd_bearing_get(b, RSFD_BEARING_R_OUTER, &v);
    assert_true(v == 0.03);
    /* docs/model.md, bearing: omega_cage = 0.4 omega, VC frequency 2.8 omega */
    assert_int_equal(rsfd_bearing_get_cage_ratio(b, &v), RSFD_OK);
    assert_close(v, 0.4, 1e-15, 0);
    const rsfd_sfd *s = rsfd_model_sfd(m, elem(m, sfds[i]));
    assert_non_null(s);
    rsfd_sfd_get(s, RSFD_SFD_RADIUS, &v);
    assert_true(v == 0.03);
    rsfd_sfd_get(s, RSFD_SFD_LENGTH, &v);
    assert_true(v == 0.011);
    rsfd_sfd_get(s, RSFD_SFD_CLEARANCE, &v);
    assert_true(v == 8e-5);
    rsfd_sfd_get(s, RSFD_SFD_VISCOSITY, &v);
    assert_true(v == 0.02);
    rsfd_sfd_get(s, RSFD_SFD_FILM, &v);
    assert_true(v == RSFD_SFD_PI_FILM);
  }
  const rsfd_coupling *c = rsfd_model_coupling(m, elem(m, "coupling"));
  assert_non_null(c);
  rsfd_coupling_get(c, RSFD_COUPLING_TEETH, &v);
  assert_true(v == 14);
  rsfd_coupling_get(c, RSFD_COUPLING_ARM, &v);
  assert_true(v == 3.07e-3);
  rsfd_coupling_get(c, RSFD_COUPLING_ROOT_RADIUS, &v);
  assert_true(v == 6.95e-2);
  rsfd_coupling_get(c, RSFD_COUPLING_TORQUE, &v);
  assert_true(v == 1000);
  rsfd_coupling_get(c, RSFD_COUPLING_OFFSET_X, &v);
  assert_true(v == 0);
  rsfd_coupling_get(c, RSFD_COUPLING_OFFSET_Y, &v);
  assert_true(v == 3e-4);
  for (int t = 0; t < 14; ++t) {
    assert_int_equal(rsfd_coupling_get_tooth_stiffness(c, t, &v), RSFD_OK);
    assert_true(v == 1e5);
  }
  const rsfd_rub *r = rsfd_model_rub(m, elem(m, "rub"));
  assert_non_null(r);
  rsfd_rub_get(r, RSFD_RUB_STIFFNESS, &v);
  assert_true(v == 5e7);
  rsfd_rub_get(r, RSFD_RUB_GAP, &v);
  assert_true(v == 1e-5);
  rsfd_rub_get(r, RSFD_RUB_FRICTION, &v);
  assert_true(v == 0.1);
  /* the four handles are the model's own, distinct copies */
  assert_ptr_not_equal(rsfd_model_bearing(m, elem(m, "bearing1")),
                       rsfd_model_bearing(m, elem(m, "bearing2")));
  assert_ptr_not_equal(rsfd_model_sfd(m, elem(m, "sfd1")), rsfd_model_sfd(m, elem(m, "sfd2")));
  rsfd_model_destroy(m);
}

/* ---- design ------------------------------------------------------------------ */

/* The damper design of both dampers and both cages, read through the model's
 * own getters (rsfd_reference_get_design reads one of each only). */
static void check_design_everywhere(rsfd_model *m, rsfd_reference_design d) {
  const char *sfds[2] = {"sfd1", "sfd2"}, *cages[2] = {"cage1", "cage2"};
  for (int i = 0; i < 2; ++i) {
    double c, mu, k, damp;
    const rsfd_sfd *s = rsfd_model_sfd(m, elem(m, sfds[i]));
    assert_non_null(s);
    rsfd_sfd_get(s, RSFD_SFD_CLEARANCE, &c);
    rsfd_sfd_get(s, RSFD_SFD_VISCOSITY, &mu);
    rsfd_model_get_spring(m, spring(m, cages[i]), NULL, NULL, &k, &damp);
    if (c != d.clearance || mu != d.viscosity || k != d.cage_stiffness)
      fail_msg("%s / %s: c = %g, mu = %g, Ka = %g; expected %g, %g, %g", sfds[i], cages[i], c, mu,
               k, d.clearance, d.viscosity, d.cage_stiffness);
    assert_true(damp == 0.0); /* the cage keeps its (zero) dashpot */
  }
  rsfd_reference_design g = {0, 0, 0};
  assert_int_equal(rsfd_reference_get_design(m, &g), RSFD_OK);
  assert_true(g.clearance == d.clearance && g.cage_stiffness == d.cage_stiffness &&
              g.viscosity == d.viscosity);
}

/* The paper's initial design is Table 1's {CS 8e-5 m, Ka 3e6 N/m,
 * mu 0.02 Pa s}; NULL builds with it, a given design lands on both dampers
 * and both cages, and set/get round-trip. */
static void design_round_trip(void **state) {
  (void)state;
  const rsfd_reference_design d0 = rsfd_reference_initial_design();
  assert_true(d0.clearance == 8e-5 && d0.cage_stiffness == 3e6 && d0.viscosity == 0.02);
  for (int s = 0; s < 3; ++s) {
    rsfd_model *m = make(STATES[s], NULL);
    check_design_everywhere(m, d0);
    const rsfd_reference_design d1 = {1.2e-4, 7.5e6, 0.045};
    assert_int_equal(rsfd_reference_set_design(m, &d1), RSFD_OK);
    check_design_everywhere(m, d1);
    /* the state is untouched by a design change */
    int en;
    rsfd_model_get_element_enabled(m, elem(m, "rub"), &en);
    assert_int_equal(en, STATES[s] == RSFD_STATE_MISALIGNMENT_RUBBING);
    assert_int_equal(rsfd_reference_set_design(m, &d0), RSFD_OK);
    check_design_everywhere(m, d0);
    rsfd_model_destroy(m);
  }
  const rsfd_reference_design d2 = {4e-5, 6e5, 0.005}; /* the corner of Table 1's box */
  rsfd_model *m = make(RSFD_STATE_MISALIGNMENT, &d2);
  check_design_everywhere(m, d2);
  rsfd_model_destroy(m);
  /* get_design's argument errors */
  rsfd_reference_design g;
  assert_int_equal(rsfd_reference_get_design(NULL, &g), RSFD_EINVAL);
  m = make(RSFD_STATE_NORMAL, NULL);
  assert_int_equal(rsfd_reference_get_design(m, NULL), RSFD_EINVAL);
  rsfd_model_destroy(m);
}

/* Each field must be finite and > 0: 0, negative, NaN and +-inf are
 * rejected with RSFD_EINVAL, the message names the field, and neither damper
 * nor cage changes. NULL is rejected too. create with such a design fails
 * with *out NULL. */
static void design_rejects(void **state) {
  (void)state;
  const double bad[5] = {0.0, -1.0, NAN, INFINITY, -INFINITY};
  const char *field[3] = {"clearance", "cage_stiffness", "viscosity"};
  const rsfd_reference_design d1 = {1e-4, 5e6, 0.03};
  rsfd_model *m = make(RSFD_STATE_NORMAL, &d1);
  for (int f = 0; f < 3; ++f)
    for (int k = 0; k < 5; ++k) {
      rsfd_reference_design d = d1;
      double *p = f == 0 ? &d.clearance : f == 1 ? &d.cage_stiffness : &d.viscosity;
      *p = bad[k];
      assert_int_equal(rsfd_reference_set_design(m, &d), RSFD_EINVAL);
      assert_contains(rsfd_model_errmsg(m), field[f]);
      check_design_everywhere(m, d1);
      rsfd_model *o = (rsfd_model *)&d;
      assert_int_equal(rsfd_reference_create(&o, RSFD_STATE_NORMAL, &d), RSFD_EINVAL);
      assert_null(o);
    }
  assert_int_equal(rsfd_reference_set_design(m, NULL), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "design");
  check_design_everywhere(m, d1);
  assert_int_equal(rsfd_reference_set_design(NULL, &d1), RSFD_EINVAL);
  rsfd_model_destroy(m);
}

/* ---- fault state ------------------------------------------------------------ */

/* Only the three rsfd_reference_state values are states: others are rejected by
 * create (*out NULL) and set_state (the message names the state, the flags
 * are unchanged); a NULL out or model is rejected. */
static void state_rejects(void **state) {
  (void)state;
  rsfd_model *o = (rsfd_model *)&o;
  assert_int_equal(rsfd_reference_create(&o, (rsfd_reference_state)3, NULL), RSFD_EINVAL);
  assert_null(o);
  o = (rsfd_model *)&o;
  assert_int_equal(rsfd_reference_create(&o, (rsfd_reference_state)-1, NULL), RSFD_EINVAL);
  assert_null(o);
  assert_int_equal(rsfd_reference_create(NULL, RSFD_STATE_NORMAL, NULL), RSFD_EINVAL);
  rsfd_model *m = make(RSFD_STATE_MISALIGNMENT, NULL);
  assert_int_equal(rsfd_reference_set_state(m, (rsfd_reference_state)3), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "state");
  assert_int_equal(rsfd_reference_set_state(m, (rsfd_reference_state)-1), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "state");
  int en;
  rsfd_model_get_element_enabled(m, elem(m, "coupling"), &en);
  assert_int_equal(en, 1);
  rsfd_model_get_element_enabled(m, elem(m, "rub"), &en);
  assert_int_equal(en, 0);
  assert_int_equal(rsfd_reference_set_state(NULL, RSFD_STATE_NORMAL), RSFD_EINVAL);
  rsfd_model_destroy(m);
}

/* set_state needs elements named "coupling" and "rub", set_design "sfd1",
 * "sfd2" (dampers) and springs "cage1", "cage2": without them RSFD_EINVAL, a
 * message naming a missing item, and nothing changed. */
static void missing_names(void **state) {
  (void)state;
  const rsfd_reference_design d0 = rsfd_reference_initial_design();
  rsfd_model *e;
  assert_int_equal(rsfd_model_create(&e), RSFD_OK);
  assert_int_equal(rsfd_reference_set_state(e, RSFD_STATE_NORMAL), RSFD_EINVAL);
  const char *msg = rsfd_model_errmsg(e);
  if (!strstr(msg, "coupling") && !strstr(msg, "rub"))
    fail_msg("message \"%s\" names neither \"coupling\" nor \"rub\"", msg);
  assert_int_equal(rsfd_reference_set_design(e, &d0), RSFD_EINVAL);
  msg = rsfd_model_errmsg(e);
  if (!strstr(msg, "sfd1") && !strstr(msg, "sfd2") && !strstr(msg, "cage1") &&
      !strstr(msg, "cage2"))
    fail_msg("message \"%s\" names none of sfd1, sfd2, cage1, cage2", msg);
  rsfd_reference_design g;
  assert_int_equal(rsfd_reference_get_design(e, &g), RSFD_EINVAL);
  rsfd_model_destroy(e);

  /* one name missing at a time, in a reference model: the message names
   * exactly that one, and the model is as it was */
  const struct {
    rsfd_item item;
    const char *name;
    int for_state; /* 1: set_state needs it, 0: set_design */
  } N[6] = {
      {RSFD_ITEM_ELEMENT, "coupling", 1}, {RSFD_ITEM_ELEMENT, "rub", 1},
      {RSFD_ITEM_ELEMENT, "sfd1", 0},     {RSFD_ITEM_ELEMENT, "sfd2", 0},
      {RSFD_ITEM_SPRING, "cage1", 0},     {RSFD_ITEM_SPRING, "cage2", 0},
  };
  const rsfd_reference_design d1 = {1.5e-4, 8e6, 0.04};
  for (int i = 0; i < 6; ++i) {
    rsfd_model *m = make(RSFD_STATE_MISALIGNMENT, NULL);
    const int idx = rsfd_model_find(m, N[i].item, N[i].name);
    assert_true(idx >= 0);
    assert_int_equal(rsfd_model_set_name(m, N[i].item, idx, "renamed"), RSFD_OK);
    if (N[i].for_state) {
      assert_int_equal(rsfd_reference_set_state(m, RSFD_STATE_MISALIGNMENT_RUBBING), RSFD_EINVAL);
      assert_contains(rsfd_model_errmsg(m), N[i].name);
      /* the element that was found is not switched either */
      int en;
      rsfd_model_get_element_enabled(m, N[i].name[0] == 'r' ? elem(m, "coupling") : idx, &en);
      assert_int_equal(en, 1);
      rsfd_model_get_element_enabled(m, N[i].name[0] == 'r' ? idx : elem(m, "rub"), &en);
      assert_int_equal(en, 0);
      /* set_design does not need it */
      assert_int_equal(rsfd_reference_set_design(m, &d1), RSFD_OK);
    } else {
      assert_int_equal(rsfd_reference_set_design(m, &d1), RSFD_EINVAL);
      assert_contains(rsfd_model_errmsg(m), N[i].name);
      /* neither damper nor cage changed (read directly: the renamed item
       * is at idx) */
      for (int k = 0; k < 2; ++k) {
        double c, mu, ka;
        const int se = k == 0 ? (i == 2 ? idx : elem(m, "sfd1")) : (i == 3 ? idx : elem(m, "sfd2"));
        const int sp = k == 0 ? (i == 4 ? idx : spring(m, "cage1")) : (i == 5 ? idx : spring(m, "cage2"));
        rsfd_sfd_get(rsfd_model_sfd(m, se), RSFD_SFD_CLEARANCE, &c);
        rsfd_sfd_get(rsfd_model_sfd(m, se), RSFD_SFD_VISCOSITY, &mu);
        rsfd_model_get_spring(m, sp, NULL, NULL, &ka, NULL);
        assert_true(c == d0.clearance && mu == d0.viscosity && ka == d0.cage_stiffness);
      }
      assert_int_equal(rsfd_reference_set_state(m, RSFD_STATE_NORMAL), RSFD_OK);
    }
    rsfd_model_destroy(m);
  }

  /* "sfd2" present but not a damper: rejected, nothing changed */
  rsfd_model *m = make(RSFD_STATE_NORMAL, NULL);
  const int s2 = elem(m, "sfd2"), b2 = elem(m, "bearing2");
  assert_int_equal(rsfd_model_set_name(m, RSFD_ITEM_ELEMENT, s2, "was_sfd2"), RSFD_OK);
  assert_int_equal(rsfd_model_set_name(m, RSFD_ITEM_ELEMENT, b2, "sfd2"), RSFD_OK);
  assert_int_equal(rsfd_reference_set_design(m, &d1), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "sfd2");
  double c;
  rsfd_sfd_get(rsfd_model_sfd(m, elem(m, "sfd1")), RSFD_SFD_CLEARANCE, &c);
  assert_true(c == d0.clearance);
  rsfd_model_destroy(m);
}

/* reference.h's names of the states; NULL for anything else. */
static void state_names(void **state) {
  (void)state;
  assert_string_equal(rsfd_reference_state_name(RSFD_STATE_NORMAL), "normal");
  assert_string_equal(rsfd_reference_state_name(RSFD_STATE_MISALIGNMENT), "misalignment");
  assert_string_equal(rsfd_reference_state_name(RSFD_STATE_MISALIGNMENT_RUBBING),
                      "misalignment-rubbing");
  assert_null(rsfd_reference_state_name((rsfd_reference_state)3));
  assert_null(rsfd_reference_state_name((rsfd_reference_state)-1));
  assert_null(rsfd_reference_state_name((rsfd_reference_state)100));
}

/* ---- static equilibrium ---------------------------------------------------- */

/* docs/model.md ("Rotor"): in the normal state the cage preloads are 180.3 N
 * (Mo1) and 163.1 N (Mo2), upwards; together they carry all 35 kg. The outer
 * rings are held at their damper centres, so neither Ka nor the dampers
 * carry static load (a centred station's dofs are fixed; Ka and the damper
 * act only on them): two designs at opposite corners of Table 1's box give
 * the same equilibrium (to 1e-12), and each damper's static force is 0. */
static void static_preloads_independent_of_design(void **state) {
  (void)state;
  const rsfd_reference_design lo = {4e-5, 6e5, 0.005}, hi = {2e-4, 1e7, 0.05};
  double p[2][2][2], q[2][20];
  for (int k = 0; k < 2; ++k) {
    rsfd_model *m = make(RSFD_STATE_NORMAL, k ? &hi : &lo);
    assert_int_equal(rsfd_model_solve_static(m), RSFD_OK);
    assert_int_equal(rsfd_model_get_preload(m, 8, p[k][0]), RSFD_OK);
    assert_int_equal(rsfd_model_get_preload(m, 9, p[k][1]), RSFD_OK);
    assert_int_equal(rsfd_model_get_static(m, q[k], 20), RSFD_OK);
    assert_close(p[k][0][1], 180.3, 5e-4, 0);
    assert_close(p[k][1][1], 163.1, 5e-4, 0);
    assert_close(p[k][0][1] + p[k][1][1], 35.0 * G, 1e-10, 0);
    /* no net x load; each x preload alone need not vanish (about 0.03 N: the
     * 7 balls at their t = 0 angles are not symmetric about y, so the shaft
     * chain carries a small x force from one bearing to the other) */
    assert_true(fabs(p[k][0][0] + p[k][1][0]) < 1e-9);
    assert_true(q[k][16] == 0 && q[k][17] == 0 && q[k][18] == 0 && q[k][19] == 0);
    const char *sfds[2] = {"sfd1", "sfd2"};
    for (int i = 0; i < 2; ++i) {
      double f[2] = {1, 1};
      assert_int_equal(rsfd_model_get_static_element_force(m, elem(m, sfds[i]), f), RSFD_OK);
      assert_true(f[0] == 0 && f[1] == 0);
    }
    rsfd_model_destroy(m);
  }
  for (int s = 0; s < 2; ++s)
    for (int d = 0; d < 2; ++d) assert_close(p[1][s][d], p[0][s][d], 1e-12, 1e-9);
  for (int i = 0; i < 20; ++i) assert_close(q[1][i], q[0][i], 1e-12, 1e-15);
  /* the solution is not trivially zero: disk 1 sags (docs/model.md: 1.77e-5 m) */
  assert_close(q[0][3], -1.77e-5, 3e-3, 0);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(stations),
      cmocka_unit_test(springs_unbalances_parameters),
      cmocka_unit_test(elements_per_state),
      cmocka_unit_test(element_parameters),
      cmocka_unit_test(design_round_trip),
      cmocka_unit_test(design_rejects),
      cmocka_unit_test(state_rejects),
      cmocka_unit_test(missing_names),
      cmocka_unit_test(state_names),
      cmocka_unit_test(static_preloads_independent_of_design),
  };
  return cmocka_run_group_tests_name("reference", tests, NULL, NULL);
}
