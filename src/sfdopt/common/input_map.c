#include "input_map.h"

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
