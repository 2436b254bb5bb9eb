/* Internal: the force-model handles' operations by element kind, so that
 * code handling elements of any kind (the model's copies, the model file)
 * dispatches through one table instead of its own switch per operation. */
#ifndef RSFD_ELEMENT_KINDS_H
#define RSFD_ELEMENT_KINDS_H

#include <stddef.h>

#include "core/param_table.h"

typedef struct rsfd_kind_ops {
  int (*create)(void **out);
  void (*destroy)(void *h);
  int (*clone)(const void *h, void **out);
  int (*set)(void *h, int param, double value);
  int (*get)(const void *h, int param, double *value);
  const char *(*errmsg)(const void *h);
  const rsfd_param_spec *(*specs)(size_t *n);
} rsfd_kind_ops;

/* The operations of an rsfd_element_kind with a handle (bearing, damper,
 * coupling, rub, 2X model), NULL for user elements and unknown kinds. */
const rsfd_kind_ops *rsfd_kind_ops_of(int kind);

#endif /* RSFD_ELEMENT_KINDS_H */
