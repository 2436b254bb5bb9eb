/* forces — evaluate each of rotorsfd's force models once, the way a host
 * code with its own integrator would, at the reference model's defaults.
 *
 *   forces            print one line per model
 */
#include <stdio.h>

#include <rotorsfd/rotorsfd.h>

#define CHECK(call)                                                          \
  do {                                                                       \
    int rc_ = (call);                                                        \
    if (rc_ != RSFD_OK) {                                                    \
      fprintf(stderr, "forces: %s failed: %s\n", #call, rsfd_strerror(rc_)); \
      return 1;                                                              \
    }                                                                        \
  } while (0)

int main(void) {
  const double omega = 1000.0, t = 1.234e-3, phi = omega * t;
  double f[2];
  printf("rotorsfd %s — forces at the reference defaults, omega = %g rad/s, t = %g s\n",
         rsfd_version_string(), omega, t);

  rsfd_bearing *b;
  CHECK(rsfd_bearing_create(&b));
  CHECK(rsfd_bearing_force(b, 1.2e-5, -0.4e-5, phi, f));
  double vc;
  CHECK(rsfd_bearing_get_vc_frequency(b, omega, &vc));
  printf("ball bearing (eq. 15)     x=1.2e-5 y=-4e-6 m          -> F on inner ring = (%.6g, %.6g) N, "
         "VC frequency %.6g rad/s\n", f[0], f[1], vc);
  rsfd_bearing_destroy(b);

  rsfd_sfd *s;
  CHECK(rsfd_sfd_create(&s));
  CHECK(rsfd_sfd_force(s, 2e-5, 1e-5, -0.01, 0.02, f));
  double k, c;
  CHECK(rsfd_sfd_linear_coefficients(s, 0.2, omega, &k, &c));
  printf("squeeze film (eqs. 13-14) x=2e-5 y=1e-5 m, v=(-0.01,0.02) m/s -> F on journal = (%.6g, %.6g) N; "
         "circular orbit eps=0.2: k = %.6g N/m, c = %.6g N s/m\n", f[0], f[1], k, c);
  rsfd_sfd_destroy(s);

  rsfd_coupling *g;
  CHECK(rsfd_coupling_create(&g));
  CHECK(rsfd_coupling_force(g, 1e-6, -2e-6, phi, f));
  printf("gear coupling (eqs. 5-12) x=1e-6 y=-2e-6 m (+ e0)     -> F on hub A = (%.6g, %.6g) N\n",
         f[0], f[1]);
  rsfd_coupling_destroy(g);

  rsfd_misalign2x *m;
  CHECK(rsfd_misalign2x_create(&m));
  CHECK(rsfd_misalign2x_force(m, phi, omega, f));
  double de;
  CHECK(rsfd_misalign2x_get_radius(m, &de));
  printf("kinematic 2X misalignment  dE=%.3g m                  -> F on hub = (%.6g, %.6g) N\n",
         de, f[0], f[1]);
  rsfd_misalign2x_destroy(m);

  rsfd_rub *r;
  CHECK(rsfd_rub_create(&r));
  CHECK(rsfd_rub_force(r, 1.1e-5, 0.3e-5, f));
  printf("rub-impact (eqs. 3-4)     x=1.1e-5 y=3e-6 m           -> F on rotor = (%.6g, %.6g) N\n",
         f[0], f[1]);
  rsfd_rub_destroy(r);
  return 0;
}
