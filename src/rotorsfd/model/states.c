/* Named fault states (model.h): a name and the elements it switches on and
 * off. The reference model's three (docs/model.md) are states like any
 * other; the study runs a design in each state a model names. */
#include <stdlib.h>
#include <string.h>

#include "model_internal.h"
#include "rotorsfd/status.h"

void rsfd_model_states_free(rsfd_model *m) {
  for (int i = 0; i < m->nfs; ++i) free(m->fs[i].ent);
  free(m->fs);
  m->fs = NULL;
  m->nfs = m->capfs = 0;
}

int rsfd_model_states_copy(const rsfd_model *m, rsfd_model *c) {
  if (m->nfs == 0) return RSFD_OK;
  c->fs = calloc((size_t)m->nfs, sizeof *c->fs);
  if (!c->fs) return RSFD_ENOMEM;
  c->capfs = m->nfs;
  for (int i = 0; i < m->nfs; ++i) {
    const rsfd_state *src = &m->fs[i];
    rsfd_state *dst = &c->fs[i];
    memcpy(dst->name, src->name, sizeof dst->name);
    if (src->nent) {
      dst->ent = rsfd_memdup(src->ent, (size_t)src->nent * sizeof *src->ent);
      if (!dst->ent) {
        c->nfs = i;
        rsfd_model_states_free(c);
        return RSFD_ENOMEM;
      }
      dst->nent = dst->capent = src->nent;
    }
    c->nfs = i + 1;
  }
  return RSFD_OK;
}

int rsfd_model_state_count(const rsfd_model *m) { return m ? m->nfs : 0; }

const char *rsfd_model_get_state_name(const rsfd_model *m, int state) {
  return m && state >= 0 && state < m->nfs ? m->fs[state].name : NULL;
}

int rsfd_model_find_state(const rsfd_model *m, const char *name) {
  if (!m || !name) return -1;
  for (int i = 0; i < m->nfs; ++i)
    if (strcmp(m->fs[i].name, name) == 0) return i;
  return -1;
}

int rsfd_model_add_state(rsfd_model *m, const char *name, int *index) {
  static const char F[] = "rsfd_model_add_state";
  if (!m) return RSFD_EINVAL;
  if (rsfd_model_check_name(m, F, name)) return RSFD_EINVAL;
  const int other = rsfd_model_find_state(m, name);
  if (other >= 0) {
    rsfd_errmsg_set(m->msg, "%s: name \"%s\" is already state %d", F, name, other);
    return RSFD_EINVAL;
  }
  if (rsfd_model_grow((void **)&m->fs, &m->capfs, m->nfs, sizeof *m->fs)) {
    rsfd_errmsg_set(m->msg, "%s: out of memory for %d states (%zu bytes each)", F, m->nfs + 1,
                    sizeof *m->fs);
    return RSFD_ENOMEM;
  }
  rsfd_state *st = &m->fs[m->nfs];
  memset(st, 0, sizeof *st);
  memcpy(st->name, name, strlen(name) + 1);
  if (index) *index = m->nfs;
  m->nfs++;
  return RSFD_OK;
}

/* The state, or NULL with a message naming the argument. */
static rsfd_state *state_at(rsfd_model *m, const char *F, int state) {
  if (state >= 0 && state < m->nfs) return &m->fs[state];
  if (m->nfs == 0)
    rsfd_errmsg_set(m->msg, "%s: state = %d: the model has no states", F, state);
  else
    rsfd_errmsg_set(m->msg, "%s: state = %d is not a state (0..%d)", F, state, m->nfs - 1);
  return NULL;
}

static int entry_of(const rsfd_state *st, int element) {
  for (int i = 0; i < st->nent; ++i)
    if (st->ent[i].element == element) return i;
  return -1;
}

int rsfd_model_set_state_element(rsfd_model *m, int state, int element, int enabled) {
  static const char F[] = "rsfd_model_set_state_element";
  if (!m) return RSFD_EINVAL;
  rsfd_state *st = state_at(m, F, state);
  if (!st) return RSFD_EINVAL;
  if (element < 0 || element >= m->nel) {
    rsfd_errmsg_set(m->msg, "%s: element = %d is not an element (0..%d)", F, element, m->nel - 1);
    return RSFD_EINVAL;
  }
  if (enabled < -1 || enabled > 1) {
    rsfd_errmsg_set(m->msg, "%s: enabled = %d must be 1 (on), 0 (off) or -1 (not listed)", F,
                    enabled);
    return RSFD_EINVAL;
  }
  const int i = entry_of(st, element);
  if (enabled == -1) {
    if (i >= 0) {
      memmove(&st->ent[i], &st->ent[i + 1], (size_t)(st->nent - i - 1) * sizeof *st->ent);
      st->nent--;
    }
    return RSFD_OK;
  }
  if (i >= 0) {
    st->ent[i].enabled = enabled;
    return RSFD_OK;
  }
  if (rsfd_model_grow((void **)&st->ent, &st->capent, st->nent, sizeof *st->ent)) {
    rsfd_errmsg_set(m->msg, "%s: out of memory for %d entries of state %d", F, st->nent + 1,
                    state);
    return RSFD_ENOMEM;
  }
  st->ent[st->nent].element = element;
  st->ent[st->nent].enabled = enabled;
  st->nent++;
  return RSFD_OK;
}

int rsfd_model_get_state_element(const rsfd_model *m, int state, int element, int *enabled) {
  if (!m || !enabled || state < 0 || state >= m->nfs || element < 0 || element >= m->nel)
    return RSFD_EINVAL;
  const rsfd_state *st = &m->fs[state];
  const int i = entry_of(st, element);
  *enabled = i >= 0 ? st->ent[i].enabled : -1;
  return RSFD_OK;
}

int rsfd_model_apply_state(rsfd_model *m, int state) {
  if (!m) return RSFD_EINVAL;
  const rsfd_state *st = state_at(m, "rsfd_model_apply_state", state);
  if (!st) return RSFD_EINVAL;
  for (int i = 0; i < st->nent; ++i) m->el[st->ent[i].element].enabled = st->ent[i].enabled;
  return RSFD_OK;
}
