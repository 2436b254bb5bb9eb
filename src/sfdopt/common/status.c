#include "rotorsfd/sfdopt/status.h"

const char *sfdopt_strerror(int status) {
  switch (status) {
    case SFDOPT_OK: return "success";
    case SFDOPT_EINVAL: return "invalid argument or option";
    case SFDOPT_ENOMEM: return "out of memory";
    case SFDOPT_ENONFINITE: return "a non-finite value (NaN or infinity) from a callback or an overflow";
    case SFDOPT_ECALLBACK: return "a user callback reported an error";
    case SFDOPT_ELINALG: return "linear solve failed (singular or ill-conditioned system)";
    case SFDOPT_ECANCELLED: return "stopped by the user";
    case SFDOPT_ENOCONVERGE: return "iteration or evaluation limit reached before convergence";
    case SFDOPT_EINFEASIBLE: return "no feasible point found";
    default: return "unknown status";
  }
}
