#include "input_map.h"

#include <math.h>
#include <stdlib.h>

#include "internal.h"
#include "rotorsfd/sfdopt/status.h"

void sfdopt_input_map(int unit_scaling, const double *lo, const double *hi, size_t n,
                      size_t d, const double *x, double *xlo, double *xw) {
  for (size_t k = 0; k < d; ++k) {
    if (!unit_scaling) {
      xlo[k] = 0.0;
      xw[k] = 1.0;
    } else if (lo) {
      xlo[k] = lo[k];
      xw[k] = hi[k] - lo[k];
    } else {
      double mn = x[k], mx = x[k];
      for (size_t i = 1; i < n; ++i) {
        double v = x[i * d + k];
        mn = v < mn ? v : mn;
        mx = v > mx ? v : mx;
      }
      xlo[k] = mn;
      xw[k] = mx > mn ? mx - mn : 1.0;
    }
  }
}

void sfdopt_centre_map(size_t n, size_t d, const double *u, double *mid, double *scale) {
  for (size_t k = 0; k < d; ++k) {
    double mn = u[k], mx = u[k];
    for (size_t i = 1; i < n; ++i) {
      double v = u[i * d + k];
      mn = v < mn ? v : mn;
      mx = v > mx ? v : mx;
    }
    mid[k] = 0.5 * (mx + mn);
    scale[k] = mx > mn ? 0.5 * (mx - mn) : 1.0;
  }
}

int sfdopt_input_box_set(const char *fn, char *errmsg, size_t d, const double *lo,
                         const double *hi, double **box_lo, double **box_hi) {
  if (!lo && !hi) {
    free(*box_lo);
    free(*box_hi);
    *box_lo = *box_hi = NULL;
    return SFDOPT_OK;
  }
  if (!lo || !hi) {
    sfdopt_errmsg_set(errmsg, "%s: lo and hi must both be given or both be NULL", fn);
    return SFDOPT_EINVAL;
  }
  for (size_t k = 0; k < d; ++k) {
    if (!(isfinite(lo[k]) && isfinite(hi[k]) && lo[k] < hi[k])) {
      sfdopt_errmsg_set(errmsg,
                        "%s: bounds of input %zu, [%g, %g], are not a finite range with "
                        "lo < hi",
                        fn, k, lo[k], hi[k]);
      return SFDOPT_EINVAL;
    }
  }
  double *nlo = sfdopt_memdup(lo, d * sizeof(double));
  double *nhi = sfdopt_memdup(hi, d * sizeof(double));
  if (!nlo || !nhi) {
    free(nlo);
    free(nhi);
    sfdopt_errmsg_set(errmsg, "%s: out of memory (2 x %zu bytes)", fn, d * sizeof(double));
    return SFDOPT_ENOMEM;
  }
  free(*box_lo);
  free(*box_hi);
  *box_lo = nlo;
  *box_hi = nhi;
  return SFDOPT_OK;
}
