/* What a study varies, measures and runs, as text resolved against a model
 * (docs/study.md, "Variables", "Outputs", "States"): design variables by
 * element parameter ("sfd*.clearance=4e-5:2e-4"), outputs ("1X", "eps<=0.4"),
 * fault states by name, and the model file's "study" section that lists
 * them. Every function returns 0, or -1 with a message naming the bad text
 * in msg[0 .. n) and the output untouched. */
#ifndef ROTORSFD_STUDY_SPEC_H
#define ROTORSFD_STUDY_SPEC_H

#include <stddef.h>

#include "study.h"

/* A design variable "PATH=LO:HI[:log|:linear]", PATH = GLOB.param: GLOB
 * (fnmatch) is matched against the names of m's elements, springs and
 * stations (an unnamed item as "element<i>", "spring<i>", "station<i>"),
 * and every match must have the parameter (rsfd_model_get_param_by_name).
 * LO < HI, finite, within the parameter's bounds (LO > 0 for log); the
 * layout is linear unless ":log". v receives the targets, the name from the
 * path ("sfd*.clearance" -> "sfd_clearance"), the key with the unit
 * ("sfd_clearance_m"), the path as symbol and labels, the unit
 * (rsfd_model_param_unit) and the figures' scale (m shown in µm, N/m in
 * MN/m). */
int study_spec_variable(const rsfd_model *m, const char *text, study_var_def *v, char *msg,
                        size_t n);

/* An output (study.h's study_quantity):
 *   "1X", "2X", "0.5X", ... "VC"   a harmonic's single-sided amplitude (the
 *        first bearing's VC order for "VC"), at the model's response station
 *        and direction, or "@STATION" (the response direction) or
 *        "@STATION.x" / "@STATION.y";
 *   "orbit1X", "orbitVC", ... [@STATION]   the major semi-axis of the
 *        station's orbit at that order (its x and y phasors' ellipse);
 *   "eps" or "eps@GLOB"   the largest eccentricity ratio over the matched
 *        dampers (all dampers by default);
 *   "force@GLOB"   the peak force magnitude over the matched elements;
 *   "ground"       the peak force transmitted to ground;
 * each optionally followed by "<=LIMIT" or ">=LIMIT": a constraint
 * (SFDOPT_STUDY_UPPER / _LOWER, whatever role says). Otherwise role (a
 * sfdopt_study_role, OBJECTIVE or MONITOR) is the output's role; a
 * constraint role without a limit is an error. The name is the text without
 * the limit; weight 1. */
int study_spec_output(const rsfd_model *m, const char *text, int role, study_output_def *o,
                      char *msg, size_t n);

/* The states to run: names[0 .. n_names) select and order m's states
 * (rsfd_model_find_state), n_names 0 takes them all in the model's order; a
 * model without states has one, "as-built" (model_state -1). Each state's
 * roles are the outputs' own (s->out[k].role: set the outputs first), except
 * that a state s already has under the same name keeps its row of roles (so
 * reordering or selecting the defaults' states keeps the normal state's
 * objectives; set s->n_states = 0 first to start afresh). Unknown or
 * repeated names are an error that lists the model's states. */
int study_spec_states(const rsfd_model *m, const char *const *names, size_t n_names,
                      study_settings *s, char *msg, size_t n);

/* The "study" section of the model file at path (m: the model read from it):
 *   "variables":   ["sfd*.clearance=4e-5:2e-4", ...]  replace s's variables;
 *   "objectives", "constraints", "monitors": [output, ...]  if any is given,
 *                  replace s's outputs (in that order: objectives, then
 *                  constraints, then monitors);
 *   "states":      ["normal", ...]  which states run, in order (default all
 *                  of m's, or "as-built");
 *   "state_objectives": {"normal": ["1X"], ...}  in that state only those
 *                  objectives are optimised, the other objectives monitored;
 *   "start":       {"sfd*.clearance": 8e-5, ...}  by path or name; a variable
 *                  not given starts at its model value clamped into its range.
 * Keys starting with '_' are notes. The states are rebuilt from the outputs'
 * roles (as after s->n_states = 0). Without a "study" key s is unchanged.
 * Messages name the file and the JSON path ("study.variables[1]: ..."). */
int study_spec_from_file(const char *path, const rsfd_model *m, study_settings *s, char *msg,
                         size_t n);

/* The defaults on a user's model m, read from the file at path (NULL: no
 * file): study_settings_default's numbers, s->model = m, s->model_label =
 * label, not the reference; the paper's three variables where m has their
 * items (dampers sfd*, cage springs cage*), else none (the caller must give
 * some: study_settings_check says so); the outputs 1X, 2X, 3X, each an
 * objective; every state of m (or "as-built"); the start from the model
 * (study_spec_model_start); then the file's study section
 * (study_spec_from_file). 0, or -1 with the message and s as it was. */
int study_settings_for_model(study_settings *s, const rsfd_model *m, const char *path,
                             const char *label, char *msg, size_t n);

/* Set every target of every variable of s on m to x[0 .. s->nv). On a
 * failure the message names the variable's path, the value and the model's
 * message, and m may hold the earlier variables' values. Returns 0 or the
 * rsfd status. */
int study_spec_apply(const study_settings *s, rsfd_model *m, const double *x, char *msg,
                     size_t n);

/* The start design's default: each variable's value in m (its first
 * target's), clamped into [lo, hi]. */
int study_spec_model_start(const study_settings *s, const rsfd_model *m, double *x, char *msg,
                           size_t n);

#endif /* ROTORSFD_STUDY_SPEC_H */
