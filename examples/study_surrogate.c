/* The study's surrogates (study.h, step 3): for each output, RBF candidates
 * over kernels, output transforms (ln A or A) and input maps (ln x or x,
 * both then scaled to the unit cube over the study's ranges) are fitted to
 * the designs that succeeded, and the one whose leave-one-out predictions
 * (Rippa's formula, no refits) have the least mean relative error in the
 * amplitude is kept. The criterion is the validation's own measure, taken on
 * the training designs, so the validation designs stay unseen. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "study_internal.h"

/* The surrogate's input: x, or ln x, per the map. */
static void input_of(int input_log, const double x[STUDY_NV], double z[STUDY_NV]) {
  for (int j = 0; j < STUDY_NV; ++j) z[j] = input_log ? log(x[j]) : x[j];
}

void study_surrogate_free(study_surrogate *sur) {
  sfdopt_rbf_destroy(sur->rbf);
  sur->rbf = NULL;
}

/* A fitted candidate: its LOO amplitude predictions into pred (n). */
static int loo_amplitudes(const sfdopt_rbf *rbf, int output_log, size_t n, const double *y,
                          double *pred) {
  int rc = sfdopt_rbf_loo_errors(rbf, pred);
  if (rc != SFDOPT_OK) return rc;
  for (size_t i = 0; i < n; ++i) {
    const double yi = y[i] - pred[i]; /* the fit without point i, at x_i */
    pred[i] = output_log ? exp(yi) : yi;
  }
  return SFDOPT_OK;
}

static void rel_errors(size_t n, const double *amp, int k, const double *pred, double *mean,
                       double *max) {
  double sum = 0, top = 0;
  for (size_t i = 0; i < n; ++i) {
    const double a = amp[STUDY_NH * i + k], e = fabs(pred[i] - a) / a;
    sum += e;
    top = e > top ? e : top;
  }
  *mean = n ? sum / (double)n : NAN;
  *max = top;
}

/* Fit one candidate; on success *out owns the handle. */
static int fit_candidate(const study_settings *s, size_t n, const double *z, const double *y,
                         int kernel, int input_log, sfdopt_rbf **out, double *eps) {
  double lo[STUDY_NV], hi[STUDY_NV];
  input_of(input_log, s->lo, lo);
  input_of(input_log, s->hi, hi);
  sfdopt_rbf *r;
  int rc = sfdopt_rbf_create(&r, STUDY_NV, 1);
  if (rc != SFDOPT_OK) return rc;
  if ((rc = sfdopt_rbf_set(r, SFDOPT_RBF_KERNEL, kernel)) == SFDOPT_OK &&
      (rc = sfdopt_rbf_set(r, SFDOPT_RBF_DEGREE, 1)) == SFDOPT_OK &&
      (rc = sfdopt_rbf_set_bounds(r, lo, hi)) == SFDOPT_OK)
    rc = sfdopt_rbf_select_epsilon(r, n, z, y, eps, NULL);
  if (rc != SFDOPT_OK) {
    sfdopt_rbf_destroy(r);
    return rc;
  }
  *out = r;
  return SFDOPT_OK;
}

int study_surrogate_fit(const study_settings *s, size_t n, const double *x, const double *amp,
                        int k, study_surrogate *sur, char *msg, size_t msgn) {
  static const int KERNELS[] = {SFDOPT_RBF_THIN_PLATE_SPLINE, SFDOPT_RBF_CUBIC,
                                SFDOPT_RBF_LINEAR,           SFDOPT_RBF_MULTIQUADRIC,
                                SFDOPT_RBF_INVERSE_MULTIQUADRIC, SFDOPT_RBF_GAUSSIAN};
  memset(sur, 0, sizeof *sur);
  sur->loo_mean = INFINITY;
  double *z = malloc(sizeof(double) * STUDY_NV * (n ? n : 1));
  double *y = malloc(sizeof(double) * (n ? n : 1)), *pred = malloc(sizeof(double) * (n ? n : 1));
  int rc = (z && y && pred) ? SFDOPT_OK : SFDOPT_ENOMEM, last = SFDOPT_OK;
  for (int il = 0; rc == SFDOPT_OK && il < 2; ++il) {
    if (s->input_map != STUDY_AUTO && s->input_map != il) continue;
    for (size_t i = 0; i < n; ++i) input_of(il, &x[STUDY_NV * i], &z[STUDY_NV * i]);
    for (int ol = 1; rc == SFDOPT_OK && ol >= 0; --ol) {
      if (s->output_transform != STUDY_AUTO && s->output_transform != ol) continue;
      for (size_t i = 0; i < n; ++i) {
        const double a = amp[STUDY_NH * i + k];
        y[i] = ol ? log(a) : a;
      }
      for (size_t kk = 0; rc == SFDOPT_OK && kk < sizeof KERNELS / sizeof KERNELS[0]; ++kk) {
        if (s->kernel != STUDY_AUTO && s->kernel != KERNELS[kk]) continue;
        sfdopt_rbf *r = NULL;
        double eps = 1, mean, max;
        int frc = fit_candidate(s, n, z, y, KERNELS[kk], il, &r, &eps);
        if (frc == SFDOPT_OK) frc = loo_amplitudes(r, ol, n, y, pred);
        if (frc == SFDOPT_ENOMEM) rc = frc;
        if (frc != SFDOPT_OK) { /* singular for this kernel: not a candidate */
          last = frc;
          sfdopt_rbf_destroy(r);
          continue;
        }
        ++sur->candidates;
        rel_errors(n, amp, k, pred, &mean, &max);
        if (mean < sur->loo_mean) {
          sfdopt_rbf_destroy(sur->rbf);
          sur->rbf = r;
          sur->kernel = KERNELS[kk];
          sur->output_log = ol;
          sur->input_log = il;
          sur->epsilon = eps;
          sur->loo_mean = mean;
          sur->loo_max = max;
        } else {
          sfdopt_rbf_destroy(r);
        }
      }
    }
  }
  free(z);
  free(y);
  free(pred);
  if (rc == SFDOPT_OK && !sur->rbf) rc = last != SFDOPT_OK ? last : SFDOPT_EINVAL;
  if (rc != SFDOPT_OK) {
    snprintf(msg, msgn, "the %dX surrogate: no candidate could be fitted to %zu designs (%s)",
             k + 1, n, sfdopt_strerror(rc));
    study_surrogate_free(sur);
  }
  return rc;
}

int study_surrogate_loo(const study_surrogate *sur, size_t n, const double *amp, int k,
                        double *pred) {
  double *y = malloc(sizeof(double) * (n ? n : 1));
  if (!y) return SFDOPT_ENOMEM;
  for (size_t i = 0; i < n; ++i) {
    const double a = amp[STUDY_NH * i + k];
    y[i] = sur->output_log ? log(a) : a;
  }
  int rc = loo_amplitudes(sur->rbf, sur->output_log, n, y, pred);
  free(y);
  return rc;
}

int study_surrogate_predict(const study_settings *s, const study_surrogate *sur,
                            const double x[STUDY_NV], double *amp, double grad_u[STUDY_NV]) {
  double z[STUDY_NV], y, g[STUDY_NV];
  input_of(sur->input_log, x, z);
  int rc = sfdopt_rbf_predict(sur->rbf, z, &y);
  if (rc == SFDOPT_OK && grad_u) rc = sfdopt_rbf_gradient(sur->rbf, z, g);
  if (rc != SFDOPT_OK) return rc;
  *amp = sur->output_log ? exp(y) : y;
  if (grad_u)
    for (int j = 0; j < STUDY_NV; ++j) {
      /* chain rule: dz_j/du_j = (hi - lo) for z = x, (hi - lo) / x for z = ln x */
      const double dz = (s->hi[j] - s->lo[j]) / (sur->input_log ? x[j] : 1.0);
      grad_u[j] = (sur->output_log ? *amp : 1.0) * g[j] * dz;
    }
  return isfinite(*amp) ? SFDOPT_OK : SFDOPT_ENONFINITE;
}
