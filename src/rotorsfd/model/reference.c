/* The paper's reference model (docs/model.md has the table of
 * what is the paper's and what is assumed). */
#include "rotorsfd/reference.h"

#include <math.h>
#include <stddef.h>

#include "model_internal.h"
#include "rotorsfd/status.h"

/* Stations in the paper's order (Appendix A's M and C). */
static const struct {
  const char *name;
  double mass, damping;
} STATIONS[10] = {
    {"Ms1", 1, 2100},  {"Md1", 15, 1500}, {"Ms2", 1, 2100}, {"Ms3", 1, 0},  {"Ms4", 1, 0},
    {"Ms5", 1, 2100},  {"Md2", 12, 1500}, {"Ms6", 1, 2100}, {"Mo1", 1, 0},  {"Mo2", 1, 0},
};
enum { MS1 = 0, MD1 = 1, MS3 = 3, MS4 = 4, MD2 = 6, MS6 = 7, MO1 = 8, MO2 = 9 };

#define SHAFT_K 2.5e7 /* shaft springs between consecutive stations 0..7 (assumed) */

rsfd_reference_design rsfd_reference_initial_design(void) {
  rsfd_reference_design d = {8e-5, 3e6, 0.02};
  return d;
}

const char *rsfd_reference_state_name(rsfd_reference_state state) {
  switch (state) {
    case RSFD_STATE_NORMAL: return "normal";
    case RSFD_STATE_MISALIGNMENT: return "misalignment";
    case RSFD_STATE_MISALIGNMENT_RUBBING: return "misalignment-rubbing";
    default: return NULL;
  }
}

const char *rsfd_fault_state_name(rsfd_reference_state state) {
  return rsfd_reference_state_name(state);
}

/* Build into m; any failure is returned (m is then destroyed by the caller). */
/* The paper's three fault states as named states (docs/model.md): the
 * coupling and the rub switched as rsfd_reference_set_state switches them. */
static int add_states(rsfd_model *m) {
  const int cp = rsfd_model_find(m, RSFD_ITEM_ELEMENT, "coupling");
  const int rb = rsfd_model_find(m, RSFD_ITEM_ELEMENT, "rub");
  int rc = RSFD_OK;
  for (int st = RSFD_STATE_NORMAL; rc == RSFD_OK && st <= RSFD_STATE_MISALIGNMENT_RUBBING; ++st) {
    int idx = -1;
    rc = rsfd_model_add_state(m, rsfd_reference_state_name((rsfd_reference_state)st), &idx);
    if (rc == RSFD_OK) rc = rsfd_model_set_state_element(m, idx, cp, st != RSFD_STATE_NORMAL);
    if (rc == RSFD_OK)
      rc = rsfd_model_set_state_element(m, idx, rb, st == RSFD_STATE_MISALIGNMENT_RUBBING);
  }
  return rc;
}

static int build(rsfd_model *m) {
  int rc = RSFD_OK, idx;
#define TRY(call)                  \
  do {                             \
    if ((rc = (call)) != RSFD_OK) return rc; \
  } while (0)
  TRY(rsfd_model_set(m, RSFD_MODEL_SPEED, 1000.0));
  TRY(rsfd_model_set(m, RSFD_MODEL_GRAVITY, 9.81));
  TRY(rsfd_model_set(m, RSFD_MODEL_RESPONSE_STATION, MD1));
  TRY(rsfd_model_set(m, RSFD_MODEL_RESPONSE_DIRECTION, 1));
  for (int i = 0; i < 10; ++i) {
    TRY(rsfd_model_add_station(m, STATIONS[i].mass, STATIONS[i].damping, &idx));
    TRY(rsfd_model_set_name(m, RSFD_ITEM_STATION, idx, STATIONS[i].name));
  }
  /* the outer rings carry the rotor's weight through a preload: dampers centred */
  TRY(rsfd_model_set_centred(m, MO1, 1));
  TRY(rsfd_model_set_centred(m, MO2, 1));
  for (int i = 0; i < 7; ++i) {
    char name[8] = {'k', (char)('0' + i), (char)('1' + i), 0};
    TRY(rsfd_model_add_spring(m, i, i + 1, SHAFT_K, 0.0, &idx));
    TRY(rsfd_model_set_name(m, RSFD_ITEM_SPRING, idx, name));
  }
  TRY(rsfd_model_add_spring(m, MO1, RSFD_GROUND, 3e6, 0.0, &idx));
  TRY(rsfd_model_set_name(m, RSFD_ITEM_SPRING, idx, "cage1"));
  TRY(rsfd_model_add_spring(m, MO2, RSFD_GROUND, 3e6, 0.0, &idx));
  TRY(rsfd_model_set_name(m, RSFD_ITEM_SPRING, idx, "cage2"));
  /* unbalances, phase 0 (assumed) */
  TRY(rsfd_model_add_unbalance(m, MD1, 15.0, 1e-5, 0.0, NULL));
  TRY(rsfd_model_add_unbalance(m, MD2, 12.0, 5e-6, 0.0, NULL));

  /* elements, each built at its own defaults (the reference values) */
  rsfd_bearing *b = NULL;
  rsfd_sfd *s = NULL;
  rsfd_coupling *c = NULL;
  rsfd_rub *r = NULL;
  if ((rc = rsfd_bearing_create(&b)) == RSFD_OK && (rc = rsfd_sfd_create(&s)) == RSFD_OK &&
      (rc = rsfd_coupling_create(&c)) == RSFD_OK && (rc = rsfd_rub_create(&r)) == RSFD_OK) {
    const struct {
      int kind, a, b;
      const char *name;
    } EL[6] = {
        {RSFD_ELEMENT_BEARING, MS1, MO1, "bearing1"}, {RSFD_ELEMENT_BEARING, MS6, MO2, "bearing2"},
        {RSFD_ELEMENT_SFD, MO1, RSFD_GROUND, "sfd1"},  {RSFD_ELEMENT_SFD, MO2, RSFD_GROUND, "sfd2"},
        {RSFD_ELEMENT_COUPLING, MS3, MS4, "coupling"}, {RSFD_ELEMENT_RUB, MD1, RSFD_GROUND, "rub"},
    };
    for (int i = 0; rc == RSFD_OK && i < 6; ++i) {
      switch (EL[i].kind) {
        case RSFD_ELEMENT_BEARING: rc = rsfd_model_add_bearing(m, b, EL[i].a, EL[i].b, &idx); break;
        case RSFD_ELEMENT_SFD: rc = rsfd_model_add_sfd(m, s, EL[i].a, EL[i].b, &idx); break;
        case RSFD_ELEMENT_COUPLING: rc = rsfd_model_add_coupling(m, c, EL[i].a, EL[i].b, &idx); break;
        default: rc = rsfd_model_add_rub(m, r, EL[i].a, &idx); break;
      }
      if (rc == RSFD_OK) rc = rsfd_model_set_name(m, RSFD_ITEM_ELEMENT, idx, EL[i].name);
    }
    /* docs/model.md: the static equilibrium is the gravity-only one, without the
     * misalignment preload */
    if (rc == RSFD_OK)
      rc = rsfd_model_set_element_static(m, rsfd_model_find(m, RSFD_ITEM_ELEMENT, "coupling"), 0);
  }
  rsfd_bearing_destroy(b);
  rsfd_sfd_destroy(s);
  rsfd_coupling_destroy(c);
  rsfd_rub_destroy(r);
  if (rc == RSFD_OK) rc = add_states(m);
  return rc;
#undef TRY
}

/* index of a named item, or a message and -1 */
static int need(rsfd_model *m, rsfd_item item, const char *name, const char *func) {
  int i = rsfd_model_find(m, item, name);
  if (i < 0)
    rsfd_errmsg_set(m->msg, "%s: the model has no %s named \"%s\"", func,
                    item == RSFD_ITEM_SPRING ? "spring" : "element", name);
  return i;
}

int rsfd_reference_set_state(rsfd_model *m, rsfd_reference_state state) {
  static const char F[] = "rsfd_reference_set_state";
  if (!m) return RSFD_EINVAL;
  if (!rsfd_reference_state_name(state)) {
    rsfd_errmsg_set(m->msg, "%s: state = %d is not an rsfd_reference_state", F, (int)state);
    return RSFD_EINVAL;
  }
  int cp, rb;
  if ((cp = need(m, RSFD_ITEM_ELEMENT, "coupling", F)) < 0 ||
      (rb = need(m, RSFD_ITEM_ELEMENT, "rub", F)) < 0)
    return RSFD_EINVAL;
  rsfd_model_set_element_enabled(m, cp, state != RSFD_STATE_NORMAL);
  rsfd_model_set_element_enabled(m, rb, state == RSFD_STATE_MISALIGNMENT_RUBBING);
  return RSFD_OK;
}

static int check_design(rsfd_model *m, const rsfd_reference_design *d, const char *F) {
  if (!d) {
    rsfd_errmsg_set(m->msg, "%s: design is NULL", F);
    return RSFD_EINVAL;
  }
  const struct {
    double v;
    const char *what;
  } P[3] = {{d->clearance, "design->clearance (CS, m)"},
            {d->cage_stiffness, "design->cage_stiffness (Ka, N/m)"},
            {d->viscosity, "design->viscosity (mu_s, Pa s)"}};
  for (int i = 0; i < 3; ++i)
    if (!(isfinite(P[i].v) && P[i].v > 0)) {
      rsfd_errmsg_set(m->msg, "%s: %s = %g must be finite and > 0", F, P[i].what, P[i].v);
      return RSFD_EINVAL;
    }
  return RSFD_OK;
}

int rsfd_reference_set_design(rsfd_model *m, const rsfd_reference_design *d) {
  static const char F[] = "rsfd_reference_set_design";
  if (!m) return RSFD_EINVAL;
  if (check_design(m, d, F)) return RSFD_EINVAL;
  int s1, s2, c1, c2; /* the first missing name is reported */
  if ((s1 = need(m, RSFD_ITEM_ELEMENT, "sfd1", F)) < 0 ||
      (s2 = need(m, RSFD_ITEM_ELEMENT, "sfd2", F)) < 0 ||
      (c1 = need(m, RSFD_ITEM_SPRING, "cage1", F)) < 0 ||
      (c2 = need(m, RSFD_ITEM_SPRING, "cage2", F)) < 0)
    return RSFD_EINVAL;
  rsfd_sfd *f1 = rsfd_model_sfd(m, s1), *f2 = rsfd_model_sfd(m, s2);
  if (!f1 || !f2) {
    rsfd_errmsg_set(m->msg, "%s: elements sfd1 and sfd2 must be dampers", F);
    return RSFD_EINVAL;
  }
  /* check_design admitted only values every setter below accepts (finite,
   * > 0), so the model is changed completely or not at all */
  for (int i = 0; i < 2; ++i) {
    rsfd_sfd *f = i ? f2 : f1;
    rsfd_sfd_set(f, RSFD_SFD_CLEARANCE, d->clearance);
    rsfd_sfd_set(f, RSFD_SFD_VISCOSITY, d->viscosity);
  }
  for (int i = 0; i < 2; ++i) {
    int sp = i ? c2 : c1;
    double c;
    rsfd_model_get_spring(m, sp, NULL, NULL, NULL, &c);
    rsfd_model_set_spring(m, sp, d->cage_stiffness, c);
  }
  return RSFD_OK;
}

int rsfd_reference_get_design(const rsfd_model *m, rsfd_reference_design *d) {
  if (!m || !d) return RSFD_EINVAL;
  int s1 = rsfd_model_find(m, RSFD_ITEM_ELEMENT, "sfd1");
  int c1 = rsfd_model_find(m, RSFD_ITEM_SPRING, "cage1");
  const rsfd_sfd *f1 = s1 >= 0 ? rsfd_model_sfd((rsfd_model *)m, s1) : NULL;
  if (!f1 || c1 < 0) return RSFD_EINVAL;
  rsfd_sfd_get(f1, RSFD_SFD_CLEARANCE, &d->clearance);
  rsfd_sfd_get(f1, RSFD_SFD_VISCOSITY, &d->viscosity);
  rsfd_model_get_spring(m, c1, NULL, NULL, &d->cage_stiffness, NULL);
  return RSFD_OK;
}

int rsfd_reference_create(rsfd_model **out, rsfd_reference_state state,
                          const rsfd_reference_design *design) {
  if (!out) return RSFD_EINVAL;
  *out = NULL;
  if (!rsfd_reference_state_name(state)) return RSFD_EINVAL;
  rsfd_model *m;
  int rc = rsfd_model_create(&m);
  if (rc != RSFD_OK) return rc;
  rsfd_reference_design d0 = rsfd_reference_initial_design();
  if ((rc = build(m)) == RSFD_OK && (rc = rsfd_reference_set_state(m, state)) == RSFD_OK)
    rc = rsfd_reference_set_design(m, design ? design : &d0);
  if (rc != RSFD_OK) {
    rsfd_model_destroy(m);
    return rc;
  }
  *out = m;
  return RSFD_OK;
}
