/* The study's surrogates (step 3; docs/sfdopt-study.md, "Surrogates"): for
 * each output, candidates over input maps (every variable linear, every
 * variable log, each as it is laid out), output transforms (the value, its
 * logarithm, or an output's components with the value their norm) and
 * kernels are fitted on the unit cube to the designs that succeeded: RBFs,
 * each with its shape parameter chosen by leave-one-out RMS
 * (sfdopt_rbf_select_epsilon), and where SFDOPT_STUDY_SURROGATE_FAMILIES
 * asks for them GPs, each with its hyperparameters by maximum likelihood.
 * The one whose leave-one-out predictions (Rippa's formula for an RBF,
 * Dubrule's for a GP: no refits) have the least mean relative error in the
 * value is kept; on a tie the candidate tried first stays. The criterion is
 * the validation's own measure taken on the training designs, so the
 * validation designs stay unseen.
 *
 * Why the components: where a quantity such as a harmonic's phasor passes
 * close to zero as the design changes, its modulus has a sharp, V-shaped
 * minimum that neither it nor its logarithm fits smoothly, while the
 * components stay smooth through it. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "rotorsfd/sfdopt/gp.h"
#include "rotorsfd/sfdopt/rbf.h"
#include "study/study_internal.h"

/* The order of the candidates, kept from the study application. */
static const int KERNELS[] = {SFDOPT_RBF_THIN_PLATE_SPLINE,    SFDOPT_RBF_CUBIC,
                              SFDOPT_RBF_LINEAR,               SFDOPT_RBF_MULTIQUADRIC,
                              SFDOPT_RBF_INVERSE_MULTIQUADRIC, SFDOPT_RBF_GAUSSIAN};
#define N_KERNELS (sizeof KERNELS / sizeof KERNELS[0])
/* After the RBF kernels, in each map and transform: the GP's. */
static const int GP_KERNELS[] = {SFDOPT_GP_SQUARED_EXPONENTIAL, SFDOPT_GP_MATERN32,
                                 SFDOPT_GP_MATERN52};
#define N_GP_KERNELS (sizeof GP_KERNELS / sizeof GP_KERNELS[0])
static const int TRANSFORMS[] = {SFDOPT_STUDY_FIT_LOG, SFDOPT_STUDY_FIT_LINEAR,
                                 SFDOPT_STUDY_FIT_NORM};
static const int MAPS[] = {SFDOPT_STUDY_FIT_LINEAR, SFDOPT_STUDY_FIT_LOG,
                           SFDOPT_STUDY_FIT_LAYOUT};

void study_fit_free(study_fit *fit) {
  sfdopt_rbf_destroy(fit->rbf);
  sfdopt_gp_destroy(fit->gp);
  fit->rbf = NULL;
  fit->gp = NULL;
}

/* Values fitted per design: the components for the norm, else 1. */
static size_t n_fitted(const study_output *o, int transform) {
  return transform == SFDOPT_STUDY_FIT_NORM ? o->comp : 1;
}

/* The value of fitted values v (q of them). A fit of the value itself can
 * dip below zero between designs where the value cannot; it is left signed,
 * so that leave-one-out counts such a prediction as the error it is. */
static double value_of(int transform, size_t q, const double *v) {
  if (transform == SFDOPT_STUDY_FIT_LOG) return exp(v[0]);
  if (transform != SFDOPT_STUDY_FIT_NORM) return v[0];
  double r = hypot(v[0], v[1]);
  for (size_t c = 2; c < q; ++c) r = hypot(r, v[c]);
  return r;
}

/* Whether input map im is a candidate, with the option's setting. */
static int map_wanted(const sfdopt_study *h, int im) {
  const int set = study_opt_int(h, SFDOPT_STUDY_INPUT_MAP);
  if (set != SFDOPT_STUDY_AUTO) return set == im;
  size_t n_log = 0, n_pos = 0;
  for (size_t j = 0; j < h->nv; ++j) {
    n_log += h->var[j].layout == SFDOPT_STUDY_LOG;
    n_pos += h->var[j].lo > 0;
  }
  if (im == SFDOPT_STUDY_FIT_LOG) return n_pos == h->nv;
  if (im == SFDOPT_STUDY_FIT_LAYOUT) return n_log > 0 && n_log < h->nv;
  return 1;
}

static int transform_wanted(const sfdopt_study *h, const study_output *o, int t) {
  int set = study_opt_int(h, SFDOPT_STUDY_OUTPUT_TRANSFORM);
  if (set == SFDOPT_STUDY_FIT_NORM && o->comp == 0) set = SFDOPT_STUDY_AUTO;
  if (t == SFDOPT_STUDY_FIT_NORM && o->comp == 0) return 0;
  return set == SFDOPT_STUDY_AUTO || set == t;
}

int study_fitted_values(const sfdopt_study *h, size_t k, int t, size_t m, const double *y,
                        const double *c, double *v) {
  const study_output *o = &h->out[k];
  for (size_t i = 0; i < m; ++i) {
    const double a = y[h->no * i + k];
    if (t == SFDOPT_STUDY_FIT_NORM) {
      memcpy(&v[o->comp * i], &c[h->ncomp * i + o->offset], sizeof *v * o->comp);
    } else if (t == SFDOPT_STUDY_FIT_LOG) {
      if (!(a > 0)) return 0;
      v[i] = log(a);
    } else {
      v[i] = a;
    }
  }
  return 1;
}

/* One candidate fitted on the unit cube; on success *out owns it. */
static int fit_candidate(size_t nv, size_t m, const double *z, const double *v, size_t q,
                         int kernel, sfdopt_rbf **out, double *eps) {
  sfdopt_rbf *r;
  int rc = sfdopt_rbf_create(&r, nv, q);
  if (rc != SFDOPT_OK) return rc;
  double *lo = calloc(nv, sizeof *lo), *hi = malloc(sizeof *hi * nv);
  if (!lo || !hi) rc = SFDOPT_ENOMEM;
  for (size_t j = 0; hi && j < nv; ++j) hi[j] = 1;
  if (rc == SFDOPT_OK && (rc = sfdopt_rbf_set(r, SFDOPT_RBF_KERNEL, kernel)) == SFDOPT_OK &&
      (rc = sfdopt_rbf_set(r, SFDOPT_RBF_DEGREE, 1)) == SFDOPT_OK &&
      (rc = sfdopt_rbf_set_bounds(r, lo, hi)) == SFDOPT_OK)
    rc = sfdopt_rbf_select_epsilon(r, m, z, v, eps, NULL);
  free(lo);
  free(hi);
  if (rc != SFDOPT_OK) {
    sfdopt_rbf_destroy(r);
    return rc;
  }
  *out = r;
  return SFDOPT_OK;
}

/* A GP candidate (study_internal.h): its inputs on the unit cube taken as
 * they are, so that its length scales are in the cube's units. */
int study_fit_gp(const sfdopt_study *h, size_t m, const double *z, const double *v, size_t q,
                 int kernel, sfdopt_gp **out) {
  sfdopt_gp *g;
  int rc = sfdopt_gp_create(&g, h->nv, q);
  if (rc != SFDOPT_OK) return rc;
  if ((rc = sfdopt_gp_set(g, SFDOPT_GP_KERNEL, kernel)) == SFDOPT_OK &&
      (rc = sfdopt_gp_set(g, SFDOPT_GP_UNIT_SCALING, 0)) == SFDOPT_OK &&
      (rc = sfdopt_gp_set_seed(g, h->seed)) == SFDOPT_OK)
    rc = sfdopt_gp_fit(g, m, z, v);
  if (rc != SFDOPT_OK) {
    sfdopt_gp_destroy(g);
    return rc;
  }
  *out = g;
  return SFDOPT_OK;
}

/* A fitted candidate's (the RBF, else the GP) leave-one-out values (m); e is
 * scratch of m x q. */
static int loo_values(const sfdopt_rbf *rbf, const sfdopt_gp *gp, int t, size_t m, size_t q,
                      const double *v, double *e, double *w, double *loo) {
  int rc = rbf ? sfdopt_rbf_loo_errors(rbf, e) : sfdopt_gp_loo_errors(gp, e);
  if (rc != SFDOPT_OK) return rc;
  for (size_t i = 0; i < m; ++i) {
    for (size_t c = 0; c < q; ++c) w[c] = v[q * i + c] - e[q * i + c]; /* the fit without i */
    loo[i] = value_of(t, q, w);
  }
  return SFDOPT_OK;
}

/* The mean and largest relative errors of the leave-one-out values
 * pred[m] of output k. */
static void loo_stats(const sfdopt_study *h, size_t k, size_t m, const double *y,
                      const double *pred, double scale, double *mean, double *top) {
  double sum = 0, t = 0;
  for (size_t i = 0; i < m; ++i) {
    const double err = study_rel_error(pred[i], y[h->no * i + k], scale);
    sum += err;
    t = err > t ? err : t;
  }
  *mean = m ? sum / (double)m : NAN;
  *top = t;
}

static double largest_magnitude(const sfdopt_study *h, size_t k, size_t m, const double *y) {
  double s = 0;
  for (size_t i = 0; i < m; ++i) s = fmax(s, fabs(y[h->no * i + k]));
  return s;
}

/* One candidate of an output: its form, and once fitted its model, its
 * leave-one-out values and errors, or the status that kept it out. */
typedef struct candidate {
  int mi, t, kernel, is_gp; /* MAPS[mi], transform, kernel as reported */
  size_t q;
  const double *z, *v;      /* the designs in its map's cube, its fitted values */
  int rc;
  sfdopt_rbf *r;
  sfdopt_gp *g;
  double eps, mean, top;
  double *pred;             /* m leave-one-out values */
} candidate;

typedef struct candidates {
  const sfdopt_study *h;
  size_t k, m;
  const double *y;
  double scale;
  candidate *c; /* the batch being fitted */
} candidates;

/* Fit candidate i of the batch (a task of study_pool_run: it writes only
 * c[i]). */
static void fit_one(void *ctx, size_t i) {
  candidates *cs = ctx;
  candidate *c = &cs->c[i];
  if (study_stop_requested(cs->h)) { /* a GP's fit can take long: a stop is seen between fits */
    c->rc = SFDOPT_ECANCELLED;
    return;
  }
  const size_t m = cs->m, mm = m ? m : 1;
  double *e = malloc(sizeof *e * c->q * mm), *w = malloc(sizeof *w * c->q);
  c->pred = malloc(sizeof *c->pred * mm);
  c->eps = 1;
  c->rc = e && w && c->pred ? SFDOPT_OK : SFDOPT_ENOMEM;
  if (c->rc == SFDOPT_OK)
    c->rc = c->is_gp ? study_fit_gp(cs->h, m, c->z, c->v, c->q,
                                    c->kernel - SFDOPT_STUDY_GP_KERNEL_BASE, &c->g)
                     : fit_candidate(cs->h->nv, m, c->z, c->v, c->q, c->kernel, &c->r, &c->eps);
  if (c->rc == SFDOPT_OK) c->rc = loo_values(c->r, c->g, c->t, m, c->q, c->v, e, w, c->pred);
  if (c->rc == SFDOPT_OK) loo_stats(cs->h, cs->k, m, cs->y, c->pred, cs->scale, &c->mean, &c->top);
  free(e), free(w);
}

/* The candidates' list in the order they are compared: maps, then output
 * transforms, then kernels (the RBFs', then the GPs'); z[mi] and v[ti] hold
 * each map's cube coordinates and each transform's fitted values. */
static size_t list_candidates(const sfdopt_study *h, size_t k, size_t m, const double *x,
                              const double *y, const double *c, double **z, double **v,
                              candidate *out) {
  const study_output *o = &h->out[k];
  const size_t nv = h->nv;
  const int kernel_set = study_opt_int(h, SFDOPT_STUDY_KERNEL);
  const int families = study_opt_int(h, SFDOPT_STUDY_SURROGATE_FAMILIES);
  int flags[STUDY_MAX_DIM];
  int tok[sizeof TRANSFORMS / sizeof TRANSFORMS[0]];
  for (size_t ti = 0; ti < sizeof TRANSFORMS / sizeof TRANSFORMS[0]; ++ti)
    tok[ti] = transform_wanted(h, o, TRANSFORMS[ti]) &&
              study_fitted_values(h, k, TRANSFORMS[ti], m, y, c, v[ti]);
  size_t n = 0;
  for (size_t mi = 0; mi < sizeof MAPS / sizeof MAPS[0]; ++mi) {
    if (!map_wanted(h, MAPS[mi])) continue;
    study_map_flags(h, MAPS[mi], flags);
    for (size_t i = 0; i < m; ++i) study_to_unit(h, flags, &x[nv * i], &z[mi][nv * i]);
    for (size_t ti = 0; ti < sizeof TRANSFORMS / sizeof TRANSFORMS[0]; ++ti) {
      if (!tok[ti]) continue;
      for (size_t kk = 0; kk < N_KERNELS + N_GP_KERNELS; ++kk) {
        const int is_gp = kk >= N_KERNELS;
        const int kernel = is_gp ? SFDOPT_STUDY_GP_KERNEL_BASE + GP_KERNELS[kk - N_KERNELS]
                                 : KERNELS[kk];
        if (!(families & (is_gp ? SFDOPT_STUDY_FAMILY_GP : SFDOPT_STUDY_FAMILY_RBF))) continue;
        if (!is_gp && kernel_set != SFDOPT_STUDY_AUTO && kernel_set != kernel) continue;
        candidate *cd = &out[n++];
        memset(cd, 0, sizeof *cd);
        cd->mi = (int)mi, cd->t = TRANSFORMS[ti], cd->kernel = kernel, cd->is_gp = is_gp;
        cd->q = n_fitted(o, TRANSFORMS[ti]);
        cd->z = z[mi], cd->v = v[ti];
      }
    }
  }
  return n;
}

enum { N_MAPS = sizeof MAPS / sizeof MAPS[0], N_TRANSFORMS = sizeof TRANSFORMS / sizeof TRANSFORMS[0] };

int study_fit_output(sfdopt_study *h, size_t k, size_t m, const double *x, const double *y,
                     const double *c, study_fit *fit, double *loo) {
  const study_output *o = &h->out[k];
  const size_t qmax = o->comp > 1 ? o->comp : 1, nv = h->nv, mm = m ? m : 1;
  memset(fit, 0, sizeof *fit);
  fit->loo_mean = INFINITY;
  fit->val_mean = fit->val_max = fit->val_worst = NAN;
  fit->scale = largest_magnitude(h, k, m, y);
  double *z[N_MAPS], *v[N_TRANSFORMS];
  int rc = SFDOPT_OK, last = SFDOPT_OK;
  for (size_t i = 0; i < N_MAPS; ++i)
    if (!(z[i] = malloc(sizeof **z * nv * mm))) rc = SFDOPT_ENOMEM;
  for (size_t i = 0; i < N_TRANSFORMS; ++i)
    if (!(v[i] = malloc(sizeof **v * qmax * mm))) rc = SFDOPT_ENOMEM;
  candidate *cand = calloc(N_MAPS * N_TRANSFORMS * (N_KERNELS + N_GP_KERNELS), sizeof *cand);
  if (!cand) rc = SFDOPT_ENOMEM;
  const size_t n = rc == SFDOPT_OK ? list_candidates(h, k, m, x, y, c, z, v, cand) : 0;
  /* in batches of four per thread (a GP's fit takes many RBFs' time: the
   * threads share the work of a batch), each compared before the next is
   * fitted, so that only a batch's models are held at a time */
  const int threads = study_opt_int(h, SFDOPT_STUDY_THREADS);
  const size_t batch = threads > 1 ? 4 * (size_t)threads : 1;
  for (size_t b0 = 0; rc == SFDOPT_OK && b0 < n; b0 += batch) {
    const size_t nb = n - b0 < batch ? n - b0 : batch;
    candidates cs = {h, k, m, y, fit->scale, &cand[b0]};
    study_pool_run(nb, threads, fit_one, &cs);
    /* compared in their order, as one after another: the least mean error
     * wins, a tie keeps the earlier; the first out of memory ends it */
    for (size_t i = b0; i < b0 + nb; ++i) {
      candidate *cd = &cand[i];
      if (rc == SFDOPT_OK && (cd->rc == SFDOPT_ENOMEM || cd->rc == SFDOPT_ECANCELLED))
        rc = last = cd->rc;
      if (rc == SFDOPT_OK && cd->rc != SFDOPT_OK) last = cd->rc; /* singular: not a candidate */
      if (rc == SFDOPT_OK && cd->rc == SFDOPT_OK) {
        ++fit->candidates;
        if (cd->mean < fit->loo_mean) {
          study_fit_free(fit);
          fit->rbf = cd->r;
          fit->gp = cd->g;
          cd->r = NULL, cd->g = NULL;
          fit->family = cd->is_gp ? SFDOPT_STUDY_FAMILY_GP : SFDOPT_STUDY_FAMILY_RBF;
          fit->kernel = cd->kernel;
          fit->transform = cd->t;
          fit->input_map = MAPS[cd->mi];
          fit->epsilon = cd->eps;
          fit->loo_mean = cd->mean;
          fit->loo_max = cd->top;
          memcpy(loo, cd->pred, sizeof *loo * m);
        }
      }
      sfdopt_rbf_destroy(cd->r);
      sfdopt_gp_destroy(cd->g);
      free(cd->pred);
    }
  }
  free(cand);
  for (size_t i = 0; i < N_MAPS; ++i) free(z[i]);
  for (size_t i = 0; i < N_TRANSFORMS; ++i) free(v[i]);
  if (rc == SFDOPT_OK && !fit->rbf && !fit->gp) rc = last != SFDOPT_OK ? last : SFDOPT_EINVAL;
  if (rc == SFDOPT_ECANCELLED) {
    study_msg(h, "sfdopt_study_run: stopped while the surrogates were fitted (output %zu, %s)", k,
              o->name);
    study_fit_free(fit);
  } else if (rc != SFDOPT_OK) {
    study_msg(h, "sfdopt_study_run: surrogates: output %zu (%s): no candidate could be fitted "
                 "to %zu designs (%s)", k, o->name, m, sfdopt_strerror(rc));
    study_fit_free(fit);
  }
  return rc;
}

int study_refit_output(sfdopt_study *h, size_t k, size_t m, const double *x, const double *y,
                       const double *c, study_fit *fit, double *loo) {
  const size_t nv = h->nv, q = n_fitted(&h->out[k], fit->transform), mm = m ? m : 1;
  double *z = malloc(sizeof *z * nv * mm), *v = malloc(sizeof *v * q * mm);
  double *e = malloc(sizeof *e * q * mm), *pred = malloc(sizeof *pred * mm);
  double *w = malloc(sizeof *w * q);
  int *flags = malloc(sizeof *flags * nv);
  int rc = (z && v && e && pred && w && flags) ? SFDOPT_OK : SFDOPT_ENOMEM;
  sfdopt_rbf *r = NULL;
  sfdopt_gp *g = NULL;
  double eps = 1;
  if (rc == SFDOPT_OK) {
    study_map_flags(h, fit->input_map, flags);
    for (size_t i = 0; i < m; ++i) study_to_unit(h, flags, &x[nv * i], &z[nv * i]);
    if (!study_fitted_values(h, k, fit->transform, m, y, c, v)) rc = SFDOPT_EINVAL; /* ln of a value <= 0 */
  }
  if (rc == SFDOPT_OK)
    rc = fit->family == SFDOPT_STUDY_FAMILY_GP
             ? study_fit_gp(h, m, z, v, q, fit->kernel - SFDOPT_STUDY_GP_KERNEL_BASE, &g)
             : fit_candidate(nv, m, z, v, q, fit->kernel, &r, &eps);
  if (rc == SFDOPT_OK) rc = loo_values(r, g, fit->transform, m, q, v, e, w, pred);
  if (rc == SFDOPT_OK) {
    study_fit_free(fit);
    fit->rbf = r;
    fit->gp = g;
    fit->epsilon = eps;
    fit->scale = largest_magnitude(h, k, m, y);
    loo_stats(h, k, m, y, pred, fit->scale, &fit->loo_mean, &fit->loo_max);
    memcpy(loo, pred, sizeof *loo * m);
  } else {
    sfdopt_rbf_destroy(r);
    sfdopt_gp_destroy(g);
  }
  free(z), free(v), free(e), free(pred), free(w), free(flags);
  return rc;
}

/* Scratch of n doubles: on the stack up to 256, else allocated. */
#define SMALL 256

int study_predict_output(const sfdopt_study *h, size_t k, const double *x, double *value,
                         double *grad_u) {
  const study_fit *fit = &h->r.fit[k];
  const size_t nv = h->nv, q = n_fitted(&h->out[k], fit->transform);
  const size_t need = nv + q + (grad_u ? nv * q : 0);
  double small[SMALL], *buf = need <= SMALL ? small : malloc(sizeof *buf * need);
  int small_flags[SMALL], *flags = nv <= SMALL ? small_flags : malloc(sizeof *flags * nv);
  int rc = buf && flags ? SFDOPT_OK : SFDOPT_ENOMEM;
  double *z = buf, *v = buf + nv, *g = buf + nv + q;
  if (rc == SFDOPT_OK) {
    study_map_flags(h, fit->input_map, flags);
    study_to_unit(h, flags, x, z);
    rc = fit->rbf ? sfdopt_rbf_predict(fit->rbf, z, v) : sfdopt_gp_predict(fit->gp, z, v, NULL);
  }
  if (rc == SFDOPT_OK && grad_u) /* both g[j q + c] = d v_c / d z_j */
    rc = fit->rbf ? sfdopt_rbf_gradient(fit->rbf, z, g) : sfdopt_gp_gradient(fit->gp, z, g, NULL);
  double a = NAN;
  if (rc == SFDOPT_OK) {
    a = value_of(fit->transform, q, v);
    if (!isfinite(a)) rc = SFDOPT_ENONFINITE;
  }
  if (rc == SFDOPT_OK && grad_u)
    for (size_t j = 0; j < nv; ++j) {
      /* chain rule from the RBF's cube (g[j q + c] = d v_c / d z_j) to the
       * optimisers' linear one (u_j): z_j = (s - s_lo) / w with s = ln x or
       * x, w = s_hi - s_lo, so dz_j/du_j = (1 / w) ds/dx (hi - lo),
       * ds/dx = 1/x or 1 */
      const double lo = h->var[j].lo, hi = h->var[j].hi;
      const double w = flags[j] ? log(hi) - log(lo) : hi - lo;
      const double dy = (hi - lo) / (flags[j] ? x[j] : 1.0);
      double da;
      if (fit->transform == SFDOPT_STUDY_FIT_NORM) { /* d|v| = (v . dv) / |v|; 0 at v = 0 */
        double s = v[0] * (g[j * q] / w);
        for (size_t c = 1; c < q; ++c) s += v[c] * (g[j * q + c] / w);
        da = a > 0 ? s / a : 0.0;
      } else {
        da = (fit->transform == SFDOPT_STUDY_FIT_LOG ? a : 1.0) * (g[j * q] / w);
      }
      grad_u[j] = da * dy;
    }
  if (buf != small) free(buf);
  if (flags != small_flags) free(flags);
  if (rc == SFDOPT_OK) *value = a;
  return rc;
}

int study_predict_sd_output(const sfdopt_study *h, size_t k, const double *x, double *sd) {
  const study_fit *fit = &h->r.fit[k];
  if (!fit->gp) {
    *sd = NAN;
    return SFDOPT_OK;
  }
  const size_t nv = h->nv, q = n_fitted(&h->out[k], fit->transform), need = nv + 2 * q;
  double small[SMALL], *buf = need <= SMALL ? small : malloc(sizeof *buf * need);
  int small_flags[SMALL], *flags = nv <= SMALL ? small_flags : malloc(sizeof *flags * nv);
  int rc = buf && flags ? SFDOPT_OK : SFDOPT_ENOMEM;
  double *z = buf, *v = buf + nv, *var = buf + nv + q, s = NAN;
  if (rc == SFDOPT_OK) {
    study_map_flags(h, fit->input_map, flags);
    study_to_unit(h, flags, x, z);
    rc = sfdopt_gp_predict(fit->gp, z, v, var);
  }
  if (rc == SFDOPT_OK) {
    /* first order through the transform: d exp(v) = exp(v) dv; the norm's
     * gradient v / |v| with independent components */
    const double a = value_of(fit->transform, q, v);
    if (fit->transform == SFDOPT_STUDY_FIT_LOG) {
      s = a * sqrt(var[0]);
    } else if (fit->transform == SFDOPT_STUDY_FIT_NORM) {
      double sum = 0, top = 0;
      for (size_t c = 0; c < q; ++c) {
        sum += v[c] * v[c] * var[c];
        top = fmax(top, var[c]);
      }
      s = a > 0 ? sqrt(sum) / a : sqrt(top);
    } else {
      s = sqrt(var[0]);
    }
    if (!isfinite(s)) rc = SFDOPT_ENONFINITE;
  }
  if (buf != small) free(buf);
  if (flags != small_flags) free(flags);
  if (rc == SFDOPT_OK) *sd = s;
  return rc;
}

int study_predict_all(const sfdopt_study *h, const double *x, double *y) {
  for (size_t k = 0; k < h->no; ++k) {
    const int rc = study_predict_output(h, k, x, &y[k], NULL);
    if (rc != SFDOPT_OK) return rc;
  }
  return SFDOPT_OK;
}
