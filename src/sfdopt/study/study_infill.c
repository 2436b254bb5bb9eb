/* The study's infill designs (step 4; docs/sfdopt-study.md, "Infill").
 *
 * The rounds stop on the objectives' largest relative validation error, so
 * the designs go where a relative error is most likely: each objective over
 * the target has a kriging model of ln value (its own surrogate when that is
 * one, else a Matern 5/2 GP fitted here in its surrogate's input map), whose
 * predicted variance is, to first order, the squared relative error of the
 * value; the batch maximises it (sfdopt_infill's maximum variance). The
 * batch's designs are shared out among those objectives, the worst first;
 * each objective's model is refitted at fixed hyperparameters with the
 * designs already chosen for the round, at its own believed values
 * (kriging believer, Ginsbourger, Le Riche & Carraro 2010), so that one
 * objective's designs keep away from another's. The validation designs are
 * never given to the models: they stay the stop rule's unseen test. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gp/gp_internal.h"
#include "rotorsfd/sfdopt/infill.h"
#include "study/study_internal.h"

/* Output k's criterion model over the m designs z (already in the cube of
 * its surrogate's input map), v receiving its fitted values (ln value, or
 * the value where one is <= 0): *gp, and *own whether it is fitted here. */
static int criterion_model(sfdopt_study *h, size_t k, size_t m, const double *z,
                           const double *y, const double *c, double *v, const sfdopt_gp **gp,
                           sfdopt_gp **own) {
  const study_fit *f = &h->r.fit[k];
  const int t = study_fitted_values(h, k, SFDOPT_STUDY_FIT_LOG, m, y, c, v)
                    ? SFDOPT_STUDY_FIT_LOG
                    : SFDOPT_STUDY_FIT_LINEAR;
  if (t == SFDOPT_STUDY_FIT_LINEAR) study_fitted_values(h, k, t, m, y, c, v);
  *own = NULL;
  if (f->gp && f->transform == t) { /* the surrogate is that model, fitted to these designs */
    *gp = f->gp;
    return SFDOPT_OK;
  }
  const int rc = study_fit_gp(h, m, z, v, 1, SFDOPT_GP_MATERN52, own);
  *gp = *own;
  return rc;
}

/* n designs x (physical) into the cube of input map flags. */
static void to_cube(const sfdopt_study *h, const int *flags, size_t n, const double *x,
                    double *z) {
  for (size_t i = 0; i < n; ++i) study_to_unit(h, flags, &x[h->nv * i], &z[h->nv * i]);
}

/* Output k's q_k designs of the round, after the p already chosen (xnew's
 * first p rows), into xnew's rows p .. p + q_k. */
static int select_for(sfdopt_study *h, size_t round, size_t rank, size_t k, size_t m,
                      const double *x, const double *y, const double *c, size_t p, size_t q_k,
                      double *xnew) {
  const size_t nv = h->nv, n = m + p;
  double *z = malloc(sizeof *z * nv * (n + q_k)), *v = malloc(sizeof *v * (n ? n : 1));
  int *flags = malloc(sizeof *flags * nv);
  const sfdopt_gp *gp = NULL;
  sfdopt_gp *own = NULL, *believed = NULL;
  sfdopt_infill *inf = NULL;
  int rc = z && v && flags ? SFDOPT_OK : SFDOPT_ENOMEM;
  const char *what = "its kriging model could not be fitted";
  if (rc == SFDOPT_OK) {
    study_map_flags(h, h->r.fit[k].input_map, flags);
    to_cube(h, flags, m, x, z);
    to_cube(h, flags, p, xnew, &z[nv * m]);
    rc = criterion_model(h, k, m, z, y, c, v, &gp, &own);
  }
  /* the round's earlier designs at the model's believed values */
  if (rc == SFDOPT_OK) what = "its kriging model could not take the round's earlier designs";
  for (size_t i = 0; rc == SFDOPT_OK && i < p; ++i)
    rc = sfdopt_gp_predict(gp, &z[nv * (m + i)], &v[m + i], NULL);
  if (rc == SFDOPT_OK && p > 0 && (rc = sfdopt_gp_refit_fixed(gp, n, z, v, &believed)) == SFDOPT_OK)
    gp = believed;
  if (rc == SFDOPT_OK) what = "the infill handle could not be set up";
  if (rc == SFDOPT_OK) rc = sfdopt_infill_create(&inf, nv);
  if (rc == SFDOPT_OK) rc = sfdopt_infill_set(inf, SFDOPT_INFILL_CRITERION, SFDOPT_INFILL_VARIANCE);
  /* a stream of its own per round and rank, from the study's seed */
  if (rc == SFDOPT_OK) rc = sfdopt_infill_set_seed(inf, h->seed + 2000 + 1000 * round + rank);
  if (rc == SFDOPT_OK) {
    rc = sfdopt_infill_select(inf, gp, n, z, v, q_k, &z[nv * n]);
    if (rc != SFDOPT_OK)
      study_msg(h, "sfdopt_study_run: infill: output %zu (%s): %s", k, h->out[k].name,
                sfdopt_infill_errmsg(inf));
  } else if (rc != SFDOPT_ENOMEM) {
    study_msg(h, "sfdopt_study_run: infill: output %zu (%s): %s (%s)", k, h->out[k].name, what,
              sfdopt_strerror(rc));
  }
  for (size_t i = 0; rc == SFDOPT_OK && i < q_k; ++i) {
    double *xi = &xnew[nv * (p + i)];
    study_to_physical(h, flags, &z[nv * (n + i)], xi);
    for (size_t j = 0; j < nv; ++j) /* the log map's rounding stays inside the bounds */
      xi[j] = fmin(fmax(xi[j], h->var[j].lo), h->var[j].hi);
  }
  if (rc == SFDOPT_ENOMEM) study_msg(h, "sfdopt_study_run: infill: out of memory");
  sfdopt_infill_destroy(inf);
  sfdopt_gp_destroy(believed);
  sfdopt_gp_destroy(own);
  free(z), free(v), free(flags);
  return rc;
}

int study_infill_select(sfdopt_study *h, size_t round, const size_t *over, size_t n_over,
                        size_t m, const double *x, const double *y, const double *c, size_t q,
                        double *xnew) {
  size_t p = 0;
  for (size_t r = 0; r < n_over && p < q; ++r) {
    /* q shared out, the worst objectives first taking the remainder */
    const size_t q_k = q / n_over + (r < q % n_over);
    if (q_k == 0) continue;
    const int rc = select_for(h, round, r, over[r], m, x, y, c, p, q_k, xnew);
    if (rc != SFDOPT_OK) return rc;
    p += q_k;
  }
  return SFDOPT_OK;
}
