/* The fault states a study runs (study_spec.h): the model's own, or the
 * model as built. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "study_spec.h"
#include "study_spec_items.h"

static const char AS_BUILT[] = "as-built";

/* The model's states for a message: "normal, misalignment" or "as-built". */
static void state_list(const rsfd_model *m, char *buf, size_t n) {
  const int ns = rsfd_model_state_count(m);
  size_t used = 0;
  snprintf(buf, n, "%s", ns > 0 ? "" : AS_BUILT);
  for (int i = 0; i < ns && used < n; ++i) {
    const char *nm = rsfd_model_get_state_name(m, i);
    const int w = snprintf(buf + used, n - used, "%s%s", i ? ", " : "", nm ? nm : "?");
    used += w > 0 ? (size_t)w : 0;
  }
}

int study_spec_states(const rsfd_model *m, const char *const *names, size_t n_names,
                      study_settings *s, char *msg, size_t n) {
  if (!m || !s || (n_names && !names)) return spec_fail(msg, n, "states: NULL argument");
  const int ns = rsfd_model_state_count(m);
  const size_t count = n_names ? n_names : ns > 0 ? (size_t)ns : 1;
  char list[512];
  if (count > STUDY_MAX_STATES)
    return spec_fail(msg, n, "states: %zu states, at most %d", count, (int)STUDY_MAX_STATES);
  study_state_def st[STUDY_MAX_STATES];
  memset(st, 0, sizeof st);
  for (size_t i = 0; i < count; ++i) {
    const char *name = n_names ? names[i] : ns > 0 ? rsfd_model_get_state_name(m, (int)i) : AS_BUILT;
    int index = -1;
    if (!name) return spec_fail(msg, n, "states: state %zu has no name", i);
    if (ns > 0) {
      index = rsfd_model_find_state(m, name);
      if (index < 0) index = -2;
    } else if (strcmp(name, AS_BUILT) != 0) {
      index = -2;
    }
    if (index < -1) {
      state_list(m, list, sizeof list);
      return spec_fail(msg, n, "states: the model has no state '%s' (its states: %s)", name,
                       list);
    }
    if (strlen(name) >= sizeof st[i].name)
      return spec_fail(msg, n, "states: the name '%s' is too long", name);
    for (size_t j = 0; j < i; ++j)
      if (strcmp(st[j].name, name) == 0)
        return spec_fail(msg, n, "states: '%s' is given twice", name);
    snprintf(st[i].name, sizeof st[i].name, "%s", name);
    st[i].model_state = index;
    /* the outputs' roles, or the row a state of that name already had */
    size_t old = 0;
    while (old < s->n_states && old < STUDY_MAX_STATES && strcmp(s->state[old].name, name) != 0)
      ++old;
    for (size_t k = 0; k < STUDY_MAX_OUTPUTS; ++k)
      st[i].role[k] = old < s->n_states && old < STUDY_MAX_STATES
                          ? s->state[old].role[k]
                          : k < s->nout ? s->out[k].role : SFDOPT_STUDY_MONITOR;
  }
  memcpy(s->state, st, sizeof st);
  s->n_states = count;
  return 0;
}
