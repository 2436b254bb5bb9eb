/* Gear coupling misalignment (eqs. 5–12) against tooth sums written out here,
 * their closed forms and values derived by hand, in both kinematics: the
 * floating sleeve (docs/model.md rev 3, the default) and the projection
 * (rev 2). Linked to the static archive for the kernel's internals. */
#include "rotorsfd/coupling.h"
#include "rotorsfd/status.h"
#include "test_util.h"

#include "forces/kernels.h"

#define Z 14
#define KL 1e5
#define LI 3.07e-3
#define RR 6.95e-2
#define TQ 1000.0

/* Eqs. 9–12 tooth by tooth, for tooth stiffnesses k[0..z): the force on hub A
 * for the hubs' offset (x, y), e0, the shaft angle and the kinematics (sleeve:
 * the misalignment vector is (d . n) n, n at shaft angle + beta0). */
static void tooth_sum(int z, const double *k, double x, double y, double e0x, double e0y,
                      double ang, int sleeve, double beta0, double f[2]) {
  double sumk = 0;
  for (int i = 0; i < z; ++i) sumk += k[i];
  const double phi = TQ / (LI * (RR + LI) * sumk); /* eq. 6 */
  double mx = x + e0x, my = y + e0y;
  if (sleeve) {
    const double nx = cos(ang + beta0), ny = sin(ang + beta0), p = mx * nx + my * ny;
    mx = p * nx;
    my = p * ny;
  }
  double fx = 0, fy = 0;
  for (int i = 0; i < z; ++i) {
    const double th = 2 * TEST_PI * i / z + ang;
    const double fl = (phi * LI + mx * cos(th) + my * sin(th)) * k[i]; /* eq. 10 */
    fx += fl * cos(th);
    fy += fl * sin(th);
  }
  f[0] = -fx;
  f[1] = -fy;
}

static int setup(void **state) {
  rsfd_coupling *c;
  assert_int_equal(rsfd_coupling_create(&c), RSFD_OK);
  *state = c;
  return 0;
}
static int teardown(void **state) {
  rsfd_coupling_destroy(*state);
  return 0;
}

/* Projection (rev 2), identical teeth: sum cos^2 = sum sin^2 = z/2,
 * sum cos sin = sum cos = sum sin = 0 for z >= 3, so F = (z/2) KL (x + e0x,
 * y + e0y) at every angle. */
static void projection_uniform_teeth_analytic_sum(void **state) {
  rsfd_coupling *c = *state;
  assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_KINEMATICS, RSFD_COUPLING_PROJECTION),
                   RSFD_OK);
  const int zs[] = {3, 5, 14, 31};
  for (int k = 0; k < 4; ++k) {
    assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_TEETH, zs[k]), RSFD_OK);
    for (double ang = 0; ang < 20; ang += 0.77) {
      double x = 2e-5 * sin(ang), y = -1e-5, f[2];
      assert_int_equal(rsfd_coupling_force(c, x, y, ang, f), RSFD_OK);
      double kz = 0.5 * zs[k] * 1e5;
      assert_close(f[0], -kz * x, 1e-11, kz * 3e-4);
      assert_close(f[1], -kz * (y + 3e-4), 1e-11, 0);
    }
  }
}

/* Sleeve (rev 3), identical teeth: the closed form F = (z/2) KL (d . n) n
 * (on hub A: its negative) against the 14-tooth sum, both to round-off, and
 * the library against both, at many angles and hub offsets. */
static void sleeve_closed_form_against_tooth_sum(void **state) {
  rsfd_coupling *c = *state;
  double k[Z];
  for (int i = 0; i < Z; ++i) k[i] = KL;
  const double beta0 = TEST_PI / 2, scale = 0.5 * Z * KL * 3e-4; /* 210 N */
  for (double ang = -7; ang < 20; ang += 0.37) {
    const double x = 4e-5 * sin(3 * ang), y = -2e-5 * cos(ang);
    const double dx = x, dy = y + 3e-4, nx = cos(ang + beta0), ny = sin(ang + beta0);
    const double p = dx * nx + dy * ny;
    const double closed[2] = {-0.5 * Z * KL * p * nx, -0.5 * Z * KL * p * ny};
    double sum[2], f[2];
    tooth_sum(Z, k, x, y, 0, 3e-4, ang, 1, beta0, sum);
    assert_int_equal(rsfd_coupling_force(c, x, y, ang, f), RSFD_OK);
    for (int j = 0; j < 2; ++j) {
      assert_close(sum[j], closed[j], 1e-13, scale);
      assert_close(f[j], closed[j], 1e-13, scale);
    }
  }
}

/* d = e0 (hubs aligned), identical teeth: by hand, with n at angle
 * theta + beta0 and e0 = |e0| (cos beta0, sin beta0), d . n = |e0| cos theta
 * and F = (z/2) KL |e0| cos theta n = (z/4) KL |e0| [(cos beta0, sin beta0)
 * + (cos(2 theta + beta0), sin(2 theta + beta0))]: a static force along e0
 * and a forward 2X force, each (z/4) KL |e0| = 14/4 * 1e5 * 3e-4 = 105 N.
 * Checked as Fourier coefficients of the force on hub A over a revolution
 * (64 angles, exact for these trigonometric polynomials): the mean is
 * -105 (cos beta0, sin beta0), the forward 2X coefficient of fx + i fy is
 * -105 e^(i beta0), the backward one and 1X are zero. For e0 = (0, 3e-4)
 * (the default, beta0 = pi/2) and for a tilted e0 following it. */
static void sleeve_static_and_2x_parts_by_hand(void **state) {
  rsfd_coupling *c = *state;
  const double e0s[2][2] = {{0, 3e-4}, {3e-4 * cos(0.7), 3e-4 * sin(0.7)}};
  for (int e = 0; e < 2; ++e) {
    assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_OFFSET_X, e0s[e][0]), RSFD_OK);
    assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_OFFSET_Y, e0s[e][1]), RSFD_OK);
    const double beta0 = e ? 0.7 : TEST_PI / 2, a = 105.0;
    double b0;
    assert_int_equal(rsfd_coupling_get(c, RSFD_COUPLING_SLEEVE_PHASE, &b0), RSFD_OK);
    assert_close(b0, beta0, 1e-15, 1);
    const int n = 64;
    double m[2] = {0, 0}, fw[2] = {0, 0}, bw[2] = {0, 0}, x1[2] = {0, 0};
    for (int i = 0; i < n; ++i) {
      const double th = 2 * TEST_PI * i / n;
      double f[2];
      assert_int_equal(rsfd_coupling_force(c, 0, 0, th, f), RSFD_OK);
      m[0] += f[0] / n, m[1] += f[1] / n;
      /* (fx + i fy) e^(-/+ i 2 theta) and e^(-i theta) */
      const double c2 = cos(2 * th), s2 = sin(2 * th), c1 = cos(th), s1 = sin(th);
      fw[0] += (f[0] * c2 + f[1] * s2) / n, fw[1] += (f[1] * c2 - f[0] * s2) / n;
      bw[0] += (f[0] * c2 - f[1] * s2) / n, bw[1] += (f[1] * c2 + f[0] * s2) / n;
      x1[0] += (f[0] * c1 + f[1] * s1) / n, x1[1] += (f[1] * c1 - f[0] * s1) / n;
    }
    assert_close(m[0], -a * cos(beta0), 1e-13, a);
    assert_close(m[1], -a * sin(beta0), 1e-13, a);
    assert_close(fw[0], -a * cos(beta0), 1e-13, a);
    assert_close(fw[1], -a * sin(beta0), 1e-13, a);
    for (int j = 0; j < 2; ++j) {
      assert_true(fabs(bw[j]) < 1e-12 * a);
      assert_true(fabs(x1[j]) < 1e-12 * a);
    }
  }
}

/* The projection's force is rev 2's to the bit: the same operations on the
 * kernel's own moments as rev 2's rsfd_coupling_eval (written out here), so
 * that simulations under RSFD_COUPLING_PROJECTION reproduce rev 2's results
 * exactly. With one stiffer tooth, so that every moment is non-trivial. */
static void projection_is_rev2_bit_for_bit(void **state) {
  rsfd_coupling *c = *state;
  assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_KINEMATICS, RSFD_COUPLING_PROJECTION),
                   RSFD_OK);
  assert_int_equal(rsfd_coupling_set_tooth_stiffness(c, 5, 2.5e5), RSFD_OK);
  const rsfd_coupling_kernel *k = rsfd_coupling_kernel_of(c);
  for (double ang = -3; ang < 9; ang += 0.29) {
    const double x = 3e-5 * cos(5 * ang), y = 1e-5 * sin(ang), cr = cos(ang), sr = sin(ang);
    const double mx = x + 0.0, my = y + 3e-4;
    const double u = mx * cr + my * sr, w = my * cr - mx * sr;
    const double fu = k->tb_c + k->s_cc * u + k->s_cs * w;
    const double fw = k->tb_s + k->s_cs * u + k->s_ss * w;
    double f[2];
    rsfd_coupling_eval(c, x, y, cr, sr, f);
    assert_true(f[0] == -(cr * fu - sr * fw));
    assert_true(f[1] == -(sr * fu + cr * fw));
  }
}

/* Setting every tooth one by one to the uniform value changes nothing; one
 * stiffer tooth adds exactly its own extra term, with phi recomputed. */
static void per_tooth_stiffness(void **state) {
  rsfd_coupling *c = *state;
  assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_KINEMATICS, RSFD_COUPLING_PROJECTION),
                   RSFD_OK);
  const double ang = 0.4, x = 1e-5, y = 2e-5;
  double f0[2], f1[2];
  rsfd_coupling_force(c, x, y, ang, f0);
  for (int i = 0; i < 14; ++i)
    assert_int_equal(rsfd_coupling_set_tooth_stiffness(c, i, 1e5), RSFD_OK);
  rsfd_coupling_force(c, x, y, ang, f1);
  assert_true(f0[0] == f1[0] && f0[1] == f1[1]);

  assert_int_equal(rsfd_coupling_set_tooth_stiffness(c, 3, 3e5), RSFD_OK);
  rsfd_coupling_force(c, x, y, ang, f1);
  /* hand sum: sum_i (phi L + mx cos + my sin) K_i (cos, sin) with
   * K_i = 1e5 + 2e5 [i == 3] and phi = T / (L (R + L) sum K_i) */
  const double L = 3.07e-3, R = 6.95e-2, T = 1000, mx = x, my = y + 3e-4;
  const double sumk = 13 * 1e5 + 3e5, phi = T / (L * (R + L) * sumk);
  double got = 0;
  assert_int_equal(rsfd_coupling_get_deflection_angle(c, &got), RSFD_OK);
  assert_close(got, phi, 1e-14, 0);
  double ex = 0, ey = 0;
  for (int i = 0; i < 14; ++i) {
    double th = 2 * TEST_PI * i / 14 + ang, k = i == 3 ? 3e5 : 1e5;
    double fl = (phi * L + mx * cos(th) + my * sin(th)) * k;
    ex += fl * cos(th);
    ey += fl * sin(th);
  }
  assert_close(f1[0], -ex, 1e-11, fabs(ey));
  assert_close(f1[1], -ey, 1e-11, 0);
  double mean;
  rsfd_coupling_get(c, RSFD_COUPLING_TOOTH_STIFFNESS, &mean);
  assert_close(mean, sumk / 14, 1e-15, 0);
  /* an uneven coupling transmits the torque into a lateral force */
  assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_OFFSET_Y, 0), RSFD_OK);
  rsfd_coupling_force(c, 0, 0, ang, f1);
  assert_true(hypot(f1[0], f1[1]) > 1.0);
}

/* Uneven teeth in both kinematics: the library against the tooth sum, the
 * torque's share included (it no longer cancels), with the sleeve phase
 * following e0 and set apart from it. */
static void uneven_teeth_both_kinematics(void **state) {
  rsfd_coupling *c = *state;
  double k[Z];
  for (int i = 0; i < Z; ++i) {
    k[i] = KL * (1 + 0.6 * sin(1.3 * i) * (i % 3 == 0));
    assert_int_equal(rsfd_coupling_set_tooth_stiffness(c, i, k[i]), RSFD_OK);
  }
  for (int kin = 0; kin < 2; ++kin)
    for (int ph = 0; ph < 2; ++ph) {
      assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_KINEMATICS, kin), RSFD_OK);
      double beta0 = TEST_PI / 2;
      if (ph) {
        beta0 = -2.1;
        assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_SLEEVE_PHASE, beta0), RSFD_OK);
      } else {
        assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_SLEEVE_PHASE_FROM_OFFSET, 1), RSFD_OK);
      }
      for (double ang = -4; ang < 11; ang += 0.53) {
        const double x = 5e-5 * cos(2 * ang), y = 3e-5 * sin(0.5 * ang);
        double want[2], f[2];
        tooth_sum(Z, k, x, y, 0, 3e-4, ang, kin == RSFD_COUPLING_SLEEVE, beta0, want);
        assert_int_equal(rsfd_coupling_force(c, x, y, ang, f), RSFD_OK);
        const double scale = hypot(want[0], want[1]);
        assert_true(scale > 1);
        for (int j = 0; j < 2; ++j) assert_close(f[j], want[j], 1e-12, scale);
      }
    }
}

/* For identical teeth the torque term sums to zero: aligned, no force, in
 * both kinematics. */
static void torque_cancels_for_uniform_teeth(void **state) {
  rsfd_coupling *c = *state;
  assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_OFFSET_Y, 0), RSFD_OK);
  double f[2];
  double phi = 0;
  assert_int_equal(rsfd_coupling_get_deflection_angle(c, &phi), RSFD_OK);
  const double scale = phi * 3.07e-3 * 1e5;
  for (int kin = 0; kin < 2; ++kin) {
    assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_KINEMATICS, kin), RSFD_OK);
    for (double ang = 0; ang < 7; ang += 0.5) {
      rsfd_coupling_force(c, 0, 0, ang, f);
      assert_true(fabs(f[0]) < 1e-12 * scale && fabs(f[1]) < 1e-12 * scale);
    }
  }
}

/* The sleeve phase: it follows e0 until set, a set phase is kept when e0
 * changes, and following can be switched back on; clones carry it. */
static void sleeve_phase_follows_offset_until_set(void **state) {
  rsfd_coupling *c = *state;
  double v;
  assert_int_equal(rsfd_coupling_get(c, RSFD_COUPLING_KINEMATICS, &v), RSFD_OK);
  assert_true(v == RSFD_COUPLING_SLEEVE);
  assert_int_equal(rsfd_coupling_get(c, RSFD_COUPLING_SLEEVE_PHASE_FROM_OFFSET, &v), RSFD_OK);
  assert_true(v == 1);
  assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_OFFSET_X, -3e-4), RSFD_OK);
  assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_OFFSET_Y, 0), RSFD_OK);
  assert_int_equal(rsfd_coupling_get(c, RSFD_COUPLING_SLEEVE_PHASE, &v), RSFD_OK);
  assert_close(v, TEST_PI, 1e-15, 1);
  assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_SLEEVE_PHASE, 0.25), RSFD_OK);
  assert_int_equal(rsfd_coupling_get(c, RSFD_COUPLING_SLEEVE_PHASE_FROM_OFFSET, &v), RSFD_OK);
  assert_true(v == 0);
  assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_OFFSET_Y, 1e-4), RSFD_OK);
  assert_int_equal(rsfd_coupling_get(c, RSFD_COUPLING_SLEEVE_PHASE, &v), RSFD_OK);
  assert_true(v == 0.25);
  rsfd_coupling *d;
  assert_int_equal(rsfd_coupling_clone(c, &d), RSFD_OK);
  double f0[2], f1[2];
  rsfd_coupling_force(c, 1e-5, 2e-5, 0.3, f0);
  rsfd_coupling_force(d, 1e-5, 2e-5, 0.3, f1);
  assert_true(f0[0] == f1[0] && f0[1] == f1[1]);
  rsfd_coupling_destroy(d);
  /* following again: the direction of e0 = (-3e-4, 1e-4) */
  assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_SLEEVE_PHASE_FROM_OFFSET, 1), RSFD_OK);
  assert_int_equal(rsfd_coupling_get(c, RSFD_COUPLING_SLEEVE_PHASE, &v), RSFD_OK);
  assert_close(v, atan2(1e-4, -3e-4), 1e-15, 1);
  /* switching it off keeps the phase in use */
  assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_SLEEVE_PHASE_FROM_OFFSET, 0), RSFD_OK);
  assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_OFFSET_X, 2e-4), RSFD_OK);
  assert_int_equal(rsfd_coupling_get(c, RSFD_COUPLING_SLEEVE_PHASE, &v), RSFD_OK);
  assert_close(v, atan2(1e-4, -3e-4), 1e-15, 1);
  /* beta0 matters only modulo pi: n and -n give the same (d . n) n */
  assert_int_equal(rsfd_coupling_force(c, 1e-5, 2e-5, 0.3, f0), RSFD_OK);
  assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_SLEEVE_PHASE, v + TEST_PI), RSFD_OK);
  assert_int_equal(rsfd_coupling_force(c, 1e-5, 2e-5, 0.3, f1), RSFD_OK);
  assert_close(f1[0], f0[0], 1e-12, hypot(f0[0], f0[1]));
  assert_close(f1[1], f0[1], 1e-12, hypot(f0[0], f0[1]));
}

static void bad_parameters_rejected(void **state) {
  rsfd_coupling *c = *state;
  assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_TEETH, 0), RSFD_EINVAL);
  assert_contains(rsfd_coupling_errmsg(c), "RSFD_COUPLING_TEETH");
  assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_TOOTH_STIFFNESS, -1), RSFD_EINVAL);
  assert_contains(rsfd_coupling_errmsg(c), "RSFD_COUPLING_TOOTH_STIFFNESS");
  assert_int_equal(rsfd_coupling_set_tooth_stiffness(c, 14, 1e5), RSFD_ERANGE);
  assert_contains(rsfd_coupling_errmsg(c), "tooth 14");
  assert_int_equal(rsfd_coupling_set_tooth_stiffness(c, 2, NAN), RSFD_EINVAL);
  assert_contains(rsfd_coupling_errmsg(c), "RSFD_COUPLING_TOOTH_STIFFNESS");
  assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_ARM, 0), RSFD_EINVAL);
  assert_contains(rsfd_coupling_errmsg(c), "RSFD_COUPLING_ARM");
  assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_TORQUE, INFINITY), RSFD_EINVAL);
  assert_contains(rsfd_coupling_errmsg(c), "RSFD_COUPLING_TORQUE (torque T (N m)) = inf, must be finite");
  assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_TORQUE, -INFINITY), RSFD_EINVAL);
  assert_contains(rsfd_coupling_errmsg(c), "= -inf, must be finite");
  assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_KINEMATICS, 2), RSFD_EINVAL);
  assert_contains(rsfd_coupling_errmsg(c), "RSFD_COUPLING_KINEMATICS");
  assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_KINEMATICS, 0.5), RSFD_EINVAL);
  assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_SLEEVE_PHASE, NAN), RSFD_EINVAL);
  assert_contains(rsfd_coupling_errmsg(c), "RSFD_COUPLING_SLEEVE_PHASE");
  assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_SLEEVE_PHASE_FROM_OFFSET, 2), RSFD_EINVAL);
  assert_contains(rsfd_coupling_errmsg(c), "RSFD_COUPLING_SLEEVE_PHASE_FROM_OFFSET");
  {
    double v;
    assert_int_equal(rsfd_coupling_get(c, RSFD_COUPLING_SLEEVE_PHASE_FROM_OFFSET, &v), RSFD_OK);
    assert_true(v == 1); /* the rejected values changed nothing */
    assert_int_equal(rsfd_coupling_get(c, RSFD_COUPLING_KINEMATICS, &v), RSFD_OK);
    assert_true(v == RSFD_COUPLING_SLEEVE);
  }
  double k, z;
  assert_int_equal(rsfd_coupling_get_tooth_stiffness(c, 2, &k), RSFD_OK);
  assert_true(k == 1e5);
  rsfd_coupling_get(c, RSFD_COUPLING_TEETH, &z);
  assert_true(z == 14);
  /* a new tooth count resets the teeth to the uniform stiffness */
  rsfd_coupling_set_tooth_stiffness(c, 0, 7e5);
  assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_TEETH, 20), RSFD_OK);
  assert_int_equal(rsfd_coupling_get_tooth_stiffness(c, 0, &k), RSFD_OK);
  assert_true(k == 1e5);
  rsfd_coupling *d;
  assert_int_equal(rsfd_coupling_clone(c, &d), RSFD_OK);
  rsfd_coupling_set_tooth_stiffness(d, 0, 2e5);
  rsfd_coupling_get_tooth_stiffness(c, 0, &k);
  assert_true(k == 1e5);
  rsfd_coupling_destroy(d);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test_setup_teardown(projection_uniform_teeth_analytic_sum, setup, teardown),
      cmocka_unit_test_setup_teardown(sleeve_closed_form_against_tooth_sum, setup, teardown),
      cmocka_unit_test_setup_teardown(sleeve_static_and_2x_parts_by_hand, setup, teardown),
      cmocka_unit_test_setup_teardown(projection_is_rev2_bit_for_bit, setup, teardown),
      cmocka_unit_test_setup_teardown(per_tooth_stiffness, setup, teardown),
      cmocka_unit_test_setup_teardown(uneven_teeth_both_kinematics, setup, teardown),
      cmocka_unit_test_setup_teardown(torque_cancels_for_uniform_teeth, setup, teardown),
      cmocka_unit_test_setup_teardown(sleeve_phase_follows_offset_until_set, setup, teardown),
      cmocka_unit_test_setup_teardown(bad_parameters_rejected, setup, teardown),
  };
  return cmocka_run_group_tests_name("coupling", tests, NULL, NULL);
}
