/* Files written whole or not at all (atomic_file.h). */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "atomic_file.h"

int atomic_file_open(atomic_file *a, const char *dir, const char *name, const char *prefix) {
  a->f = NULL;
  a->prefix = prefix;
  a->tmp[0] = '\0';
  const int n1 = snprintf(a->path, sizeof a->path, "%s/%s", dir, name);
  /* in the same directory, so that the rename stays on one file system */
  const int n2 = snprintf(a->tmp, sizeof a->tmp, "%s/.%s.tmp-XXXXXX", dir, name);
  if (n1 < 0 || (size_t)n1 >= sizeof a->path || n2 < 0 || (size_t)n2 >= sizeof a->tmp) {
    fprintf(stderr, "%spath too long: %s/%s\n", prefix, dir, name);
    a->tmp[0] = '\0';
    return -1;
  }
  const int fd = mkstemp(a->tmp);
  if (fd < 0) {
    fprintf(stderr, "%scannot write %s: %s\n", prefix, a->path, strerror(errno));
    a->tmp[0] = '\0';
    return -1;
  }
  /* mkstemp's 0600 would make a report unreadable to others: the mode
   * fopen would give (umask is process-wide: the writers are single-threaded) */
  const mode_t um = umask(077);
  umask(um);
  if (fchmod(fd, 0666 & ~um) != 0 || !(a->f = fdopen(fd, "w"))) {
    fprintf(stderr, "%scannot write %s: %s\n", prefix, a->path, strerror(errno));
    close(fd);
    remove(a->tmp);
    a->tmp[0] = '\0';
    return -1;
  }
  return 0;
}

int atomic_file_commit(atomic_file *a) {
  if (!a->f) return -1;
  int err = 0;
  const int failed = ferror(a->f);
  /* a write that failed earlier: flushing again names the reason (ENOSPC) */
  if (fflush(a->f) != 0) err = errno;
  else if (failed) err = EIO;
  /* on disk before the rename: else a crash could leave an empty file under
   * the final name on file systems that reorder the two */
  if (!err && fsync(fileno(a->f)) != 0 && errno != EINVAL && errno != EROFS) err = errno;
  if (fclose(a->f) != 0 && !err) err = errno;
  a->f = NULL;
  if (!err && rename(a->tmp, a->path) != 0) err = errno;
  if (err) {
    fprintf(stderr, "%serror writing %s: %s\n", a->prefix, a->path, strerror(err));
    remove(a->tmp);
    a->tmp[0] = '\0';
    return -1;
  }
  a->tmp[0] = '\0';
  return 0;
}

void atomic_file_abort(atomic_file *a) {
  if (a->f) fclose(a->f);
  a->f = NULL;
  if (a->tmp[0]) remove(a->tmp);
  a->tmp[0] = '\0';
}
