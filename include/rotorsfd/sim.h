/* rotorsfd — time integration of a model (rsfd_model) at constant speed.
 *
 * A simulation owns a copy of the model it was created from (change it
 * between runs through rsfd_sim_model()). A run integrates the first-order
 * system (q, v) from its start state over `transient` revolutions, which are
 * discarded, then `record` revolutions, sampled on a uniform grid of
 * `steps_per_rev` points per revolution. Integrators:
 *   RSFD_INTEGRATOR_RK4    fixed-step classical Runge–Kutta (the paper's), one
 *                          step per grid point;
 *   RSFD_INTEGRATOR_RKF45  GSL odeiv2 Runge–Kutta–Fehlberg 4(5), adaptive;
 *   RSFD_INTEGRATOR_RK8PD  GSL odeiv2 Prince–Dormand 8(9), adaptive;
 * the adaptive ones control the local error to RSFD_SIM_RTOL / RSFD_SIM_ATOL
 * (GSL's standard control on displacements and velocities) and stop on
 * every grid point.
 *
 * Record 0 always exists: the model's response station (RSFD_MODEL_RESPONSE_
 * STATION), every grid point of the record window. The paper's response
 * measure (docs/simulation.md) is its RSFD_MODEL_RESPONSE_DIRECTION channel: with the defaults,
 * 256 steps per revolution, 200 + 200 revolutions.
 *
 * A run ends early, with its status and the time it happened
 * (RSFD_SIM_STAT_END_TIME), when the state turns non-finite or a displacement
 * exceeds RSFD_SIM_MAX_DISPLACEMENT (RSFD_EDIVERGED), a damper reaches
 * eps >= 1 (RSFD_ETOUCH; RSFD_SIM_STAT_FAILED_ELEMENT names it), a callback
 * fails (RSFD_ECALLBACK), the progress callback cancels (RSFD_ECANCELLED), or
 * the step budget or the time limit runs out (RSFD_ELIMIT; RSFD_SIM_MAX_STEPS,
 * RSFD_SIM_TIME_LIMIT, the message says which).
 * An RK4 run that touches or diverges is checked for whether its step was the
 * cause (RSFD_SIM_STAT_SUGGESTED_STEPS_PER_REV). */
#ifndef ROTORSFD_SIM_H
#define ROTORSFD_SIM_H

#include <stddef.h>

#include "rotorsfd/export.h"
#include "rotorsfd/model.h"
#include "rotorsfd/spectrum.h"

RSFD_EXTERN_C_BEGIN

typedef struct rsfd_sim rsfd_sim;

typedef enum rsfd_integrator {
  RSFD_INTEGRATOR_RK4 = 0,
  RSFD_INTEGRATOR_RKF45 = 1,
  RSFD_INTEGRATOR_RK8PD = 2
} rsfd_integrator;

typedef enum rsfd_start {
  RSFD_START_STATIC = 0, /* the static equilibrium, zero velocity (default): the
                            static problem is solved at the start of each run */
  RSFD_START_REST = 1,   /* q = 0, zero velocity */
  RSFD_START_GIVEN = 2   /* the state given to rsfd_sim_set_initial_state; with
                            REST and GIVEN the static problem is solved only when
                            centred stations (preloads) or rubs (centres) need it */
} rsfd_start;

typedef enum rsfd_sim_param {
  RSFD_SIM_INTEGRATOR = 1,       /* an rsfd_integrator, default RK4 */
  RSFD_SIM_STEPS_PER_REV = 2,    /* grid points per revolution, integer 4..65536, default 256 */
  RSFD_SIM_TRANSIENT_REVS = 3,   /* revolutions discarded, integer >= 0, default 200 */
  RSFD_SIM_RECORD_REVS = 4,      /* revolutions recorded, integer >= 1, default 200 */
  RSFD_SIM_RTOL = 5,             /* adaptive: relative tolerance, default 1e-9 */
  RSFD_SIM_ATOL = 6,             /* adaptive: absolute tolerance, default 1e-14
                                    (m and m/s alike) */
  RSFD_SIM_MAX_DISPLACEMENT = 7, /* divergence bound on |x|, |y| of every station,
                                    m, > 0, default 0.01 */
  RSFD_SIM_START = 8,            /* an rsfd_start, default RSFD_START_STATIC */
  /* The step budget of a run: accepted + rejected steps, integer in
   * [0, 2^53], default 0 = automatic, 1000 steps per grid point of the run
   * ((transient + record) * steps_per_rev; the reference model's adaptive
   * runs take 2 to 4 per grid point, 20 at rtol 1e-13 and atol 1e-18). Checked before every step (an adaptive
   * step's rejected trials are taken together, so a run may overrun it by
   * those few); RK4 takes one step per grid point and never meets the
   * automatic budget. A run that meets it ends with RSFD_ELIMIT. */
  RSFD_SIM_MAX_STEPS = 9,
  /* Wall-clock limit of a run (s, CLOCK_MONOTONIC from the call of
   * rsfd_sim_run, the static solve included), [0, 1e9], default 0 = none;
   * looked at every 1024 steps. A run that meets it ends with RSFD_ELIMIT,
   * at a time that depends on the machine. */
  RSFD_SIM_TIME_LIMIT = 10,
  /* 1: at every grid point of the record window the run evaluates each
   * enabled element's force and the force transmitted to the ground and
   * keeps their peak magnitudes (rsfd_sim_peak_element_force,
   * rsfd_sim_peak_ground_force; docs/simulation.md); 0 (default): it does
   * not, and a run is the same, bit for bit, either way. */
  RSFD_SIM_TRACK_FORCES = 11,
  /* 1: the transient ends when the motion has settled (docs/simulation.md,
   * "Steady state detected"): once per revolution the state is sampled (the
   * Poincaré section), and the run starts recording at the first revolution
   * boundary where the statistics of every degree of freedom over the last
   * RSFD_SIM_STEADY_WINDOW revolutions have stopped changing, to
   * RSFD_SIM_STEADY_TOL of their scale, and no geometric decay is left above
   * it; RSFD_SIM_TRANSIENT_REVS is then the most transient revolutions run,
   * after which the run records anyway and RSFD_SIM_STAT_SETTLED says it did
   * not settle. 0 (default): exactly RSFD_SIM_TRANSIENT_REVS revolutions,
   * and a run is the same, bit for bit, as without these options. */
  RSFD_SIM_TRANSIENT_AUTO = 12,
  RSFD_SIM_STEADY_TOL = 13,    /* relative, [1e-12, 0.1], default 1e-5 */
  RSFD_SIM_STEADY_WINDOW = 14, /* revolutions per window, integer [1, 100000], default 10:
                                  the first check at revolution 3 w - 1 (the start state
                                  the first sample), 29 by default */
  /* > 0: the step and the record length are chosen for this relative
   * tolerance on the harmonics (docs/simulation.md, "Step and record from
   * the accuracy wanted"). The lines are 1X, 2X, 3X and the VC order of
   * every enabled ball bearing, in both directions of record 0 (the response
   * station); a line's allowed error is max(tol * its amplitude,
   * RSFD_SIM_HARMONIC_FLOOR). The run is made in stages that each end the
   * transient when the motion has settled (as RSFD_SIM_TRANSIENT_AUTO = 1,
   * which this implies, RSFD_SIM_TRANSIENT_REVS the most per stage):
   *   - the record is R revolutions, R even, with every VC line within 1e-3
   *     of a bin of R / 2 revolutions (2.8X: R a multiple of 10), at least
   *     RSFD_SIM_RECORD_REVS, at most RSFD_SIM_HARMONIC_MAX_REVS (or that
   *     first length, where it is longer); where the
   *     lines of its two halves differ by more than the allowed error
   *     (non-periodic motion, leakage), R doubles, recorded on from the
   *     stage's end at the same step;
   *   - the step starts at RSFD_SIM_STEPS_PER_REV and doubles, each stage
   *     going on from the last one's end state, until the lines (their
   *     phasors) of two successive step counts differ by at most 15 times
   *     the allowed error (RK4's error falls 16-fold when the step halves, so
   *     the finer one's is then within it); a stage from the start state
   *     that touches or diverges runs again from it with the steps the step
   *     check suggests (RSFD_SIM_STAT_SUGGESTED_STEPS_PER_REV, at least
   *     twice), or, when the check does not put it down to the step, the
   *     run fails; a stage that went on from an earlier one and fails runs
   *     once from the start state at its step.
   * The sample callback sees every stage: a stage that goes on repeats the
   * last one's end time, and one that starts afresh starts again at t = 0.
   * The records and results are the last stage's (RSFD_SIM_STAT_STEPS_PER_
   * REV_USED, _RECORD_REVS_USED); the counters add up every stage's.
   * RK4 only (RSFD_EINVAL with an adaptive integrator). 0 (default): the
   * fixed step and record of RSFD_SIM_STEPS_PER_REV and RSFD_SIM_RECORD_REVS,
   * and a run is the same, bit for bit, as without these options. [0, 0.1]. */
  RSFD_SIM_HARMONIC_TOL = 15,
  RSFD_SIM_HARMONIC_FLOOR = 16,   /* m, [0, 1], default 1e-11 */
  RSFD_SIM_HARMONIC_MAX_REVS = 17 /* integer [2, 1e6], default 200 */
} rsfd_sim_param;

/* Counters and results of the last run. */
typedef enum rsfd_sim_stat {
  RSFD_SIM_STAT_RHS_EVALUATIONS = 1, /* right-hand-side evaluations */
  RSFD_SIM_STAT_STEPS = 2,           /* accepted steps */
  RSFD_SIM_STAT_REJECTED_STEPS = 3,  /* adaptive: rejected steps */
  RSFD_SIM_STAT_END_TIME = 4,        /* time the run ended (s) */
  RSFD_SIM_STAT_FAILED_ELEMENT = 5,  /* element whose failure ended it, or -1 */
  RSFD_SIM_STAT_STATUS = 6,          /* the run's status */
  /* An RK4 run that ended with RSFD_ETOUCH or RSFD_EDIVERGED is checked for
   * whether its step caused the failure (a stability estimate from the
   * system linearised at the start state, then a rerun of the last
   * revolutions at half the step; docs/simulation.md): when it did, the
   * steps per revolution suggested instead (an integer in the bounds of
   * RSFD_SIM_STEPS_PER_REV) and the message says "the step is too coarse
   * for this model"; otherwise, and for the adaptive integrators, 0. The
   * check changes no other result, and its right-hand-side evaluations are
   * not counted in RSFD_SIM_STAT_RHS_EVALUATIONS. */
  RSFD_SIM_STAT_SUGGESTED_STEPS_PER_REV = 7,
  /* The transient revolutions the last run made before it recorded (the
   * setting, or with RSFD_SIM_TRANSIENT_AUTO where it settled), and
   * whether it settled: 1 by the criterion, 0 not within
   * RSFD_SIM_TRANSIENT_REVS, -1 without RSFD_SIM_TRANSIENT_AUTO (or a run
   * that ended before its record window). */
  RSFD_SIM_STAT_TRANSIENT_REVS = 8,
  RSFD_SIM_STAT_SETTLED = 9,
  /* The steps per revolution and revolutions recorded of the records held
   * (the settings, or the last stage's with RSFD_SIM_HARMONIC_TOL). */
  RSFD_SIM_STAT_STEPS_PER_REV_USED = 10,
  RSFD_SIM_STAT_RECORD_REVS_USED = 11,
  /* With RSFD_SIM_HARMONIC_TOL: the largest estimated error of a line over
   * its allowed error (<= 1: the tolerance is met; > 1: the step or the
   * record reached its bound first, and the run's status is still
   * RSFD_OK), the larger of the step's and the record's estimates; -1
   * without. */
  RSFD_SIM_STAT_HARMONIC_ERROR = 12,
  RSFD_SIM_STAT_STAGES = 13 /* runs made (1 without RSFD_SIM_HARMONIC_TOL; 0 for a run
                               that failed its checks before any) */
} rsfd_sim_stat;

/* Channels of a record. */
typedef enum rsfd_channel {
  RSFD_CHANNEL_X = 0,
  RSFD_CHANNEL_Y = 1,
  RSFD_CHANNEL_VX = 2,
  RSFD_CHANNEL_VY = 3
} rsfd_channel;

/* Called at every grid point of the whole run (transient included) with the
 * time and the state: q and v each hold 2 * stations values. Return 0 to go
 * on, non-zero to end the run with RSFD_ECALLBACK. */
typedef int (*rsfd_sample_fn)(void *userdata, double t, const double *q, const double *v,
                              int ndof);
/* Called once per revolution with the fraction of the run's time done, in
 * (0, 1], and, with the adaptive integrators, also every 1024 steps (accepted
 * + rejected) between grid points, so that a stiff run whose steps shrink can
 * be cancelled before it reaches a revolution. Return 0 to go on, non-zero to
 * cancel (RSFD_ECANCELLED). */
typedef int (*rsfd_progress_fn)(void *userdata, double fraction);

/* Create a simulation of a copy of m. */
RSFD_API int rsfd_sim_create(rsfd_sim **out, const rsfd_model *m);
RSFD_API void rsfd_sim_destroy(rsfd_sim *s);
/* Message of the last call on s that failed (a setter, a run), whatever its
 * status ("" until one fails); a call that succeeds, a successful run
 * included, leaves it as it was. The pointer stays valid until s is
 * destroyed. */
RSFD_API const char *rsfd_sim_errmsg(const rsfd_sim *s);
/* The simulation's own model: change it between runs (not during one). */
RSFD_API rsfd_model *rsfd_sim_model(rsfd_sim *s);

RSFD_API int rsfd_sim_set(rsfd_sim *s, rsfd_sim_param p, double value);
RSFD_API int rsfd_sim_get(const rsfd_sim *s, rsfd_sim_param p, double *value);
RSFD_API int rsfd_sim_param_bounds(rsfd_sim_param p, double *lo, double *hi);

/* The start state for RSFD_START_GIVEN: q and v of 2 * stations values each
 * (copied). */
RSFD_API int rsfd_sim_set_initial_state(rsfd_sim *s, const double *q, const double *v,
                                        int ndof);
/* Register callbacks (fn NULL removes). */
RSFD_API int rsfd_sim_set_sample_callback(rsfd_sim *s, rsfd_sample_fn fn, void *userdata);
RSFD_API int rsfd_sim_set_progress_callback(rsfd_sim *s, rsfd_progress_fn fn, void *userdata);

/* Record a station every `every` grid points (1 = every point) of the record
 * window; index receives the record's number (record 0 is the response). */
RSFD_API int rsfd_sim_add_record(rsfd_sim *s, int station, int every, int *index);
RSFD_API int rsfd_sim_record_count(const rsfd_sim *s);

/* Run. Returns the run's status; records hold what was recorded until then. */
RSFD_API int rsfd_sim_run(rsfd_sim *s);

/* ---- the right-hand side, for a host's own integrator -------------------
 * The first-order system a run integrates, y' = f(t, y), so that a host code
 * can drive the whole model with its own integrator (as a gsl_odeiv2_system
 * or SUNDIALS' CVODE would). The state has n = 4 * stations values, in the
 * order of model.h's q and v:
 *     y[2i], y[2i + 1]            x, y displacement of station i (m)
 *     y[N + 2i], y[N + 2i + 1]    x, y velocity of station i (m/s), N = 2 * stations
 * and f = (v, M^-1 F(t, q, v)), F the forces of model.h's equations of motion
 * (springs, damping, unbalance, gravity, constant forces and preloads, every
 * enabled element), t the time (s) with the shaft angle w t.
 *
 * rsfd_sim_initial_state prepares the system from the simulation's model as
 * it is then, as a run does (the static solve where RSFD_SIM_START, centred
 * stations or rubs need it, then the preloads and rub centres of that
 * solution), and writes the state a run would start from. Call it first, and
 * again after changing the model: the right-hand side keeps evaluating the
 * model as it was at the last call. Runs and the right-hand side do not
 * disturb each other.
 *
 * rsfd_sim_rhs is the function the adaptive integrators (RSFD_INTEGRATOR_
 * RKF45, RK8PD) call, bit for bit, and the RK4 integrator too except for the
 * cosines and sines of the shaft and cage angles, which RK4 turns from step to
 * step (docs/simulation.md, "The right-hand side"). It allocates nothing and
 * keeps no state between calls that changes a result. The host checks its own
 * divergence bound (the run's is RSFD_SIM_MAX_DISPLACEMENT).
 *
 * Statuses: RSFD_EINVAL for a NULL pointer, n that is not the state size or a
 * t that is not finite (the message names the argument), or a call before
 * rsfd_sim_initial_state; RSFD_ENONFINITE for a non-finite entry of y;
 * RSFD_EDIVERGED for a non-finite slope from a finite state; an element's
 * status (RSFD_ETOUCH: a damper journal touches its housing) or
 * RSFD_ECALLBACK (a user element failed), with the element named in the
 * message. Outputs are written only on success. */
/* The state size n = 4 * stations of the simulation's model as it is now. */
RSFD_API int rsfd_sim_state_size(const rsfd_sim *s, size_t *n);
/* Prepare the right-hand side and write the start state y[0 .. n). */
RSFD_API int rsfd_sim_initial_state(rsfd_sim *s, double *y, size_t n);
/* dydt[0 .. n) = f(t, y). y and dydt may be the same array. */
RSFD_API int rsfd_sim_rhs(rsfd_sim *s, double t, const double *y, double *dydt, size_t n);
/* The Jacobian df/dy at (t, y) into dfdy, n x n row major (dfdy[i * n + j] =
 * df_i / dy_j, as gsl_odeiv2_system's jacobian wants it), and df/dt into
 * dfdt (may be NULL). There is no analytic Jacobian: both are central
 * differences of f with the steps the step check uses, 1e-9 m on a
 * displacement, 1e-6 m/s on a velocity and 1e-6 / w s on the time
 * (docs/simulation.md), 2 n + 2 evaluations of the forces. The first call
 * after rsfd_sim_initial_state allocates the n x n work matrix
 * (RSFD_ENOMEM). */
RSFD_API int rsfd_sim_jacobian(rsfd_sim *s, double t, const double *y, double *dfdy,
                               double *dfdt, size_t n);

RSFD_API int rsfd_sim_get_stat(const rsfd_sim *s, rsfd_sim_stat stat, double *value);
/* One channel of a record of the last run: *data points into the simulation
 * (valid until the next run or destroy), *n samples, taken at t0 + i * dt. */
RSFD_API int rsfd_sim_record_data(const rsfd_sim *s, int record, rsfd_channel channel,
                                  const double **data, size_t *n);
RSFD_API int rsfd_sim_record_timing(const rsfd_sim *s, int record, double *t0, double *dt);
/* The station a record follows. */
RSFD_API int rsfd_sim_record_station(const rsfd_sim *s, int record, int *station);

/* Largest eccentricity ratio a damper element reached at the grid points of
 * the record window of the last run. RSFD_EINVAL if the element is not a
 * damper or no run has reached the record window. */
RSFD_API int rsfd_sim_max_eccentricity(const rsfd_sim *s, int element, double *eps);

/* Peak forces of the last run, with RSFD_SIM_TRACK_FORCES = 1, as the
 * largest magnitude at the grid points of the record window (N).
 * rsfd_sim_peak_element_force: |F| of the element's force on its first body
 * (model.h: the inner ring, the journal, hub A, the rotor at the rub).
 * rsfd_sim_peak_ground_force: |sum of the forces the ground receives| from
 * every spring to ground (stiffness and dashpot), every enabled element
 * whose second body is the ground (a user element: its forces on its
 * RSFD_GROUND entries) and the preload of every centred station (the static
 * load its support carries), so the static load is included; the stations'
 * damping to ground, the 2X model's excitation, unbalances, gravity and
 * constant forces are not connections to the ground and are left out.
 * RSFD_EINVAL
 * when tracking was off, the element is disabled or does not exist, or no
 * run reached the record window. */
RSFD_API int rsfd_sim_peak_element_force(const rsfd_sim *s, int element, double *f);
RSFD_API int rsfd_sim_peak_ground_force(const rsfd_sim *s, double *f);

/* Single-sided peak amplitude (m) of the response channel of record 0 at the
 * harmonic order `order` (order * w; any real order, e.g. the VC line), mean
 * removed; see rsfd_spectrum_amplitude_at. */
RSFD_API int rsfd_sim_harmonic(const rsfd_sim *s, double order, rsfd_window window,
                               double *amplitude);
/* The same harmonic's phasor (m): re_im[0] + i re_im[1], as
 * rsfd_spectrum_phasor_at gives it, with t = 0 at the record's start, so the
 * component reads re_im[0] cos(w t) - re_im[1] sin(w t). One direct sum: its
 * modulus, hypot(re_im[0], re_im[1]), is rsfd_sim_harmonic's amplitude bit
 * for bit. re_im is written only on success; same status codes. */
RSFD_API int rsfd_sim_harmonic_phasor(const rsfd_sim *s, double order, rsfd_window window,
                                      double re_im[2]);

RSFD_EXTERN_C_END

#endif /* ROTORSFD_SIM_H */
