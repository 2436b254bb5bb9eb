#include "rotorsfd/sfdopt/version.h"

int sfdopt_version_number(void) { return SFDOPT_VERSION_NUMBER; }
const char *sfdopt_version_string(void) { return SFDOPT_VERSION_STRING; }
