/* Fuzz target: a model file's text through the parser, then through model
 * building, the static solve, the public right-hand side and a short RK4 run
 * (docs/fuzzing.md).
 *
 * Built two ways from this one file: with libFuzzer (RSFD_FUZZ=ON, clang) as
 * fuzz_model_file, and with any compiler beside fuzz_replay.c, which feeds it
 * the committed corpus on every ctest run.
 *
 * Beyond "no crash, no sanitizer report", the target checks the public
 * contracts it can see (model_file.h, model.h, sim.h) and aborts when one is
 * broken: a failed load leaves *out NULL and a message, a successful one an
 * empty message; a successful evaluation writes finite numbers. Work is
 * bounded so that each input takes milliseconds: inputs over 64 KiB and
 * models over 32 stations stop after the parse, the static problem is solved
 * once (the simulation starts from rest, which re-solves it only for centred
 * stations and rubs), the run is RK4 (fixed step) over 1 recorded revolution
 * of 16 steps. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rotorsfd/model_file.h"
#include "rotorsfd/sim.h"
#include "rotorsfd/status.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define FUZZ_MAX_INPUT (64 * 1024)
#define FUZZ_MAX_STATIONS 32
#define FUZZ_STEPS_PER_REV 16
#define FUZZ_RHS_CALLS 4

/* A broken contract: stop here, so that the fuzzer (or ctest) reports it
 * with the input that caused it. */
#define FUZZ_REQUIRE(cond)                                                                          \
  do {                                                                                              \
    if (!(cond)) {                                                                                  \
      fprintf(stderr, "%s:%d: broken contract: %s\n", __FILE__, __LINE__, #cond);                  \
      abort();                                                                                      \
    }                                                                                               \
  } while (0)

static int all_finite(const double *x, size_t n)
{
  for (size_t i = 0; i < n; i++)
    if (!isfinite(x[i])) return 0;
  return 1;
}

/* A message buffer holds a terminated string within its size. */
static int terminated(const char *msg, size_t cap)
{
  return memchr(msg, '\0', cap) != NULL;
}

/* A status: 0 or negative (the set grows, so no lower bound here). */
static int is_status(int st)
{
  return st <= 0;
}

static void fuzz_static(rsfd_model *m, int stations)
{
  int st = rsfd_model_solve_static(m);
  FUZZ_REQUIRE(is_status(st));
  if (st != RSFD_OK) {
    FUZZ_REQUIRE(rsfd_model_errmsg(m) != NULL);
    return;
  }
  double q[2 * FUZZ_MAX_STATIONS];
  FUZZ_REQUIRE(rsfd_model_get_static(m, q, 2 * stations) == RSFD_OK);
  FUZZ_REQUIRE(all_finite(q, (size_t)(2 * stations)));
  for (int e = 0; e < rsfd_model_element_count(m); e++) {
    double f[2];
    if (rsfd_model_get_static_element_force(m, e, f) == RSFD_OK) FUZZ_REQUIRE(all_finite(f, 2));
  }
}

/* The right-hand side at the start state and a few states around it. */
static void fuzz_rhs(rsfd_sim *s, size_t n)
{
  FUZZ_REQUIRE(rsfd_sim_set(s, RSFD_SIM_START, RSFD_START_REST) == RSFD_OK);
  double y[4 * FUZZ_MAX_STATIONS], dydt[4 * FUZZ_MAX_STATIONS];
  int st = rsfd_sim_initial_state(s, y, n);
  FUZZ_REQUIRE(is_status(st));
  if (st != RSFD_OK) return;
  FUZZ_REQUIRE(all_finite(y, n));
  for (int k = 0; k < FUZZ_RHS_CALLS; k++) {
    st = rsfd_sim_rhs(s, 1e-4 * k, y, dydt, n);
    FUZZ_REQUIRE(is_status(st));
    if (st != RSFD_OK) return;
    FUZZ_REQUIRE(all_finite(dydt, n));
    /* a small explicit step away from the start, as an integrator takes */
    for (size_t i = 0; i < n; i++) y[i] += 1e-5 * dydt[i];
    if (!all_finite(y, n)) return;
  }
}

static void fuzz_run(rsfd_sim *s)
{
  FUZZ_REQUIRE(rsfd_sim_set(s, RSFD_SIM_INTEGRATOR, RSFD_INTEGRATOR_RK4) == RSFD_OK);
  FUZZ_REQUIRE(rsfd_sim_set(s, RSFD_SIM_STEPS_PER_REV, FUZZ_STEPS_PER_REV) == RSFD_OK);
  FUZZ_REQUIRE(rsfd_sim_set(s, RSFD_SIM_TRANSIENT_REVS, 0) == RSFD_OK);
  FUZZ_REQUIRE(rsfd_sim_set(s, RSFD_SIM_RECORD_REVS, 1) == RSFD_OK);
  /* from rest: the static problem was solved (and fuzzed) once already */
  FUZZ_REQUIRE(rsfd_sim_set(s, RSFD_SIM_START, RSFD_START_REST) == RSFD_OK);
  int st = rsfd_sim_run(s);
  FUZZ_REQUIRE(is_status(st));
  if (st != RSFD_OK) {
    FUZZ_REQUIRE(rsfd_sim_errmsg(s) != NULL && rsfd_sim_errmsg(s)[0] != '\0');
    return;
  }
  for (int c = RSFD_CHANNEL_X; c <= RSFD_CHANNEL_VY; c++) {
    const double *d;
    size_t len;
    FUZZ_REQUIRE(rsfd_sim_record_data(s, 0, (rsfd_channel)c, &d, &len) == RSFD_OK);
    FUZZ_REQUIRE(len == FUZZ_STEPS_PER_REV);
    FUZZ_REQUIRE(all_finite(d, len));
  }
  double amp;
  if (rsfd_sim_harmonic(s, 1.0, RSFD_WINDOW_RECTANGULAR, &amp) == RSFD_OK) FUZZ_REQUIRE(isfinite(amp));
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  if (size > FUZZ_MAX_INPUT) return 0;
  char msg[RSFD_MODEL_FILE_MSG_MAX];
  rsfd_model *m = (rsfd_model *)&msg; /* not NULL: a failed load must clear it */
  memset(msg, 'x', sizeof msg);
  int st = rsfd_model_load_json_string(&m, (const char *)data, size, msg);
  FUZZ_REQUIRE(terminated(msg, sizeof msg));
  if (st != RSFD_OK) {
    FUZZ_REQUIRE(st == RSFD_EFILE || st == RSFD_ENOMEM);
    FUZZ_REQUIRE(m == NULL && msg[0] != '\0');
    return 0;
  }
  FUZZ_REQUIRE(m != NULL && msg[0] == '\0');

  int stations = rsfd_model_station_count(m);
  FUZZ_REQUIRE(stations >= 0);
  if (stations == 0 || stations > FUZZ_MAX_STATIONS) {
    rsfd_model_destroy(m);
    return 0;
  }
  fuzz_static(m, stations);

  rsfd_sim *s = NULL;
  st = rsfd_sim_create(&s, m);
  rsfd_model_destroy(m);
  FUZZ_REQUIRE(st == RSFD_OK || st == RSFD_ENOMEM);
  if (st != RSFD_OK) return 0;
  size_t n = 0;
  FUZZ_REQUIRE(rsfd_sim_state_size(s, &n) == RSFD_OK && n == (size_t)(4 * stations));
  fuzz_rhs(s, n);
  fuzz_run(s);
  rsfd_sim_destroy(s);
  return 0;
}
