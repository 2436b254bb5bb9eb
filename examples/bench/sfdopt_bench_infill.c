/* Benchmark of adaptive infill (docs/sfdopt-infill.md): evaluations to reach
 * a target with EI infill (batches of q = 1 and q = 4, kriging believer) and
 * with EHVI for a front, against a fixed maximin Latin hypercube of the same
 * size fitted once, over 11 seeds (median and range). Problems:
 *   - Branin on [-5, 10] x [0, 15], f* = 0.397887 (Jones et al. 1998);
 *   - Hartmann-6 on [0, 1]^6, f* = -3.32237 (Jones et al. 1998, table 1);
 *   - ZDT1 with 3 variables (Zitzler, Deb & Thiele 2000), the hypervolume of
 *     the evaluated points to (1.1, 1.1) against the front's, 1.21 - 1/3.
 * Target: within 1% of |f*| of the optimum's value (f <= f* + 0.01 |f*|),
 * or 90% of the front's hypervolume. The LHS of N points reaches it when
 * its best point does ("lhs best"), or when its GP's minimiser (the GP's
 * mean minimised over the box, one more evaluation: N + 1) does ("lhs
 * surrogate"); its count is the smallest N of a ladder that does. Every GP:
 * the defaults (Matérn 5/2, constant trend, fitted nugget) with 3 starts.
 * "score_median": the median over seeds of the best value (the hypervolume
 * fraction for ZDT1) where the method stopped: at the target or the budget
 * (the LHS: at the last N of its ladder). Prints JSON on stdout.
 *
 *   sfdopt_bench_infill [--quick]
 *
 * --quick: 3 seeds, no Hartmann-6, and the LHS ladder in steps 3 times as
 * long (a few seconds). */
#define _POSIX_C_SOURCE 199309L /* clock_gettime */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "moo_problems.h"
#include "rotorsfd/sfdopt/gp.h"
#include "rotorsfd/sfdopt/infill.h"
#include "rotorsfd/sfdopt/lhs.h"
#include "rotorsfd/sfdopt/pareto.h"
#include "rotorsfd/sfdopt/version.h"

#include "bench_util.h"

#define PI 3.14159265358979323846
enum { MAXN = 200, SEEDS = 11 };

typedef struct problem {
  const char *name;
  size_t d, m, n0, budget, step; /* step: the LHS ladder's */
  double lo[6], hi[6];
  double fstar;                  /* or the front's hypervolume */
  void (*f)(const double *x, double *y);
} problem;

static void branin(const double *x, double *y) {
  const double b = 5.1 / (4 * PI * PI), c = 5 / PI, t = 1 / (8 * PI);
  const double u = x[1] - b * x[0] * x[0] + c * x[0] - 6;
  y[0] = u * u + 10 * (1 - t) * cos(x[0]) + 10;
}

static void hartmann6(const double *x, double *y) {
  static const double A[4][6] = {{10, 3, 17, 3.5, 1.7, 8},
                                 {0.05, 10, 17, 0.1, 8, 14},
                                 {3, 3.5, 1.7, 10, 17, 8},
                                 {17, 8, 0.05, 10, 0.1, 14}};
  static const double P[4][6] = {{1312, 1696, 5569, 124, 8283, 5886},
                                 {2329, 4135, 8307, 3736, 1004, 9991},
                                 {2348, 1451, 3522, 2883, 3047, 6650},
                                 {4047, 8828, 8732, 5743, 1091, 381}};
  static const double al[4] = {1, 1.2, 3, 3.2};
  double s = 0;
  for (int i = 0; i < 4; ++i) {
    double e = 0;
    for (int k = 0; k < 6; ++k) e += A[i][k] * (x[k] - 1e-4 * P[i][k]) * (x[k] - 1e-4 * P[i][k]);
    s -= al[i] * exp(-e);
  }
  y[0] = s;
}

static void zdt1(const double *x, double *y) {
  moo_problem p = {"ZDT1", 3, 2, 0, moo_zdt1, 0, 1, 0, 1, moo_zdt1_hv, NULL};
  moo_zdt1(&p, x, y, NULL);
}

static int batch_fn(void *ud, size_t n, const double *x, double *y) {
  const problem *p = ud;
  for (size_t i = 0; i < n; ++i) p->f(x + i * p->d, y + i * p->m);
  return 0;
}

static const double REF[2] = {1.1, 1.1};
static const double FRAC = 0.9;

static double target_of(const problem *p) {
  return p->m == 1 ? p->fstar + 0.01 * fabs(p->fstar) : FRAC * p->fstar;
}

/* The n points' score: their best value, or their hypervolume / the front's */
static double score(const problem *p, size_t n, const double *y) {
  if (p->m == 1) {
    double b = INFINITY;
    for (size_t i = 0; i < n; ++i) b = fmin(b, y[i]);
    return b;
  }
  double hv = 0;
  if (sfdopt_pareto_hypervolume(y, n, 2, REF, &hv) != SFDOPT_OK) exit(1);
  return hv / p->fstar;
}

static int good(const problem *p, double sc) {
  return p->m == 1 ? sc <= target_of(p) : sc >= FRAC;
}

static sfdopt_gp *make_gp(const problem *p, uint64_t seed) {
  sfdopt_gp *g;
  if (sfdopt_gp_create(&g, p->d, p->m) != SFDOPT_OK) exit(1);
  sfdopt_gp_set(g, SFDOPT_GP_STARTS, 3);
  sfdopt_gp_set_bounds(g, p->lo, p->hi);
  sfdopt_gp_set_seed(g, seed);
  return g;
}

/* Evaluations of the infill loop to reach the target (0: not within the
 * budget), and its batches. */
static size_t infill_count(const problem *p, uint64_t seed, size_t q, size_t *batches,
                           double *sc) {
  static double x[MAXN * 6], y[MAXN * 2];
  sfdopt_infill *h;
  sfdopt_gp *g = make_gp(p, seed);
  if (sfdopt_infill_create(&h, p->d) != SFDOPT_OK) exit(1);
  sfdopt_infill_set_bounds(h, p->lo, p->hi);
  sfdopt_infill_set_seed(h, seed);
  sfdopt_infill_set(h, SFDOPT_INFILL_INITIAL_POINTS, (double)p->n0);
  sfdopt_infill_set(h, SFDOPT_INFILL_BATCH_SIZE, (double)q);
  if (p->m == 1) {
    sfdopt_infill_set(h, SFDOPT_INFILL_TARGET, target_of(p));
  } else {
    sfdopt_infill_set(h, SFDOPT_INFILL_CRITERION, SFDOPT_INFILL_EHVI);
    sfdopt_infill_set_reference(h, REF);
    sfdopt_infill_set(h, SFDOPT_INFILL_TARGET_HYPERVOLUME, target_of(p));
  }
  sfdopt_infill_set_objective(h, batch_fn, (void *)p);
  size_t n = 0;
  int st = sfdopt_infill_run(h, g, p->budget, x, y, &n);
  if (st != SFDOPT_OK) {
    fprintf(stderr, "%s seed %llu q %zu: %s\n", p->name, (unsigned long long)seed, q,
            sfdopt_infill_errmsg(h));
    exit(1);
  }
  *batches = n > p->n0 ? (n - p->n0 + q - 1) / q : 0;
  sfdopt_infill_destroy(h);
  sfdopt_gp_destroy(g);
  *sc = score(p, n, y);
  return good(p, *sc) ? n : 0;
}

/* The maximin LHS of N points, evaluated; *sur_ok: its GP's minimiser
 * reaches the target (single objective). */
static int lhs_reaches(const problem *p, uint64_t seed, size_t N, int *sur_ok, double *sc,
                       double *sc_sur) {
  static double x[MAXN * 6], y[MAXN * 2];
  sfdopt_lhs *l;
  if (sfdopt_lhs_create(&l, N, p->d) != SFDOPT_OK) exit(1);
  sfdopt_lhs_set_seed(l, seed);
  for (size_t k = 0; k < p->d; ++k) sfdopt_lhs_set_bounds(l, k, p->lo[k], p->hi[k], 0);
  if (sfdopt_lhs_generate(l, x) != SFDOPT_OK || sfdopt_lhs_scale(l, N, x, x) != SFDOPT_OK) exit(1);
  sfdopt_lhs_destroy(l);
  batch_fn((void *)p, N, x, y);
  *sc = *sc_sur = score(p, N, y);
  const int best = good(p, *sc);
  *sur_ok = 0;
  if (p->m == 1) {
    sfdopt_gp *g = make_gp(p, seed);
    sfdopt_infill *h;
    double xs[6], ys;
    if (sfdopt_gp_fit(g, N, x, y) != SFDOPT_OK || sfdopt_infill_create(&h, p->d) != SFDOPT_OK)
      exit(1);
    sfdopt_infill_set_bounds(h, p->lo, p->hi);
    sfdopt_infill_set_seed(h, seed);
    sfdopt_infill_set(h, SFDOPT_INFILL_CRITERION, SFDOPT_INFILL_LCB);
    sfdopt_infill_set(h, SFDOPT_INFILL_KAPPA, 0); /* the mean's minimiser */
    if (sfdopt_infill_select(h, g, N, x, y, 1, xs) != SFDOPT_OK) exit(1);
    p->f(xs, &ys);
    *sc_sur = fmin(*sc, ys);
    *sur_ok = good(p, *sc_sur);
    sfdopt_infill_destroy(h);
    sfdopt_gp_destroy(g);
  }
  return best;
}

/* median, min and max of the counts (0: not reached, sorted as infinite) */
static void summary(const char *key, size_t *c, double *sc, int ns) {
  double v[SEEDS];
  int hit = 0;
  for (int s = 0; s < ns; ++s) {
    v[s] = c[s] ? (double)c[s] : INFINITY;
    hit += c[s] != 0;
  }
  double med = bench_median(v, (size_t)ns);
  printf("      \"%s\": {\"reached\": %d, \"median\": ", key, hit);
  if (isfinite(med)) printf("%g", med); else printf("null");
  printf(", \"min\": ");
  if (isfinite(v[0])) printf("%g", v[0]); else printf("null");
  printf(", \"max\": ");
  if (isfinite(v[ns - 1])) printf("%g", v[ns - 1]); else printf("null");
  if (sc) printf(", \"score_median\": %.6g", bench_median(sc, (size_t)ns));
  printf("},\n");
}

int main(int argc, char **argv) {
  int quick = 0;
  for (int a = 1; a < argc; ++a) quick |= !strcmp(argv[a], "--quick");
  const int ns = quick ? 3 : SEEDS;
  problem probs[] = {
      {"branin", 2, 1, 10, 60, 5, {-5, 0}, {10, 15}, 0.397887357729739, branin},
      {"hartmann6", 6, 1, 30, 150, 10, {0, 0, 0, 0, 0, 0}, {1, 1, 1, 1, 1, 1}, -3.32236801141551,
       hartmann6},
      {"zdt1_3", 3, 2, 15, 120, 5, {0, 0, 0}, {1, 1, 1}, 1.21 - 1.0 / 3.0, zdt1},
  };
  const int np = sizeof probs / sizeof probs[0];
  printf("{\n  \"benchmark\": \"sfdopt_infill\",\n  \"sfdopt_version\": \"%s\",\n",
         sfdopt_version_string());
  printf("  \"seeds\": %d,\n  \"problems\": [\n", ns);
  int first = 1;
  for (int ip = 0; ip < np; ++ip) {
    const problem *p = &probs[ip];
    if (quick && p->d == 6) continue;
    const double t0 = bench_now();
    size_t q1[SEEDS], q4[SEEDS], b1[SEEDS], b4[SEEDS], lb[SEEDS], ls[SEEDS];
    double s1[SEEDS], s4[SEEDS], sb[SEEDS], ss[SEEDS];
    for (int s = 0; s < ns; ++s) {
      const uint64_t seed = 1000 + (uint64_t)s;
      q1[s] = infill_count(p, seed, 1, &b1[s], &s1[s]);
      q4[s] = infill_count(p, seed, 4, &b4[s], &s4[s]);
      if (!q1[s]) b1[s] = 0;
      if (!q4[s]) b4[s] = 0;
      lb[s] = ls[s] = 0;
      const size_t step = quick ? 3 * p->step : p->step;
      for (size_t N = p->n0; N <= p->budget && (!lb[s] || (p->m == 1 && !ls[s])); N += step) {
        int sur;
        const int best = lhs_reaches(p, seed, N, &sur, &sb[s], &ss[s]);
        if (best && !lb[s]) lb[s] = N;
        if (sur && !ls[s]) ls[s] = N + 1;
      }
    }
    printf("%s    {\n      \"name\": \"%s\", \"dims\": %zu, \"objectives\": %zu, \"initial\": %zu, "
           "\"budget\": %zu, \"target\": %.10g,\n",
           first ? "" : ",\n", p->name, p->d, p->m, p->n0, p->budget, target_of(p));
    first = 0;
    summary(p->m == 1 ? "ei_q1" : "ehvi_q1", q1, s1, ns);
    summary(p->m == 1 ? "ei_q4" : "ehvi_q4", q4, s4, ns);
    summary("batches_q1", b1, NULL, ns);
    summary("batches_q4", b4, NULL, ns);
    summary("lhs_best", lb, sb, ns);
    if (p->m == 1) summary("lhs_surrogate", ls, ss, ns);
    printf("      \"seconds\": %.3g\n    }", bench_now() - t0);
  }
  printf("\n  ]\n}\n");
  return 0;
}
