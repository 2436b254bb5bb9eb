/* Shared by the study engine's tests: closed-form "simulators" behind the
 * engine's batch callback. */
#ifndef TEST_SFDOPT_STUDY_UTIL_H
#define TEST_SFDOPT_STUDY_UTIL_H

#include <stdlib.h>

#include "rotorsfd/sfdopt/study.h"
#include "test_util.h"

/* A closed form: y[n_outputs] and, for outputs with components, c at x. */
typedef void (*study_test_fn)(const double *x, double *y, double *c);

typedef struct study_test_sim {
  study_test_fn f;
  int (*fails)(const double *x); /* non-zero: the design fails (NULL: none) */
  size_t n_vars, n_outputs, n_components;
  int reverse;       /* evaluate the rows last to first */
  int return_code;   /* returned from the batch of phase fail_phase */
  int fail_phase;
  size_t batches, rows;
  sfdopt_study *stop_in_batch; /* force_stop it from inside the batch of stop_phase */
  int stop_phase;
} study_test_sim;

static inline int study_test_eval(void *ud, int phase, size_t n, const double *x, double *y,
                                  double *c, int *status, char *why, size_t why_size) {
  study_test_sim *s = ud;
  ++s->batches;
  s->rows += n;
  if (s->stop_in_batch && phase == s->stop_phase) sfdopt_study_force_stop(s->stop_in_batch);
  if (s->return_code && phase == s->fail_phase) return s->return_code;
  for (size_t r = 0; r < n; ++r) {
    const size_t i = s->reverse ? n - 1 - r : r;
    const double *xi = &x[s->n_vars * i];
    double *ci = c ? &c[s->n_components * i] : NULL;
    if (s->fails && s->fails(xi)) {
      status[i] = -7;
      snprintf(&why[why_size * i], why_size, "design %zu: x0 = %g is out of the rule", i, xi[0]);
      for (size_t k = 0; k < s->n_outputs; ++k) y[s->n_outputs * i + k] = 1e300; /* ignored */
      continue;
    }
    status[i] = 0;
    s->f(xi, &y[s->n_outputs * i], ci);
  }
  return 0;
}

/* A study of sim's sizes with the evaluator set. */
static inline sfdopt_study *study_test_make(study_test_sim *sim) {
  sfdopt_study *h = NULL;
  assert_int_equal(sfdopt_study_create(&h, sim->n_vars, sim->n_outputs), SFDOPT_OK);
  assert_int_equal(sfdopt_study_set_evaluator(h, study_test_eval, sim), SFDOPT_OK);
  return h;
}

/* The verified design of row `row`: x and evaluated y. */
static inline void study_test_verified(const sfdopt_study *h, size_t row, double *x, double *y) {
  int status = 1;
  assert_true(row < sfdopt_study_design_count(h, SFDOPT_STUDY_PHASE_VERIFICATION));
  assert_int_equal(sfdopt_study_design(h, SFDOPT_STUDY_PHASE_VERIFICATION, row, x, y, NULL,
                                       &status), SFDOPT_OK);
  assert_int_equal(status, 0);
}

#endif
