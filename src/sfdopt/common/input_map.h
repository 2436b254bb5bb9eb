/* The maps the surrogates apply to their inputs: the unit cube over a box or
 * the data's min/max, and the centred, scaled coordinates of a linear tail
 * or trend (shared by rbf/ and gp/). */
#ifndef SFDOPT_INPUT_MAP_H
#define SFDOPT_INPUT_MAP_H

#include <stddef.h>

/* u = (x - xlo) / xw over the n points x (n x d): from the box [lo, hi]
 * (both non-NULL), the data's min/max (a constant input keeps width 1), or
 * the identity when unit_scaling is 0. */
void sfdopt_input_map(int unit_scaling, const double *lo, const double *hi, size_t n,
                      size_t d, const double *x, double *xlo, double *xw);
/* Mid-point and half-width of the mapped points u (n x d) per input, so that
 * (u - mid) / scale lies in [-1, 1] (a constant input keeps scale 1): only
 * the conditioning of a linear tail changes (scipy's _build_system does the
 * same). */
void sfdopt_centre_map(size_t n, size_t d, const double *u, double *mid, double *scale);

#endif /* SFDOPT_INPUT_MAP_H */
