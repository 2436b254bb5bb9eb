/* The study's results: their storage and the getters (rotorsfd/sfdopt/study.h).
 * Each getter answers once the run has reached the step that makes its
 * result; SFDOPT_EINVAL before, and for bad arguments. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "study/study_internal.h"

static void batch_free(study_batch *b) {
  free(b->x), free(b->y), free(b->c), free(b->pred), free(b->status), free(b->why);
  memset(b, 0, sizeof *b);
}

int study_batch_alloc(study_batch *b, size_t n, size_t nv, size_t no, size_t ncomp) {
  memset(b, 0, sizeof *b);
  const size_t m = n ? n : 1;
  b->x = calloc(m * nv, sizeof *b->x);
  b->y = malloc(sizeof *b->y * m * no);
  b->c = ncomp ? malloc(sizeof *b->c * m * ncomp) : NULL;
  b->pred = malloc(sizeof *b->pred * m * no);
  b->status = malloc(sizeof *b->status * m);
  b->why = calloc(m, STUDY_WHY);
  if (!b->x || !b->y || (ncomp && !b->c) || !b->pred || !b->status || !b->why) {
    batch_free(b);
    return SFDOPT_ENOMEM;
  }
  for (size_t i = 0; i < m * no; ++i) b->y[i] = b->pred[i] = NAN;
  for (size_t i = 0; i < m * ncomp; ++i) b->c[i] = NAN;
  for (size_t i = 0; i < m; ++i) {
    b->status[i] = SFDOPT_STUDY_NOT_EVALUATED;
    strcpy(&b->why[STUDY_WHY * i], "not evaluated");
  }
  b->n = n;
  return SFDOPT_OK;
}

void study_results_free(study_results *r, size_t n_outputs) {
  for (int p = 0; p < 4; ++p) batch_free(&r->b[p]);
  for (size_t k = 0; r->fit && k < n_outputs; ++k) study_fit_free(&r->fit[k]);
  free(r->round_designs), free(r->round_err);
  free(r->fit), free(r->front_x), free(r->front_pred), free(r->pick), free(r->row), free(r->sens);
  memset(r, 0, sizeof *r);
}

int sfdopt_study_result(const sfdopt_study *h, sfdopt_study_result_id what, double *value) {
  if (!h || !value) return SFDOPT_EINVAL;
  const study_results *R = &h->r;
  int need;
  double v;
  switch (what) {
  case SFDOPT_STUDY_RESULT_STEP: need = 0, v = R->step; break;
  case SFDOPT_STUDY_RESULT_LHS_MIN_DISTANCE: need = SFDOPT_STUDY_STEP_LHS, v = R->lhs_dmin; break;
  case SFDOPT_STUDY_RESULT_VALIDATION_MIN_DISTANCE:
    need = SFDOPT_STUDY_STEP_LHS, v = R->val_dmin;
    break;
  case SFDOPT_STUDY_RESULT_FAILED_DESIGNS:
    need = SFDOPT_STUDY_STEP_EVALUATION, v = (double)R->failed[SFDOPT_STUDY_PHASE_DESIGNS];
    break;
  case SFDOPT_STUDY_RESULT_FAILED_VALIDATION:
    need = SFDOPT_STUDY_STEP_VALIDATION, v = (double)R->failed[SFDOPT_STUDY_PHASE_VALIDATION];
    break;
  case SFDOPT_STUDY_RESULT_ITERATIONS:
    need = SFDOPT_STUDY_STEP_OPTIMISATION, v = (double)R->iterations;
    break;
  case SFDOPT_STUDY_RESULT_SURROGATE_EVALUATIONS:
    need = SFDOPT_STUDY_STEP_OPTIMISATION, v = (double)R->sur_evaluations;
    break;
  case SFDOPT_STUDY_RESULT_OPTIMISER: need = SFDOPT_STUDY_STEP_OPTIMISATION, v = R->optimiser; break;
  case SFDOPT_STUDY_RESULT_EVALUATIONS: need = 0, v = (double)R->evaluations; break;
  case SFDOPT_STUDY_RESULT_INFILL_DESIGNS:
    need = SFDOPT_STUDY_STEP_VALIDATION, v = (double)R->infill_designs;
    break;
  case SFDOPT_STUDY_RESULT_INFILL_ROUNDS:
    need = SFDOPT_STUDY_STEP_VALIDATION, v = (double)R->infill_rounds;
    break;
  case SFDOPT_STUDY_RESULT_INFILL_TARGET_MET:
    need = SFDOPT_STUDY_STEP_VALIDATION, v = R->target_met;
    break;
  default: return SFDOPT_EINVAL;
  }
  if (R->step < need) return SFDOPT_EINVAL;
  *value = v;
  return SFDOPT_OK;
}

static const study_batch *batch_of(const sfdopt_study *h, sfdopt_study_phase phase, size_t i) {
  if (!h || phase < SFDOPT_STUDY_PHASE_DESIGNS || phase > SFDOPT_STUDY_PHASE_VERIFICATION)
    return NULL;
  const study_batch *b = &h->r.b[phase];
  return i < b->n ? b : NULL;
}

size_t sfdopt_study_design_count(const sfdopt_study *h, sfdopt_study_phase phase) {
  if (!h || phase < SFDOPT_STUDY_PHASE_DESIGNS || phase > SFDOPT_STUDY_PHASE_VERIFICATION)
    return 0;
  return h->r.b[phase].n;
}

int sfdopt_study_design(const sfdopt_study *h, sfdopt_study_phase phase, size_t i, double *x,
                        double *y, double *pred, int *status) {
  const study_batch *b = batch_of(h, phase, i);
  if (!b) return SFDOPT_EINVAL;
  if (x) memcpy(x, &b->x[h->nv * i], sizeof *x * h->nv);
  if (y) memcpy(y, &b->y[h->no * i], sizeof *y * h->no);
  if (pred) memcpy(pred, &b->pred[h->no * i], sizeof *pred * h->no);
  if (status) *status = b->status[i];
  return SFDOPT_OK;
}

int sfdopt_study_design_components(const sfdopt_study *h, sfdopt_study_phase phase, size_t i,
                                   double *c) {
  const study_batch *b = batch_of(h, phase, i);
  if (!b || (h->ncomp && !c)) return SFDOPT_EINVAL;
  if (h->ncomp) memcpy(c, &b->c[h->ncomp * i], sizeof *c * h->ncomp);
  return SFDOPT_OK;
}

const char *sfdopt_study_design_message(const sfdopt_study *h, sfdopt_study_phase phase,
                                        size_t i) {
  const study_batch *b = batch_of(h, phase, i);
  return b ? &b->why[STUDY_WHY * i] : "";
}

int sfdopt_study_design_feasible(const sfdopt_study *h, sfdopt_study_phase phase, size_t i,
                                 int *met) {
  const study_batch *b = batch_of(h, phase, i);
  if (!b || !met) return SFDOPT_EINVAL;
  *met = study_constraint_count(h) == 0 ? 1
         : b->status[i] != 0           ? -1
                                       : study_values_feasible(h, &b->y[h->no * i]);
  return SFDOPT_OK;
}

int sfdopt_study_surrogate_get(const sfdopt_study *h, size_t k, sfdopt_study_surrogate_field f,
                               double *value) {
  if (!h || !value || !h->r.fit || k >= h->no) return SFDOPT_EINVAL;
  const study_fit *s = &h->r.fit[k];
  double v;
  switch (f) {
  case SFDOPT_STUDY_SURROGATE_KERNEL: v = s->kernel; break;
  case SFDOPT_STUDY_SURROGATE_TRANSFORM: v = s->transform; break;
  case SFDOPT_STUDY_SURROGATE_INPUT_MAP: v = s->input_map; break;
  case SFDOPT_STUDY_SURROGATE_EPSILON: v = s->epsilon; break;
  case SFDOPT_STUDY_SURROGATE_CANDIDATES: v = (double)s->candidates; break;
  case SFDOPT_STUDY_SURROGATE_LOO_MEAN: v = s->loo_mean; break;
  case SFDOPT_STUDY_SURROGATE_LOO_MAX: v = s->loo_max; break;
  case SFDOPT_STUDY_SURROGATE_VALIDATION_MEAN: v = s->val_mean; break;
  case SFDOPT_STUDY_SURROGATE_VALIDATION_MAX: v = s->val_max; break;
  case SFDOPT_STUDY_SURROGATE_VALIDATION_WORST: v = s->val_worst; break;
  case SFDOPT_STUDY_SURROGATE_FAMILY: v = s->family; break;
  default: return SFDOPT_EINVAL;
  }
  *value = v;
  return SFDOPT_OK;
}

int sfdopt_study_predict(const sfdopt_study *h, const double *x, double *y) {
  if (!h || !x || !y || !h->r.fit) return SFDOPT_EINVAL;
  for (size_t j = 0; j < h->nv; ++j)
    if (!isfinite(x[j])) return SFDOPT_EINVAL;
  double *t = malloc(sizeof *t * h->no);
  if (!t) return SFDOPT_ENOMEM;
  const int rc = study_predict_all(h, x, t);
  if (rc == SFDOPT_OK) memcpy(y, t, sizeof *y * h->no);
  free(t);
  return rc;
}

int sfdopt_study_predict_sd(const sfdopt_study *h, const double *x, double *sd) {
  if (!h || !x || !sd || !h->r.fit) return SFDOPT_EINVAL;
  for (size_t j = 0; j < h->nv; ++j)
    if (!isfinite(x[j])) return SFDOPT_EINVAL;
  double *t = malloc(sizeof *t * h->no);
  if (!t) return SFDOPT_ENOMEM;
  int rc = SFDOPT_OK;
  for (size_t k = 0; rc == SFDOPT_OK && k < h->no; ++k) rc = study_predict_sd_output(h, k, x, &t[k]);
  if (rc == SFDOPT_OK) memcpy(sd, t, sizeof *sd * h->no);
  free(t);
  return rc;
}

size_t sfdopt_study_round_count(const sfdopt_study *h) {
  return h && h->r.step >= SFDOPT_STUDY_STEP_VALIDATION ? h->r.n_rounds : 0;
}

int sfdopt_study_round(const sfdopt_study *h, size_t r, size_t *designs, double *val_mean,
                       double *val_max) {
  if (!h || r >= sfdopt_study_round_count(h)) return SFDOPT_EINVAL;
  const double *e = &h->r.round_err[2 * h->no * r];
  if (designs) *designs = h->r.round_designs[r];
  if (val_mean) memcpy(val_mean, e, sizeof *val_mean * h->no);
  if (val_max) memcpy(val_max, e + h->no, sizeof *val_max * h->no);
  return SFDOPT_OK;
}

const char *sfdopt_study_infill_end(const sfdopt_study *h) {
  return h && h->r.step >= SFDOPT_STUDY_STEP_VALIDATION ? h->r.infill_end : "";
}

const char *sfdopt_study_termination(const sfdopt_study *h) {
  return h ? h->r.termination : "";
}

size_t sfdopt_study_front_count(const sfdopt_study *h) { return h ? h->r.n_front : 0; }

int sfdopt_study_front(const sfdopt_study *h, size_t i, double *x, double *pred) {
  if (!h || i >= h->r.n_front) return SFDOPT_EINVAL;
  if (x) memcpy(x, &h->r.front_x[h->nv * i], sizeof *x * h->nv);
  if (pred) memcpy(pred, &h->r.front_pred[h->no * i], sizeof *pred * h->no);
  return SFDOPT_OK;
}

size_t sfdopt_study_rule_count(const sfdopt_study *h) {
  return h && h->r.step >= SFDOPT_STUDY_STEP_CHOICE ? h->r.n_rules : 0;
}

int sfdopt_study_rule_pick(const sfdopt_study *h, size_t rule, size_t *front_index,
                           size_t *verification_row) {
  if (!h || h->r.step < SFDOPT_STUDY_STEP_CHOICE || rule >= h->r.n_rules) return SFDOPT_EINVAL;
  if (front_index) *front_index = h->r.pick[rule];
  if (verification_row) *verification_row = h->r.row[rule];
  return SFDOPT_OK;
}

int sfdopt_study_optimum(const sfdopt_study *h, double *x, double *pred) {
  if (!h || h->r.step < SFDOPT_STUDY_STEP_CHOICE) return SFDOPT_EINVAL;
  return sfdopt_study_front(h, h->r.pick[h->r.chosen_rule], x, pred);
}

int sfdopt_study_sensitivity(const sfdopt_study *h, size_t j, size_t *n, const double **data) {
  if (!h || !n || !data || j >= h->nv || h->r.step < SFDOPT_STUDY_STEP_SENSITIVITY)
    return SFDOPT_EINVAL;
  *n = h->r.n_sens;
  *data = h->r.n_sens ? &h->r.sens[(1 + h->no) * h->r.n_sens * j] : NULL;
  return SFDOPT_OK;
}
