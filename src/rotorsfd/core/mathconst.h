/* Internal: constants that strict C99 <math.h> does not provide. */
#ifndef RSFD_MATHCONST_H
#define RSFD_MATHCONST_H

#define RSFD_PI 3.14159265358979323846264338327950288
#define RSFD_TWO_PI 6.28318530717958647692528676655900577

#endif
