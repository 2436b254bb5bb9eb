/* Forwarding header, kept through 0.x: libsfdopt's headers are now under
 * rotorsfd/sfdopt/; include "rotorsfd/sfdopt/sfdopt.h" (all of libsfdopt)
 * or only the parts you use instead. */
#include "rotorsfd/sfdopt/sfdopt.h"
