/* Model files (model_file.h): exact round trips, the shipped reference model,
 * and the error messages (file, line or JSON path). */
#define _POSIX_C_SOURCE 200809L /* mkstemp, close, unlink */

#include <float.h>
#include <stdlib.h>
#include <unistd.h>

#include <jansson.h>

#include "rotorsfd/model_file.h"
#include "rotorsfd/reference.h"
#include "rotorsfd/status.h"
#include "test_util.h"

#ifndef RSFD_SOURCE_DIR
#error "RSFD_SOURCE_DIR (the source tree) must be defined by the build"
#endif
#define REFERENCE_JSON RSFD_SOURCE_DIR "/examples/models/reference.json"

/* Highest parameter id probed on each handle: the comparisons below find every
 * parameter there is, present and future, by asking for ids 1..PARAM_PROBE. */
#define PARAM_PROBE 64

/* ---- helpers ----------------------------------------------------------------- */

/* a and b are the same double, -0 and +0 told apart */
#define assert_same(a, b)                                                              \
  do {                                                                                 \
    double x_ = (a), y_ = (b);                                                         \
    if (!(x_ == y_ && signbit(x_) == signbit(y_)))                                     \
      fail_msg("%s = %.17g differs from %s = %.17g", #a, x_, #b, y_);                  \
  } while (0)

/* A temporary file name (the file exists, empty); free with remove_temp. */
static char *temp_path(void) {
  const char *dir = getenv("TMPDIR");
  if (!dir || !*dir) dir = "/tmp";
  char *p = malloc(strlen(dir) + 32);
  assert_non_null(p);
  sprintf(p, "%s/rsfd_model_XXXXXX", dir);
  int fd = mkstemp(p);
  assert_true(fd >= 0);
  close(fd);
  return p;
}

static void remove_temp(char *p) {
  unlink(p);
  free(p);
}

static char *read_text(const char *path) {
  FILE *f = fopen(path, "rb");
  assert_non_null(f);
  size_t cap = 4096, n = 0;
  char *s = malloc(cap);
  assert_non_null(s);
  for (size_t r; (r = fread(s + n, 1, cap - n - 1, f)) > 0;) {
    n += r;
    if (n + 1 == cap) {
      cap *= 2;
      s = realloc(s, cap);
      assert_non_null(s);
    }
  }
  fclose(f);
  s[n] = 0;
  return s;
}

static void write_text(const char *path, const char *text) {
  FILE *f = fopen(path, "wb");
  assert_non_null(f);
  assert_int_equal(fputs(text, f) >= 0, 1);
  assert_int_equal(fclose(f), 0);
}

static int handle_get(rsfd_model *m, int kind, int i, int p, double *v) {
  switch (kind) {
    case RSFD_ELEMENT_BEARING: return rsfd_bearing_get(rsfd_model_bearing(m, i), p, v);
    case RSFD_ELEMENT_SFD: return rsfd_sfd_get(rsfd_model_sfd(m, i), p, v);
    case RSFD_ELEMENT_COUPLING: return rsfd_coupling_get(rsfd_model_coupling(m, i), p, v);
    case RSFD_ELEMENT_RUB: return rsfd_rub_get(rsfd_model_rub(m, i), p, v);
    case RSFD_ELEMENT_MISALIGN2X:
      return rsfd_misalign2x_get(rsfd_model_misalign2x(m, i), p, v);
    default: return RSFD_EINVAL;
  }
}

static void assert_names_equal(rsfd_model *a, rsfd_model *b, rsfd_item item, int i) {
  const char *na = rsfd_model_get_name(a, item, i), *nb = rsfd_model_get_name(b, item, i);
  assert_non_null(na);
  assert_non_null(nb);
  assert_string_equal(na, nb);
}

/* Every getter of a and b gives the same value. */
static void assert_models_equal(rsfd_model *a, rsfd_model *b) {
  for (int p = 1; p <= PARAM_PROBE; ++p) {
    double va = 0, vb = 0;
    const int ra = rsfd_model_get(a, (rsfd_model_param)p, &va);
    assert_int_equal(ra, rsfd_model_get(b, (rsfd_model_param)p, &vb));
    if (ra == RSFD_OK) assert_same(va, vb);
  }
  const int nst = rsfd_model_station_count(a);
  assert_int_equal(nst, rsfd_model_station_count(b));
  for (int i = 0; i < nst; ++i) {
    double ma, da, mb, db, fa[2], fb[2];
    int ca, cb;
    assert_int_equal(rsfd_model_get_station(a, i, &ma, &da), RSFD_OK);
    assert_int_equal(rsfd_model_get_station(b, i, &mb, &db), RSFD_OK);
    assert_same(ma, mb);
    assert_same(da, db);
    assert_int_equal(rsfd_model_get_centred(a, i, &ca), RSFD_OK);
    assert_int_equal(rsfd_model_get_centred(b, i, &cb), RSFD_OK);
    assert_int_equal(ca, cb);
    assert_int_equal(rsfd_model_get_force(a, i, fa), RSFD_OK);
    assert_int_equal(rsfd_model_get_force(b, i, fb), RSFD_OK);
    assert_same(fa[0], fb[0]);
    assert_same(fa[1], fb[1]);
    assert_names_equal(a, b, RSFD_ITEM_STATION, i);
  }
  const int nsp = rsfd_model_spring_count(a);
  assert_int_equal(nsp, rsfd_model_spring_count(b));
  for (int i = 0; i < nsp; ++i) {
    int a0, a1, b0, b1;
    double ka, da, kb, db;
    assert_int_equal(rsfd_model_get_spring(a, i, &a0, &a1, &ka, &da), RSFD_OK);
    assert_int_equal(rsfd_model_get_spring(b, i, &b0, &b1, &kb, &db), RSFD_OK);
    assert_int_equal(a0, b0);
    assert_int_equal(a1, b1);
    assert_same(ka, kb);
    assert_same(da, db);
    assert_names_equal(a, b, RSFD_ITEM_SPRING, i);
  }
  const int nub = rsfd_model_unbalance_count(a);
  assert_int_equal(nub, rsfd_model_unbalance_count(b));
  for (int i = 0; i < nub; ++i) {
    int sa, sb;
    double ma, ea, pa, mb, eb, pb;
    assert_int_equal(rsfd_model_get_unbalance(a, i, &sa, &ma, &ea, &pa), RSFD_OK);
    assert_int_equal(rsfd_model_get_unbalance(b, i, &sb, &mb, &eb, &pb), RSFD_OK);
    assert_int_equal(sa, sb);
    assert_same(ma, mb);
    assert_same(ea, eb);
    assert_same(pa, pb);
  }
  const int nel = rsfd_model_element_count(a);
  assert_int_equal(nel, rsfd_model_element_count(b));
  for (int i = 0; i < nel; ++i) {
    rsfd_element_kind kind, kind_b;
    assert_int_equal(rsfd_model_get_element_kind(a, i, &kind), RSFD_OK);
    assert_int_equal(rsfd_model_get_element_kind(b, i, &kind_b), RSFD_OK);
    assert_int_equal(kind, kind_b);
    int sa[2], sb[2], ea, eb, ta, tb;
    assert_int_equal(rsfd_model_element_stations(a, i, sa), RSFD_OK);
    assert_int_equal(rsfd_model_element_stations(b, i, sb), RSFD_OK);
    assert_int_equal(sa[0], sb[0]);
    assert_int_equal(sa[1], sb[1]);
    assert_int_equal(rsfd_model_get_element_enabled(a, i, &ea), RSFD_OK);
    assert_int_equal(rsfd_model_get_element_enabled(b, i, &eb), RSFD_OK);
    assert_int_equal(ea, eb);
    assert_int_equal(rsfd_model_get_element_static(a, i, &ta), RSFD_OK);
    assert_int_equal(rsfd_model_get_element_static(b, i, &tb), RSFD_OK);
    assert_int_equal(ta, tb);
    assert_names_equal(a, b, RSFD_ITEM_ELEMENT, i);
    int found = 0;
    for (int p = 1; p <= PARAM_PROBE; ++p) {
      double va = 0, vb = 0;
      const int ra = handle_get(a, kind, i, p, &va);
      assert_int_equal(ra, handle_get(b, kind, i, p, &vb));
      if (ra == RSFD_OK) {
        assert_same(va, vb);
        ++found;
      }
    }
    assert_true(found >= 3); /* every kind has at least three parameters */
    if (kind == RSFD_ELEMENT_COUPLING) {
      const rsfd_coupling *ca = rsfd_model_coupling(a, i), *cb = rsfd_model_coupling(b, i);
      double z;
      assert_int_equal(rsfd_coupling_get(ca, RSFD_COUPLING_TEETH, &z), RSFD_OK);
      for (int t = 0; t < (int)z; ++t) {
        double ka, kb;
        assert_int_equal(rsfd_coupling_get_tooth_stiffness(ca, t, &ka), RSFD_OK);
        assert_int_equal(rsfd_coupling_get_tooth_stiffness(cb, t, &kb), RSFD_OK);
        assert_same(ka, kb);
      }
    }
  }
  const int nfs = rsfd_model_state_count(a);
  assert_int_equal(nfs, rsfd_model_state_count(b));
  for (int i = 0; i < nfs; ++i) {
    assert_string_equal(rsfd_model_get_state_name(a, i), rsfd_model_get_state_name(b, i));
    for (int e = 0; e < nel; ++e) {
      int ea = -7, eb = -7;
      assert_int_equal(rsfd_model_get_state_element(a, i, e, &ea), RSFD_OK);
      assert_int_equal(rsfd_model_get_state_element(b, i, e, &eb), RSFD_OK);
      assert_int_equal(ea, eb);
    }
  }
}

/* save m, load it back, compare; the re-saved file is byte-identical */
static void round_trip(rsfd_model *m) {
  char *p1 = temp_path(), *p2 = temp_path();
  char msg[RSFD_MODEL_FILE_MSG_MAX];
  rsfd_model *back = NULL;
  assert_int_equal(rsfd_model_save_json(m, p1), RSFD_OK);
  const int rc = rsfd_model_load_json(&back, p1, msg);
  if (rc != RSFD_OK) fail_msg("loading the saved model: %s", msg);
  assert_string_equal(msg, "");
  assert_models_equal(m, back);
  assert_int_equal(rsfd_model_save_json(back, p2), RSFD_OK);
  char *t1 = read_text(p1), *t2 = read_text(p2);
  assert_string_equal(t1, t2);
  free(t1);
  free(t2);
  rsfd_model_destroy(back);
  remove_temp(p1);
  remove_temp(p2);
}

/* ---- round trips ------------------------------------------------------------- */

/* A model with every kind of item and non-default, awkward values. */
static rsfd_model *full_model(void) {
  rsfd_model *m;
  int idx;
  assert_int_equal(rsfd_model_create(&m), RSFD_OK);
  assert_int_equal(rsfd_model_set(m, RSFD_MODEL_SPEED, 1234.5678901234567), RSFD_OK);
  assert_int_equal(rsfd_model_set(m, RSFD_MODEL_GRAVITY, 0.1), RSFD_OK);
  assert_int_equal(rsfd_model_set(m, RSFD_MODEL_RESPONSE_STATION, 3), RSFD_OK);
  assert_int_equal(rsfd_model_set(m, RSFD_MODEL_RESPONSE_DIRECTION, 0), RSFD_OK);
  const double mass[6] = {1.0 / 3.0, 2.0, 0.7, 1e-300, DBL_MAX, 5.5};
  const double damp[6] = {0.1, 0, 1e300, 2100, DBL_MIN, 4.9406564584124654e-324};
  for (int i = 0; i < 6; ++i) {
    assert_int_equal(rsfd_model_add_station(m, mass[i], damp[i], &idx), RSFD_OK);
    assert_int_equal(idx, i);
  }
  /* station 3 stays unnamed (the response station: written as an index) */
  assert_int_equal(rsfd_model_set_name(m, RSFD_ITEM_STATION, 0, "A"), RSFD_OK);
  assert_int_equal(rsfd_model_set_name(m, RSFD_ITEM_STATION, 1, "disk-1"), RSFD_OK);
  assert_int_equal(rsfd_model_set_name(m, RSFD_ITEM_STATION, 2, "ring_2"), RSFD_OK);
  assert_int_equal(rsfd_model_set_name(m, RSFD_ITEM_STATION, 4, "0123456789012345678901234567890"),
                   RSFD_OK);
  assert_int_equal(rsfd_model_set_centred(m, 2, 1), RSFD_OK);
  assert_int_equal(rsfd_model_set_centred(m, 5, 1), RSFD_OK);

  assert_int_equal(rsfd_model_add_spring(m, 0, 1, 2.5e7, 0.3, &idx), RSFD_OK);
  assert_int_equal(rsfd_model_set_name(m, RSFD_ITEM_SPRING, idx, "shaft"), RSFD_OK);
  assert_int_equal(rsfd_model_add_spring(m, 3, 4, 1.0 / 7.0, 0, NULL), RSFD_OK); /* unnamed */
  assert_int_equal(rsfd_model_add_spring(m, 2, RSFD_GROUND, 3e6, 12.5, &idx), RSFD_OK);
  assert_int_equal(rsfd_model_set_name(m, RSFD_ITEM_SPRING, idx, "cage"), RSFD_OK);
  assert_int_equal(rsfd_model_add_spring(m, 3, RSFD_GROUND, 0, 0, NULL), RSFD_OK);

  assert_int_equal(rsfd_model_add_unbalance(m, 1, 15, 1e-5, -0.0, NULL), RSFD_OK);
  assert_int_equal(rsfd_model_add_unbalance(m, 3, 0.125, 3.3e-6, 2.0943951023931953, NULL),
                   RSFD_OK);
  assert_int_equal(rsfd_model_add_force(m, 1, 0.1, 0.2), RSFD_OK);
  assert_int_equal(rsfd_model_add_force(m, 1, 0.2, -7), RSFD_OK);
  assert_int_equal(rsfd_model_add_force(m, 3, 0, -1e-9), RSFD_OK);

  rsfd_bearing *b;
  assert_int_equal(rsfd_bearing_create(&b), RSFD_OK);
  assert_int_equal(rsfd_bearing_set(b, RSFD_BEARING_BALLS, 11), RSFD_OK);
  assert_int_equal(rsfd_bearing_set(b, RSFD_BEARING_CB, 1.2345678901234567e10), RSFD_OK);
  assert_int_equal(rsfd_bearing_set(b, RSFD_BEARING_CLEARANCE, 0), RSFD_OK);
  assert_int_equal(rsfd_bearing_set(b, RSFD_BEARING_CONTACT_ANGLE, 0.3), RSFD_OK);
  assert_int_equal(rsfd_bearing_set(b, RSFD_BEARING_R_INNER, 0.021), RSFD_OK);
  assert_int_equal(rsfd_bearing_set(b, RSFD_BEARING_R_OUTER, 0.0333), RSFD_OK);
  assert_int_equal(rsfd_model_add_bearing(m, b, 0, 2, &idx), RSFD_OK);
  assert_int_equal(rsfd_model_set_name(m, RSFD_ITEM_ELEMENT, idx, "brg"), RSFD_OK);
  assert_int_equal(rsfd_model_add_bearing(m, b, 5, RSFD_GROUND, &idx), RSFD_OK); /* unnamed */
  assert_int_equal(rsfd_model_set_element_static(m, idx, 0), RSFD_OK);
  rsfd_bearing_destroy(b);

  rsfd_sfd *s;
  assert_int_equal(rsfd_sfd_create(&s), RSFD_OK);
  assert_int_equal(rsfd_sfd_set(s, RSFD_SFD_RADIUS, 0.031), RSFD_OK);
  assert_int_equal(rsfd_sfd_set(s, RSFD_SFD_LENGTH, 0.0123), RSFD_OK);
  assert_int_equal(rsfd_sfd_set(s, RSFD_SFD_CLEARANCE, 1.1e-4), RSFD_OK);
  assert_int_equal(rsfd_sfd_set(s, RSFD_SFD_VISCOSITY, 0.037), RSFD_OK);
  assert_int_equal(rsfd_sfd_set(s, RSFD_SFD_METHOD, RSFD_SFD_GAUSS_LEGENDRE), RSFD_OK);
  assert_int_equal(rsfd_sfd_set(s, RSFD_SFD_QUAD_ORDER, 24), RSFD_OK);
  assert_int_equal(rsfd_sfd_set(s, RSFD_SFD_QUAD_SPLIT, 0), RSFD_OK);
  assert_int_equal(rsfd_sfd_set(s, RSFD_SFD_FILM, RSFD_SFD_FULL_FILM), RSFD_OK);
  assert_int_equal(rsfd_model_add_sfd(m, s, 2, RSFD_GROUND, &idx), RSFD_OK);
  assert_int_equal(rsfd_model_set_name(m, RSFD_ITEM_ELEMENT, idx, "damper"), RSFD_OK);
  assert_int_equal(rsfd_model_add_sfd(m, s, 5, 4, &idx), RSFD_OK); /* housing on a station */
  assert_int_equal(rsfd_model_set_element_enabled(m, idx, 0), RSFD_OK);
  rsfd_sfd_destroy(s);

  rsfd_coupling *c;
  assert_int_equal(rsfd_coupling_create(&c), RSFD_OK);
  assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_TEETH, 9), RSFD_OK);
  assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_ARM, 3.1e-3), RSFD_OK);
  assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_ROOT_RADIUS, 0.07), RSFD_OK);
  assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_TORQUE, -250.5), RSFD_OK);
  assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_OFFSET_X, -1e-4), RSFD_OK);
  assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_OFFSET_Y, 2e-4), RSFD_OK);
  assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_TOOTH_STIFFNESS, 0.1), RSFD_OK);
  assert_int_equal(rsfd_model_add_coupling(m, c, 3, 4, &idx), RSFD_OK); /* uniform teeth, sleeve */
  assert_int_equal(rsfd_model_set_name(m, RSFD_ITEM_ELEMENT, idx, "cp-uniform"), RSFD_OK);
  for (int t = 0; t < 9; ++t)
    assert_int_equal(rsfd_coupling_set_tooth_stiffness(c, t, 1e5 * (1 + 0.1 * t) / 3), RSFD_OK);
  assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_KINEMATICS, RSFD_COUPLING_PROJECTION),
                   RSFD_OK);
  assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_SLEEVE_PHASE, -0.3), RSFD_OK);
  /* uneven teeth, projection, a sleeve phase of its own */
  assert_int_equal(rsfd_model_add_coupling(m, c, 4, 3, &idx), RSFD_OK);
  assert_int_equal(rsfd_model_set_name(m, RSFD_ITEM_ELEMENT, idx, "cp-uneven"), RSFD_OK);
  assert_int_equal(rsfd_model_set_element_static(m, idx, 0), RSFD_OK);
  rsfd_coupling_destroy(c);

  rsfd_rub *r;
  assert_int_equal(rsfd_rub_create(&r), RSFD_OK);
  assert_int_equal(rsfd_rub_set(r, RSFD_RUB_STIFFNESS, 0), RSFD_OK);
  assert_int_equal(rsfd_rub_set(r, RSFD_RUB_GAP, 2.2e-5), RSFD_OK);
  assert_int_equal(rsfd_rub_set(r, RSFD_RUB_FRICTION, 0.15), RSFD_OK);
  assert_int_equal(rsfd_model_add_rub(m, r, 1, &idx), RSFD_OK);
  assert_int_equal(rsfd_model_set_element_enabled(m, idx, 0), RSFD_OK);
  rsfd_rub_destroy(r);

  rsfd_misalign2x *x;
  assert_int_equal(rsfd_misalign2x_create(&x), RSFD_OK);
  assert_int_equal(rsfd_misalign2x_set(x, RSFD_MISALIGN2X_MASS, 1.7), RSFD_OK);
  assert_int_equal(rsfd_misalign2x_set(x, RSFD_MISALIGN2X_PARALLEL, 1e-4), RSFD_OK);
  assert_int_equal(rsfd_misalign2x_set(x, RSFD_MISALIGN2X_ANGULAR, 0.01), RSFD_OK);
  assert_int_equal(rsfd_misalign2x_set(x, RSFD_MISALIGN2X_LENGTH, 0.12), RSFD_OK);
  assert_int_equal(rsfd_model_add_misalign2x(m, x, 3, &idx), RSFD_OK);
  assert_int_equal(rsfd_model_set_name(m, RSFD_ITEM_ELEMENT, idx, "twox"), RSFD_OK);
  rsfd_misalign2x_destroy(x);
  return m;
}

static void round_trip_full_model(void **state) {
  (void)state;
  rsfd_model *m = full_model();
  round_trip(m);
  rsfd_model_destroy(m);
}

/* What the file holds: integers as integers, enums as strings, names where
 * there are names, indices where not, only uneven teeth listed. */
static void saved_text(void **state) {
  (void)state;
  rsfd_model *m = full_model();
  char *p = temp_path();
  assert_int_equal(rsfd_model_save_json(m, p), RSFD_OK);
  char *t = read_text(p);
  assert_contains(t, "\"format\": \"rotorsfd-model\"");
  assert_contains(t, "\"version\": 1,");
  assert_contains(t, "\"balls\": 11,");
  assert_contains(t, "\"quad_order\": 24,");
  assert_contains(t, "\"method\": \"gauss-legendre\"");
  assert_contains(t, "\"film\": \"full\"");
  assert_contains(t, "\"teeth\": 9,");
  assert_contains(t, "\"kinematics\": \"sleeve\"");
  assert_contains(t, "\"kinematics\": \"projection\"");
  assert_contains(t, "\"sleeve_phase_from_offset\": 1");
  assert_contains(t, "\"sleeve_phase_from_offset\": 0");
  /* the phase is written only where it was set */
  const char *ph = strstr(t, "\"sleeve_phase\":");
  assert_non_null(ph);
  assert_null(strstr(ph + 1, "\"sleeve_phase\":"));
  assert_contains(ph, "\"sleeve_phase\": -0.29999999999999999");
  assert_contains(t, "\"direction\": \"x\"");
  assert_contains(t, "\"station\": 3"); /* the unnamed response station */
  assert_contains(t, "\"ground\"");
  assert_contains(t, "\"housing\": \"0123456789012345678901234567890\"");
  /* one coupling is uniform: the per-tooth list appears once */
  const char *first = strstr(t, "tooth_stiffnesses");
  assert_non_null(first);
  assert_null(strstr(first + 1, "tooth_stiffnesses"));
  assert_int_equal(t[strlen(t) - 1], '\n');
  free(t);
  remove_temp(p);
  rsfd_model_destroy(m);
}

static void round_trip_empty_and_defaults(void **state) {
  (void)state;
  rsfd_model *m;
  assert_int_equal(rsfd_model_create(&m), RSFD_OK);
  round_trip(m); /* no stations at all: response station 0 still round-trips */
  assert_int_equal(rsfd_model_add_station(m, 1, 0, NULL), RSFD_OK);
  assert_int_equal(rsfd_model_add_station(m, 2, 0, NULL), RSFD_OK);
  rsfd_rub *r;
  assert_int_equal(rsfd_rub_create(&r), RSFD_OK);
  assert_int_equal(rsfd_model_add_rub(m, r, 1, NULL), RSFD_OK);
  rsfd_rub_destroy(r);
  round_trip(m); /* nothing named: every reference by index */
  rsfd_model_destroy(m);
}

static void round_trip_reference_states(void **state) {
  (void)state;
  for (int s = RSFD_STATE_NORMAL; s <= RSFD_STATE_MISALIGNMENT_RUBBING; ++s) {
    rsfd_model *m;
    assert_int_equal(rsfd_reference_create(&m, (rsfd_reference_state)s, NULL), RSFD_OK);
    round_trip(m);
    rsfd_model_destroy(m);
  }
}

/* The shipped examples/models/reference.json is rsfd_reference_create's model. */
static void shipped_reference_model(void **state) {
  (void)state;
  char msg[RSFD_MODEL_FILE_MSG_MAX];
  rsfd_model *file = NULL, *ref = NULL;
  const int rc = rsfd_model_load_json(&file, REFERENCE_JSON, msg);
  if (rc != RSFD_OK) fail_msg("%s", msg);
  assert_int_equal(rsfd_reference_create(&ref, RSFD_STATE_NORMAL, NULL), RSFD_OK);
  assert_models_equal(ref, file);
  /* and it works as a reference model: the fault-state calls find its names */
  assert_int_equal(rsfd_reference_set_state(file, RSFD_STATE_MISALIGNMENT_RUBBING), RSFD_OK);
  assert_int_equal(rsfd_reference_set_state(ref, RSFD_STATE_MISALIGNMENT_RUBBING), RSFD_OK);
  assert_models_equal(ref, file);
  rsfd_model_destroy(file);
  rsfd_model_destroy(ref);
}

/* ---- reading: conveniences ----------------------------------------------------- */

static rsfd_model *load_ok(const char *text) {
  char msg[RSFD_MODEL_FILE_MSG_MAX];
  rsfd_model *m = NULL;
  const int rc = rsfd_model_load_json_string(&m, text, strlen(text), msg);
  if (rc != RSFD_OK) fail_msg("unexpected failure %d: %s", rc, msg);
  assert_non_null(m);
  assert_string_equal(msg, "");
  return m;
}

static const char SMALL[] =
    "{\"format\": \"rotorsfd-model\", \"version\": 1, \"speed\": 500, \"gravity\": 9.81,\n"
    " \"response\": {\"station\": \"B\", \"direction\": \"y\"},\n"
    " \"stations\": [{\"name\": \"A\", \"mass\": 1, \"damping\": 10},\n"
    "              {\"name\": \"B\", \"mass\": 2, \"centred\": true}, {\"mass\": 3}],\n"
    " \"springs\": [{\"between\": [\"A\", \"B\"], \"stiffness\": 1e6},\n"
    "             {\"name\": \"s\", \"between\": [2, \"ground\"], \"stiffness\": 2e6, "
    "\"damping\": 5}],\n"
    " \"unbalances\": [{\"station\": \"B\", \"mass\": 2, \"eccentricity\": 1e-5}],\n"
    " \"forces\": [{\"station\": 0, \"fy\": -3}],\n"
    " \"elements\": [{\"type\": \"sfd\", \"name\": \"d\", \"journal\": \"B\", "
    "\"clearance\": 1e-4, \"method\": \"gauss-legendre\", \"film\": 1}]}\n";

static void comments_ignored(void **state) {
  (void)state;
  static const char COMMENTED[] =
      "{\"_comment\": \"top\", \"format\": \"rotorsfd-model\", \"version\": 1,\n"
      " \"_speed\": {\"nested\": [1, 2, {\"any\": \"thing\"}]}, \"speed\": 500, "
      "\"gravity\": 9.81,\n"
      " \"response\": {\"_why\": \"disk\", \"station\": \"B\", \"direction\": \"y\"},\n"
      " \"stations\": [{\"name\": \"A\", \"mass\": 1, \"damping\": 10, \"_c\": 1},\n"
      "              {\"name\": \"B\", \"mass\": 2, \"centred\": true}, {\"_\": null, "
      "\"mass\": 3}],\n"
      " \"springs\": [{\"between\": [\"A\", \"B\"], \"stiffness\": 1e6, \"_c\": []},\n"
      "             {\"name\": \"s\", \"between\": [2, \"ground\"], \"stiffness\": 2e6, "
      "\"damping\": 5}],\n"
      " \"unbalances\": [{\"station\": \"B\", \"mass\": 2, \"eccentricity\": 1e-5, "
      "\"_c\": true}],\n"
      " \"forces\": [{\"_c\": \"down\", \"station\": 0, \"fy\": -3}],\n"
      " \"elements\": [{\"_comment\": [\"a\", \"b\"], \"type\": \"sfd\", \"name\": \"d\", "
      "\"journal\": \"B\", \"clearance\": 1e-4, \"method\": \"gauss-legendre\", \"film\": 1}]}\n";
  rsfd_model *a = load_ok(SMALL), *b = load_ok(COMMENTED);
  assert_models_equal(a, b);
  rsfd_model_destroy(a);
  rsfd_model_destroy(b);
}

/* What the small file means: defaults where keys are left out, the ground as
 * the damper's housing, references by name and index. */
static void small_file_contents(void **state) {
  (void)state;
  rsfd_model *m = load_ok(SMALL);
  double v, mass, damping, f[2];
  int st[2], a, b, centred;
  assert_int_equal(rsfd_model_get(m, RSFD_MODEL_SPEED, &v), RSFD_OK);
  assert_same(v, 500);
  assert_int_equal(rsfd_model_get(m, RSFD_MODEL_RESPONSE_STATION, &v), RSFD_OK);
  assert_same(v, 1);
  assert_int_equal(rsfd_model_station_count(m), 3);
  assert_int_equal(rsfd_model_get_station(m, 1, &mass, &damping), RSFD_OK);
  assert_same(mass, 2);
  assert_same(damping, 0);
  assert_int_equal(rsfd_model_get_centred(m, 1, &centred), RSFD_OK);
  assert_int_equal(centred, 1);
  assert_string_equal(rsfd_model_get_name(m, RSFD_ITEM_STATION, 2), "");
  assert_int_equal(rsfd_model_get_spring(m, 1, &a, &b, &v, &damping), RSFD_OK);
  assert_int_equal(a, 2);
  assert_int_equal(b, RSFD_GROUND);
  assert_same(damping, 5);
  assert_int_equal(rsfd_model_get_force(m, 0, f), RSFD_OK);
  assert_same(f[0], 0);
  assert_same(f[1], -3);
  rsfd_element_kind kind;
  assert_int_equal(rsfd_model_get_element_kind(m, 0, &kind), RSFD_OK);
  assert_int_equal(kind, RSFD_ELEMENT_SFD);
  assert_int_equal(rsfd_model_element_stations(m, 0, st), RSFD_OK);
  assert_int_equal(st[0], 1);
  assert_int_equal(st[1], RSFD_GROUND);
  const rsfd_sfd *s = rsfd_model_sfd(m, 0);
  assert_int_equal(rsfd_sfd_get(s, RSFD_SFD_METHOD, &v), RSFD_OK);
  assert_same(v, RSFD_SFD_GAUSS_LEGENDRE);
  assert_int_equal(rsfd_sfd_get(s, RSFD_SFD_FILM, &v), RSFD_OK);
  assert_same(v, RSFD_SFD_FULL_FILM);
  assert_int_equal(rsfd_sfd_get(s, RSFD_SFD_LENGTH, &v), RSFD_OK);
  assert_same(v, 0.011); /* the default */
  rsfd_model_destroy(m);
}

/* "ground" may be written as either end of a spring. */
static void ground_first_spring(void **state) {
  (void)state;
  static const char T[] =
      "{\"format\": \"rotorsfd-model\", \"version\": 1, \"stations\": [{\"mass\": 1}],"
      " \"springs\": [{\"between\": [\"ground\", 0], \"stiffness\": 1}]}";
  rsfd_model *m = load_ok(T);
  int a, b;
  assert_int_equal(rsfd_model_get_spring(m, 0, &a, &b, NULL, NULL), RSFD_OK);
  assert_int_equal(a, 0);
  assert_int_equal(b, RSFD_GROUND);
  rsfd_model_destroy(m);
}

/* ---- errors ------------------------------------------------------------------ */

/* A sentinel *out, to see it set to NULL. */
static int sentinel;
#define NOT_NULL ((rsfd_model *)(void *)&sentinel)

/* Loading text fails with RSFD_EFILE, *out NULL, and the message names the
 * source and each of the needles (up to 3; NULL ends). */
static void load_fails(const char *text, const char *n1, const char *n2, const char *n3) {
  char msg[RSFD_MODEL_FILE_MSG_MAX];
  rsfd_model *m = NOT_NULL;
  const int rc = rsfd_model_load_json_string(&m, text, strlen(text), msg);
  if (rc != RSFD_EFILE) fail_msg("status %d, message \"%s\"", rc, msg);
  assert_null(m);
  assert_contains(msg, "<string>: ");
  if (n1) assert_contains(msg, n1);
  if (n2) assert_contains(msg, n2);
  if (n3) assert_contains(msg, n3);
  /* the same without a message buffer */
  m = NOT_NULL;
  assert_int_equal(rsfd_model_load_json_string(&m, text, strlen(text), NULL), RSFD_EFILE);
  assert_null(m);
}

#define HEAD "{\"format\": \"rotorsfd-model\", \"version\": 1, "
#define TWO_STATIONS "\"stations\": [{\"name\": \"A\", \"mass\": 1}, {\"name\": \"B\", \"mass\": 1}]"

static void syntax_error_names_line(void **state) {
  (void)state;
  load_fails("{\n  \"format\": \"rotorsfd-model\",\n  \"version\": 1,,\n}\n", "line 3",
             "column", NULL);
  load_fails("{\n\"format\": \"rotorsfd-model\",\n\"version\": 1,\n\"stations\": [\n",
             "line 5", NULL, NULL); /* truncated */
  load_fails("", "line 1", NULL, NULL);
  /* a duplicate key is a syntax error too (jansson rejects it) */
  load_fails("{\"format\": \"rotorsfd-model\",\n \"version\": 1,\n \"speed\": 1,\n \"speed\": 2}",
             "line 4", "duplicate", NULL);
}

static void missing_format(void **state) {
  (void)state;
  load_fails("{\"version\": 1}", "\"format\"", NULL, NULL);
  load_fails("{\"format\": \"something-else\", \"version\": 1}", "format: ", "something-else",
             NULL);
  load_fails("{\"format\": 1, \"version\": 1}", "format: ", "an integer", NULL);
  load_fails("[1, 2]", "top level", "an array", NULL);
}

static void wrong_version(void **state) {
  (void)state;
  load_fails("{\"format\": \"rotorsfd-model\", \"version\": 2}", "version: ", "2", NULL);
  load_fails("{\"format\": \"rotorsfd-model\"}", "\"version\"", NULL, NULL);
  load_fails("{\"format\": \"rotorsfd-model\", \"version\": \"1\"}", "version: ", "a string",
             NULL);
}

static void unknown_key(void **state) {
  (void)state;
  load_fails(HEAD "\"sped\": 1}", "sped: ", "unknown key \"sped\"", NULL);
  load_fails(HEAD TWO_STATIONS ", \"springs\": [{\"between\": [0, 1], \"stifness\": 1}]}",
             "springs[0].stifness: ", "unknown key", NULL);
  load_fails(HEAD TWO_STATIONS ", \"elements\": [{\"type\": \"rub\", \"station\": 0},"
                               " {\"type\": \"sfd\", \"journal\": 0, \"clearence\": 1e-4}]}",
             "elements[1].clearence: ", "unknown key \"clearence\"", "\"sfd\"");
  /* a key of another element kind is unknown too */
  load_fails(HEAD TWO_STATIONS ", \"elements\": [{\"type\": \"rub\", \"station\": 0, "
                               "\"balls\": 7}]}",
             "elements[0].balls: ", "unknown key", NULL);
  load_fails(HEAD "\"response\": {\"station\": 0, \"axis\": \"y\"}}", "response.axis: ",
             "unknown key", NULL);
}

static void unknown_station(void **state) {
  (void)state;
  load_fails(HEAD TWO_STATIONS ", \"springs\": [{\"between\": [\"A\", \"Bx\"], "
                               "\"stiffness\": 1}]}",
             "springs[0].between[1]: ", "unknown station \"Bx\"", NULL);
  load_fails(HEAD TWO_STATIONS ", \"unbalances\": [{\"station\": 2, \"mass\": 1, "
                               "\"eccentricity\": 1e-5}]}",
             "unbalances[0].station: ", "outside 0..1", NULL);
  load_fails(HEAD TWO_STATIONS ", \"elements\": [{\"type\": \"bearing\", \"inner\": \"A\"}]}",
             "elements[0]: ", "missing key \"outer\"", NULL);
  load_fails(HEAD TWO_STATIONS ", \"response\": {\"station\": \"C\"}}", "response.station: ",
             "unknown station \"C\"", NULL);
  /* the model's own checks: the same station twice */
  load_fails(HEAD TWO_STATIONS ", \"elements\": [{\"type\": \"bearing\", \"inner\": \"A\", "
                               "\"outer\": \"A\"}]}",
             "elements[0].outer: ", "two different bodies", NULL);
  load_fails(HEAD TWO_STATIONS ", \"springs\": [{\"between\": [\"B\", 1], \"stiffness\": 1}]}",
             "springs[0].between: ", "two different ends", NULL);
}

static void bad_parameter_value(void **state) {
  (void)state;
  load_fails(HEAD TWO_STATIONS ", \"elements\": [{\"type\": \"sfd\", \"journal\": \"A\", "
                               "\"clearance\": -1}]}",
             "elements[0].clearance: ", "RSFD_SFD_CLEARANCE", "must be > 0");
  load_fails(HEAD TWO_STATIONS ", \"elements\": [{\"type\": \"sfd\", \"journal\": \"A\", "
                               "\"method\": \"simpson\"}]}",
             "elements[0].method: ", "\"simpson\"", "gauss-legendre");
  load_fails(HEAD TWO_STATIONS ", \"elements\": [{\"type\": \"sfd\", \"journal\": \"A\", "
                               "\"film\": 2}]}",
             "elements[0].film: ", "RSFD_SFD_FILM", NULL);
  load_fails(HEAD "\"stations\": [{\"mass\": 1}, {\"mass\": -2}]}",
             "stations[1].mass: mass = -2", NULL, NULL);
  load_fails(HEAD "\"stations\": [{\"mass\": 1, \"damping\": -2}]}", "stations[0].damping: ",
             "damping", NULL);
  load_fails(HEAD TWO_STATIONS ", \"springs\": [{\"between\": [0, 1], \"stiffness\": 1, "
                               "\"damping\": -1}]}",
             "springs[0].damping: ", NULL, NULL);
  load_fails(HEAD TWO_STATIONS ", \"unbalances\": [{\"station\": 0, \"mass\": 1, "
                               "\"eccentricity\": -1e-5}]}",
             "unbalances[0].eccentricity: ", NULL, NULL);
  load_fails(HEAD "\"speed\": 0}", "speed: ", "RSFD_MODEL_SPEED", NULL);
  load_fails(HEAD "\"gravity\": -9.81}", "gravity: ", "RSFD_MODEL_GRAVITY", NULL);
  load_fails(HEAD TWO_STATIONS ", \"response\": {\"direction\": \"z\"}}",
             "response.direction: ", "\"z\"", NULL);
  load_fails(HEAD TWO_STATIONS ", \"elements\": [{\"type\": \"coupling\", \"hub_a\": 0, "
                               "\"hub_b\": 1, \"teeth\": 3, \"tooth_stiffnesses\": [1, 2]}]}",
             "elements[0].tooth_stiffnesses: ", "2 values for 3 teeth", NULL);
  load_fails(HEAD TWO_STATIONS ", \"elements\": [{\"type\": \"coupling\", \"hub_a\": 0, "
                               "\"hub_b\": 1, \"teeth\": 2, \"tooth_stiffnesses\": [1, 0]}]}",
             "elements[0].tooth_stiffnesses[1]: ", "RSFD_COUPLING_TOOTH_STIFFNESS", NULL);
  load_fails(HEAD TWO_STATIONS ", \"elements\": [{\"type\": \"coupling\", \"hub_a\": 0, "
                               "\"hub_b\": 1, \"kinematics\": \"oldham\"}]}",
             "elements[0].kinematics: ", "\"oldham\"", NULL);
  load_fails(HEAD TWO_STATIONS ", \"elements\": [{\"type\": \"coupling\", \"hub_a\": 0, "
                               "\"hub_b\": 1, \"sleeve_phase\": 0.5, "
                               "\"sleeve_phase_from_offset\": 1}]}",
             "elements[0].sleeve_phase_from_offset: ", "\"sleeve_phase\" sets the phase", NULL);
  load_fails(HEAD TWO_STATIONS ", \"elements\": [{\"type\": \"rub\", \"station\": 0, "
                               "\"static\": true}]}",
             "elements[0].static: ", "static solve", NULL);
  load_fails(HEAD TWO_STATIONS ", \"elements\": [{\"type\": \"gear\", \"station\": 0}]}",
             "elements[0].type: ", "\"gear\"", NULL);
  load_fails(HEAD TWO_STATIONS ", \"elements\": [{\"station\": 0}]}", "elements[0]: ",
             "missing key \"type\"", NULL);
}

static void non_integral_integer(void **state) {
  (void)state;
  load_fails(HEAD TWO_STATIONS ", \"elements\": [{\"type\": \"bearing\", \"inner\": 0, "
                               "\"outer\": 1, \"balls\": 7.5}]}",
             "elements[0].balls: ", "not an integer", NULL);
  load_fails(HEAD TWO_STATIONS ", \"elements\": [{\"type\": \"coupling\", \"hub_a\": 0, "
                               "\"hub_b\": 1, \"teeth\": 1e1, \"arm\": 1}, "
                               "{\"type\": \"sfd\", \"journal\": 1, \"quad_order\": 16.25}]}",
             "elements[1].quad_order: ", "not an integer", NULL);
  load_fails(HEAD TWO_STATIONS ", \"forces\": [{\"station\": 0.5}]}", "forces[0].station: ",
             "not an integer", NULL);
  /* an integral real is an integer */
  rsfd_model *m = load_ok(HEAD TWO_STATIONS ", \"elements\": [{\"type\": \"bearing\", "
                                            "\"inner\": 0, \"outer\": 1, \"balls\": 9.0}]}");
  double v;
  assert_int_equal(rsfd_bearing_get(rsfd_model_bearing(m, 0), RSFD_BEARING_BALLS, &v), RSFD_OK);
  assert_same(v, 9);
  rsfd_model_destroy(m);
}

static void duplicate_name(void **state) {
  (void)state;
  load_fails(HEAD "\"stations\": [{\"name\": \"A\", \"mass\": 1}, {\"name\": \"A\", \"mass\": 2}]}",
             "stations[1].name: ", "\"A\"", NULL);
  load_fails(HEAD TWO_STATIONS ", \"elements\": [{\"type\": \"rub\", \"name\": \"r\", "
                               "\"station\": 0}, {\"type\": \"rub\", \"name\": \"r\", "
                               "\"station\": 1}]}",
             "elements[1].name: ", "\"r\"", NULL);
  load_fails(HEAD "\"stations\": [{\"name\": \"ground\", \"mass\": 1}]}", "stations[0].name: ",
             "ground", NULL);
  load_fails(HEAD "\"stations\": [{\"name\": \"a b\", \"mass\": 1}]}", "stations[0].name: ",
             NULL, NULL);
}

static void wrong_json_type(void **state) {
  (void)state;
  load_fails(HEAD "\"stations\": [{\"mass\": \"heavy\"}]}", "stations[0].mass: ",
             "expected a number", "a string");
  load_fails(HEAD "\"stations\": {\"mass\": 1}}", "stations: ", "expected an array",
             "an object");
  load_fails(HEAD "\"stations\": [1]}", "stations[0]: ", "expected an object", NULL);
  load_fails(HEAD "\"stations\": [{\"mass\": 1, \"centred\": 1}]}", "stations[0].centred: ",
             "true or false", NULL);
  load_fails(HEAD TWO_STATIONS ", \"springs\": [{\"between\": \"A\", \"stiffness\": 1}]}",
             "springs[0].between: ", "expected an array", NULL);
  load_fails(HEAD TWO_STATIONS ", \"springs\": [{\"between\": [0], \"stiffness\": 1}]}",
             "springs[0].between: ", "two stations", NULL);
  load_fails(HEAD TWO_STATIONS ", \"springs\": [{\"between\": [0, [1]], \"stiffness\": 1}]}",
             "springs[0].between[1]: ", "station name or index", NULL);
  load_fails(HEAD TWO_STATIONS ", \"elements\": [{\"type\": \"rub\", \"station\": 0, "
                               "\"gap\": null}]}",
             "elements[0].gap: ", "null", NULL);
  load_fails(HEAD TWO_STATIONS ", \"elements\": [{\"type\": \"rub\", \"station\": 0, "
                               "\"enabled\": \"no\"}]}",
             "elements[0].enabled: ", NULL, NULL);
  load_fails(HEAD TWO_STATIONS ", \"elements\": [{\"type\": 4, \"station\": 0}]}",
             "elements[0].type: ", "expected a string", NULL);
  load_fails(HEAD "\"stations\": [{\"name\": 7, \"mass\": 1}]}", "stations[0].name: ",
             "expected a string", NULL);
}

/* A model file on disk: errors name the file. */
static void file_errors(void **state) {
  (void)state;
  char msg[RSFD_MODEL_FILE_MSG_MAX];
  rsfd_model *m = NOT_NULL;
  static const char MISSING[] = "/nonexistent-dir/no-such-model.json";
  assert_int_equal(rsfd_model_load_json(&m, MISSING, msg), RSFD_EFILE);
  assert_null(m);
  assert_contains(msg, MISSING);
  assert_contains(msg, "cannot open");

  char *p = temp_path();
  write_text(p, "{\n  \"format\": \"rotorsfd-model\",\n  \"version\": 1\n  \"speed\": 3\n}\n");
  m = NOT_NULL;
  assert_int_equal(rsfd_model_load_json(&m, p, msg), RSFD_EFILE);
  assert_null(m);
  assert_contains(msg, p);
  assert_contains(msg, "line 4");

  write_text(p, HEAD "\"stations\": [{\"mass\": 1}], \"elements\": [{\"type\": \"sfd\", "
                     "\"journal\": 0, \"clearance\": -1}]}");
  m = NOT_NULL;
  assert_int_equal(rsfd_model_load_json(&m, p, msg), RSFD_EFILE);
  assert_null(m);
  assert_contains(msg, p);
  assert_contains(msg, ": elements[0].clearance: ");

  write_text(p, SMALL);
  assert_int_equal(rsfd_model_load_json(&m, p, msg), RSFD_OK);
  assert_non_null(m);
  rsfd_model *s = load_ok(SMALL);
  assert_models_equal(m, s);
  rsfd_model_destroy(s);
  rsfd_model_destroy(m);
  remove_temp(p);

  /* a directory is not a file */
  m = NOT_NULL;
  assert_int_equal(rsfd_model_load_json(&m, "/", msg), RSFD_EFILE);
  assert_null(m);
}

static void null_arguments(void **state) {
  (void)state;
  char msg[RSFD_MODEL_FILE_MSG_MAX];
  rsfd_model *m = NOT_NULL;
  assert_int_equal(rsfd_model_load_json(NULL, "x.json", msg), RSFD_EINVAL);
  assert_int_equal(rsfd_model_load_json(&m, NULL, msg), RSFD_EINVAL);
  assert_null(m);
  assert_contains(msg, "path");
  m = NOT_NULL;
  assert_int_equal(rsfd_model_load_json_string(&m, NULL, 0, NULL), RSFD_EINVAL);
  assert_null(m);
  assert_int_equal(rsfd_model_load_json_string(NULL, "{}", 2, msg), RSFD_EINVAL);
  assert_int_equal(rsfd_model_save_json(NULL, "x.json"), RSFD_EINVAL);
  assert_int_equal(rsfd_model_create(&m), RSFD_OK);
  assert_int_equal(rsfd_model_save_json(m, NULL), RSFD_EINVAL);
  rsfd_model_destroy(m);
}

static int user_force(void *userdata, double t, double shaft_angle, int n, const double *x,
                      const double *v, double *f) {
  (void)userdata, (void)t, (void)shaft_angle, (void)n, (void)x, (void)v, (void)f;
  return 0;
}

static void save_errors(void **state) {
  (void)state;
  rsfd_model *m;
  assert_int_equal(rsfd_model_create(&m), RSFD_OK);
  assert_int_equal(rsfd_model_add_station(m, 1, 0, NULL), RSFD_OK);
  const int st[1] = {0};
  assert_int_equal(rsfd_model_add_user_force(m, st, 1, user_force, NULL, NULL), RSFD_OK);
  char *p = temp_path();
  unlink(p);
  assert_int_equal(rsfd_model_save_json(m, p), RSFD_EINVAL);
  FILE *f = fopen(p, "rb");
  assert_null(f); /* nothing written */
  remove_temp(p);
  rsfd_model_destroy(m);

  m = full_model();
  assert_int_equal(rsfd_model_save_json(m, "/nonexistent-dir/model.json"), RSFD_EFILE);
  rsfd_model_destroy(m);
}

/* jansson's allocations failing one after the other: every load and save
 * either succeeds or fails cleanly (*out NULL, nothing leaked: sanitizer
 * builds check that). A save reports RSFD_ENOMEM; a load RSFD_ENOMEM, or
 * RSFD_EFILE where jansson's lexer reports its failed allocation as a syntax
 * error. The allocator is jansson's, set for this process. */
static long alloc_budget; /* allocations left before they fail; < 0: no limit */
static void *failing_malloc(size_t n) {
  if (alloc_budget == 0) return NULL;
  if (alloc_budget > 0) --alloc_budget;
  return malloc(n);
}

static void out_of_memory(void **state) {
  (void)state;
  char msg[RSFD_MODEL_FILE_MSG_MAX];
  char *text;
  {
    FILE *f = fopen(REFERENCE_JSON, "rb");
    assert_non_null(f);
    fclose(f);
    text = read_text(REFERENCE_JSON);
  }
  rsfd_model *full = full_model();
  char *p = temp_path();
  json_set_alloc_funcs(failing_malloc, free);
  int loads_ok = 0, saves_ok = 0;
  for (long n = 0; n < 4000 && !(loads_ok && saves_ok); ++n) {
    rsfd_model *m = NOT_NULL;
    alloc_budget = n;
    int rc = rsfd_model_load_json_string(&m, text, strlen(text), msg);
    if (rc == RSFD_OK) {
      loads_ok = 1;
      rsfd_model_destroy(m);
    } else {
      if (rc != RSFD_ENOMEM && rc != RSFD_EFILE)
        fail_msg("allocation %ld: status %d: %s", n, rc, msg);
      assert_null(m);
    }
    alloc_budget = n;
    rc = rsfd_model_save_json(full, p);
    if (rc == RSFD_OK)
      saves_ok = 1;
    else if (rc != RSFD_ENOMEM)
      fail_msg("allocation %ld: save status %d", n, rc);
  }
  alloc_budget = -1;
  json_set_alloc_funcs(malloc, free);
  assert_true(loads_ok && saves_ok);
  remove_temp(p);
  rsfd_model_destroy(full);
  free(text);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(round_trip_full_model),
      cmocka_unit_test(saved_text),
      cmocka_unit_test(round_trip_empty_and_defaults),
      cmocka_unit_test(round_trip_reference_states),
      cmocka_unit_test(shipped_reference_model),
      cmocka_unit_test(comments_ignored),
      cmocka_unit_test(small_file_contents),
      cmocka_unit_test(ground_first_spring),
      cmocka_unit_test(syntax_error_names_line),
      cmocka_unit_test(missing_format),
      cmocka_unit_test(wrong_version),
      cmocka_unit_test(unknown_key),
      cmocka_unit_test(unknown_station),
      cmocka_unit_test(bad_parameter_value),
      cmocka_unit_test(non_integral_integer),
      cmocka_unit_test(duplicate_name),
      cmocka_unit_test(wrong_json_type),
      cmocka_unit_test(file_errors),
      cmocka_unit_test(null_arguments),
      cmocka_unit_test(save_errors),
      cmocka_unit_test(out_of_memory),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
