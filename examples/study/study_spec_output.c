/* Outputs and constraints as text (study_spec.h): "1X", "2X@disk2.x",
 * "orbit1X@Md1", "eps<=0.4", "force@bearing*", "ground", resolved against a
 * model. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "model_util.h"
#include "number_util.h"
#include "study_spec.h"
#include "study_spec_items.h"

/* A list of the matched elements' names for a label, or the glob and a
 * count when they do not fit. */
static void element_names(const rsfd_model *m, const study_output_def *o, const char *glob,
                          const char *what, char *buf, size_t n) {
  char label[SPEC_LABEL];
  size_t used = 0;
  buf[0] = '\0';
  for (size_t i = 0; i < o->n_elements; ++i) {
    spec_item_label(m, RSFD_ITEM_ELEMENT, o->element[i], label);
    const int w = snprintf(buf + used, n - used, "%s%s", i ? ", " : "", label);
    if (w < 0 || (size_t)w >= n - used) {
      snprintf(buf, n, "%s (%zu %s)", glob, o->n_elements, what);
      return;
    }
    used += (size_t)w;
  }
}

/* The elements of kind `kind` (0 any) the glob matches into o; every match
 * must be of that kind. */
static int match_elements(const rsfd_model *m, const char *text, const char *glob, int kind,
                          const char *what, study_output_def *o, char *msg, size_t n) {
  int idx[STUDY_MAX_TARGETS];
  const size_t any = spec_item_match(m, RSFD_ITEM_ELEMENT, 0, glob, idx, STUDY_MAX_TARGETS);
  const size_t found = spec_item_match(m, RSFD_ITEM_ELEMENT, kind, glob, idx, STUDY_MAX_TARGETS);
  char list[256];
  spec_item_list(m, RSFD_ITEM_ELEMENT, kind, NULL, list, sizeof list);
  if (glob && any != found && any > 0)
    return spec_fail(msg, n, "%s: '%s' matches elements that are not %s (the model's %s: %s)",
                     text, glob, what, what, list);
  if (found == 0)
    return spec_fail(msg, n, "%s: no %s matches '%s' (the model's %s: %s)", text, what,
                     glob ? glob : "*", what, list);
  if (found > STUDY_MAX_TARGETS)
    return spec_fail(msg, n, "%s: '%s' matches more than %d elements", text, glob,
                     (int)STUDY_MAX_TARGETS);
  o->n_elements = found;
  memcpy(o->element, idx, sizeof(int) * found);
  return 0;
}

/* "@STATION[.x|.y]" (allow_dir) or "@STATION" into o's station and direction. */
static int parse_station(const rsfd_model *m, const char *text, const char *at, int allow_dir,
                         study_output_def *o, char *msg, size_t n) {
  char name[SPEC_LABEL];
  const char *dot = strrchr(at, '.');
  size_t len = dot ? (size_t)(dot - at) : strlen(at);
  if (len == 0) return spec_fail(msg, n, "%s: no station after '@'", text);
  if (len >= sizeof name) len = sizeof name - 1; /* no station has such a name */
  memcpy(name, at, len);
  name[len] = '\0';
  if (dot) {
    if (!allow_dir) return spec_fail(msg, n, "%s: an orbit takes no direction", text);
    if (strcmp(dot, ".x") == 0)
      o->direction = 0;
    else if (strcmp(dot, ".y") == 0)
      o->direction = 1;
    else
      return spec_fail(msg, n, "%s: the direction '%s' must be .x or .y", text, dot + 1);
  }
  o->station = spec_item_find(m, RSFD_ITEM_STATION, name);
  if (o->station < 0) {
    char list[512];
    spec_item_list(m, RSFD_ITEM_STATION, 0, NULL, list, sizeof list);
    return spec_fail(msg, n, "%s: the model has no station '%s' (stations: %s)", text, name, list);
  }
  return 0;
}

/* "1X", "0.5X", "VC" into o's order. */
static int parse_order(const rsfd_model *m, const char *text, const char *s, study_output_def *o,
                       char *msg, size_t n) {
  if (strcmp(s, "VC") == 0) {
    const double vc = model_vc_order(m, NULL);
    if (!(vc > 0 && isfinite(vc)))
      return spec_fail(msg, n, "%s: the model has no bearing, so no VC line", text);
    o->order = vc;
    o->vc = 1;
    return 0;
  }
  char num[32];
  const size_t len = strlen(s);
  if (len < 2 || len >= sizeof num || (s[len - 1] != 'X' && s[len - 1] != 'x'))
    return spec_fail(msg, n,
                     "%s: '%s' is no output (1X, 2X, 0.5X, VC, orbit1X, eps, force@ELEMENTS, "
                     "ground)",
                     text, s);
  memcpy(num, s, len - 1);
  num[len - 1] = '\0';
  if (number_parse(num, &o->order) || !(o->order > 0))
    return spec_fail(msg, n, "%s: the order '%s' must be a number > 0", text, num);
  return 0;
}

/* The station's label for o's label: the response station when o has none. */
static void station_label(const rsfd_model *m, const study_output_def *o, char *buf, size_t n) {
  double st = 0;
  const int i = o->station >= 0 ? o->station
                                : (rsfd_model_get(m, RSFD_MODEL_RESPONSE_STATION, &st), (int)st);
  model_station_label(m, i, buf, n);
}

static int parse_body(const rsfd_model *m, const char *text, const char *body,
                      study_output_def *o, char *msg, size_t n) {
  const char *at = strchr(body, '@');
  char head[STUDY_NAME], where[SPEC_LABEL], list[96];
  const size_t hl = at ? (size_t)(at - body) : strlen(body);
  if (hl >= sizeof head) return spec_fail(msg, n, "%s: too long", text);
  memcpy(head, body, hl);
  head[hl] = '\0';
  if (strcmp(head, "ground") == 0) {
    if (at) return spec_fail(msg, n, "%s: ground takes no '@'", text);
    o->quantity = STUDY_Q_GROUND;
    snprintf(o->unit, sizeof o->unit, "N");
    spec_printf(o->label, sizeof o->label, "peak force to ground");
    return 0;
  }
  if (strcmp(head, "eps") == 0) {
    o->quantity = STUDY_Q_ECCENTRICITY;
    if (match_elements(m, text, at ? at + 1 : NULL, RSFD_ELEMENT_SFD, "dampers", o, msg, n))
      return -1;
    element_names(m, o, at ? at + 1 : "*", "dampers", list, sizeof list);
    spec_printf(o->label, sizeof o->label, "largest eccentricity ratio, %s", list);
    return 0;
  }
  if (strcmp(head, "force") == 0) {
    if (!at || !at[1])
      return spec_fail(msg, n, "%s: force needs the elements, e.g. force@bearing*", text);
    o->quantity = STUDY_Q_FORCE;
    if (match_elements(m, text, at + 1, 0, "elements", o, msg, n)) return -1;
    snprintf(o->unit, sizeof o->unit, "N");
    element_names(m, o, at + 1, "elements", list, sizeof list);
    spec_printf(o->label, sizeof o->label, "peak force, %s", list);
    return 0;
  }
  const int orbit = strncmp(head, "orbit", 5) == 0;
  o->quantity = orbit ? STUDY_Q_ORBIT : STUDY_Q_HARMONIC;
  if (parse_order(m, text, orbit ? head + 5 : head, o, msg, n)) return -1;
  if (at && parse_station(m, text, at + 1, !orbit, o, msg, n)) return -1;
  snprintf(o->unit, sizeof o->unit, "m");
  station_label(m, o, where, sizeof where);
  char order[48];
  if (o->vc)
    snprintf(order, sizeof order, "VC (%.4gX)", o->order);
  else
    snprintf(order, sizeof order, "%gX", o->order);
  if (orbit) {
    spec_printf(o->label, sizeof o->label, "%s orbit major semi-axis, %s", order, where);
  } else {
    double d = 1;
    if (o->direction < 0) rsfd_model_get(m, RSFD_MODEL_RESPONSE_DIRECTION, &d);
    spec_printf(o->label, sizeof o->label, "%s amplitude, %s %s", order, where,
             (o->direction < 0 ? (int)d : o->direction) ? "y" : "x");
  }
  return 0;
}

int study_spec_output(const rsfd_model *m, const char *text, int role, study_output_def *out,
                      char *msg, size_t n) {
  static study_output_def zero;
  study_output_def o = zero;
  if (!m || !text || !out) return spec_fail(msg, n, "an output: NULL argument");
  if (role < SFDOPT_STUDY_OBJECTIVE || role > SFDOPT_STUDY_LOWER)
    return spec_fail(msg, n, "%s: role %d is not a sfdopt_study_role", text, role);
  o.station = -1;
  o.direction = -1;
  o.weight = 1;
  o.role = role;
  /* the limit: "<=LIMIT" or ">=LIMIT", spaces allowed around the sign */
  const char *le = strstr(text, "<="), *ge = strstr(text, ">=");
  const char *cmp = le ? le : ge;
  size_t len = cmp ? (size_t)(cmp - text) : strlen(text);
  while (len > 0 && text[len - 1] == ' ') --len;
  if (len == 0) return spec_fail(msg, n, "'%s': no output before the limit", text);
  if (len >= sizeof o.name)
    return spec_fail(msg, n, "%s: longer than %zu characters", text, sizeof o.name - 1);
  memcpy(o.name, text, len);
  o.name[len] = '\0';
  if (strchr(o.name, ' ')) return spec_fail(msg, n, "%s: '%s' holds a space", text, o.name);
  if (cmp) {
    if (le && ge) return spec_fail(msg, n, "%s: one limit, <= or >=", text);
    const char *num = cmp + 2;
    while (*num == ' ') ++num;
    if (number_parse(num, &o.limit))
      return spec_fail(msg, n, "%s: the limit '%s' is not a finite number", text, num);
    o.role = le ? SFDOPT_STUDY_UPPER : SFDOPT_STUDY_LOWER;
  } else if (role == SFDOPT_STUDY_UPPER || role == SFDOPT_STUDY_LOWER) {
    return spec_fail(msg, n, "%s: a constraint needs a limit, e.g. %s<=LIMIT", text, o.name);
  }
  if (parse_body(m, text, o.name, &o, msg, n)) return -1;
  *out = o;
  return 0;
}
