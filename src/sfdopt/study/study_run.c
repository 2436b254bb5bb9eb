/* sfdopt_study_run: the steps in order (rotorsfd/sfdopt/study.h,
 * docs/sfdopt-study.md), each begun and ended through the progress
 * callback, a stop seen between steps, inside the optimisers, between the
 * surrogates' fits and right after each batch of the callback. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rotorsfd/sfdopt/lhs.h"
#include "study/study_internal.h"

/* ---- steps' frame --------------------------------------------------------- */

static int cancelled(sfdopt_study *h, int step) {
  study_msg(h, "sfdopt_study_run: stopped before the %s step (steps done: up to %s)",
            sfdopt_study_step_name(step), sfdopt_study_step_name(h->r.step));
  return SFDOPT_ECANCELLED;
}

static int begin(sfdopt_study *h, int step) {
  if (!study_stop_requested(h) && h->progress && h->progress(h->progress_data, step, 0))
    study_stop_set(h, 1);
  return study_stop_requested(h) ? cancelled(h, step) : SFDOPT_OK;
}

/* The step is done; a stop asked for now is seen as the next step begins. */
static void end(sfdopt_study *h, int step) {
  h->r.step = step;
  if (h->progress && h->progress(h->progress_data, step, 1)) study_stop_set(h, 1);
}

static int no_memory(sfdopt_study *h, const char *what, size_t n) {
  study_msg(h, "sfdopt_study_run: out of memory for %s (%zu designs)", what, n);
  return SFDOPT_ENOMEM;
}

/* ---- step 1: the Latin hypercubes ---------------------------------------- */

static int latin_hypercube(sfdopt_study *h, study_batch *b, uint64_t seed, double *dmin) {
  sfdopt_lhs *l;
  int rc = sfdopt_lhs_create(&l, b->n, h->nv);
  if (rc != SFDOPT_OK) {
    study_msg(h, "sfdopt_study_run: lhs: %s", sfdopt_strerror(rc));
    return rc;
  }
  rc = sfdopt_lhs_set_seed(l, seed);
  for (size_t j = 0; rc == SFDOPT_OK && j < h->nv; ++j)
    rc = sfdopt_lhs_set_bounds(l, j, h->var[j].lo, h->var[j].hi,
                               h->var[j].layout == SFDOPT_STUDY_LOG);
  if (rc == SFDOPT_OK) rc = sfdopt_lhs_generate(l, b->x);
  if (rc == SFDOPT_OK) rc = sfdopt_lhs_result(l, SFDOPT_LHS_RESULT_MIN_DISTANCE, dmin);
  if (rc == SFDOPT_OK) rc = sfdopt_lhs_scale(l, b->n, b->x, b->x);
  if (rc != SFDOPT_OK) study_msg(h, "sfdopt_study_run: lhs: %s", sfdopt_lhs_errmsg(l));
  sfdopt_lhs_destroy(l);
  return rc;
}

static int step_lhs(sfdopt_study *h) {
  study_results *R = &h->r;
  const size_t n = study_opt_size(h, SFDOPT_STUDY_SAMPLES);
  const size_t nval = study_opt_size(h, SFDOPT_STUDY_VALIDATION);
  /* room for the infill designs, which join the training designs */
  const size_t room = nval ? study_opt_size(h, SFDOPT_STUDY_INFILL_BUDGET) : 0;
  if (study_batch_alloc(&R->b[SFDOPT_STUDY_PHASE_DESIGNS], n + room, h->nv, h->no, h->ncomp) ||
      study_batch_alloc(&R->b[SFDOPT_STUDY_PHASE_VALIDATION], nval, h->nv, h->no, h->ncomp))
    return no_memory(h, "the designs", n + nval);
  R->b[SFDOPT_STUDY_PHASE_DESIGNS].n = n;
  /* the validation designs come from an independent hypercube (seed + 1000) */
  int rc = latin_hypercube(h, &R->b[SFDOPT_STUDY_PHASE_DESIGNS], h->seed, &R->lhs_dmin);
  R->val_dmin = NAN;
  if (rc == SFDOPT_OK && nval)
    rc = latin_hypercube(h, &R->b[SFDOPT_STUDY_PHASE_VALIDATION], h->seed + 1000, &R->val_dmin);
  return rc;
}

/* ---- the callback's batches (steps 2, 4, 7) ------------------------------- */

/* The Euclidean norm of c[0 .. q), as hypot pairs it. */
static double norm_of(const double *c, size_t q) {
  double r = hypot(c[0], c[1]);
  for (size_t i = 2; i < q; ++i) r = hypot(r, c[i]);
  return r;
}

/* A successful design's values: an output with components gets their norm;
 * a non-finite value fails the design. */
static void accept_row(sfdopt_study *h, study_batch *b, size_t i, const double *y,
                       const double *c) { /* y, c: the callback's row */
  double *yi = &b->y[h->no * i], *ci = h->ncomp ? &b->c[h->ncomp * i] : NULL;
  if (ci) memcpy(ci, c, sizeof *ci * h->ncomp);
  for (size_t k = 0; k < h->no; ++k) {
    const study_output *o = &h->out[k];
    yi[k] = o->comp ? norm_of(&ci[o->offset], o->comp) : y[k];
    if (!isfinite(yi[k])) {
      b->status[i] = SFDOPT_STUDY_NOT_FINITE;
      snprintf(&b->why[STUDY_WHY * i], STUDY_WHY, "output %zu (%s) is %g", k, o->name, yi[k]);
      break;
    }
  }
  if (b->status[i] == 0) return;
  for (size_t k = 0; k < h->no; ++k) yi[k] = NAN;
  for (size_t k = 0; ci && k < h->ncomp; ++k) ci[k] = NAN;
}

/* Rows first .. first + n of batch b through the callback as phase; they
 * receive values, statuses and messages. A stop asked for during the batch
 * is seen after it: SFDOPT_ECANCELLED with the batch kept. */
static int evaluate_rows(sfdopt_study *h, study_batch *b, size_t first, size_t n, int phase,
                         int step) {
  if (n == 0) return SFDOPT_OK;
  double *y = malloc(sizeof *y * h->no * n);
  double *c = h->ncomp ? malloc(sizeof *c * h->ncomp * n) : NULL;
  int *status = calloc(n, sizeof *status);
  char *why = calloc(n, STUDY_WHY);
  if (!y || (h->ncomp && !c) || !status || !why) {
    free(y), free(c), free(status), free(why);
    return no_memory(h, "a batch", n);
  }
  for (size_t i = 0; i < h->no * n; ++i) y[i] = NAN;
  for (size_t i = 0; c && i < h->ncomp * n; ++i) c[i] = NAN;
  h->r.evaluations += n;
  const int urc = h->eval(h->eval_data, phase, n, &b->x[h->nv * first], y, c, status, why,
                          STUDY_WHY);
  if (urc != 0) {
    free(y), free(c), free(status), free(why);
    study_msg(h, "sfdopt_study_run: %s: the evaluator returned %d", sfdopt_study_step_name(step),
              urc);
    return SFDOPT_ECALLBACK;
  }
  size_t failed = 0;
  for (size_t r = 0; r < n; ++r) {
    const size_t i = first + r; /* the batch's row; the callback's is r */
    if (status[r] > 0) { /* positive statuses are the engine's own: never the caller's */
      snprintf(&why[STUDY_WHY * r], STUDY_WHY, "the evaluator gave status %d, which is not 0 or "
               "negative", status[r]);
      status[r] = SFDOPT_ECALLBACK;
    }
    b->status[i] = status[r];
    memcpy(&b->why[STUDY_WHY * i], &why[STUDY_WHY * r], STUDY_WHY);
    b->why[STUDY_WHY * i + STUDY_WHY - 1] = '\0';
    if (status[r] == 0) {
      b->why[STUDY_WHY * i] = '\0';
      accept_row(h, b, i, &y[h->no * r], c ? &c[h->ncomp * r] : NULL);
    } else if (!b->why[STUDY_WHY * i]) {
      snprintf(&b->why[STUDY_WHY * i], STUDY_WHY, "failed (status %d)", status[r]);
    }
    failed += b->status[i] != 0;
  }
  /* an infill round's failures are the training designs' */
  h->r.failed[phase == SFDOPT_STUDY_PHASE_INFILL ? SFDOPT_STUDY_PHASE_DESIGNS : phase] += failed;
  free(y), free(c), free(status), free(why);
  if (study_stop_requested(h)) {
    study_msg(h, "sfdopt_study_run: stopped during the %s step (its batch was kept)",
              sfdopt_study_step_name(step));
    return SFDOPT_ECANCELLED;
  }
  return SFDOPT_OK;
}

/* Batch phase whole through the callback (steps 2, 4, 7). */
static int evaluate(sfdopt_study *h, int phase, int step) {
  return evaluate_rows(h, &h->r.b[phase], 0, h->r.b[phase].n, phase, step);
}

/* ---- step 3: the surrogates ------------------------------------------------- */

/* The successful training designs, copied: *m of them in x (m x n_vars),
 * y (m x n_outputs), c (m x n_components, NULL if none). */
static int training_set(sfdopt_study *h, size_t *m, double **x, double **y, double **c) {
  const study_batch *b = &h->r.b[SFDOPT_STUDY_PHASE_DESIGNS];
  const size_t nv = h->nv, no = h->no, nc = h->ncomp;
  size_t n = 0;
  for (size_t i = 0; i < b->n; ++i) n += b->status[i] == 0;
  const size_t nn = n ? n : 1;
  *x = malloc(sizeof **x * nv * nn), *y = malloc(sizeof **y * no * nn);
  *c = nc ? malloc(sizeof **c * nc * nn) : NULL;
  if (!*x || !*y || (nc && !*c)) {
    free(*x), free(*y), free(*c);
    *x = *y = *c = NULL;
    return no_memory(h, "the surrogates", n);
  }
  for (size_t i = 0, j = 0; i < b->n; ++i)
    if (b->status[i] == 0) {
      memcpy(&(*x)[nv * j], &b->x[nv * i], sizeof **x * nv);
      memcpy(&(*y)[no * j], &b->y[no * i], sizeof **y * no);
      if (nc) memcpy(&(*c)[nc * j], &b->c[nc * i], sizeof **c * nc);
      ++j;
    }
  *m = n;
  return SFDOPT_OK;
}

/* An infill round's refit chooses the surrogates again among all the
 * candidates once the designs that succeeded have grown by this factor
 * since the last choice (a form chosen on a few designs need not suit many:
 * ln y can win on 12 designs of a function that y fits far better on 40);
 * between such rounds it refits the chosen forms, which costs a fraction. */
#define STUDY_RECHOOSE_GROWTH 1.5

/* Every output's surrogate fitted to the successful training designs, their
 * leave-one-out values the designs' pred: chosen among the candidates
 * (refit 0, step 3, and after an infill round that brought the designs to
 * STUDY_RECHOOSE_GROWTH times those of the last choice), or refitted in the
 * form chosen (refit 1; where that fails, chosen again). The set is replaced
 * whole or not at all: on a failure the surrogates and preds stay as they
 * were. */
static int fit_surrogates(sfdopt_study *h, int refit) {
  study_results *R = &h->r;
  study_batch *b = &R->b[SFDOPT_STUDY_PHASE_DESIGNS];
  const size_t n = b->n, no = h->no;
  size_t m;
  double *x, *y, *c;
  int rc = training_set(h, &m, &x, &y, &c);
  if (rc != SFDOPT_OK) return rc;
  if (refit && (double)m >= STUDY_RECHOOSE_GROWTH * (double)R->chosen_at) refit = 0;
  study_fit *fit = calloc(no, sizeof *fit);
  double *loo = malloc(sizeof *loo * (m ? m : 1)), *pred = malloc(sizeof *pred * no * n);
  if (!fit || !loo || !pred) rc = no_memory(h, "the surrogates", m);
  if (rc == SFDOPT_OK) memcpy(pred, b->pred, sizeof *pred * no * n);
  for (size_t k = 0; rc == SFDOPT_OK && k < no; ++k) {
    if (study_stop_requested(h)) {
      study_msg(h, "sfdopt_study_run: stopped while the surrogates were fitted (output %zu, %s)",
                k, h->out[k].name);
      rc = SFDOPT_ECANCELLED;
      break;
    }
    if (refit) {
      fit[k] = R->fit[k]; /* its form; the models are the new ones' */
      fit[k].rbf = NULL;
      fit[k].gp = NULL;
      rc = study_refit_output(h, k, m, x, y, c, &fit[k], loo);
      if (rc == SFDOPT_ENOMEM) no_memory(h, "the surrogates", m);
      else if (rc != SFDOPT_OK && rc != SFDOPT_ECANCELLED) /* the form no longer fits: chosen again */
        rc = study_fit_output(h, k, m, x, y, c, &fit[k], loo);
    } else {
      rc = study_fit_output(h, k, m, x, y, c, &fit[k], loo);
    }
    for (size_t i = 0, j = 0; rc == SFDOPT_OK && i < n; ++i)
      if (b->status[i] == 0) pred[no * i + k] = loo[j++];
  }
  free(x), free(y), free(c), free(loo);
  study_fit *drop = rc == SFDOPT_OK ? R->fit : fit;
  for (size_t k = 0; drop && k < no; ++k) study_fit_free(&drop[k]);
  free(drop);
  if (rc == SFDOPT_OK) {
    R->fit = fit;
    memcpy(b->pred, pred, sizeof *pred * no * n);
    if (!refit) R->chosen_at = m;
  }
  free(pred);
  return rc;
}

static int step_surrogates(sfdopt_study *h) {
  study_results *R = &h->r;
  study_batch *b = &R->b[SFDOPT_STUDY_PHASE_DESIGNS];
  const size_t n = b->n, need = 2 * (h->nv + 1);
  size_t m = 0;
  for (size_t i = 0; i < n; ++i) m += b->status[i] == 0;
  if (m < need) {
    size_t i = 0;
    while (i < n && b->status[i] == 0) ++i;
    study_msg(h, "sfdopt_study_run: surrogates: only %zu of %zu designs succeeded, too few "
                 "for a surrogate (at least 2 (n_vars + 1) = %zu; design %zu: %s)",
              m, n, need, i, i < n ? &b->why[STUDY_WHY * i] : "?");
    return SFDOPT_EINFEASIBLE;
  }
  return fit_surrogates(h, 0);
}

/* ---- step 4: validation and infill ------------------------------------------ */

/* Predictions of every design of batch b (NaN where they fail). */
static void predict_batch(const sfdopt_study *h, study_batch *b) {
  for (size_t i = 0; i < b->n; ++i)
    if (study_predict_all(h, &b->x[h->nv * i], &b->pred[h->no * i]) != SFDOPT_OK)
      for (size_t k = 0; k < h->no; ++k) b->pred[h->no * i + k] = NAN;
}

/* The validation designs' predictions and each output's errors by the
 * current surrogates, kept as the next round. */
static void validate(sfdopt_study *h) {
  study_results *R = &h->r;
  study_batch *b = &R->b[SFDOPT_STUDY_PHASE_VALIDATION];
  predict_batch(h, b);
  /* per output, the designs validated: a design the surrogate cannot be
   * evaluated at (its prediction NaN) is left out of that output's errors */
  for (size_t k = 0; k < h->no; ++k) {
    study_fit *f = &R->fit[k];
    size_t m = 0;
    f->val_mean = f->val_max = 0;
    f->val_worst = NAN;
    for (size_t i = 0; i < b->n; ++i) {
      const double a = b->y[h->no * i + k], p = b->pred[h->no * i + k];
      if (b->status[i] != 0 || isnan(p)) continue;
      const double e = study_rel_error(p, a, f->scale);
      f->val_mean += e;
      if (e >= f->val_max) {
        f->val_max = e;
        f->val_worst = a;
      }
      ++m;
    }
    f->val_mean = m ? f->val_mean / (double)m : NAN; /* NaN: nothing validated */
    if (!m) f->val_max = NAN;
    double *e = &R->round_err[2 * h->no * R->n_rounds];
    e[k] = f->val_mean;
    e[h->no + k] = f->val_max;
  }
  R->round_designs[R->n_rounds++] = R->b[SFDOPT_STUDY_PHASE_DESIGNS].n;
}

/* The objectives whose largest validation error is above the target, the
 * worst first (ties: the earlier output): over[], their count; *unmeasured
 * the objectives without a validation error (every validation design
 * failed for them), which no infill can give one. */
static size_t objectives_over(const sfdopt_study *h, size_t *over, size_t *unmeasured) {
  const double target = h->opt[SFDOPT_STUDY_INFILL_TARGET];
  size_t n = 0;
  *unmeasured = 0;
  for (size_t k = 0; k < h->no; ++k) {
    if (h->out[k].role != SFDOPT_STUDY_OBJECTIVE) continue;
    const double e = h->r.fit[k].val_max;
    *unmeasured += isnan(e);
    if (!(e > target)) continue;
    size_t pos = n++;
    for (; pos > 0 && e > h->r.fit[over[pos - 1]].val_max; --pos) over[pos] = over[pos - 1];
    over[pos] = k;
  }
  return n;
}

/* infill_round's status when no designs could be chosen: the infill ends
 * there, the run goes on (R->infill_end says why). */
enum { INFILL_ENDED = 1 };

/* One infill round: its designs chosen, evaluated and the surrogates
 * refitted. */
static int infill_round(sfdopt_study *h, const size_t *over, size_t n_over, size_t q) {
  study_results *R = &h->r;
  study_batch *b = &R->b[SFDOPT_STUDY_PHASE_DESIGNS];
  size_t m;
  double *x, *y, *c;
  int rc = training_set(h, &m, &x, &y, &c);
  if (rc != SFDOPT_OK) return rc;
  rc = study_infill_select(h, R->infill_rounds, over, n_over, m, x, y, c, q, &b->x[h->nv * b->n]);
  free(x), free(y), free(c);
  if (rc != SFDOPT_OK && rc != SFDOPT_ENOMEM) { /* the infill ends, the study goes on */
    snprintf(R->infill_end, sizeof R->infill_end, "round %zu's designs could not be chosen (%.400s)",
             R->infill_rounds + 1, h->errmsg);
    h->errmsg[0] = '\0';
    return INFILL_ENDED;
  }
  if (rc != SFDOPT_OK) return rc;
  const size_t first = b->n;
  b->n += q; /* the rows stay as designs not evaluated if the batch does not run */
  R->infill_designs += q;
  ++R->infill_rounds;
  rc = evaluate_rows(h, b, first, q, SFDOPT_STUDY_PHASE_INFILL, SFDOPT_STUDY_STEP_VALIDATION);
  if (rc == SFDOPT_OK) rc = fit_surrogates(h, 1);
  return rc;
}

static int step_validation(sfdopt_study *h) {
  study_results *R = &h->r;
  const size_t nval = R->b[SFDOPT_STUDY_PHASE_VALIDATION].n, no = h->no;
  const size_t budget = nval ? study_opt_size(h, SFDOPT_STUDY_INFILL_BUDGET) : 0;
  const size_t batch = study_opt_size(h, SFDOPT_STUDY_INFILL_BATCH);
  const size_t max_rounds = 1 + (budget + batch - 1) / batch;
  R->round_designs = malloc(sizeof *R->round_designs * max_rounds);
  R->round_err = malloc(sizeof *R->round_err * 2 * no * max_rounds);
  size_t *over = malloc(sizeof *over * no);
  if (!R->round_designs || !R->round_err || !over) {
    free(over);
    return no_memory(h, "the validation", nval);
  }
  int rc = evaluate(h, SFDOPT_STUDY_PHASE_VALIDATION, SFDOPT_STUDY_STEP_VALIDATION);
  if (rc == SFDOPT_OK) validate(h);
  while (rc == SFDOPT_OK) {
    size_t unmeasured;
    const size_t n_over = objectives_over(h, over, &unmeasured);
    const size_t left = budget - R->infill_designs;
    R->target_met = n_over == 0 && unmeasured == 0;
    const char *end = R->target_met ? "the target is met"
                      : nval == 0   ? "no validation designs"
                      : n_over == 0 ? "an objective has no validation error (every validation "
                                      "design failed for it)"
                      : budget == 0 ? "infill is off (SFDOPT_STUDY_INFILL_BUDGET 0)"
                      : left == 0   ? "the budget is spent"
                                    : NULL;
    if (end) {
      snprintf(R->infill_end, sizeof R->infill_end, "%s", end);
      break;
    }
    if (study_stop_requested(h)) {
      study_msg(h, "sfdopt_study_run: stopped during the validation step, after %zu infill "
                   "rounds", R->infill_rounds);
      rc = SFDOPT_ECANCELLED;
      break;
    }
    rc = infill_round(h, over, n_over, left < batch ? left : batch);
    if (rc == SFDOPT_OK) validate(h);
  }
  if (rc == INFILL_ENDED) rc = SFDOPT_OK;
  free(over);
  return rc;
}

/* ---- step 6: the choice ----------------------------------------------------- */

static int same_x(const double *a, const double *b, size_t n) {
  for (size_t j = 0; j < n; ++j)
    if (a[j] != b[j]) return 0;
  return 1;
}

static int step_choice(sfdopt_study *h) {
  study_results *R = &h->r;
  const size_t nv = h->nv, nobj = study_objective_count(h);
  const int choice = study_opt_int(h, SFDOPT_STUDY_CHOICE);
  R->n_rules = 2 + nobj;
  R->chosen_rule = choice == SFDOPT_STUDY_CHOICE_MIN
                       ? 2 + study_opt_size(h, SFDOPT_STUDY_CHOICE_OBJECTIVE)
                       : (size_t)choice;
  R->pick = calloc(R->n_rules, sizeof *R->pick);
  R->row = calloc(R->n_rules, sizeof *R->row);
  double *start = malloc(sizeof *start * nv), *sp = malloc(sizeof *sp * h->no);
  int rc = R->pick && R->row && start && sp ? SFDOPT_OK : no_memory(h, "the choice", R->n_rules);
  if (rc == SFDOPT_OK) {
    study_start_of(h, start);
    rc = study_predict_all(h, start, sp);
    if (rc != SFDOPT_OK)
      study_msg(h, "sfdopt_study_run: choice: the surrogates cannot be evaluated at the start "
                   "design (%s)", sfdopt_strerror(rc));
  }
  for (size_t r = 0; rc == SFDOPT_OK && r < R->n_rules; ++r) {
    R->pick[r] = 0;
    if (R->optimiser == SFDOPT_STUDY_OPTIMISER_NSGA2)
      rc = study_choose(h, r, R->n_front, R->front_pred, sp, &R->pick[r]);
    if (rc != SFDOPT_OK) no_memory(h, "the choice", R->n_front);
  }
  /* the verification rows: the start, the optimum, then each other rule's
   * pick unless an earlier row holds its design */
  size_t rows = 2;
  for (size_t r = 0; rc == SFDOPT_OK && r < R->n_rules; ++r) {
    const double *x = &R->front_x[nv * R->pick[r]];
    if (r == R->chosen_rule) {
      R->row[r] = 1;
      continue;
    }
    const double *opt = &R->front_x[nv * R->pick[R->chosen_rule]];
    size_t row = same_x(x, start, nv) ? 0 : same_x(x, opt, nv) ? 1 : rows;
    for (size_t e = 0; row == rows && e < r; ++e)
      if (e != R->chosen_rule && R->row[e] >= 2 && same_x(x, &R->front_x[nv * R->pick[e]], nv))
        row = R->row[e];
    R->row[r] = row;
    if (row == rows) ++rows;
  }
  if (rc == SFDOPT_OK) {
    study_batch *b = &R->b[SFDOPT_STUDY_PHASE_VERIFICATION];
    if (study_batch_alloc(b, rows, nv, h->no, h->ncomp)) {
      rc = no_memory(h, "the verification", rows);
    } else {
      memcpy(b->x, start, sizeof *start * nv);
      for (size_t r = 0; r < R->n_rules; ++r)
        if (R->row[r] > 0)
          memcpy(&b->x[nv * R->row[r]], &R->front_x[nv * R->pick[r]], sizeof *start * nv);
      R->verify_rows = rows;
      b->n = 0; /* no designs of the phase until step 7 evaluates them */
    }
  }
  free(start), free(sp);
  return rc;
}

/* ---- step 7: verification; step 8: sensitivity ----------------------------- */

static int step_verification(sfdopt_study *h) {
  study_batch *b = &h->r.b[SFDOPT_STUDY_PHASE_VERIFICATION];
  b->n = h->r.verify_rows;
  const int rc = evaluate(h, SFDOPT_STUDY_PHASE_VERIFICATION, SFDOPT_STUDY_STEP_VERIFICATION);
  predict_batch(h, b);
  return rc;
}

static int step_sensitivity(sfdopt_study *h) {
  study_results *R = &h->r;
  const size_t np = study_opt_size(h, SFDOPT_STUDY_SENSITIVITY_POINTS), nv = h->nv, no = h->no;
  const size_t width = 1 + no;
  if (np == 0) return SFDOPT_OK;
  R->sens = malloc(sizeof *R->sens * nv * np * width);
  double *u = malloc(sizeof *u * nv), *xt = malloc(sizeof *xt * nv), *x = malloc(sizeof *x * nv);
  int *flags = malloc(sizeof *flags * nv);
  int rc = R->sens && u && xt && x && flags ? SFDOPT_OK : no_memory(h, "the sensitivity", np);
  if (rc == SFDOPT_OK) {
    R->n_sens = np;
    study_map_flags(h, SFDOPT_STUDY_FIT_LAYOUT, flags);
    const double *opt = &R->front_x[nv * R->pick[R->chosen_rule]];
    for (size_t j = 0; j < nv; ++j)
      for (size_t i = 0; i < np; ++i) {
        /* along variable j, laid out as its designs are; the others at the optimum */
        const double t = np > 1 ? (double)i / (double)(np - 1) : 0.5;
        for (size_t l = 0; l < nv; ++l) u[l] = t;
        study_to_physical(h, flags, u, xt);
        memcpy(x, opt, sizeof *x * nv);
        x[j] = xt[j];
        double *row = &R->sens[width * (np * j + i)];
        row[0] = x[j];
        if (study_predict_all(h, x, row + 1) != SFDOPT_OK)
          for (size_t k = 0; k < no; ++k) row[1 + k] = NAN;
      }
  }
  free(u), free(xt), free(x), free(flags);
  return rc;
}

/* ---- the run ---------------------------------------------------------------- */

/* What a run needs that no setter could check alone. */
static int check_run(sfdopt_study *h) {
  static const char *const fn = "sfdopt_study_run";
  const size_t nobj = study_objective_count(h);
  if (!h->eval) {
    study_msg(h, "%s: no evaluator (sfdopt_study_set_evaluator)", fn);
    return SFDOPT_EINVAL;
  }
  if (nobj == 0) {
    study_msg(h, "%s: no output has the role SFDOPT_STUDY_OBJECTIVE: at least one objective is "
                 "needed", fn);
    return SFDOPT_EINVAL;
  }
  for (size_t j = 0; h->start_set && j < h->nv; ++j)
    if (!(h->start[j] >= h->var[j].lo && h->start[j] <= h->var[j].hi)) {
      study_msg(h, "%s: the start design's x[%zu] (%s) = %g is outside its bounds [%g, %g]", fn,
                j, h->var[j].name, h->start[j], h->var[j].lo, h->var[j].hi);
      return SFDOPT_EINVAL;
    }
  if (study_opt_int(h, SFDOPT_STUDY_CHOICE) == SFDOPT_STUDY_CHOICE_MIN &&
      study_opt_size(h, SFDOPT_STUDY_CHOICE_OBJECTIVE) >= nobj) {
    study_msg(h, "%s: SFDOPT_STUDY_CHOICE_OBJECTIVE = %zu is not an objective's rank (the study "
                 "has %zu objectives)", fn, study_opt_size(h, SFDOPT_STUDY_CHOICE_OBJECTIVE), nobj);
    return SFDOPT_EINVAL;
  }
  if (study_opt_int(h, SFDOPT_STUDY_OPTIMISER) == SFDOPT_STUDY_OPTIMISER_SQP && nobj > 1) {
    study_msg(h, "%s: SFDOPT_STUDY_OPTIMISER = SQP takes one objective, the study has %zu", fn,
              nobj);
    return SFDOPT_EINVAL;
  }
  for (size_t j = 0; j < h->nv; ++j)
    if (study_opt_int(h, SFDOPT_STUDY_INPUT_MAP) == SFDOPT_STUDY_FIT_LOG && !(h->var[j].lo > 0)) {
      study_msg(h, "%s: SFDOPT_STUDY_INPUT_MAP = log needs every lo > 0; variable %zu (%s) has "
                   "lo = %g", fn, j, h->var[j].name, h->var[j].lo);
      return SFDOPT_EINVAL;
    }
  const size_t need = 2 * (h->nv + 1);
  if (study_opt_size(h, SFDOPT_STUDY_SAMPLES) < need) {
    study_msg(h, "%s: SFDOPT_STUDY_SAMPLES = %zu is below 2 (n_vars + 1) = %zu, the fewest a "
                 "surrogate is fitted to", fn, study_opt_size(h, SFDOPT_STUDY_SAMPLES), need);
    return SFDOPT_EINVAL;
  }
  return SFDOPT_OK;
}

static int run_steps(sfdopt_study *h) {
  int rc;
  for (int s = SFDOPT_STUDY_STEP_LHS; s <= SFDOPT_STUDY_STEP_SENSITIVITY; ++s) {
    if ((rc = begin(h, s)) != SFDOPT_OK) return rc;
    switch (s) {
    case SFDOPT_STUDY_STEP_LHS: rc = step_lhs(h); break;
    case SFDOPT_STUDY_STEP_EVALUATION:
      rc = evaluate(h, SFDOPT_STUDY_PHASE_DESIGNS, SFDOPT_STUDY_STEP_EVALUATION);
      break;
    case SFDOPT_STUDY_STEP_SURROGATES: rc = step_surrogates(h); break;
    case SFDOPT_STUDY_STEP_VALIDATION: rc = step_validation(h); break;
    case SFDOPT_STUDY_STEP_OPTIMISATION: rc = study_optimise(h); break;
    case SFDOPT_STUDY_STEP_CHOICE: rc = step_choice(h); break;
    case SFDOPT_STUDY_STEP_VERIFICATION: rc = step_verification(h); break;
    default: rc = step_sensitivity(h); break;
    }
    if (rc != SFDOPT_OK) return rc;
    end(h, s);
  }
  return SFDOPT_OK;
}

int sfdopt_study_run(sfdopt_study *h) {
  if (!h) return SFDOPT_EINVAL;
  if (h->running) {
    study_msg(h, "sfdopt_study_run: the study is already running");
    return SFDOPT_EINVAL;
  }
  int rc = check_run(h);
  if (rc != SFDOPT_OK) return rc;
  study_results_free(&h->r, h->no);
  study_stop_set(h, 0);
  h->running = 1;
  rc = run_steps(h);
  h->running = 0;
  return rc;
}
