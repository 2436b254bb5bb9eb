/* rotorsfd — where its documentation is, for the --help texts: the man page
 * and the Markdown pages installed beside the program (share/doc/rotorsfd
 * under its prefix, found from the program's own path), else the
 * configured install directory. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "rotorsfd_cli.h"

#ifndef RSFD_DOCDIR_REL /* CMAKE_INSTALL_DOCDIR, relative to the prefix */
#define RSFD_DOCDIR_REL "share/doc/rotorsfd"
#endif
#ifndef RSFD_DOCDIR_FULL /* CMAKE_INSTALL_FULL_DOCDIR */
#define RSFD_DOCDIR_FULL "/usr/local/share/doc/rotorsfd"
#endif

/* PREFIX/RSFD_DOCDIR_REL where PREFIX is the directory above the program's
 * (bin/..), if the pages are there; else RSFD_DOCDIR_FULL. */
static void doc_dir(char *buf, size_t n) {
  char exe[4096];
  const ssize_t len = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (len > 0) {
    exe[len] = '\0';
    for (int up = 0; up < 2; ++up) { /* bin/rotorsfd -> the prefix */
      char *slash = strrchr(exe, '/');
      if (!slash) break;
      *slash = '\0';
    }
    if (snprintf(buf, n, "%s/%s", exe[0] ? exe : "", RSFD_DOCDIR_REL) < (int)n) {
      char page[4200];
      snprintf(page, sizeof page, "%s/cli.md", buf);
      if (access(page, R_OK) == 0) return;
    }
  }
  snprintf(buf, n, "%s", RSFD_DOCDIR_FULL);
}

void cli_print_docs(FILE *f, const char *page) {
  char dir[4096];
  doc_dir(dir, sizeof dir);
  fprintf(f, "Documentation: 'man rotorsfd' and %s/%s.\n", dir, page);
}
