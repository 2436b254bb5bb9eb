/* Benchmark of the GP surrogate (docs/sfdopt-gp.md): for n = 20 to 400
 * points of Friedman's function in 5-D (Friedman 1991, Ann. Statist. 19,
 * 1-67, eq. 43: 10 sin(pi x1 x2) + 20 (x3 - 1/2)^2 + 10 x4 + 5 x5 on
 * [0, 1]^5), the fit's seconds (maximum likelihood, the default 10 starts,
 * Matérn 5/2, constant trend, fitted nugget), the prediction's (mean and
 * variance) per point over 1,000 test points, the LOO errors', and the
 * accuracy (NRMSE = RMSE / standard deviation of the test values, and the
 * fraction of test values inside the mean +- 2 standard deviations).
 * Prints JSON on stdout.
 *
 *   sfdopt_bench_gp [--quick] [--zero-trend]
 *
 * --quick stops at 200 points; --zero-trend fits scikit-learn's model (a
 * zero-mean GP on the standardised targets), which
 * examples/peers/gp_sklearn_bench.py runs on the same data. */
#define _POSIX_C_SOURCE 199309L /* clock_gettime */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rotorsfd/sfdopt/gp.h"
#include "rotorsfd/sfdopt/version.h"

#include "bench_util.h"

#define PI 3.14159265358979323846
enum { D = 5, NTEST = 1000 };

static double friedman(const double *x) {
  return 10 * sin(PI * x[0] * x[1]) + 20 * (x[2] - 0.5) * (x[2] - 0.5) + 10 * x[3] + 5 * x[4];
}

/* splitmix64: the data depend on nothing but the seed */
static double uniform(uint64_t *s) {
  uint64_t z = (*s += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return (double)((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
}

static void sample(uint64_t *s, int n, double *x, double *y) {
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < D; ++k) x[i * D + k] = uniform(s);
    y[i] = friedman(x + i * D);
  }
}

int main(int argc, char **argv) {
  int quick = 0, zero = 0;
  for (int a = 1; a < argc; ++a) {
    quick |= !strcmp(argv[a], "--quick");
    zero |= !strcmp(argv[a], "--zero-trend");
  }
  static const int sizes[] = {20, 50, 100, 200, 400};
  const int nsizes = quick ? 4 : 5;
  double *xt = malloc(NTEST * D * sizeof(double)), *yt = malloc(NTEST * sizeof(double));
  double *mt = malloc(NTEST * sizeof(double)), *vt = malloc(NTEST * sizeof(double));
  double *x = malloc(400 * D * sizeof(double)), *y = malloc(400 * sizeof(double));
  double *e = malloc(400 * sizeof(double));
  if (!xt || !yt || !mt || !vt || !x || !y || !e) return 1;
  uint64_t seed = 2026;
  sample(&seed, NTEST, xt, yt);
  double mean = 0, var = 0;
  for (int i = 0; i < NTEST; ++i) mean += yt[i] / NTEST;
  for (int i = 0; i < NTEST; ++i) var += (yt[i] - mean) * (yt[i] - mean) / NTEST;
  const double lo[D] = {0, 0, 0, 0, 0}, hi[D] = {1, 1, 1, 1, 1};
  printf("{\n  \"library\": \"libsfdopt %s\",\n  \"problem\": \"friedman5\",\n  \"kernel\": "
         "\"matern52\",\n  \"trend\": \"%s\",\n  \"starts\": 10,\n  \"runs\": [",
         sfdopt_version_string(), zero ? "zero" : "constant");
  for (int s = 0; s < nsizes; ++s) {
    const int n = sizes[s];
    uint64_t ds = 100 + (uint64_t)n;
    sample(&ds, n, x, y);
    sfdopt_gp *h;
    if (sfdopt_gp_create(&h, D, 1) != SFDOPT_OK || sfdopt_gp_set_bounds(h, lo, hi) != SFDOPT_OK ||
        (zero && sfdopt_gp_set(h, SFDOPT_GP_TREND, SFDOPT_GP_TREND_ZERO) != SFDOPT_OK))
      return 1;
    double t0 = bench_now();
    if (sfdopt_gp_fit(h, (size_t)n, x, y) != SFDOPT_OK) {
      fprintf(stderr, "n = %d: %s\n", n, sfdopt_gp_errmsg(h));
      return 1;
    }
    double t1 = bench_now();
    if (sfdopt_gp_predict_many(h, NTEST, xt, mt, vt, NULL) != SFDOPT_OK) return 1;
    double t2 = bench_now();
    double rms;
    if (sfdopt_gp_loo_errors(h, e) != SFDOPT_OK || sfdopt_gp_loo_rms(h, &rms) != SFDOPT_OK)
      return 1;
    double t3 = bench_now();
    double se = 0;
    int inside = 0;
    for (int i = 0; i < NTEST; ++i) {
      se += (mt[i] - yt[i]) * (mt[i] - yt[i]);
      inside += fabs(mt[i] - yt[i]) <= 2 * sqrt(vt[i]);
    }
    double ll, l[D], s2, n2;
    sfdopt_gp_get_log_likelihood(h, 0, &ll);
    sfdopt_gp_get_hyperparameters(h, 0, l, &s2, &n2);
    printf("%s\n    {\"n\": %d, \"fit_s\": %.4g, \"predict_us_per_point\": %.4g, \"loo_s\": "
           "%.3g, \"nrmse\": %.4g, \"loo_nrmse\": %.4g, \"inside_2sd\": %.3f, "
           "\"log_likelihood\": %.10g, \"length_scales\": [%.3g, %.3g, %.3g, %.3g, %.3g], "
           "\"signal_variance\": %.3g, \"nugget\": %.3g}",
           s ? "," : "", n, t1 - t0, 1e6 * (t2 - t1) / NTEST, t3 - t2,
           sqrt(se / NTEST / var), rms / sqrt(var), (double)inside / NTEST, ll, l[0], l[1], l[2],
           l[3], l[4], s2, n2);
    fflush(stdout);
    sfdopt_gp_destroy(h);
  }
  printf("\n  ]\n}\n");
  free(xt);
  free(yt);
  free(mt);
  free(vt);
  free(x);
  free(y);
  free(e);
  return 0;
}
