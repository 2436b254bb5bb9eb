/* Internal: each force model's parameter table, for code that handles the
 * parameters generically (the model file reads and writes them by name). */
#ifndef RSFD_PARAM_ACCESS_H
#define RSFD_PARAM_ACCESS_H

#include <stddef.h>

#include "param_table.h"

const rsfd_param_spec *rsfd_bearing_param_specs(size_t *n);
const rsfd_param_spec *rsfd_sfd_param_specs(size_t *n);
const rsfd_param_spec *rsfd_coupling_param_specs(size_t *n);
const rsfd_param_spec *rsfd_misalign2x_param_specs(size_t *n);
const rsfd_param_spec *rsfd_rub_param_specs(size_t *n);

#endif /* RSFD_PARAM_ACCESS_H */
