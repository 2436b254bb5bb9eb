/* Every public evaluation of a force element returns finite outputs or a
 * status saying it could not (docs/api-conventions.md, "Status codes and
 * messages"): each parameter at its lower and upper bound with the others
 * at their defaults, and inputs from 0 and denormals to +-DBL_MAX. A failed
 * call leaves its outputs untouched. */
#include <float.h>

#include "rotorsfd/bearing.h"
#include "rotorsfd/coupling.h"
#include "rotorsfd/misalign2x.h"
#include "rotorsfd/rub.h"
#include "rotorsfd/sfd.h"
#include "rotorsfd/status.h"
#include "test_util.h"

#define SENTINEL 12345.0

static const double INPUTS[] = {0,     4.9e-324, -2.2e-308, 1e-300, -1e-5,  3e-5,
                                -1e-3, 1,        1e150,     -1e300, DBL_MAX};
#define NIN (sizeof INPUTS / sizeof INPUTS[0])

/* status, outputs and what was probed: OK with all finite, or a documented
 * failure with the outputs untouched */
static void check(int rc, const double *out, int n, const char *what, int id, double value,
                  const double *in, int nin) {
  char probe[256];
  int len = snprintf(probe, sizeof probe, "%s, param %d = %g, inputs", what, id, value);
  for (int i = 0; i < nin && len < (int)sizeof probe; ++i)
    len += snprintf(probe + len, sizeof probe - (size_t)len, " %g", in[i]);
  if (rc == RSFD_OK) {
    for (int i = 0; i < n; ++i)
      if (!isfinite(out[i])) fail_msg("%s: RSFD_OK with output %d = %g", probe, i, out[i]);
    return;
  }
  if (rc != RSFD_ENONFINITE && rc != RSFD_ETOUCH && rc != RSFD_EINVAL)
    fail_msg("%s: undocumented status %d", probe, rc);
  for (int i = 0; i < n; ++i)
    if (out[i] != SENTINEL) fail_msg("%s: status %d but output %d written", probe, rc, i);
}

static void reset(double *out, int n) {
  for (int i = 0; i < n; ++i) out[i] = SENTINEL;
}

/* One element kind through void pointers: create/clone/set/bounds and the
 * probe of every evaluation call at one parameter setting. */
typedef struct kind {
  const char *name;
  int (*create)(void **h);
  void (*destroy)(void *h);
  int (*set)(void *h, int p, double v);
  int (*bounds)(int p, double *lo, double *hi);
  void (*probe)(const void *h, int id, double value);
} kind;

static void probe_sfd(const void *h, int id, double value) {
  double f[2], in[4];
  for (size_t a = 0; a < NIN; ++a)
    for (size_t b = 0; b < NIN; b += 2)
      for (size_t c = 0; c < NIN; ++c)
        for (size_t d = 1; d < NIN; d += 2) {
          for (int sign = -1; sign <= 1; sign += 2) {
            in[0] = sign * INPUTS[a], in[1] = INPUTS[b], in[2] = sign * INPUTS[c], in[3] = INPUTS[d];
            reset(f, 2);
            check(rsfd_sfd_force(h, in[0], in[1], in[2], in[3], f), f, 2, "rsfd_sfd_force", id,
                  value, in, 4);
          }
        }
  static const double EPS[] = {0, 4.9e-324, 0.5, 0.999999, 1 - DBL_EPSILON / 2};
  for (size_t e = 0; e < sizeof EPS / sizeof EPS[0]; ++e)
    for (size_t t = 0; t < NIN; ++t) {
      double I[3], kc[2];
      in[0] = EPS[e], in[1] = INPUTS[t];
      reset(I, 3);
      check(rsfd_sfd_integrals(h, in[0], in[1], I), I, 3, "rsfd_sfd_integrals", id, value, in, 2);
      reset(kc, 2);
      check(rsfd_sfd_linear_coefficients(h, in[0], in[1], &kc[0], &kc[1]), kc, 2,
            "rsfd_sfd_linear_coefficients", id, value, in, 2);
    }
}

static void probe_bearing(const void *h, int id, double value) {
  double out[6], in[3];
  for (size_t a = 0; a < NIN; ++a)
    for (size_t b = 0; b < NIN; ++b)
      for (size_t c = 0; c < NIN; c += 3)
        for (int sign = -1; sign <= 1; sign += 2) {
          in[0] = sign * INPUTS[a], in[1] = INPUTS[b], in[2] = sign * INPUTS[c];
          reset(out, 2);
          check(rsfd_bearing_force(h, in[0], in[1], in[2], out), out, 2, "rsfd_bearing_force",
                id, value, in, 3);
          reset(out, 6);
          check(rsfd_bearing_force_jacobian(h, in[0], in[1], in[2], out, out + 2), out, 6,
                "rsfd_bearing_force_jacobian", id, value, in, 3);
        }
  reset(out, 1);
  check(rsfd_bearing_get_cage_ratio(h, out), out, 1, "rsfd_bearing_get_cage_ratio", id, value,
        in, 0);
  for (size_t a = 0; a < NIN; ++a)
    for (int sign = -1; sign <= 1; sign += 2) {
      in[0] = sign * INPUTS[a];
      reset(out, 1);
      check(rsfd_bearing_get_vc_frequency(h, in[0], out), out, 1,
            "rsfd_bearing_get_vc_frequency", id, value, in, 1);
    }
}

static void probe_coupling(const void *h, int id, double value) {
  double f[2], in[3];
  for (size_t a = 0; a < NIN; ++a)
    for (size_t b = 0; b < NIN; ++b)
      for (size_t c = 0; c < NIN; c += 3)
        for (int sign = -1; sign <= 1; sign += 2) {
          in[0] = sign * INPUTS[a], in[1] = INPUTS[b], in[2] = sign * INPUTS[c];
          reset(f, 2);
          check(rsfd_coupling_force(h, in[0], in[1], in[2], f), f, 2, "rsfd_coupling_force",
                id, value, in, 3);
        }
  reset(f, 1);
  check(rsfd_coupling_get_deflection_angle(h, f), f, 1, "rsfd_coupling_get_deflection_angle", id,
        value, in, 0);
}

static void probe_rub(const void *h, int id, double value) {
  double f[2], in[2];
  for (size_t a = 0; a < NIN; ++a)
    for (size_t b = 0; b < NIN; ++b)
      for (int sign = -1; sign <= 1; sign += 2) {
        in[0] = sign * INPUTS[a], in[1] = INPUTS[b];
        reset(f, 2);
        check(rsfd_rub_force(h, in[0], in[1], f), f, 2, "rsfd_rub_force", id, value, in, 2);
      }
}

static void probe_misalign2x(const void *h, int id, double value) {
  double f[2], in[2];
  for (size_t a = 0; a < NIN; ++a)
    for (size_t b = 0; b < NIN; ++b)
      for (int sign = -1; sign <= 1; sign += 2) {
        in[0] = sign * INPUTS[a], in[1] = sign * INPUTS[b];
        reset(f, 2);
        check(rsfd_misalign2x_force(h, in[0], in[1], f), f, 2, "rsfd_misalign2x_force", id,
              value, in, 2);
      }
  reset(f, 1);
  check(rsfd_misalign2x_get_radius(h, f), f, 1, "rsfd_misalign2x_get_radius", id, value, in, 0);
}

#define KIND(x, type)                                                                         \
  static int create_##x(void **h) { return rsfd_##x##_create((rsfd_##x **)h); }              \
  static void destroy_##x(void *h) { rsfd_##x##_destroy(h); }                                \
  static int set_##x(void *h, int p, double v) { return rsfd_##x##_set(h, (type)p, v); }    \
  static int bounds_##x(int p, double *lo, double *hi) {                                     \
    return rsfd_##x##_param_bounds((type)p, lo, hi);                                         \
  }
KIND(sfd, rsfd_sfd_param)
KIND(bearing, rsfd_bearing_param)
KIND(coupling, rsfd_coupling_param)
KIND(rub, rsfd_rub_param)
KIND(misalign2x, rsfd_misalign2x_param)
#define KIND_ENTRY(x) {#x, create_##x, destroy_##x, set_##x, bounds_##x, probe_##x}

static const kind KINDS[] = {KIND_ENTRY(sfd), KIND_ENTRY(bearing), KIND_ENTRY(coupling),
                             KIND_ENTRY(rub), KIND_ENTRY(misalign2x)};

/* Parameters are numbered from 1 without gaps (the headers' enums). */
static void probe_kind(const kind *k) {
  void *h;
  assert_int_equal(k->create(&h), RSFD_OK);
  k->probe(h, 0, 0); /* the defaults */
  k->destroy(h);
  double lo, hi;
  int n = 0;
  for (int p = 1; k->bounds(p, &lo, &hi) == RSFD_OK; ++p, ++n)
    for (int side = 0; side < 2; ++side) {
      const double v = side ? hi : lo;
      assert_int_equal(k->create(&h), RSFD_OK);
      if (k->set(h, p, v) != RSFD_OK) fail_msg("%s: param %d = %g (a bound) rejected", k->name, p, v);
      k->probe(h, p, v);
      k->destroy(h);
    }
  assert_true(n > 0);
}

static void finite_or_status(void **state) {
  (void)state;
  for (size_t i = 0; i < sizeof KINDS / sizeof KINDS[0]; ++i) probe_kind(&KINDS[i]);
}

/* The audit's cases, named. */
static void audit_cases(void **state) {
  (void)state;
  double f[2] = {SENTINEL, SENTINEL};
  rsfd_coupling *c;
  assert_int_equal(rsfd_coupling_create(&c), RSFD_OK);
  assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_TOOTH_STIFFNESS, DBL_MIN), RSFD_OK);
  assert_int_equal(rsfd_coupling_force(c, 0, 0, 0, f), RSFD_ENONFINITE);
  assert_true(f[0] == SENTINEL && f[1] == SENTINEL);
  /* the deflection angle of eq. 6 is T / (L (R + L) DBL_MIN) = inf there */
  assert_int_equal(rsfd_coupling_get_deflection_angle(c, f), RSFD_ENONFINITE);
  assert_true(f[0] == SENTINEL);
  assert_int_equal(rsfd_coupling_get_deflection_angle(c, NULL), RSFD_EINVAL);
  assert_int_equal(rsfd_coupling_get_deflection_angle(NULL, f), RSFD_EINVAL);
  assert_true(f[0] == SENTINEL);
  /* at the defaults, the value the bare-double call gave: T / (L (R + L) z K) */
  assert_int_equal(rsfd_coupling_set(c, RSFD_COUPLING_TOOTH_STIFFNESS, 1e5), RSFD_OK);
  double phi = SENTINEL;
  assert_int_equal(rsfd_coupling_get_deflection_angle(c, &phi), RSFD_OK);
  assert_true(phi == 1000 / (3.07e-3 * (6.95e-2 + 3.07e-3) * (14 * 1e5)));
  rsfd_coupling_destroy(c);

  rsfd_bearing *b;
  assert_int_equal(rsfd_bearing_create(&b), RSFD_OK);
  assert_int_equal(rsfd_bearing_force(b, 1e300, 0, 0, f), RSFD_ENONFINITE);
  assert_true(f[0] == SENTINEL && f[1] == SENTINEL);
  /* a non-finite speed, and a finite one whose VC frequency overflows */
  assert_int_equal(rsfd_bearing_get_vc_frequency(b, INFINITY, f), RSFD_ENONFINITE);
  assert_int_equal(rsfd_bearing_get_vc_frequency(b, NAN, f), RSFD_ENONFINITE);
  assert_int_equal(rsfd_bearing_get_vc_frequency(b, DBL_MAX, f), RSFD_ENONFINITE);
  assert_true(f[0] == SENTINEL);
  rsfd_bearing_destroy(b);

  rsfd_sfd *s;
  assert_int_equal(rsfd_sfd_create(&s), RSFD_OK);
  assert_int_equal(rsfd_sfd_set(s, RSFD_SFD_VISCOSITY, 1e308), RSFD_OK);
  assert_int_equal(rsfd_sfd_force(s, 1e-5, 2e-5, 1, -1, f), RSFD_ENONFINITE);
  assert_true(f[0] == SENTINEL && f[1] == SENTINEL);
  rsfd_sfd_destroy(s);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(audit_cases),
      cmocka_unit_test(finite_or_status),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
