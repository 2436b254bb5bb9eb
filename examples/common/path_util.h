/* Output paths: what the command line's writers, the study's report and its
 * figures share about directories and file names. Messages go to stderr,
 * one line each, starting with prefix (the command's, "rotorsfd study: "). */
#ifndef ROTORSFD_PATH_UTIL_H
#define ROTORSFD_PATH_UTIL_H

#include <stddef.h>

/* DIR/NAME into buf (size n); 0, or -1 (and a message) if too long. */
int path_join(char *buf, size_t n, const char *dir, const char *name, const char *prefix);
/* mkdir -p PATH; 0 once it is a directory, else -1 and a message naming
 * option (the command-line option that gave the path). */
int path_make_dir(const char *path, const char *option, const char *prefix);

#endif /* ROTORSFD_PATH_UTIL_H */
