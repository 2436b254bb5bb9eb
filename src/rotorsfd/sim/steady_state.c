/* The steady state detected from the Poincaré section (steady_state.h;
 * docs/simulation.md, "Steady state detected"). */
#include "steady_state.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "rotorsfd/status.h"

int rsfd_steady_init(rsfd_steady *st, size_t nd, size_t w, double tol) {
  memset(st, 0, sizeof *st);
  st->nd = nd;
  st->n = 2 * nd;
  st->w = w;
  st->tol = tol;
  st->d0 = st->d1 = NAN;
  st->ring = malloc(sizeof *st->ring * 3 * w * st->n);
  st->stat = malloc(sizeof *st->stat * 3 * 2 * st->n);
  if (!st->ring || !st->stat) {
    rsfd_steady_free(st);
    return RSFD_ENOMEM;
  }
  return RSFD_OK;
}

void rsfd_steady_free(rsfd_steady *st) {
  free(st->ring);
  free(st->stat);
  st->ring = st->stat = NULL;
}

/* Window j (0 the oldest of the three held, 2 the newest): each value's
 * mean and RMS spread about it, into m[n] and s[n]. */
static void window_stats(const rsfd_steady *st, int j, double *m, double *s) {
  const size_t n = st->n, w = st->w, slots = 3 * w;
  const long long first = st->count - (long long)((3 - j) * w);
  for (size_t c = 0; c < n; ++c) m[c] = s[c] = 0;
  for (size_t i = 0; i < w; ++i) {
    const double *y = &st->ring[n * (size_t)((first + (long long)i) % (long long)slots)];
    for (size_t c = 0; c < n; ++c) m[c] += y[c];
  }
  for (size_t c = 0; c < n; ++c) m[c] /= (double)w;
  for (size_t i = 0; i < w; ++i) {
    const double *y = &st->ring[n * (size_t)((first + (long long)i) % (long long)slots)];
    for (size_t c = 0; c < n; ++c) s[c] += (y[c] - m[c]) * (y[c] - m[c]);
  }
  for (size_t c = 0; c < n; ++c) s[c] = sqrt(s[c] / (double)w);
}

/* The largest change of a statistic from window (ma, sa) to (mb, sb), each
 * value over its kind's scale (from window b). */
static double drift(const rsfd_steady *st, const double *ma, const double *sa, const double *mb,
                    const double *sb) {
  double d = 0;
  for (int kind = 0; kind < 2; ++kind) {
    const size_t c0 = kind * st->nd, c1 = c0 + st->nd;
    double scale = 0, change = 0;
    for (size_t c = c0; c < c1; ++c) {
      scale = fmax(scale, fabs(mb[c]) + sb[c]);
      change = fmax(change, fmax(fabs(mb[c] - ma[c]), fabs(sb[c] - sa[c])));
    }
    /* a kind at rest throughout has changed by nothing */
    if (change > 0) d = fmax(d, scale > 0 ? change / scale : INFINITY);
  }
  return d;
}

int rsfd_steady_add(rsfd_steady *st, const double *y) {
  const size_t n = st->n, slots = 3 * st->w;
  memcpy(&st->ring[n * (size_t)(st->count % (long long)slots)], y, sizeof *y * n);
  ++st->count;
  if (st->count < (long long)slots) return 0;
  double *m[3], *s[3];
  for (int j = 0; j < 3; ++j) {
    m[j] = &st->stat[2 * n * (size_t)j];
    s[j] = m[j] + n;
    window_stats(st, j, m[j], s[j]);
  }
  st->d0 = drift(st, m[0], s[0], m[1], s[1]);
  st->d1 = drift(st, m[1], s[1], m[2], s[2]);
  if (!(st->d1 <= st->tol)) return 0;
  const double rho = st->d0 > 0 ? st->d1 / st->d0 : 0;
  return rho >= 1 || st->d1 / (1 - rho) <= st->tol;
}
