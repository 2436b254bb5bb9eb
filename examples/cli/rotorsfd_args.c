/* rotorsfd — command-line parsing shared by the commands: options as
 * `--name VALUE` or `--name=VALUE`, and checked values with one-line errors
 * that name the option. */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "number_util.h"
#include "rotorsfd_cli.h"

int cli_vusage_error(const char *cmd, const char *fmt, va_list ap) {
  fprintf(stderr, "rotorsfd %s: ", cmd);
  vfprintf(stderr, fmt, ap);
  fprintf(stderr, " (see 'rotorsfd %s --help')\n", cmd);
  return CLI_EXIT_USAGE;
}

int cli_usage_error(const char *cmd, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  int rc = cli_vusage_error(cmd, fmt, ap);
  va_end(ap);
  return rc;
}

int cli_next_option(const char *cmd, const cli_option *table, int n, int argc, char **argv,
                    int *i, const char **name, const char **val) {
  const char *arg = argv[*i];
  if (arg[0] != '-') return cli_usage_error(cmd, "unexpected argument '%s'", arg), -1;
  const char *eq = strncmp(arg, "--", 2) == 0 ? strchr(arg, '=') : NULL;
  const size_t len = eq ? (size_t)(eq - arg) : strlen(arg);
  int k = 0;
  while (k < n && !(strlen(table[k].name) == len && strncmp(table[k].name, arg, len) == 0)) ++k;
  if (k == n) return cli_usage_error(cmd, "unknown option '%.*s'", (int)len, arg), -1;
  *name = table[k].name;
  *val = NULL;
  if (table[k].has_value) {
    if (eq)
      *val = eq + 1;
    else if (*i + 1 < argc && strncmp(argv[*i + 1], "--", 2) != 0)
      *val = argv[++*i];
    else
      return cli_usage_error(cmd, "%s needs a value", *name), -1;
    if (!(*val)[0]) return cli_usage_error(cmd, "%s: empty value", *name), -1;
  } else if (eq) {
    return cli_usage_error(cmd, "%s takes no value", *name), -1;
  }
  return table[k].id;
}

int cli_parse_double(const char *cmd, const char *opt, const char *s, double *out) {
  if (!number_is_decimal(s)) return cli_usage_error(cmd, "%s: '%s' is not a number", opt, s);
  errno = 0;
  const double v = strtod(s, NULL);
  if (!isfinite(v) || errno == ERANGE)
    return cli_usage_error(cmd, "%s: %s is not a finite number", opt, s);
  *out = v;
  return 0;
}

int cli_parse_long(const char *cmd, const char *opt, const char *s, long lo, long hi, long *out) {
  if (!number_is_decimal(s)) return cli_usage_error(cmd, "%s: '%s' is not an integer", opt, s);
  char *end;
  errno = 0;
  long v = strtol(s, &end, 10);
  if (*end) { /* "1e3", "2.0e2": integral in scientific notation, or "1.5": not */
    const double d = strtod(s, NULL);
    if (!(d == floor(d))) return cli_usage_error(cmd, "%s: '%s' is not an integer", opt, s);
    /* (double)LONG_MAX rounds up to 2^63: compare below it, or (long)d overflows */
    if (!(d >= (double)lo && d <= (double)hi && fabs(d) < 9.2e18))
      return cli_usage_error(cmd, "%s: %s is out of range (%ld..%ld)", opt, s, lo, hi);
    v = (long)d;
    errno = 0;
  }
  if (errno == ERANGE || v < lo || v > hi)
    return cli_usage_error(cmd, "%s: %s is out of range (%ld..%ld)", opt, s, lo, hi);
  *out = v;
  return 0;
}

int cli_parse_choice(const char *cmd, const char *opt, const char *s, const char *const *names,
                     int n, int *out) {
  for (int i = 0; i < n; ++i)
    if (strcmp(s, names[i]) == 0) {
      *out = i;
      return 0;
    }
  char list[256] = "";
  for (int k = 0; k < n; ++k) {
    if (k) strncat(list, ", ", sizeof list - strlen(list) - 1);
    strncat(list, names[k], sizeof list - strlen(list) - 1);
  }
  return cli_usage_error(cmd, "%s: '%s' is not one of %s", opt, s, list);
}

int cli_parse_list(const char *cmd, const char *opt, const char *s, size_t n, double *out) {
  char buf[256];
  if (strlen(s) >= sizeof buf) return cli_usage_error(cmd, "%s: value too long", opt);
  strcpy(buf, s);
  size_t k = 0;
  char *p = buf;
  for (;;) {
    char *sep = strchr(p, ',');
    if (sep) *sep = '\0';
    if (k == n) return cli_usage_error(cmd, "%s: '%s' has more than %zu values", opt, s, n);
    if (cli_parse_double(cmd, opt, p, &out[k++])) return CLI_EXIT_USAGE;
    if (!sep) break;
    p = sep + 1;
  }
  if (k != n) return cli_usage_error(cmd, "%s: '%s' needs %zu comma-separated values", opt, s, n);
  return 0;
}
