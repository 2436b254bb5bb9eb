#include "rotorsfd/status.h"

const char *rsfd_strerror(int status) {
  switch (status) {
    case RSFD_OK: return "success";
    case RSFD_EINVAL: return "invalid argument or parameter";
    case RSFD_ENOMEM: return "out of memory";
    case RSFD_ENONFINITE: return "non-finite input or result (NaN or infinity)";
    case RSFD_ETOUCH: return "squeeze film damper touches its housing (eccentricity ratio >= 1)";
    case RSFD_ERANGE: return "index or query outside the element's current range";
    case RSFD_EDIVERGED: return "simulation diverged (non-finite state or displacement beyond its bound)";
    case RSFD_ECALLBACK: return "a user callback returned an error";
    case RSFD_ECANCELLED: return "cancelled by the progress callback";
    case RSFD_ENOCONVERGE: return "iteration did not converge";
    case RSFD_ESINGULAR: return "singular linear system";
    case RSFD_EFILE: return "model file unreadable or invalid";
    case RSFD_ELIMIT: return "a step or time budget of the run ran out";
    default: return "unknown status";
  }
}
