/* Benchmark of the RBF surrogate (docs/sfdopt-rbf.md): accuracy (NRMSE on a
 * fixed test set) on Branin (2-D), Hartmann-6 and Rosenbrock-10 for a few
 * sample sizes and kernels, and fit / predict / leave-one-out seconds for
 * 80 to 5,000 points in 10-D. Prints JSON on stdout.
 *
 *   sfdopt_bench_rbf [--data DIR] [--quick]
 *
 * --data DIR writes every data set to DIR/<name>.txt ("n d ntest", the box's
 * lo and hi rows, then the training x and y rows, the test x and y rows), which
 * examples/peers/rbf_scipy.py reads to run scipy on identical data
 * (examples/peers/rbf-compare.sh does both). --quick stops at 2,000 points.
 * The shape parameter of the Gaussian and multiquadric is chosen by
 * sfdopt_rbf_select_epsilon and reported, so a peer can use the same one. */
#define _POSIX_C_SOURCE 199309L /* clock_gettime */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "rotorsfd/sfdopt/rbf.h"
#include "rotorsfd/sfdopt/version.h"

#include "bench_util.h"

#define PI 3.14159265358979323846

/* ---- test functions (standard definitions, e.g. Surjanovic & Bingham's
 * Virtual Library of Simulation Experiments) ---- */
static double branin(const double *x) {
  const double b = 5.1 / (4 * PI * PI), c = 5 / PI, t = 1 / (8 * PI);
  double u = x[1] - b * x[0] * x[0] + c * x[0] - 6;
  return u * u + 10 * (1 - t) * cos(x[0]) + 10;
}

static double hartmann6(const double *x) {
  static const double alpha[4] = {1.0, 1.2, 3.0, 3.2};
  static const double A[4][6] = {{10, 3, 17, 3.5, 1.7, 8},
                                 {0.05, 10, 17, 0.1, 8, 14},
                                 {3, 3.5, 1.7, 10, 17, 8},
                                 {17, 8, 0.05, 10, 0.1, 14}};
  static const double P[4][6] = {{0.1312, 0.1696, 0.5569, 0.0124, 0.8283, 0.5886},
                                 {0.2329, 0.4135, 0.8307, 0.3736, 0.1004, 0.9991},
                                 {0.2348, 0.1451, 0.3522, 0.2883, 0.3047, 0.6650},
                                 {0.4047, 0.8828, 0.8732, 0.5743, 0.1091, 0.0381}};
  double f = 0;
  for (int i = 0; i < 4; ++i) {
    double s = 0;
    for (int j = 0; j < 6; ++j) s += A[i][j] * (x[j] - P[i][j]) * (x[j] - P[i][j]);
    f -= alpha[i] * exp(-s);
  }
  return f;
}

static double rosenbrock10(const double *x) {
  double f = 0;
  for (int i = 0; i < 9; ++i) {
    double a = x[i + 1] - x[i] * x[i], b = 1 - x[i];
    f += 100 * a * a + b * b;
  }
  return f;
}

typedef struct problem {
  const char *name;
  int d;
  double lo, hi; /* the same interval in every dimension */
  double (*f)(const double *);
  int sizes[3];
} problem;

static const problem problems[] = {
    {"branin", 2, -5, 10, branin, {20, 50, 100}},  /* x2 in [0, 15]: shifted below */
    {"hartmann6", 6, 0, 1, hartmann6, {50, 100, 200}},
    {"rosenbrock10", 10, -2, 2, rosenbrock10, {100, 200, 500}},
};

/* ---- a self-contained generator (splitmix64), so the data do not depend
 * on anything but the seed ---- */
static uint64_t splitmix64(uint64_t *s) {
  uint64_t z = (*s += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}
static double uniform(uint64_t *s) { return (double)(splitmix64(s) >> 11) * 0x1.0p-53; }

/* Latin hypercube in [0, 1)^d (McKay, Beckman & Conover 1979). */
static void lhs(size_t n, int d, uint64_t *s, double *u) {
  size_t *perm = malloc(n * sizeof *perm);
  for (int k = 0; k < d; ++k) {
    for (size_t i = 0; i < n; ++i) perm[i] = i;
    for (size_t i = n; i > 1; --i) {
      size_t j = (size_t)(splitmix64(s) % i), t = perm[i - 1];
      perm[i - 1] = perm[j];
      perm[j] = t;
    }
    for (size_t i = 0; i < n; ++i) u[i * d + k] = ((double)perm[i] + uniform(s)) / (double)n;
  }
  free(perm);
}

static void box(const problem *p, int k, double *lo, double *hi) {
  *lo = p->lo;
  *hi = p->hi;
  if (p->f == branin && k == 1) *lo = 0, *hi = 15;
}

typedef struct dataset {
  size_t n, nt;
  int d;
  double *x, *y, *xt, *yt, lo[10], hi[10];
} dataset;

static void make_data(const problem *p, size_t n, size_t nt, uint64_t seed, dataset *ds) {
  uint64_t s = seed;
  ds->n = n;
  ds->nt = nt;
  ds->d = p->d;
  ds->x = malloc(n * p->d * sizeof(double));
  ds->xt = malloc(nt * p->d * sizeof(double));
  ds->y = malloc(n * sizeof(double));
  ds->yt = malloc(nt * sizeof(double));
  lhs(n, p->d, &s, ds->x);
  for (size_t i = 0; i < nt * p->d; ++i) ds->xt[i] = uniform(&s);
  for (int k = 0; k < p->d; ++k) box(p, k, &ds->lo[k], &ds->hi[k]);
  for (size_t i = 0; i < n + nt; ++i) {
    double *xi = i < n ? ds->x + i * p->d : ds->xt + (i - n) * p->d;
    for (int k = 0; k < p->d; ++k) xi[k] = ds->lo[k] + (ds->hi[k] - ds->lo[k]) * xi[k];
    *(i < n ? &ds->y[i] : &ds->yt[i - n]) = p->f(xi);
  }
}

static void free_data(dataset *ds) {
  free(ds->x);
  free(ds->y);
  free(ds->xt);
  free(ds->yt);
}

static void write_data(const char *dir, const char *name, const dataset *ds) {
  if (!dir) return;
  char path[1024];
  snprintf(path, sizeof path, "%s/%s.txt", dir, name);
  FILE *f = fopen(path, "w");
  if (!f) {
    fprintf(stderr, "cannot write %s\n", path);
    exit(1);
  }
  fprintf(f, "%zu %d %zu\n", ds->n, ds->d, ds->nt);
  for (int k = 0; k < 2 * ds->d; ++k)
    fprintf(f, "%.17g%c", k < ds->d ? ds->lo[k] : ds->hi[k - ds->d],
            k == ds->d - 1 || k == 2 * ds->d - 1 ? '\n' : ' ');
  for (int part = 0; part < 2; ++part) {
    size_t n = part ? ds->nt : ds->n;
    const double *x = part ? ds->xt : ds->x, *y = part ? ds->yt : ds->y;
    for (size_t i = 0; i < n; ++i) {
      for (int k = 0; k < ds->d; ++k) fprintf(f, "%.17g ", x[i * ds->d + k]);
      fprintf(f, "%.17g\n", y[i]);
    }
  }
  fclose(f);
}

static sfdopt_rbf *make_rbf(const dataset *ds, int kernel) {
  sfdopt_rbf *h;
  if (sfdopt_rbf_create(&h, (size_t)ds->d, 1) != SFDOPT_OK) exit(1);
  sfdopt_rbf_set(h, SFDOPT_RBF_KERNEL, kernel);
  sfdopt_rbf_set(h, SFDOPT_RBF_DEGREE, 1);
  sfdopt_rbf_set_bounds(h, ds->lo, ds->hi);
  return h;
}

/* RMSE over the test set divided by the test values' standard deviation. */
static double nrmse(const dataset *ds, const double *pred) {
  double mean = 0, se = 0, var = 0;
  for (size_t i = 0; i < ds->nt; ++i) mean += ds->yt[i] / (double)ds->nt;
  for (size_t i = 0; i < ds->nt; ++i) {
    se += (pred[i] - ds->yt[i]) * (pred[i] - ds->yt[i]);
    var += (ds->yt[i] - mean) * (ds->yt[i] - mean);
  }
  return sqrt(se / var);
}

static const struct {
  const char *name;
  int id, shape;
} kernels[] = {{"cubic", SFDOPT_RBF_CUBIC, 0},
               {"thin_plate_spline", SFDOPT_RBF_THIN_PLATE_SPLINE, 0},
               {"multiquadric", SFDOPT_RBF_MULTIQUADRIC, 1},
               {"gaussian", SFDOPT_RBF_GAUSSIAN, 1}};

static void accuracy(const char *dir) {
  printf("  \"accuracy\": [\n");
  int first = 1;
  for (size_t p = 0; p < sizeof problems / sizeof problems[0]; ++p)
    for (int s = 0; s < 3; ++s) {
      const problem *pr = &problems[p];
      dataset ds;
      char name[64];
      make_data(pr, (size_t)pr->sizes[s], 1000, 1000 * (p + 1) + (uint64_t)s, &ds);
      snprintf(name, sizeof name, "acc_%s_%d", pr->name, pr->sizes[s]);
      write_data(dir, name, &ds);
      double *pred = malloc(ds.nt * sizeof(double));
      for (size_t k = 0; k < sizeof kernels / sizeof kernels[0]; ++k) {
        sfdopt_rbf *h = make_rbf(&ds, kernels[k].id);
        double eps = 1.0, loo = NAN, t0 = bench_now();
        int st = kernels[k].shape ? sfdopt_rbf_select_epsilon(h, ds.n, ds.x, ds.y, &eps, &loo)
                                  : sfdopt_rbf_fit(h, ds.n, ds.x, ds.y);
        double t1 = bench_now();
        if (st == SFDOPT_OK && !kernels[k].shape) st = sfdopt_rbf_loo_rms(h, &loo);
        if (st == SFDOPT_OK) st = sfdopt_rbf_predict_many(h, ds.nt, ds.xt, pred);
        if (st != SFDOPT_OK) {
          fprintf(stderr, "%s %s: %s\n", name, kernels[k].name, sfdopt_rbf_errmsg(h));
          exit(1);
        }
        printf("%s    {\"data\": \"%s\", \"problem\": \"%s\", \"n\": %zu, \"kernel\": \"%s\", "
               "\"epsilon\": %.17g, \"degree\": 1, \"nrmse\": %.10g, \"loo_rms\": %.6g, "
               "\"fit_seconds\": %.4g}",
               first ? "" : ",\n", name, pr->name, ds.n, kernels[k].name, eps,
               nrmse(&ds, pred), loo, t1 - t0);
        first = 0;
        sfdopt_rbf_destroy(h);
      }
      free(pred);
      free_data(&ds);
    }
  printf("\n  ],\n");
}

static void timing(const char *dir, int quick) {
  static const size_t sizes[] = {80, 500, 2000, 5000};
  printf("  \"timing\": [\n");
  for (int s = 0; s < (quick ? 3 : 4); ++s) {
    dataset ds;
    char name[64];
    const size_t n = sizes[s];
    make_data(&problems[2], n, 1000, 77 + (uint64_t)s, &ds);
    snprintf(name, sizeof name, "time_rosenbrock10_%zu", n);
    write_data(dir, name, &ds);
    double *pred = malloc(ds.nt * sizeof(double)), *e = malloc(n * sizeof(double));
    const int reps = n <= 500 ? 10 : n <= 2000 ? 3 : 1;
    double fit = HUGE_VAL, predict = HUGE_VAL, loo = HUGE_VAL;
    for (int r = 0; r < reps; ++r) {
      sfdopt_rbf *h = make_rbf(&ds, SFDOPT_RBF_THIN_PLATE_SPLINE);
      double t0 = bench_now();
      int st = sfdopt_rbf_fit(h, n, ds.x, ds.y);
      double t1 = bench_now();
      if (st == SFDOPT_OK) st = sfdopt_rbf_predict_many(h, ds.nt, ds.xt, pred);
      double t2 = bench_now();
      if (st == SFDOPT_OK) st = sfdopt_rbf_loo_errors(h, e);
      double t3 = bench_now();
      if (st != SFDOPT_OK) {
        fprintf(stderr, "%s: %s\n", name, sfdopt_rbf_errmsg(h));
        exit(1);
      }
      fit = fmin(fit, t1 - t0);
      predict = fmin(predict, t2 - t1);
      loo = fmin(loo, t3 - t2);
      sfdopt_rbf_destroy(h);
    }
    printf("%s    {\"data\": \"%s\", \"n\": %zu, \"d\": 10, \"kernel\": \"thin_plate_spline\", "
           "\"degree\": 1, \"n_predict\": %zu, \"repeats\": %d, \"fit_seconds\": %.4g, "
           "\"predict_seconds\": %.4g, \"loo_seconds\": %.4g, \"nrmse\": %.10g}",
           s ? ",\n" : "", name, n, ds.nt, reps, fit, predict, loo, nrmse(&ds, pred));
    free(pred);
    free(e);
    free_data(&ds);
  }
  printf("\n  ]\n");
}

int main(int argc, char **argv) {
  const char *dir = NULL;
  int quick = 0;
  for (int i = 1; i < argc; ++i) {
    if (!strcmp(argv[i], "--data") && i + 1 < argc) {
      dir = argv[++i];
    } else if (!strcmp(argv[i], "--quick")) {
      quick = 1;
    } else {
      fprintf(stderr, "usage: %s [--data DIR] [--quick]\n", argv[0]);
      return 2;
    }
  }
  const char *threads = getenv("OPENBLAS_NUM_THREADS");
  printf("{\n  \"library\": \"libsfdopt %s\",\n  \"openblas_num_threads\": \"%s\",\n",
         sfdopt_version_string(), threads ? threads : "unset (all cores)");
  accuracy(dir);
  timing(dir, quick);
  printf("}\n");
  return 0;
}
