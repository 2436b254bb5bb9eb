/* rotorsfd — status codes returned by every librotorsfd function.
 *
 * 0 is success, every error is negative. The values are part of the ABI and
 * never change; new codes get new values. */
#ifndef ROTORSFD_STATUS_H
#define ROTORSFD_STATUS_H

#include "rotorsfd/export.h"

RSFD_EXTERN_C_BEGIN

typedef enum rsfd_status {
  RSFD_OK = 0,
  /* A parameter or argument is invalid (NULL, NaN, out of its bounds, or an
   * unknown enum value). The handle's message names it. */
  RSFD_EINVAL = -1,
  /* Memory could not be allocated; nothing was changed. */
  RSFD_ENOMEM = -2,
  /* An input to an evaluation is not finite (NaN or infinity), or finite
   * inputs and parameters made its result overflow; the outputs are left
   * untouched. */
  RSFD_ENONFINITE = -3,
  /* Squeeze film damper: eccentricity ratio e/c >= 1, the journal touches the
   * housing and the short-bearing film force does not exist. */
  RSFD_ETOUCH = -4,
  /* A query that the element's current parameters do not support (e.g. a
   * tooth index beyond the number of teeth). */
  RSFD_ERANGE = -5,
  /* Simulation: the state became non-finite or a displacement exceeded the
   * run's bound (RSFD_SIM_MAX_DISPLACEMENT). */
  RSFD_EDIVERGED = -6,
  /* A user callback (force, sample) returned an error. */
  RSFD_ECALLBACK = -7,
  /* The progress callback asked the run to stop. */
  RSFD_ECANCELLED = -8,
  /* An iteration did not converge: the static-equilibrium Newton solve, or an
   * adaptive integrator whose step fell below its minimum. */
  RSFD_ENOCONVERGE = -9,
  /* A linear system was singular (e.g. a static problem with a free rigid
   * body mode). */
  RSFD_ESINGULAR = -10,
  /* A model file could not be read or is not a valid model; the message names
   * the line or the JSON path. */
  RSFD_EFILE = -11,
  /* A step or time budget of the run ran out: a simulation's
   * RSFD_SIM_MAX_STEPS or RSFD_SIM_TIME_LIMIT; the message says which, its
   * value and the time reached. */
  RSFD_ELIMIT = -12
} rsfd_status;

/* A short English description of a status code; never NULL (unknown codes
 * give "unknown status"). Static storage, thread-safe. */
RSFD_API const char *rsfd_strerror(int status);

RSFD_EXTERN_C_END

#endif /* ROTORSFD_STATUS_H */
