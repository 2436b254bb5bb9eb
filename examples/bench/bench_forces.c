/* bench_forces — cost of one evaluation of each force model, in ns, as JSON.
 *
 *   bench_forces [SECONDS_PER_MODEL]     (default 0.2)
 *
 * Each model is evaluated on a stream of varying inputs (a slowly drifting
 * whirl orbit) so that branches and caches behave as in a simulation; the
 * figure is the median of 5 timed batches. Compare figures within one run:
 * the machine is shared and noisy. */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include <rotorsfd/rotorsfd.h>

#include "bench_util.h"

typedef double (*kernel)(void *h, long n);
static volatile double sink;

static double k_bearing(void *h, long n) {
  double f[2], acc = 0;
  for (long i = 0; i < n; ++i) {
    double a = 1e-3 * i;
    rsfd_bearing_force(h, 8e-6 * cos(a), 8e-6 * sin(a) - 2e-6, 0.4 * a, f);
    acc += f[0];
  }
  return acc;
}
static double k_sfd(void *h, long n) {
  double f[2], acc = 0;
  for (long i = 0; i < n; ++i) {
    double a = 1e-3 * i, r = 2e-5 * (1 + 0.3 * sin(7e-4 * i));
    rsfd_sfd_force(h, r * cos(a), r * sin(a), -1000 * r * sin(a), 1000 * r * cos(a), f);
    acc += f[0];
  }
  return acc;
}
static double k_coupling(void *h, long n) {
  double f[2], acc = 0;
  for (long i = 0; i < n; ++i) {
    double a = 1e-3 * i;
    rsfd_coupling_force(h, 1e-6 * cos(a), 1e-6 * sin(a), a, f);
    acc += f[0];
  }
  return acc;
}
static double k_misalign2x(void *h, long n) {
  double f[2], acc = 0;
  for (long i = 0; i < n; ++i) {
    rsfd_misalign2x_force(h, 1e-3 * i, 1000.0, f);
    acc += f[0];
  }
  return acc;
}
static double k_rub(void *h, long n) {
  double f[2], acc = 0;
  for (long i = 0; i < n; ++i) {
    double a = 1e-3 * i;
    rsfd_rub_force(h, 1.2e-5 * cos(a), 1.2e-5 * sin(a), f);
    acc += f[0];
  }
  return acc;
}
/* the input generation alone, subtracted from every figure */
static double k_baseline(void *h, long n) {
  (void)h;
  double acc = 0;
  for (long i = 0; i < n; ++i) {
    double a = 1e-3 * i;
    acc += 8e-6 * cos(a) + 8e-6 * sin(a);
  }
  return acc;
}

static double time_ns(kernel k, void *h, double seconds) {
  long n = 1000;
  for (;;) { /* calibrate a batch to about a fifth of the budget */
    double t0 = bench_now();
    sink = k(h, n);
    if (bench_now() - t0 > seconds / 5 || n > (1L << 30)) break;
    n *= 2;
  }
  double t[5];
  for (int r = 0; r < 5; ++r) {
    double t0 = bench_now();
    sink = k(h, n);
    t[r] = (bench_now() - t0) / n * 1e9;
  }
  qsort(t, 5, sizeof *t, bench_cmp_double);
  return t[2];
}

int main(int argc, char **argv) {
  double sec = argc > 1 ? atof(argv[1]) : 0.2;
  if (!(sec > 0)) {
    fprintf(stderr, "bench_forces: SECONDS_PER_MODEL must be positive\n");
    return 2;
  }
  rsfd_bearing *b;
  rsfd_sfd *s_cf, *s_gl16, *s_gl64;
  rsfd_coupling *c;
  rsfd_misalign2x *m;
  rsfd_rub *r;
  if (rsfd_bearing_create(&b) || rsfd_sfd_create(&s_cf) || rsfd_sfd_create(&s_gl16) ||
      rsfd_sfd_create(&s_gl64) || rsfd_coupling_create(&c) || rsfd_misalign2x_create(&m) ||
      rsfd_rub_create(&r)) {
    fprintf(stderr, "bench_forces: out of memory\n");
    return 1;
  }
  rsfd_sfd_set(s_gl16, RSFD_SFD_METHOD, RSFD_SFD_GAUSS_LEGENDRE);
  rsfd_sfd_set(s_gl64, RSFD_SFD_METHOD, RSFD_SFD_GAUSS_LEGENDRE);
  rsfd_sfd_set(s_gl64, RSFD_SFD_QUAD_ORDER, 64);

  double base = time_ns(k_baseline, NULL, sec);
  struct {
    const char *name;
    kernel k;
    void *h;
  } runs[] = {
      {"bearing_7_balls", k_bearing, b},
      {"sfd_closed_form", k_sfd, s_cf},
      {"sfd_gauss_legendre_16_split", k_sfd, s_gl16},
      {"sfd_gauss_legendre_64_split", k_sfd, s_gl64},
      {"coupling_14_teeth", k_coupling, c},
      {"misalign2x", k_misalign2x, m},
      {"rub", k_rub, r},
  };
  printf("{\n  \"benchmark\": \"force evaluation\",\n  \"unit\": \"ns per call\",\n");
  printf("  \"rotorsfd_version\": \"%s\",\n  \"input_generation_ns\": %.2f,\n  \"ns\": {\n",
         rsfd_version_string(), base);
  const size_t nr = sizeof runs / sizeof *runs;
  for (size_t i = 0; i < nr; ++i)
    printf("    \"%s\": %.2f%s\n", runs[i].name, time_ns(runs[i].k, runs[i].h, sec) - base,
           i + 1 < nr ? "," : "");
  printf("  }\n}\n");
  rsfd_bearing_destroy(b);
  rsfd_sfd_destroy(s_cf);
  rsfd_sfd_destroy(s_gl16);
  rsfd_sfd_destroy(s_gl64);
  rsfd_coupling_destroy(c);
  rsfd_misalign2x_destroy(m);
  rsfd_rub_destroy(r);
  return 0;
}
