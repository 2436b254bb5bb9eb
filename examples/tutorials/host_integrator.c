/* host_integrator — how a host code with its own integrator uses rotorsfd's
 * force models: a disk on a flexible shaft, carried by one ball bearing whose
 * outer ring sits on a squirrel cage with a squeeze film damper, excited by
 * unbalance, integrated with the host's own fixed-step RK4.
 *
 *   host_integrator [REVOLUTIONS]      (default 300; the last third is measured)
 *
 * Prints one JSON object: the disk's steady orbit radius and the damper's
 * largest eccentricity ratio. Stations: 0 disk (15 kg), 1 bearing inner ring
 * (1 kg), 2 bearing outer ring (1 kg); state (x0, y0, x1, y1, x2, y2, then the
 * velocities). Gravity is left out to keep the example short. To drive a
 * whole rsfd_model with a host integrator instead, see host_odeiv2.c. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <rotorsfd/rotorsfd.h>

typedef struct {
  const rsfd_bearing *bearing;
  const rsfd_sfd *sfd;
  double omega, m[3], k_shaft, k_cage, c_disk, unbalance; /* m e of the disk, kg m */
} rotor;

/* dq/dt for q = (positions, velocities); returns an rsfd status. */
static int rhs(const rotor *r, double t, const double *q, double *dq) {
  const double *x = q, *v = q + 6;
  double a[6] = {0}, f[2];
  const double phi = r->omega * t;
  /* shaft spring between disk and inner ring */
  for (int d = 0; d < 2; ++d) {
    double fs = r->k_shaft * (x[2 + d] - x[d]);
    a[d] += fs;
    a[2 + d] -= fs;
  }
  /* disk: damping and unbalance m e w^2 (cos wt, sin wt) */
  a[0] += -r->c_disk * v[0] + r->unbalance * r->omega * r->omega * cos(phi);
  a[1] += -r->c_disk * v[1] + r->unbalance * r->omega * r->omega * sin(phi);
  /* ball bearing: force on the inner ring, the outer ring gets the opposite */
  int rc = rsfd_bearing_force(r->bearing, x[2] - x[4], x[3] - x[5], phi, f);
  if (rc) return rc;
  a[2] += f[0];
  a[3] += f[1];
  a[4] -= f[0];
  a[5] -= f[1];
  /* outer ring: squirrel cage and squeeze film to ground */
  rc = rsfd_sfd_force(r->sfd, x[4], x[5], v[4], v[5], f);
  if (rc) return rc;
  a[4] += f[0] - r->k_cage * x[4];
  a[5] += f[1] - r->k_cage * x[5];
  for (int i = 0; i < 6; ++i) {
    dq[i] = v[i];
    dq[6 + i] = a[i] / r->m[i / 2];
  }
  return RSFD_OK;
}

static int rk4_step(const rotor *r, double t, double h, double *q) {
  double k1[12], k2[12], k3[12], k4[12], tmp[12];
  int rc = rhs(r, t, q, k1);
  for (int i = 0; i < 12 && !rc; ++i) tmp[i] = q[i] + 0.5 * h * k1[i];
  if (!rc) rc = rhs(r, t + 0.5 * h, tmp, k2);
  for (int i = 0; i < 12 && !rc; ++i) tmp[i] = q[i] + 0.5 * h * k2[i];
  if (!rc) rc = rhs(r, t + 0.5 * h, tmp, k3);
  for (int i = 0; i < 12 && !rc; ++i) tmp[i] = q[i] + h * k3[i];
  if (!rc) rc = rhs(r, t + h, tmp, k4);
  for (int i = 0; i < 12 && !rc; ++i) q[i] += h / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  return rc;
}

int main(int argc, char **argv) {
  const int revs = argc > 1 ? atoi(argv[1]) : 300, steps = 256;
  if (revs < 3) {
    fprintf(stderr, "host_integrator: REVOLUTIONS must be at least 3\n");
    return 2;
  }
  rsfd_bearing *b;
  rsfd_sfd *s;
  if (rsfd_bearing_create(&b) || rsfd_sfd_create(&s)) {
    fprintf(stderr, "host_integrator: out of memory\n");
    return 1;
  }
  rotor r = {b, s, 1000.0, {15.0, 1.0, 1.0}, 2.5e7, 3e6, 1500.0, 15.0 * 1e-5};
  double q[12] = {0}, c;
  rsfd_sfd_get(s, RSFD_SFD_CLEARANCE, &c);
  const double h = 2 * 3.14159265358979323846 / r.omega / steps;
  double rmax = 0, rmin = INFINITY, epsmax = 0;
  int rc = RSFD_OK;
  for (long n = 0; n < (long)revs * steps && rc == RSFD_OK; ++n) {
    rc = rk4_step(&r, n * h, h, q);
    if (n >= (long)revs * steps * 2 / 3) { /* the last third: steady state */
      double rd = hypot(q[0], q[1]);
      rmax = fmax(rmax, rd);
      rmin = fmin(rmin, rd);
      epsmax = fmax(epsmax, hypot(q[4], q[5]) / c);
    }
  }
  if (rc != RSFD_OK) {
    fprintf(stderr, "host_integrator: the run stopped: %s\n", rsfd_strerror(rc));
    return 1;
  }
  printf("{\"example\": \"host_integrator\", \"revolutions\": %d, \"steps_per_rev\": %d, "
         "\"disk_orbit_radius_max_m\": %.6e, \"disk_orbit_radius_min_m\": %.6e, "
         "\"damper_max_eccentricity_ratio\": %.4f}\n",
         revs, steps, rmax, rmin, epsmax);
  rsfd_bearing_destroy(b);
  rsfd_sfd_destroy(s);
  return 0;
}
