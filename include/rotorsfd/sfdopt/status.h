/* libsfdopt — status codes: 0 success, errors negative, values stable. */
#ifndef SFDOPT_STATUS_H
#define SFDOPT_STATUS_H

#include "rotorsfd/sfdopt/export.h"

SFDOPT_EXTERN_C_BEGIN

typedef enum sfdopt_status {
  SFDOPT_OK = 0,
  SFDOPT_EINVAL = -1,       /* invalid argument or option; the handle says which */
  SFDOPT_ENOMEM = -2,       /* allocation failed; nothing changed */
  SFDOPT_ENONFINITE = -3,   /* a callback returned, or a computation overflowed to, NaN or inf */
  SFDOPT_ECALLBACK = -4,    /* a user callback returned an error */
  SFDOPT_ELINALG = -5,      /* a linear solve failed (singular system) */
  SFDOPT_ECANCELLED = -6,   /* cancelled by the user (force-stop or a callback) */
  SFDOPT_ENOCONVERGE = -7,  /* an iteration or evaluation limit was reached unconverged */
  SFDOPT_EINFEASIBLE = -8,  /* no point satisfying the constraints was found */
  /* Deprecated, kept through 0.x: the old name of SFDOPT_ECANCELLED. */
  SFDOPT_STOPPED SFDOPT_DEPRECATED_ENUMERATOR("use SFDOPT_ECANCELLED") = SFDOPT_ECANCELLED
} sfdopt_status;

/* A short English text for a status; never NULL, static storage ("unknown
 * status" for a value that is not a status). */
SFDOPT_API const char *sfdopt_strerror(int status);

SFDOPT_EXTERN_C_END

#endif /* SFDOPT_STATUS_H */
