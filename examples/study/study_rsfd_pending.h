/* TEMPORARY: librotorsfd's coming peak-force calls (branch rsfdlib), until they land. */
#ifndef STUDY_RSFD_PENDING_H
#define STUDY_RSFD_PENDING_H
#include <rotorsfd/rotorsfd.h>
#ifndef RSFD_SIM_TRACK_FORCES
#define RSFD_SIM_TRACK_FORCES ((rsfd_sim_param)11)
int rsfd_sim_peak_element_force(const rsfd_sim *s, int element, double *f);
int rsfd_sim_peak_ground_force(const rsfd_sim *s, double *f);
#endif
#endif
