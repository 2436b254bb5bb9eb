/* The study's surrogates (study.h, step 3): for each output, RBF candidates
 * over kernels, what is fitted (ln A, A, or the phasor's real and imaginary
 * parts) and input maps (ln x or x, both scaled to the unit cube over the
 * study's ranges by study_to_unit) are fitted to the designs that succeeded, and the one
 * whose leave-one-out predictions (Rippa's formula, no refits) have the least
 * mean relative error in the amplitude is kept. The criterion is the
 * validation's own measure, taken on the training designs, so the validation
 * designs stay unseen.
 *
 * Why the phasor: where a harmonic's phasor passes close to zero as the
 * design changes, its modulus A has a sharp, V-shaped minimum that neither A
 * nor ln A fits smoothly, while Re and Im stay smooth through it. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "study_internal.h"

/* The surrogate's input: the design in the unit cube, laid out as the input
 * map says (ln x or x, study_to_unit); the RBF is fitted on [0, 1]^3. */
static void input_of(const study_settings *s, int input_log, const double x[STUDY_NV],
                     double u[STUDY_NV]) {
  const int log_[STUDY_NV] = {input_log, input_log, input_log};
  study_to_unit(s, log_, x, u);
}

void study_surrogate_free(study_surrogate *sur) {
  sfdopt_rbf_destroy(sur->rbf);
  sur->rbf = NULL;
}

/* Outputs fitted: 2 for the phasor, else 1. */
static int n_out(int output) { return output == STUDY_PHASOR ? 2 : 1; }

/* The fitted values y (n x n_out) of output k of the designs. */
static void fitted_values(int output, size_t n, const double *amp, const double *ph, int k,
                          double *y) {
  for (size_t i = 0; i < n; ++i) {
    const double a = amp[STUDY_NH * i + k];
    if (output == STUDY_PHASOR) {
      y[2 * i] = ph[2 * STUDY_NH * i + 2 * k];
      y[2 * i + 1] = ph[2 * STUDY_NH * i + 2 * k + 1];
    } else {
      y[i] = output == STUDY_LOG ? log(a) : a;
    }
  }
}

/* The amplitude of fitted values v (n_out of them). A fit of A itself can
 * dip below zero between designs; it is left signed, so that leave-one-out
 * counts such a prediction as the error it is (over 100%) and the choice
 * falls on candidates that stay positive. (Taking |A| instead made a linear
 * fit of 2X win by leave-one-out and lose by a factor 1.7 in validation.) */
static double amplitude_of(int output, const double *v) {
  return output == STUDY_PHASOR ? hypot(v[0], v[1]) : output == STUDY_LOG ? exp(v[0]) : v[0];
}

/* A fitted candidate: its LOO amplitude predictions into pred (n); e is
 * scratch for n x n_out errors. */
static int loo_amplitudes(const sfdopt_rbf *rbf, int output, size_t n, const double *y,
                          double *e, double *pred) {
  const int q = n_out(output);
  int rc = sfdopt_rbf_loo_errors(rbf, e);
  if (rc != SFDOPT_OK) return rc;
  for (size_t i = 0; i < n; ++i) {
    double v[2];
    for (int j = 0; j < q; ++j) v[j] = y[q * i + j] - e[q * i + j]; /* the fit without i, at x_i */
    pred[i] = amplitude_of(output, v);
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
static int fit_candidate(size_t n, const double *z, const double *y, int q, int kernel,
                         sfdopt_rbf **out, double *eps) {
  static const double lo[STUDY_NV] = {0, 0, 0}, hi[STUDY_NV] = {1, 1, 1};
  sfdopt_rbf *r;
  int rc = sfdopt_rbf_create(&r, STUDY_NV, (size_t)q);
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
                        const double *ph, int k, study_surrogate *sur, char *msg, size_t msgn) {
  static const int KERNELS[] = {SFDOPT_RBF_THIN_PLATE_SPLINE, SFDOPT_RBF_CUBIC,
                                SFDOPT_RBF_LINEAR,           SFDOPT_RBF_MULTIQUADRIC,
                                SFDOPT_RBF_INVERSE_MULTIQUADRIC, SFDOPT_RBF_GAUSSIAN};
  /* ln A first: on a tie the candidate tried first stays */
  static const int OUTPUTS[] = {STUDY_LOG, STUDY_LINEAR, STUDY_PHASOR};
  memset(sur, 0, sizeof *sur);
  sur->loo_mean = INFINITY;
  const size_t m = n ? n : 1;
  double *z = malloc(sizeof(double) * STUDY_NV * m), *y = malloc(sizeof(double) * 2 * m);
  double *e = malloc(sizeof(double) * 2 * m), *pred = malloc(sizeof(double) * m);
  int rc = (z && y && e && pred) ? SFDOPT_OK : SFDOPT_ENOMEM, last = SFDOPT_OK;
  for (int il = 0; rc == SFDOPT_OK && il < 2; ++il) {
    if (s->input_map != STUDY_AUTO && s->input_map != il) continue;
    for (size_t i = 0; i < n; ++i) input_of(s, il, &x[STUDY_NV * i], &z[STUDY_NV * i]);
    for (size_t oi = 0; rc == SFDOPT_OK && oi < sizeof OUTPUTS / sizeof OUTPUTS[0]; ++oi) {
      const int out = OUTPUTS[oi];
      if (s->output_transform != STUDY_AUTO && s->output_transform != out) continue;
      fitted_values(out, n, amp, ph, k, y);
      for (size_t kk = 0; rc == SFDOPT_OK && kk < sizeof KERNELS / sizeof KERNELS[0]; ++kk) {
        if (s->kernel != STUDY_AUTO && s->kernel != KERNELS[kk]) continue;
        sfdopt_rbf *r = NULL;
        double eps = 1, mean, max;
        int frc = fit_candidate(n, z, y, n_out(out), KERNELS[kk], &r, &eps);
        if (frc == SFDOPT_OK) frc = loo_amplitudes(r, out, n, y, e, pred);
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
          sur->output = out;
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
  free(e);
  free(pred);
  if (rc == SFDOPT_OK && !sur->rbf) rc = last != SFDOPT_OK ? last : SFDOPT_EINVAL;
  if (rc != SFDOPT_OK) {
    snprintf(msg, msgn, "the %dX surrogate: no candidate could be fitted to %zu designs (%s)",
             k + 1, n, sfdopt_strerror(rc));
    study_surrogate_free(sur);
  }
  return rc;
}

int study_surrogate_loo(const study_surrogate *sur, size_t n, const double *amp,
                        const double *ph, int k, double *pred) {
  const size_t m = n ? n : 1;
  double *y = malloc(sizeof(double) * 2 * m), *e = malloc(sizeof(double) * 2 * m);
  int rc = (y && e) ? SFDOPT_OK : SFDOPT_ENOMEM;
  if (rc == SFDOPT_OK) {
    fitted_values(sur->output, n, amp, ph, k, y);
    rc = loo_amplitudes(sur->rbf, sur->output, n, y, e, pred);
  }
  free(y);
  free(e);
  return rc;
}

int study_surrogate_predict(const study_settings *s, const study_surrogate *sur,
                            const double x[STUDY_NV], double *amp, double grad_u[STUDY_NV]) {
  double z[STUDY_NV], v[2], g[2 * STUDY_NV];
  const int q = n_out(sur->output);
  input_of(s, sur->input_log, x, z);
  int rc = sfdopt_rbf_predict(sur->rbf, z, v);
  if (rc == SFDOPT_OK && grad_u) rc = sfdopt_rbf_gradient(sur->rbf, z, g);
  if (rc != SFDOPT_OK) return rc;
  *amp = amplitude_of(sur->output, v);
  if (!isfinite(*amp)) return SFDOPT_ENONFINITE;
  if (grad_u)
    for (int j = 0; j < STUDY_NV; ++j) {
      /* chain rule from the RBF's cube (g[j * q + c] = d v_c / d z_j) to the
       * optimisers' linear one (u_j): z_j = (y - y_lo) / w with y = ln x or x,
       * w = y_hi - y_lo, so dz_j/du_j = (1 / w) dy/dx (hi - lo), dy/dx = 1/x or 1 */
      const double w = sur->input_log ? log(s->hi[j]) - log(s->lo[j]) : s->hi[j] - s->lo[j];
      const double dy = (s->hi[j] - s->lo[j]) / (sur->input_log ? x[j] : 1.0);
      double gy[2] = {g[j * q] / w, q > 1 ? g[j * q + 1] / w : 0.0}, da;
      if (sur->output == STUDY_PHASOR) /* d|v| = (v . dv) / |v|; 0 at v = 0 */
        da = *amp > 0 ? (v[0] * gy[0] + v[1] * gy[1]) / *amp : 0.0;
      else
        da = (sur->output == STUDY_LOG ? *amp : 1.0) * gy[0];
      grad_u[j] = da * dy;
    }
  return SFDOPT_OK;
}
