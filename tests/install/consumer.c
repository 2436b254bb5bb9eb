/* A host code's view of an installed rotorsfd: headers, both libraries. */
#include <stdio.h>
#include <string.h>

#include <rotorsfd/rotorsfd.h>
#include <rotorsfd/sfdopt/sfdopt.h>

int main(void) {
  if (rsfd_version_number() != RSFD_VERSION_NUMBER ||
      strcmp(sfdopt_version_string(), SFDOPT_VERSION_STRING) != 0) {
    fprintf(stderr, "header/library version mismatch\n");
    return 1;
  }
  rsfd_sfd *s;
  if (rsfd_sfd_create(&s) != RSFD_OK) return 1;
  double k, c;
  int rc = rsfd_sfd_linear_coefficients(s, 0.5, 1000.0, &k, &c);
  rsfd_sfd_destroy(s);
  if (rc != RSFD_OK || !(k > 0 && c > 0)) return 1;
  /* libsfdopt's algorithms, through the umbrella header: a small maximin
   * Latin hypercube; every column of a 4-point LHS holds each stratum once. */
  sfdopt_lhs *l;
  double u[4 * 2], dmin;
  if (sfdopt_lhs_create(&l, 4, 2) != SFDOPT_OK) return 1;
  rc = sfdopt_lhs_generate(l, u);
  if (rc == SFDOPT_OK) rc = sfdopt_lhs_result(l, SFDOPT_LHS_RESULT_MIN_DISTANCE, &dmin);
  sfdopt_lhs_destroy(l);
  if (rc != SFDOPT_OK || !(dmin > 0)) return 1;
  for (int j = 0; j < 2; ++j) {
    int seen = 0;
    for (int i = 0; i < 4; ++i) seen |= 1 << (int)(u[2 * i + j] * 4);
    if (seen != 0xF) return 1;
  }
  printf("consumer: rotorsfd %s, sfdopt %s, SFD k = %.6g N/m, c = %.6g N s/m, "
         "LHS d_min = %.4g\n",
         rsfd_version_string(), sfdopt_version_string(), k, c, dmin);
  return 0;
}
