/* A host code that uses libsfdopt alone (no librotorsfd, GSL or jansson):
 * a Latin hypercube of a smooth function, an RBF fit to it and a prediction
 * between the design points. No libm call, so that the link line is only
 * what pkg-config or the CMake package gives for libsfdopt. */
#include <stdio.h>
#include <string.h>

#include <rotorsfd/sfdopt/lhs.h>
#include <rotorsfd/sfdopt/rbf.h>
#include <rotorsfd/sfdopt/version.h>

#define N 20

/* A polynomial, so that no libm call is needed. */
static double truth(const double *x) { return 1 + 2 * x[0] - x[1] + x[0] * x[1]; }

int main(void) {
  if (sfdopt_version_number() != SFDOPT_VERSION_NUMBER ||
      strcmp(sfdopt_version_string(), SFDOPT_VERSION_STRING) != 0) {
    fprintf(stderr, "header/library version mismatch\n");
    return 1;
  }
  sfdopt_lhs *l;
  double x[N * 2], y[N];
  if (sfdopt_lhs_create(&l, N, 2) != SFDOPT_OK) return 1;
  int rc = sfdopt_lhs_set_seed(l, 3);
  if (rc == SFDOPT_OK) rc = sfdopt_lhs_generate(l, x);
  const size_t n = sfdopt_lhs_point_count(l);
  sfdopt_lhs_destroy(l);
  if (rc != SFDOPT_OK || n != N) return 1;
  for (size_t i = 0; i < N; ++i) y[i] = truth(&x[2 * i]);

  sfdopt_rbf *r;
  if (sfdopt_rbf_create(&r, 2, 1) != SFDOPT_OK) return 1;
  const double at[2] = {0.4, 0.55};
  double s = 0;
  rc = sfdopt_rbf_fit(r, N, x, y);
  if (rc == SFDOPT_OK) rc = sfdopt_rbf_predict(r, at, &s);
  const size_t fitted = sfdopt_rbf_point_count(r);
  sfdopt_rbf_destroy(r);
  const double err = s > truth(at) ? s - truth(at) : truth(at) - s;
  if (rc != SFDOPT_OK || fitted != N || !(err < 1e-2)) {
    fprintf(stderr, "sfdopt consumer: status %d, s = %g, truth %g\n", rc, s, truth(at));
    return 1;
  }
  printf("consumer_sfdopt: sfdopt %s alone, LHS of %zu points, RBF s(0.4, 0.55) = %.6f "
         "(exact %.6f)\n",
         sfdopt_version_string(), n, s, truth(at));
  return 0;
}
