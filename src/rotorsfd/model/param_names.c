/* The names of the model's parameters (param_names.h). */
#include "param_names.h"

#include <string.h>

#include "core/param_access.h"
#include "rotorsfd/model.h"

static const rsfd_kind_desc KINDS[] = {
    {RSFD_ELEMENT_BEARING, "bearing", "RSFD_BEARING_", {"inner", "outer"},
     rsfd_bearing_param_specs},
    {RSFD_ELEMENT_SFD, "sfd", "RSFD_SFD_", {"journal", "housing"}, rsfd_sfd_param_specs},
    {RSFD_ELEMENT_COUPLING, "coupling", "RSFD_COUPLING_", {"hub_a", "hub_b"},
     rsfd_coupling_param_specs},
    {RSFD_ELEMENT_RUB, "rub", "RSFD_RUB_", {"station", NULL}, rsfd_rub_param_specs},
    {RSFD_ELEMENT_MISALIGN2X, "misalign2x", "RSFD_MISALIGN2X_", {"station", NULL},
     rsfd_misalign2x_param_specs},
};
#define NKINDS (sizeof KINDS / sizeof KINDS[0])

const rsfd_kind_desc *rsfd_kind_desc_of(int kind) {
  for (size_t i = 0; i < NKINDS; ++i)
    if (KINDS[i].kind == kind) return &KINDS[i];
  return NULL;
}

const rsfd_kind_desc *rsfd_kind_desc_by_type(const char *type) {
  for (size_t i = 0; i < NKINDS; ++i)
    if (strcmp(KINDS[i].type, type) == 0) return &KINDS[i];
  return NULL;
}

const char *rsfd_param_key(const rsfd_kind_desc *k, const rsfd_param_spec *s,
                           char key[RSFD_PARAM_KEY_LEN]) {
  const char *src = s->name;
  const size_t np = strlen(k->prefix);
  if (strncmp(src, k->prefix, np) == 0) {
    src += np;
  } else { /* not expected: skip "RSFD_<MODEL>_" whatever it is */
    for (int underscores = 0; *src && underscores < 2; ++src)
      if (*src == '_') ++underscores;
  }
  size_t i = 0;
  for (; src[i] && i + 1 < RSFD_PARAM_KEY_LEN; ++i)
    key[i] = (char)((src[i] >= 'A' && src[i] <= 'Z') ? src[i] - 'A' + 'a' : src[i]);
  key[i] = 0;
  return key;
}

const rsfd_param_spec *rsfd_param_by_key(const rsfd_kind_desc *k, const char *key) {
  size_t n = 0;
  const rsfd_param_spec *tab = k->specs(&n);
  char pk[RSFD_PARAM_KEY_LEN];
  for (size_t i = 0; i < n; ++i)
    if (strcmp(key, rsfd_param_key(k, &tab[i], pk)) == 0) return &tab[i];
  return NULL;
}

/* The units the force models' descriptions end in; a description ending in
 * anything else (a choice, "(0 or 1)") has none. */
static const char *const UNITS[] = {"m", "rad", "kg", "N/m", "N/m^1.5", "N m", "Pa s", NULL};

const char *rsfd_param_spec_unit(const rsfd_param_spec *s) {
  const char *open = strrchr(s->what, '(');
  const size_t len = strlen(s->what);
  if (!open || len < 2 || s->what[len - 1] != ')') return "";
  const size_t n = (size_t)(s->what + len - 1 - (open + 1));
  for (const char *const *u = UNITS; *u; ++u)
    if (strlen(*u) == n && strncmp(open + 1, *u, n) == 0) return *u;
  return "";
}

static const rsfd_item_param STATION[] = {{RSFD_STATION_MASS, "mass", "kg"},
                                          {RSFD_STATION_DAMPING, "damping", "N s/m"}};
static const rsfd_item_param SPRING[] = {{RSFD_SPRING_STIFFNESS, "stiffness", "N/m"},
                                         {RSFD_SPRING_DAMPING, "damping", "N s/m"}};
/* the model's design quantities; the response station and direction are
 * choices of output, not parameters of the rotor */
static const rsfd_item_param MODEL[] = {{RSFD_MODEL_SPEED, "speed", "rad/s"},
                                        {RSFD_MODEL_GRAVITY, "gravity", "m/s^2"}};

const rsfd_item_param *rsfd_item_params(int item, size_t *n) {
  switch (item) {
    case RSFD_ITEM_MODEL: *n = sizeof MODEL / sizeof MODEL[0]; return MODEL;
    case RSFD_ITEM_STATION: *n = sizeof STATION / sizeof STATION[0]; return STATION;
    case RSFD_ITEM_SPRING: *n = sizeof SPRING / sizeof SPRING[0]; return SPRING;
    default: *n = 0; return NULL;
  }
}
