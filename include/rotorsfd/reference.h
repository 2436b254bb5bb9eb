/* rotorsfd — the paper's reference model (docs/model.md): ten
 * stations, two Hertzian ball bearings on squirrel cages with squeeze film
 * dampers, a gear coupling and a rub at disk 1, gravity on.
 *
 * It is an ordinary rsfd_model; every default can be changed with the model
 * calls, finding items by their names:
 *   stations  Ms1 Md1 Ms2 Ms3 Ms4 Ms5 Md2 Ms6 Mo1 Mo2 (indices 0..9)
 *   springs   k01 k12 k23 k34 k45 k56 k67 (shaft), cage1 cage2 (Ka)
 *   elements  bearing1 bearing2 sfd1 sfd2 coupling rub
 * The fault state switches the coupling and the rub on or off; the model
 * also carries the three as named states (model.h, rsfd_model_apply_state),
 * named as rsfd_reference_state_name gives them. */
#ifndef ROTORSFD_REFERENCE_H
#define ROTORSFD_REFERENCE_H

#include "rotorsfd/export.h"
#include "rotorsfd/model.h"

RSFD_EXTERN_C_BEGIN

/* The enum's tag and the old names rsfd_fault_state and rsfd_sfd_design are
 * kept (deprecated in 0.2.0, docs/api-conventions.md): they are the same
 * types as rsfd_reference_state and rsfd_reference_design. */
typedef enum rsfd_fault_state {
  RSFD_STATE_NORMAL = 0,               /* bearings, dampers, unbalance, gravity */
  RSFD_STATE_MISALIGNMENT = 1,         /* + gear-coupling misalignment */
  RSFD_STATE_MISALIGNMENT_RUBBING = 2  /* + rub-impact at disk 1 */
} rsfd_reference_state;
typedef rsfd_reference_state rsfd_fault_state RSFD_DEPRECATED("use rsfd_reference_state");

/* The damper design variables of the paper's Table 1. */
typedef struct rsfd_sfd_design {
  double clearance;  /* CS, oil film gap c, m (initial 8e-5) */
  double cage_stiffness; /* Ka, squirrel cage stiffness, N/m (initial 3e6) */
  double viscosity;  /* mu_s, oil viscosity, Pa s (initial 0.02) */
} rsfd_reference_design;
typedef rsfd_reference_design rsfd_sfd_design RSFD_DEPRECATED("use rsfd_reference_design");

/* The paper's initial design: {8e-5, 3e6, 0.02}. */
RSFD_API rsfd_reference_design rsfd_reference_initial_design(void);

/* Build the reference model in a fault state with a damper design (NULL for
 * the initial one). Both dampers and both cages take the design. */
RSFD_API int rsfd_reference_create(rsfd_model **out, rsfd_reference_state state,
                                   const rsfd_reference_design *design);
/* Change the fault state / the design of a model built by
 * rsfd_reference_create (or any model with the same names). */
RSFD_API int rsfd_reference_set_state(rsfd_model *m, rsfd_reference_state state);
RSFD_API int rsfd_reference_set_design(rsfd_model *m, const rsfd_reference_design *design);
RSFD_API int rsfd_reference_get_design(const rsfd_model *m, rsfd_reference_design *design);
/* "normal", "misalignment", "misalignment-rubbing"; NULL for an unknown state. */
RSFD_API const char *rsfd_reference_state_name(rsfd_reference_state state);
RSFD_API const char *rsfd_fault_state_name(rsfd_reference_state state)
    RSFD_DEPRECATED("use rsfd_reference_state_name");

RSFD_EXTERN_C_END

#endif /* ROTORSFD_REFERENCE_H */
