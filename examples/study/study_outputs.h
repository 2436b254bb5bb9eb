/* The study's simulator: the engine's batch callback (an
 * sfdopt_study_eval_fn) that simulates designs of the rotor and measures
 * the settings' outputs on each run (docs/study.md, "Outputs"). */
#ifndef ROTORSFD_STUDY_OUTPUTS_H
#define ROTORSFD_STUDY_OUTPUTS_H

#include <stddef.h>

#include "study.h"

typedef struct study_eval_ctx {
  const study_settings *s;
  size_t state;            /* index in s->state */
  study_record *rec[2];    /* if non-NULL: the VERIFICATION batch keeps rows 0 and 1's records
                              (empty ones: each is overwritten; free with study_record_free);
                              zeroed where that row failed; other batches leave them alone */
  study_sim_tally *tally;  /* if non-NULL: every successful simulation is counted in it */
} study_eval_ctx;

/* An sfdopt_study_eval_fn (ctx: a study_eval_ctx): the n designs x (n x
 * s->nv) simulated on up to s->threads threads, each thread with one
 * simulation reused from design to design, each from a copy of the model
 * (s->model, or the reference model) in the state's model state, the
 * design set with study_spec_apply. y (n x s->nout) receives every
 * output's value, c the phasor (Re, Im, m) of each HARMONIC output in
 * output order (study_outputs_components; c may be NULL if none has one).
 * A design that fails gets its rsfd status and the message in why ("" for
 * one that succeeds); once s->stop is set, the rows not run get
 * RSFD_ECANCELLED and "not run: the study was stopped". Each result is
 * written to its own row only, so the bytes do not depend on the thread
 * count. s->progress is called as each design that ran finishes
 * ("designs", "validation", "verification"). Returns 0 (a stop is the
 * caller's to pass to the engine: the batch is kept, its rows not run
 * marked), or -1 for a bad context. */
int study_evaluate(void *ctx, int phase, size_t n, const double *x, double *y, double *c,
                   int *status, char *why, size_t why_size);

/* The components the engine is told output k has: 2 (the phasor) for a
 * HARMONIC output, else 0; and their sum over the outputs. */
int study_outputs_components(const study_settings *s, size_t k);
size_t study_outputs_component_count(const study_settings *s);

void study_record_free(study_record *rec);

/* ---- for the simulator (study_simulate.c): the outputs on one run ---- */

/* Where each output reads its motion in a simulation: the record of its
 * station (-1: the response channel, rsfd_sim_harmonic_phasor) and the
 * channel. */
typedef struct study_probe {
  int record[STUDY_MAX_OUTPUTS];
  int channel[STUDY_MAX_OUTPUTS];
} study_probe;

/* Prepare sim for s's outputs: a record of every station an output needs
 * besides the response's, and the peak forces tracked if a FORCE or GROUND
 * output exists. 0, or the rsfd status with the message in why. */
int study_outputs_prepare(const study_settings *s, rsfd_sim *sim, study_probe *p, char *why,
                          size_t n);
/* Every output of the run sim just finished into y[0 .. nout) and the
 * HARMONIC outputs' phasors into c (study_outputs_component_count values;
 * may be NULL). 0, or the rsfd status with the message in why. */
int study_outputs_measure(const study_settings *s, const study_probe *p, rsfd_sim *sim,
                          double *y, double *c, char *why, size_t n);
/* The response station's record of the run sim just finished, with the
 * dampers' largest eccentricity ratios, into rec (owned: study_record_free). */
int study_outputs_record(rsfd_sim *sim, study_record *rec);

#endif /* ROTORSFD_STUDY_OUTPUTS_H */
