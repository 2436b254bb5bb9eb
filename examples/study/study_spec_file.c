/* The "study" section of a model file (study_spec.h), which librotorsfd's
 * reader leaves alone: the variables, outputs, states and start design as
 * the command line writes them. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <jansson.h>

#include "study_spec.h"
#include "study_spec_items.h"

enum { MSG = 512 };

typedef struct ctx {
  const char *path;
  const rsfd_model *m;
  study_settings *s; /* a copy, written back when all is well */
  char *msg;
  size_t n;
} ctx;

/* "FILE: study.KEY[i]: what" */
static int fail_at(ctx *c, const char *key, long i, const char *what) {
  if (i >= 0) return spec_fail(c->msg, c->n, "%s: study.%s[%ld]: %s", c->path, key, i, what);
  return spec_fail(c->msg, c->n, "%s: study.%s: %s", c->path, key, what);
}

/* The strings of study.KEY (an array of strings, at most max). */
static int strings(ctx *c, json_t *a, const char *key, size_t max, const char **out,
                   size_t *count) {
  char what[MSG];
  if (!json_is_array(a)) return fail_at(c, key, -1, "must be an array of strings");
  if (json_array_size(a) > max) {
    snprintf(what, sizeof what, "%zu entries, at most %zu", json_array_size(a), max);
    return fail_at(c, key, -1, what);
  }
  for (size_t i = 0; i < json_array_size(a); ++i) {
    const char *t = json_string_value(json_array_get(a, i));
    if (!t) return fail_at(c, key, (long)i, "must be a string");
    out[i] = t;
  }
  *count = json_array_size(a);
  return 0;
}

static int variables(ctx *c, json_t *a) {
  const char *t[STUDY_MAX_VARS];
  size_t nt;
  char what[MSG];
  if (strings(c, a, "variables", STUDY_MAX_VARS, t, &nt)) return -1;
  if (nt == 0) return fail_at(c, "variables", -1, "no variable");
  for (size_t i = 0; i < nt; ++i) {
    study_var_def *v = &c->s->var[i];
    if (study_spec_variable(c->m, t[i], v, what, sizeof what))
      return fail_at(c, "variables", (long)i, what);
    for (size_t j = 0; j < i; ++j)
      if (strcmp(c->s->var[j].name, v->name) == 0) {
        snprintf(what, sizeof what, "%s: a second variable named %s (study.variables[%zu])",
                 t[i], v->name, j);
        return fail_at(c, "variables", (long)i, what);
      }
  }
  c->s->nv = nt;
  return 0;
}

/* study.objectives, constraints and monitors, in that order. */
static int outputs(ctx *c, json_t *study) {
  static const char *const KEY[3] = {"objectives", "constraints", "monitors"};
  static const int ROLE[3] = {SFDOPT_STUDY_OBJECTIVE, SFDOPT_STUDY_UPPER, SFDOPT_STUDY_MONITOR};
  size_t nout = 0;
  char what[MSG];
  for (int g = 0; g < 3; ++g) {
    json_t *a = json_object_get(study, KEY[g]);
    const char *t[STUDY_MAX_OUTPUTS];
    size_t nt = 0;
    if (!a) continue;
    if (strings(c, a, KEY[g], STUDY_MAX_OUTPUTS, t, &nt)) return -1;
    for (size_t i = 0; i < nt; ++i) {
      if (nout == STUDY_MAX_OUTPUTS) {
        snprintf(what, sizeof what, "more than %d outputs in all", (int)STUDY_MAX_OUTPUTS);
        return fail_at(c, KEY[g], (long)i, what);
      }
      study_output_def *o = &c->s->out[nout];
      if (study_spec_output(c->m, t[i], ROLE[g], o, what, sizeof what))
        return fail_at(c, KEY[g], (long)i, what);
      const int constraint = o->role == SFDOPT_STUDY_UPPER || o->role == SFDOPT_STUDY_LOWER;
      if (constraint != (g == 1)) {
        snprintf(what, sizeof what, "%s: %s", t[i],
                 g == 1 ? "a constraint needs <=LIMIT or >=LIMIT"
                        : "has a limit: constraints go in study.constraints");
        return fail_at(c, KEY[g], (long)i, what);
      }
      for (size_t k = 0; k < nout; ++k)
        if (strcmp(c->s->out[k].name, o->name) == 0) {
          snprintf(what, sizeof what, "%s: the output %s is given twice", t[i], o->name);
          return fail_at(c, KEY[g], (long)i, what);
        }
      ++nout;
    }
  }
  if (nout == 0) return spec_fail(c->msg, c->n, "%s: study: no objective, constraint or monitor", c->path);
  c->s->nout = nout;
  return 0;
}

static int states(ctx *c, json_t *a) {
  const char *t[STUDY_MAX_STATES];
  size_t nt = 0;
  char what[MSG];
  if (a && strings(c, a, "states", STUDY_MAX_STATES, t, &nt)) return -1;
  if (a && nt == 0) return fail_at(c, "states", -1, "no state");
  c->s->n_states = 0; /* every state's roles from the outputs */
  if (study_spec_states(c->m, t, nt, c->s, what, sizeof what))
    return spec_fail(c->msg, c->n, "%s: study.%s", c->path, what);
  return 0;
}

/* {"state": ["objective", ...]}: in that state only those are optimised. */
static int state_objectives(ctx *c, json_t *o) {
  const char *name;
  json_t *a;
  char key[STUDY_NAME + 32], what[MSG];
  if (!json_is_object(o)) return fail_at(c, "state_objectives", -1, "must be an object");
  json_object_foreach(o, name, a) {
    if (name[0] == '_') continue;
    size_t st = 0;
    while (st < c->s->n_states && strcmp(c->s->state[st].name, name) != 0) ++st;
    snprintf(key, sizeof key, "state_objectives.%s", name);
    if (st == c->s->n_states)
      return fail_at(c, key, -1, "is not a state of the study (study.states)");
    const char *t[STUDY_MAX_OUTPUTS];
    size_t nt;
    if (strings(c, a, key, STUDY_MAX_OUTPUTS, t, &nt)) return -1;
    if (nt == 0) return fail_at(c, key, -1, "no objective");
    int keep[STUDY_MAX_OUTPUTS] = {0};
    for (size_t i = 0; i < nt; ++i) {
      size_t k = 0;
      while (k < c->s->nout && strcmp(c->s->out[k].name, t[i]) != 0) ++k;
      if (k == c->s->nout || c->s->out[k].role != SFDOPT_STUDY_OBJECTIVE) {
        snprintf(what, sizeof what, "%s is not one of study.objectives", t[i]);
        return fail_at(c, key, (long)i, what);
      }
      keep[k] = 1;
    }
    for (size_t k = 0; k < c->s->nout; ++k)
      if (c->s->out[k].role == SFDOPT_STUDY_OBJECTIVE)
        c->s->state[st].role[k] = keep[k] ? SFDOPT_STUDY_OBJECTIVE : SFDOPT_STUDY_MONITOR;
  }
  return 0;
}

/* {"path or name": value}; the others from the model. */
static int start(ctx *c, json_t *o, int from_model) {
  study_settings *s = c->s;
  char what[MSG];
  if (from_model && study_spec_model_start(s, c->m, s->start, what, sizeof what))
    return spec_fail(c->msg, c->n, "%s: study.start: %s", c->path, what);
  if (!o) return 0;
  if (!json_is_object(o)) return fail_at(c, "start", -1, "must be an object");
  const char *key;
  json_t *v;
  json_object_foreach(o, key, v) {
    if (key[0] == '_') continue;
    char at[STUDY_NAME + 160];
    snprintf(at, sizeof at, "start.%s", key);
    size_t j = 0;
    while (j < s->nv && strcmp(s->var[j].path, key) != 0 && strcmp(s->var[j].name, key) != 0) ++j;
    if (j == s->nv) return fail_at(c, at, -1, "is not a variable of the study");
    if (!json_is_number(v)) return fail_at(c, at, -1, "must be a number");
    const double x = json_number_value(v);
    if (!(x >= s->var[j].lo && x <= s->var[j].hi)) {
      snprintf(what, sizeof what, "%g is outside the variable's range [%g, %g]", x,
               s->var[j].lo, s->var[j].hi);
      return fail_at(c, at, -1, what);
    }
    s->start[j] = x;
  }
  return 0;
}

int study_spec_from_file(const char *path, const rsfd_model *m, study_settings *s, char *msg,
                         size_t n) {
  static const char *const KNOWN[] = {"variables", "objectives", "constraints", "monitors",
                                      "states", "state_objectives", "start"};
  if (!path || !m || !s) return spec_fail(msg, n, "the study section: NULL argument");
  json_error_t err;
  json_t *root = json_load_file(path, 0, &err);
  if (!root)
    return spec_fail(msg, n, "%s:%d:%d: %s", path, err.line, err.column, err.text);
  int rc = 0;
  json_t *study = json_object_get(root, "study");
  study_settings *w = NULL;
  if (study && !json_is_object(study)) {
    rc = spec_fail(msg, n, "%s: study: must be an object", path);
  } else if (study && !(w = malloc(sizeof *w))) {
    rc = spec_fail(msg, n, "%s: study: out of memory (%zu bytes)", path, sizeof *w);
  }
  if (study && w) {
    *w = *s;
    ctx c = {path, m, w, msg, n};
    const char *key;
    json_t *v;
    json_object_foreach(study, key, v) {
      size_t k = 0;
      while (k < sizeof KNOWN / sizeof KNOWN[0] && strcmp(KNOWN[k], key) != 0) ++k;
      if (key[0] != '_' && k == sizeof KNOWN / sizeof KNOWN[0]) {
        rc = fail_at(&c, key, -1,
                     "unknown key (variables, objectives, constraints, monitors, states, "
                     "state_objectives, start)");
        break;
      }
    }
    json_t *vars = json_object_get(study, "variables");
    const int has_out = json_object_get(study, "objectives") ||
                        json_object_get(study, "constraints") ||
                        json_object_get(study, "monitors");
    if (!rc && vars) rc = variables(&c, vars);
    if (!rc && has_out) rc = outputs(&c, study);
    if (!rc) rc = states(&c, json_object_get(study, "states"));
    if (!rc && json_object_get(study, "state_objectives"))
      rc = state_objectives(&c, json_object_get(study, "state_objectives"));
    if (!rc) rc = start(&c, json_object_get(study, "start"), vars != NULL);
    if (!rc) *s = *w;
  }
  free(w);
  json_decref(root);
  return rc;
}
