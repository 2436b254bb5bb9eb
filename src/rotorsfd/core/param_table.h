/* Internal: table-driven parameter validation shared by the force-model
 * handles, so every setter rejects bad values the same way and names them. */
#ifndef RSFD_PARAM_TABLE_H
#define RSFD_PARAM_TABLE_H

#include <stddef.h>

#define RSFD_ERRMSG_LEN 256

typedef struct rsfd_param_spec {
  int id;            /* the public enum value */
  const char *name;  /* e.g. "RSFD_SFD_CLEARANCE" */
  const char *what;  /* e.g. "radial clearance c (m)" */
  double lo, hi;     /* inclusive bounds */
  int integer;       /* 1: value must be integral */
} rsfd_param_spec;

/* The spec of id in tab[0..n), or NULL. */
const rsfd_param_spec *rsfd_param_find(const rsfd_param_spec *tab, size_t n, int id);

/* Bounds of id for the public *_param_bounds calls. */
int rsfd_param_bounds(const rsfd_param_spec *tab, size_t n, int id, double *lo, double *hi);

/* Check value against spec; on failure write a message naming the parameter
 * and its bounds, in words where a bound is the end of the double range
 * (docs/api-conventions.md, "Parameters"), to msg (prefixed by the calling
 * function's name) and return RSFD_EINVAL.
 * spec == NULL means the id was unknown. */
int rsfd_param_check(const rsfd_param_spec *spec, int id, double value,
                     const char *func, char msg[RSFD_ERRMSG_LEN]);

/* Validate and store value into values[id] (values is indexed by the public
 * enum value). On failure values is untouched. */
int rsfd_param_store(const rsfd_param_spec *tab, size_t n, double *values, int id,
                     double value, const char *func, char msg[RSFD_ERRMSG_LEN]);

/* values[id] into *out, after checking that id is known and out not NULL. */
int rsfd_param_load(const rsfd_param_spec *tab, size_t n, const double *values, int id,
                    double *out);

/* A malloc'ed copy of n bytes at p, or NULL; for cloning flat handles. */
void *rsfd_memdup(const void *p, size_t n);

/* printf-style message into msg. */
void rsfd_errmsg_set(char msg[RSFD_ERRMSG_LEN], const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

#endif /* RSFD_PARAM_TABLE_H */
