/* rotorsfd — a lumped-mass rotor model: stations, springs, unbalances and
 * nonlinear force elements, and its static equilibrium.
 *
 * A station is a point mass with two lateral degrees of freedom (x, y); the
 * state vector is q = (x0, y0, x1, y1, ...) in the order the stations were
 * added, velocities v likewise. The equations of motion are
 *     M q'' + C q' + K q = Q(t) + G + P + sum of element forces(q, q', t),
 * with M, C diagonal (station masses and damping to ground), K from the
 * springs, Q the unbalance forces m e w^2 (cos(w t + a), sin(w t + a)), G
 * gravity (-m g in y at every station), P the constant forces: those the
 * caller adds and the preloads of "centred" stations (see
 * rsfd_model_set_centred). The shaft turns at the constant speed w: its angle
 * is w t, the angle the bearings, coupling and 2X model are given.
 *
 * Force elements are copies of the force-model handles of bearing.h, sfd.h,
 * coupling.h, rub.h and misalign2x.h, or user callbacks. Each can be
 * disabled (the reference model's fault states switch elements on and off).
 *
 * Stations, springs and elements are addressed by their index (in the order
 * added, from 0) or found by their optional names. RSFD_GROUND stands for
 * the fixed ground wherever a second station is asked for.
 *
 * One model per thread: a model is not safe to use from two threads at once;
 * rsfd_model_clone() makes an independent copy. */
#ifndef ROTORSFD_MODEL_H
#define ROTORSFD_MODEL_H

#include "rotorsfd/export.h"
#include "rotorsfd/bearing.h"
#include "rotorsfd/coupling.h"
#include "rotorsfd/misalign2x.h"
#include "rotorsfd/rub.h"
#include "rotorsfd/sfd.h"

RSFD_EXTERN_C_BEGIN

typedef struct rsfd_model rsfd_model;

/* The fixed ground, as a station index. */
#define RSFD_GROUND (-1)
/* Longest station, spring or element name, including the terminating 0. */
#define RSFD_NAME_MAX 32

/* Model-wide parameters. */
typedef enum rsfd_model_param {
  RSFD_MODEL_SPEED = 1,              /* shaft speed w, rad/s, > 0; default 1000 */
  RSFD_MODEL_GRAVITY = 2,            /* g, m/s^2, acting in -y, >= 0; default 0 */
  RSFD_MODEL_RESPONSE_STATION = 3,   /* station whose motion is "the response"
                                        (sim.h), integer >= 0; default 0 */
  RSFD_MODEL_RESPONSE_DIRECTION = 4  /* 0: x, 1: y (default 1) */
} rsfd_model_param;

typedef enum rsfd_element_kind {
  RSFD_ELEMENT_BEARING = 1,    /* rsfd_bearing between inner and outer ring */
  RSFD_ELEMENT_SFD = 2,        /* rsfd_sfd: journal station in its housing */
  RSFD_ELEMENT_COUPLING = 3,   /* rsfd_coupling between hub A and hub B */
  RSFD_ELEMENT_RUB = 4,        /* rsfd_rub at a station */
  RSFD_ELEMENT_MISALIGN2X = 5, /* rsfd_misalign2x at a station */
  RSFD_ELEMENT_USER = 6        /* a user force callback */
} rsfd_element_kind;

/* A user force element, called at every right-hand-side evaluation. It is
 * attached to n stations (given when added); x and v hold their displacements
 * and velocities (x[2i], x[2i+1] = x, y of the i-th attached station; ground
 * entries are 0) and f, zeroed before the call, receives the forces on them
 * (N). t is the time (s), shaft_angle = w t. Return 0, or any non-zero value to
 * end the run with RSFD_ECALLBACK. Called from the thread running the
 * simulation; must not call back into the same model or simulation. */
typedef int (*rsfd_user_force_fn)(void *userdata, double t, double shaft_angle, int n,
                                  const double *x, const double *v, double *f);

RSFD_API int rsfd_model_create(rsfd_model **out);
RSFD_API void rsfd_model_destroy(rsfd_model *m);
/* A deep copy (user callbacks and their userdata pointers are shared). */
RSFD_API int rsfd_model_clone(const rsfd_model *m, rsfd_model **out);
/* Message of the last call on m that failed, whatever its status ("" until
 * one fails), naming the argument or parameter at fault. A call that succeeds
 * leaves it as it was; calls on a const model report through their status
 * alone. The pointer stays valid until m is destroyed. */
RSFD_API const char *rsfd_model_errmsg(const rsfd_model *m);

RSFD_API int rsfd_model_set(rsfd_model *m, rsfd_model_param p, double value);
RSFD_API int rsfd_model_get(const rsfd_model *m, rsfd_model_param p, double *value);
RSFD_API int rsfd_model_param_bounds(rsfd_model_param p, double *lo, double *hi);

/* ---- stations ---------------------------------------------------------- */
/* Add a station of mass > 0 (kg) and damping to ground >= 0 (N s/m). index
 * (may be NULL) receives its index. */
RSFD_API int rsfd_model_add_station(rsfd_model *m, double mass, double damping, int *index);
RSFD_API int rsfd_model_station_count(const rsfd_model *m);
RSFD_API int rsfd_model_set_station(rsfd_model *m, int station, double mass, double damping);
RSFD_API int rsfd_model_get_station(const rsfd_model *m, int station, double *mass,
                                    double *damping);
/* A centred station is held at q = 0 in the static solve; the force holding
 * it there becomes a constant preload P applied in every run, so that at
 * static equilibrium it sits at 0 (the reference model's squirrel cages
 * carry the rotor's weight this way and keep the dampers centred). */
RSFD_API int rsfd_model_set_centred(rsfd_model *m, int station, int centred);
RSFD_API int rsfd_model_get_centred(const rsfd_model *m, int station, int *centred);

/* ---- springs, unbalances, constant forces ------------------------------ */
/* A linear isotropic spring (N/m) and dashpot (N s/m) between stations a and
 * b (b may be RSFD_GROUND). */
RSFD_API int rsfd_model_add_spring(rsfd_model *m, int a, int b, double stiffness,
                                   double damping, int *index);
RSFD_API int rsfd_model_spring_count(const rsfd_model *m);
RSFD_API int rsfd_model_set_spring(rsfd_model *m, int spring, double stiffness, double damping);
RSFD_API int rsfd_model_get_spring(const rsfd_model *m, int spring, int *a, int *b,
                                   double *stiffness, double *damping);
/* Unbalance of a disk of mass (kg), eccentricity (m) and phase (rad) at a
 * station: the force mass * eccentricity * w^2 (cos(w t + phase), sin(...)). */
RSFD_API int rsfd_model_add_unbalance(rsfd_model *m, int station, double mass,
                                      double eccentricity, double phase, int *index);
RSFD_API int rsfd_model_unbalance_count(const rsfd_model *m);
RSFD_API int rsfd_model_set_unbalance(rsfd_model *m, int index, double mass,
                                      double eccentricity, double phase);
RSFD_API int rsfd_model_get_unbalance(const rsfd_model *m, int index, int *station,
                                      double *mass, double *eccentricity, double *phase);
/* A constant force (N) at a station, added to any earlier one there. */
RSFD_API int rsfd_model_add_force(rsfd_model *m, int station, double fx, double fy);
RSFD_API int rsfd_model_get_force(const rsfd_model *m, int station, double f[2]);

/* ---- force elements ----------------------------------------------------
 * The model stores a copy of the handle passed in. index (may be NULL)
 * receives the element's index. */
RSFD_API int rsfd_model_add_bearing(rsfd_model *m, const rsfd_bearing *b, int inner,
                                    int outer, int *index);
/* The damper's journal is station `journal`, its housing `housing` (usually
 * RSFD_GROUND); the film force acts on the journal, its reaction on the
 * housing. */
RSFD_API int rsfd_model_add_sfd(rsfd_model *m, const rsfd_sfd *s, int journal,
                                int housing, int *index);
RSFD_API int rsfd_model_add_coupling(rsfd_model *m, const rsfd_coupling *c, int hub_a,
                                     int hub_b, int *index);
/* The rub's stator is centred on the station's static-equilibrium position
 * (0 when the model has no static load). */
RSFD_API int rsfd_model_add_rub(rsfd_model *m, const rsfd_rub *r, int station, int *index);
RSFD_API int rsfd_model_add_misalign2x(rsfd_model *m, const rsfd_misalign2x *mm,
                                       int station, int *index);
/* A user element attached to n >= 1 stations (RSFD_GROUND allowed); the
 * array is copied. */
RSFD_API int rsfd_model_add_user_force(rsfd_model *m, const int *stations, int n,
                                       rsfd_user_force_fn fn, void *userdata, int *index);

RSFD_API int rsfd_model_element_count(const rsfd_model *m);
/* The kind of element `index` into *kind; RSFD_EINVAL (and *kind untouched)
 * for a NULL pointer or an index that is no element. */
RSFD_API int rsfd_model_get_element_kind(const rsfd_model *m, int index,
                                         rsfd_element_kind *kind);
/* The kind of element `index` as an int, or 0 if there is none. */
RSFD_API int rsfd_model_element_kind(const rsfd_model *m, int index)
    RSFD_DEPRECATED("use rsfd_model_get_element_kind");
/* The stations an element acts between: st[0] = first body (inner ring,
 * journal, hub A, the rub's or 2X model's station), st[1] = second body or
 * RSFD_GROUND. A user element reports its first two stations. */
RSFD_API int rsfd_model_element_stations(const rsfd_model *m, int index, int st[2]);
/* Disabled elements exert no force and are skipped by the static solve.
 * Elements are enabled when added. */
RSFD_API int rsfd_model_set_element_enabled(rsfd_model *m, int index, int enabled);
RSFD_API int rsfd_model_get_element_enabled(const rsfd_model *m, int index, int *enabled);
/* Whether an enabled element takes part in the static-equilibrium solve
 * (evaluated at t = 0, zero velocity). Default 1 for bearings, couplings,
 * dampers and user elements; rubs and 2X models never do (a rub is centred
 * on that equilibrium; the 2X force turns with the shaft). */
RSFD_API int rsfd_model_set_element_static(rsfd_model *m, int index, int in_static);
RSFD_API int rsfd_model_get_element_static(const rsfd_model *m, int index, int *in_static);

/* The model's own copy of an element, to read or change its parameters in
 * place with the handle's setters; NULL if the element is not of that kind. */
RSFD_API rsfd_bearing *rsfd_model_bearing(rsfd_model *m, int index);
RSFD_API rsfd_sfd *rsfd_model_sfd(rsfd_model *m, int index);
RSFD_API rsfd_coupling *rsfd_model_coupling(rsfd_model *m, int index);
RSFD_API rsfd_rub *rsfd_model_rub(rsfd_model *m, int index);
RSFD_API rsfd_misalign2x *rsfd_model_misalign2x(rsfd_model *m, int index);

/* ---- names ---------------------------------------------------------------
 * Optional names (1..RSFD_NAME_MAX-1 characters of [A-Za-z0-9_-], unique
 * within their kind of item; "ground" is reserved). Unnamed items report "". */
typedef enum rsfd_item {
  RSFD_ITEM_MODEL = 0, /* the model as a whole: its parameters by name (below); no name */
  RSFD_ITEM_STATION = 1,
  RSFD_ITEM_SPRING = 2,
  RSFD_ITEM_ELEMENT = 3
} rsfd_item;
RSFD_API int rsfd_model_set_name(rsfd_model *m, rsfd_item item, int index, const char *name);
/* The name, "" if unnamed, NULL if there is no such item. */
RSFD_API const char *rsfd_model_get_name(const rsfd_model *m, rsfd_item item, int index);
/* The index of the named item, or -1 if there is none. */
RSFD_API int rsfd_model_find(const rsfd_model *m, rsfd_item item, const char *name);

/* ---- parameters by name ---------------------------------------------------
 * Any scalar parameter of a model's item by the name the model file gives it
 * (docs/model-file.md), so that a caller can address one from a string (a
 * study's design variable "sfd1.clearance"):
 *   RSFD_ITEM_MODEL    speed (rad/s), gravity (m/s^2); index is ignored
 *   RSFD_ITEM_STATION  mass (kg), damping (N s/m)
 *   RSFD_ITEM_SPRING   stiffness (N/m), damping (N s/m)
 *   RSFD_ITEM_ELEMENT  the element kind's parameters: its enum names without
 *                      the RSFD_<KIND>_ prefix, in lower case (RSFD_SFD_CLEARANCE
 *                      is "clearance"); enumerated ones take their numbers
 * A value goes through the item's own setter (rsfd_model_set_station,
 * rsfd_model_set_spring, rsfd_model_set, the element handle's rsfd_*_set), so
 * bounds and messages are the setter's, and nothing changes on failure. An
 * unknown parameter is RSFD_EINVAL with a message that names it and lists
 * the item's parameters. User elements have none. */
RSFD_API int rsfd_model_set_param_by_name(rsfd_model *m, rsfd_item item, int index,
                                          const char *param, double value);
/* The value into *value; RSFD_EINVAL (status only) for an unknown item,
 * index or parameter. */
RSFD_API int rsfd_model_get_param_by_name(const rsfd_model *m, rsfd_item item, int index,
                                          const char *param, double *value);
/* The unit of a parameter ("m", "N/m", "Pa s", ...), "" for a unitless or
 * enumerated one, NULL if the item has no such parameter. kind is the
 * rsfd_element_kind for RSFD_ITEM_ELEMENT, ignored otherwise. */
RSFD_API const char *rsfd_model_param_unit(rsfd_item item, int kind, const char *param);

/* ---- named fault states ------------------------------------------------
 * A state is a name and the elements it switches on and off; applying it
 * sets those elements' enabled flags and leaves every other element as it
 * is. A model has no states until they are added (the reference model has
 * the paper's three, named as rsfd_reference_state_name gives them; a model
 * file lists its own, docs/model-file.md). States are indexed from 0 in the
 * order added; names follow the item names' rules (above), unique among the
 * states. Clones copy them. */
/* Add a state that lists no element yet; index (may be NULL) receives it. */
RSFD_API int rsfd_model_add_state(rsfd_model *m, const char *name, int *index);
RSFD_API int rsfd_model_state_count(const rsfd_model *m);
/* The state's name, NULL if there is no such state. */
RSFD_API const char *rsfd_model_get_state_name(const rsfd_model *m, int state);
/* The index of the named state, or -1 if there is none. */
RSFD_API int rsfd_model_find_state(const rsfd_model *m, const char *name);
/* What state `state` does to element `element`: enabled 1 switches it on,
 * 0 off, -1 removes it from the state's list (applying the state then
 * leaves it as it is). */
RSFD_API int rsfd_model_set_state_element(rsfd_model *m, int state, int element, int enabled);
/* *enabled = 1 (on), 0 (off) or -1 (not listed). */
RSFD_API int rsfd_model_get_state_element(const rsfd_model *m, int state, int element,
                                          int *enabled);
/* Set the enabled flag of every element the state lists. */
RSFD_API int rsfd_model_apply_state(rsfd_model *m, int state);

/* ---- static equilibrium -------------------------------------------------
 * Solve K q + (element forces at t = 0, zero velocity) + G + P = 0 for q by
 * Newton's method (LAPACK LU solves, backtracking line search), with the
 * centred stations held at 0; their holding forces become the preloads P.
 * Elements not in the static solve, unbalances and the rub are left out.
 * The result is stored in the model: simulations start from it and rubs are
 * centred on it. Returns RSFD_ESINGULAR when the problem has a free rigid
 * mode (e.g. a shaft without supports, or a group of stations tied to
 * neither ground nor a centred station under a net load), RSFD_ENONFINITE
 * when an element (a user force) returns a non-finite force during the
 * solve, RSFD_ENOCONVERGE if Newton fails. The message names the station or
 * element. */
RSFD_API int rsfd_model_solve_static(rsfd_model *m);
/* The last static solution, q[0 .. 2 * stations) (zero before any solve). */
RSFD_API int rsfd_model_get_static(const rsfd_model *m, double *q, int n);
/* The preload of a station (N; zero unless centred and solved). */
RSFD_API int rsfd_model_get_preload(const rsfd_model *m, int station, double f[2]);
/* The force of an element on its first body at the static solution (e.g. a
 * bearing's static load), in N, whether or not it took part in the solve;
 * RSFD_ENONFINITE (f untouched) if that force is not finite. */
RSFD_API int rsfd_model_get_static_element_force(const rsfd_model *m, int index,
                                                 double f[2]);

RSFD_EXTERN_C_END

#endif /* ROTORSFD_MODEL_H */
