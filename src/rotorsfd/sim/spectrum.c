/* Amplitude spectra of uniformly sampled records: the whole spectrum by GSL's
 * mixed-radix real FFT, one frequency by a direct Fourier sum. */
#include "rotorsfd/spectrum.h"

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_fft_real.h>

#include "core/mathconst.h"
#include "rotorsfd/status.h"

/* The direct sum rotates (cos, sin) by the phase step sample by sample and
 * takes a fresh cos / sin every BLOCK samples, so that the recurrence's
 * rounding never grows beyond ~BLOCK ulps. Each block is summed plainly and
 * the block sums are added with compensation. */
#define BLOCK 64

static int window_ok(rsfd_window window) {
  return window == RSFD_WINDOW_RECTANGULAR || window == RSFD_WINDOW_HANN;
}

/* The coherent gain sum_j w_j: N for the rectangular window, exactly N / 2 for
 * the periodic Hann window (sum_j cos(2 pi j / N) = 0 for every N >= 2). */
static double window_sum(rsfd_window window, size_t n) {
  return window == RSFD_WINDOW_HANN ? 0.5 * (double)n : (double)n;
}

/* Neumaier's compensated sum: *sum + *comp is the running total. */
static void kahan_add(double *sum, double *comp, double v) {
  double t = *sum + v;
  if (fabs(*sum) >= fabs(v))
    *comp += (*sum - t) + v;
  else
    *comp += (v - t) + *sum;
  *sum = t;
}

/* One pass over the record: every sample finite, a power of two 2^e with
 * max |x_j| < 2^e (so that x_j 2^-e < 1: nothing can overflow later, and the
 * scaling is exact), and the mean of the scaled samples. */
typedef struct record_scan {
  int exponent;  /* e: the results are scaled back by 2^e */
  double scale;  /* 2^-e, exactly */
  double mean;   /* mean of x_j 2^-e */
} record_scan;

static int scan_record(const double *x, size_t n, record_scan *r) {
  double big = 0;
  for (size_t j = 0; j < n; ++j) {
    if (!isfinite(x[j])) return RSFD_ENONFINITE;
    double a = fabs(x[j]);
    if (a > big) big = a;
  }
  int e = 0;
  if (big > 0) (void)frexp(big, &e); /* big = f 2^e, 0.5 <= f < 1 */
  if (e < DBL_MIN_EXP) e = DBL_MIN_EXP; /* keep 2^-e finite for subnormal records */
  r->exponent = e;
  r->scale = ldexp(1.0, -e);
  double sum = 0, comp = 0;
  for (size_t j = 0; j < n; ++j) kahan_add(&sum, &comp, x[j] * r->scale);
  r->mean = (sum + comp) / (double)n;
  return RSFD_OK;
}

/* y_j *= (1 - cos(2 pi j / n)) / 2, the cosine by rotation, re-seeded every
 * BLOCK samples (the direct sum generates the same weights the same way). */
static void apply_hann(double *y, size_t n) {
  const double step = RSFD_TWO_PI / (double)n, ct = cos(step), st = sin(step);
  for (size_t j0 = 0; j0 < n; j0 += BLOCK) {
    const size_t j1 = n - j0 > BLOCK ? j0 + BLOCK : n;
    double a = RSFD_TWO_PI * (double)j0 / (double)n, c = cos(a), s = sin(a);
    for (size_t j = j0; j < j1; ++j) {
      y[j] *= 0.5 - 0.5 * c;
      double t = c * ct - s * st;
      s = s * ct + c * st;
      c = t;
    }
  }
}

int rsfd_spectrum_amplitudes(const double *x, size_t n, rsfd_window window, double *amp) {
  if (!x || !amp || n < 2 || !window_ok(window)) return RSFD_EINVAL;
  if (n > SIZE_MAX / sizeof(double)) return RSFD_ENOMEM;
  record_scan r;
  int rc = scan_record(x, n, &r);
  if (rc != RSFD_OK) return rc;

  double *y = malloc(n * sizeof *y);
  if (!y) return RSFD_ENOMEM;
  /* GSL's default error handler aborts the process, so it must never be
   * reached: every argument was validated above (n >= 2, and the wavetable,
   * workspace and transform all get the same n). The only way left into the
   * handler is an out-of-memory inside the two alloc functions below, which
   * call it before returning NULL; the library does not change the
   * process-wide handler (gsl_set_error_handler_off is the host's choice). */
  gsl_fft_real_wavetable *wt = gsl_fft_real_wavetable_alloc(n);
  gsl_fft_real_workspace *ws = wt ? gsl_fft_real_workspace_alloc(n) : NULL;
  if (!wt || !ws) {
    if (wt) gsl_fft_real_wavetable_free(wt); /* GSL's free functions reject NULL */
    free(y);
    return RSFD_ENOMEM;
  }

  for (size_t j = 0; j < n; ++j) y[j] = x[j] * r.scale - r.mean;
  if (window == RSFD_WINDOW_HANN) apply_hann(y, n);
  int grc = gsl_fft_real_transform(y, 1, n, wt, ws);
  gsl_fft_real_workspace_free(ws);
  gsl_fft_real_wavetable_free(wt);
  if (grc != GSL_SUCCESS) { /* cannot happen with the arguments above */
    free(y);
    return RSFD_EINVAL;
  }

  /* Half-complex result: y[0] = X_0; X_k = y[2k-1] + i y[2k] for
   * 1 <= k <= (n-1)/2; for even n, the real X_{n/2} = y[n-1]. Unpacked in
   * place into y[k] (bin k reads indices >= 2k - 1 >= k, never a slot
   * already written). */
  const double two_over = 2.0 / window_sum(window, n);
  const size_t half = n / 2;
  y[0] = 0;
  for (size_t k = 1; 2 * k < n; ++k) y[k] = two_over * hypot(y[2 * k - 1], y[2 * k]);
  if (n % 2 == 0) y[half] = 0.5 * two_over * fabs(y[n - 1]); /* Nyquist: no factor 2 */
  for (size_t k = 1; k <= half; ++k) {
    y[k] = ldexp(y[k], r.exponent);
    if (!isfinite(y[k])) { /* only for samples within a factor 4 of DBL_MAX */
      free(y);
      return RSFD_ENONFINITE;
    }
  }
  memcpy(amp, y, (half + 1) * sizeof *amp);
  free(y);
  return RSFD_OK;
}

double rsfd_spectrum_bin_frequency(size_t k, size_t n, double dt) {
  if (n == 0 || !(dt > 0) || !isfinite(dt)) return NAN;
  return RSFD_TWO_PI * (double)k / ((double)n * dt);
}

/* What the phase step theta = w dt is, in bins q = theta n / (2 pi).
 *
 * Within SNAP ulps of an integer k, w is taken as the bin frequency k exactly
 * and the phases are reduced exactly (k j mod n): a bin frequency computed in
 * floating point (rsfd_spectrum_bin_frequency, or order * speed for a record
 * of whole revolutions) carries a relative error of a few ulps, which would
 * otherwise become a phase drift of ~2 pi k ulps over the record and, for
 * anything but a pure line, a first-order error of that size (up to ~1e-11
 * at the top of a 51200-sample spectrum). Bins k = 0 (mod n) are the mean,
 * removed: zero. The bin k = n/2 of an even n, and w dt = pi (mod 2 pi) of an
 * odd n, is the Nyquist cosine (-1)^j, whose amplitude has no factor 2. A
 * shift of SNAP ulps is far below what any record can resolve. */
#define SNAP 32

typedef enum phase_kind { PHASE_GENERAL, PHASE_BIN, PHASE_ZERO, PHASE_NYQUIST } phase_kind;

typedef struct phase_plan {
  phase_kind kind;
  uint64_t bin;      /* PHASE_BIN: 0 < bin < n, bin != n/2 */
  double hi, lo;     /* PHASE_GENERAL: theta = hi + lo exactly (w dt) */
} phase_plan;

static phase_plan plan_phase(double w, double dt, size_t n) {
  phase_plan p = {PHASE_GENERAL, 0, 0, 0};
  if (w == 0) {
    p.kind = PHASE_ZERO;
    return p;
  }
  p.hi = w * dt;
  p.lo = fma(w, dt, -p.hi);
  const double nd = (double)n;
  const double q = p.hi * (nd / RSFD_TWO_PI);
  if (!(q < 0x1p52)) return p; /* no integer resolution left: no snapping */
  const double tol = SNAP * DBL_EPSILON * (q > 1 ? q : 1);
  const double kq = floor(q + 0.5);
  if (fabs(q - kq) <= tol && n <= UINT32_MAX) { /* k j < 2^64 below */
    uint64_t k = (uint64_t)kq % (uint64_t)n;
    p.kind = k == 0 ? PHASE_ZERO : 2 * k == (uint64_t)n ? PHASE_NYQUIST : PHASE_BIN;
    p.bin = k;
    return p;
  }
  if (fabs(fmod(q, nd) - 0.5 * nd) <= tol) p.kind = PHASE_NYQUIST; /* odd n */
  return p;
}

/* cos and sin of the phase at sample j0. */
static void seed_phase(const phase_plan *p, size_t n, size_t j0, double *c, double *s) {
  switch (p->kind) {
  case PHASE_NYQUIST:
    *c = j0 % 2 ? -1.0 : 1.0;
    *s = 0;
    break;
  case PHASE_BIN: {
    uint64_t m = (p->bin * (uint64_t)j0) % (uint64_t)n;
    double a = RSFD_TWO_PI * (double)m / (double)n;
    *c = cos(a);
    *s = sin(a);
    break;
  }
  default: { /* (hi + lo) j0 = a + b, a = RN(hi j0), b tiny */
    double jd = (double)j0, a = p->hi * jd;
    double b = fma(p->hi, jd, -a) + p->lo * jd;
    double ca = cos(a), sa = sin(a);
    *c = ca - b * sa;
    *s = sa + b * ca;
    break;
  }
  }
}

/* c = (2 / sum w) sum_j w_j (x_j - mean) e^(-i w j dt), no factor 2 at the
 * Nyquist frequency; written only on success. O(n), no allocation. */
static int direct_sum(const double *x, size_t n, double dt, double w, rsfd_window window,
                      double c[2]) {
  if (!x || !c || n < 2 || !window_ok(window)) return RSFD_EINVAL;
  if (!(dt > 0) || !isfinite(dt) || !(w >= 0) || !isfinite(w)) return RSFD_EINVAL;
  if (!isfinite(w * dt)) return RSFD_EINVAL;
  record_scan r;
  int rc = scan_record(x, n, &r);
  if (rc != RSFD_OK) return rc;

  const phase_plan pp = plan_phase(w, dt, n);
  if (pp.kind == PHASE_ZERO) {
    c[0] = 0;
    c[1] = 0;
    return RSFD_OK;
  }
  /* The rotation by one sample; at the Nyquist frequency exactly -1 (and the
   * seeds exactly +-1, 0), so that the sum is the exact alternating sum. */
  double ct, st;
  if (pp.kind == PHASE_NYQUIST) {
    ct = -1;
    st = 0;
  } else if (pp.kind == PHASE_BIN) {
    double a = RSFD_TWO_PI * (double)pp.bin / (double)n;
    ct = cos(a);
    st = sin(a);
  } else {
    ct = cos(pp.hi) - pp.lo * sin(pp.hi);
    st = sin(pp.hi) + pp.lo * cos(pp.hi);
  }
  const int hann = window == RSFD_WINDOW_HANN;
  const double hstep = RSFD_TWO_PI / (double)n;
  const double hct = cos(hstep), hst = sin(hstep);

  double re = 0, re_c = 0, im = 0, im_c = 0;
  for (size_t j0 = 0; j0 < n; j0 += BLOCK) {
    const size_t j1 = n - j0 > BLOCK ? j0 + BLOCK : n;
    double cs, sn;
    seed_phase(&pp, n, j0, &cs, &sn);
    double hc = 1, hs = 0;
    if (hann) {
      double a = RSFD_TWO_PI * (double)j0 / (double)n;
      hc = cos(a);
      hs = sin(a);
    }
    double bre = 0, bim = 0;
    for (size_t j = j0; j < j1; ++j) {
      double v = x[j] * r.scale - r.mean;
      if (hann) {
        v *= 0.5 - 0.5 * hc;
        double t = hc * hct - hs * hst;
        hs = hs * hct + hc * hst;
        hc = t;
      }
      bre += v * cs;
      bim += v * sn;
      double t = cs * ct - sn * st;
      sn = sn * ct + cs * st;
      cs = t;
    }
    kahan_add(&re, &re_c, bre);
    kahan_add(&im, &im_c, bim);
  }
  const double f = (pp.kind == PHASE_NYQUIST ? 1.0 : 2.0) / window_sum(window, n);
  /* sum v e^(-i theta j) = sum v cos - i sum v sin */
  double c0 = ldexp(f * (re + re_c), r.exponent);
  double c1 = ldexp(-f * (im + im_c), r.exponent);
  if (!isfinite(c0) || !isfinite(c1) || !isfinite(hypot(c0, c1)))
    return RSFD_ENONFINITE; /* only for samples within a factor 4 of DBL_MAX */
  c[0] = c0;
  c[1] = c1 == 0 ? 0.0 : c1; /* no -0 from the exact Nyquist sum */
  return RSFD_OK;
}

int rsfd_spectrum_phasor_at(const double *x, size_t n, double dt, double w,
                            rsfd_window window, double c[2]) {
  return direct_sum(x, n, dt, w, window, c);
}

int rsfd_spectrum_amplitude_at(const double *x, size_t n, double dt, double w,
                               rsfd_window window, double *amplitude) {
  if (!amplitude) return RSFD_EINVAL;
  double c[2];
  int rc = direct_sum(x, n, dt, w, window, c);
  if (rc == RSFD_OK) *amplitude = hypot(c[0], c[1]);
  return rc;
}
