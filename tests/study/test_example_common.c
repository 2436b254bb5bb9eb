/* The helpers the CLI and the study share (examples/common/): output paths
 * and what they read off a model. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmocka.h>

#include "model_util.h"
#include "path_util.h"

static void paths(void **state) {
  (void)state;
  char buf[16], dir[64], deep[128], file[160];
  assert_int_equal(path_join(buf, sizeof buf, "out", "a.csv"), 0);
  assert_string_equal(buf, "out/a.csv");
  assert_int_equal(path_join(buf, 9, "out", "a.csv"), -1); /* 9 bytes: one short */
  /* mkdir -p, twice (an existing directory is fine), then a file in the way */
  snprintf(dir, sizeof dir, "/tmp/rsfd-common-%ld", (long)getpid());
  snprintf(deep, sizeof deep, "%s/a/b/c", dir);
  assert_int_equal(path_make_dir(deep, "--out"), 0);
  assert_int_equal(path_make_dir(deep, "--out"), 0);
  struct stat st;
  assert_int_equal(stat(deep, &st), 0);
  assert_true(S_ISDIR(st.st_mode));
  snprintf(file, sizeof file, "%s/f", dir);
  FILE *f = fopen(file, "w");
  assert_non_null(f);
  fclose(f);
  assert_int_equal(path_make_dir(file, "--out"), -1);
  snprintf(deep, sizeof deep, "%s/f/x", dir);
  assert_int_equal(path_make_dir(deep, "--out"), -1);
  assert_int_equal(path_make_dir("", "--out"), -1);
  char cmd[128];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
  assert_int_equal(system(cmd), 0);
}

static void model_queries(void **state) {
  (void)state;
  rsfd_model *m;
  assert_int_equal(rsfd_reference_create(&m, RSFD_STATE_MISALIGNMENT, NULL), RSFD_OK);
  /* the VC order: the first bearing's n_balls x cage ratio */
  int b = -2;
  const double vc = model_vc_order(m, &b);
  assert_true(b >= 0);
  assert_true(model_element_is(m, b, RSFD_ELEMENT_BEARING));
  double balls = 0;
  rsfd_bearing_get(rsfd_model_bearing(m, b), RSFD_BEARING_BALLS, &balls);
  assert_true(vc == balls * rsfd_bearing_cage_ratio(rsfd_model_bearing(m, b)));
  for (int i = 0; i < b; ++i) assert_false(model_element_is(m, i, RSFD_ELEMENT_BEARING));
  assert_false(model_element_is(m, -1, RSFD_ELEMENT_BEARING));
  assert_true(model_vc_order(m, NULL) == vc);
  /* the coupling's kinematics by name */
  const int k = model_coupling_of(m);
  assert_true(k >= 0 && k < MODEL_N_COUPLING_KINDS);
  assert_string_equal(model_coupling_kind_name(RSFD_COUPLING_SLEEVE), "sleeve");
  assert_string_equal(model_coupling_kind_name(RSFD_COUPLING_PROJECTION), "projection");
  assert_string_equal(model_coupling_kind_name(7), "?");
  /* station labels: the name, or station<i> */
  char buf[RSFD_NAME_MAX + 16];
  double st = -1;
  rsfd_model_get(m, RSFD_MODEL_RESPONSE_STATION, &st);
  model_station_label(m, (int)st, buf, sizeof buf);
  assert_string_equal(buf, rsfd_model_get_name(m, RSFD_ITEM_STATION, (int)st));
  rsfd_model_destroy(m);
  /* a model without bearing or coupling */
  assert_int_equal(rsfd_model_create(&m), RSFD_OK);
  int s0;
  assert_int_equal(rsfd_model_add_station(m, 1.0, 0.0, &s0), RSFD_OK);
  b = 5;
  assert_true(model_vc_order(m, &b) == -1 && b == -1);
  assert_int_equal(model_coupling_of(m), -1);
  model_station_label(m, s0, buf, sizeof buf);
  assert_string_equal(buf, "station0");
  rsfd_model_destroy(m);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(paths),
      cmocka_unit_test(model_queries),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
