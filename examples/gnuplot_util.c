/* gnuplot helpers shared by the figure writers (gnuplot_util.h). */
#include <stdlib.h>

#include "gnuplot_util.h"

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
