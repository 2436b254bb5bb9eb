/* Fitting the GP: the data's checks, the input map and the trend basis, the
 * targets' standardisation, each output's hyperparameters (the search of
 * gp_search.c, or the given values), and the factors predictions and LOO
 * errors use, from one last likelihood evaluation at the chosen point. A
 * failure leaves the previous model whole. */
#include <float.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>

#include "common/input_map.h"
#include "gp_internal.h"

static int check_data(sfdopt_gp *h, size_t n, const double *x, const double *y) {
  if (!x || !y) {
    sfdopt_errmsg_set(h->errmsg, "sfdopt_gp_fit: x or y is NULL");
    return SFDOPT_EINVAL;
  }
  const size_t q = sfdopt_gp_trend_terms(h->trend, h->d);
  if (n == 0 || n < q) {
    sfdopt_errmsg_set(h->errmsg,
                      "sfdopt_gp_fit: n = %zu points, but the trend (SFDOPT_GP_TREND = %d) "
                      "has %zu terms in %zu dimensions (and n must be >= 1)",
                      n, h->trend, q, h->d);
    return SFDOPT_EINVAL;
  }
  size_t nd, nm;
  if (n > (size_t)INT_MAX || sfdopt_bytes(n, n, sizeof(double)) == 0 ||
      sfdopt_bytes(n, h->m, sizeof(double)) == 0 || !sfdopt_mul_ok(n, h->d, &nd) ||
      !sfdopt_mul_ok(n, h->m, &nm) || sfdopt_bytes(n, 2 + q, sizeof(double)) == 0 ||
      nd > SIZE_MAX / sizeof(double)) {
    sfdopt_errmsg_set(h->errmsg, "sfdopt_gp_fit: n = %zu points is too many", n);
    return SFDOPT_EINVAL;
  }
  size_t bad = sfdopt_first_nonfinite(x, nd);
  if (bad < nd) {
    sfdopt_errmsg_set(h->errmsg, "sfdopt_gp_fit: x[%zu][%zu] = %g is not finite", bad / h->d,
                      bad % h->d, x[bad]);
    return SFDOPT_EINVAL;
  }
  if ((bad = sfdopt_first_nonfinite(y, nm)) < nm) {
    sfdopt_errmsg_set(h->errmsg, "sfdopt_gp_fit: y[%zu][%zu] = %g is not finite", bad / h->m,
                      bad % h->m, y[bad]);
    return SFDOPT_EINVAL;
  }
  return SFDOPT_OK;
}

/* Mean and standard deviation (divisor n, as numpy's std) of column j; a
 * zero deviation is taken as 1 (scikit-learn's _handle_zeros_in_scale). */
static void column_stats(const double *y, size_t n, size_t m, size_t j, double *mean,
                         double *std) {
  double s = 0.0, v = 0.0;
  for (size_t i = 0; i < n; ++i) s += y[i * m + j];
  *mean = s / (double)n;
  for (size_t i = 0; i < n; ++i) {
    double t = y[i * m + j] - *mean;
    v += t * t;
  }
  *std = sqrt(v / (double)n);
  if (!(*std > 10.0 * DBL_EPSILON * fmax(1.0, fabs(*mean)))) *std = 1.0;
}

static double clip_log(double v, double lo, double hi) {
  return log(v < lo ? lo : v > hi ? hi : v);
}

/* Output j: hyperparameters into o, then its factors from w (the last
 * likelihood evaluation). kinv: n^2 scratch. */
static int fit_output(sfdopt_gp *h, gp_model *mo, const gp_problem *p, size_t j, gp_work *w,
                      double *kinv) {
  const size_t d = p->d, nt = sfdopt_gp_theta_count(p);
  gp_output *o = &mo->out[j];
  double theta[130], lo[130], hi[130];
  double *th = nt <= 130 ? theta : malloc(3 * nt * sizeof(double));
  if (!th) return SFDOPT_ENOMEM;
  double *tlo = th == theta ? lo : th + nt, *thi = th == theta ? hi : th + 2 * nt;
  int st;
  double ll = 0.0;
  if (h->optimize) {
    for (size_t k = 0; k < d; ++k) {
      tlo[k] = log(h->ell_min);
      thi[k] = log(h->ell_max);
      th[k] = clip_log(h->ell0[k], h->ell_min, h->ell_max);
    }
    tlo[d] = log(h->sf2_min);
    thi[d] = log(h->sf2_max);
    th[d] = clip_log(h->sf2, h->sf2_min, h->sf2_max);
    if (p->fit_nugget) {
      tlo[d + 1] = log(h->sn2_min);
      thi[d + 1] = log(h->sn2_max);
      th[d + 1] = clip_log(h->sn2, h->sn2_min, h->sn2_max);
    }
    gp_search_opts so = {h->starts, h->max_iter, h->tol, h->seed, (uint64_t)j};
    double *t0 = malloc(nt * sizeof(double));
    st = t0 ? SFDOPT_OK : SFDOPT_ENOMEM;
    if (st == SFDOPT_OK) {
      memcpy(t0, th, nt * sizeof(double));
      st = sfdopt_gp_search(p, tlo, thi, t0, &so, w, th, &ll);
      free(t0);
    }
    if (st == SFDOPT_ENOMEM)
      sfdopt_errmsg_set(h->errmsg, "sfdopt_gp_fit: output %zu: out of memory for the search",
                        j);
    else if (st == SFDOPT_ELINALG)
      sfdopt_errmsg_set(h->errmsg,
                        "sfdopt_gp_fit: output %zu: no start of the likelihood search (%d) "
                        "gave a positive definite covariance matrix; coincident points? fit "
                        "the nugget or raise SFDOPT_GP_NUGGET_MIN",
                        j, h->starts);
  } else {
    for (size_t k = 0; k < d; ++k) th[k] = log(h->ell0[k]);
    th[d] = log(h->sf2);
    if (p->fit_nugget) th[d + 1] = log(h->sn2);
    st = SFDOPT_OK;
  }
  /* the chosen point, once more, for its factors */
  if (st == SFDOPT_OK && (st = sfdopt_gp_likelihood(p, th, w, &ll, NULL)) != SFDOPT_OK)
    sfdopt_errmsg_set(h->errmsg,
                      "sfdopt_gp_fit: output %zu: the covariance matrix is not positive "
                      "definite at the given hyperparameters (coincident points without a "
                      "nugget? raise SFDOPT_GP_JITTER or SFDOPT_GP_NUGGET), or with a linear "
                      "trend the points are collinear",
                      j);
  if (st == SFDOPT_OK) {
    for (size_t k = 0; k < d; ++k) o->ell[k] = exp(th[k]);
    o->sf2 = exp(th[d]);
    o->sn2 = p->fit_nugget ? exp(th[d + 1]) : p->sn2_fixed;
    o->ll = ll;
    if ((st = sfdopt_gp_output_store(mo, o, w, kinv)) != SFDOPT_OK)
      sfdopt_errmsg_set(h->errmsg,
                        st == SFDOPT_ENOMEM
                            ? "sfdopt_gp_fit: output %zu: out of memory for the leave-one-out "
                              "diagonal"
                            : "sfdopt_gp_fit: output %zu: the Cholesky factor is singular",
                        j);
  }
  if (th != theta) free(th);
  return st;
}

int sfdopt_gp_trend_matrix(const gp_model *mo, size_t n, size_t d, double *F) {
  const size_t q = mo->q;
  double f[130], *fi = q <= 130 ? f : malloc(q * sizeof(double));
  if (!fi) return SFDOPT_ENOMEM;
  for (size_t i = 0; i < n; ++i) {
    sfdopt_gp_basis(mo, mo->centres + i * d, d, fi);
    for (size_t l = 0; l < q; ++l) F[l * n + i] = fi[l];
  }
  if (fi != f) free(fi);
  return SFDOPT_OK;
}

int sfdopt_gp_output_store(const gp_model *mo, gp_output *o, const gp_work *w, double *kinv) {
  const size_t n = mo->n, q = mo->q;
  memcpy(o->L, w->K, n * n * sizeof(double));
  memcpy(o->alpha, w->v, n * sizeof(double));
  if (q > 0) {
    memcpy(o->H, w->v + n, n * q * sizeof(double));
    memcpy(o->A, w->v + n + n * q, q * q * sizeof(double));
    memcpy(o->beta, w->v + n + n * q + q * q, q * sizeof(double));
  }
  for (size_t c = 0; c < n; ++c) memcpy(kinv + c * n + c, o->L + c * n + c, (n - c) * sizeof(double));
  if (sfdopt_gp_cholesky_inverse(kinv, n) != 0) return SFDOPT_ELINALG;
  return sfdopt_gp_loo_diagonal(mo, o, kinv);
}

int sfdopt_gp_model_alloc(gp_model *mo, size_t n, size_t d, size_t m, size_t q) {
  mo->xlo = malloc(d * sizeof(double));
  mo->xw = malloc(d * sizeof(double));
  mo->pmid = malloc(d * sizeof(double));
  mo->pscale = malloc(d * sizeof(double));
  mo->centres = malloc(n * d * sizeof(double));
  mo->out = calloc(m, sizeof *mo->out);
  if (!mo->xlo || !mo->xw || !mo->pmid || !mo->pscale || !mo->centres || !mo->out)
    return SFDOPT_ENOMEM;
  for (size_t j = 0; j < m; ++j) {
    gp_output *o = &mo->out[j];
    o->ell = malloc(d * sizeof(double));
    o->L = malloc(n * n * sizeof(double));
    o->alpha = malloc(n * sizeof(double));
    o->kinv_diag = malloc(n * sizeof(double));
    if (q > 0) {
      o->beta = malloc(q * sizeof(double));
      o->H = malloc(n * q * sizeof(double));
      o->A = malloc(q * q * sizeof(double));
    }
    if (!o->ell || !o->L || !o->alpha || !o->kinv_diag || (q > 0 && (!o->beta || !o->H || !o->A)))
      return SFDOPT_ENOMEM;
  }
  return SFDOPT_OK;
}

int sfdopt_gp_build_alloc(gp_build *b, size_t n, size_t d, size_t m, size_t q, int kernel,
                          double jitter) {
  memset(b, 0, sizeof *b);
  sfdopt_gp_model_init(&b->mo);
  b->mo.n = n;
  b->mo.q = q;
  b->mo.kernel = kernel;
  b->mo.jitter = jitter;
  b->F = malloc((n * q + n + 1) * sizeof(double));
  b->yj = b->F ? b->F + n * q : NULL;
  b->kinv = malloc(n * n * sizeof(double));
  if (!b->F || !b->kinv || sfdopt_gp_model_alloc(&b->mo, n, d, m, q) != SFDOPT_OK ||
      sfdopt_gp_work_alloc(&b->w, n, q) != SFDOPT_OK)
    return SFDOPT_ENOMEM;
  return SFDOPT_OK;
}

void sfdopt_gp_build_centres(gp_build *b, size_t n, size_t d, const double *x) {
  gp_model *mo = &b->mo;
  for (size_t i = 0; i < n; ++i)
    for (size_t k = 0; k < d; ++k) mo->centres[i * d + k] = (x[i * d + k] - mo->xlo[k]) / mo->xw[k];
}

void sfdopt_gp_build_free(gp_build *b, size_t m) {
  if (b->mo.out || b->mo.xlo) {
    b->mo.n = 1; /* free whatever was allocated */
    sfdopt_gp_model_free(&b->mo, m);
  }
  sfdopt_gp_work_free(&b->w);
  free(b->F);
  free(b->kinv);
  memset(b, 0, sizeof *b);
}

int sfdopt_gp_fit(sfdopt_gp *h, size_t n, const double *x, const double *y) {
  if (!h) return SFDOPT_EINVAL;
  int st = check_data(h, n, x, y);
  if (st != SFDOPT_OK) return st;
  const size_t d = h->d, m = h->m, q = sfdopt_gp_trend_terms(h->trend, d);
  gp_build b;
  gp_model *const mo = &b.mo;
  if ((st = sfdopt_gp_build_alloc(&b, n, d, m, q, h->kernel, h->jitter)) != SFDOPT_OK) {
    sfdopt_errmsg_set(h->errmsg, "sfdopt_gp_fit: out of memory for %zu points (%zu bytes each "
                      "of %zu outputs' factors)", n, n * n * sizeof(double), m);
    goto done;
  }
  sfdopt_input_map(h->unit_scaling, h->lo, h->hi, n, d, x, mo->xlo, mo->xw);
  sfdopt_gp_build_centres(&b, n, d, x);
  sfdopt_centre_map(n, d, mo->centres, mo->pmid, mo->pscale);
  if ((st = sfdopt_gp_trend_matrix(mo, n, d, b.F)) != SFDOPT_OK) {
    sfdopt_errmsg_set(h->errmsg, "sfdopt_gp_fit: out of memory for the trend basis");
    goto done;
  }
  gp_problem p = {h->kernel, n, d, q, mo->centres, b.F, b.yj, h->fit_nugget && h->optimize,
                  h->sn2, h->jitter};
  for (size_t j = 0; j < m && st == SFDOPT_OK; ++j) {
    gp_output *o = &mo->out[j];
    o->ymean = 0.0;
    o->ystd = 1.0;
    if (h->normalize_y) column_stats(y, n, m, j, &o->ymean, &o->ystd);
    for (size_t i = 0; i < n; ++i) b.yj[i] = (y[i * m + j] - o->ymean) / o->ystd;
    st = fit_output(h, mo, &p, j, &b.w, b.kinv);
  }
  if (st == SFDOPT_OK) {
    sfdopt_gp_model_free(&h->model, m);
    h->model = *mo;
    sfdopt_gp_model_init(mo);
  }
done:
  sfdopt_gp_build_free(&b, m);
  return st;
}
