/* A maximin Latin hypercube of 12 points for two variables, a clearance in
 * [0.1, 0.3] mm (linear) and a viscosity in [1e-3, 1e-1] Pa s (logarithmic),
 * printed as CSV with the criteria before and after the search.
 *
 *   sfdopt_lhs_example [n_points (12)] [seed (1)] [--unit] */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rotorsfd/sfdopt/lhs.h"

int main(int argc, char **argv) {
  size_t n = argc > 1 ? (size_t)strtoul(argv[1], NULL, 10) : 12;
  uint64_t seed = argc > 2 ? strtoull(argv[2], NULL, 10) : 1;
  int unit_only = argc > 3 && strcmp(argv[3], "--unit") == 0;
  const size_t d = 2;
  sfdopt_lhs *h;
  int st = sfdopt_lhs_create(&h, n, d);
  if (st) {
    fprintf(stderr, "sfdopt_lhs_create: %s\n", sfdopt_strerror(st));
    return 1;
  }
  double *u = malloc(n * d * sizeof *u), *x = malloc(n * d * sizeof *x);
  if (!u || !x || sfdopt_lhs_set_seed(h, seed) || sfdopt_lhs_set_bounds(h, 0, 0.1e-3, 0.3e-3, 0) ||
      sfdopt_lhs_set_bounds(h, 1, 1e-3, 1e-1, 1) || sfdopt_lhs_generate(h, u) ||
      sfdopt_lhs_scale(h, n, u, x)) {
    fprintf(stderr, "%s\n", sfdopt_lhs_errmsg(h));
    return 1;
  }
  double d0, d1, p0, p1;
  sfdopt_lhs_result(h, SFDOPT_LHS_RESULT_START_MIN_DISTANCE, &d0);
  sfdopt_lhs_result(h, SFDOPT_LHS_RESULT_MIN_DISTANCE, &d1);
  sfdopt_lhs_result(h, SFDOPT_LHS_RESULT_START_PHI_P, &p0);
  sfdopt_lhs_result(h, SFDOPT_LHS_RESULT_PHI_P, &p1);
  if (!unit_only)
    printf("# unit-cube min distance %.4f -> %.4f, phi_50 %.4f -> %.4f\n"
           "clearance_m,viscosity_Pa_s\n", d0, d1, p0, p1);
  for (size_t i = 0; i < n; ++i)
    printf("%.17g,%.17g\n", unit_only ? u[2 * i] : x[2 * i], unit_only ? u[2 * i + 1] : x[2 * i + 1]);
  free(u);
  free(x);
  sfdopt_lhs_destroy(h);
  return 0;
}
