/* Files written whole or not at all: each report and output file goes to a
 * temporary name in its own directory and is renamed over the final name
 * only once it is complete and on disk. A full disk or a stopped program
 * leaves the old complete file (or none), never a truncated one. */
#ifndef ROTORSFD_ATOMIC_FILE_H
#define ROTORSFD_ATOMIC_FILE_H

#include <stdio.h>

#define ATOMIC_FILE_PATH 4300

typedef struct atomic_file {
  FILE *f;                      /* write here; NULL once committed or aborted */
  char path[ATOMIC_FILE_PATH];  /* the final name, DIR/NAME */
  char tmp[ATOMIC_FILE_PATH];   /* DIR/.NAME.tmp-XXXXXX */
  const char *prefix;           /* of the messages, e.g. "rotorsfd study: " */
} atomic_file;

/* Create DIR/.NAME.tmp-XXXXXX (mode 0666 less the umask) and open it for
 * writing in a->f. 0, or -1 with a message on stderr starting prefix. */
int atomic_file_open(atomic_file *a, const char *dir, const char *name, const char *prefix);
/* Flush, fsync and close the temporary file and rename it to the final name.
 * On any error (a write that failed earlier included) the temporary file is
 * removed, the final name keeps what it had, and a message is printed.
 * 0 or -1. */
int atomic_file_commit(atomic_file *a);
/* Close and remove the temporary file; the final name is untouched. Safe to
 * call after a commit (it does nothing then). */
void atomic_file_abort(atomic_file *a);

#endif /* ROTORSFD_ATOMIC_FILE_H */
