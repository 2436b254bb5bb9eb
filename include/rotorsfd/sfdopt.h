/* libsfdopt — design of experiments, surrogates and optimisers, independent of
 * the rotor models. Umbrella header; this release holds the library's
 * version and status conventions, the algorithms arrive in later releases. */
#ifndef ROTORSFD_SFDOPT_H
#define ROTORSFD_SFDOPT_H

#include "rotorsfd/export.h"

#define SFDOPT_VERSION_MAJOR 0
#define SFDOPT_VERSION_MINOR 1
#define SFDOPT_VERSION_PATCH 0
#define SFDOPT_VERSION_STRING "0.1.0"
#define SFDOPT_VERSION_NUMBER \
  (SFDOPT_VERSION_MAJOR * 10000 + SFDOPT_VERSION_MINOR * 100 + SFDOPT_VERSION_PATCH)

RSFD_EXTERN_C_BEGIN

/* Status codes of libsfdopt: 0 success, errors negative, values stable. */
typedef enum sfdopt_status {
  SFDOPT_OK = 0,
  SFDOPT_EINVAL = -1,       /* invalid argument or option; the handle says which */
  SFDOPT_ENOMEM = -2,       /* allocation failed; nothing changed */
  SFDOPT_ENONFINITE = -3,   /* a callback returned NaN or infinity */
  SFDOPT_ECALLBACK = -4,    /* a user callback returned an error */
  SFDOPT_ELINALG = -5,      /* a linear solve failed (singular system) */
  SFDOPT_STOPPED = -6,      /* stopped by the user (force-stop or a callback) */
  SFDOPT_ENOCONVERGE = -7,  /* an iteration or evaluation limit was reached unconverged */
  SFDOPT_EINFEASIBLE = -8   /* no point satisfying the constraints was found */
} sfdopt_status;

SFDOPT_API int sfdopt_version_number(void);
SFDOPT_API const char *sfdopt_version_string(void);
/* Never NULL; static storage. */
SFDOPT_API const char *sfdopt_strerror(int status);

RSFD_EXTERN_C_END

#endif /* ROTORSFD_SFDOPT_H */
