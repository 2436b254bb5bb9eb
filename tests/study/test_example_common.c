/* The helpers the CLI and the study share (examples/common/): output paths,
 * files written whole (atomic_file) and what they read off a model. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <dirent.h>
#include <signal.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmocka.h>

#include "atomic_file.h"
#include "gnuplot_util.h"
#include "model_util.h"
#include "path_util.h"

static void paths(void **state) {
  (void)state;
  char buf[16], dir[64], deep[128], file[160];
  assert_int_equal(path_join(buf, sizeof buf, "out", "a.csv", "test: "), 0);
  assert_string_equal(buf, "out/a.csv");
  assert_int_equal(path_join(buf, 9, "out", "a.csv", "test: "), -1); /* 9 bytes: one short */
  /* mkdir -p, twice (an existing directory is fine), then a file in the way */
  snprintf(dir, sizeof dir, "/tmp/rsfd-common-%ld", (long)getpid());
  snprintf(deep, sizeof deep, "%s/a/b/c", dir);
  assert_int_equal(path_make_dir(deep, "--out", "test: "), 0);
  assert_int_equal(path_make_dir(deep, "--out", "test: "), 0);
  struct stat st;
  assert_int_equal(stat(deep, &st), 0);
  assert_true(S_ISDIR(st.st_mode));
  snprintf(file, sizeof file, "%s/f", dir);
  FILE *f = fopen(file, "w");
  assert_non_null(f);
  fclose(f);
  assert_int_equal(path_make_dir(file, "--out", "test: "), -1);
  snprintf(deep, sizeof deep, "%s/f/x", dir);
  assert_int_equal(path_make_dir(deep, "--out", "test: "), -1);
  assert_int_equal(path_make_dir("", "--out", "test: "), -1);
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
  double balls = 0, ratio = 0;
  rsfd_bearing_get(rsfd_model_bearing(m, b), RSFD_BEARING_BALLS, &balls);
  assert_int_equal(rsfd_bearing_get_cage_ratio(rsfd_model_bearing(m, b), &ratio), RSFD_OK);
  assert_true(vc == balls * ratio);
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

/* The whole content of path into buf (n bytes, NUL-terminated); its length or -1. */
static long slurp(const char *path, char *buf, size_t n) {
  FILE *f = fopen(path, "rb");
  if (!f) return -1;
  const size_t got = fread(buf, 1, n - 1, f);
  fclose(f);
  buf[got] = '\0';
  return (long)got;
}

/* The entries of dir other than . and .. */
static int entries(const char *dir) {
  DIR *d = opendir(dir);
  int n = 0;
  for (struct dirent *e; d && (e = readdir(d));)
    if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..")) ++n;
  if (d) closedir(d);
  return n;
}

/* A committed file replaces the old one whole; an aborted one and one whose
 * writes failed (a file-size limit standing in for a full disk) leave the
 * old file as it was and no temporary file. */
static void atomic_files(void **state) {
  (void)state;
  char dir[64], path[128], buf[1 << 16];
  snprintf(dir, sizeof dir, "/tmp/rsfd-atomic-%ld", (long)getpid());
  snprintf(path, sizeof path, "%s/report.json", dir);
  assert_int_equal(mkdir(dir, 0777), 0);
  atomic_file a;
  assert_int_equal(atomic_file_open(&a, dir, "report.json", "test: "), 0);
  fputs("old, complete\n", a.f);
  assert_int_equal(entries(dir), 1); /* only the temporary name so far */
  assert_int_equal(atomic_file_commit(&a), 0);
  assert_int_equal(slurp(path, buf, sizeof buf), 14);
  assert_string_equal(buf, "old, complete\n");

  assert_int_equal(atomic_file_open(&a, dir, "report.json", "test: "), 0);
  fputs("half", a.f);
  atomic_file_abort(&a);
  assert_string_equal((slurp(path, buf, sizeof buf), buf), "old, complete\n");
  assert_int_equal(entries(dir), 1);

  /* writes past 4096 bytes fail (EFBIG, SIGXFSZ ignored) as on a full disk */
  struct rlimit old, lim;
  assert_int_equal(getrlimit(RLIMIT_FSIZE, &old), 0);
  lim = old; /* the soft limit only: a non-root process could not raise the hard one back */
  lim.rlim_cur = old.rlim_max != RLIM_INFINITY && old.rlim_max < 4096 ? old.rlim_max : 4096;
  void (*prev)(int) = signal(SIGXFSZ, SIG_IGN);
  assert_int_equal(setrlimit(RLIMIT_FSIZE, &lim), 0);
  assert_int_equal(atomic_file_open(&a, dir, "report.json", "test: "), 0);
  for (int i = 0; i < 2000; ++i) fputs("0123456789", a.f);
  const int rc = atomic_file_commit(&a);
  setrlimit(RLIMIT_FSIZE, &old);
  signal(SIGXFSZ, prev);
  assert_int_equal(rc, -1);
  assert_string_equal((slurp(path, buf, sizeof buf), buf), "old, complete\n");
  assert_int_equal(entries(dir), 1);

  /* a new file: nothing under the final name after a failure */
  assert_int_equal(atomic_file_open(&a, dir, "new.csv", "test: "), 0);
  atomic_file_abort(&a);
  atomic_file_abort(&a); /* twice: harmless */
  assert_int_equal(entries(dir), 1);
  assert_int_equal(remove(path), 0);
  assert_int_equal(rmdir(dir), 0);
}

/* gnuplot_run_jobs with a stand-in gnuplot on PATH (a shell script that
 * reads the commands, writes "PNG" into the file they name, after a delay
 * that makes the jobs overlap, and fails for a script named bad.gp): eight
 * jobs on three slots, one in a directory that does not exist (its start
 * fails), one whose gnuplot fails. Every other figure is drawn, the two
 * failures are each their own job's, the call returns -1 and does not hang
 * (a start that failed used to keep its slot busy for ever), and no
 * temporary file is left. */
static void gnuplot_jobs(void **state) {
  (void)state;
  char dir[64], bin[96], script[160], path[4200], oldpath[4096];
  snprintf(dir, sizeof dir, "/tmp/rsfd-gnuplot-%ld", (long)getpid());
  snprintf(bin, sizeof bin, "%s/bin", dir);
  assert_int_equal(path_make_dir(bin, "bin", "test: "), 0);
  snprintf(script, sizeof script, "%s/gnuplot", bin);
  FILE *f = fopen(script, "w");
  assert_non_null(f);
  fputs("#!/bin/sh\n"
        "if [ \"${1:-}\" = \"--version\" ]; then echo stand-in; exit 0; fi\n"
        "while IFS= read -r line; do\n"
        "  case $line in\n"
        "    \"cd '\"*) d=${line#cd \\'}; d=${d%\\'} ;;\n"
        "    \"rsfd_png = '\"*) p=${line#rsfd_png = \\'}; p=${p%\\'} ;;\n"
        "    \"load 'bad.gp'\"*) exit 1 ;;\n"
        "  esac\n"
        "done\n"
        "sleep 0.05\n"
        "printf PNG >\"$d/$p\"\n",
        f);
  assert_int_equal(fclose(f), 0);
  assert_int_equal(chmod(script, 0755), 0);
  const char *was = getenv("PATH");
  snprintf(oldpath, sizeof oldpath, "%s", was ? was : "/usr/bin:/bin");
  snprintf(path, sizeof path, "%s:%s", bin, oldpath);
  setenv("PATH", path, 1);
  static const char *const png[8] = {"a.png", "b.png", "c.png", "d.png",
                                     "e.png", "f.png", "g.png", "h.png"};
  char missing[96];
  snprintf(missing, sizeof missing, "%s/no-such-dir", dir);
  gnuplot_job jobs[8];
  for (int i = 0; i < 8; ++i) {
    jobs[i].dir = i == 2 ? missing : dir;
    jobs[i].script = i == 5 ? "bad.gp" : "good.gp";
    jobs[i].png = png[i];
    jobs[i].rc = 42;
  }
  assert_int_equal(gnuplot_run_jobs(jobs, 8, 3, "test: "), -1);
  setenv("PATH", oldpath, 1);
  for (int i = 0; i < 8; ++i) {
    char file[160];
    struct stat st;
    snprintf(file, sizeof file, "%s/%s", dir, png[i]);
    const int there = stat(file, &st) == 0 && st.st_size == 3;
    if (i == 2 || i == 5) {
      assert_int_equal(jobs[i].rc, -1);
      assert_false(there);
    } else {
      assert_int_equal(jobs[i].rc, 0);
      assert_true(there);
    }
    remove(file);
  }
  DIR *d = opendir(dir);
  assert_non_null(d);
  const struct dirent *e;
  while ((e = readdir(d)) != NULL) assert_null(strstr(e->d_name, ".tmp-"));
  closedir(d);
  remove(script);
  rmdir(bin);
  assert_int_equal(rmdir(dir), 0);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(paths),
      cmocka_unit_test(atomic_files),
      cmocka_unit_test(model_queries),
      cmocka_unit_test(gnuplot_jobs),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
