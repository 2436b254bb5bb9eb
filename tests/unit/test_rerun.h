/* A test that runs its own program again, with one environment variable set
 * and "--dump" as its argument, and reads what that run prints: for what a
 * library reads from the environment once, when it is loaded (OpenBLAS's
 * OPENBLAS_NUM_THREADS). Needs _POSIX_C_SOURCE 200809L before any header. */
#ifndef RSFD_TEST_RERUN_H
#define RSFD_TEST_RERUN_H

#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include "test_util.h"

/* Runs the program at path with "--dump" and name=value; its standard
 * output, malloc'ed, into *out; fails the test unless it exits with 0. */
static inline void test_rerun(const char *path, const char *name, const char *value,
                              char **out) {
  int fd[2];
  assert_int_equal(pipe(fd), 0);
  pid_t pid = fork();
  assert_true(pid >= 0);
  if (pid == 0) {
    dup2(fd[1], STDOUT_FILENO);
    close(fd[0]);
    close(fd[1]);
    setenv(name, value, 1);
    execl(path, path, "--dump", (char *)NULL);
    _exit(127);
  }
  close(fd[1]);
  size_t len = 0, cap = 1 << 16;
  char *buf = malloc(cap);
  assert_non_null(buf);
  for (ssize_t r; (r = read(fd[0], buf + len, cap - len - 1)) > 0;) {
    len += (size_t)r;
    if (cap - len < 4096) {
      cap *= 2;
      buf = realloc(buf, cap);
      assert_non_null(buf);
    }
  }
  close(fd[0]);
  buf[len] = '\0';
  int status;
  assert_int_equal(waitpid(pid, &status, 0), pid);
  assert_true(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  *out = buf;
}

/* For main: with "--dump" as the argument, print what the test compares
 * through dump and return the exit status; otherwise -1 (run the tests). */
static inline int test_rerun_dump_mode(int argc, char **argv, void (*dump)(FILE *)) {
  if (argc > 1 && strcmp(argv[1], "--dump") == 0) {
    dump(stdout);
    return fflush(stdout) == 0 ? 0 : 1;
  }
  return -1;
}

/* Fails the test where two runs' outputs differ, naming the first byte. */
static inline void test_rerun_same(const char *a, const char *b, const char *what) {
  if (strcmp(a, b) != 0) {
    size_t i = 0;
    while (a[i] == b[i]) ++i;
    fail_msg("%s: the outputs differ from byte %zu (\"%.40s\" against \"%.40s\")", what, i,
             a + i, b + i);
  }
}

/* The bits of v[0..len) as hexadecimal words on one line. */
static inline void test_print_bits(FILE *f, const double *v, size_t len) {
  for (size_t i = 0; i < len; ++i) {
    uint64_t b;
    memcpy(&b, &v[i], sizeof b);
    fprintf(f, "%016llx%c", (unsigned long long)b, i + 1 < len ? ' ' : '\n');
  }
}

#endif
