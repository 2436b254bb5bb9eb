/* The ellipse of two phasors (study_ellipse.h). */
#include <math.h>

#include "study_ellipse.h"

double study_ellipse_axis_ratio(const double X[2], const double Y[2], double *major) {
  /* X + iY and X - iY, with X = X0 + i X1 and Y = Y0 + i Y1 */
  const double af = hypot(X[0] - Y[1], X[1] + Y[0]) / 2, ab = hypot(X[0] + Y[1], X[1] - Y[0]) / 2;
  const double a = af + ab, b = fabs(af - ab);
  if (major) *major = isfinite(a) ? a : NAN;
  return a > 0 && isfinite(a) ? b / a : NAN;
}
