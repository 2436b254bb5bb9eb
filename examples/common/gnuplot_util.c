/* gnuplot helpers shared by the figure writers (gnuplot_util.h). */
#define _POSIX_C_SOURCE 200809L /* popen */
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "gnuplot_util.h"
#include "path_util.h"

int gnuplot_available(void) { return system("gnuplot --version >/dev/null 2>&1") == 0; }

void gnuplot_terminal(FILE *f, int width, int height) {
  fprintf(f,
          "set encoding utf8\n"
          "if (strstrt(GPVAL_TERMINALS, \"pngcairo\") > 0) {\n"
          "  set terminal pngcairo enhanced size %d,%d font \"sans,11\"\n"
          "} else {\n"
          "  set terminal png enhanced size %d,%d\n"
          "}\n",
          width, height, width, height);
}

int gnuplot_run(const char *dir, const char *script, const char *png, const char *prefix) {
  char path[4200];
  struct stat sb;
  if (path_join(path, sizeof path, dir, png)) return -1;
  remove(path);
  FILE *p = popen("gnuplot", "w");
  if (!p) {
    fprintf(stderr, "%scannot run gnuplot: %s\n", prefix, strerror(errno));
    return -1;
  }
  /* a single-quoted gnuplot string: '' is a quote, backslashes are literal */
  fputs("cd '", p);
  for (const char *s = dir; *s; ++s) {
    if (*s == '\'') fputc('\'', p);
    fputc(*s, p);
  }
  fprintf(p, "'\nload '%s'\n", script);
  if (pclose(p) != 0) {
    fprintf(stderr, "%sgnuplot failed on %s/%s\n", prefix, dir, script);
    remove(path);
    return -1;
  }
  if (stat(path, &sb) != 0 || sb.st_size == 0) {
    fprintf(stderr, "%sgnuplot did not write %s\n", prefix, path);
    return -1;
  }
  return 0;
}
