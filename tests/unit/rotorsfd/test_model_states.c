/* Named fault states (model.h): adding, listing, applying, cloning, the
 * reference model's three against rsfd_reference_set_state, and their model
 * file form (states.<name>.on / off, the JSON paths of bad entries, the
 * file's order, round trips, the ignored "study" section). */
#define _POSIX_C_SOURCE 200809L /* mkstemp, close, unlink */

#include <stdlib.h>
#include <unistd.h>

#include "rotorsfd/model_file.h"
#include "rotorsfd/reference.h"
#include "rotorsfd/status.h"
#include "test_util.h"

/* Three stations on springs and four rubs a, b, c, d (names as given). */
static rsfd_model *four_elements(void) {
  rsfd_model *m = NULL;
  assert_int_equal(rsfd_model_create(&m), RSFD_OK);
  for (int i = 0; i < 3; ++i) {
    assert_int_equal(rsfd_model_add_station(m, 1.0, 0.0, NULL), RSFD_OK);
    assert_int_equal(rsfd_model_add_spring(m, i, RSFD_GROUND, 1e6, 0.0, NULL), RSFD_OK);
  }
  rsfd_rub *r = NULL;
  assert_int_equal(rsfd_rub_create(&r), RSFD_OK);
  static const char *const NAMES[4] = {"a", "b", "c", "d"};
  for (int i = 0; i < 4; ++i) {
    int idx = -1;
    assert_int_equal(rsfd_model_add_rub(m, r, i % 3, &idx), RSFD_OK);
    assert_int_equal(idx, i);
    assert_int_equal(rsfd_model_set_name(m, RSFD_ITEM_ELEMENT, idx, NAMES[i]), RSFD_OK);
  }
  rsfd_rub_destroy(r);
  return m;
}

static int enabled_of(const rsfd_model *m, int el) {
  int e = -7;
  assert_int_equal(rsfd_model_get_element_enabled(m, el, &e), RSFD_OK);
  return e;
}

static int listed(const rsfd_model *m, int state, int el) {
  int e = -7;
  assert_int_equal(rsfd_model_get_state_element(m, state, el, &e), RSFD_OK);
  return e;
}

/* ---- the model API --------------------------------------------------------- */

static void add_find_name(void **state) {
  (void)state;
  rsfd_model *m = four_elements();
  assert_int_equal(rsfd_model_state_count(m), 0);
  assert_null(rsfd_model_get_state_name(m, 0));
  assert_int_equal(rsfd_model_find_state(m, "x"), -1);
  int i0 = -1, i1 = -1;
  assert_int_equal(rsfd_model_add_state(m, "as-built", &i0), RSFD_OK);
  assert_int_equal(rsfd_model_add_state(m, "fault_2", &i1), RSFD_OK);
  assert_int_equal(rsfd_model_add_state(m, "third", NULL), RSFD_OK);
  assert_int_equal(i0, 0);
  assert_int_equal(i1, 1);
  assert_int_equal(rsfd_model_state_count(m), 3);
  assert_string_equal(rsfd_model_get_state_name(m, 1), "fault_2");
  assert_int_equal(rsfd_model_find_state(m, "third"), 2);
  assert_int_equal(rsfd_model_find_state(m, "Third"), -1);
  assert_int_equal(rsfd_model_find_state(m, NULL), -1);
  assert_null(rsfd_model_get_state_name(m, 3));
  assert_null(rsfd_model_get_state_name(m, -1));
  /* a new state lists nothing */
  for (int e = 0; e < 4; ++e) assert_int_equal(listed(m, 0, e), -1);
  /* state names may repeat an element's name (they are another kind) */
  assert_int_equal(rsfd_model_add_state(m, "a", NULL), RSFD_OK);
  rsfd_model_destroy(m);
}

static void add_rejects(void **state) {
  (void)state;
  rsfd_model *m = four_elements();
  assert_int_equal(rsfd_model_add_state(NULL, "x", NULL), RSFD_EINVAL);
  assert_int_equal(rsfd_model_add_state(m, NULL, NULL), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "rsfd_model_add_state: name is NULL");
  static const char *const BAD[] = {"", "with space", "ground", "dot.ted",
                                    "abcdefghijabcdefghijabcdefghij12"}; /* 32 characters */
  for (size_t i = 0; i < sizeof BAD / sizeof BAD[0]; ++i) {
    assert_int_equal(rsfd_model_add_state(m, BAD[i], NULL), RSFD_EINVAL);
    assert_contains(rsfd_model_errmsg(m), "rsfd_model_add_state: name \"");
    assert_contains(rsfd_model_errmsg(m), "[A-Za-z0-9_-]");
  }
  assert_int_equal(rsfd_model_add_state(m, "abcdefghijabcdefghijabcdefghij1", NULL), RSFD_OK);
  assert_int_equal(rsfd_model_add_state(m, "abcdefghijabcdefghijabcdefghij1", NULL), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "is already state 0");
  assert_int_equal(rsfd_model_state_count(m), 1);
  rsfd_model_destroy(m);
}

static void elements_listed_and_applied(void **state) {
  (void)state;
  rsfd_model *m = four_elements();
  int s = -1;
  assert_int_equal(rsfd_model_add_state(m, "f", &s), RSFD_OK);
  assert_int_equal(rsfd_model_set_state_element(m, s, 0, 0), RSFD_OK);
  assert_int_equal(rsfd_model_set_state_element(m, s, 2, 1), RSFD_OK);
  assert_int_equal(rsfd_model_set_state_element(m, s, 3, 0), RSFD_OK);
  assert_int_equal(rsfd_model_set_state_element(m, s, 3, -1), RSFD_OK); /* unlisted again */
  assert_int_equal(rsfd_model_set_state_element(m, s, 1, -1), RSFD_OK); /* was not listed */
  assert_int_equal(listed(m, s, 0), 0);
  assert_int_equal(listed(m, s, 1), -1);
  assert_int_equal(listed(m, s, 2), 1);
  assert_int_equal(listed(m, s, 3), -1);
  /* elements 1 and 3 are not listed: they keep their flags */
  assert_int_equal(rsfd_model_set_element_enabled(m, 1, 0), RSFD_OK);
  assert_int_equal(rsfd_model_set_element_enabled(m, 2, 0), RSFD_OK);
  assert_int_equal(rsfd_model_apply_state(m, s), RSFD_OK);
  assert_int_equal(enabled_of(m, 0), 0);
  assert_int_equal(enabled_of(m, 1), 0);
  assert_int_equal(enabled_of(m, 2), 1);
  assert_int_equal(enabled_of(m, 3), 1);
  /* re-listing an element changes its entry */
  assert_int_equal(rsfd_model_set_state_element(m, s, 0, 1), RSFD_OK);
  assert_int_equal(listed(m, s, 0), 1);
  assert_int_equal(rsfd_model_apply_state(m, s), RSFD_OK);
  assert_int_equal(enabled_of(m, 0), 1);
  rsfd_model_destroy(m);
}

static void element_calls_reject(void **state) {
  (void)state;
  rsfd_model *m = four_elements();
  assert_int_equal(rsfd_model_set_state_element(m, 0, 0, 1), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "state = 0: the model has no states");
  assert_int_equal(rsfd_model_apply_state(m, 0), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "rsfd_model_apply_state: state = 0");
  assert_int_equal(rsfd_model_add_state(m, "f", NULL), RSFD_OK);
  assert_int_equal(rsfd_model_set_state_element(m, 1, 0, 1), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m),
                  "rsfd_model_set_state_element: state = 1 is not a state (0..0)");
  assert_int_equal(rsfd_model_set_state_element(m, 0, 4, 1), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "element = 4 is not an element (0..3)");
  assert_int_equal(rsfd_model_set_state_element(m, 0, -1, 1), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "element = -1");
  assert_int_equal(rsfd_model_set_state_element(m, 0, 0, 2), RSFD_EINVAL);
  assert_contains(rsfd_model_errmsg(m), "enabled = 2 must be 1 (on), 0 (off) or -1");
  assert_int_equal(listed(m, 0, 0), -1); /* nothing changed */
  int e = 5;
  assert_int_equal(rsfd_model_get_state_element(m, 0, 4, &e), RSFD_EINVAL);
  assert_int_equal(rsfd_model_get_state_element(m, 1, 0, &e), RSFD_EINVAL);
  assert_int_equal(rsfd_model_get_state_element(m, 0, 0, NULL), RSFD_EINVAL);
  assert_int_equal(e, 5);
  assert_int_equal(rsfd_model_apply_state(NULL, 0), RSFD_EINVAL);
  assert_int_equal(rsfd_model_apply_state(m, -1), RSFD_EINVAL);
  assert_int_equal(rsfd_model_state_count(NULL), 0);
  rsfd_model_destroy(m);
}

/* many states and entries: past any initial capacity */
static void grows(void **state) {
  (void)state;
  rsfd_model *m = four_elements();
  for (int i = 0; i < 40; ++i) {
    char name[16];
    snprintf(name, sizeof name, "s%d", i);
    int s = -1;
    assert_int_equal(rsfd_model_add_state(m, name, &s), RSFD_OK);
    assert_int_equal(s, i);
    for (int e = 0; e < 4; ++e)
      assert_int_equal(rsfd_model_set_state_element(m, s, e, (i + e) % 2), RSFD_OK);
  }
  for (int i = 0; i < 40; ++i)
    for (int e = 0; e < 4; ++e) assert_int_equal(listed(m, i, e), (i + e) % 2);
  assert_int_equal(rsfd_model_find_state(m, "s39"), 39);
  rsfd_model_destroy(m);
}

static void clone_copies_states(void **state) {
  (void)state;
  rsfd_model *m = four_elements(), *c = NULL;
  assert_int_equal(rsfd_model_add_state(m, "one", NULL), RSFD_OK);
  assert_int_equal(rsfd_model_add_state(m, "two", NULL), RSFD_OK);
  assert_int_equal(rsfd_model_set_state_element(m, 1, 3, 0), RSFD_OK);
  assert_int_equal(rsfd_model_clone(m, &c), RSFD_OK);
  assert_int_equal(rsfd_model_state_count(c), 2);
  assert_string_equal(rsfd_model_get_state_name(c, 1), "two");
  assert_int_equal(listed(c, 1, 3), 0);
  /* deep: changing the original leaves the copy */
  assert_int_equal(rsfd_model_set_state_element(m, 1, 3, 1), RSFD_OK);
  assert_int_equal(rsfd_model_add_state(m, "three", NULL), RSFD_OK);
  assert_int_equal(listed(c, 1, 3), 0);
  assert_int_equal(rsfd_model_state_count(c), 2);
  rsfd_model_destroy(m);
  assert_int_equal(rsfd_model_apply_state(c, 1), RSFD_OK);
  assert_int_equal(enabled_of(c, 3), 0);
  rsfd_model_destroy(c);
}

/* ---- the reference model --------------------------------------------------- */

/* Applying each named state gives exactly rsfd_reference_set_state's flags,
 * from any state the model was in before. */
static void reference_states(void **state) {
  (void)state;
  rsfd_model *m = NULL, *ref = NULL;
  assert_int_equal(rsfd_reference_create(&m, RSFD_STATE_MISALIGNMENT, NULL), RSFD_OK);
  assert_int_equal(rsfd_reference_create(&ref, RSFD_STATE_NORMAL, NULL), RSFD_OK);
  assert_int_equal(rsfd_model_state_count(m), 3);
  const int n = rsfd_model_element_count(m);
  for (int before = 0; before < 3; ++before)
    for (int st = 0; st < 3; ++st) {
      const char *name = rsfd_reference_state_name((rsfd_reference_state)st);
      assert_string_equal(rsfd_model_get_state_name(m, st), name);
      assert_int_equal(rsfd_model_find_state(m, name), st);
      assert_int_equal(rsfd_reference_set_state(m, (rsfd_reference_state)before), RSFD_OK);
      assert_int_equal(rsfd_model_apply_state(m, st), RSFD_OK);
      assert_int_equal(rsfd_reference_set_state(ref, (rsfd_reference_state)st), RSFD_OK);
      for (int e = 0; e < n; ++e) assert_int_equal(enabled_of(m, e), enabled_of(ref, e));
    }
  /* the paper's lists: normal {off: coupling, rub}, misalignment {on:
   * coupling, off: rub}, misalignment-rubbing {on: coupling, rub} */
  const int cp = rsfd_model_find(m, RSFD_ITEM_ELEMENT, "coupling");
  const int rb = rsfd_model_find(m, RSFD_ITEM_ELEMENT, "rub");
  assert_int_equal(listed(m, 0, cp), 0);
  assert_int_equal(listed(m, 0, rb), 0);
  assert_int_equal(listed(m, 1, cp), 1);
  assert_int_equal(listed(m, 1, rb), 0);
  assert_int_equal(listed(m, 2, cp), 1);
  assert_int_equal(listed(m, 2, rb), 1);
  for (int e = 0; e < n; ++e)
    if (e != cp && e != rb)
      for (int st = 0; st < 3; ++st) assert_int_equal(listed(m, st, e), -1);
  rsfd_model_destroy(m);
  rsfd_model_destroy(ref);
}

/* ---- model files ------------------------------------------------------------- */

#define HEAD                                                                        \
  "{\"format\": \"rotorsfd-model\", \"version\": 1,\n"                              \
  " \"stations\": [{\"name\": \"A\", \"mass\": 1}, {\"mass\": 2}],\n"               \
  " \"springs\": [{\"between\": [\"A\", \"ground\"], \"stiffness\": 1e6},\n"        \
  "             {\"between\": [1, \"ground\"], \"stiffness\": 1e6}],\n"             \
  " \"elements\": [{\"type\": \"rub\", \"name\": \"rub\", \"station\": \"A\"},\n"   \
  "              {\"type\": \"rub\", \"name\": \"rub2\", \"station\": 1},\n"        \
  "              {\"type\": \"misalign2x\", \"station\": 1}]"

static rsfd_model *load_ok(const char *text) {
  char msg[RSFD_MODEL_FILE_MSG_MAX];
  rsfd_model *m = NULL;
  const int rc = rsfd_model_load_json_string(&m, text, strlen(text), msg);
  if (rc != RSFD_OK) fail_msg("unexpected failure %d: %s", rc, msg);
  return m;
}

static void load_fails(const char *text, const char *expect) {
  char msg[RSFD_MODEL_FILE_MSG_MAX];
  rsfd_model *m = (rsfd_model *)&msg; /* must be reset to NULL */
  assert_int_equal(rsfd_model_load_json_string(&m, text, strlen(text), msg), RSFD_EFILE);
  assert_null(m);
  assert_contains(msg, expect);
}

/* the states in the file's order (not sorted), by name or index */
static void file_states_in_order(void **state) {
  (void)state;
  rsfd_model *m = load_ok(HEAD ",\n \"states\": {\"zulu\": {\"off\": [\"rub\", 2]},\n"
                               "  \"_comment\": \"ignored\",\n"
                               "  \"alpha\": {\"on\": [\"rub2\"], \"off\": [\"rub\"]},\n"
                               "  \"mike\": {}}}");
  assert_int_equal(rsfd_model_state_count(m), 3);
  assert_string_equal(rsfd_model_get_state_name(m, 0), "zulu");
  assert_string_equal(rsfd_model_get_state_name(m, 1), "alpha");
  assert_string_equal(rsfd_model_get_state_name(m, 2), "mike");
  assert_int_equal(listed(m, 0, 0), 0);
  assert_int_equal(listed(m, 0, 1), -1);
  assert_int_equal(listed(m, 0, 2), 0);
  assert_int_equal(listed(m, 1, 0), 0);
  assert_int_equal(listed(m, 1, 1), 1);
  for (int e = 0; e < 3; ++e) assert_int_equal(listed(m, 2, e), -1);
  rsfd_model_destroy(m);
}

static void file_state_errors(void **state) {
  (void)state;
  load_fails(HEAD ", \"states\": {\"normal\": {\"off\": [\"rub\", \"rb\"]}}}",
             "<string>: states.normal.off[1]: unknown element \"rb\"");
  load_fails(HEAD ", \"states\": {\"f\": {\"on\": [\"rub\"], \"off\": [\"rub2\", \"rub\"]}}}",
             "states.f.off[1]: element \"rub\" is both on and off");
  load_fails(HEAD ", \"states\": {\"f\": {\"off\": [2, 2]}}}",
             "states.f.off[1]: element 2 is listed twice");
  load_fails(HEAD ", \"states\": {\"f\": {\"of\": [\"rub\"]}}}",
             "states.f.of: unknown key \"of\"");
  load_fails(HEAD ", \"states\": {\"f\": {\"on\": [3]}}}",
             "states.f.on[0]: element index 3 is outside 0..2");
  load_fails(HEAD ", \"states\": {\"f\": {\"on\": [0.5]}}}",
             "states.f.on[0]: element index 0.5 is not an integer");
  load_fails(HEAD ", \"states\": {\"f\": {\"on\": [true]}}}",
             "states.f.on[0]: expected an element name or index, got true");
  load_fails(HEAD ", \"states\": {\"f\": {\"on\": \"rub\"}}}",
             "states.f.on: expected an array, got a string");
  load_fails(HEAD ", \"states\": {\"f\": [\"rub\"]}}", "states.f: expected an object, got an array");
  load_fails(HEAD ", \"states\": [{\"name\": \"f\"}]}",
             "states: expected an object (state names as keys), got an array");
  load_fails(HEAD ", \"states\": {\"bad name\": {}}}",
             "states.bad name: name \"bad name\" must be 1..31 characters");
  load_fails(HEAD ", \"states\": {\"f\": {}, \"f\": {}}}", "duplicate object key");
  load_fails(HEAD ", \"study\": [1, 2]}", "<string>: study: expected an object, got an array");
}

/* "study" is the rotorsfd command's: any object is accepted and left alone */
static void study_section_ignored(void **state) {
  (void)state;
  rsfd_model *a = load_ok(HEAD "}");
  rsfd_model *b = load_ok(HEAD ", \"study\": {\"vars\": [\"sfd*.clearance=4e-5:2e-4\"], "
                               "\"anything\": {\"nested\": [1, null]}}}");
  assert_int_equal(rsfd_model_element_count(a), rsfd_model_element_count(b));
  assert_int_equal(rsfd_model_state_count(b), 0);
  rsfd_model_destroy(a);
  rsfd_model_destroy(b);
}

static char *temp_path(void) {
  const char *dir = getenv("TMPDIR");
  if (!dir || !*dir) dir = "/tmp";
  char *p = malloc(strlen(dir) + 32);
  assert_non_null(p);
  sprintf(p, "%s/rsfd_states_XXXXXX", dir);
  const int fd = mkstemp(p);
  assert_true(fd >= 0);
  close(fd);
  return p;
}

static char *read_all(const char *path) {
  FILE *f = fopen(path, "rb");
  assert_non_null(f);
  char *s = calloc(1, 1 << 20);
  assert_non_null(s);
  const size_t n = fread(s, 1, (1 << 20) - 1, f);
  s[n] = 0;
  fclose(f);
  return s;
}

/* save, load, compare the states; the second save is byte-identical */
static void file_round_trip(void **state) {
  (void)state;
  rsfd_model *m = four_elements();
  assert_int_equal(rsfd_model_set_name(m, RSFD_ITEM_ELEMENT, 3, "d"), RSFD_OK);
  int s = -1;
  assert_int_equal(rsfd_model_add_state(m, "late", &s), RSFD_OK);
  assert_int_equal(rsfd_model_set_state_element(m, s, 3, 1), RSFD_OK);
  assert_int_equal(rsfd_model_set_state_element(m, s, 0, 0), RSFD_OK);
  assert_int_equal(rsfd_model_set_state_element(m, s, 2, 1), RSFD_OK);
  assert_int_equal(rsfd_model_add_state(m, "early", NULL), RSFD_OK); /* lists nothing */
  assert_int_equal(rsfd_model_add_state(m, "mid", &s), RSFD_OK);
  assert_int_equal(rsfd_model_set_state_element(m, s, 1, 0), RSFD_OK);
  char *p1 = temp_path(), *p2 = temp_path(), msg[RSFD_MODEL_FILE_MSG_MAX];
  assert_int_equal(rsfd_model_save_json(m, p1), RSFD_OK);
  rsfd_model *back = NULL;
  if (rsfd_model_load_json(&back, p1, msg) != RSFD_OK) fail_msg("%s", msg);
  assert_int_equal(rsfd_model_state_count(back), 3);
  for (int i = 0; i < 3; ++i) {
    assert_string_equal(rsfd_model_get_state_name(back, i), rsfd_model_get_state_name(m, i));
    for (int e = 0; e < 4; ++e) assert_int_equal(listed(back, i, e), listed(m, i, e));
  }
  assert_int_equal(rsfd_model_save_json(back, p2), RSFD_OK);
  char *t1 = read_all(p1), *t2 = read_all(p2);
  assert_string_equal(t1, t2);
  assert_non_null(strstr(t1, "\"late\": {\n      \"on\": [\n        \"c\",\n        \"d\"\n"));
  /* a model without states writes no "states" key */
  rsfd_model *bare = four_elements();
  assert_int_equal(rsfd_model_save_json(bare, p2), RSFD_OK);
  free(t2);
  t2 = read_all(p2);
  assert_null(strstr(t2, "\"states\""));
  free(t1);
  free(t2);
  unlink(p1);
  unlink(p2);
  free(p1);
  free(p2);
  rsfd_model_destroy(bare);
  rsfd_model_destroy(back);
  rsfd_model_destroy(m);
}

/* the shipped reference model carries the paper's three states, as built */
static void shipped_reference_states(void **state) {
  (void)state;
  char msg[RSFD_MODEL_FILE_MSG_MAX];
  rsfd_model *file = NULL, *ref = NULL;
  if (rsfd_model_load_json(&file, RSFD_SOURCE_DIR "/examples/models/reference.json", msg) !=
      RSFD_OK)
    fail_msg("%s", msg);
  assert_int_equal(rsfd_reference_create(&ref, RSFD_STATE_NORMAL, NULL), RSFD_OK);
  assert_int_equal(rsfd_model_state_count(file), 3);
  for (int i = 0; i < 3; ++i) {
    assert_string_equal(rsfd_model_get_state_name(file, i), rsfd_model_get_state_name(ref, i));
    for (int e = 0; e < rsfd_model_element_count(ref); ++e)
      assert_int_equal(listed(file, i, e), listed(ref, i, e));
  }
  rsfd_model_destroy(file);
  rsfd_model_destroy(ref);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(add_find_name),
      cmocka_unit_test(add_rejects),
      cmocka_unit_test(elements_listed_and_applied),
      cmocka_unit_test(element_calls_reject),
      cmocka_unit_test(grows),
      cmocka_unit_test(clone_copies_states),
      cmocka_unit_test(reference_states),
      cmocka_unit_test(file_states_in_order),
      cmocka_unit_test(file_state_errors),
      cmocka_unit_test(study_section_ignored),
      cmocka_unit_test(file_round_trip),
      cmocka_unit_test(shipped_reference_states),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
