/* Internal: the length of a 2-vector whose squared length the caller has
 * already formed (it usually needs it too). sqrt of the square is one
 * instruction; hypot's care is needed only where the squares over- or
 * underflow, so it is taken only there. */
#ifndef RSFD_NORM2_H
#define RSFD_NORM2_H

#include <math.h>

static inline double rsfd_norm2(double x, double y, double sq) {
  return sq < 1e300 && sq > 1e-300 ? sqrt(sq) : hypot(x, y);
}

#endif
