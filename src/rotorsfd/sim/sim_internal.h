/* Internal: a simulation's storage, shared by the run (sim.c) and the public
 * right-hand side (sim_rhs.c). */
#ifndef RSFD_SIM_INTERNAL_H
#define RSFD_SIM_INTERNAL_H

#include <stddef.h>

#include "core/param_table.h"
#include "model/system.h"
#include "rotorsfd/sim.h"

#define RSFD_SIM_NPARAM 14
#define RSFD_SIM_NSTAT 9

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
/* Free the right-hand side's system and buffers (sim_rhs.c). */
void rsfd_sim_rhs_free(rsfd_sim *s);

#endif /* RSFD_SIM_INTERNAL_H */
