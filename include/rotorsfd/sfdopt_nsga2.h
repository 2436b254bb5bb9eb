/* Forwarding header, kept through 0.x: libsfdopt's headers are now under
 * rotorsfd/sfdopt/; include "rotorsfd/sfdopt/nsga2.h" instead. */
#include "rotorsfd/sfdopt/nsga2.h"
