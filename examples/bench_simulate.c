/* Benchmark: the reference simulation (MODEL.md: 200 + 200 revolutions of
 * 256 RK4 steps, all faults on) and its cost per right-hand-side
 * evaluation, printed as JSON. Each figure is the median of REPEATS runs in
 * this process (the machine is shared and noisy; compare figures within one
 * run). Variants show what the defaults buy: the paper's Gauss–Legendre
 * damper integrals instead of the closed form, and adaptive integrators.
 *   bench_simulate [REPEATS]   (default 7) */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "rotorsfd/rotorsfd.h"

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int cmp(const void *a, const void *b) {
  const double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

typedef struct variant {
  const char *name;
  rsfd_fault_state state;
  int integrator;
  int gauss_legendre; /* 0: closed form; else the number of points (unsplit, the paper's way) */
} variant;

/* median seconds of `repeats` runs; *rhs the evaluations of one run */
static int measure(const variant *v, int repeats, double *median, double *best, double *rhs) {
  rsfd_model *m;
  rsfd_sim *s;
  if (rsfd_reference_create(&m, v->state, NULL) != RSFD_OK) return 1;
  for (int e = 0; v->gauss_legendre && e < rsfd_model_element_count(m); ++e) {
    rsfd_sfd *d = rsfd_model_sfd(m, e);
    if (!d) continue;
    rsfd_sfd_set(d, RSFD_SFD_METHOD, RSFD_SFD_GAUSS_LEGENDRE);
    rsfd_sfd_set(d, RSFD_SFD_QUAD_ORDER, v->gauss_legendre);
    rsfd_sfd_set(d, RSFD_SFD_QUAD_SPLIT, 0);
  }
  int rc = rsfd_sim_create(&s, m);
  rsfd_model_destroy(m);
  if (rc != RSFD_OK) return 1;
  rsfd_sim_set(s, RSFD_SIM_INTEGRATOR, v->integrator);
  double *t = malloc((size_t)repeats * sizeof *t);
  if (!t) {
    rsfd_sim_destroy(s);
    return 1;
  }
  for (int i = 0; i < repeats && rc == RSFD_OK; ++i) {
    const double t0 = now();
    rc = rsfd_sim_run(s);
    t[i] = now() - t0;
  }
  if (rc != RSFD_OK) {
    fprintf(stderr, "bench_simulate: %s: %s\n", v->name, rsfd_sim_errmsg(s));
  } else {
    qsort(t, (size_t)repeats, sizeof *t, cmp);
    *median = t[repeats / 2];
    *best = t[0];
    rsfd_sim_get_stat(s, RSFD_SIM_STAT_RHS_EVALUATIONS, rhs);
  }
  free(t);
  rsfd_sim_destroy(s);
  return rc != RSFD_OK;
}

int main(int argc, char **argv) {
  const int repeats = argc > 1 ? atoi(argv[1]) : 7;
  if (repeats < 1) {
    fprintf(stderr, "usage: bench_simulate [REPEATS >= 1]\n");
    return 2;
  }
  const variant V[] = {
      {"reference_all_faults_rk4", RSFD_STATE_MISALIGNMENT_RUBBING, RSFD_INTEGRATOR_RK4, 0},
      {"normal_state_rk4", RSFD_STATE_NORMAL, RSFD_INTEGRATOR_RK4, 0},
      {"all_faults_rk4_sfd_gauss_legendre_16", RSFD_STATE_MISALIGNMENT_RUBBING,
       RSFD_INTEGRATOR_RK4, 16},
      {"all_faults_rkf45_rtol_1e-9", RSFD_STATE_MISALIGNMENT_RUBBING, RSFD_INTEGRATOR_RKF45, 0},
  };
  const int nv = (int)(sizeof V / sizeof V[0]);
  printf("{\n  \"benchmark\": \"reference simulation, 400 revolutions x 256 steps\",\n");
  printf("  \"rotorsfd_version\": \"%s\",\n  \"repeats\": %d,\n  \"runs\": {\n",
         rsfd_version_string(), repeats);
  int bad = 0;
  for (int i = 0; i < nv; ++i) {
    double med = 0, best = 0, rhs = 0;
    const int r = V[i].integrator == RSFD_INTEGRATOR_RK4 ? repeats : (repeats + 2) / 3;
    bad |= measure(&V[i], r, &med, &best, &rhs);
    printf("    \"%s\": {\"seconds_median\": %.4f, \"seconds_best\": %.4f, "
           "\"rhs_evaluations\": %.0f, \"ns_per_rhs\": %.1f}%s\n",
           V[i].name, med, best, rhs, rhs > 0 ? 1e9 * med / rhs : 0.0, i + 1 < nv ? "," : "");
  }
  printf("  }\n}\n");
  return bad;
}
