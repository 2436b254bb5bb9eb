/* The Hock–Schittkowski table of tests/fixtures/hs_problems.h as a plain C
 * library, so that the scipy and NLopt peers (sqp_peers.py, through ctypes)
 * solve exactly the functions, gradients, bounds and starting points that
 * libsfdopt's benchmark solves. Built by sqp-compare.sh:
 *   cc -O2 -shared -fPIC -o sqp_hs_shim.so sqp_hs_shim.c -lm */
#include "../../tests/fixtures/hs_problems.h"

int hs_count(void) { return (int)HS_COUNT; }
const char *hs_name(int k) { return hs_problems[k].name; }
/* n, n_eq, n_ineq */
void hs_dims(int k, int *dims) {
  dims[0] = hs_problems[k].n;
  dims[1] = hs_problems[k].n_eq;
  dims[2] = hs_problems[k].n_ineq;
}
double hs_fstar(int k) { return hs_problems[k].fstar; }
/* x0, lo, hi (n each; +-HUGE_VAL when unbounded) */
void hs_start(int k, double *x0, double *lo, double *hi) {
  const hs_problem *p = &hs_problems[k];
  for (int j = 0; j < p->n; ++j) {
    x0[j] = p->x0[j];
    lo[j] = p->lo ? p->lo[j] : -HS_INF;
    hi[j] = p->hi ? p->hi[j] : HS_INF;
  }
}
int hs_obj(int k, const double *x, double *f, double *g) {
  return hs_problems[k].obj(NULL, x, f, g);
}
int hs_con(int k, const double *x, double *c, double *J) {
  return hs_problems[k].con ? hs_problems[k].con(NULL, x, c, J) : 0;
}
