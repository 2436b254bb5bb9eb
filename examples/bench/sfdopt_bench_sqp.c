/* Benchmark of libsfdopt's SQP on the Hock–Schittkowski problems of
 * tests/fixtures/hs_problems.h from their standard starting points, with analytic
 * gradients (or finite differences with --fd). Prints JSON on stdout: per
 * problem f, |f - f*|, the constraint violation, iterations, objective and
 * gradient evaluations, the status, and the run time (median of repeats).
 *
 *   sfdopt_bench_sqp [--fd] [--repeat N]
 *
 * "Function evaluations" are objective calls, each at a distinct point
 * (with analytic gradients the gradient is returned by the same call); with
 * --fd they include the finite-difference calls. */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "hs_problems.h"
#include "rotorsfd/sfdopt/sqp.h"

#include "bench_util.h"

static int cmp_size(const void *a, const void *b) {
  const size_t x = *(const size_t *)a, y = *(const size_t *)b;
  return (x > y) - (x < y);
}

/* One run of problem p; 0 or the setup's status. */
static int solve(const hs_problem *p, int fd, double *x, double *f, int *status,
                 sfdopt_sqp **out) {
  sfdopt_sqp *s;
  int st = sfdopt_sqp_create(&s, (size_t)p->n, (size_t)p->n_eq, (size_t)p->n_ineq);
  if (st) return st;
  if (p->lo || p->hi) st = sfdopt_sqp_set_bounds(s, p->lo, p->hi);
  if (!st) st = sfdopt_sqp_set_objective(s, p->obj, !fd, NULL);
  if (!st && p->con) st = sfdopt_sqp_set_constraints(s, p->con, !fd, NULL);
  if (st) {
    sfdopt_sqp_destroy(s);
    return st;
  }
  memcpy(x, p->x0, (size_t)p->n * sizeof *x);
  *status = sfdopt_sqp_run(s, x, f);
  *out = s;
  return 0;
}

int main(int argc, char **argv) {
  int fd = 0, repeat = 20;
  for (int i = 1; i < argc; ++i) {
    if (!strcmp(argv[i], "--fd")) fd = 1;
    else if (!strcmp(argv[i], "--repeat") && i + 1 < argc) repeat = atoi(argv[++i]);
    else {
      fprintf(stderr, "usage: %s [--fd] [--repeat N]\n", argv[0]);
      return 2;
    }
  }
  if (repeat < 1) repeat = 1;
  double *times = malloc((size_t)repeat * sizeof *times);
  size_t nfev[HS_COUNT];
  int solved = 0;
  printf("{\n  \"solver\": \"sfdopt_sqp\",\n  \"gradients\": \"%s\",\n  \"problems\": [\n",
         fd ? "finite differences" : "analytic");
  for (size_t k = 0; k < HS_COUNT; ++k) {
    const hs_problem *p = &hs_problems[k];
    double x[HS_NMAX], f = NAN;
    int status = 0;
    for (int r = 0; r < repeat; ++r) {
      sfdopt_sqp *s = NULL;
      const double t0 = bench_now();
      if (solve(p, fd, x, &f, &status, &s)) {
        fprintf(stderr, "%s: setup failed\n", p->name);
        return 1;
      }
      times[r] = bench_now() - t0;
      if (r + 1 < repeat) {
        sfdopt_sqp_destroy(s);
        continue;
      }
      qsort(times, (size_t)repeat, sizeof *times, bench_cmp_double);
      const double err = fabs(f - p->fstar), viol = sfdopt_sqp_violation(s);
      const int ok = err <= 1e-6 && viol <= 1e-8;
      solved += ok;
      nfev[k] = sfdopt_sqp_evaluation_count(s);
      printf("    {\"name\": \"%s\", \"n\": %d, \"f\": %.15g, \"fstar\": %.15g, \"abs_err\": %.3g, "
             "\"violation\": %.3g, \"iterations\": %zu, \"nfev\": %zu, \"ngev\": %zu, "
             "\"status\": \"%s\", \"solved\": %s, \"time_us\": %.2f}%s\n",
             p->name, p->n, f, p->fstar, err, viol, sfdopt_sqp_iteration_count(s), nfev[k],
             sfdopt_sqp_gradient_evaluation_count(s),
             sfdopt_sqp_reason_to_string(sfdopt_sqp_termination(s)), ok ? "true" : "false",
             1e6 * times[repeat / 2], k + 1 < HS_COUNT ? "," : "");
      sfdopt_sqp_destroy(s);
    }
  }
  qsort(nfev, HS_COUNT, sizeof *nfev, cmp_size);
  const double median = HS_COUNT % 2 ? (double)nfev[HS_COUNT / 2]
                                     : 0.5 * (nfev[HS_COUNT / 2 - 1] + nfev[HS_COUNT / 2]);
  printf("  ],\n  \"count\": %zu,\n  \"solved\": %d,\n  \"median_nfev\": %g\n}\n", HS_COUNT,
         solved, median);
  free(times);
  return 0;
}
