/* libsfdopt's names before the API naming pass (docs/api-conventions.md),
 * kept through 0.x so that the ABI only grows: each calls its new name.
 * Their declarations, marked SFDOPT_DEPRECATED, close each public header. */
#include "rotorsfd/sfdopt/lhs.h"
#include "rotorsfd/sfdopt/nsga2.h"
#include "rotorsfd/sfdopt/rbf.h"
#include "rotorsfd/sfdopt/sqp.h"

size_t sfdopt_lhs_n_points(const sfdopt_lhs *h) { return sfdopt_lhs_point_count(h); }
size_t sfdopt_lhs_n_dims(const sfdopt_lhs *h) { return sfdopt_lhs_dim_count(h); }
int sfdopt_lhs_set_progress(sfdopt_lhs *h, sfdopt_lhs_progress_fn fn, void *userdata) {
  return sfdopt_lhs_set_progress_callback(h, fn, userdata);
}

size_t sfdopt_rbf_n_points(const sfdopt_rbf *h) { return sfdopt_rbf_point_count(h); }

size_t sfdopt_nsga2_population_size(const sfdopt_nsga2 *h) {
  return sfdopt_nsga2_population_count(h);
}
size_t sfdopt_nsga2_front_size(const sfdopt_nsga2 *h) { return sfdopt_nsga2_front_count(h); }
uint64_t sfdopt_nsga2_evaluations(const sfdopt_nsga2 *h) {
  return sfdopt_nsga2_evaluation_count(h);
}

size_t sfdopt_sqp_iterations(const sfdopt_sqp *s) { return sfdopt_sqp_iteration_count(s); }
size_t sfdopt_sqp_evaluations(const sfdopt_sqp *s) { return sfdopt_sqp_evaluation_count(s); }
size_t sfdopt_sqp_gradient_evaluations(const sfdopt_sqp *s) {
  return sfdopt_sqp_gradient_evaluation_count(s);
}
