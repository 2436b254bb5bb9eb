/* Concurrent handles: four threads at once, each on its own handle, give the
 * results one thread gives alone, bit for bit. CI runs it under
 * ThreadSanitizer (.ci/run), which reports any data race between the
 * handles (shared state in the libraries, or a const model written to); in
 * the other builds it checks the results alone.
 *   - librotorsfd: simulations created from one shared const model, half
 *     directly (rsfd_sim_create reads it concurrently), half from a clone
 *     made on the thread (rsfd_model_clone), over all three integrators;
 *   - libsfdopt: a Latin hypercube, an RBF surrogate and a GP fitted and
 *     evaluated, and a short NSGA-II run per thread.
 * Exit status 0 when every thread matched, 1 otherwise. */
#define _POSIX_C_SOURCE 200809L
#include <pthread.h>
#include <stdio.h>
#include <string.h>

#include "rotorsfd/reference.h"
#include "rotorsfd/sfdopt/gp.h"
#include "rotorsfd/sfdopt/infill.h"
#include "rotorsfd/sfdopt/lhs.h"
#include "rotorsfd/sfdopt/nsga2.h"
#include "rotorsfd/sfdopt/rbf.h"
#include "rotorsfd/sim.h"
#include "rotorsfd/status.h"

#define THREADS 4
#define STEPS_PER_REV 64
#define REVS 4
#define SAMPLES (STEPS_PER_REV * REVS)
#define LHS_N 12
#define LHS_D 3
#define NSGA_VARS 2

/* What one thread computes; compared with memcmp against the serial run. */
typedef struct result { /* eight ints last: no padding bytes for memcmp */
  double response[SAMPLES];
  double lhs[LHS_N * LHS_D];
  double rbf[LHS_N];
  double gp[2 * LHS_N]; /* means, then variances */
  double infill[2 * LHS_D]; /* a believer batch of 2 on that GP */
  double front[8 * 2];
  int sim_status;
  int status[7]; /* the last unused */
} result;

typedef struct job {
  const rsfd_model *model; /* shared, never written */
  int index;               /* picks the integrator and whether to clone */
  result out;
} job;

static int simulate(const rsfd_model *shared, int index, result *r)
{
  rsfd_model *own = NULL;
  const rsfd_model *m = shared;
  if (index % 2) {
    if (rsfd_model_clone(shared, &own) != RSFD_OK) return -1;
    m = own;
  }
  rsfd_sim *s = NULL;
  int st = rsfd_sim_create(&s, m);
  rsfd_model_destroy(own);
  if (st != RSFD_OK) return -1;
  rsfd_sim_set(s, RSFD_SIM_INTEGRATOR, (double)(index % 3));
  rsfd_sim_set(s, RSFD_SIM_STEPS_PER_REV, STEPS_PER_REV);
  rsfd_sim_set(s, RSFD_SIM_TRANSIENT_REVS, 1);
  rsfd_sim_set(s, RSFD_SIM_RECORD_REVS, REVS);
  r->sim_status = rsfd_sim_run(s);
  const double *d;
  size_t n;
  if (rsfd_sim_record_data(s, 0, RSFD_CHANNEL_Y, &d, &n) == RSFD_OK && n == SAMPLES)
    memcpy(r->response, d, sizeof r->response);
  rsfd_sim_destroy(s);
  return 0;
}

static int zdt1(void *userdata, const double *x, double *f, double *g)
{
  (void)userdata;
  (void)g;
  f[0] = x[0];
  f[1] = (1 + 9 * x[1]) * (1 - x[0] / (1 + 9 * x[1]));
  return 0;
}

static int optimise(result *r)
{
  sfdopt_lhs *h = NULL;
  if (sfdopt_lhs_create(&h, LHS_N, LHS_D) != SFDOPT_OK) return -1;
  sfdopt_lhs_set_seed(h, 7);
  r->status[0] = sfdopt_lhs_generate(h, r->lhs);
  sfdopt_lhs_destroy(h);

  sfdopt_rbf *f = NULL;
  if (sfdopt_rbf_create(&f, LHS_D, 1) != SFDOPT_OK) return -1;
  double y[LHS_N];
  for (int i = 0; i < LHS_N; i++)
    y[i] = r->lhs[i * LHS_D] + 2 * r->lhs[i * LHS_D + 1] * r->lhs[i * LHS_D + 2];
  r->status[1] = sfdopt_rbf_fit(f, LHS_N, r->lhs, y);
  if (r->status[1] == SFDOPT_OK) sfdopt_rbf_predict_many(f, LHS_N, r->lhs, r->rbf);
  sfdopt_rbf_destroy(f);

  sfdopt_gp *k = NULL;
  if (sfdopt_gp_create(&k, LHS_D, 1) != SFDOPT_OK) return -1;
  sfdopt_gp_set(k, SFDOPT_GP_STARTS, 3);
  sfdopt_gp_set_seed(k, 5);
  r->status[3] = sfdopt_gp_fit(k, LHS_N, r->lhs, y);
  if (r->status[3] == SFDOPT_OK)
    r->status[4] = sfdopt_gp_predict_many(k, LHS_N, r->lhs, r->gp, r->gp + LHS_N, NULL);
  sfdopt_infill *in = NULL;
  if (sfdopt_infill_create(&in, LHS_D) != SFDOPT_OK) return -1;
  sfdopt_infill_set_seed(in, 3);
  sfdopt_infill_set(in, SFDOPT_INFILL_CANDIDATES, 50);
  if (r->status[3] == SFDOPT_OK)
    r->status[5] = sfdopt_infill_select(in, k, LHS_N, r->lhs, y, 2, r->infill);
  sfdopt_infill_destroy(in);
  sfdopt_gp_destroy(k);

  sfdopt_nsga2 *g = NULL;
  if (sfdopt_nsga2_create(&g, NSGA_VARS, 2, 0) != SFDOPT_OK) return -1;
  const double lo[NSGA_VARS] = {0, 0}, hi[NSGA_VARS] = {1, 1};
  sfdopt_nsga2_set_bounds(g, lo, hi);
  sfdopt_nsga2_set(g, SFDOPT_NSGA2_POPULATION, 8);
  sfdopt_nsga2_set(g, SFDOPT_NSGA2_GENERATIONS, 10);
  sfdopt_nsga2_set_seed(g, 11);
  sfdopt_nsga2_set_objective(g, zdt1, NULL);
  r->status[2] = sfdopt_nsga2_run(g);
  if (r->status[2] == SFDOPT_OK) memcpy(r->front, sfdopt_nsga2_population_f(g), sizeof r->front);
  sfdopt_nsga2_destroy(g);
  return 0;
}

static int work(const rsfd_model *m, int index, result *r)
{
  memset(r, 0, sizeof *r);
  if (simulate(m, index, r) != 0) return -1;
  return optimise(r);
}

static void *thread_main(void *arg)
{
  job *j = arg;
  return work(j->model, j->index, &j->out) == 0 ? NULL : arg;
}

int main(void)
{
  rsfd_model *m = NULL;
  if (rsfd_reference_create(&m, RSFD_STATE_MISALIGNMENT, NULL) != RSFD_OK) {
    fprintf(stderr, "test_concurrent_handles: no reference model\n");
    return 1;
  }
  /* the serial results, one per integrator / clone choice */
  static result expect[THREADS];
  static job jobs[THREADS];
  int fails = 0;
  for (int i = 0; i < THREADS; i++)
    if (work(m, i, &expect[i]) != 0 || expect[i].sim_status != RSFD_OK ||
        expect[i].status[5] != SFDOPT_OK) {
      fprintf(stderr, "test_concurrent_handles: serial run %d failed (status %d)\n", i,
              expect[i].sim_status);
      fails++;
    }
  pthread_t tid[THREADS];
  for (int i = 0; i < THREADS; i++) {
    jobs[i].model = m;
    jobs[i].index = i;
    if (pthread_create(&tid[i], NULL, thread_main, &jobs[i]) != 0) {
      fprintf(stderr, "test_concurrent_handles: cannot start thread %d\n", i);
      return 1;
    }
  }
  for (int i = 0; i < THREADS; i++) {
    void *ret;
    pthread_join(tid[i], &ret);
    if (ret != NULL || memcmp(&jobs[i].out, &expect[i], sizeof expect[i]) != 0) {
      fprintf(stderr, "test_concurrent_handles: thread %d differs from the serial run\n", i);
      fails++;
    }
  }
  rsfd_model_destroy(m);
  printf("test_concurrent_handles: %d threads, %d failed\n", THREADS, fails);
  return fails ? 1 : 0;
}
