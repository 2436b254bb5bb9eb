/* Numbers as a person writes them (number_util.h). */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdlib.h>

#include "number_util.h"

int number_is_decimal(const char *s) {
  size_t i = 0, mant = 0;
  if (s[i] == '+' || s[i] == '-') ++i;
  while (isdigit((unsigned char)s[i])) ++i, ++mant;
  if (s[i] == '.')
    for (++i; isdigit((unsigned char)s[i]); ++i) ++mant;
  if (mant == 0) return 0;
  if (s[i] == 'e' || s[i] == 'E') {
    ++i;
    if (s[i] == '+' || s[i] == '-') ++i;
    if (!isdigit((unsigned char)s[i])) return 0;
    while (isdigit((unsigned char)s[i])) ++i;
  }
  return s[i] == '\0';
}

int number_parse(const char *s, double *out) {
  if (!number_is_decimal(s)) return -1;
  errno = 0;
  const double v = strtod(s, NULL);
  if (!isfinite(v) || errno == ERANGE) return -1;
  *out = v;
  return 0;
}
