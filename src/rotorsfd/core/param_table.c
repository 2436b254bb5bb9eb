#include "param_table.h"

#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rotorsfd/status.h"

const rsfd_param_spec *rsfd_param_find(const rsfd_param_spec *tab, size_t n, int id) {
  for (size_t i = 0; i < n; ++i)
    if (tab[i].id == id) return &tab[i];
  return NULL;
}

int rsfd_param_bounds(const rsfd_param_spec *tab, size_t n, int id, double *lo, double *hi) {
  const rsfd_param_spec *s = rsfd_param_find(tab, n, id);
  if (!s) return RSFD_EINVAL;
  if (lo) *lo = s->lo;
  if (hi) *hi = s->hi;
  return RSFD_OK;
}

void rsfd_errmsg_set(char msg[RSFD_ERRMSG_LEN], const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, RSFD_ERRMSG_LEN, fmt, ap);
  va_end(ap);
}

/* Why value falls outside [lo, hi], in words where a bound is the end of
 * the double range (docs/api-conventions.md, "Parameters"): DBL_MIN is
 * "> 0", +-DBL_MAX "finite". */
static void rsfd_bounds_phrase(char *buf, size_t len, double value, double lo, double hi) {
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

int rsfd_param_check(const rsfd_param_spec *spec, int id, double value,
                     const char *func, char msg[RSFD_ERRMSG_LEN]) {
  if (!spec) {
    rsfd_errmsg_set(msg, "%s: unknown parameter id %d", func, id);
    return RSFD_EINVAL;
  }
  if (isnan(value)) {
    rsfd_errmsg_set(msg, "%s: %s (%s) is NaN", func, spec->name, spec->what);
    return RSFD_EINVAL;
  }
  if (!(value >= spec->lo && value <= spec->hi)) {
    char why[64];
    rsfd_bounds_phrase(why, sizeof why, value, spec->lo, spec->hi);
    rsfd_errmsg_set(msg, "%s: %s (%s) = %g%s", func, spec->name, spec->what, value, why);
    return RSFD_EINVAL;
  }
  if (spec->integer && value != floor(value)) {
    rsfd_errmsg_set(msg, "%s: %s (%s) = %g is not an integer", func, spec->name,
                    spec->what, value);
    return RSFD_EINVAL;
  }
  return RSFD_OK;
}

int rsfd_param_store(const rsfd_param_spec *tab, size_t n, double *values, int id,
                     double value, const char *func, char msg[RSFD_ERRMSG_LEN]) {
  int rc = rsfd_param_check(rsfd_param_find(tab, n, id), id, value, func, msg);
  if (rc == RSFD_OK) values[id] = value;
  return rc;
}

int rsfd_param_load(const rsfd_param_spec *tab, size_t n, const double *values, int id,
                    double *out) {
  if (!out || !rsfd_param_find(tab, n, id)) return RSFD_EINVAL;
  *out = values[id];
  return RSFD_OK;
}

void *rsfd_memdup(const void *p, size_t n) {
  void *d = malloc(n);
  if (d) memcpy(d, p, n);
  return d;
}
