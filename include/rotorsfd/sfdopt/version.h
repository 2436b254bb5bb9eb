/* libsfdopt — version of the headers, and of the library actually loaded.
 *
 * Compare SFDOPT_VERSION_NUMBER (what you compiled against) with
 * sfdopt_version_number() (what the dynamic linker gave you), as with SQLite.
 * libsfdopt's own version, independent of librotorsfd's (RSFD_VERSION_*):
 * the build reads these lines for the library's file version and SONAME
 * (libsfdopt.so.MAJOR) and for sfdopt.pc. */
#ifndef SFDOPT_VERSION_H
#define SFDOPT_VERSION_H

#include "rotorsfd/sfdopt/export.h"

#define SFDOPT_VERSION_MAJOR 0
#define SFDOPT_VERSION_MINOR 1
#define SFDOPT_VERSION_PATCH 0
#define SFDOPT_VERSION_STRING "0.1.0"
/* major * 10000 + minor * 100 + patch */
#define SFDOPT_VERSION_NUMBER \
  (SFDOPT_VERSION_MAJOR * 10000 + SFDOPT_VERSION_MINOR * 100 + SFDOPT_VERSION_PATCH)

SFDOPT_EXTERN_C_BEGIN

/* Version of the loaded libsfdopt, in the form of SFDOPT_VERSION_NUMBER. */
SFDOPT_API int sfdopt_version_number(void);
/* Version of the loaded libsfdopt, e.g. "0.1.0". Static storage. */
SFDOPT_API const char *sfdopt_version_string(void);

SFDOPT_EXTERN_C_END

#endif /* SFDOPT_VERSION_H */
