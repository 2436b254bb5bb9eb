/* A GP refitted to new data at a fitted model's hyperparameters: the same
 * length scales, signal variances and nuggets, the same input map, trend
 * coordinates and target standardisation, so that a point added with a
 * believed or lied value (docs/sfdopt-infill.md) changes the data and
 * nothing else. Re-estimating the standardisation or the map from the new
 * data would change the hyperparameters' meaning. */
#include <stdlib.h>
#include <string.h>

#include "gp_internal.h"

int sfdopt_gp_refit_fixed(const sfdopt_gp *h, size_t n, const double *x, const double *y,
                          sfdopt_gp **out) {
  if (!h || !x || !y || !out || h->model.n == 0 || n == 0) return SFDOPT_EINVAL;
  const gp_model *src = &h->model;
  const size_t d = h->d, m = h->m, q = src->q;
  sfdopt_gp *c = NULL;
  int st = sfdopt_gp_create(&c, d, m);
  if (st != SFDOPT_OK) return st;
  gp_build b;
  gp_model *const mo = &b.mo;
  double theta[129], *th = theta;
  if ((st = sfdopt_gp_build_alloc(&b, n, d, m, q, src->kernel, src->jitter)) != SFDOPT_OK)
    goto done;
  memcpy(mo->xlo, src->xlo, d * sizeof(double));
  memcpy(mo->xw, src->xw, d * sizeof(double));
  memcpy(mo->pmid, src->pmid, d * sizeof(double));
  memcpy(mo->pscale, src->pscale, d * sizeof(double));
  sfdopt_gp_build_centres(&b, n, d, x);
  if ((st = sfdopt_gp_trend_matrix(mo, n, d, b.F)) != SFDOPT_OK) goto done;
  th = d + 1 <= 129 ? theta : malloc((d + 1) * sizeof(double));
  if (!th) {
    st = SFDOPT_ENOMEM;
    goto done;
  }
  for (size_t j = 0; j < m && st == SFDOPT_OK; ++j) {
    const gp_output *so = &src->out[j];
    gp_output *o = &mo->out[j];
    gp_problem p = {src->kernel, n, d, q, mo->centres, b.F, b.yj, 0, so->sn2, src->jitter};
    o->ymean = so->ymean;
    o->ystd = so->ystd;
    o->sf2 = so->sf2;
    o->sn2 = so->sn2;
    memcpy(o->ell, so->ell, d * sizeof(double));
    for (size_t i = 0; i < n; ++i) b.yj[i] = (y[i * m + j] - o->ymean) / o->ystd;
    for (size_t k = 0; k < d; ++k) th[k] = log(so->ell[k]);
    th[d] = log(so->sf2);
    st = sfdopt_gp_likelihood(&p, th, &b.w, &o->ll, NULL);
    if (st == SFDOPT_OK) st = sfdopt_gp_output_store(mo, o, &b.w, b.kinv);
  }
  if (st == SFDOPT_OK) {
    c->model = *mo;
    sfdopt_gp_model_init(mo);
  }
done:
  sfdopt_gp_build_free(&b, m);
  if (th && th != theta) free(th);
  if (st != SFDOPT_OK) {
    sfdopt_gp_destroy(c);
    c = NULL;
  }
  *out = c;
  return st;
}
