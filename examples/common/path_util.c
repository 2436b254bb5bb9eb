/* Output paths (path_util.h). */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>

#include "path_util.h"

int path_join(char *buf, size_t n, const char *dir, const char *name, const char *prefix) {
  int len = snprintf(buf, n, "%s/%s", dir, name);
  if (len < 0 || (size_t)len >= n) {
    fprintf(stderr, "%spath too long: %s/%s\n", prefix, dir, name);
    return -1;
  }
  return 0;
}

int path_make_dir(const char *path, const char *option, const char *prefix) {
  char buf[4096];
  size_t len = strlen(path);
  if (len == 0 || len >= sizeof buf) {
    fprintf(stderr, "%s%s: bad directory name '%s'\n", prefix, option, path);
    return -1;
  }
  memcpy(buf, path, len + 1);
  /* every prefix ending before a '/', then the whole path */
  for (size_t i = 1; i <= len; ++i) {
    if (buf[i] != '/' && buf[i] != '\0') continue;
    char c = buf[i];
    buf[i] = '\0';
    if (mkdir(buf, 0777) != 0 && errno != EEXIST) {
      fprintf(stderr, "%s%s: cannot create directory %s: %s\n", prefix, option, buf,
              strerror(errno));
      return -1;
    }
    buf[i] = c;
  }
  struct stat st;
  if (stat(path, &st) != 0 || !S_ISDIR(st.st_mode)) {
    fprintf(stderr, "%s%s: %s is not a directory\n", prefix, option, path);
    return -1;
  }
  return 0;
}
