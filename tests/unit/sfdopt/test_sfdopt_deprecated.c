/* libsfdopt's deprecated names, kept through 0.x, still work: each gives
 * what its new name gives, and the old header names still lead to them.
 * Compiled with -Wno-deprecated-declarations (tests/CMakeLists.txt). */
#include "rotorsfd/sfdopt.h" /* the old umbrella and part names, forwarding */
#include "rotorsfd/sfdopt_lhs.h"
#include "rotorsfd/sfdopt_nsga2.h"
#include "rotorsfd/sfdopt_pareto.h"
#include "rotorsfd/sfdopt_rbf.h"
#include "rotorsfd/sfdopt_sqp.h"
#include "rotorsfd/sfdopt_status.h"
#include "rotorsfd/sfdopt_version.h"
#include "test_util.h"

static void status_and_reason_aliases(void **state) {
  (void)state;
  assert_int_equal(SFDOPT_STOPPED, SFDOPT_ECANCELLED);
  assert_int_equal(SFDOPT_ECANCELLED, -6);
  assert_string_equal(sfdopt_strerror(SFDOPT_STOPPED), sfdopt_strerror(SFDOPT_ECANCELLED));
  assert_int_equal(SFDOPT_SQP_STOPPED, SFDOPT_SQP_CANCELLED);
  assert_int_equal(SFDOPT_SQP_CANCELLED, 9);
  assert_string_equal(sfdopt_sqp_reason_to_string(SFDOPT_SQP_STOPPED),
                      sfdopt_sqp_reason_to_string(SFDOPT_SQP_CANCELLED));
}

/* Counts its calls; cancels the search after the second outer iteration. */
static int progress_cancel_at_2(void *userdata, size_t outer, double dmin, double phi) {
  (void)dmin;
  (void)phi;
  ++*(size_t *)userdata;
  return outer >= 2;
}

static sfdopt_lhs *lhs_make(void) {
  sfdopt_lhs *h = NULL;
  assert_int_equal(sfdopt_lhs_create(&h, 12, 3), SFDOPT_OK);
  assert_int_equal(sfdopt_lhs_set_seed(h, 7), SFDOPT_OK);
  return h;
}

static void lhs_old_names(void **state) {
  (void)state;
  sfdopt_lhs *a = lhs_make(), *b = lhs_make();
  assert_int_equal(sfdopt_lhs_n_points(a), sfdopt_lhs_point_count(a));
  assert_int_equal(sfdopt_lhs_n_points(a), 12);
  assert_int_equal(sfdopt_lhs_n_dims(a), sfdopt_lhs_dim_count(a));
  assert_int_equal(sfdopt_lhs_n_dims(a), 3);
  assert_int_equal(sfdopt_lhs_n_points(NULL), 0);
  assert_int_equal(sfdopt_lhs_set_progress(NULL, NULL, NULL), SFDOPT_EINVAL);

  /* the old setter installs the callback as the new one does: the same
   * calls, the same cancelled run, the same design */
  size_t calls_a = 0, calls_b = 0;
  double xa[12 * 3], xb[12 * 3];
  assert_int_equal(sfdopt_lhs_set_progress_callback(a, progress_cancel_at_2, &calls_a),
                   SFDOPT_OK);
  assert_int_equal(sfdopt_lhs_set_progress(b, progress_cancel_at_2, &calls_b), SFDOPT_OK);
  assert_int_equal(sfdopt_lhs_generate(a, xa), SFDOPT_ECANCELLED);
  assert_int_equal(sfdopt_lhs_generate(b, xb), SFDOPT_STOPPED);
  assert_int_equal(calls_a, 2);
  assert_int_equal(calls_b, calls_a);
  assert_memory_equal(xa, xb, sizeof xa);
  /* and removes it */
  assert_int_equal(sfdopt_lhs_set_progress(b, NULL, NULL), SFDOPT_OK);
  assert_int_equal(sfdopt_lhs_generate(b, xb), SFDOPT_OK);
  assert_int_equal(calls_b, 2);
  sfdopt_lhs_destroy(a);
  sfdopt_lhs_destroy(b);
}

static void rbf_old_names(void **state) {
  (void)state;
  sfdopt_rbf *h = NULL;
  assert_int_equal(sfdopt_rbf_create(&h, 1, 1), SFDOPT_OK);
  assert_int_equal(sfdopt_rbf_n_points(h), 0);
  const double x[5] = {0, 0.25, 0.5, 0.75, 1}, y[5] = {1, 0.5, 0, 0.5, 1};
  assert_int_equal(sfdopt_rbf_fit(h, 5, x, y), SFDOPT_OK);
  assert_int_equal(sfdopt_rbf_n_points(h), sfdopt_rbf_point_count(h));
  assert_int_equal(sfdopt_rbf_n_points(h), 5);
  assert_int_equal(sfdopt_rbf_n_points(NULL), 0);
  sfdopt_rbf_destroy(h);
}

/* Schaffer's problem: f = (x^2, (x - 2)^2), front x in [0, 2]. */
static int schaffer(void *userdata, const double *x, double *f, double *g) {
  (void)userdata;
  (void)g;
  f[0] = x[0] * x[0];
  f[1] = (x[0] - 2) * (x[0] - 2);
  return 0;
}

static int cancel_after_gen_1(void *userdata, const sfdopt_nsga2 *h, size_t gen) {
  (void)userdata;
  (void)h;
  return gen >= 1;
}

static void nsga2_old_names(void **state) {
  (void)state;
  sfdopt_nsga2 *h = NULL;
  const double lo = -4, hi = 4;
  assert_int_equal(sfdopt_nsga2_create(&h, 1, 2, 0), SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_set_bounds(h, &lo, &hi), SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_set_objective(h, schaffer, NULL), SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_set(h, SFDOPT_NSGA2_POPULATION, 8), SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_set(h, SFDOPT_NSGA2_GENERATIONS, 3), SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_set_seed(h, 1), SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_population_size(h), 0);
  assert_int_equal(sfdopt_nsga2_run(h), SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_population_size(h), sfdopt_nsga2_population_count(h));
  assert_int_equal(sfdopt_nsga2_population_size(h), 8);
  assert_int_equal(sfdopt_nsga2_front_size(h), sfdopt_nsga2_front_count(h));
  assert_true(sfdopt_nsga2_front_size(h) >= 1);
  assert_true(sfdopt_nsga2_evaluations(h) == sfdopt_nsga2_evaluation_count(h));
  assert_true(sfdopt_nsga2_evaluations(h) == 8 * 4);
  /* a cancelled run returns the old status name's value */
  assert_int_equal(sfdopt_nsga2_set_generation_callback(h, cancel_after_gen_1, NULL), SFDOPT_OK);
  assert_int_equal(sfdopt_nsga2_run(h), SFDOPT_STOPPED);
  assert_true(sfdopt_nsga2_evaluations(h) == 8 * 2);
  sfdopt_nsga2_destroy(h);
}

/* x0^2 + 100 x1^2 with its gradient; asks the run to cancel at its third
 * call, which the first line search always reaches (a full BFGS step from
 * the identity overshoots x1 a hundredfold). */
typedef struct {
  sfdopt_sqp *s;
  size_t calls, cancel_at;
} sqp_probe;

static int narrow_bowl(void *userdata, const double *x, double *f, double *grad) {
  sqp_probe *p = userdata;
  if (++p->calls == p->cancel_at) sfdopt_sqp_force_stop(p->s);
  *f = x[0] * x[0] + 100 * x[1] * x[1];
  if (grad) {
    grad[0] = 2 * x[0];
    grad[1] = 200 * x[1];
  }
  return 0;
}

static void sqp_old_names(void **state) {
  (void)state;
  sfdopt_sqp *s = NULL;
  assert_int_equal(sfdopt_sqp_create(&s, 2, 0, 0), SFDOPT_OK);
  sqp_probe p = {s, 0, 0};
  assert_int_equal(sfdopt_sqp_set_objective(s, narrow_bowl, 1, &p), SFDOPT_OK);
  double x[2] = {1, 1}, f;
  assert_int_equal(sfdopt_sqp_run(s, x, &f), SFDOPT_OK);
  assert_int_equal(sfdopt_sqp_iterations(s), sfdopt_sqp_iteration_count(s));
  assert_true(sfdopt_sqp_iterations(s) > 0);
  assert_int_equal(sfdopt_sqp_evaluations(s), sfdopt_sqp_evaluation_count(s));
  assert_int_equal(sfdopt_sqp_evaluations(s), p.calls);
  assert_int_equal(sfdopt_sqp_gradient_evaluations(s), sfdopt_sqp_gradient_evaluation_count(s));
  assert_true(sfdopt_sqp_gradient_evaluations(s) > 0);
  assert_int_equal(sfdopt_sqp_iterations(NULL), 0);

  p.calls = 0;
  p.cancel_at = 3;
  x[0] = x[1] = 1;
  assert_int_equal(sfdopt_sqp_run(s, x, &f), SFDOPT_STOPPED);
  assert_int_equal(sfdopt_sqp_termination(s), SFDOPT_SQP_STOPPED);
  assert_int_equal(p.calls, 3);
  sfdopt_sqp_destroy(s);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(status_and_reason_aliases), cmocka_unit_test(lhs_old_names),
      cmocka_unit_test(rbf_old_names),             cmocka_unit_test(nsga2_old_names),
      cmocka_unit_test(sqp_old_names),
  };
  return cmocka_run_group_tests_name("sfdopt_deprecated", tests, NULL, NULL);
}
