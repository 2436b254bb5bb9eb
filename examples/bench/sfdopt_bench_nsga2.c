/* NSGA-II quality and speed at the default settings: ZDT1, 2, 3, 4, 6 and
 * DTLZ2, population 100, 250 generations, pc 0.9, eta_c 20, pm 1/n,
 * eta_m 20, seeds 1..11. Prints JSON: per problem the final population's
 * hypervolume (reference point 1.1 in every objective) relative to the exact
 * front's, the median and worst of the 11 seeds, and the seconds per run.
 *
 *   sfdopt_bench_nsga2 [seeds [generations]]
 */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "moo_problems.h"
#include "rotorsfd/sfdopt/nsga2.h"
#include "rotorsfd/sfdopt/pareto.h"

#include "bench_util.h"

/* One run of p with seed; its HV ratio and time into *ratio, *sec. */
static int run_one(const moo_problem *p, uint64_t seed, int gens, double *ratio, double *sec) {
  double lo[64], hi[64], ref[3] = {1.1, 1.1, 1.1}, hv;
  sfdopt_nsga2 *h;
  int st = sfdopt_nsga2_create(&h, p->n_vars, p->n_objs, p->n_cons);
  if (st) return st;
  moo_bounds(p, lo, hi);
  sfdopt_nsga2_set_bounds(h, lo, hi);
  sfdopt_nsga2_set_objective(h, p->eval, (void *)p);
  sfdopt_nsga2_set(h, SFDOPT_NSGA2_POPULATION, 100);
  sfdopt_nsga2_set(h, SFDOPT_NSGA2_GENERATIONS, gens);
  sfdopt_nsga2_set(h, SFDOPT_NSGA2_CROSSOVER_PROB, 0.9);
  sfdopt_nsga2_set(h, SFDOPT_NSGA2_ETA_C, 20);
  sfdopt_nsga2_set(h, SFDOPT_NSGA2_MUTATION_PROB, 1.0 / (double)p->n_vars);
  sfdopt_nsga2_set(h, SFDOPT_NSGA2_ETA_M, 20);
  sfdopt_nsga2_set_seed(h, seed);
  double t0 = bench_now();
  st = sfdopt_nsga2_run(h);
  *sec = bench_now() - t0;
  if (!st)
    st = sfdopt_pareto_hypervolume(sfdopt_nsga2_population_f(h), sfdopt_nsga2_population_count(h),
                                   p->n_objs, ref, &hv);
  if (!st) *ratio = hv / p->front_hv();
  sfdopt_nsga2_destroy(h);
  return st;
}

/* What 100-odd points can reach on DTLZ2 at all: the HV ratio of the
 * Das-Dennis simplex lattice with H = 13 divisions (105 points, evenly spread
 * by construction) projected onto the front, the unit sphere's octant. */
static double dtlz2_lattice_ratio(size_t *npoints) {
  enum { H = 13 };
  double F[(H + 1) * (H + 2) / 2 * 3], ref[3] = {1.1, 1.1, 1.1}, hv = NAN;
  size_t n = 0;
  for (int i = 0; i <= H; ++i)
    for (int j = 0; i + j <= H; ++j) {
      const double a = i, b = j, c = H - i - j, r = sqrt(a * a + b * b + c * c);
      F[3 * n] = a / r, F[3 * n + 1] = b / r, F[3 * n + 2] = c / r;
      ++n;
    }
  *npoints = n;
  if (sfdopt_pareto_hypervolume(F, n, 3, ref, &hv)) return NAN;
  return hv / moo_dtlz2_hv();
}

int main(int argc, char **argv) {
  int seeds = argc > 1 ? atoi(argv[1]) : 11, gens = argc > 2 ? atoi(argv[2]) : 250;
  if (seeds < 1 || seeds > 64 || gens < 0) {
    fprintf(stderr, "usage: %s [seeds (1..64) [generations]]\n", argv[0]);
    return 2;
  }
  printf("{\"library\": \"sfdopt nsga2\", \"population\": 100, \"generations\": %d, "
         "\"pc\": 0.9, \"eta_c\": 20, \"pm\": \"1/n\", \"eta_m\": 20, \"seeds\": %d, "
         "\"hv\": \"sfdopt_pareto_hypervolume of the final population, ref 1.1\",\n"
         " \"problems\": [",
         gens, seeds);
  for (int k = 0; k < MOO_N_BENCH; ++k) {
    const moo_problem *p = &moo_problems[k];
    double ratio[64], sec[64];
    for (int s = 0; s < seeds; ++s) {
      int st = run_one(p, (uint64_t)(s + 1), gens, &ratio[s], &sec[s]);
      if (st) {
        fprintf(stderr, "%s seed %d: %s\n", p->name, s + 1, sfdopt_strerror(st));
        return 1;
      }
    }
    double worst = ratio[0];
    for (int s = 1; s < seeds; ++s)
      if (ratio[s] < worst) worst = ratio[s];
    printf("%s\n  {\"name\": \"%s\", \"n_vars\": %zu, \"hv_exact\": %.10f, \"hv_ratio\": [",
           k ? "," : "", p->name, p->n_vars, p->front_hv());
    for (int s = 0; s < seeds; ++s) printf("%s%.5f", s ? ", " : "", ratio[s]);
    printf("],\n   \"median\": %.5f, \"worst\": %.5f, \"seconds_per_run_median\": %.5f}",
           bench_median(ratio, (size_t)seeds), worst, bench_median(sec, (size_t)seeds));
  }
  size_t nlat;
  const double lat = dtlz2_lattice_ratio(&nlat);
  printf("\n],\n \"dtlz2_lattice\": {\"points\": %zu, \"hv_ratio\": %.5f, \"note\": "
         "\"Das-Dennis lattice (H = 13) on the DTLZ2 front: what an evenly spread set of "
         "that size reaches\"}}\n",
         nlat, lat);
  return 0;
}
