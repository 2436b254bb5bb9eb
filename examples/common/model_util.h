/* What the command line and the study read off a model alike: the gear
 * coupling's kinematics by name, the first bearing's varying-compliance
 * (VC) line, a station's label. */
#ifndef ROTORSFD_MODEL_UTIL_H
#define ROTORSFD_MODEL_UTIL_H

#include <stddef.h>

#include <rotorsfd/rotorsfd.h>

enum { MODEL_N_COUPLING_KINDS = 2 };
/* "sleeve", "projection": in the order of rsfd_coupling_kinematics. */
extern const char *const model_coupling_kinds[MODEL_N_COUPLING_KINDS];
/* The name of an rsfd_coupling_kinematics, "?" for another value. */
const char *model_coupling_kind_name(int kinematics);
/* The kinematics of m's first coupling, or -1 if it has none. */
int model_coupling_of(const rsfd_model *m);

/* Whether element i of m is of kind k (0 for an index out of range). */
int model_element_is(const rsfd_model *m, int i, rsfd_element_kind k);

/* The order of the first bearing's VC line, n_balls x cage ratio
 * (include/rotorsfd/bearing.h), and that bearing's element index in
 * *bearing (if non-NULL); -1 for both when m has no bearing. */
double model_vc_order(const rsfd_model *m, int *bearing);

/* The name of station i, or "station<i>" when it has none (buf of n bytes). */
void model_station_label(const rsfd_model *m, int station, char *buf, size_t n);

#endif /* ROTORSFD_MODEL_UTIL_H */
