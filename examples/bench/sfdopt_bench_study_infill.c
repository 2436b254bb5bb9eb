/* Benchmark of the study engine's infill rounds (docs/sfdopt-study.md,
 * "Infill"): designs until the surrogate of one objective is within the
 * target on the validation designs, and how far it then is from the
 * function, by each infill criterion (SFDOPT_STUDY_INFILL_EPE, _VARIANCE)
 * and by fixed maximin Latin hypercubes fitted once (a ladder of sizes n0,
 * n0 + 6, ...: the first that meets the target), over 11 seeds (median and
 * range). Every run: the engine's defaults (RBF and GP candidates by
 * leave-one-out), 20 validation designs (the same for every method of a
 * seed), rounds of 6 designs while the largest relative validation error is
 * above 2%. Measured:
 *   - "reached": seeds whose validation error met the target within
 *     n0 + budget designs;
 *   - "designs": training designs when it was met (n0 + budget if not);
 *   - "validation_max": the largest relative error on the 20 validation
 *     designs then (the stop rule's measure);
 *   - "test_max", "test_rms": relative errors then on 2,000 uniform random
 *     points that no run sees: the honest measure, as the stop rule looks
 *     at the validation designs.
 * Problems, positive everywhere so that their logarithm can be fitted:
 *   - peak: 1 + 4 exp(-|x - (0.3, 0.7)|^2 / (2 0.12^2)) on [0, 1]^2 (narrow);
 *   - branin on [-5, 10] x [0, 15] (Jones et al. 1998), 0.398 to 308;
 *   - hartmann3 + 4 on [0, 1]^3 (Jones et al. 1998, table 1), 0.14 to 4.
 * Prints JSON on stdout.
 *
 *   sfdopt_bench_study_infill [--quick]
 *
 * --quick: 3 seeds, peak and branin only, the ladder in steps of 18. */
#define _POSIX_C_SOURCE 199309L /* clock_gettime */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rotorsfd/sfdopt/study.h"
#include "rotorsfd/sfdopt/version.h"

#include "bench_util.h"

#define PI 3.14159265358979323846
enum { SEEDS = 11, TEST = 2000, VALIDATION = 20, BATCH = 6 };
#define TARGET 0.02

typedef struct problem {
  const char *name;
  size_t d, n0, budget;
  double lo[3], hi[3];
  double (*f)(const double *x);
} problem;

static double peak(const double *x) {
  const double a = x[0] - 0.3, b = x[1] - 0.7;
  return 1 + 4 * exp(-(a * a + b * b) / (2 * 0.12 * 0.12));
}

static double branin(const double *x) {
  const double b = 5.1 / (4 * PI * PI), c = 5 / PI, t = 1 / (8 * PI);
  const double u = x[1] - b * x[0] * x[0] + c * x[0] - 6;
  return u * u + 10 * (1 - t) * cos(x[0]) + 10;
}

static double hartmann3(const double *x) {
  static const double A[4][3] = {{3, 10, 30}, {0.1, 10, 35}, {3, 10, 30}, {0.1, 10, 35}};
  static const double P[4][3] = {{0.3689, 0.1170, 0.2673},
                                 {0.4699, 0.4387, 0.7470},
                                 {0.1091, 0.8732, 0.5547},
                                 {0.0381, 0.5743, 0.8828}};
  static const double al[4] = {1, 1.2, 3, 3.2};
  double s = 0;
  for (int i = 0; i < 4; ++i) {
    double e = 0;
    for (int j = 0; j < 3; ++j) e += A[i][j] * (x[j] - P[i][j]) * (x[j] - P[i][j]);
    s += al[i] * exp(-e);
  }
  return 4 - s;
}

static int eval(void *ud, int phase, size_t n, const double *x, double *y, double *c,
                int *status, char *why, size_t why_size) {
  (void)phase, (void)c, (void)why, (void)why_size;
  const problem *p = ud;
  for (size_t i = 0; i < n; ++i) {
    y[i] = p->f(&x[p->d * i]);
    status[i] = 0;
  }
  return 0;
}

typedef struct outcome {
  double designs, val_max, test_max, test_rms;
} outcome;

/* One study: criterion c (an sfdopt_study_infill_criterion) from n0
 * designs, or c < 0 a fixed hypercube of n designs without infill. */
static int run(const problem *p, uint64_t seed, int c, size_t n, const double *test,
               const double *truth, outcome *o) {
  sfdopt_study *h;
  if (sfdopt_study_create(&h, p->d, 1) != SFDOPT_OK) return -1;
  int rc = SFDOPT_OK;
  for (size_t j = 0; rc == SFDOPT_OK && j < p->d; ++j)
    rc = sfdopt_study_set_variable(h, j, NULL, p->lo[j], p->hi[j], SFDOPT_STUDY_LINEAR);
  const struct {
    sfdopt_study_param p;
    double v;
  } opt[] = {{SFDOPT_STUDY_SAMPLES, (double)(c < 0 ? n : p->n0)},
             {SFDOPT_STUDY_VALIDATION, VALIDATION},
             {SFDOPT_STUDY_INFILL_BUDGET, c < 0 ? 0 : (double)p->budget},
             {SFDOPT_STUDY_INFILL_BATCH, BATCH},
             {SFDOPT_STUDY_INFILL_TARGET, TARGET},
             {SFDOPT_STUDY_INFILL_CRITERION, c < 0 ? 0 : c},
             {SFDOPT_STUDY_SENSITIVITY_POINTS, 0}};
  for (size_t i = 0; rc == SFDOPT_OK && i < sizeof opt / sizeof opt[0]; ++i)
    rc = sfdopt_study_set(h, opt[i].p, opt[i].v);
  if (rc == SFDOPT_OK) rc = sfdopt_study_set_seed(h, seed);
  if (rc == SFDOPT_OK) rc = sfdopt_study_set_evaluator(h, eval, (void *)p);
  if (rc == SFDOPT_OK) rc = sfdopt_study_run(h);
  double v = NAN;
  if (rc == SFDOPT_OK)
    rc = sfdopt_study_surrogate_get(h, 0, SFDOPT_STUDY_SURROGATE_VALIDATION_MAX, &v);
  if (rc != SFDOPT_OK) {
    fprintf(stderr, "sfdopt_bench_study_infill: %s seed %llu: %s\n", p->name,
            (unsigned long long)seed, sfdopt_study_errmsg(h));
    sfdopt_study_destroy(h);
    return -1;
  }
  o->designs = (double)sfdopt_study_design_count(h, SFDOPT_STUDY_PHASE_DESIGNS);
  o->val_max = v;
  double top = 0, sum = 0;
  for (size_t i = 0; i < TEST; ++i) {
    double y;
    if (sfdopt_study_predict(h, &test[p->d * i], &y) != SFDOPT_OK) y = NAN;
    const double e = fabs(y - truth[i]) / fabs(truth[i]);
    top = fmax(top, e);
    sum += e * e;
  }
  o->test_max = top;
  o->test_rms = sqrt(sum / TEST);
  sfdopt_study_destroy(h);
  return 0;
}

static void summary(const char *name, double *v, int ns, int last) {
  const double lo = v[0], hi = v[0];
  double mn = lo, mx = hi;
  for (int s = 1; s < ns; ++s) mn = fmin(mn, v[s]), mx = fmax(mx, v[s]);
  printf("\"%s\": {\"median\": %.4g, \"min\": %.4g, \"max\": %.4g}%s", name,
         bench_median(v, (size_t)ns), mn, mx, last ? "" : ", ");
}

int main(int argc, char **argv) {
  int quick = 0;
  for (int a = 1; a < argc; ++a) quick |= !strcmp(argv[a], "--quick");
  const int ns = quick ? 3 : SEEDS;
  const problem probs[] = {
      {"peak", 2, 12, 60, {0, 0}, {1, 1}, peak},
      {"branin", 2, 12, 60, {-5, 0}, {10, 15}, branin},
      {"hartmann3", 3, 16, 90, {0, 0, 0}, {1, 1, 1}, hartmann3},
  };
  const int np = quick ? 2 : (int)(sizeof probs / sizeof probs[0]);
  static const char *const METHOD[3] = {"epe", "variance", "fixed_lhs"};
  printf("{\n  \"benchmark\": \"sfdopt_study infill\",\n  \"sfdopt_version\": \"%s\",\n",
         sfdopt_version_string());
  printf("  \"seeds\": %d, \"validation\": %d, \"test_points\": %d, \"batch\": %d, "
         "\"target\": %g,\n  \"problems\": [\n", ns, VALIDATION, TEST, BATCH, TARGET);
  for (int ip = 0; ip < np; ++ip) {
    const problem *p = &probs[ip];
    const double t0 = bench_now();
    double *test = malloc(sizeof *test * p->d * TEST), *truth = malloc(sizeof *truth * TEST);
    if (!test || !truth) return 1;
    uint64_t r = 0x9e3779b97f4a7c15ull; /* a fixed test set, xorshift64 */
    for (size_t i = 0; i < TEST; ++i) {
      for (size_t j = 0; j < p->d; ++j) {
        r ^= r << 13, r ^= r >> 7, r ^= r << 17;
        const double u = (double)(r >> 11) / 9007199254740992.0;
        test[p->d * i + j] = p->lo[j] + u * (p->hi[j] - p->lo[j]);
      }
      truth[i] = p->f(&test[p->d * i]);
    }
    printf("    {\"name\": \"%s\", \"dims\": %zu, \"initial\": %zu, \"budget\": %zu,\n", p->name,
           p->d, p->n0, p->budget);
    for (int m = 0; m < 3; ++m) {
      double d[SEEDS], vm[SEEDS], tm[SEEDS], tr[SEEDS];
      int reached = 0;
      for (int s = 0; s < ns; ++s) {
        outcome o;
        const uint64_t seed = 1000 + (uint64_t)s;
        if (m < 2) {
          if (run(p, seed, m, 0, test, truth, &o)) return 1;
        } else { /* the ladder, to the first size that meets the target */
          const size_t step = quick ? 3 * BATCH : BATCH;
          for (size_t n = p->n0;; n += step) {
            if (n > p->n0 + p->budget) n = p->n0 + p->budget;
            if (run(p, seed, -1, n, test, truth, &o)) return 1;
            if (o.val_max <= TARGET || n == p->n0 + p->budget) break;
          }
        }
        reached += o.val_max <= TARGET;
        d[s] = o.designs, vm[s] = o.val_max, tm[s] = o.test_max, tr[s] = o.test_rms;
      }
      printf("      \"%s\": {\"reached\": %d, ", METHOD[m], reached);
      summary("designs", d, ns, 0);
      summary("validation_max", vm, ns, 0);
      summary("test_max", tm, ns, 0);
      summary("test_rms", tr, ns, 1);
      printf("},\n");
    }
    printf("      \"seconds\": %.3g}%s\n", bench_now() - t0, ip + 1 < np ? "," : "");
    free(test), free(truth);
  }
  printf("  ]\n}\n");
  return 0;
}
