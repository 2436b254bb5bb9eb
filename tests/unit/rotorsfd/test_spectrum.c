/* Amplitude spectra (FFT and direct Fourier sums) against closed forms: exact
 * bins, the Nyquist rule, the Hann window's three-line spectrum, the Dirichlet
 * kernel off the bins, phasor phases, FFT = direct sum at every bin, and every
 * error path. The worst errors measured are printed. */
#include <complex.h>
#include <float.h>
#include <stdint.h>
#include <stdlib.h>

#include "rotorsfd/spectrum.h"
#include "rotorsfd/status.h"
#include "test_util.h"

#define TOL 1e-12
#define DT 1e-4 /* s; any positive value */
#define TEST_PI_L 3.141592653589793238462643383279502884L

typedef struct line {
  size_t k; /* bin */
  double a, p;
} line;

/* mean + sum a cos(2 pi k j / n + p), the phase reduced exactly (k j mod n). */
static double *bin_record(size_t n, double mean, const line *l, int nl) {
  double *x = malloc(n * sizeof *x);
  assert_non_null(x);
  for (size_t j = 0; j < n; ++j) {
    double v = mean;
    for (int i = 0; i < nl; ++i) {
      uint64_t m = ((uint64_t)l[i].k * (uint64_t)j) % (uint64_t)n;
      v += l[i].a * cos(2 * TEST_PI * (double)m / (double)n + l[i].p);
    }
    x[j] = v;
  }
  return x;
}

static double wbin(size_t k, size_t n) { return rsfd_spectrum_bin_frequency(k, n, DT); }

/* The FFT's tolerance. GSL's generic pass for a prime factor p > 5 (any
 * factor but 2, 3, 4, 5) builds its twiddle factors by repeated complex
 * multiplication, an error growing like p^2 eps (measured on noise records,
 * relative to the largest line: 7e-16 for p = 13, 4e-14 for 127, 1.2e-11 for
 * 997, 1.4e-10 for 4001; docs/spectrum.md). */
static double fft_tol(size_t n) {
  size_t p = 1, m = n; /* p: the largest prime factor of n */
  for (size_t f = 2; f * f <= m; ++f) {
    while (m % f == 0) {
      p = f;
      m /= f;
    }
  }
  if (m > p) p = m;
  double t = 0.25 * (double)p * (double)p * DBL_EPSILON;
  return t > TOL ? t : TOL;
}

/* |got - want| / scale, keeping the worst. */
static void track(double *worst, double got, double want, double scale) {
  double e = fabs(got - want) / scale;
  if (e > *worst) *worst = e;
}

static double amp_at(const double *x, size_t n, double w, rsfd_window win) {
  double a = -1;
  assert_int_equal(rsfd_spectrum_amplitude_at(x, n, DT, w, win, &a), RSFD_OK);
  return a;
}

/* The expected spectrum of a sum of well separated bin lines: A at k and, for
 * Hann, A/2 at k +- 1; 0 elsewhere. */
static double expected_amp(const line *l, int nl, size_t k, rsfd_window win) {
  for (int i = 0; i < nl; ++i) {
    if (k == l[i].k) return l[i].a;
    if (win == RSFD_WINDOW_HANN && (k + 1 == l[i].k || k == l[i].k + 1)) return 0.5 * l[i].a;
  }
  return 0;
}

/* A sum of cosines on exact bins (plus a mean) is recovered by all three
 * functions, both windows, for the default length, an odd and a prime one. */
static void lines_on_bins(void **state) {
  (void)state;
  static const struct {
    size_t n;
    line l[3];
  } cases[] = {
      {51200, {{200, 1e-5, 0.3}, {600, 3e-6, -2.0}, {1400, 5e-7, 2.9}}},
      {1001, {{7, 1e-5, 0.3}, {100, 3e-6, -2.0}, {333, 5e-7, 2.9}}},
      {997, {{5, 1e-5, 0.3}, {101, 3e-6, -2.0}, {400, 5e-7, 2.9}}},
  };
  for (size_t c = 0; c < sizeof cases / sizeof cases[0]; ++c) {
    const size_t n = cases[c].n;
    const line *l = cases[c].l;
    double *x = bin_record(n, 2e-5, l, 3);
    double *amp = malloc((n / 2 + 1) * sizeof *amp);
    assert_non_null(amp);
    for (int win = 0; win < 2; ++win) {
      double e_fft = 0, e_off = 0, e_at = 0, e_ph = 0;
      assert_int_equal(rsfd_spectrum_amplitudes(x, n, (rsfd_window)win, amp), RSFD_OK);
      assert_true(amp[0] == 0);
      for (size_t k = 1; k <= n / 2; ++k) {
        double want = expected_amp(l, 3, k, (rsfd_window)win);
        if (want > 0) {
          track(&e_fft, amp[k], want, want);
          track(&e_at, amp_at(x, n, wbin(k, n), (rsfd_window)win), want, want);
        } else {
          track(&e_off, amp[k], 0, l[0].a);
        }
      }
      for (int i = 0; i < 3; ++i) {
        double ph[2];
        assert_int_equal(
            rsfd_spectrum_phasor_at(x, n, DT, wbin(l[i].k, n), (rsfd_window)win, ph), RSFD_OK);
        track(&e_ph, ph[0], l[i].a * cos(l[i].p), l[i].a);
        track(&e_ph, ph[1], l[i].a * sin(l[i].p), l[i].a);
        if (win == RSFD_WINDOW_HANN) { /* the neighbour reads -A/2 e^(ip) */
          assert_int_equal(
              rsfd_spectrum_phasor_at(x, n, DT, wbin(l[i].k + 1, n), (rsfd_window)win, ph),
              RSFD_OK);
          track(&e_ph, ph[0], -0.5 * l[i].a * cos(l[i].p), l[i].a);
          track(&e_ph, ph[1], -0.5 * l[i].a * sin(l[i].p), l[i].a);
        }
      }
      print_message("n = %zu %s: FFT rel %.2g, other bins %.2g (of A), amplitude_at rel %.2g, "
                    "phasor %.2g (of A)\n",
                    n, win ? "Hann" : "rect", e_fft, e_off, e_at, e_ph);
      assert_true(e_fft <= fft_tol(n) && e_off <= fft_tol(n));
      assert_true(e_at <= TOL && e_ph <= TOL);
    }
    free(amp);
    free(x);
  }
}

/* The mean is removed: a constant record has no spectrum; w = 0 reads 0 even
 * under Hann; a mean leaks nothing into the Hann spectrum's bin 1 (it would
 * read the mean itself) and a large mean costs little accuracy. */
static void mean_removed(void **state) {
  (void)state;
  const size_t n = 1000;
  double *x = bin_record(n, 0.25, NULL, 0);
  double *amp = malloc((n / 2 + 1) * sizeof *amp);
  assert_non_null(amp);
  for (int win = 0; win < 2; ++win) {
    assert_int_equal(rsfd_spectrum_amplitudes(x, n, (rsfd_window)win, amp), RSFD_OK);
    for (size_t k = 0; k <= n / 2; ++k) assert_true(amp[k] == 0);
    assert_true(amp_at(x, n, 0, (rsfd_window)win) == 0);
    assert_true(amp_at(x, n, wbin(3, n), (rsfd_window)win) == 0);
    assert_true(amp_at(x, n, 0.37 * wbin(1, n), (rsfd_window)win) == 0);
  }
  free(x);

  const line l = {10, 1e-3, 0.7};
  x = bin_record(n, 2.0, &l, 1);
  double ph[2] = {5, 5};
  assert_int_equal(rsfd_spectrum_phasor_at(x, n, DT, 0, RSFD_WINDOW_HANN, ph), RSFD_OK);
  assert_true(ph[0] == 0 && ph[1] == 0);
  assert_true(amp_at(x, n, 0, RSFD_WINDOW_HANN) == 0);
  assert_int_equal(rsfd_spectrum_amplitudes(x, n, RSFD_WINDOW_HANN, amp), RSFD_OK);
  assert_true(amp[0] == 0);
  assert_true(amp[1] <= TOL * l.a);
  assert_true(amp_at(x, n, wbin(1, n), RSFD_WINDOW_HANN) <= TOL * l.a);
  assert_close(amp[10], l.a, TOL, 0);
  free(x);

  /* mean 1000 times the amplitude: the samples themselves carry 1e-13 of A */
  x = bin_record(n, 1e3 * l.a, &l, 1);
  assert_int_equal(rsfd_spectrum_amplitudes(x, n, RSFD_WINDOW_RECTANGULAR, amp), RSFD_OK);
  assert_close(amp[10], l.a, 1e-11, 0);
  assert_close(amp_at(x, n, wbin(10, n), RSFD_WINDOW_HANN), l.a, 1e-11, 0);
  free(x);
  free(amp);
}

/* Even n: the Nyquist bin is the real cosine (-1)^j, amplitude |A cos p| with
 * no factor 2, by FFT and by the direct sum; its phasor is real. Under Hann it
 * keeps A |cos p| and, folding, gives its neighbour A |cos p| too. Odd n has no
 * Nyquist bin: the last bin keeps its factor 2. n = 2 by hand. */
static void nyquist_bin(void **state) {
  (void)state;
  const size_t n = 1024;
  const line l[2] = {{512, 2e-5, 0.6}, {100, 1e-5, -1.0}};
  const double an = l[0].a * cos(l[0].p);
  double *x = bin_record(n, 3e-6, l, 2);
  double *amp = malloc((n / 2 + 1) * sizeof *amp);
  assert_non_null(amp);
  assert_int_equal(rsfd_spectrum_amplitudes(x, n, RSFD_WINDOW_RECTANGULAR, amp), RSFD_OK);
  assert_close(amp[512], an, TOL, 0);
  assert_close(amp[100], l[1].a, TOL, 0);
  assert_true(amp[511] <= TOL * an && amp[101] <= TOL * an);
  assert_close(amp_at(x, n, wbin(512, n), RSFD_WINDOW_RECTANGULAR), an, TOL, 0);
  assert_close(amp_at(x, n, TEST_PI / DT, RSFD_WINDOW_RECTANGULAR), an, TOL, 0);
  double ph[2];
  assert_int_equal(
      rsfd_spectrum_phasor_at(x, n, DT, wbin(512, n), RSFD_WINDOW_RECTANGULAR, ph), RSFD_OK);
  assert_close(ph[0], an, TOL, 0);
  assert_true(ph[1] == 0);
  /* aliases: w dt = 3 pi is the same Nyquist line, w dt = 2 pi the mean */
  assert_close(amp_at(x, n, 3 * wbin(512, n), RSFD_WINDOW_RECTANGULAR), an, TOL, 0);
  assert_true(amp_at(x, n, 2 * wbin(512, n), RSFD_WINDOW_RECTANGULAR) == 0);

  assert_int_equal(rsfd_spectrum_amplitudes(x, n, RSFD_WINDOW_HANN, amp), RSFD_OK);
  assert_close(amp[512], an, TOL, 0);
  assert_close(amp[511], an, TOL, 0);
  assert_true(amp[510] <= TOL * an);
  assert_close(amp_at(x, n, wbin(512, n), RSFD_WINDOW_HANN), an, TOL, 0);
  free(amp);
  free(x);

  /* odd n: bin 500 of 1001 is an ordinary bin */
  const line lo = {500, 1e-5, 0.6};
  x = bin_record(1001, 0, &lo, 1);
  amp = malloc(501 * sizeof *amp);
  assert_non_null(amp);
  assert_int_equal(rsfd_spectrum_amplitudes(x, 1001, RSFD_WINDOW_RECTANGULAR, amp), RSFD_OK);
  assert_close(amp[500], lo.a, TOL, 0);
  assert_close(amp_at(x, 1001, wbin(500, 1001), RSFD_WINDOW_RECTANGULAR), lo.a, TOL, 0);
  free(amp);
  free(x);

  /* odd n at w dt = pi (not a bin): A (-1)^j has the mean A / n, and the
   * rest reads A (n - 1/n) / n = A (1 - 1/n^2) with no factor 2 */
  x = malloc(1001 * sizeof *x);
  assert_non_null(x);
  for (size_t j = 0; j < 1001; ++j) x[j] = j % 2 ? -3e-5 : 3e-5;
  assert_close(amp_at(x, 1001, TEST_PI / DT, RSFD_WINDOW_RECTANGULAR),
               3e-5 * (1 - 1 / (1001.0 * 1001.0)), TOL, 0);
  assert_int_equal(
      rsfd_spectrum_phasor_at(x, 1001, DT, 3 * TEST_PI / DT, RSFD_WINDOW_RECTANGULAR, ph),
      RSFD_OK);
  assert_close(ph[0], 3e-5 * (1 - 1 / (1001.0 * 1001.0)), TOL, 0);
  assert_true(ph[1] == 0);
  free(x);

  /* n = 2: y = +-(a - b)/2, X_1 = a - b (rect), (a - b)/2 with w = {0, 1} */
  const double x2[2] = {0.75, -0.5};
  double a2[2] = {7, 7};
  for (int win = 0; win < 2; ++win) {
    assert_int_equal(rsfd_spectrum_amplitudes(x2, 2, (rsfd_window)win, a2), RSFD_OK);
    assert_true(a2[0] == 0);
    assert_close(a2[1], 0.625, TOL, 0);
    assert_close(amp_at(x2, 2, wbin(1, 2), (rsfd_window)win), 0.625, TOL, 0);
  }
}

/* The Hann window's known spectrum: a bin-centred line keeps A at its bin,
 * exactly A/2 in its two neighbours and nothing elsewhere; the rectangular
 * window shows only the line. */
static void hann_leakage(void **state) {
  (void)state;
  const size_t n = 51200, k = 200;
  const line l = {k, 1e-5, 0.4};
  double *x = bin_record(n, 1e-6, &l, 1);
  double *amp = malloc((n / 2 + 1) * sizeof *amp);
  assert_non_null(amp);
  assert_int_equal(rsfd_spectrum_amplitudes(x, n, RSFD_WINDOW_HANN, amp), RSFD_OK);
  assert_close(amp[k], l.a, TOL, 0);
  assert_close(amp[k - 1], 0.5 * l.a, TOL, 0);
  assert_close(amp[k + 1], 0.5 * l.a, TOL, 0);
  double off = 0;
  for (size_t i = 0; i <= n / 2; ++i)
    if (i + 1 < k || i > k + 1) off = fmax(off, amp[i]);
  assert_true(off <= TOL * l.a);
  assert_close(amp_at(x, n, wbin(k - 1, n), RSFD_WINDOW_HANN), 0.5 * l.a, TOL, 0);
  assert_close(amp_at(x, n, wbin(k + 1, n), RSFD_WINDOW_HANN), 0.5 * l.a, TOL, 0);
  assert_true(amp_at(x, n, wbin(k + 2, n), RSFD_WINDOW_HANN) <= TOL * l.a);
  assert_int_equal(rsfd_spectrum_amplitudes(x, n, RSFD_WINDOW_RECTANGULAR, amp), RSFD_OK);
  assert_true(amp[k - 1] <= TOL * l.a && amp[k + 1] <= TOL * l.a);
  print_message("Hann leakage n = %zu: worst other bin %.2g of A\n", n, off / l.a);
  free(amp);
  free(x);
}

/* sum_{j<N} e^(i a j), in long double: the reference must not share the
 * rounding of the double-precision sums it checks. */
static long double complex dirichlet(long double a, size_t n) {
  long double s = sinl(0.5L * a);
  if (s == 0) return (long double)n;
  return cexpl(I * 0.5L * a * (long double)(n - 1)) * (sinl(0.5L * (long double)n * a) / s);
}

/* sum_j (x_j - mean x) e^(-i theta j) for x_j = m + A cos(theta0 j + p) */
static long double complex rect_sum(long double theta, long double theta0, double a, double p,
                                    size_t n) {
  long double complex ep = cexpl(I * (long double)p), em = cexpl(-I * (long double)p);
  long double complex direct = 0.5L * a * (ep * dirichlet(theta0 - theta, n) +
                                           em * dirichlet(-theta0 - theta, n));
  long double complex mean =
      0.5L * a / (long double)n * (ep * dirichlet(theta0, n) + em * dirichlet(-theta0, n));
  return direct - mean * dirichlet(-theta, n);
}

/* Off the bins: the direct sum against the closed-form Dirichlet kernel (and,
 * for Hann = 1/2 - e^(i h j)/4 - e^(-i h j)/4, three shifted kernels), mean
 * removal included. */
static void dirichlet_off_bin(void **state) {
  (void)state;
  static const struct {
    size_t n;
    double q; /* the line's frequency in bins */
  } cases[] = {{51200, 200.37}, {997, 10.37}, {1001, 3.5}};
  const double offs[] = {0, -0.37, 3.13, 0.5, -1.9, 47.21};
  double worst_a = 0, worst_c = 0, worst_deep = 0;
  for (size_t c = 0; c < sizeof cases / sizeof cases[0]; ++c) {
    const size_t n = cases[c].n;
    const double a = 1e-5, p = 1.1, m = 4e-6;
    const double theta0 = cases[c].q * (2 * TEST_PI / (double)n);
    double *x = malloc(n * sizeof *x);
    assert_non_null(x);
    /* the samples rounded once (a double phase theta0 j would carry up to
     * 1e-13 rad of rounding, visible off the peak) */
    for (size_t j = 0; j < n; ++j)
      x[j] = (double)(m + a * cosl((long double)theta0 * (long double)j + p));
    const long double h = 2 * TEST_PI_L / (long double)n;
    for (size_t o = 0; o < sizeof offs / sizeof offs[0]; ++o) {
      const double w = (cases[c].q + offs[o]) * (2 * TEST_PI / ((double)n * DT));
      /* the library's phase step: w dt, exactly (fma), except that w within
       * a few ulps of a bin is taken as the bin (200.37 - 0.37, 3.5 + 0.5) */
      const double q = cases[c].q + offs[o];
      const long double theta = fabs(q - floor(q + 0.5)) < 1e-9
                                    ? 2 * TEST_PI_L * floorl(q + 0.5) / (long double)n
                                    : (long double)w * (long double)DT;
      long double complex s[2];
      s[0] = rect_sum(theta, theta0, a, p, n);
      s[1] = 0.5L * s[0] - 0.25L * rect_sum(theta - h, theta0, a, p, n) -
             0.25L * rect_sum(theta + h, theta0, a, p, n);
      for (int win = 0; win < 2; ++win) {
        double complex want = (double complex)(2.0L * s[win] / (win ? 0.5L * n : (long double)n));
        double got = amp_at(x, n, w, (rsfd_window)win), ph[2];
        assert_int_equal(rsfd_spectrum_phasor_at(x, n, DT, w, (rsfd_window)win, ph), RSFD_OK);
        /* relative, floored at 1e-3 A: the far Hann sidelobe (47 bins off)
         * is only 2e-6 A, where rounding (1e-16 A) is a larger fraction */
        const double fl = fmax(cabs(want), 1e-3 * a);
        if (cabs(want) >= 1e-3 * a) {
          track(&worst_a, got, cabs(want), cabs(want));
          track(&worst_c, ph[0], creal(want), cabs(want));
          track(&worst_c, ph[1], cimag(want), cabs(want));
        } else {
          track(&worst_deep, got, cabs(want), a);
        }
        assert_close(got, cabs(want), TOL, 1e-3 * a);
        assert_close(ph[0], creal(want), TOL, fl);
        assert_close(ph[1], cimag(want), TOL, fl);
      }
    }
    free(x);
  }
  print_message("off-bin vs Dirichlet kernel: amplitude rel %.2g, phasor %.2g (of |c|); "
                "sidelobes below 1e-3 A: %.2g of A\n",
                worst_a, worst_c, worst_deep);
}

/* The phasor's convention: A cos(w t + p) gives A (cos p, sin p), so
 * atan2(c1, c0) = p; A sin(w t) gives (0, -A). */
static void phasor_phase(void **state) {
  (void)state;
  const size_t n = 4096, k = 50;
  for (int win = 0; win < 2; ++win) {
    for (double p = -3.1; p < 3.14; p += 0.35) {
      const line l = {k, 2.5e-5, p};
      double *x = bin_record(n, -1e-5, &l, 1);
      double c[2];
      assert_int_equal(rsfd_spectrum_phasor_at(x, n, DT, wbin(k, n), (rsfd_window)win, c),
                       RSFD_OK);
      assert_close(c[0], l.a * cos(p), TOL, l.a);
      assert_close(c[1], l.a * sin(p), TOL, l.a);
      assert_close(atan2(c[1], c[0]), p, TOL, 1);
      free(x);
    }
    const line s = {k, 2.5e-5, -0.5 * TEST_PI}; /* cos(x - pi/2) = sin x */
    double *x = bin_record(n, 0, &s, 1);
    double c[2];
    assert_int_equal(rsfd_spectrum_phasor_at(x, n, DT, wbin(k, n), (rsfd_window)win, c),
                     RSFD_OK);
    assert_close(c[0], 0, TOL, s.a);
    assert_close(c[1], -s.a, TOL, 0);
    free(x);
  }
}

/* A record with content in every bin: the FFT equals the direct sum at every
 * bin frequency (every 53rd and the last few for n = 51200), both windows,
 * the Nyquist bin included. */
static void fft_equals_direct_sum(void **state) {
  (void)state;
  const size_t ns[] = {4096, 1001, 997, 51200, 2, 3};
  double worst = 0;
  for (size_t c = 0; c < sizeof ns / sizeof ns[0]; ++c) {
    const size_t n = ns[c];
    double *x = malloc(n * sizeof *x);
    double *amp = malloc((n / 2 + 1) * sizeof *amp);
    assert_non_null(x);
    assert_non_null(amp);
    uint64_t r = 88172645463325252u;
    for (size_t j = 0; j < n; ++j) {
      r ^= r << 13, r ^= r >> 7, r ^= r << 17; /* xorshift64 */
      double u = (double)(r >> 11) / 9007199254740992.0 - 0.5;
      x[j] = 1e-5 * (0.3 + u + cos(0.0731 * (double)j + 0.2) + 0.5 * sin(1.9 * (double)j));
    }
    for (int win = 0; win < 2; ++win) {
      assert_int_equal(rsfd_spectrum_amplitudes(x, n, (rsfd_window)win, amp), RSFD_OK);
      double big = 0;
      for (size_t k = 1; k <= n / 2; ++k) big = fmax(big, amp[k]);
      for (size_t k = 1; k <= n / 2; ++k) {
        if (n > 5000 && k % 53 != 0 && k + 3 < n / 2) continue;
        double d = amp_at(x, n, wbin(k, n), (rsfd_window)win);
        /* relative to the largest line: an FFT's rounding is normwise */
        track(&worst, d, amp[k], big);
        assert_close(d, amp[k], fft_tol(n), big);
      }
    }
    print_message("FFT vs direct sum at every bin, n = %zu: worst %.2g of the largest line\n", n,
                  worst);
    worst = 0;
    free(amp);
    free(x);
  }
}

static void bin_frequency(void **state) {
  (void)state;
  assert_close(rsfd_spectrum_bin_frequency(200, 51200, 1e-4), 2 * TEST_PI * 200 / 5.12, 1e-15, 0);
  assert_close(rsfd_spectrum_bin_frequency(3, 7, 0.5), 2 * TEST_PI * 3 / 3.5, 1e-15, 0);
  assert_true(rsfd_spectrum_bin_frequency(0, 10, 1) == 0);
  assert_true(isnan(rsfd_spectrum_bin_frequency(1, 0, 1)));
  assert_true(isnan(rsfd_spectrum_bin_frequency(1, 10, 0)));
  assert_true(isnan(rsfd_spectrum_bin_frequency(1, 10, -1e-3)));
  assert_true(isnan(rsfd_spectrum_bin_frequency(1, 10, NAN)));
  assert_true(isnan(rsfd_spectrum_bin_frequency(1, 10, INFINITY)));
}

/* Every error path returns its status and leaves the output untouched. */
static void errors_leave_output(void **state) {
  (void)state;
  double x[8] = {1, 2, 3, 4, 5, 6, 7, 8};
  double amp[5] = {9, 9, 9, 9, 9};
  const rsfd_window bad_hi = (rsfd_window)2, bad_lo = (rsfd_window)-1;
#define AMP_UNTOUCHED() \
  for (int i_ = 0; i_ < 5; ++i_) assert_true(amp[i_] == 9)
  assert_int_equal(rsfd_spectrum_amplitudes(NULL, 8, RSFD_WINDOW_HANN, amp), RSFD_EINVAL);
  assert_int_equal(rsfd_spectrum_amplitudes(x, 8, RSFD_WINDOW_HANN, NULL), RSFD_EINVAL);
  assert_int_equal(rsfd_spectrum_amplitudes(x, 0, RSFD_WINDOW_HANN, amp), RSFD_EINVAL);
  assert_int_equal(rsfd_spectrum_amplitudes(x, 1, RSFD_WINDOW_RECTANGULAR, amp), RSFD_EINVAL);
  assert_int_equal(rsfd_spectrum_amplitudes(x, 8, bad_hi, amp), RSFD_EINVAL);
  assert_int_equal(rsfd_spectrum_amplitudes(x, 8, bad_lo, amp), RSFD_EINVAL);
  /* a length no buffer can have: refused before x is read or GSL is called */
  assert_int_equal(rsfd_spectrum_amplitudes(x, SIZE_MAX / 4, RSFD_WINDOW_HANN, amp),
                   RSFD_ENOMEM);
  AMP_UNTOUCHED();
  const double bad[3] = {NAN, INFINITY, -INFINITY};
  for (int b = 0; b < 3; ++b) {
    x[5] = bad[b];
    assert_int_equal(rsfd_spectrum_amplitudes(x, 8, RSFD_WINDOW_HANN, amp), RSFD_ENONFINITE);
    AMP_UNTOUCHED();
  }
  /* overflow of the result only (samples near DBL_MAX) */
  double huge[4] = {DBL_MAX, DBL_MAX, -DBL_MAX, -DBL_MAX}; /* bin 1: sqrt 2 DBL_MAX */
  assert_int_equal(rsfd_spectrum_amplitudes(huge, 4, RSFD_WINDOW_RECTANGULAR, amp),
                   RSFD_ENONFINITE);
  AMP_UNTOUCHED();
  x[5] = 6;

  const double w = rsfd_spectrum_bin_frequency(1, 8, 0.1);
  double a = 9, c[2] = {9, 9};
  const struct {
    const double *x;
    size_t n;
    double dt, w;
    rsfd_window win;
    int status;
  } cases[] = {
      {NULL, 8, 0.1, 1, RSFD_WINDOW_HANN, RSFD_EINVAL},
      {x, 0, 0.1, 1, RSFD_WINDOW_HANN, RSFD_EINVAL},
      {x, 1, 0.1, 1, RSFD_WINDOW_HANN, RSFD_EINVAL},
      {x, 8, 0, 1, RSFD_WINDOW_HANN, RSFD_EINVAL},
      {x, 8, -0.1, 1, RSFD_WINDOW_HANN, RSFD_EINVAL},
      {x, 8, NAN, 1, RSFD_WINDOW_HANN, RSFD_EINVAL},
      {x, 8, INFINITY, 1, RSFD_WINDOW_HANN, RSFD_EINVAL},
      {x, 8, 0.1, -1, RSFD_WINDOW_HANN, RSFD_EINVAL},
      {x, 8, 0.1, -0.0 - DBL_MIN, RSFD_WINDOW_HANN, RSFD_EINVAL},
      {x, 8, 0.1, NAN, RSFD_WINDOW_HANN, RSFD_EINVAL},
      {x, 8, 0.1, INFINITY, RSFD_WINDOW_HANN, RSFD_EINVAL},
      {x, 8, 1e300, 1e300, RSFD_WINDOW_HANN, RSFD_EINVAL}, /* w dt overflows */
      {x, 8, 0.1, 1, bad_hi, RSFD_EINVAL},
      {x, 8, 0.1, 1, bad_lo, RSFD_EINVAL},
      {huge, 4, 0.1, rsfd_spectrum_bin_frequency(1, 4, 0.1), RSFD_WINDOW_RECTANGULAR,
       RSFD_ENONFINITE},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
    assert_int_equal(rsfd_spectrum_amplitude_at(cases[i].x, cases[i].n, cases[i].dt, cases[i].w,
                                                cases[i].win, &a),
                     cases[i].status);
    assert_int_equal(rsfd_spectrum_phasor_at(cases[i].x, cases[i].n, cases[i].dt, cases[i].w,
                                             cases[i].win, c),
                     cases[i].status);
    assert_true(a == 9 && c[0] == 9 && c[1] == 9);
  }
  assert_int_equal(rsfd_spectrum_amplitude_at(x, 8, 0.1, w, RSFD_WINDOW_HANN, NULL), RSFD_EINVAL);
  assert_int_equal(rsfd_spectrum_phasor_at(x, 8, 0.1, w, RSFD_WINDOW_HANN, NULL), RSFD_EINVAL);
  for (int b = 0; b < 3; ++b) {
    x[0] = bad[b];
    assert_int_equal(rsfd_spectrum_amplitude_at(x, 8, 0.1, w, RSFD_WINDOW_HANN, &a),
                     RSFD_ENONFINITE);
    assert_int_equal(rsfd_spectrum_phasor_at(x, 8, 0.1, w, RSFD_WINDOW_RECTANGULAR, c),
                     RSFD_ENONFINITE);
    /* also at w = 0, where the answer would be 0 regardless */
    assert_int_equal(rsfd_spectrum_amplitude_at(x, 8, 0.1, 0, RSFD_WINDOW_HANN, &a),
                     RSFD_ENONFINITE);
    assert_true(a == 9 && c[0] == 9 && c[1] == 9);
  }
  /* and the same record, repaired, is fine */
  x[0] = 1;
  assert_int_equal(rsfd_spectrum_amplitude_at(x, 8, 0.1, w, RSFD_WINDOW_HANN, &a), RSFD_OK);
  assert_true(a != 9);
  assert_int_equal(rsfd_spectrum_amplitudes(x, 8, RSFD_WINDOW_HANN, amp), RSFD_OK);
  assert_true(amp[0] == 0);
  assert_close(amp[1], a, TOL, 0);
#undef AMP_UNTOUCHED
}

/* Samples far from 1 in magnitude (tiny, huge, subnormal) scale exactly, and
 * a record whose sum would overflow (mean 1e307, 64 samples) still works. */
static void extreme_magnitudes(void **state) {
  (void)state;
  const size_t n = 64;
  const double scales[] = {1e-300, 1e300, 1e-310, 1.0};
  for (size_t s = 0; s < sizeof scales / sizeof scales[0]; ++s) {
    const line l = {5, scales[s], 0.2};
    double *x = bin_record(n, 0, &l, 1);
    double amp[33];
    assert_int_equal(rsfd_spectrum_amplitudes(x, n, RSFD_WINDOW_HANN, amp), RSFD_OK);
    double tol = scales[s] < DBL_MIN ? 1e-9 : TOL; /* subnormal samples: few digits */
    assert_close(amp[5], l.a, tol, 0);
    assert_close(amp_at(x, n, wbin(5, n), RSFD_WINDOW_RECTANGULAR), l.a, tol, 0);
    free(x);
  }
  const line l = {5, 5e306, -0.3};
  double *x = bin_record(n, 1e307, &l, 1);
  double amp[33];
  for (int win = 0; win < 2; ++win) {
    assert_int_equal(rsfd_spectrum_amplitudes(x, n, (rsfd_window)win, amp), RSFD_OK);
    assert_close(amp[5], l.a, TOL, 0);
    assert_close(amp_at(x, n, wbin(5, n), (rsfd_window)win), l.a, TOL, 0);
  }
  free(x);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(lines_on_bins),     cmocka_unit_test(mean_removed),
      cmocka_unit_test(nyquist_bin),       cmocka_unit_test(hann_leakage),
      cmocka_unit_test(dirichlet_off_bin), cmocka_unit_test(phasor_phase),
      cmocka_unit_test(fft_equals_direct_sum), cmocka_unit_test(bin_frequency),
      cmocka_unit_test(errors_leave_output), cmocka_unit_test(extreme_magnitudes),
  };
  return cmocka_run_group_tests_name("spectrum", tests, NULL, NULL);
}
