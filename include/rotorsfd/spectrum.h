/* rotorsfd — amplitude spectra of uniformly sampled records.
 *
 * Amplitudes are single-sided peak amplitudes of the record with its mean
 * removed: a record x_j = A cos(w t_j + p) + mean gives A at w when w falls on
 * a frequency bin (an integer number of periods in the record). With y_j =
 * x_j - mean, the rectangular window's amplitude at w is
 * 2 |sum_j y_j e^(-i w t_j)| / N; with the (periodic) Hann window
 * w_j = (1 - cos(2 pi j / N)) / 2 it is 2 |sum_j w_j y_j e^(-i w t_j)| / sum_j w_j,
 * sum_j w_j = N / 2 (coherent-gain corrected, so a bin-centred sinusoid keeps
 * its amplitude at its bin and shows exactly half of it in its two
 * neighbours). The Nyquist frequency (w dt = pi) carries no factor 2.
 *
 * Any record length N >= 2 works (GSL's mixed-radix real FFT; lengths with
 * only the factors 2, 3, 5 are fastest; a prime factor p > 5 costs O(N p)
 * time and, in rsfd_spectrum_amplitudes only, an error growing like p^2 eps,
 * about 1e-11 of the largest line for p = 997; see docs/spectrum.md).
 * Angular frequencies are in rad/s (the unit of the shaft speed); the bin k
 * of the full spectrum lies at k * 2 pi / (N dt). */
#ifndef ROTORSFD_SPECTRUM_H
#define ROTORSFD_SPECTRUM_H

#include <stddef.h>

#include "rotorsfd/export.h"

RSFD_EXTERN_C_BEGIN

typedef enum rsfd_window {
  RSFD_WINDOW_RECTANGULAR = 0,
  RSFD_WINDOW_HANN = 1
} rsfd_window;

/* The full single-sided amplitude spectrum: amp[k], k = 0 .. n/2 (n/2 + 1
 * values; amp[0] is 0, the mean being removed), by FFT. For even n the last
 * value, the Nyquist bin k = n/2, is a real cosine (-1)^j and carries no
 * factor 2: |X_{n/2}| / N (rectangular), |X_{n/2}| / sum_j w_j (Hann). amp is
 * written only on success. Returns RSFD_EINVAL for a NULL pointer, n < 2 or a
 * bad window, RSFD_ENONFINITE for a non-finite sample (or, for samples within
 * a factor 4 of DBL_MAX, an amplitude that overflows), RSFD_ENOMEM if the
 * copy of the record cannot be allocated. (An out-of-memory inside GSL's FFT
 * allocators reaches GSL's error handler first, which aborts by default; see
 * docs/spectrum.md.) */
RSFD_API int rsfd_spectrum_amplitudes(const double *x, size_t n, rsfd_window window,
                                      double *amp);

/* The angular frequency of bin k for n samples dt apart: 2 pi k / (n dt);
 * NaN for n == 0 or a dt that is not finite and > 0. */
RSFD_API double rsfd_spectrum_bin_frequency(size_t k, size_t n, double dt);

/* Amplitude at one angular frequency w (rad/s, >= 0, need not be a bin), by a
 * direct Fourier sum over the record (t_j = j dt), mean removed and windowed,
 * scaled like rsfd_spectrum_amplitudes: at a bin frequency it equals that
 * bin's value (a w within 32 ulps of a bin frequency, as computed ones are,
 * is evaluated at the bin exactly, its phases reduced exactly). At w dt = 0 (mod 2 pi, to within rounding) the result is 0
 * (the mean is removed); at w dt = pi (mod 2 pi, the Nyquist frequency, to
 * within rounding) there is no factor 2. O(n), allocates nothing;
 * *amplitude is written only on success. Returns RSFD_EINVAL for a NULL
 * pointer, n < 2, a bad window, dt not finite and > 0, w negative or not
 * finite, or w dt not finite; RSFD_ENONFINITE for a non-finite sample. */
RSFD_API int rsfd_spectrum_amplitude_at(const double *x, size_t n, double dt, double w,
                                        rsfd_window window, double *amplitude);

/* The complex amplitude at w: c[0] + i c[1] such that the component reads
 * c[0] cos(w t) - c[1] sin(w t) = Re((c[0] + i c[1]) e^(i w t)), t = j dt, for a
 * bin-centred w (so A cos(w t + p) gives A cos p, A sin p). Its modulus is
 * rsfd_spectrum_amplitude_at's value; same rules and status codes. */
RSFD_API int rsfd_spectrum_phasor_at(const double *x, size_t n, double dt, double w,
                                     rsfd_window window, double c[2]);

RSFD_EXTERN_C_END

#endif /* ROTORSFD_SPECTRUM_H */
