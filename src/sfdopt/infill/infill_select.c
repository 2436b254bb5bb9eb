/* Choosing the next points: the criterion over the box, maximised by a
 * seeded random Latin hypercube of candidates and a compass search from the
 * best few (Kolda, Lewis & Torczon 2003, SIAM Rev. 45, 385-482: poll +-e_k,
 * take the best improvement, halve the step on failure), and the batch by
 * kriging believer or constant liar (Ginsbourger, Le Riche & Carraro
 * 2010): each chosen point joins the data with its believed or lied value
 * and the GP is refitted at the same hyperparameters. docs/sfdopt-infill.md. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gp/gp_internal.h"
#include "infill_internal.h"
#include "rotorsfd/sfdopt/pareto.h"

/* Everything one criterion evaluation needs, for the data of one step. */
typedef struct sel_ctx {
  const sfdopt_infill *h;
  const sfdopt_gp *gp;
  size_t n, m;           /* data points (lies included), GP outputs */
  const double *x, *y;   /* n x d, n x m */
  double fmin, ref[2];
  double *front;         /* nfront x 2 (EHVI) */
  size_t nfront;
  double *mean, *var;    /* m each */
} sel_ctx;

/* f_min, or the front and the reference point, of the data. */
static int ctx_prepare(sel_ctx *c) {
  const sfdopt_infill *h = c->h;
  const size_t n = c->n, m = c->m, j = h->output;
  c->fmin = DBL_MAX;
  for (size_t i = 0; i < n; ++i) c->fmin = fmin(c->fmin, c->y[i * m + j]);
  c->nfront = 0;
  if (h->criterion != SFDOPT_INFILL_EHVI) return SFDOPT_OK;
  double *F = malloc(n * 2 * sizeof(double));
  size_t *idx = malloc(n * sizeof(size_t));
  if (!F || !idx) {
    free(F);
    free(idx);
    return SFDOPT_ENOMEM;
  }
  double lo[2] = {DBL_MAX, DBL_MAX}, hi[2] = {-DBL_MAX, -DBL_MAX};
  for (size_t i = 0; i < n; ++i)
    for (size_t k = 0; k < 2; ++k) {
      F[2 * i + k] = c->y[i * m + j + k];
      lo[k] = fmin(lo[k], F[2 * i + k]);
      hi[k] = fmax(hi[k], F[2 * i + k]);
    }
  size_t cnt = 0;
  int st = sfdopt_pareto_nondominated(F, n, 2, idx, &cnt);
  if (st == SFDOPT_OK) {
    for (size_t i = 0; i < cnt; ++i) {
      F[2 * i] = F[2 * idx[i]];
      F[2 * i + 1] = F[2 * idx[i] + 1];
    }
    c->front = F;
    c->nfront = cnt;
    for (size_t k = 0; k < 2; ++k)
      c->ref[k] = h->has_ref ? h->ref[k]
                             : hi[k] + (hi[k] > lo[k] ? 0.1 * (hi[k] - lo[k]) : 1.0);
  } else {
    free(F);
  }
  free(idx);
  return st;
}

/* The criterion (larger is better) from the predictions of one point; NaN
 * and failures count as -inf. */
static double criterion_value(const sel_ctx *c, const double *mean, const double *var) {
  const sfdopt_infill *h = c->h;
  const size_t j = h->output;
  double v = -INFINITY, sd = sqrt(fmax(var[j], 0.0));
  switch (h->criterion) {
    case SFDOPT_INFILL_EI:
      if (sfdopt_infill_expected_improvement(mean[j], sd, c->fmin, &v, NULL, NULL) != SFDOPT_OK)
        v = -INFINITY;
      break;
    case SFDOPT_INFILL_LCB: v = h->kappa * sd - mean[j]; break;
    case SFDOPT_INFILL_VARIANCE: v = var[j]; break;
    default: { /* SFDOPT_INFILL_EHVI */
      double s[2] = {sd, sqrt(fmax(var[j + 1], 0.0))};
      if (sfdopt_infill_ehvi_2d(mean + j, s, c->front, c->nfront, c->ref, &v) != SFDOPT_OK)
        v = -INFINITY;
    }
  }
  return isfinite(v) ? v : -INFINITY;
}

/* Max-norm distance, in box widths, from u (unit cube) to the nearest point
 * of the data, is at least SFDOPT_INFILL_SEPARATION. */
static int separated(const sel_ctx *c, const double *xp) {
  const sfdopt_infill *h = c->h;
  const size_t d = h->d;
  for (size_t i = 0; i < c->n; ++i) {
    double dmax = 0.0;
    for (size_t k = 0; k < d; ++k)
      dmax = fmax(dmax, fabs(xp[k] - c->x[i * d + k]) / (h->hi[k] - h->lo[k]));
    if (dmax < SFDOPT_INFILL_SEPARATION) return 0;
  }
  return 1;
}

/* The criterion at xp (caller's units); -inf too close to the data. */
static double point_value(const sel_ctx *c, const double *xp) {
  if (!separated(c, xp)) return -INFINITY;
  if (sfdopt_gp_predict(c->gp, xp, c->mean, c->var) != SFDOPT_OK) return -INFINITY;
  return criterion_value(c, c->mean, c->var);
}

static void to_box(const sfdopt_infill *h, const double *u, double *x) {
  for (size_t k = 0; k < h->d; ++k) {
    double v = h->lo[k] + u[k] * (h->hi[k] - h->lo[k]);
    x[k] = v < h->lo[k] ? h->lo[k] : v > h->hi[k] ? h->hi[k] : v;
  }
}

/* Compass search from u (unit cube, updated) with value *best. */
static void compass(const sel_ctx *c, double *u, double *best, double *ut, double *xt) {
  const sfdopt_infill *h = c->h;
  const size_t d = h->d;
  double step = 0.1;
  for (int it = 0; it < 10000 && step >= h->tol; ++it) {
    double vbest = *best;
    size_t kbest = d;
    double ubest = 0.0;
    for (size_t k = 0; k < d; ++k)
      for (int s = -1; s <= 1; s += 2) {
        memcpy(ut, u, d * sizeof(double));
        ut[k] = fmin(1.0, fmax(0.0, u[k] + s * step));
        if (ut[k] == u[k]) continue;
        to_box(h, ut, xt);
        double v = point_value(c, xt);
        if (v > vbest) {
          vbest = v;
          kbest = k;
          ubest = ut[k];
        }
      }
    if (kbest < d) {
      u[kbest] = ubest;
      *best = vbest;
    } else {
      step *= 0.5;
    }
  }
}

/* One point maximising the criterion for the data of c, from the candidates
 * of sub-stream `stream` of the seed; xp receives it. */
static int select_one(const sel_ctx *c, uint64_t stream, double *xp, char *errmsg) {
  const sfdopt_infill *h = c->h;
  const size_t d = h->d, m = c->m;
  const size_t nc = h->candidates ? h->candidates : 100 * d;
  const size_t ns = (size_t)h->starts < nc ? (size_t)h->starts : nc;
  size_t b1 = sfdopt_bytes(nc, d, sizeof(double)), b2 = sfdopt_bytes(nc, m, sizeof(double));
  double *U = b1 ? malloc(b1) : NULL, *X = b1 ? malloc(b1) : NULL;
  double *M = b2 ? malloc(b2) : NULL, *V = b2 ? malloc(b2) : NULL;
  double *val = malloc(nc * sizeof(double)), *work = malloc(4 * d * sizeof(double));
  size_t *perm = malloc(nc * sizeof(size_t)), *top = malloc((ns + 1) * sizeof(size_t));
  int st = SFDOPT_OK;
  if (!U || !X || !M || !V || !val || !work || !perm || !top) {
    sfdopt_errmsg_set(errmsg, "sfdopt_infill_select: out of memory for %zu candidates", nc);
    st = SFDOPT_ENOMEM;
    goto done;
  }
  /* a random Latin hypercube of candidates */
  sfdopt_rng rng;
  sfdopt_rng_substream(&rng, h->seed, stream);
  sfdopt_rng_lhs(&rng, nc, d, perm, U);
  for (size_t i = 0; i < nc; ++i) to_box(h, U + i * d, X + i * d);
  if ((st = sfdopt_gp_predict_many(c->gp, nc, X, M, V, NULL)) != SFDOPT_OK) {
    sfdopt_errmsg_set(errmsg, "sfdopt_infill_select: the GP's prediction at the candidates "
                      "failed (%s)", sfdopt_strerror(st));
    goto done;
  }
  for (size_t i = 0; i < nc; ++i)
    val[i] = separated(c, X + i * d) ? criterion_value(c, M + i * m, V + i * m) : -INFINITY;
  /* the ns best candidates (one without refinement), ties to the earlier */
  const size_t keep = ns ? ns : 1;
  size_t nt = 0;
  for (size_t i = 0; i < nc; ++i) {
    if (val[i] == -INFINITY || (nt == keep && !(val[i] > val[top[nt - 1]]))) continue;
    size_t pos = nt < keep ? nt : keep - 1; /* when full, the last is dropped */
    for (; pos > 0 && val[i] > val[top[pos - 1]]; --pos) top[pos] = top[pos - 1];
    top[pos] = i;
    if (nt < keep) ++nt;
  }
  if (nt == 0) {
    sfdopt_errmsg_set(errmsg, "sfdopt_infill_select: no candidate of %zu has a finite "
                      "criterion at least %g box widths from the data", nc,
                      SFDOPT_INFILL_SEPARATION);
    st = SFDOPT_ENOCONVERGE;
    goto done;
  }
  double best = -INFINITY, *u = work, *ut = work + d, *xt = work + 2 * d, *ub = work + 3 * d;
  for (size_t s = 0; s < nt; ++s) {
    double v = val[top[s]];
    memcpy(u, U + top[s] * d, d * sizeof(double));
    if (ns > 0) compass(c, u, &v, ut, xt);
    if (v > best) {
      best = v;
      memcpy(ub, u, d * sizeof(double));
    }
  }
  to_box(h, ub, xp);
done:
  free(U);
  free(X);
  free(M);
  free(V);
  free(val);
  free(work);
  free(perm);
  free(top);
  return st;
}

/* Checks shared by select and evaluate; sets the message. */
static int check_inputs(sfdopt_infill *h, const sfdopt_gp *gp, size_t n, const double *x,
                        const double *y, const char *func) {
  if (!gp || !x || !y) {
    sfdopt_errmsg_set(h->errmsg, "%s: gp, x or y is NULL", func);
    return SFDOPT_EINVAL;
  }
  if (gp->d != h->d) {
    sfdopt_errmsg_set(h->errmsg, "%s: the GP has %zu inputs, the infill handle %zu", func,
                      gp->d, h->d);
    return SFDOPT_EINVAL;
  }
  const size_t need = h->output + sfdopt_infill_objective_count(h);
  if (gp->m < need) {
    sfdopt_errmsg_set(h->errmsg,
                      "%s: the criterion (SFDOPT_INFILL_CRITERION = %d) needs GP output%s %zu%s, "
                      "but the GP has %zu output%s",
                      func, h->criterion, need - h->output > 1 ? "s" : "", h->output,
                      need - h->output > 1 ? " and the next" : "", gp->m, gp->m > 1 ? "s" : "");
    return SFDOPT_EINVAL;
  }
  const size_t np = sfdopt_gp_point_count(gp);
  if (n == 0 || n != np) {
    sfdopt_errmsg_set(h->errmsg, "%s: n = %zu points, but the GP is fitted to %zu", func, n, np);
    return SFDOPT_EINVAL;
  }
  size_t bad = sfdopt_first_nonfinite(x, n * h->d);
  if (bad < n * h->d) {
    sfdopt_errmsg_set(h->errmsg, "%s: x[%zu][%zu] = %g is not finite", func, bad / h->d,
                      bad % h->d, x[bad]);
    return SFDOPT_EINVAL;
  }
  if ((bad = sfdopt_first_nonfinite(y, n * gp->m)) < n * gp->m) {
    sfdopt_errmsg_set(h->errmsg, "%s: y[%zu][%zu] = %g is not finite", func, bad / gp->m,
                      bad % gp->m, y[bad]);
    return SFDOPT_EINVAL;
  }
  return SFDOPT_OK;
}

int sfdopt_infill_evaluate(sfdopt_infill *h, const sfdopt_gp *gp, size_t n, const double *x,
                           const double *y, size_t n_points, const double *points,
                           double *values) {
  if (!h) return SFDOPT_EINVAL;
  int st = check_inputs(h, gp, n, x, y, "sfdopt_infill_evaluate");
  if (st != SFDOPT_OK) return st;
  if (n_points == 0) return SFDOPT_OK;
  if (!points || !values) {
    sfdopt_errmsg_set(h->errmsg, "sfdopt_infill_evaluate: points or values is NULL");
    return SFDOPT_EINVAL;
  }
  const size_t m = gp->m;
  size_t bytes = sfdopt_bytes(n_points, m, sizeof(double));
  double *M = bytes ? malloc(bytes) : NULL, *V = bytes ? malloc(bytes) : NULL;
  sel_ctx c = {h, gp, n, m, x, y, 0.0, {0.0, 0.0}, NULL, 0, NULL, NULL};
  if (!M || !V || (st = ctx_prepare(&c)) != SFDOPT_OK) {
    sfdopt_errmsg_set(h->errmsg, "sfdopt_infill_evaluate: out of memory for %zu points",
                      n_points);
    st = SFDOPT_ENOMEM;
  } else if ((st = sfdopt_gp_predict_many(gp, n_points, points, M, V, NULL)) != SFDOPT_OK) {
    sfdopt_errmsg_set(h->errmsg, "sfdopt_infill_evaluate: the GP's prediction failed (%s)",
                      sfdopt_strerror(st));
  } else {
    for (size_t i = 0; i < n_points; ++i) values[i] = criterion_value(&c, M + i * m, V + i * m);
  }
  free(c.front);
  free(M);
  free(V);
  return st;
}

int sfdopt_infill_select_stream(sfdopt_infill *h, const sfdopt_gp *gp, size_t n,
                                const double *x, const double *y, size_t q, double *xnew,
                                uint64_t stream) {
  if (!h) return SFDOPT_EINVAL;
  int st = check_inputs(h, gp, n, x, y, "sfdopt_infill_select");
  if (st != SFDOPT_OK) return st;
  if (!xnew || q == 0) {
    sfdopt_errmsg_set(h->errmsg, "sfdopt_infill_select: %s", q == 0 ? "q = 0 points" : "xnew is NULL");
    return SFDOPT_EINVAL;
  }
  const size_t d = h->d, m = gp->m;
  size_t bx = sfdopt_bytes(n + q, d, sizeof(double)), by = sfdopt_bytes(n + q, m, sizeof(double));
  size_t bq = sfdopt_bytes(q, d, sizeof(double));
  if (n + q < n || !bx || !by || !bq) {
    sfdopt_errmsg_set(h->errmsg, "sfdopt_infill_select: n + q = %zu + %zu points is too many", n,
                      q);
    return SFDOPT_EINVAL;
  }
  double *X = malloc(bx), *Y = malloc(by), *out = malloc(bq), *lie = malloc(2 * m * sizeof(double));
  double *pv = lie ? lie + m : NULL;
  if (!X || !Y || !out || !lie) {
    free(X);
    free(Y);
    free(out);
    free(lie);
    sfdopt_errmsg_set(h->errmsg, "sfdopt_infill_select: out of memory for %zu points", n + q);
    return SFDOPT_ENOMEM;
  }
  memcpy(X, x, n * d * sizeof(double));
  memcpy(Y, y, n * m * sizeof(double));
  /* the constant liar's values, from the data before the batch */
  for (size_t j = 0; j < m && h->batch != SFDOPT_INFILL_BELIEVER; ++j) {
    double lo = DBL_MAX, hi = -DBL_MAX, s = 0.0;
    for (size_t i = 0; i < n; ++i) {
      lo = fmin(lo, y[i * m + j]);
      hi = fmax(hi, y[i * m + j]);
      s += y[i * m + j] / (double)n;
    }
    lie[j] = h->batch == SFDOPT_INFILL_LIAR_MIN ? lo : h->batch == SFDOPT_INFILL_LIAR_MAX ? hi : s;
  }
  sfdopt_gp *cur = NULL; /* the refit after the first point (gp before) */
  double mean_buf[2], var_buf[2];
  double *mv = m <= 1 ? mean_buf : malloc(2 * m * sizeof(double));
  if (!mv) st = SFDOPT_ENOMEM;
  for (size_t i = 0; i < q && st == SFDOPT_OK; ++i) {
    const sfdopt_gp *g = cur ? cur : gp;
    sel_ctx c = {h, g, n + i, m, X, Y, 0.0, {0.0, 0.0}, NULL, 0, mv, m <= 1 ? var_buf : mv + m};
    if ((st = ctx_prepare(&c)) != SFDOPT_OK) {
      sfdopt_errmsg_set(h->errmsg, "sfdopt_infill_select: out of memory for the front");
      break;
    }
    st = select_one(&c, stream + i, out + i * d, h->errmsg);
    free(c.front);
    if (st != SFDOPT_OK || i + 1 == q) break;
    memcpy(X + (n + i) * d, out + i * d, d * sizeof(double));
    if (h->batch == SFDOPT_INFILL_BELIEVER) {
      if ((st = sfdopt_gp_predict(g, out + i * d, pv, NULL)) != SFDOPT_OK) {
        sfdopt_errmsg_set(h->errmsg, "sfdopt_infill_select: the GP's prediction failed (%s)",
                          sfdopt_strerror(st));
        break;
      }
      memcpy(Y + (n + i) * m, pv, m * sizeof(double));
    } else {
      memcpy(Y + (n + i) * m, lie, m * sizeof(double));
    }
    sfdopt_gp *next = NULL;
    st = sfdopt_gp_refit_fixed(gp, n + i + 1, X, Y, &next);
    if (st != SFDOPT_OK) {
      sfdopt_errmsg_set(h->errmsg, "sfdopt_infill_select: the refit with point %zu of the "
                        "batch failed (%s)", i, sfdopt_strerror(st));
      break;
    }
    sfdopt_gp_destroy(cur);
    cur = next;
  }
  if (st == SFDOPT_OK) memcpy(xnew, out, q * d * sizeof(double));
  sfdopt_gp_destroy(cur);
  if (mv != mean_buf) free(mv);
  free(X);
  free(Y);
  free(out);
  free(lie);
  return st;
}

int sfdopt_infill_select(sfdopt_infill *h, const sfdopt_gp *gp, size_t n, const double *x,
                         const double *y, size_t q, double *xnew) {
  return sfdopt_infill_select_stream(h, gp, n, x, y, q, xnew, 0);
}
