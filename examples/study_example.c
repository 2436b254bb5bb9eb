/* The paper's optimisation study (../shared/spec/STUDY.md), end to end, in one
 * readable program: librotorsfd simulates, libsfdopt designs, fits and
 * optimises. For each fault state, chained as in the paper (misalignment
 * starts from the normal optimum, misalignment-rubbing from the
 * misalignment optimum):
 *   1. an optimal (maximin) Latin hypercube of designs (CS, Ka, mu_s), laid
 *      out linearly over the ranges of MODEL.md;
 *   2. one RK4 simulation per design, its 1X, 2X and 3X amplitudes;
 *   3. an RBF surrogate of their logarithms (2X and 3X span decades over the
 *      ranges; the logarithm keeps the relative error even), on the unit cube;
 *   4. validation on a second Latin hypercube: mean and maximum relative error;
 *   5. the optimum on the surrogate: SQP on 1X (normal state), NSGA-II on
 *      (1X, 2X, 3X) otherwise, with the design nearest the ideal point of
 *      the normalised Pareto front chosen;
 *   6. verification: the chosen design simulated, before beside after.
 * The simulations of a batch run on THREADS threads (default: one per core);
 * each thread owns its model and simulation and writes only its designs'
 * results, so the output is the same for any thread count. Without a report;
 * `rotorsfd study` is the full command.
 *
 *   study_example [DESIGNS (80) [VALIDATION (10) [SEED (1) [THREADS]]]] */
#define _POSIX_C_SOURCE 200809L /* sysconf */
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "rotorsfd/rotorsfd.h"
#include "rotorsfd/sfdopt.h"

enum { NV = 3, NH = 3 }; /* design variables; harmonics 1X, 2X, 3X */

/* MODEL.md's ranges of CS (m), Ka (N/m), mu_s (Pa s). */
static const double LO[NV] = {4e-5, 6e5, 0.005}, HI[NV] = {2e-4, 1e7, 0.05};

static rsfd_sfd_design design_at(const double u[NV]) {
  rsfd_sfd_design d;
  d.clearance = LO[0] + u[0] * (HI[0] - LO[0]);
  d.cage_stiffness = LO[1] + u[1] * (HI[1] - LO[1]);
  d.viscosity = LO[2] + u[2] * (HI[2] - LO[2]);
  return d;
}

static void unit_of(const rsfd_sfd_design *d, double u[NV]) {
  const double x[NV] = {d->clearance, d->cage_stiffness, d->viscosity};
  for (int j = 0; j < NV; ++j) u[j] = (x[j] - LO[j]) / (HI[j] - LO[j]);
}

/* The reference model in state st with design u: disk 1's 1X, 2X, 3X (m).
 * A design that fails (divergence, a damper touching) returns its status and
 * says why in why[0 .. RSFD_WHY); the study leaves it out. */
enum { RSFD_WHY = 256 };
static int simulate(rsfd_fault_state st, const double u[NV], double amp[NH], char *why) {
  const rsfd_sfd_design d = design_at(u);
  rsfd_model *m = NULL;
  rsfd_sim *s = NULL;
  int rc = rsfd_reference_create(&m, st, &d);
  if (rc == RSFD_OK) rc = rsfd_sim_create(&s, m);
  if (rc == RSFD_OK) rc = rsfd_sim_run(s);
  for (int k = 0; rc == RSFD_OK && k < NH; ++k)
    rc = rsfd_sim_harmonic(s, k + 1.0, RSFD_WINDOW_RECTANGULAR, &amp[k]);
  if (rc != RSFD_OK)
    snprintf(why, RSFD_WHY, "design (%g m, %g N/m, %g Pa s): %s", d.clearance,
             d.cage_stiffness, d.viscosity, s ? rsfd_sim_errmsg(s) : rsfd_strerror(rc));
  rsfd_sim_destroy(s);
  rsfd_model_destroy(m);
  return rc;
}

/* A batch of simulations: thread t of T takes designs t, t + T, ... and
 * writes only their rows of amp, rc and why. */
typedef struct batch {
  rsfd_fault_state st;
  size_t n, first, step;
  const double *u;
  double *amp;
  int *rc;
  char *why;
} batch;

static void *batch_worker(void *arg) {
  const batch *b = arg;
  for (size_t i = b->first; i < b->n; i += b->step)
    b->rc[i] = simulate(b->st, &b->u[NV * i], &b->amp[NH * i], &b->why[RSFD_WHY * i]);
  return NULL;
}

/* Simulates the n designs u on `threads` threads; amp (n x NH) and rc (n)
 * receive the results, failures are reported on stderr in design order.
 * Returns the number of designs that succeeded, or -1 if memory or threads
 * ran out. */
static long simulate_batch(rsfd_fault_state st, size_t n, const double *u, double *amp, int *rc,
                           int threads) {
  enum { MAXT = 64 };
  char *why = malloc(RSFD_WHY * (n ? n : 1));
  if (!why) return -1;
  pthread_t tid[MAXT];
  batch b[MAXT];
  const size_t T = threads < 1 ? 1 : threads > MAXT ? MAXT : (size_t)threads;
  size_t started = 0;
  for (size_t t = 0; t < T; ++t) {
    b[t] = (batch){st, n, t, T, u, amp, rc, why};
    if (t > 0 && pthread_create(&tid[t], NULL, batch_worker, &b[t]) != 0) break;
    started = t + 1;
  }
  if (started == T) batch_worker(&b[0]);
  for (size_t t = 1; t < started; ++t) pthread_join(tid[t], NULL);
  long ok = started == T ? 0 : -1;
  for (size_t i = 0; ok >= 0 && i < n; ++i) {
    if (rc[i] == RSFD_OK) ++ok;
    else fprintf(stderr, "  %s\n", &why[RSFD_WHY * i]);
  }
  free(why);
  return ok;
}

/* n designs of an optimal Latin hypercube in the unit cube. */
static int latin_hypercube(size_t n, uint64_t seed, double *u) {
  sfdopt_lhs *l;
  int rc = sfdopt_lhs_create(&l, n, NV);
  if (rc != SFDOPT_OK) return rc;
  if ((rc = sfdopt_lhs_set_seed(l, seed)) == SFDOPT_OK) rc = sfdopt_lhs_generate(l, u);
  if (rc != SFDOPT_OK) fprintf(stderr, "LHS: %s\n", sfdopt_lhs_errmsg(l));
  sfdopt_lhs_destroy(l);
  return rc;
}

/* Simulates the n designs u; the ones that succeed are packed into ok_u and
 * ln(amplitude) into ln_amp; their count into *n_ok. */
static int sample(rsfd_fault_state st, size_t n, const double *u, int threads, double *ok_u,
                  double *ln_amp, size_t *n_ok) {
  double *amp = malloc(sizeof(double) * NH * n);
  int *rc = malloc(sizeof(int) * n);
  if (!amp || !rc || simulate_batch(st, n, u, amp, rc, threads) < 0) {
    free(amp);
    free(rc);
    return -1;
  }
  *n_ok = 0;
  for (size_t i = 0; i < n; ++i) {
    if (rc[i] != RSFD_OK) continue;
    for (int j = 0; j < NV; ++j) ok_u[NV * *n_ok + j] = u[NV * i + j];
    for (int k = 0; k < NH; ++k) ln_amp[NH * *n_ok + k] = log(amp[NH * i + k]);
    ++*n_ok;
  }
  free(amp);
  free(rc);
  return 0;
}

/* Surrogate objectives on the unit cube: ln 1X (SQP, with its gradient)... */
static int ln_1x(void *rbf, const double *u, double *f, double *grad) {
  double y[NH], g[NV * NH];
  int rc = sfdopt_rbf_predict(rbf, u, y);
  if (rc == SFDOPT_OK && grad) rc = sfdopt_rbf_gradient(rbf, u, g);
  if (rc != SFDOPT_OK) return rc;
  *f = y[0];
  if (grad)
    for (int j = 0; j < NV; ++j) grad[j] = g[j * NH + 0]; /* d y_0 / d u_j */
  return 0;
}

/* ... and (ln 1X, ln 2X, ln 3X) for a whole NSGA-II offspring at once. */
static int ln_all(void *rbf, size_t n, const double *U, double *F, double *G) {
  (void)G;
  return sfdopt_rbf_predict_many(rbf, n, U, F);
}

/* min ln 1X by SQP from u (in/out). */
static int optimise_1x(const sfdopt_rbf *rbf, double u[NV]) {
  const double lo[NV] = {0, 0, 0}, hi[NV] = {1, 1, 1};
  sfdopt_sqp *q;
  double f;
  int rc = sfdopt_sqp_create(&q, NV, 0, 0);
  if (rc != SFDOPT_OK) return rc;
  rc = sfdopt_sqp_set_bounds(q, lo, hi);
  if (rc == SFDOPT_OK) rc = sfdopt_sqp_set_objective(q, ln_1x, 1, (void *)rbf);
  if (rc == SFDOPT_OK) rc = sfdopt_sqp_run(q, u, &f);
  printf("  SQP: %s after %zu iterations, %zu surrogate evaluations\n",
         sfdopt_sqp_reason_to_string(sfdopt_sqp_termination(q)), sfdopt_sqp_iterations(q),
         sfdopt_sqp_evaluations(q));
  if (rc != SFDOPT_OK) fprintf(stderr, "SQP: %s\n", sfdopt_sqp_errmsg(q));
  sfdopt_sqp_destroy(q);
  return rc;
}

/* NSGA-II on (ln 1X, ln 2X, ln 3X) with the paper's settings; u receives the
 * front's design nearest the ideal point once each objective is scaled to
 * [0, 1] over the front. */
static int optimise_all(const sfdopt_rbf *rbf, uint64_t seed, double u[NV]) {
  const double lo[NV] = {0, 0, 0}, hi[NV] = {1, 1, 1};
  sfdopt_nsga2 *g;
  int rc = sfdopt_nsga2_create(&g, NV, NH, 0);
  if (rc != SFDOPT_OK) return rc;
  const struct { sfdopt_nsga2_param p; double v; } opt[] = {
      {SFDOPT_NSGA2_POPULATION, 40}, {SFDOPT_NSGA2_GENERATIONS, 200},
      {SFDOPT_NSGA2_CROSSOVER_PROB, 0.9}, {SFDOPT_NSGA2_ETA_C, 10}, {SFDOPT_NSGA2_ETA_M, 20}};
  for (size_t i = 0; rc == SFDOPT_OK && i < sizeof opt / sizeof opt[0]; ++i)
    rc = sfdopt_nsga2_set(g, opt[i].p, opt[i].v);
  if (rc == SFDOPT_OK) rc = sfdopt_nsga2_set_bounds(g, lo, hi);
  if (rc == SFDOPT_OK) rc = sfdopt_nsga2_set_seed(g, seed);
  if (rc == SFDOPT_OK) rc = sfdopt_nsga2_set_batch_objective(g, ln_all, (void *)rbf);
  if (rc == SFDOPT_OK) rc = sfdopt_nsga2_run(g);
  if (rc != SFDOPT_OK) {
    fprintf(stderr, "NSGA-II: %s\n", sfdopt_nsga2_errmsg(g));
    sfdopt_nsga2_destroy(g);
    return rc;
  }
  const size_t nf = sfdopt_nsga2_front_size(g), *front = sfdopt_nsga2_front(g);
  const double *X = sfdopt_nsga2_population_x(g), *F = sfdopt_nsga2_population_f(g);
  double fmin[NH], fmax[NH], best = INFINITY;
  for (int k = 0; k < NH; ++k) fmin[k] = INFINITY, fmax[k] = -INFINITY;
  for (size_t i = 0; i < nf; ++i)
    for (int k = 0; k < NH; ++k) {
      fmin[k] = fmin[k] < F[NH * front[i] + k] ? fmin[k] : F[NH * front[i] + k];
      fmax[k] = fmax[k] > F[NH * front[i] + k] ? fmax[k] : F[NH * front[i] + k];
    }
  for (size_t i = 0; i < nf; ++i) {
    double d2 = 0;
    for (int k = 0; k < NH; ++k) {
      const double span = fmax[k] - fmin[k];
      const double z = span > 0 ? (F[NH * front[i] + k] - fmin[k]) / span : 0.0;
      d2 += z * z;
    }
    if (d2 < best) {
      best = d2;
      for (int j = 0; j < NV; ++j) u[j] = X[NV * front[i] + j];
    }
  }
  printf("  NSGA-II: %zu designs on the first front, %llu surrogate evaluations\n", nf,
         (unsigned long long)sfdopt_nsga2_evaluations(g));
  sfdopt_nsga2_destroy(g);
  return SFDOPT_OK;
}

/* Step 4: the surrogate against simulations of the validation designs V
 * (okV, lnA: scratch for nval designs). */
static int validate(rsfd_fault_state st, const sfdopt_rbf *rbf, size_t nval, const double *V,
                    int threads, double *okV, double *lnA) {
  size_t nv;
  if (sample(st, nval, V, threads, okV, lnA, &nv) != 0) return -1;
  double emean[NH] = {0}, emax[NH] = {0};
  for (size_t i = 0; i < nv; ++i) {
    double y[NH];
    if (sfdopt_rbf_predict(rbf, &okV[NV * i], y) != SFDOPT_OK) return -1;
    for (int k = 0; k < NH; ++k) {
      const double a = exp(lnA[NH * i + k]), e = fabs(exp(y[k]) - a) / a;
      emean[k] += e;
      emax[k] = e > emax[k] ? e : emax[k];
    }
  }
  for (int k = 0; k < NH; ++k)
    printf("  surrogate %dX on %zu validation designs: mean error %.2f%%, max %.2f%%\n", k + 1,
           nv, nv ? 100 * emean[k] / (double)nv : NAN, 100 * emax[k]);
  return 0;
}

/* Step 6: the design u0 the state started from beside its optimum u. */
static int verify(rsfd_fault_state st, const double u0[NV], const double u[NV], int threads) {
  const double both[2 * NV] = {u0[0], u0[1], u0[2], u[0], u[1], u[2]};
  double amp[2 * NH];
  int rc[2];
  if (simulate_batch(st, 2, both, amp, rc, threads) != 2) return 1;
  const double *before = amp, *after = amp + NH;
  const rsfd_sfd_design d0 = design_at(u0), d1 = design_at(u);
  printf("  before: CS %.3g m, Ka %.3g N/m, mu_s %.3g Pa s\n", d0.clearance, d0.cage_stiffness,
         d0.viscosity);
  printf("  after:  CS %.3g m, Ka %.3g N/m, mu_s %.3g Pa s\n", d1.clearance, d1.cage_stiffness,
         d1.viscosity);
  for (int k = 0; k < NH; ++k)
    printf("  %dX: %.4g m -> %.4g m (%+.1f%%)\n", k + 1, before[k], after[k],
           100 * (after[k] - before[k]) / before[k]);
  return 0;
}

/* Steps 2-6 for one fault state, on the designs U (n) and V (nval); u holds
 * the design the state starts from and receives its optimum. okU, Y:
 * scratch for n designs. */
static int study_designs(rsfd_fault_state st, size_t n, const double *U, size_t nval,
                         const double *V, uint64_t seed, int threads, double *okU, double *Y,
                         double u[NV]) {
  size_t nok;
  if (sample(st, n, U, threads, okU, Y, &nok) != 0) return -1;
  printf("  %zu of %zu designs simulated\n", nok, n);
  const double ulo[NV] = {0, 0, 0}, uhi[NV] = {1, 1, 1};
  sfdopt_rbf *rbf;
  int rc = sfdopt_rbf_create(&rbf, NV, NH); /* thin-plate spline, linear tail */
  if (rc != SFDOPT_OK) return rc;
  rc = sfdopt_rbf_set_bounds(rbf, ulo, uhi);
  if (rc == SFDOPT_OK) rc = sfdopt_rbf_fit(rbf, nok, okU, Y);
  if (rc != SFDOPT_OK) fprintf(stderr, "RBF: %s\n", sfdopt_rbf_errmsg(rbf));
  /* the fit is done with okU and Y: validation reuses them as scratch */
  if (rc == SFDOPT_OK && nval <= n) rc = validate(st, rbf, nval, V, threads, okU, Y);
  const double u0[NV] = {u[0], u[1], u[2]};
  if (rc == SFDOPT_OK)
    rc = st == RSFD_STATE_NORMAL ? optimise_1x(rbf, u) : optimise_all(rbf, seed, u);
  sfdopt_rbf_destroy(rbf);
  return rc != SFDOPT_OK ? rc : verify(st, u0, u, threads);
}

/* One fault state: its designs (step 1), then the rest. */
static int study_state(rsfd_fault_state st, size_t n, size_t nval, uint64_t seed, int threads,
                       double u[NV]) {
  printf("%s\n", rsfd_fault_state_name(st));
  double *U = malloc(sizeof(double) * NV * (n + nval)), *okU = malloc(sizeof(double) * NV * n);
  double *Y = malloc(sizeof(double) * NH * n);
  int rc = (U && okU && Y) ? SFDOPT_OK : SFDOPT_ENOMEM;
  if (rc == SFDOPT_OK) rc = latin_hypercube(n, seed, U);
  if (rc == SFDOPT_OK) rc = latin_hypercube(nval, seed + 1000, U + NV * n);
  if (rc == SFDOPT_OK)
    rc = study_designs(st, n, U, nval, U + NV * n, seed, threads, okU, Y, u);
  free(U);
  free(okU);
  free(Y);
  return rc;
}

int main(int argc, char **argv) {
  const long n = argc > 1 ? atol(argv[1]) : 80, nval = argc > 2 ? atol(argv[2]) : 10;
  const long long seed = argc > 3 ? atoll(argv[3]) : 1;
  const long cores = sysconf(_SC_NPROCESSORS_ONLN);
  const long threads = argc > 4 ? atol(argv[4]) : (cores > 0 ? cores : 1);
  if (n < 8 || nval < 1 || nval > n || seed < 0 || threads < 1 || threads > 64) {
    fprintf(stderr, "usage: study_example [DESIGNS >= 8 [VALIDATION 1..DESIGNS [SEED >= 0 "
                    "[THREADS 1..64]]]]\n");
    return 2;
  }
  const rsfd_sfd_design d = rsfd_reference_initial_design();
  double u[NV];
  unit_of(&d, u); /* the paper's initial design; each state's optimum starts the next */
  const rsfd_fault_state states[] = {RSFD_STATE_NORMAL, RSFD_STATE_MISALIGNMENT,
                                     RSFD_STATE_MISALIGNMENT_RUBBING};
  for (int i = 0; i < 3; ++i)
    if (study_state(states[i], (size_t)n, (size_t)nval, (uint64_t)seed, (int)threads, u) != 0)
      return 1;
  return 0;
}
