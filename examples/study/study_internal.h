/* The study pipeline's parts (study.h): what its files share. */
#ifndef ROTORSFD_STUDY_INTERNAL_H
#define ROTORSFD_STUDY_INTERNAL_H

#include "study.h"
#include "study_vars.h"

/* The built-in simulator of a batch of designs, in one fault state. */
typedef struct study_sim_ctx {
  const study_settings *s;
  int state;               /* rsfd_reference_state */
  const char *phase;       /* for the progress callback */
  study_design *designs;   /* if non-NULL: n entries receive status and why */
  double failed_value;     /* F of a design that fails: NaN for the study (it leaves such
                              designs out); a finite penalty (e.g. 1 m) lets NSGA-II,
                              which stops at a NaN, rank them last instead */
} study_sim_ctx;

/* Simulate designs d[0 .. n) of ctx's state in place: each one's status, why,
 * amp and phasor (NaN if it failed). The simulations run on up to s->threads
 * threads (fewer if threads cannot be started), each thread with one
 * simulation reused from design to design; each result is written to its
 * own design only, so the results do not depend on the thread count.
 * Returns 0; or, once a stop is requested (s->stop), SFDOPT_ECALLBACK with
 * the designs not run marked RSFD_ECANCELLED. ctx->designs is not used. */
int study_simulate_designs(const study_sim_ctx *ctx, size_t n, study_design *d);

/* study_simulate_designs as a sfdopt_nsga2_batch_fn: X is n x 3 designs (CS,
 * Ka, mu_s), F receives n x 3 amplitudes (1X, 2X, 3X, m),
 * ctx->failed_value for a design that failed; G unused. With ctx->designs,
 * those n designs receive the results (status, reason, phasors too). Returns
 * as study_simulate_designs, or SFDOPT_ENOMEM; so an NSGA-II run it drives
 * ends at a stop. */
int study_simulate_batch(void *ctx, size_t n, const double *X, double *F, double *G);

/* Simulate one design in state st and keep its record (verification). */
int study_simulate_record(const study_settings *s, int st, study_design *d, study_record *rec);
void study_record_free(study_record *rec);


/* Surrogates: fit candidates for output k to the designs that succeeded and
 * keep the one with the least mean LOO relative error (or the one the
 * settings fix). x: n x 3 physical designs, amp: n x 3 amplitudes, ph: n x 6
 * phasors (Re, Im of 1X, 2X, 3X). */
int study_surrogate_fit(const study_settings *s, size_t n, const double *x, const double *amp,
                        const double *ph, int k, study_surrogate *sur, char *msg, size_t msgn);
/* Predicted amplitude at a physical design, and optionally its gradient in
 * the unit coordinates u_j = (x_j - lo_j) / (hi_j - lo_j). */
int study_surrogate_predict(const study_settings *s, const study_surrogate *sur,
                            const double x[STUDY_NV], double *amp, double grad_u[STUDY_NV]);
/* The LOO predictions of the fitted designs, in amplitude (n of them). */
int study_surrogate_loo(const study_surrogate *sur, size_t n, const double *amp,
                        const double *ph, int k, double *pred);
void study_surrogate_free(study_surrogate *sur);

#endif /* ROTORSFD_STUDY_INTERNAL_H */
