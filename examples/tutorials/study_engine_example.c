/* libsfdopt's study engine (rotorsfd/sfdopt/study.h, docs/sfdopt-study.md)
 * driving a closed-form "simulator" whose optimum is known: the closed
 * cylindrical tank of least surface area that holds at least 1 m^3.
 *
 *   variables  r (radius, m) in [0.2, 2], h (height, m) in [0.2, 4], both laid
 *              out logarithmically;
 *   objective  the area A = 2 pi r^2 + 2 pi r h (m^2);
 *   constraint the volume V = pi r^2 h >= 1 m^3;
 *   monitor    the aspect ratio h / r.
 *
 * On the constraint A(r) = 2 pi r^2 + 2 / r, least where dA/dr = 0:
 * r* = (1 / (2 pi))^(1/3) = 0.5419 m, h* = 2 r* = 1.0839 m, A* = 6 pi r*^2 =
 * 5.5358 m^2. The study knows none of this: it sees designs go into the
 * callback and values come out. It prints each step's results and exits
 * non-zero if the verified optimum is not within 3% of (r*, h*) in each
 * variable and 0.2% of A*, or does not meet the constraint (within a
 * relative 1e-6, as the engine judges it).
 *
 *   study_engine_example [DESIGNS (30) [SEED (1)]] */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <rotorsfd/sfdopt/rbf.h>
#include <rotorsfd/sfdopt/study.h>

#define PI 3.14159265358979323846
enum { AREA, VOLUME, ASPECT, N_OUT };

/* The "simulator": a batch of n designs, rows independent (a host would run
 * them on its threads, MPI ranks or job queue). */
static int tank(void *ud, int phase, size_t n, const double *x, double *y, double *c,
                int *status, char *why, size_t why_size) {
  (void)ud, (void)phase, (void)c, (void)why, (void)why_size;
  for (size_t i = 0; i < n; ++i) {
    const double r = x[2 * i], h = x[2 * i + 1];
    y[N_OUT * i + AREA] = 2 * PI * r * r + 2 * PI * r * h;
    y[N_OUT * i + VOLUME] = PI * r * r * h;
    y[N_OUT * i + ASPECT] = h / r;
    status[i] = 0;
  }
  return 0;
}

static int progress(void *ud, int step, int done) {
  (void)ud;
  if (done) printf("  step %d (%s) done\n", step, sfdopt_study_step_name(step));
  return 0;
}

static void print_design(const char *what, const double *x, const double *y) {
  printf("%s r = %.4f m, h = %.4f m: A = %.4f m^2, V = %.4f m^3, h/r = %.3f\n", what, x[0], x[1],
         y[AREA], y[VOLUME], y[ASPECT]);
}

int main(int argc, char **argv) {
  const int designs = argc > 1 ? atoi(argv[1]) : 30;
  const unsigned long long seed = argc > 2 ? strtoull(argv[2], NULL, 10) : 1;
  sfdopt_study *h;
  int rc = sfdopt_study_create(&h, 2, N_OUT);
  if (rc != SFDOPT_OK) return 1;
  const double start[2] = {1, 1}; /* A = 12.57 m^2, V = 3.14 m^3 */
  if ((rc = sfdopt_study_set_variable(h, 0, "r", 0.2, 2, SFDOPT_STUDY_LOG)) ||
      (rc = sfdopt_study_set_variable(h, 1, "h", 0.2, 4, SFDOPT_STUDY_LOG)) ||
      (rc = sfdopt_study_set_output(h, AREA, "area", SFDOPT_STUDY_OBJECTIVE, 0, 1, 0)) ||
      (rc = sfdopt_study_set_output(h, VOLUME, "volume", SFDOPT_STUDY_LOWER, 1, 0, 0)) ||
      (rc = sfdopt_study_set_output(h, ASPECT, "h/r", SFDOPT_STUDY_MONITOR, 0, 0, 0)) ||
      (rc = sfdopt_study_set(h, SFDOPT_STUDY_SAMPLES, designs)) ||
      (rc = sfdopt_study_set_seed(h, seed)) || (rc = sfdopt_study_set_start(h, start)) ||
      (rc = sfdopt_study_set_evaluator(h, tank, NULL)) ||
      (rc = sfdopt_study_set_progress_callback(h, progress, NULL)) ||
      (rc = sfdopt_study_run(h))) {
    fprintf(stderr, "study_engine_example: %s (%s)\n", sfdopt_study_errmsg(h),
            sfdopt_strerror(rc));
    sfdopt_study_destroy(h);
    return 1;
  }
  double v;
  sfdopt_study_result(h, SFDOPT_STUDY_RESULT_LHS_MIN_DISTANCE, &v);
  printf("%zu training designs (maximin distance %.3f in the unit cube), %zu validation designs\n",
         sfdopt_study_design_count(h, SFDOPT_STUDY_PHASE_DESIGNS), v,
         sfdopt_study_design_count(h, SFDOPT_STUDY_PHASE_VALIDATION));
  for (size_t k = 0; k < N_OUT; ++k) {
    const char *name;
    double kernel, tr, map, loo, val;
    sfdopt_study_get_output(h, k, &name, NULL, NULL, NULL, NULL);
    sfdopt_study_surrogate_get(h, k, SFDOPT_STUDY_SURROGATE_KERNEL, &kernel);
    sfdopt_study_surrogate_get(h, k, SFDOPT_STUDY_SURROGATE_TRANSFORM, &tr);
    sfdopt_study_surrogate_get(h, k, SFDOPT_STUDY_SURROGATE_INPUT_MAP, &map);
    sfdopt_study_surrogate_get(h, k, SFDOPT_STUDY_SURROGATE_LOO_MEAN, &loo);
    sfdopt_study_surrogate_get(h, k, SFDOPT_STUDY_SURROGATE_VALIDATION_MAX, &val);
    printf("surrogate of %-6s kernel %d, output %s, inputs %s: LOO mean %.2e, validation max "
           "%.2e\n", name, (int)kernel, sfdopt_study_fit_name((int)tr),
           sfdopt_study_fit_name((int)map), loo, val);
  }
  sfdopt_study_result(h, SFDOPT_STUDY_RESULT_OPTIMISER, &v);
  printf("%s: %s\n", sfdopt_study_optimiser_name((int)v), sfdopt_study_termination(h));
  double x0[2], y0[N_OUT], x[2], y[N_OUT], p[N_OUT];
  int met;
  sfdopt_study_design(h, SFDOPT_STUDY_PHASE_VERIFICATION, 0, x0, y0, NULL, NULL);
  sfdopt_study_design(h, SFDOPT_STUDY_PHASE_VERIFICATION, 1, x, y, p, NULL);
  sfdopt_study_design_feasible(h, SFDOPT_STUDY_PHASE_VERIFICATION, 1, &met);
  print_design("start:  ", x0, y0);
  print_design("optimum:", x, y);
  printf("predicted at the optimum: A = %.4f m^2, V = %.4f m^3; constraint %s\n", p[AREA],
         p[VOLUME], met == 1 ? "met" : "NOT met");
  const double rs = cbrt(1 / (2 * PI)), hs = 2 * rs, As = 6 * PI * rs * rs;
  printf("known optimum:  r = %.4f m, h = %.4f m: A = %.4f m^2\n", rs, hs, As);
  const int ok = fabs(x[0] - rs) <= 0.03 * rs && fabs(x[1] - hs) <= 0.03 * hs &&
                 fabs(y[AREA] - As) <= 2e-3 * As && met == 1;
  printf("%s\n", ok ? "the verified optimum is the known one" : "FAILED: the verified optimum is "
                                                               "not within tolerance");
  sfdopt_study_destroy(h);
  return ok ? 0 : 1;
}
