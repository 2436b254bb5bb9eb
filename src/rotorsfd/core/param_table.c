#include "param_table.h"

#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rotorsfd/status.h"
#include "shared/bounds_phrase.h"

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
    shared_bounds_phrase(why, sizeof why, value, spec->lo, spec->hi);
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
