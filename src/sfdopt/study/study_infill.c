/* The study's infill designs (step 4; docs/sfdopt-study.md, "Infill").
 *
 * The rounds stop on the objectives' largest relative validation error, so
 * the designs go where a relative error is most likely: each objective over
 * the target has a kriging model of ln value (its own surrogate when that is
 * one, else a Matern 5/2 GP fitted here in its surrogate's input map), whose
 * predicted variance and leave-one-out errors are, to first order, squared
 * relative errors of the value. The designs maximise the expected squared
 * prediction error (the variance plus the nearest design's squared
 * leave-one-out error; SFDOPT_STUDY_INFILL_EPE, the default) or the
 * variance alone (SFDOPT_STUDY_INFILL_VARIANCE, through sfdopt_infill). The
 * batch's designs are shared out among those objectives, the worst first;
 * each objective's model is refitted at fixed hyperparameters with the
 * designs already chosen for the round, at its own believed values
 * (kriging believer, Ginsbourger, Le Riche & Carraro 2010), so that one
 * objective's designs keep away from another's. The validation designs are
 * never given to the models: they stay the stop rule's unseen test. */
#include <math.h>
#include <stdio.h>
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

/* Candidates per design of the expected-prediction-error search. */
static size_t epe_candidates(size_t nv) { return 200 * nv > 1000 ? 200 * nv : 1000; }

/* The q_k designs of largest expected squared prediction error (zout,
 * q_k x nv, in the model's cube), one at a time: for a candidate u, the
 * variance of gp0's model at u plus the squared leave-one-out error of the
 * design nearest u (Liu, Cai & Ong 2017, with equal weights): where the
 * model is unsure, or near a design it misses without that design. The n
 * designs z (the m training designs, then the round's earlier ones) come
 * with bias2[n] (the training designs' squared leave-one-out errors, 0 for
 * the round's), values v[n] (the round's believed); each chosen design joins
 * them at the model's mean with bias 0, the model refitted at fixed
 * hyperparameters (kriging believer). z, v and bias2 have room for n + q_k. */
static int select_epe(const sfdopt_study *h, uint64_t stream, const sfdopt_gp *gp0, size_t n,
                      double *z, double *v, double *bias2, size_t q_k) {
  const size_t nv = h->nv, nc = epe_candidates(nv);
  double *u = malloc(sizeof *u * nv * nc), *var = malloc(sizeof *var * nc);
  size_t *perm = malloc(sizeof *perm * nc);
  int rc = u && var && perm ? SFDOPT_OK : SFDOPT_ENOMEM;
  sfdopt_gp *cur = NULL;
  for (size_t i = 0; rc == SFDOPT_OK && i < q_k; ++i) {
    const size_t nd = n + i;
    const sfdopt_gp *g = gp0;
    if (nd > sfdopt_gp_point_count(gp0)) { /* the round's designs at believed values */
      sfdopt_gp_destroy(cur);
      cur = NULL;
      if ((rc = sfdopt_gp_refit_fixed(gp0, nd, z, v, &cur)) != SFDOPT_OK) break;
      g = cur;
    }
    /* a random Latin hypercube of candidates of its own stream */
    sfdopt_rng rng;
    sfdopt_rng_substream(&rng, h->seed + 2000, stream + i);
    sfdopt_rng_lhs(&rng, nc, nv, perm, u);
    if ((rc = sfdopt_gp_predict_many(g, nc, u, NULL, var, NULL)) != SFDOPT_OK) break;
    size_t best = nc;
    double top = -1;
    for (size_t r = 0; r < nc; ++r) {
      size_t near = 0;
      double d2 = INFINITY, sep = INFINITY;
      for (size_t e = 0; e < nd; ++e) {
        double s = 0, mx = 0;
        for (size_t j = 0; j < nv; ++j) {
          const double dj = u[nv * r + j] - z[nv * e + j];
          s += dj * dj;
          mx = fmax(mx, fabs(dj));
        }
        if (s < d2) d2 = s, near = e;
        sep = fmin(sep, mx);
      }
      const double epe = bias2[near] + var[r];
      if (sep >= 1e-6 && epe > top) top = epe, best = r; /* ties: the earlier */
    }
    if (best == nc) {
      rc = SFDOPT_ENOCONVERGE;
      break;
    }
    memcpy(&z[nv * nd], &u[nv * best], sizeof *z * nv);
    if ((rc = sfdopt_gp_predict(g, &z[nv * nd], &v[nd], NULL)) != SFDOPT_OK) break;
    bias2[nd] = 0;
  }
  sfdopt_gp_destroy(cur);
  free(u), free(var), free(perm);
  return rc;
}

/* n designs x (physical) into the cube of input map flags. */
static void to_cube(const sfdopt_study *h, const int *flags, size_t n, const double *x,
                    double *z) {
  for (size_t i = 0; i < n; ++i) study_to_unit(h, flags, &x[h->nv * i], &z[h->nv * i]);
}

/* The q_k designs of largest variance of gp (fitted to the n designs z with
 * values v, the round's earlier ones believed) by sfdopt_infill, into zout
 * (q_k x nv, the model's cube); its message into msg. */
static int select_variance(const sfdopt_study *h, uint64_t stream, const sfdopt_gp *gp0, size_t m,
                           size_t n, const double *z, const double *v, size_t q_k, double *zout,
                           char *msg, size_t msgn) {
  sfdopt_gp *believed = NULL;
  sfdopt_infill *inf = NULL;
  const sfdopt_gp *gp = gp0;
  int rc = SFDOPT_OK;
  if (n > m && (rc = sfdopt_gp_refit_fixed(gp0, n, z, v, &believed)) == SFDOPT_OK) gp = believed;
  if (rc == SFDOPT_OK) rc = sfdopt_infill_create(&inf, h->nv);
  if (rc == SFDOPT_OK) rc = sfdopt_infill_set(inf, SFDOPT_INFILL_CRITERION, SFDOPT_INFILL_VARIANCE);
  if (rc == SFDOPT_OK) rc = sfdopt_infill_set_seed(inf, h->seed + 2000 + stream);
  if (rc == SFDOPT_OK) {
    rc = sfdopt_infill_select(inf, gp, n, z, v, q_k, zout);
    if (rc != SFDOPT_OK) snprintf(msg, msgn, "%s", sfdopt_infill_errmsg(inf));
  } else {
    snprintf(msg, msgn, "the round's designs could not be set up (%s)", sfdopt_strerror(rc));
  }
  sfdopt_infill_destroy(inf);
  sfdopt_gp_destroy(believed);
  return rc;
}

/* Output k's q_k designs of the round, after the p already chosen (xnew's
 * first p rows), into xnew's rows p .. p + q_k. */
static int select_for(sfdopt_study *h, size_t round, size_t rank, size_t k, size_t m,
                      const double *x, const double *y, const double *c, size_t p, size_t q_k,
                      double *xnew) {
  const size_t nv = h->nv, n = m + p;
  const int epe = study_opt_int(h, SFDOPT_STUDY_INFILL_CRITERION) == SFDOPT_STUDY_INFILL_EPE;
  double *z = malloc(sizeof *z * nv * (n + q_k)), *v = malloc(sizeof *v * (n + q_k));
  double *bias2 = malloc(sizeof *bias2 * (n + q_k));
  int *flags = malloc(sizeof *flags * nv);
  const sfdopt_gp *gp = NULL;
  sfdopt_gp *own = NULL;
  char why[STUDY_MSG] = "";
  int rc = z && v && bias2 && flags ? SFDOPT_OK : SFDOPT_ENOMEM;
  if (rc == SFDOPT_OK) {
    study_map_flags(h, h->r.fit[k].input_map, flags);
    to_cube(h, flags, m, x, z);
    to_cube(h, flags, p, xnew, &z[nv * m]);
    if ((rc = criterion_model(h, k, m, z, y, c, v, &gp, &own)) != SFDOPT_OK)
      snprintf(why, sizeof why, "its kriging model could not be fitted (%s)", sfdopt_strerror(rc));
  }
  /* the training designs' squared leave-one-out errors (EPE); the round's
   * earlier designs at the model's believed values, with none */
  if (rc == SFDOPT_OK && epe) {
    if ((rc = sfdopt_gp_loo_errors(gp, bias2)) == SFDOPT_OK)
      for (size_t i = 0; i < m; ++i) bias2[i] *= bias2[i];
    else
      snprintf(why, sizeof why, "its leave-one-out errors failed (%s)", sfdopt_strerror(rc));
  }
  for (size_t i = 0; rc == SFDOPT_OK && i < p; ++i) {
    bias2[m + i] = 0;
    if ((rc = sfdopt_gp_predict(gp, &z[nv * (m + i)], &v[m + i], NULL)) != SFDOPT_OK)
      snprintf(why, sizeof why, "its prediction at the round's designs failed (%s)",
               sfdopt_strerror(rc));
  }
  /* a stream of its own per round and rank (and design), from the study's seed */
  const uint64_t stream = (uint64_t)round * 1000000 + 1000 * (uint64_t)rank;
  if (rc == SFDOPT_OK && epe) {
    rc = select_epe(h, stream, gp, n, z, v, bias2, q_k);
    if (rc != SFDOPT_OK)
      snprintf(why, sizeof why, "no design could be chosen (%s)", sfdopt_strerror(rc));
  } else if (rc == SFDOPT_OK) {
    rc = select_variance(h, stream, gp, m, n, z, v, q_k, &z[nv * n], why, sizeof why);
  }
  for (size_t i = 0; rc == SFDOPT_OK && i < q_k; ++i) {
    double *xi = &xnew[nv * (p + i)];
    study_to_physical(h, flags, &z[nv * (n + i)], xi);
    for (size_t j = 0; j < nv; ++j) /* the log map's rounding stays inside the bounds */
      xi[j] = fmin(fmax(xi[j], h->var[j].lo), h->var[j].hi);
  }
  if (rc == SFDOPT_ENOMEM)
    study_msg(h, "sfdopt_study_run: infill: out of memory");
  else if (rc != SFDOPT_OK)
    study_msg(h, "sfdopt_study_run: infill: output %zu (%s): %s", k, h->out[k].name, why);
  sfdopt_gp_destroy(own);
  free(z), free(v), free(bias2), free(flags);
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
