/* Internal to libsfdopt: error messages, parameter tables and the seeded
 * random-number generator shared by the algorithms. Nothing here is exported
 * (the library is built with hidden visibility). */
#ifndef SFDOPT_INTERNAL_H
#define SFDOPT_INTERNAL_H

#include <stddef.h>
#include <stdint.h>

#define SFDOPT_ERRMSG_LEN 256

/* printf-style message into msg (truncated to SFDOPT_ERRMSG_LEN). */
void sfdopt_errmsg_set(char msg[SFDOPT_ERRMSG_LEN], const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* One numeric option of a handle, zstd-style: set through a stable enum id. */
typedef struct sfdopt_param_spec {
  int id;            /* the public enum value */
  const char *name;  /* e.g. "SFDOPT_NSGA2_POPULATION" */
  const char *what;  /* e.g. "population size" */
  double lo, hi;     /* inclusive bounds */
  int integer;       /* 1: the value must be integral */
} sfdopt_param_spec;

/* The spec of id in tab[0..n), or NULL. */
const sfdopt_param_spec *sfdopt_param_find(const sfdopt_param_spec *tab, size_t n, int id);
/* lo/hi of id (either may be NULL); SFDOPT_EINVAL for an unknown id. */
int sfdopt_param_bounds(const sfdopt_param_spec *tab, size_t n, int id, double *lo, double *hi);
/* Check value for id; on failure write "func: NAME (what) = v is outside
 * [lo, hi]" (", must be > 0" / ", must be finite" / ", must be >= lo" where
 * a bound is the end of the double range; or NaN / not an integer / unknown
 * id) into msg, return SFDOPT_EINVAL. */
int sfdopt_param_check(const sfdopt_param_spec *tab, size_t n, int id, double value,
                       const char *func, char msg[SFDOPT_ERRMSG_LEN]);

/* xoshiro256** (Blackman & Vigna), seeded through splitmix64: fast, 2^256-1
 * period, and the same stream on every platform and thread count. */
typedef struct sfdopt_rng {
  uint64_t s[4];
} sfdopt_rng;

void sfdopt_rng_seed(sfdopt_rng *r, uint64_t seed);
uint64_t sfdopt_rng_next(sfdopt_rng *r);
/* Uniform in [0, 1), 53 random bits. */
double sfdopt_rng_uniform(sfdopt_rng *r);
/* Uniform integer in [0, n), unbiased (rejection); n >= 1. */
uint64_t sfdopt_rng_below(sfdopt_rng *r, uint64_t n);
/* Standard normal (polar Box–Muller, no cached second value, so the stream
 * depends only on the number of calls). */
double sfdopt_rng_normal(sfdopt_rng *r);
/* In-place uniformly random permutation of p[0..n) (Fisher–Yates). */
void sfdopt_rng_shuffle(sfdopt_rng *r, size_t *p, size_t n);
/* A random Latin hypercube of n points in [0, 1)^d, row-major into u
 * (n x d): column k a random permutation of the strata, each point at a
 * uniform place inside its stratum; perm is scratch of n. The candidates
 * of the infill searches (infill_select.c, study_infill.c). */
void sfdopt_rng_lhs(sfdopt_rng *r, size_t n, size_t d, size_t *perm, double *u);
/* An independent generator for sub-stream k of seed (e.g. one per
 * individual or per design), so results never depend on scheduling. */
void sfdopt_rng_substream(sfdopt_rng *r, uint64_t seed, uint64_t k);

/* *out = a * b when that fits in size_t (returns 1), else 0 and *out
 * untouched. Every n x d size is computed through this. */
int sfdopt_mul_ok(size_t a, size_t b, size_t *out);
/* a * b * elem bytes, or 0 when that overflows (a caller treats 0 as an
 * allocation that cannot be made when a * b > 0). */
size_t sfdopt_bytes(size_t a, size_t b, size_t elem);

/* Index of the first non-finite value of v[0 .. n) (NaN or +-inf), or n. */
size_t sfdopt_first_nonfinite(const double *v, size_t n);

/* Squared Euclidean distance of a[0 .. d) and b[0 .. d); inline, as the
 * RBF's predictions and the LHS criteria call it in their inner loops. */
static inline double sfdopt_dist2(const double *a, const double *b, size_t d) {
  double s = 0.0;
  for (size_t k = 0; k < d; ++k) {
    const double t = a[k] - b[k];
    s += t * t;
  }
  return s;
}
/* Dot product of a[0 .. n) and b[0 .. n). */
static inline double sfdopt_dot(const double *a, const double *b, size_t n) {
  double s = 0.0;
  for (size_t k = 0; k < n; ++k) s += a[k] * b[k];
  return s;
}

/* A malloc'ed copy of n bytes at p, or NULL (n == 0 gives NULL too). */
void *sfdopt_memdup(const void *p, size_t n);

#endif /* SFDOPT_INTERNAL_H */
