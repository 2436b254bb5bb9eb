/* Design variables by element parameter (study_spec.h): "PATH=LO:HI[:log]",
 * resolved against a model, and set on one. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "number_util.h"
#include "study_spec.h"
#include "study_spec_items.h"

static const int ITEMS[3] = {RSFD_ITEM_ELEMENT, RSFD_ITEM_SPRING, RSFD_ITEM_STATION};

/* The element kind rsfd_model_param_unit wants: the element's, 0 for springs
 * and stations. */
static int item_kind(const rsfd_model *m, int item, int index) {
  rsfd_element_kind k;
  if (item == RSFD_ITEM_ELEMENT && rsfd_model_get_element_kind(m, index, &k) == RSFD_OK)
    return (int)k;
  return 0;
}

/* The glob's letters as a name: '*' and '?' become '_', bracket expressions
 * are dropped, runs of '_' merge ("sfd*" -> "sfd_", "sfd[12]" -> "sfd_"). */
static void glob_stem(const char *glob, char *out, size_t n) {
  size_t k = 0;
  for (const char *p = glob; *p && k + 1 < n; ++p) {
    char c = *p;
    if (c == '[') {
      const char *e = strchr(p + 1, ']');
      if (e) p = e;
      c = '_';
    } else if (!(isalnum((unsigned char)c) || c == '-' || c == '_')) {
      c = '_';
    }
    if (c == '_' && (k == 0 || out[k - 1] == '_')) continue;
    out[k++] = c;
  }
  while (k > 0 && out[k - 1] == '_') --k;
  out[k] = '\0';
}

/* A unit as a key's suffix: lower case, "/" as "_per_", other signs '_'
 * ("N/m" -> "n_per_m", "Pa s" -> "pa_s"); "" for none. */
static void unit_slug(const char *unit, char *out, size_t n) {
  size_t k = 0;
  for (const char *p = unit; *p && k + 6 < n; ++p) {
    if (isalnum((unsigned char)*p)) {
      out[k++] = (char)tolower((unsigned char)*p);
    } else if (*p == '/') {
      if (k && out[k - 1] == '_') --k;
      memcpy(out + k, "_per_", 5);
      k += 5;
    } else if (k && out[k - 1] != '_') {
      out[k++] = '_';
    }
  }
  while (k > 0 && out[k - 1] == '_') --k;
  out[k] = '\0';
}

/* For report.md: the spaces between unit symbols as '·' ("Pa s" -> "Pa·s"). */
static void unit_md(const char *unit, char *out, size_t n) {
  size_t k = 0;
  for (const char *p = unit; *p && k + 3 < n; ++p) {
    if (*p == ' ') {
      memcpy(out + k, "\xc2\xb7", 2); /* U+00B7 */
      k += 2;
    } else {
      out[k++] = *p;
    }
  }
  out[k] = '\0';
}

/* The figures' scale: micrometres for small lengths, MN/m for stiff springs
 * (as the paper's figures show CS and Ka); else SI. */
static void plot_axis(study_var_def *v) {
  const char *shown = v->unit;
  v->plot_scale = 1;
  if (strcmp(v->unit, "m") == 0 && v->hi <= 1e-2) {
    v->plot_scale = 1e6;
    shown = "\xc2\xb5m";
  } else if (strcmp(v->unit, "N/m") == 0 && v->lo >= 1e5) {
    v->plot_scale = 1e-6;
    shown = "MN/m";
  }
  if (shown[0])
    spec_printf(v->plot_label, sizeof v->plot_label, "%s (%s)", v->path, shown);
  else
    spec_printf(v->plot_label, sizeof v->plot_label, "%s", v->path);
}

/* LO:HI[:log|:linear] into v's range and layout. */
static int parse_range(const char *text, const char *range, study_var_def *v, char *msg,
                       size_t n) {
  char buf[128], *parts[4];
  size_t np = 0;
  if (strlen(range) >= sizeof buf) return spec_fail(msg, n, "%s: the range is too long", text);
  strcpy(buf, range);
  for (char *p = buf, *q; np < 4; p = q + 1) {
    parts[np++] = p;
    if (!(q = strchr(p, ':'))) break;
    *q = '\0';
  }
  if (np < 2 || np > 3)
    return spec_fail(msg, n, "%s: the range '%s' must be LO:HI, LO:HI:log or LO:HI:linear",
                     text, range);
  double lo, hi;
  if (number_parse(parts[0], &lo))
    return spec_fail(msg, n, "%s: the low end '%s' is not a finite number", text, parts[0]);
  if (number_parse(parts[1], &hi))
    return spec_fail(msg, n, "%s: the high end '%s' is not a finite number", text, parts[1]);
  int log_ = 0;
  if (np == 3) {
    if (strcmp(parts[2], "log") == 0)
      log_ = 1;
    else if (strcmp(parts[2], "linear") != 0)
      return spec_fail(msg, n, "%s: the layout '%s' must be log or linear", text, parts[2]);
  }
  if (!(lo < hi)) return spec_fail(msg, n, "%s: the low end %g must be below the high end %g", text, lo, hi);
  if (log_ && !(lo > 0))
    return spec_fail(msg, n, "%s: a log layout needs a low end > 0, not %g", text, lo);
  v->lo = lo;
  v->hi = hi;
  v->log = log_;
  return 0;
}

/* Every target accepts both ends of the range: each set on a copy of m,
 * whose message words the parameter's bounds. */
static int check_bounds(const rsfd_model *m, const char *text, const study_var_def *v,
                        char *msg, size_t n) {
  rsfd_model *c = NULL;
  if (rsfd_model_clone(m, &c) != RSFD_OK)
    return spec_fail(msg, n, "%s: out of memory copying the model", text);
  int bad = 0;
  for (size_t t = 0; !bad && t < v->n_targets; ++t)
    for (int end = 0; !bad && end < 2; ++end) {
      const study_target *g = &v->target[t];
      const double x = end ? v->hi : v->lo;
      if (rsfd_model_set_param_by_name(c, (rsfd_item)g->item, g->index, g->param, x) != RSFD_OK) {
        char label[SPEC_LABEL];
        spec_item_label(m, g->item, g->index, label);
        bad = spec_fail(msg, n, "%s: the %s end %g is outside the bounds of %s.%s (%s)", text,
                        end ? "high" : "low", x, label, g->param, rsfd_model_errmsg(c));
      }
    }
  rsfd_model_destroy(c);
  return bad;
}

int study_spec_variable(const rsfd_model *m, const char *text, study_var_def *out, char *msg,
                        size_t n) {
  static study_var_def zero;
  study_var_def v = zero;
  if (!m || !text || !out) return spec_fail(msg, n, "a variable: NULL argument");
  const char *eq = strchr(text, '=');
  if (!eq) return spec_fail(msg, n, "%s: a variable is PATH=LO:HI[:log|:linear]", text);
  const size_t plen = (size_t)(eq - text);
  if (plen == 0) return spec_fail(msg, n, "%s: the path before '=' is empty", text);
  if (plen >= sizeof v.symbol)
    return spec_fail(msg, n, "%s: the path is longer than %zu characters", text,
                     sizeof v.symbol - 1);
  memcpy(v.path, text, plen);
  v.path[plen] = '\0';
  char *dot = strrchr(v.path, '.');
  if (!dot || dot == v.path || !dot[1])
    return spec_fail(msg, n, "%s: the path '%s' must be ITEMS.parameter (e.g. sfd*.clearance)",
                     text, v.path);
  char glob[sizeof v.path];
  memcpy(glob, v.path, (size_t)(dot - v.path));
  glob[dot - v.path] = '\0';
  const char *param = dot + 1;
  if (strlen(param) >= sizeof v.target[0].param)
    return spec_fail(msg, n, "%s: the parameter name '%s' is too long", text, param);
  if (parse_range(text, eq + 1, &v, msg, n)) return -1;

  /* the targets: every element, spring and station the glob matches */
  for (int k = 0; k < 3; ++k) {
    int idx[STUDY_MAX_TARGETS];
    const size_t found = spec_item_match(m, ITEMS[k], 0, glob, idx, STUDY_MAX_TARGETS);
    if (v.n_targets + found > STUDY_MAX_TARGETS)
      return spec_fail(msg, n, "%s: '%s' matches more than %d items", text, glob,
                       (int)STUDY_MAX_TARGETS);
    for (size_t i = 0; i < found; ++i) {
      double x;
      char label[SPEC_LABEL];
      spec_item_label(m, ITEMS[k], idx[i], label);
      if (rsfd_model_get_param_by_name(m, (rsfd_item)ITEMS[k], idx[i], param, &x) != RSFD_OK)
        return spec_fail(msg, n, "%s: %s %s has no parameter '%s'", text,
                         spec_item_word(ITEMS[k]), label, param);
      study_target *t = &v.target[v.n_targets++];
      t->item = ITEMS[k];
      t->index = idx[i];
      spec_printf(t->param, sizeof t->param, "%s", param);
    }
  }
  if (v.n_targets == 0) {
    char el[256], sp[256], st[256];
    spec_item_list(m, RSFD_ITEM_ELEMENT, 0, NULL, el, sizeof el);
    spec_item_list(m, RSFD_ITEM_SPRING, 0, NULL, sp, sizeof sp);
    spec_item_list(m, RSFD_ITEM_STATION, 0, NULL, st, sizeof st);
    return spec_fail(msg, n,
                     "%s: no element, spring or station matches '%s' (elements: %s; springs: %s; "
                     "stations: %s)",
                     text, glob, el, sp, st);
  }
  /* one unit for all the targets */
  const study_target *t0 = &v.target[0];
  const char *unit = rsfd_model_param_unit((rsfd_item)t0->item, item_kind(m, t0->item, t0->index),
                                           param);
  spec_printf(v.unit, sizeof v.unit, "%s", unit ? unit : "");
  for (size_t t = 1; t < v.n_targets; ++t) {
    const study_target *g = &v.target[t];
    const char *u = rsfd_model_param_unit((rsfd_item)g->item, item_kind(m, g->item, g->index),
                                          param);
    if (strcmp(u ? u : "", v.unit) != 0) {
      char a[SPEC_LABEL], b[SPEC_LABEL];
      spec_item_label(m, t0->item, t0->index, a);
      spec_item_label(m, g->item, g->index, b);
      return spec_fail(msg, n, "%s: %s.%s is in %s but %s.%s in %s", text, a, param,
                       v.unit[0] ? v.unit : "no unit", b, param, u && u[0] ? u : "no unit");
    }
  }
  if (check_bounds(m, text, &v, msg, n)) return -1;

  char stem[sizeof v.path], slug[32];
  glob_stem(glob, stem, sizeof stem);
  spec_printf(v.name, sizeof v.name, "%s%s%s", stem, stem[0] ? "_" : "", param);
  unit_slug(v.unit, slug, sizeof slug);
  spec_printf(v.key, sizeof v.key, "%s%s%s", v.name, slug[0] ? "_" : "", slug);
  spec_printf(v.symbol, sizeof v.symbol, "%s", v.path);
  spec_printf(v.symbol_md, sizeof v.symbol_md, "%s", v.path);
  unit_md(v.unit, v.unit_md, sizeof v.unit_md);
  spec_printf(v.what, sizeof v.what, "%s", v.path);
  spec_printf(v.plot_what, sizeof v.plot_what, "%s", v.path);
  plot_axis(&v);
  *out = v;
  return 0;
}

int study_spec_apply(const study_settings *s, rsfd_model *m, const double *x, char *msg,
                     size_t n) {
  for (size_t j = 0; j < s->nv; ++j)
    for (size_t t = 0; t < s->var[j].n_targets; ++t) {
      const study_target *g = &s->var[j].target[t];
      const int rc = rsfd_model_set_param_by_name(m, (rsfd_item)g->item, g->index, g->param, x[j]);
      if (rc != RSFD_OK) {
        spec_fail(msg, n, "%s = %g: %s", s->var[j].path, x[j], rsfd_model_errmsg(m));
        return rc;
      }
    }
  return 0;
}

int study_spec_model_start(const study_settings *s, const rsfd_model *m, double *x, char *msg,
                           size_t n) {
  double y[STUDY_MAX_VARS];
  for (size_t j = 0; j < s->nv && j < STUDY_MAX_VARS; ++j) {
    const study_var_def *v = &s->var[j];
    if (v->n_targets == 0) return spec_fail(msg, n, "%s: sets nothing", v->path);
    const study_target *g = &v->target[0];
    if (rsfd_model_get_param_by_name(m, (rsfd_item)g->item, g->index, g->param, &y[j]) != RSFD_OK)
      return spec_fail(msg, n, "%s: the model has no %s", v->path, g->param);
    y[j] = fmin(fmax(y[j], v->lo), v->hi);
  }
  memcpy(x, y, sizeof(double) * (s->nv < STUDY_MAX_VARS ? s->nv : STUDY_MAX_VARS));
  return 0;
}
