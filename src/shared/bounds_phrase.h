/* Internal to both libraries, compiled into each (header only, so libsfdopt
 * still links nothing of librotorsfd): why a parameter's value falls outside
 * its bounds [lo, hi], in words where a bound is the end of the double range
 * (docs/api-conventions.md, "Parameters"): DBL_MIN is "> 0", +-DBL_MAX
 * "finite". Written into buf (len bytes), to follow "NAME (what) = value". */
#ifndef SHARED_BOUNDS_PHRASE_H
#define SHARED_BOUNDS_PHRASE_H

#include <float.h>
#include <stddef.h>
#include <stdio.h>

static inline void shared_bounds_phrase(char *buf, size_t len, double value, double lo,
                                        double hi) {
  if ((value > hi && hi == DBL_MAX) || (value < lo && lo == -DBL_MAX))
    snprintf(buf, len, ", must be finite");
  else if (hi == DBL_MAX && lo == DBL_MIN)
    snprintf(buf, len, ", must be > 0");
  else if (hi == DBL_MAX)
    snprintf(buf, len, ", must be >= %g", lo);
  else if (lo == -DBL_MAX)
    snprintf(buf, len, ", must be <= %g", hi);
  else if (lo == DBL_MIN)
    snprintf(buf, len, " is outside (0, %g]", hi);
  else
    snprintf(buf, len, " is outside [%g, %g]", lo, hi);
}

#endif
