/* Benchmark: the reference simulation (docs/simulation.md: 200 + 200 revolutions of
 * 256 RK4 steps, all faults on) and its cost per right-hand-side
 * evaluation, printed as JSON. Each figure is the median of REPEATS runs in
 * this process (the machine is shared and noisy; compare figures within one
 * run). Variants show what the defaults buy: the paper's Gauss–Legendre
 * damper integrals instead of the closed form, and adaptive integrators.
 * For scale, the same simulation written straightforwardly — dense matrices,
 * every force through its public call with its own trigonometry, the
 * paper's 16-point Gauss–Legendre damper integrals, a textbook RK4 — runs in
 * the same process; its 1X amplitude is printed beside the library's as a
 * cross-check of the optimised path. The last variant is the study's
 * default: the step and record from a 1e-4 tolerance on the harmonics
 * (from 32 steps per revolution, at least 2 revolutions recorded).
 *   bench_simulate [REPEATS]   (default 7) */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "rotorsfd/rotorsfd.h"

#include "bench_util.h"

typedef struct variant {
  const char *name;
  rsfd_reference_state state;
  int integrator;
  int gauss_legendre; /* 0: closed form; else the number of points (unsplit, the paper's way) */
  double harmonic_tol; /* > 0: the step and record from it (the study's settings), else fixed */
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
  if (v->harmonic_tol > 0) { /* as the study sets it (docs/study.md) */
    rsfd_sim_set(s, RSFD_SIM_HARMONIC_TOL, v->harmonic_tol);
    rsfd_sim_set(s, RSFD_SIM_STEPS_PER_REV, 32);
    rsfd_sim_set(s, RSFD_SIM_RECORD_REVS, 2);
  }
  double *t = malloc((size_t)repeats * sizeof *t);
  if (!t) {
    rsfd_sim_destroy(s);
    return 1;
  }
  for (int i = 0; i < repeats && rc == RSFD_OK; ++i) {
    const double t0 = bench_now();
    rc = rsfd_sim_run(s);
    t[i] = bench_now() - t0;
  }
  if (rc != RSFD_OK) {
    fprintf(stderr, "bench_simulate: %s: %s\n", v->name, rsfd_sim_errmsg(s));
  } else {
    qsort(t, (size_t)repeats, sizeof *t, bench_cmp_double);
    *median = t[repeats / 2];
    *best = t[0];
    rsfd_sim_get_stat(s, RSFD_SIM_STAT_RHS_EVALUATIONS, rhs);
  }
  free(t);
  rsfd_sim_destroy(s);
  return rc != RSFD_OK;
}

/* ---- the straightforward implementation, for scale ---------------------- */

#define NS 10
#define ND (2 * NS)

typedef struct naive {
  double minv[ND], MK[ND][ND], MC[ND][ND], f0[ND], omega;
  int nel, kind[8], st[8][2], nub, ubst[4];
  const void *h[8];
  double ub[4], ubphase[4], rubc[2];
  double y0[2 * ND];
} naive;

static void naive_rhs(const naive *n, double t, const double *y, double *dy) {
  const double *q = y, *v = y + ND;
  double F[ND];
  for (int i = 0; i < ND; ++i) F[i] = n->f0[i];
  for (int i = 0; i < ND; ++i)
    for (int j = 0; j < ND; ++j) F[i] -= n->MK[i][j] * q[j] + n->MC[i][j] * v[j];
  for (int u = 0; u < n->nub; ++u) {
    const int d = 2 * n->ubst[u];
    F[d] += n->ub[u] * cos(n->omega * t + n->ubphase[u]);
    F[d + 1] += n->ub[u] * sin(n->omega * t + n->ubphase[u]);
  }
  for (int e = 0; e < n->nel; ++e) {
    const int a = 2 * n->st[e][0], b = n->st[e][1] >= 0 ? 2 * n->st[e][1] : -1;
    const double x = q[a] - (b >= 0 ? q[b] : 0), yy = q[a + 1] - (b >= 0 ? q[b + 1] : 0);
    const double vx = v[a] - (b >= 0 ? v[b] : 0), vy = v[a + 1] - (b >= 0 ? v[b + 1] : 0);
    double f[2] = {0, 0};
    switch (n->kind[e]) {
      case RSFD_ELEMENT_BEARING: rsfd_bearing_force(n->h[e], x, yy, n->omega * t, f); break;
      case RSFD_ELEMENT_SFD: rsfd_sfd_force(n->h[e], x, yy, vx, vy, f); break;
      case RSFD_ELEMENT_COUPLING: rsfd_coupling_force(n->h[e], x, yy, n->omega * t, f); break;
      case RSFD_ELEMENT_RUB: rsfd_rub_force(n->h[e], x - n->rubc[0], yy - n->rubc[1], f); break;
      default: break;
    }
    F[a] += f[0], F[a + 1] += f[1];
    if (b >= 0) F[b] -= f[0], F[b + 1] -= f[1];
  }
  for (int i = 0; i < ND; ++i) {
    dy[i] = v[i];
    dy[ND + i] = F[i] * n->minv[i];
  }
}

/* The reference model, read through the public getters into dense form. */
static int naive_setup(naive *n, rsfd_model *m) {
  memset(n, 0, sizeof *n);
  if (rsfd_model_station_count(m) != NS || rsfd_model_solve_static(m) != RSFD_OK) return 1;
  double g, w;
  rsfd_model_get(m, RSFD_MODEL_GRAVITY, &g);
  rsfd_model_get(m, RSFD_MODEL_SPEED, &w);
  n->omega = w;
  double K[ND][ND] = {{0}}, C[ND][ND] = {{0}};
  for (int i = 0; i < NS; ++i) {
    double mass, damp, p[2];
    rsfd_model_get_station(m, i, &mass, &damp);
    rsfd_model_get_preload(m, i, p);
    for (int d = 0; d < 2; ++d) {
      n->minv[2 * i + d] = 1.0 / mass;
      C[2 * i + d][2 * i + d] += damp;
      n->f0[2 * i + d] = p[d] - (d ? mass * g : 0.0);
    }
  }
  for (int s = 0; s < rsfd_model_spring_count(m); ++s) {
    int a, b;
    double k, c;
    rsfd_model_get_spring(m, s, &a, &b, &k, &c);
    for (int d = 0; d < 2; ++d) {
      const int i = 2 * a + d, j = b >= 0 ? 2 * b + d : -1;
      K[i][i] += k, C[i][i] += c;
      if (j >= 0) K[j][j] += k, K[i][j] -= k, K[j][i] -= k, C[j][j] += c, C[i][j] -= c, C[j][i] -= c;
    }
  }
  memcpy(n->MK, K, sizeof K);
  memcpy(n->MC, C, sizeof C);
  for (int u = 0; u < rsfd_model_unbalance_count(m) && u < 4; ++u) {
    double mass, ecc;
    rsfd_model_get_unbalance(m, u, &n->ubst[u], &mass, &ecc, &n->ubphase[u]);
    n->ub[u] = mass * ecc * w * w;
    n->nub = u + 1;
  }
  double qs[ND];
  rsfd_model_get_static(m, qs, ND);
  for (int e = 0; e < rsfd_model_element_count(m) && n->nel < 8; ++e) {
    int on;
    rsfd_model_get_element_enabled(m, e, &on);
    if (!on) continue;
    rsfd_element_kind k;
    rsfd_model_get_element_kind(m, e, &k);
    n->kind[n->nel] = k;
    rsfd_model_element_stations(m, e, n->st[n->nel]);
    n->h[n->nel] = k == RSFD_ELEMENT_BEARING    ? (const void *)rsfd_model_bearing(m, e)
                   : k == RSFD_ELEMENT_SFD      ? (const void *)rsfd_model_sfd(m, e)
                   : k == RSFD_ELEMENT_COUPLING ? (const void *)rsfd_model_coupling(m, e)
                                                : (const void *)rsfd_model_rub(m, e);
    if (k == RSFD_ELEMENT_RUB) n->rubc[0] = qs[2 * n->st[n->nel][0]], n->rubc[1] = qs[2 * n->st[n->nel][0] + 1];
    n->nel++;
  }
  memcpy(n->y0, qs, sizeof qs);
  return 0;
}

/* 400 revolutions of textbook RK4; returns the 1X amplitude of disk 1 y */
static double naive_run(const naive *n, double *seconds) {
  const int spr = 256, revs = 400, rec0 = 200 * spr;
  const double h = 2 * 3.14159265358979323846 / n->omega / spr;
  double y[2 * ND], k1[2 * ND], k2[2 * ND], k3[2 * ND], k4[2 * ND], yt[2 * ND];
  memcpy(y, n->y0, sizeof y);
  double re = 0, im = 0;
  const double t0 = bench_now();
  for (int k = 0; k < revs * spr; ++k) {
    const double t = k * h;
    if (k >= rec0) {
      re += y[3] * cos(n->omega * t);
      im += y[3] * sin(n->omega * t);
    }
    naive_rhs(n, t, y, k1);
    for (int i = 0; i < 2 * ND; ++i) yt[i] = y[i] + 0.5 * h * k1[i];
    naive_rhs(n, t + 0.5 * h, yt, k2);
    for (int i = 0; i < 2 * ND; ++i) yt[i] = y[i] + 0.5 * h * k2[i];
    naive_rhs(n, t + 0.5 * h, yt, k3);
    for (int i = 0; i < 2 * ND; ++i) yt[i] = y[i] + h * k3[i];
    naive_rhs(n, t + h, yt, k4);
    for (int i = 0; i < 2 * ND; ++i) y[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
  *seconds = bench_now() - t0;
  return 2 * hypot(re, im) / (revs * spr - rec0);
}

int main(int argc, char **argv) {
  const int repeats = argc > 1 ? atoi(argv[1]) : 7;
  if (repeats < 1) {
    fprintf(stderr, "usage: bench_simulate [REPEATS >= 1]\n");
    return 2;
  }
  const variant V[] = {
      {"reference_all_faults_rk4", RSFD_STATE_MISALIGNMENT_RUBBING, RSFD_INTEGRATOR_RK4, 0, 0},
      {"normal_state_rk4", RSFD_STATE_NORMAL, RSFD_INTEGRATOR_RK4, 0, 0},
      {"all_faults_rk4_sfd_gauss_legendre_16", RSFD_STATE_MISALIGNMENT_RUBBING,
       RSFD_INTEGRATOR_RK4, 16, 0},
      {"all_faults_rkf45_rtol_1e-9", RSFD_STATE_MISALIGNMENT_RUBBING, RSFD_INTEGRATOR_RKF45, 0, 0},
      {"all_faults_rk4_harmonic_tol_1e-4", RSFD_STATE_MISALIGNMENT_RUBBING, RSFD_INTEGRATOR_RK4,
       0, 1e-4},
  };
  const int nv = (int)(sizeof V / sizeof V[0]);
  printf("{\n  \"benchmark\": \"reference simulation, 400 revolutions x 256 steps\",\n");
  printf("  \"rotorsfd_version\": \"%s\",\n  \"repeats\": %d,\n  \"runs\": {\n",
         rsfd_version_string(), repeats);
  int bad = 0;
  double ref_best = 1;
  for (int i = 0; i < nv; ++i) {
    double med = 0, best = 0, rhs = 0;
    const int r = V[i].integrator == RSFD_INTEGRATOR_RK4 ? repeats : (repeats + 2) / 3;
    bad |= measure(&V[i], r, &med, &best, &rhs);
    if (i == 0) ref_best = best;
    printf("    \"%s\": {\"seconds_median\": %.4f, \"seconds_best\": %.4f, "
           "\"rhs_evaluations\": %.0f, \"ns_per_rhs\": %.1f}%s\n",
           V[i].name, med, best, rhs, rhs > 0 ? 1e9 * med / rhs : 0.0, i + 1 < nv ? "," : "");
  }
  printf("  },\n");
  /* the straightforward implementation, and the library's 1X beside it */
  rsfd_model *m;
  naive nai;
  double lib1x = 0, ts = 0, best_ts = 1e300;
  if (rsfd_reference_create(&m, RSFD_STATE_MISALIGNMENT_RUBBING, NULL) != RSFD_OK) return 1;
  for (int e = 0; e < rsfd_model_element_count(m); ++e) {
    rsfd_sfd *d = rsfd_model_sfd(m, e);
    if (!d) continue;
    rsfd_sfd_set(d, RSFD_SFD_METHOD, RSFD_SFD_GAUSS_LEGENDRE);
    rsfd_sfd_set(d, RSFD_SFD_QUAD_ORDER, 16);
    rsfd_sfd_set(d, RSFD_SFD_QUAD_SPLIT, 0);
  }
  bad |= naive_setup(&nai, m);
  double naive1x = 0;
  const int nr = (repeats + 2) / 3;
  for (int i = 0; i < nr && !bad; ++i) {
    naive1x = naive_run(&nai, &ts);
    if (ts < best_ts) best_ts = ts;
  }
  rsfd_sim *s;
  if (!bad && rsfd_sim_create(&s, m) == RSFD_OK) {
    rsfd_model *own = rsfd_sim_model(s);
    for (int e = 0; e < rsfd_model_element_count(own); ++e)
      if (rsfd_model_sfd(own, e)) rsfd_sfd_set(rsfd_model_sfd(own, e), RSFD_SFD_METHOD, RSFD_SFD_CLOSED_FORM);
    if (rsfd_sim_run(s) == RSFD_OK) rsfd_sim_harmonic(s, 1, RSFD_WINDOW_RECTANGULAR, &lib1x);
    rsfd_sim_destroy(s);
  }
  rsfd_model_destroy(m);
  printf("  \"straightforward\": {\"seconds_best\": %.4f, \"ns_per_rhs\": %.1f, "
         "\"disk1_y_1X_m\": %.9e, \"library_1X_m\": %.9e},\n",
         best_ts, 1e9 * best_ts / 409600.0, naive1x, lib1x);
  printf("  \"speedup_over_straightforward\": %.1f\n}\n", best_ts / ref_best);
  return bad;
}
