/* Shared by the RBF surrogate's tests: a handle with the given options. */
#ifndef TEST_SFDOPT_RBF_UTIL_H
#define TEST_SFDOPT_RBF_UTIL_H

#include "rotorsfd/sfdopt/rbf.h"
#include "test_util.h"

static inline sfdopt_rbf *rbf_make(size_t d, size_t m, int kernel, double eps, int degree,
                                   double smoothing) {
  sfdopt_rbf *h;
  assert_int_equal(sfdopt_rbf_create(&h, d, m), SFDOPT_OK);
  assert_int_equal(sfdopt_rbf_set(h, SFDOPT_RBF_KERNEL, kernel), SFDOPT_OK);
  assert_int_equal(sfdopt_rbf_set(h, SFDOPT_RBF_EPSILON, eps), SFDOPT_OK);
  assert_int_equal(sfdopt_rbf_set(h, SFDOPT_RBF_DEGREE, degree), SFDOPT_OK);
  assert_int_equal(sfdopt_rbf_set(h, SFDOPT_RBF_SMOOTHING, smoothing), SFDOPT_OK);
  return h;
}

#endif
