/* Internal: a simulation's storage, shared by the run (sim.c) and the public
 * right-hand side (sim_rhs.c). */
#ifndef RSFD_SIM_INTERNAL_H
#define RSFD_SIM_INTERNAL_H

#include <stddef.h>

#include "core/param_table.h"
#include "model/system.h"
#include "rotorsfd/sim.h"

#define RSFD_SIM_NPARAM 17
#define RSFD_SIM_NSTAT 13

typedef struct record {
  int station; /* -1 for record 0 until a run resolves the response station */
  int every;
  double *ch[4];
  size_t n, cap; /* samples held, and room for (kept across runs) */
  double t0, dt;
} record;

/* The system rsfd_sim_rhs and rsfd_sim_jacobian evaluate, built by
 * rsfd_sim_initial_state from the model as it was then. */
typedef struct rsfd_sim_rhs_state {
  int ready;
  rsfd_system sys;
  size_t n;        /* 4 * stations */
  double *dy;      /* n: the slopes before they are copied out */
  double *fp, *fm; /* n / 2 each: the Jacobian's force differences */
  double *y;       /* n: the Jacobian's perturbed state */
  double *jac;     /* n x n, allocated by the first rsfd_sim_jacobian */
} rsfd_sim_rhs_state;

struct rsfd_sim {
  rsfd_model *m;
  double v[RSFD_SIM_NPARAM + 1];
  double *q0, *v0;
  int n0;
  rsfd_sample_fn sample;
  void *sample_ud;
  rsfd_progress_fn progress;
  void *progress_ud;
  record *rec;
  int nrec, caprec;
  double stat[RSFD_SIM_NSTAT + 1];
  double *maxeps; /* per model element, NaN for non-dampers */
  int nmaxeps;
  /* RSFD_SIM_TRACK_FORCES: per model element its peak |F| over the record
   * window (NaN: not tracked, disabled or not reached), nmaxeps of them, and
   * the peak |F| the ground receives (NaN likewise); peakf NULL when off */
  double *peakf;
  double peakg;
  rsfd_sim_rhs_state rhs;
  char msg[RSFD_ERRMSG_LEN];
};

/* The static solve a run makes before it starts (where RSFD_SIM_START, the
 * centred stations or the rubs need it); a failure's message names func. */
int rsfd_sim_solve_static(rsfd_sim *s, const char *func);
/* The state y = (q, v) of 4 * stations values a run starts from, by
 * RSFD_SIM_START (after rsfd_sim_solve_static). */
int rsfd_sim_start_state(rsfd_sim *s, double *y, const char *func);
/* One stage of a run (sim.c): from revolution start_rev (0: the start state;
 * otherwise the state y given, reached at that revolution), at most
 * transient_revs revolutions of transient (exactly that many without
 * RSFD_SIM_TRANSIENT_AUTO), then record_revs recorded, steps_per_rev grid
 * points each. The progress fraction runs from progress0 to progress1 over
 * the stage; wall0 is the clock at the call of rsfd_sim_run. The stage
 * empties the records and the record window's results, adds to the
 * counters and, on success, writes its end state to y (when not NULL). */
typedef struct rsfd_sim_stage {
  long long steps_per_rev, start_rev, transient_revs, record_revs;
  double progress0, progress1, wall0;
} rsfd_sim_stage;
int rsfd_sim_stage_run(rsfd_sim *s, const rsfd_sim_stage *st, double *y);
/* rsfd_sim_run with RSFD_SIM_HARMONIC_TOL > 0 (harmonic_accuracy.c), after
 * the run's checks and static solve. */
int rsfd_sim_run_accurate(rsfd_sim *s, double wall0);

/* Free the right-hand side's system and buffers (sim_rhs.c). */
void rsfd_sim_rhs_free(rsfd_sim *s);

#endif /* RSFD_SIM_INTERNAL_H */
