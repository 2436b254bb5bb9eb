#define _POSIX_C_SOURCE 200112L /* posix_memalign */
/* The right-hand side's inlined kernels (src/rotorsfd/forces/pair_kernels.h,
 * single_kernels.h) against the elements' own kernels: the bearing pair,
 * the damper pair (on and off its hot path), couplings and rubs add into F
 * exactly what the single kernels give, bit for bit, over states in and out
 * of contact. Linked to the static archive, whose hidden symbols stay
 * reachable. */
#include <stdlib.h>

#include "rotorsfd/bearing.h"
#include "rotorsfd/coupling.h"
#include "rotorsfd/rub.h"
#include "rotorsfd/sfd.h"
#include "rotorsfd/status.h"
#include "test_util.h"

#include "forces/pair_kernels.h"
#include "forces/single_kernels.h"

#if RSFD_HAVE_V2
/* a deterministic sequence in [-1, 1) */
static double draw(unsigned *s) {
  *s = *s * 1664525u + 1013904223u;
  return (double)(*s >> 8) / (double)(1u << 23) - 1.0;
}

static void bearing_pair_matches_single(void **state) {
  (void)state;
  rsfd_bearing *b[2];
  for (int l = 0; l < 2; ++l) assert_int_equal(rsfd_bearing_create(&b[l]), RSFD_OK);
  assert_int_equal(rsfd_bearing_set(b[1], RSFD_BEARING_CB, 7e9), RSFD_OK);
  assert_int_equal(rsfd_bearing_set(b[1], RSFD_BEARING_CLEARANCE, 1e-6), RSFD_OK);
  assert_int_equal(rsfd_bearing_set(b[1], RSFD_BEARING_CONTACT_ANGLE, 0.2), RSFD_OK);
  const int n = rsfd_bearing_balls(b[0]);
  rsfd_v2 *tab = NULL;
  assert_int_equal(posix_memalign((void **)&tab, 16, (size_t)(2 * n) * sizeof *tab), 0);
  rsfd_bearing_pair_table(b[0], tab);
  rsfd_bearing_pair p;
  double cb[2], g[2], ca[2];
  for (int l = 0; l < 2; ++l) rsfd_bearing_hot_params(b[l], &cb[l], &g[l], &ca[l]);
  p.cb = rsfd_v2_set(cb[0], cb[1]);
  p.gamma = rsfd_v2_set(g[0], g[1]);
  p.ca = rsfd_v2_set(ca[0], ca[1]);
  p.tab = tab;
  p.n = n;
  p.slot = 0;
  /* bearing 0 between bodies at dofs 0 and 2, bearing 1 from dof 4 to ground */
  p.d0[0] = 0, p.d1[0] = 2, p.d0[1] = 4, p.d1[1] = -1;
  unsigned s = 12345;
  int loaded = 0;
  for (int it = 0; it < 2000; ++it) {
    double q[6], F[6], ref[6];
    for (int d = 0; d < 6; ++d) q[d] = 8e-6 * draw(&s), F[d] = ref[d] = draw(&s);
    const double a = 3 * draw(&s), cc = cos(a), sc = sin(a);
    rsfd_bearing_pair_add(&p, q, cc, sc, F);
    double f[2];
    rsfd_bearing_eval(b[0], q[0] - q[2], q[1] - q[3], cc, sc, f);
    ref[0] += f[0], ref[1] += f[1], ref[2] -= f[0], ref[3] -= f[1];
    loaded += f[0] != 0;
    rsfd_bearing_eval(b[1], q[4], q[5], cc, sc, f);
    ref[4] += f[0], ref[5] += f[1];
    for (int d = 0; d < 6; ++d) assert_true(F[d] == ref[d]);
  }
  assert_true(loaded > 100 && loaded < 2000); /* both in and out of contact */
  free(tab);
  for (int l = 0; l < 2; ++l) rsfd_bearing_destroy(b[l]);
}

static void sfd_pair_matches_single(void **state) {
  (void)state;
  rsfd_sfd *h[2];
  for (int l = 0; l < 2; ++l) assert_int_equal(rsfd_sfd_create(&h[l]), RSFD_OK);
  assert_int_equal(rsfd_sfd_set(h[1], RSFD_SFD_CLEARANCE, 1.2e-4), RSFD_OK);
  assert_int_equal(rsfd_sfd_set(h[1], RSFD_SFD_VISCOSITY, 0.05), RSFD_OK);
  rsfd_sfd_pair p;
  double rc[2], k[2];
  for (int l = 0; l < 2; ++l) {
    p.closed_pi[l] = rsfd_sfd_hot_params(h[l], &rc[l], &k[l]);
    p.h[l] = h[l];
    p.index[l] = l;
  }
  p.rc = rsfd_v2_set(rc[0], rc[1]);
  p.k = rsfd_v2_set(k[0], k[1]);
  p.d0[0] = 0, p.d1[0] = -1, p.d0[1] = 2, p.d1[1] = 4;
  unsigned s = 777;
  int general = 0;
  for (int it = 0; it < 20000; ++it) {
    double q[6], v[6], F[6] = {0}, f0[2], f1[2];
    /* eccentricities up to 0.98 of each clearance (some beyond the hot
     * path's 0.9), a few at rest or centred */
    const double c0 = 8e-5, c1 = 1.2e-4, r0 = 0.98 * c0 * fabs(draw(&s)), a0 = 4 * draw(&s);
    const double r1 = 0.98 * c1 * fabs(draw(&s)), a1 = 4 * draw(&s);
    for (int d = 0; d < 6; ++d) q[d] = 1e-5 * draw(&s), v[d] = 0.02 * draw(&s);
    q[0] = r0 * cos(a0), q[1] = r0 * sin(a0);
    q[2] = q[4] + r1 * cos(a1), q[3] = q[5] + r1 * sin(a1);
    if (it % 97 == 0) v[0] = v[1] = 0;
    if (it % 101 == 0) q[2] = q[4], q[3] = q[5];
    int rc_ = RSFD_OK;
    assert_int_equal(rsfd_sfd_pair_add(&p, q, v, F, &rc_), -1);
    assert_int_equal(rsfd_sfd_force(h[0], q[0], q[1], v[0], v[1], f0), RSFD_OK);
    assert_int_equal(
        rsfd_sfd_force(h[1], q[2] - q[4], q[3] - q[5], v[2] - v[4], v[3] - v[5], f1), RSFD_OK);
    /* F started at +0: 0 + f is f, and 0 - f is -f */
    const double want[6] = {f0[0], f0[1], f1[0], f1[1], -f1[0], -f1[1]};
    for (int d = 0; d < 6; ++d) assert_true(F[d] == want[d]);
    general += r0 >= 0.9 * c0;
  }
  assert_true(general > 100); /* lanes off the hot path were exercised */
  /* touching: the lane's status and which lane */
  double q[6] = {8e-5, 0, 0, 0, 0, 0}, v[6] = {0.01, 0, 0, 0, 0, 0}, F[6] = {0};
  int rc_ = RSFD_OK;
  assert_int_equal(rsfd_sfd_pair_add(&p, q, v, F, &rc_), 0);
  assert_int_equal(rc_, RSFD_ETOUCH);
  for (int l = 0; l < 2; ++l) rsfd_sfd_destroy(h[l]);
}

static void singles_match_their_kernels(void **state) {
  (void)state;
  /* couplings in both kinematics (the sleeve with a phase of its own and an
   * uneven tooth, the projection at the defaults) */
  rsfd_coupling *c[2];
  rsfd_rub *r;
  for (int l = 0; l < 2; ++l) assert_int_equal(rsfd_coupling_create(&c[l]), RSFD_OK);
  assert_int_equal(rsfd_coupling_set(c[0], RSFD_COUPLING_SLEEVE_PHASE, 0.3), RSFD_OK);
  assert_int_equal(rsfd_coupling_set_tooth_stiffness(c[0], 2, 3e5), RSFD_OK);
  assert_int_equal(rsfd_coupling_set(c[1], RSFD_COUPLING_KINEMATICS, RSFD_COUPLING_PROJECTION),
                   RSFD_OK);
  assert_int_equal(rsfd_rub_create(&r), RSFD_OK);
  rsfd_coupling_hot ch[2];
  rsfd_rub_hot rh;
  for (int l = 0; l < 2; ++l) {
    ch[l].k = *rsfd_coupling_kernel_of(c[l]);
    ch[l].d0 = 0, ch[l].d1 = 2;
  }
  ch[1].d1 = -1; /* the second one from hub A to ground */
  rsfd_rub_hot_params(r, rh.p);
  rh.centre[0] = 1e-6, rh.centre[1] = -2e-5;
  rh.d0 = 4, rh.d1 = -1;
  double gap;
  assert_int_equal(rsfd_rub_get(r, RSFD_RUB_GAP, &gap), RSFD_OK);
  unsigned s = 99;
  int contact = 0;
  for (int it = 0; it < 2000; ++it) {
    double q[6], F[6], ref[6], f[2];
    for (int d = 0; d < 6; ++d) q[d] = 1e-4 * draw(&s), F[d] = ref[d] = draw(&s);
    q[4] = rh.centre[0] + 2 * gap * draw(&s), q[5] = rh.centre[1] + 2 * gap * draw(&s);
    const double a = 3 * draw(&s), cr = cos(a), sr = sin(a);
    for (int l = 0; l < 2; ++l) rsfd_coupling_hot_add(&ch[l], q, cr, sr, F);
    rsfd_rub_hot_add(&rh, q, F);
    rsfd_coupling_eval(c[0], q[0] - q[2], q[1] - q[3], cr, sr, f);
    ref[0] += f[0], ref[1] += f[1], ref[2] -= f[0], ref[3] -= f[1];
    rsfd_coupling_eval(c[1], q[0], q[1], cr, sr, f);
    ref[0] += f[0], ref[1] += f[1];
    rsfd_rub_eval(r, q[4] - rh.centre[0], q[5] - rh.centre[1], f);
    ref[4] += f[0], ref[5] += f[1];
    contact += f[0] != 0;
    for (int d = 0; d < 6; ++d) assert_true(F[d] == ref[d]);
  }
  assert_true(contact > 100 && contact < 2000);
  for (int l = 0; l < 2; ++l) rsfd_coupling_destroy(c[l]);
  rsfd_rub_destroy(r);
}
#else
static void no_vectors(void **state) {
  (void)state;
  skip();
}
#endif

int main(void) {
  const struct CMUnitTest tests[] = {
#if RSFD_HAVE_V2
      cmocka_unit_test(bearing_pair_matches_single),
      cmocka_unit_test(sfd_pair_matches_single),
      cmocka_unit_test(singles_match_their_kernels),
#else
      cmocka_unit_test(no_vectors),
#endif
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
