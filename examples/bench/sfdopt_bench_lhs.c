/* Benchmark of the optimal Latin hypercube (docs/sfdopt-lhs.md): for the
 * issue's cases 80 x 3 and 1000 x 10, per seed, the minimum pairwise distance
 * and phi_p (p = 50) in the unit cube and the wall time, plus their medians
 * over the seeds. Default options (maximin, p = 50, centred points, 20 outer
 * iterations), seeds 1..5. JSON on stdout.
 *
 *   sfdopt_bench_lhs [seeds (5)] [outer_80x3 (20)] [outer_1000x10 (20)] */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "rotorsfd/sfdopt/lhs.h"

#include "bench_util.h"

#define MAX_SEEDS 64

static int run_case(size_t n, size_t d, double outer, int seeds, int last) {
  double dmin[MAX_SEEDS], phi[MAX_SEEDS], sec[MAX_SEEDS], dmin0[MAX_SEEDS];
  double *x = malloc(n * d * sizeof *x);
  sfdopt_lhs *h;
  if (!x || sfdopt_lhs_create(&h, n, d)) return 1;
  if (sfdopt_lhs_set(h, SFDOPT_LHS_OUTER_ITERATIONS, outer)) {
    fprintf(stderr, "%s\n", sfdopt_lhs_errmsg(h));
    return 1;
  }
  printf("    {\"n\": %zu, \"d\": %zu, \"outer_iterations\": %.0f, \"runs\": [\n", n, d, outer);
  for (int s = 0; s < seeds; ++s) {
    sfdopt_lhs_set_seed(h, (uint64_t)s + 1);
    double t0 = bench_now();
    int st = sfdopt_lhs_generate(h, x);
    sec[s] = bench_now() - t0;
    if (st) {
      fprintf(stderr, "generate: %s\n", sfdopt_lhs_errmsg(h));
      return 1;
    }
    sfdopt_lhs_result(h, SFDOPT_LHS_RESULT_MIN_DISTANCE, &dmin[s]);
    sfdopt_lhs_result(h, SFDOPT_LHS_RESULT_PHI_P, &phi[s]);
    sfdopt_lhs_result(h, SFDOPT_LHS_RESULT_START_MIN_DISTANCE, &dmin0[s]);
    printf("      {\"seed\": %d, \"min_distance\": %.6f, \"phi_p\": %.6f, \"seconds\": %.4f, "
           "\"start_min_distance\": %.6f}%s\n",
           s + 1, dmin[s], phi[s], sec[s], dmin0[s], s + 1 < seeds ? "," : "");
  }
  printf("    ], \"median_min_distance\": %.6f, \"median_phi_p\": %.6f, \"median_seconds\": %.4f}%s\n",
         bench_median(dmin, (size_t)seeds), bench_median(phi, (size_t)seeds), bench_median(sec, (size_t)seeds), last ? "" : ",");
  sfdopt_lhs_destroy(h);
  free(x);
  return 0;
}

int main(int argc, char **argv) {
  int seeds = argc > 1 ? atoi(argv[1]) : 5;
  double outer_small = argc > 2 ? atof(argv[2]) : 20, outer_large = argc > 3 ? atof(argv[3]) : 20;
  if (seeds < 1 || seeds > MAX_SEEDS) seeds = 5;
  printf("{\"library\": \"sfdopt\", \"method\": \"ESE maximin, p = 50, centred\", \"cases\": [\n");
  if (run_case(80, 3, outer_small, seeds, 0) || run_case(1000, 10, outer_large, seeds, 1)) return 1;
  printf("]}\n");
  return 0;
}
