/* Internal: the names the model file gives each item's parameters
 * (docs/model-file.md), shared by the file's reader and writer
 * (model_file.c) and the calls that set and get a parameter by name
 * (param_by_name.c), so that both know one list. An element's parameter is
 * named after its enum (RSFD_SFD_CLEARANCE: "clearance"), from the force
 * model's own table; a station's, a spring's and the model's are listed
 * here. */
#ifndef RSFD_PARAM_NAMES_H
#define RSFD_PARAM_NAMES_H

#include <stddef.h>

#include "core/param_table.h"

/* Longest parameter key, its terminating 0 included ("contact_angle" and
 * "sleeve_phase_from_offset" are far shorter). */
#define RSFD_PARAM_KEY_LEN 64

typedef struct rsfd_kind_desc {
  int kind;              /* rsfd_element_kind */
  const char *type;      /* the model file's "type" value */
  const char *prefix;    /* prefix of the parameter names, "RSFD_BEARING_" */
  const char *st_key[2]; /* keys of the first and second body (NULL: none) */
  const rsfd_param_spec *(*specs)(size_t *n);
} rsfd_kind_desc;

/* The descriptor of an element kind with parameters, NULL for user elements
 * and unknown kinds; by the file's "type" value, NULL if unknown. */
const rsfd_kind_desc *rsfd_kind_desc_of(int kind);
const rsfd_kind_desc *rsfd_kind_desc_by_type(const char *type);

/* The key of a parameter: its enum name after the kind's prefix, lower-cased. */
const char *rsfd_param_key(const rsfd_kind_desc *k, const rsfd_param_spec *s,
                           char key[RSFD_PARAM_KEY_LEN]);
/* The spec of the kind's parameter named key, or NULL. */
const rsfd_param_spec *rsfd_param_by_key(const rsfd_kind_desc *k, const char *key);
/* The unit of a parameter from the end of its description, "radial
 * clearance c (m)" -> "m", as a string of its own; "" for a unitless or
 * enumerated one. */
const char *rsfd_param_spec_unit(const rsfd_param_spec *s);

/* A station's, a spring's or a model-wide parameter: id numbers it within
 * its item (the model's by rsfd_model_param). */
typedef struct rsfd_item_param {
  int id;
  const char *key, *unit;
} rsfd_item_param;
enum { RSFD_STATION_MASS = 0, RSFD_STATION_DAMPING = 1 };
enum { RSFD_SPRING_STIFFNESS = 0, RSFD_SPRING_DAMPING = 1 };
/* The parameters of a station, a spring or the model (item 0), *n of them;
 * NULL for an element or an unknown item. */
const rsfd_item_param *rsfd_item_params(int item, size_t *n);

#endif /* RSFD_PARAM_NAMES_H */
