/* sfd_quadrature_error — how wrong the library's SFD integrals I1..I3 are:
 * Gauss–Legendre quadrature by order, eccentricity ratio and film position,
 * with and without the split at the minimum film, and the closed form.
 *
 *   sfd_quadrature_error        print two Markdown tables (docs/model.md quotes them)
 *
 * The reference is the closed form evaluated here in long double (an
 * independent re-evaluation in extended precision; the tests check the same
 * closed form against adaptive quadrature). The error is
 * max_j |I_j - I_j(ref)| / max(|I1|, |I3|): relative to the integrals' size,
 * since I2 passes through zero. "worst theta1" is the largest error over 720
 * film positions theta1 in [0, 2 pi). */
#include <math.h>
#include <stdio.h>

#include <rotorsfd/rotorsfd.h>

/* Booker's integrals through the eccentric-anomaly substitution (see
 * src/rotorsfd/forces/sfd.c), in long double. */
static void reference(long double eps, long double th, long double I[3]) {
  const long double pi = 3.14159265358979323846264338327950288L;
  long double beta = sqrtl((1 - eps) * (1 + eps)), lam = eps / (1 + beta);
  long double ct = cosl(th), st = sinl(th);
  long double dpsi = pi - 2 * atan2l(-lam * st, 1 - lam * ct) + 2 * atan2l(lam * st, 1 + lam * ct);
  long double ua = 1 + eps * ct, ub = 1 - eps * ct;
  long double ca = (ct + eps) / ua, sa = beta * st / ua, cb = (eps - ct) / ub, sb = -beta * st / ub;
  long double isc = 0.5L * (sb * cb - sa * ca), b2 = beta * beta;
  I[0] = (0.5L * dpsi + isc - 2 * eps * (sb - sa) + eps * eps * dpsi) / (b2 * b2 * beta);
  I[1] = (0.5L * (sb * sb - sa * sa) - eps * (ca - cb)) / (b2 * b2);
  I[2] = (0.5L * dpsi - isc) / (b2 * beta);
}

static double error_at(rsfd_sfd *q, double eps, double th) {
  long double a[3];
  double b[3];
  reference(eps, th, a);
  rsfd_sfd_integrals(q, eps, th, b);
  double scale = fmax(fabs((double)a[0]), fabs((double)a[2])), e = 0;
  for (int j = 0; j < 3; ++j) e = fmax(e, fabs((double)(b[j] - a[j])) / scale);
  return e;
}

static double worst_over_theta1(rsfd_sfd *q, double eps) {
  const double pi = 3.14159265358979323846;
  double w = 0;
  for (int t = 0; t < 720; ++t) w = fmax(w, error_at(q, eps, t * pi / 360));
  return w;
}

int main(void) {
  const double pi = 3.14159265358979323846;
  const double eps[] = {0.1, 0.5, 0.9, 0.95, 0.99};
  const int orders[] = {4, 8, 16, 32, 64, 128};
  rsfd_sfd *q;
  if (rsfd_sfd_create(&q)) return 1;
  printf("Closed form (double), against the long double reference:\n\n");
  printf("| eps | circular orbit (theta1 = pi) | pure squeeze (theta1 = pi/2) | worst theta1 |\n");
  printf("|---|---|---|---|\n");
  for (size_t i = 0; i < sizeof eps / sizeof *eps; ++i)
    printf("| %.2f | %.1e | %.1e | %.1e |\n", eps[i], error_at(q, eps[i], pi),
           error_at(q, eps[i], pi / 2), worst_over_theta1(q, eps[i]));
  printf("\nGauss-Legendre quadrature:\n\n");
  rsfd_sfd_set(q, RSFD_SFD_METHOD, RSFD_SFD_GAUSS_LEGENDRE);
  printf("| eps | points per panel | circular orbit (theta1 = pi) | pure squeeze (theta1 = pi/2), one panel"
         " | pure squeeze, split at pi | worst theta1, one panel | worst theta1, split at pi |\n");
  printf("|---|---|---|---|---|---|---|\n");
  for (size_t i = 0; i < sizeof eps / sizeof *eps; ++i)
    for (size_t k = 0; k < sizeof orders / sizeof *orders; ++k) {
      rsfd_sfd_set(q, RSFD_SFD_QUAD_ORDER, orders[k]);
      double e[3], worst[2];
      rsfd_sfd_set(q, RSFD_SFD_QUAD_SPLIT, 0);
      e[0] = error_at(q, eps[i], pi);
      e[1] = error_at(q, eps[i], pi / 2);
      worst[0] = worst_over_theta1(q, eps[i]);
      rsfd_sfd_set(q, RSFD_SFD_QUAD_SPLIT, 1);
      e[2] = error_at(q, eps[i], pi / 2);
      worst[1] = worst_over_theta1(q, eps[i]);
      printf("| %.2f | %d | %.1e | %.1e | %.1e | %.1e | %.1e |\n", eps[i], orders[k], e[0], e[1],
             e[2], worst[0], worst[1]);
    }
  rsfd_sfd_destroy(q);
  return 0;
}
