#include "rotorsfd/version.h"

int rsfd_version_number(void) { return RSFD_VERSION_NUMBER; }
const char *rsfd_version_string(void) { return RSFD_VERSION_STRING; }
