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

/* The box a surrogate's inputs are mapped over, set by its set_bounds call
 * fn (the name the messages give): lo and hi both NULL clear it (*box_lo,
 * *box_hi freed and NULL); else d finite values each with lo < hi, copied.
 * A rejection or SFDOPT_ENOMEM leaves the box as it was, with the message in
 * errmsg (SFDOPT_ERRMSG_LEN bytes). */
int sfdopt_input_box_set(const char *fn, char *errmsg, size_t d, const double *lo,
                         const double *hi, double **box_lo, double **box_hi);

#endif /* SFDOPT_INPUT_MAP_H */
