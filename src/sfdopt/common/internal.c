#include "internal.h"

#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rotorsfd/sfdopt/status.h"
#include "shared/bounds_phrase.h"

void sfdopt_errmsg_set(char msg[SFDOPT_ERRMSG_LEN], const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, SFDOPT_ERRMSG_LEN, fmt, ap);
  va_end(ap);
}

const sfdopt_param_spec *sfdopt_param_find(const sfdopt_param_spec *tab, size_t n, int id) {
  for (size_t i = 0; i < n; ++i)
    if (tab[i].id == id) return &tab[i];
  return NULL;
}

int sfdopt_param_bounds(const sfdopt_param_spec *tab, size_t n, int id, double *lo, double *hi) {
  const sfdopt_param_spec *s = sfdopt_param_find(tab, n, id);
  if (!s) return SFDOPT_EINVAL;
  if (lo) *lo = s->lo;
  if (hi) *hi = s->hi;
  return SFDOPT_OK;
}

int sfdopt_param_check(const sfdopt_param_spec *tab, size_t n, int id, double value,
                       const char *func, char msg[SFDOPT_ERRMSG_LEN]) {
  const sfdopt_param_spec *s = sfdopt_param_find(tab, n, id);
  if (!s) {
    sfdopt_errmsg_set(msg, "%s: unknown parameter id %d", func, id);
    return SFDOPT_EINVAL;
  }
  if (isnan(value)) {
    sfdopt_errmsg_set(msg, "%s: %s (%s) is NaN", func, s->name, s->what);
    return SFDOPT_EINVAL;
  }
  if (!(value >= s->lo && value <= s->hi)) {
    char why[64];
    shared_bounds_phrase(why, sizeof why, value, s->lo, s->hi);
    sfdopt_errmsg_set(msg, "%s: %s (%s) = %g%s", func, s->name, s->what, value, why);
    return SFDOPT_EINVAL;
  }
  if (s->integer && value != floor(value)) {
    sfdopt_errmsg_set(msg, "%s: %s (%s) = %g is not an integer", func, s->name, s->what,
                      value);
    return SFDOPT_EINVAL;
  }
  return SFDOPT_OK;
}

static uint64_t splitmix64(uint64_t *x) {
  uint64_t z = (*x += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

void sfdopt_rng_seed(sfdopt_rng *r, uint64_t seed) {
  uint64_t x = seed;
  for (int i = 0; i < 4; ++i) r->s[i] = splitmix64(&x);
}

void sfdopt_rng_substream(sfdopt_rng *r, uint64_t seed, uint64_t k) {
  /* Mix k through splitmix64 first so neighbouring k give unrelated states. */
  uint64_t x = k ^ 0xD1B54A32D192ED03ULL;
  uint64_t mixed = splitmix64(&x) ^ seed;
  sfdopt_rng_seed(r, mixed);
}

static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

uint64_t sfdopt_rng_next(sfdopt_rng *r) {
  uint64_t *s = r->s;
  const uint64_t result = rotl(s[1] * 5, 7) * 9;
  const uint64_t t = s[1] << 17;
  s[2] ^= s[0];
  s[3] ^= s[1];
  s[1] ^= s[2];
  s[0] ^= s[3];
  s[2] ^= t;
  s[3] = rotl(s[3], 45);
  return result;
}

double sfdopt_rng_uniform(sfdopt_rng *r) {
  return (double)(sfdopt_rng_next(r) >> 11) * 0x1.0p-53;
}

uint64_t sfdopt_rng_below(sfdopt_rng *r, uint64_t n) {
  /* Rejection below t = 2^64 mod n, so that [t, 2^64) holds a whole number
   * of copies of [0, n) (as OpenBSD's arc4random_uniform). */
  if (n <= 1) return 0;
  uint64_t t = (0 - n) % n;
  for (;;) {
    uint64_t x = sfdopt_rng_next(r);
    if (x >= t) return x % n;
  }
}

double sfdopt_rng_normal(sfdopt_rng *r) {
  for (;;) {
    double u = 2.0 * sfdopt_rng_uniform(r) - 1.0;
    double v = 2.0 * sfdopt_rng_uniform(r) - 1.0;
    double s = u * u + v * v;
    if (s > 0.0 && s < 1.0) return u * sqrt(-2.0 * log(s) / s);
  }
}

void sfdopt_rng_shuffle(sfdopt_rng *r, size_t *p, size_t n) {
  for (size_t i = n; i > 1; --i) {
    size_t j = (size_t)sfdopt_rng_below(r, (uint64_t)i);
    size_t t = p[i - 1];
    p[i - 1] = p[j];
    p[j] = t;
  }
}

void sfdopt_rng_lhs(sfdopt_rng *r, size_t n, size_t d, size_t *perm, double *u) {
  for (size_t k = 0; k < d; ++k) {
    for (size_t i = 0; i < n; ++i) perm[i] = i;
    sfdopt_rng_shuffle(r, perm, n);
    for (size_t i = 0; i < n; ++i)
      u[i * d + k] = ((double)perm[i] + sfdopt_rng_uniform(r)) / (double)n;
  }
}

void *sfdopt_memdup(const void *p, size_t n) {
  if (n == 0) return NULL;
  void *d = malloc(n);
  if (d) memcpy(d, p, n);
  return d;
}

int sfdopt_mul_ok(size_t a, size_t b, size_t *out) {
  if (a != 0 && b > SIZE_MAX / a) return 0;
  *out = a * b;
  return 1;
}

size_t sfdopt_bytes(size_t a, size_t b, size_t elem) {
  size_t ab, bytes;
  if (!sfdopt_mul_ok(a, b, &ab) || !sfdopt_mul_ok(ab, elem, &bytes)) return 0;
  return bytes;
}

size_t sfdopt_first_nonfinite(const double *v, size_t n) {
  size_t i = 0;
  while (i < n && isfinite(v[i])) ++i;
  return i;
}
