/* Internal: two-lane double vectors for kernels that evaluate two like
 * elements side by side (lane l is element l). GCC and Clang vector
 * extensions: on x86-64 one SSE2 register per value, elsewhere whatever the
 * target has, and the arithmetic is IEEE lane by lane, so a lane gives the
 * bits the scalar code gives. RSFD_HAVE_V2 is 0 for other compilers, whose
 * kernels run one element at a time (rsfd_lanes below). */
#ifndef RSFD_SIMD2_H
#define RSFD_SIMD2_H

#include <math.h>
#include <string.h>

/* RSFD_NO_VECTORS (a compile definition) forces the scalar code, to test it */
#if (defined(__GNUC__) || defined(__clang__)) && !defined(RSFD_NO_VECTORS)
#define RSFD_HAVE_V2 1
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

typedef double rsfd_v2 __attribute__((vector_size(16)));
typedef long long rsfd_v2i __attribute__((vector_size(16))); /* comparison results */

static inline rsfd_v2 rsfd_v2_set(double a, double b) {
  const rsfd_v2 r = {a, b};
  return r;
}

static inline rsfd_v2 rsfd_v2_dup(double a) {
  const rsfd_v2 r = {a, a};
  return r;
}

static inline rsfd_v2 rsfd_v2_sqrt(rsfd_v2 x) {
#if defined(__SSE2__)
  return (rsfd_v2)_mm_sqrt_pd((__m128d)x);
#else
  const rsfd_v2 r = {sqrt(x[0]), sqrt(x[1])};
  return r;
#endif
}

/* whether a lane is > 0 (NaN is not) */
static inline int rsfd_v2_any_positive(rsfd_v2 x) {
#if defined(__SSE2__)
  return _mm_movemask_pd(_mm_cmpgt_pd((__m128d)x, _mm_setzero_pd())) != 0;
#else
  return x[0] > 0 || x[1] > 0;
#endif
}

/* {a[0], b[0]} and {a[1], b[1]} */
static inline rsfd_v2 rsfd_v2_lo(rsfd_v2 a, rsfd_v2 b) {
#if defined(__SSE2__)
  return (rsfd_v2)_mm_unpacklo_pd((__m128d)a, (__m128d)b);
#else
  return rsfd_v2_set(a[0], b[0]);
#endif
}

static inline rsfd_v2 rsfd_v2_hi(rsfd_v2 a, rsfd_v2 b) {
#if defined(__SSE2__)
  return (rsfd_v2)_mm_unpackhi_pd((__m128d)a, (__m128d)b);
#else
  return rsfd_v2_set(a[1], b[1]);
#endif
}

/* unaligned loads and stores of two doubles */
static inline rsfd_v2 rsfd_v2_load(const double *p) {
  rsfd_v2 r;
  memcpy(&r, p, sizeof r);
  return r;
}

static inline void rsfd_v2_store(double *p, rsfd_v2 x) { memcpy(p, &x, sizeof x); }

/* x where m is set (all ones), else +0 */
static inline rsfd_v2 rsfd_v2_and(rsfd_v2i m, rsfd_v2 x) {
#if defined(__SSE2__)
  return (rsfd_v2)_mm_and_pd((__m128d)m, (__m128d)x); /* GCC otherwise goes through scalars */
#else
  return (rsfd_v2)(m & (rsfd_v2i)x);
#endif
}

/* x > 0 ? x : +0 (NaN: +0), lane by lane */
static inline rsfd_v2 rsfd_v2_max0(rsfd_v2 x) {
  const rsfd_v2 zero = {0.0, 0.0};
#if defined(__SSE2__)
  return (rsfd_v2)_mm_max_pd((__m128d)x, (__m128d)zero); /* x > 0 ? x : 0, one instruction */
#else
  return rsfd_v2_and(x > zero, x);
#endif
}

#else
#define RSFD_HAVE_V2 0
#endif

/* The lanes of the force kernels written once for one element or two
 * (forces/sfd_kernel.h, bearing_kernel.h): a two-lane vector where there is
 * one, else a double (and only one element at a time). Arithmetic and
 * comparisons are the operators on both; what differs is here. A
 * comparison gives a rsfd_lanes_mask, lane by lane. A one-element kernel
 * run in a vector's lane 0 gives the bits the same operations on doubles
 * give. */
#if RSFD_HAVE_V2
#define RSFD_MAX_LANES 2
typedef rsfd_v2 rsfd_lanes;
typedef rsfd_v2i rsfd_lanes_mask;

static inline rsfd_lanes rsfd_lanes_dup(double a) { return rsfd_v2_dup(a); }
/* lanes 0 and 1 (b unused where there is one) */
static inline rsfd_lanes rsfd_lanes_set(double a, double b) { return rsfd_v2_set(a, b); }
static inline double rsfd_lanes_at(rsfd_lanes x, int l) { return x[l]; }
static inline int rsfd_lanes_mask_at(rsfd_lanes_mask m, int l) { return m[l] != 0; }
static inline rsfd_lanes rsfd_lanes_sqrt(rsfd_lanes x) { return rsfd_v2_sqrt(x); }
static inline int rsfd_lanes_any_positive(rsfd_lanes x) { return rsfd_v2_any_positive(x); }
static inline rsfd_lanes rsfd_lanes_and(rsfd_lanes_mask m, rsfd_lanes x) { return rsfd_v2_and(m, x); }
static inline rsfd_lanes rsfd_lanes_max0(rsfd_lanes x) { return rsfd_v2_max0(x); }
/* m ? a : b, lane by lane */
static inline rsfd_lanes rsfd_lanes_select(rsfd_lanes_mask m, rsfd_lanes a, rsfd_lanes b) {
  return (rsfd_lanes)((m & (rsfd_v2i)a) | (~m & (rsfd_v2i)b));
}
#else
#define RSFD_MAX_LANES 1
typedef double rsfd_lanes;
typedef int rsfd_lanes_mask;

static inline rsfd_lanes rsfd_lanes_dup(double a) { return a; }
static inline rsfd_lanes rsfd_lanes_set(double a, double b) {
  (void)b;
  return a;
}
static inline double rsfd_lanes_at(rsfd_lanes x, int l) {
  (void)l;
  return x;
}
static inline int rsfd_lanes_mask_at(rsfd_lanes_mask m, int l) {
  (void)l;
  return m != 0;
}
static inline rsfd_lanes rsfd_lanes_sqrt(rsfd_lanes x) { return sqrt(x); }
static inline int rsfd_lanes_any_positive(rsfd_lanes x) { return x > 0; }
static inline rsfd_lanes rsfd_lanes_and(rsfd_lanes_mask m, rsfd_lanes x) { return m ? x : 0.0; }
static inline rsfd_lanes rsfd_lanes_max0(rsfd_lanes x) { return x > 0 ? x : 0.0; }
static inline rsfd_lanes rsfd_lanes_select(rsfd_lanes_mask m, rsfd_lanes a, rsfd_lanes b) {
  return m ? a : b;
}
#endif

#endif /* RSFD_SIMD2_H */
