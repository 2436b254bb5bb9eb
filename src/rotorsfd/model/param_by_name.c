/* A model's parameters by the names of its file format (model.h,
 * "parameters by name"): the names from param_names.h, the values through
 * each item's own setter and getter. */
#include <stdio.h>
#include <string.h>

#include "element_kinds.h"
#include "model_internal.h"
#include "param_names.h"
#include "rotorsfd/status.h"

static const char *item_word(rsfd_item item) {
  switch (item) {
    case RSFD_ITEM_MODEL: return "the model";
    case RSFD_ITEM_STATION: return "station";
    case RSFD_ITEM_SPRING: return "spring";
    case RSFD_ITEM_ELEMENT: return "element";
    default: return NULL;
  }
}

static int item_count(const rsfd_model *m, rsfd_item item) {
  return item == RSFD_ITEM_STATION ? m->nst : item == RSFD_ITEM_SPRING ? m->nsp : m->nel;
}

/* What param names on item `index`: an element's spec (*spec, *kd) or a
 * station's, spring's or the model's entry (*ip); RSFD_EINVAL if none. The
 * item and index are checked first. */
static int resolve(const rsfd_model *m, rsfd_item item, int index, const char *param,
                   const rsfd_kind_desc **kd, const rsfd_param_spec **spec,
                   const rsfd_item_param **ip) {
  *kd = NULL;
  *spec = NULL;
  *ip = NULL;
  if (!item_word(item) || !param) return RSFD_EINVAL;
  if (item != RSFD_ITEM_MODEL && (index < 0 || index >= item_count(m, item))) return RSFD_EINVAL;
  if (item == RSFD_ITEM_ELEMENT) {
    *kd = rsfd_kind_desc_of(m->el[index].kind);
    if (!*kd) return RSFD_EINVAL;
    *spec = rsfd_param_by_key(*kd, param);
    return *spec ? RSFD_OK : RSFD_EINVAL;
  }
  size_t n = 0;
  const rsfd_item_param *tab = rsfd_item_params(item, &n);
  for (size_t i = 0; i < n; ++i)
    if (strcmp(tab[i].key, param) == 0) {
      *ip = &tab[i];
      return RSFD_OK;
    }
  return RSFD_EINVAL;
}

/* "a, b, c": the names of the item's parameters, cut to fit */
static void list_names(const rsfd_kind_desc *kd, rsfd_item item, char *out, size_t cap) {
  out[0] = 0;
  size_t n = 0;
  if (kd) {
    const rsfd_param_spec *tab = kd->specs(&n);
    for (size_t i = 0; i < n; ++i) {
      char key[RSFD_PARAM_KEY_LEN];
      rsfd_param_key(kd, &tab[i], key);
      if (i) strncat(out, ", ", cap - strlen(out) - 1);
      strncat(out, key, cap - strlen(out) - 1);
    }
    return;
  }
  const rsfd_item_param *tab = rsfd_item_params(item, &n);
  for (size_t i = 0; i < n; ++i) {
    if (i) strncat(out, ", ", cap - strlen(out) - 1);
    strncat(out, tab[i].key, cap - strlen(out) - 1);
  }
}

/* The message of a failed resolve, naming what was wrong. */
static int not_found(rsfd_model *m, const char *F, rsfd_item item, int index, const char *param) {
  const char *word = item_word(item);
  if (!word) {
    rsfd_errmsg_set(m->msg, "%s: item = %d is not an rsfd_item", F, (int)item);
  } else if (!param) {
    rsfd_errmsg_set(m->msg, "%s: param is NULL", F);
  } else if (item != RSFD_ITEM_MODEL && (index < 0 || index >= item_count(m, item))) {
    rsfd_errmsg_set(m->msg, "%s: index = %d is not a%s %s (0..%d)", F, index,
                    item == RSFD_ITEM_ELEMENT ? "n" : "", word, item_count(m, item) - 1);
  } else if (item == RSFD_ITEM_ELEMENT && !rsfd_kind_desc_of(m->el[index].kind)) {
    rsfd_errmsg_set(m->msg, "%s: element %d is a user element, which has no parameters "
                    "(param \"%.40s\")", F, index, param);
  } else {
    const rsfd_kind_desc *kd =
        item == RSFD_ITEM_ELEMENT ? rsfd_kind_desc_of(m->el[index].kind) : NULL;
    char names[160], where[64];
    list_names(kd, item, names, sizeof names);
    if (kd)
      snprintf(where, sizeof where, "element %d (%s)", index, kd->type);
    else if (item == RSFD_ITEM_MODEL)
      snprintf(where, sizeof where, "the model");
    else
      snprintf(where, sizeof where, "%s %d", word, index);
    rsfd_errmsg_set(m->msg, "%s: param \"%.40s\" is not a parameter of %s (one of: %s)", F,
                    param, where, names);
  }
  return RSFD_EINVAL;
}

int rsfd_model_set_param_by_name(rsfd_model *m, rsfd_item item, int index, const char *param,
                                 double value) {
  static const char F[] = "rsfd_model_set_param_by_name";
  if (!m) return RSFD_EINVAL;
  const rsfd_kind_desc *kd;
  const rsfd_param_spec *spec;
  const rsfd_item_param *ip;
  if (resolve(m, item, index, param, &kd, &spec, &ip) != RSFD_OK)
    return not_found(m, F, item, index, param);
  if (spec) {
    const rsfd_kind_ops *ops = rsfd_kind_ops_of(kd->kind);
    void *h = m->el[index].h;
    const int rc = ops->set(h, spec->id, value);
    /* the handle's own message, which names the parameter and its bounds */
    if (rc != RSFD_OK) rsfd_errmsg_set(m->msg, "%s", ops->errmsg(h));
    return rc;
  }
  if (item == RSFD_ITEM_MODEL) return rsfd_model_set(m, (rsfd_model_param)ip->id, value);
  if (item == RSFD_ITEM_STATION) {
    const rsfd_station *st = &m->st[index];
    return ip->id == RSFD_STATION_MASS ? rsfd_model_set_station(m, index, value, st->damping)
                                       : rsfd_model_set_station(m, index, st->mass, value);
  }
  const rsfd_spring *sp = &m->sp[index];
  return ip->id == RSFD_SPRING_STIFFNESS ? rsfd_model_set_spring(m, index, value, sp->c)
                                         : rsfd_model_set_spring(m, index, sp->k, value);
}

int rsfd_model_get_param_by_name(const rsfd_model *m, rsfd_item item, int index,
                                 const char *param, double *value) {
  if (!m || !value) return RSFD_EINVAL;
  const rsfd_kind_desc *kd;
  const rsfd_param_spec *spec;
  const rsfd_item_param *ip;
  if (resolve(m, item, index, param, &kd, &spec, &ip) != RSFD_OK) return RSFD_EINVAL;
  if (spec) return rsfd_kind_ops_of(kd->kind)->get(m->el[index].h, spec->id, value);
  if (item == RSFD_ITEM_MODEL) return rsfd_model_get(m, (rsfd_model_param)ip->id, value);
  if (item == RSFD_ITEM_STATION) {
    const rsfd_station *st = &m->st[index];
    *value = ip->id == RSFD_STATION_MASS ? st->mass : st->damping;
    return RSFD_OK;
  }
  const rsfd_spring *sp = &m->sp[index];
  *value = ip->id == RSFD_SPRING_STIFFNESS ? sp->k : sp->c;
  return RSFD_OK;
}

const char *rsfd_model_param_unit(rsfd_item item, int kind, const char *param) {
  if (!param) return NULL;
  if (item == RSFD_ITEM_ELEMENT) {
    const rsfd_kind_desc *kd = rsfd_kind_desc_of(kind);
    const rsfd_param_spec *spec = kd ? rsfd_param_by_key(kd, param) : NULL;
    return spec ? rsfd_param_spec_unit(spec) : NULL;
  }
  size_t n = 0;
  const rsfd_item_param *tab = rsfd_item_params(item, &n);
  for (size_t i = 0; i < n; ++i)
    if (strcmp(tab[i].key, param) == 0) return tab[i].unit;
  return NULL;
}
