/* Forwarding header, kept through 0.x: libsfdopt's headers are now under
 * rotorsfd/sfdopt/; include "rotorsfd/sfdopt/lhs.h" instead. */
#include "rotorsfd/sfdopt/lhs.h"
