/* The study pipeline's parts (study.h): what its files share. The surrogates,
 * the optimisers and the choice are libsfdopt's study engine's
 * (rotorsfd/sfdopt/study.h); the simulator it calls is study_outputs.h's. */
#ifndef ROTORSFD_STUDY_INTERNAL_H
#define ROTORSFD_STUDY_INTERNAL_H

#include "study.h"
#include "study_outputs.h"
#include "study_vars.h"

#endif /* ROTORSFD_STUDY_INTERNAL_H */
