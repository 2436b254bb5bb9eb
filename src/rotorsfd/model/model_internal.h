/* Internal: the rotor model's storage, shared by the builder (model.c), the
 * static solve, the force evaluation and the simulation. */
#ifndef RSFD_MODEL_INTERNAL_H
#define RSFD_MODEL_INTERNAL_H

#include "core/param_table.h"
#include "rotorsfd/model.h"

#define RSFD_MODEL_NPARAM 4

typedef struct rsfd_station {
  double mass, damping;
  double force[2];   /* constant forces added by the caller */
  double preload[2]; /* holding force of a centred station (static solve) */
  int centred;
  char name[RSFD_NAME_MAX];
} rsfd_station;

typedef struct rsfd_spring {
  int a, b; /* b may be RSFD_GROUND */
  double k, c;
  char name[RSFD_NAME_MAX];
} rsfd_spring;

typedef struct rsfd_unbalance {
  int station;
  double mass, ecc, phase;
} rsfd_unbalance;

typedef struct rsfd_element {
  int kind; /* rsfd_element_kind */
  int enabled, in_static;
  int st[2]; /* first body, second body or RSFD_GROUND */
  void *h;   /* the force model's handle (NULL for user elements) */
  /* user elements */
  int *ust, un;
  rsfd_user_force_fn fn;
  void *userdata;
  char name[RSFD_NAME_MAX];
} rsfd_element;

/* A named fault state (states.c): the elements it switches on or off. */
typedef struct rsfd_state_entry {
  int element, enabled; /* enabled 0 or 1 */
} rsfd_state_entry;

typedef struct rsfd_state {
  char name[RSFD_NAME_MAX];
  rsfd_state_entry *ent; /* in the order they were listed */
  int nent, capent;
} rsfd_state;

struct rsfd_model {
  double v[RSFD_MODEL_NPARAM + 1];
  rsfd_station *st;
  int nst, capst;
  rsfd_spring *sp;
  int nsp, capsp;
  rsfd_unbalance *ub;
  int nub, capub;
  rsfd_element *el;
  int nel, capel;
  rsfd_state *fs; /* the named fault states */
  int nfs, capfs;
  double *qstatic; /* 2 * nst, the last static solution (capst * 2 allocated) */
  char msg[RSFD_ERRMSG_LEN];
};

/* RSFD_OK if name is a valid item or state name, 1..RSFD_NAME_MAX-1
 * characters of [A-Za-z0-9_-] and not "ground"; else RSFD_EINVAL and a
 * message from func naming it (model.c). */
int rsfd_model_check_name(rsfd_model *m, const char *func, const char *name);
/* Make room for one more item in an array of capacity *cap (zeroed). */
int rsfd_model_grow(void **arr, int *cap, int n, size_t size);
/* The states' storage: a deep copy into c (RSFD_ENOMEM leaves c's states
 * empty), and freeing it (states.c). */
int rsfd_model_states_copy(const rsfd_model *m, rsfd_model *c);
void rsfd_model_states_free(rsfd_model *m);

/* Displacement of station i (RSFD_GROUND: 0) in q. */
static inline double rsfd_dof(const double *q, int station, int dir) {
  return station < 0 ? 0.0 : q[2 * station + dir];
}

#endif /* RSFD_MODEL_INTERNAL_H */
