/* host_odeiv2 — how a host code drives a whole rotorsfd model with its own
 * integrator: the paper's reference model (misalignment state) through the
 * public right-hand side and Jacobian (rotorsfd/sim.h), integrated by GSL's
 * odeiv2 driver, then compared with rsfd_sim_run on the same model.
 *
 *   host_odeiv2 [REVOLUTIONS [METHOD]]
 *     REVOLUTIONS  default 40: the first half is discarded, the second recorded
 *     METHOD       rk8pd (default; explicit, the library's RSFD_INTEGRATOR_RK8PD)
 *                  or msbdf (implicit multistep BDF, which calls the Jacobian)
 *
 * Prints one JSON object: the response's 1X and 2X amplitudes from the host's
 * integration and from the library's own RK8PD run, and their relative
 * difference: 0 for rk8pd (the same function, tolerances, first step and
 * stops: the same bits), about 1e-9 for msbdf (the two methods' errors at
 * the tolerance). */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <rotorsfd/rotorsfd.h>

#define RTOL 1e-9
#define ATOL 1e-14

/* The system GSL integrates is the simulation's: y = (q, v), 4 x stations
 * values (sim.h documents the layout). A failing evaluation (a damper
 * touching its housing in a trial stage) is GSL_EDOM, after which GSL retries
 * with a smaller step. */
static int f(double t, const double y[], double dydt[], void *params) {
  rsfd_sim *s = params;
  size_t n;
  rsfd_sim_state_size(s, &n);
  return rsfd_sim_rhs(s, t, y, dydt, n) == RSFD_OK ? GSL_SUCCESS : GSL_EDOM;
}

/* GSL wants df/dy row major, as rsfd_sim_jacobian gives it. */
static int jac(double t, const double y[], double *dfdy, double dfdt[], void *params) {
  rsfd_sim *s = params;
  size_t n;
  rsfd_sim_state_size(s, &n);
  return rsfd_sim_jacobian(s, t, y, dfdy, dfdt, n) == RSFD_OK ? GSL_SUCCESS : GSL_EDOM;
}

static int fail(const char *what, rsfd_sim *s) {
  fprintf(stderr, "host_odeiv2: %s: %s\n", what, s ? rsfd_sim_errmsg(s) : "out of memory");
  rsfd_sim_destroy(s);
  return 1;
}

int main(int argc, char **argv) {
  const int revs = argc > 1 ? atoi(argv[1]) : 40;
  const char *method = argc > 2 ? argv[2] : "rk8pd";
  const int bdf = strcmp(method, "msbdf") == 0;
  if (revs < 4 || revs > 100000 || (!bdf && strcmp(method, "rk8pd") != 0)) {
    fprintf(stderr, "usage: host_odeiv2 [REVOLUTIONS >= 4 [rk8pd|msbdf]]\n");
    return 2;
  }
  gsl_set_error_handler_off(); /* the host's choice: statuses, not aborts */
  rsfd_model *m;
  rsfd_sim *s = NULL;
  if (rsfd_reference_create(&m, RSFD_STATE_MISALIGNMENT, NULL) != RSFD_OK) return fail("model", s);
  const int rc = rsfd_sim_create(&s, m);
  rsfd_model_destroy(m);
  if (rc != RSFD_OK) return fail("simulation", NULL);
  m = rsfd_sim_model(s);
  double w, resp, dir;
  rsfd_model_get(m, RSFD_MODEL_SPEED, &w);
  rsfd_model_get(m, RSFD_MODEL_RESPONSE_STATION, &resp);
  rsfd_model_get(m, RSFD_MODEL_RESPONSE_DIRECTION, &dir);
  const int spr = 256, ktrans = revs / 2 * spr, ktotal = revs * spr;
  const double dt = 2 * 3.14159265358979323846 / (w * spr);

  /* 1. the state a run starts from (the static solve included) */
  size_t n;
  rsfd_sim_state_size(s, &n);
  double *y = malloc(n * sizeof *y), *rec = malloc((size_t)(ktotal - ktrans) * sizeof *rec);
  if (!y || !rec) return fail("buffers", NULL);
  if (rsfd_sim_initial_state(s, y, n) != RSFD_OK) return fail("initial state", s);

  /* 2. GSL's driver on the public right-hand side, stopping on the run's
   * grid; the response is displacement 2 * station + direction of y */
  gsl_odeiv2_system sys = {f, jac, n, s};
  gsl_odeiv2_driver *d = gsl_odeiv2_driver_alloc_standard_new(
      &sys, bdf ? gsl_odeiv2_step_msbdf : gsl_odeiv2_step_rk8pd, dt, ATOL, RTOL, 1.0, 0.0);
  if (!d) return fail("GSL driver", NULL);
  const size_t r = 2 * (size_t)resp + (size_t)dir;
  double t = 0;
  for (int k = 0; k < ktotal; ++k) {
    if (k >= ktrans) rec[k - ktrans] = y[r];
    const int st = gsl_odeiv2_driver_apply(d, &t, (double)(k + 1) * dt, y);
    if (st != GSL_SUCCESS) {
      fprintf(stderr, "host_odeiv2: GSL stopped at t = %g s (%s); last rotorsfd message: %s\n",
              t, gsl_strerror(st), rsfd_sim_errmsg(s));
      return 1;
    }
  }
  gsl_odeiv2_driver_free(d);
  double host[2];
  for (int h = 0; h < 2; ++h)
    rsfd_spectrum_amplitude_at(rec, (size_t)(ktotal - ktrans), dt, (h + 1) * w,
                               RSFD_WINDOW_RECTANGULAR, &host[h]);

  /* 3. the library's own run of the same model, for comparison */
  rsfd_sim_set(s, RSFD_SIM_INTEGRATOR, RSFD_INTEGRATOR_RK8PD);
  rsfd_sim_set(s, RSFD_SIM_RTOL, RTOL);
  rsfd_sim_set(s, RSFD_SIM_ATOL, ATOL);
  rsfd_sim_set(s, RSFD_SIM_STEPS_PER_REV, spr);
  rsfd_sim_set(s, RSFD_SIM_TRANSIENT_REVS, revs / 2);
  rsfd_sim_set(s, RSFD_SIM_RECORD_REVS, revs - revs / 2);
  if (rsfd_sim_run(s) != RSFD_OK) return fail("run", s);
  double lib[2];
  for (int h = 0; h < 2; ++h) rsfd_sim_harmonic(s, h + 1, RSFD_WINDOW_RECTANGULAR, &lib[h]);
  printf("{\"example\": \"host_odeiv2\", \"method\": \"%s\", \"revolutions\": %d, "
         "\"host_1x_m\": %.10e, \"host_2x_m\": %.10e, \"run_1x_m\": %.10e, \"run_2x_m\": %.10e, "
         "\"relative_difference_1x\": %.2e, \"relative_difference_2x\": %.2e}\n",
         method, revs, host[0], host[1], lib[0], lib[1], fabs(host[0] - lib[0]) / lib[0],
         fabs(host[1] - lib[1]) / lib[1]);
  free(y);
  free(rec);
  rsfd_sim_destroy(s);
  return 0;
}
