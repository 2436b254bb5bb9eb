/* The enhanced stochastic evolutionary algorithm (ESE) of Jin, Chen &
 * Sudjianto (2005), "An efficient algorithm for constructing optimal design
 * of computer experiments", J. Statist. Plann. Inference 134, 268-287.
 *
 * An inner iteration tries J random exchanges of two elements of one column
 * (the columns in turn), takes the best and accepts it when it worsens phi_p
 * by at most Th U, U uniform in [0, 1) (threshold acceptance, sect. 4.1). The
 * outer iteration adapts Th from the acceptance and improvement counts
 * (sect. 4.2). An exchange moves two rows in one coordinate, so phi_p is
 * updated from those two rows alone in O(n) (sect. 5.1, eq. 5.2): with the
 * squared distances D and the terms T_ik = (s^2 / D_ik)^(p/2) kept in n x n
 * matrices, only rows i1, i2 change.
 *
 * s^2 is a scale near the smallest squared distance, so the terms stay near
 * 1 and p = 50 neither overflows nor underflows; the sum is recomputed from
 * the terms at every outer iteration (and s^2 renewed when d_min has moved
 * by a factor of two), so the O(n) updates never accumulate error. Accepted
 * rows are recomputed from the coordinates, so D is exact (with centred
 * points, coordinates differ by integers and D is exact in any case). */
#define _POSIX_C_SOURCE 200112L /* clock_gettime, CLOCK_THREAD_CPUTIME_ID */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h> /* _POSIX_THREAD_CPUTIME */
#endif

#include "lhs_internal.h"

#define BLOCK 64 /* terms are computed in blocks this long (vectorisable loops) */

enum { POW_EVEN, POW_INT, POW_REAL };

/* How (s^2 / D)^(p/2) is computed: an integer power by squaring of s^2/D
 * (p even) or of s/d (p integer), else pow. */
typedef struct powplan {
  int mode;
  unsigned q;
  double half_p;
} powplan;

typedef struct ese {
  size_t n, d;
  double *col;     /* d x n coordinates (the caller's cols) */
  double *D, *T;   /* n x n squared distances and terms (diagonals 0) */
  double *rowmin;  /* smallest off-diagonal D of each row */
  double *row[4];  /* scratch rows: new D and T of the two exchanged rows */
  size_t *rescan;  /* scratch: rows whose minimum must be searched again */
  powplan pw;
  double p, s2, sum; /* sum of T over i < k */
} ese;

static powplan make_powplan(double p) {
  powplan pw = {POW_REAL, 0, 0.5 * p};
  if (p == floor(p) && p <= 4096) {
    pw.q = (unsigned)p;
    pw.mode = pw.q % 2 == 0 ? POW_EVEN : POW_INT;
    if (pw.mode == POW_EVEN) pw.q /= 2;
  }
  return pw;
}

/* r[j] <- r[j]^q, q >= 1, by binary powering across the block. */
static void ipow_block(double *r, size_t m, unsigned q) {
  double y[BLOCK];
  for (size_t j = 0; j < m; ++j) y[j] = 1.0;
  for (;;) {
    if (q & 1u)
      for (size_t j = 0; j < m; ++j) y[j] *= r[j];
    q >>= 1;
    if (!q) break;
    for (size_t j = 0; j < m; ++j) r[j] *= r[j];
  }
  memcpy(r, y, m * sizeof *r);
}

/* v[j] (a squared distance, m <= BLOCK) <- its term (s2 / v)^(p/2); a
 * rounding-negative distance counts as 0 (an infinite term). */
static void terms_block(const powplan *pw, double s2, double *v, size_t m) {
  for (size_t j = 0; j < m; ++j) v[j] = s2 / fmax(v[j], 0.0);
  switch (pw->mode) {
    case POW_EVEN:
      ipow_block(v, m, pw->q);
      break;
    case POW_INT:
      for (size_t j = 0; j < m; ++j) v[j] = sqrt(v[j]);
      ipow_block(v, m, pw->q);
      break;
    default:
      for (size_t j = 0; j < m; ++j) v[j] = pow(v[j], pw->half_p);
  }
}

static void terms(const powplan *pw, double s2, double *v, size_t m) {
  for (size_t k = 0; k < m; k += BLOCK) terms_block(pw, s2, v + k, m - k < BLOCK ? m - k : BLOCK);
}

/* Terms of a whole row i of squared distances (src) into dst, dst[i] = 0. */
static void row_terms(const ese *e, const double *src, double *dst, size_t i) {
  memcpy(dst, src, e->n * sizeof *dst);
  terms(&e->pw, e->s2, dst, i);
  terms(&e->pw, e->s2, dst + i + 1, e->n - i - 1);
  dst[i] = 0;
}

/* Squared distances of row i to every row, from the coordinates. */
static void row_dist2(const ese *e, size_t i, double *out) {
  const size_t n = e->n;
  memset(out, 0, n * sizeof *out);
  for (size_t c = 0; c < e->d; ++c) {
    const double *x = e->col + c * n, xi = x[i];
    for (size_t k = 0; k < n; ++k) out[k] += (x[k] - xi) * (x[k] - xi);
  }
}

static double min_excluding(const double *v, size_t n, size_t i) {
  double m = INFINITY;
  for (size_t k = 0; k < n; ++k)
    if (k != i && v[k] < m) m = v[k];
  return m;
}

static double global_min(const ese *e) {
  double m = INFINITY;
  for (size_t i = 0; i < e->n; ++i)
    if (e->rowmin[i] < m) m = e->rowmin[i];
  return m;
}

static void resum(ese *e) {
  double s = 0;
  for (size_t i = 0; i < e->n; ++i)
    for (size_t k = i + 1; k < e->n; ++k) s += e->T[i * e->n + k];
  e->sum = s;
}

/* New scale s^2 = the smallest squared distance; all terms and their sum. */
static void rescale(ese *e) {
  e->s2 = global_min(e);
  for (size_t i = 0; i < e->n; ++i) row_terms(e, e->D + i * e->n, e->T + i * e->n, i);
  resum(e);
}

static double phi_cell(const ese *e, double sum) {
  return pow(fmax(sum, 0.0), 1.0 / e->p) / sqrt(e->s2);
}

static int ese_init(ese *e, const sfdopt_lhs_search *s, double *cols) {
  const size_t n = s->n;
  memset(e, 0, sizeof *e);
  e->n = n;
  e->d = s->d;
  e->col = cols;
  e->p = s->p;
  e->pw = make_powplan(s->p);
  if (sfdopt_bytes(n, n, 2 * sizeof(double)) == 0) return SFDOPT_ENOMEM; /* D and T */
  e->D = malloc(n * n * sizeof *e->D);
  e->T = malloc(n * n * sizeof *e->T);
  e->rowmin = malloc(n * sizeof *e->rowmin);
  e->row[0] = malloc(4 * n * sizeof *e->row[0]);
  e->rescan = malloc(n * sizeof *e->rescan);
  if (!e->D || !e->T || !e->rowmin || !e->row[0] || !e->rescan) return SFDOPT_ENOMEM;
  for (int r = 1; r < 4; ++r) e->row[r] = e->row[0] + (size_t)r * n;
  for (size_t i = 0; i < n; ++i) {
    row_dist2(e, i, e->D + i * n);
    e->rowmin[i] = min_excluding(e->D + i * n, n, i);
  }
  rescale(e);
  return SFDOPT_OK;
}

static void ese_free(ese *e) {
  free(e->D);
  free(e->T);
  free(e->rowmin);
  free(e->row[0]);
  free(e->rescan);
}

/* Change of the term sum over k in [k0, k1) when rows i1, i2 exchange their
 * values a, b in column x: D_i1k gains (b - a)(a + b - 2 x_k), D_i2k loses
 * it (Jin et al. 2005, eq. 5.2). */
static double range_delta(const ese *e, const double *x, size_t i1, size_t i2, size_t k0,
                          size_t k1) {
  const size_t n = e->n;
  const double a = x[i1], b = x[i2];
  const double *D1 = e->D + i1 * n, *D2 = e->D + i2 * n;
  const double *T1 = e->T + i1 * n, *T2 = e->T + i2 * n;
  double acc = 0, v1[BLOCK], v2[BLOCK];
  for (size_t k = k0; k < k1; k += BLOCK) {
    const size_t m = k1 - k < BLOCK ? k1 - k : BLOCK;
    for (size_t j = 0; j < m; ++j) {
      double g = (b - a) * (a + b - 2.0 * x[k + j]);
      v1[j] = D1[k + j] + g;
      v2[j] = D2[k + j] - g;
    }
    terms_block(&e->pw, e->s2, v1, m);
    terms_block(&e->pw, e->s2, v2, m);
    for (size_t j = 0; j < m; ++j) acc += (v1[j] - T1[k + j]) + (v2[j] - T2[k + j]);
  }
  return acc;
}

/* Change of the term sum if rows i1 and i2 exchanged their values in column
 * c (the pair's own distance does not change). */
static double exchange_delta(const ese *e, size_t c, size_t i1, size_t i2) {
  const double *x = e->col + c * e->n;
  size_t lo = i1 < i2 ? i1 : i2, hi = i1 < i2 ? i2 : i1;
  return range_delta(e, x, i1, i2, 0, lo) + range_delta(e, x, i1, i2, lo + 1, hi) +
         range_delta(e, x, i1, i2, hi + 1, e->n);
}

/* Make the exchange: rows i1, i2 of D and T from the coordinates, the row
 * minima, and the sum. */
static void exchange(ese *e, size_t c, size_t i1, size_t i2) {
  const size_t n = e->n;
  double *x = e->col + c * n, t = x[i1];
  x[i1] = x[i2];
  x[i2] = t;
  double *n1 = e->row[0], *n2 = e->row[1], *t1 = e->row[2], *t2 = e->row[3];
  row_dist2(e, i1, n1);
  row_dist2(e, i2, n2);
  row_terms(e, n1, t1, i1);
  row_terms(e, n2, t2, i2);
  double delta = 0;
  size_t nrescan = 0;
  for (size_t k = 0; k < n; ++k) {
    if (k == i1 || k == i2) continue;
    double *d1 = e->D + i1 * n + k, *d2 = e->D + i2 * n + k;
    delta += (t1[k] - e->T[i1 * n + k]) + (t2[k] - e->T[i2 * n + k]);
    double nm = fmin(n1[k], n2[k]);
    if (nm <= e->rowmin[k])
      e->rowmin[k] = nm;
    else if (*d1 == e->rowmin[k] || *d2 == e->rowmin[k])
      e->rescan[nrescan++] = k;
    *d1 = e->D[k * n + i1] = n1[k];
    *d2 = e->D[k * n + i2] = n2[k];
    e->T[i1 * n + k] = e->T[k * n + i1] = t1[k];
    e->T[i2 * n + k] = e->T[k * n + i2] = t2[k];
  }
  for (size_t r = 0; r < nrescan; ++r)
    e->rowmin[e->rescan[r]] = min_excluding(e->D + e->rescan[r] * n, n, e->rescan[r]);
  e->rowmin[i1] = min_excluding(n1, n, i1);
  e->rowmin[i2] = min_excluding(n2, n, i2);
  double before = e->sum;
  e->sum += delta;
  /* The largest terms left: the sum lost its digits to cancellation. */
  if (!(e->sum > 1e-6 * before)) rescale(e);
}

/* The pairs drawn in one inner iteration: a set of keys i1 n + i2 + 1 (i1 <
 * i2; 0 marks a free slot), open addressing with linear probing in at least
 * 2 J slots, so that each draw is checked in O(1) expected time instead of
 * against every pair drawn before it (J may be 1e6). */
typedef struct pair_set {
  uint64_t *slot;
  size_t cap;     /* a power of two >= 2 J */
  unsigned shift; /* 64 - log2(cap): a Fibonacci hash keeps the top bits */
} pair_set;

static int pair_set_init(pair_set *ps, size_t J) {
  ps->cap = 2;
  ps->shift = 63;
  while (ps->cap < 2 * J) ps->cap *= 2, --ps->shift;
  ps->slot = malloc(ps->cap * sizeof *ps->slot);
  return ps->slot ? SFDOPT_OK : SFDOPT_ENOMEM;
}

/* 1 if key was new (now inserted), 0 if already present. */
static int pair_set_insert(pair_set *ps, uint64_t key) {
  size_t i = (size_t)((key * UINT64_C(0x9E3779B97F4A7C15)) >> ps->shift);
  for (; ps->slot[i] != 0; i = (i + 1) & (ps->cap - 1))
    if (ps->slot[i] == key) return 0;
  ps->slot[i] = key;
  return 1;
}

/* J distinct random pairs (i1 < i2) of [0, n) into pairs[2 J], J <= n (n - 1)
 * / 2: uniform draws, a repeat drawn again. */
static void pick_pairs(sfdopt_rng *rng, size_t n, size_t J, pair_set *seen, size_t *pairs) {
  memset(seen->slot, 0, seen->cap * sizeof *seen->slot);
  for (size_t j = 0; j < J;) {
    size_t a = (size_t)sfdopt_rng_below(rng, n), b = (size_t)sfdopt_rng_below(rng, n - 1);
    if (b >= a) ++b;
    if (a > b) {
      size_t t = a;
      a = b;
      b = t;
    }
    if (!pair_set_insert(seen, (uint64_t)a * n + b + 1)) continue;
    pairs[2 * j] = a;
    pairs[2 * j + 1] = b;
    ++j;
  }
}

/* The budget of SFDOPT_LHS_TIME_LIMIT: CPU seconds of the calling thread
 * (POSIX CLOCK_THREAD_CPUTIME_ID), so that searches running on other threads
 * do not use it up; clock() (CPU time of the whole process) where that clock
 * is missing. */
typedef struct cpu_clock {
  int thread; /* 1: CLOCK_THREAD_CPUTIME_ID works */
  double t0;
} cpu_clock;

static double cpu_now(const cpu_clock *c) {
#if defined(_POSIX_THREAD_CPUTIME) && _POSIX_THREAD_CPUTIME >= 0
  struct timespec ts;
  if (c->thread && clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) == 0)
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
#endif
  (void)c;
  return (double)clock() / CLOCKS_PER_SEC;
}

static cpu_clock cpu_start(void) {
  cpu_clock c = {0, 0.0};
#if defined(_POSIX_THREAD_CPUTIME) && _POSIX_THREAD_CPUTIME >= 0
  struct timespec ts;
  c.thread = clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) == 0;
#endif
  c.t0 = cpu_now(&c);
  return c;
}

/* Candidates evaluated between checks of the stop flag and the budget inside
 * one inner iteration (each costs O(n)), so that a large J cannot hold them
 * off. */
#define CHECK_EVERY 256

enum { GO_ON = 0, END_STOP, END_TIME };

static int run_ends(const sfdopt_lhs_search *s, const cpu_clock *clk) {
  if (*s->stop) return END_STOP;
  if (s->time_limit > 0 && cpu_now(clk) - clk->t0 > s->time_limit) return END_TIME;
  return GO_ON;
}

void sfdopt_lhs_ese_sizes(size_t n, size_t d, size_t want_inner, size_t want_candidates,
                          size_t *inner, size_t *candidates) {
  const double ne = 0.5 * (double)n * (double)(n - 1);
  double J = want_candidates ? (double)want_candidates : fmax(1.0, fmin(floor(ne / 5), 50));
  if (J > ne) J = ne;
  double M = want_inner ? (double)want_inner : fmax(1.0, fmin(floor(2 * ne * (double)d / J), 100));
  *candidates = (size_t)J;
  *inner = (size_t)M;
}

/* The design kept: best by d_min (ties: phi_p) or by phi_p alone. */
typedef struct kept {
  double *col;
  double dmin2, phi;
} kept;

static void keep_if_better(const ese *e, const sfdopt_lhs_search *s, double phi, kept *k) {
  double m = global_min(e);
  int better = s->keep_maximin ? (m > k->dmin2 || (m == k->dmin2 && phi < k->phi))
                               : phi < k->phi;
  if (!better) return;
  memcpy(k->col, e->col, e->n * e->d * sizeof *k->col);
  k->dmin2 = m;
  k->phi = phi;
}

int sfdopt_lhs_ese(const sfdopt_lhs_search *s, sfdopt_rng *rng, double *cols,
                   sfdopt_lhs_search_stats *stats) {
  const size_t n = s->n, d = s->d;
  size_t M, J;
  sfdopt_lhs_ese_sizes(n, d, s->inner, s->candidates, &M, &J);
  stats->outer_done = 0;
  stats->tried = 0;

  ese e;
  pair_set seen = {NULL, 0, 0};
  kept best = {malloc(n * d * sizeof(double)), 0, 0};
  size_t *pairs = malloc(2 * J * sizeof *pairs);
  int status = best.col && pairs && pair_set_init(&seen, J) == SFDOPT_OK
                   ? ese_init(&e, s, cols)
                   : SFDOPT_ENOMEM;
  if (status) {
    if (best.col && pairs && seen.slot) ese_free(&e);
    free(best.col);
    free(pairs);
    free(seen.slot);
    return status;
  }
  double phi = phi_cell(&e, e.sum);
  memcpy(best.col, cols, n * d * sizeof *cols);
  best.dmin2 = global_min(&e);
  best.phi = phi;
  double phi_best = phi, th = s->threshold_init * phi;
  int explore_up = 0;
  size_t column = 0;
  const cpu_clock clk = cpu_start();

  int end = GO_ON;
  for (size_t outer = 0; outer < s->outer && end == GO_ON && status == SFDOPT_OK; ++outer) {
    const double phi_oldbest = phi_best;
    size_t n_acpt = 0, n_imp = 0;
    for (size_t it = 0; it < M && end == GO_ON; ++it) {
      if ((end = run_ends(s, &clk)) != GO_ON) break;
      const size_t c = column++ % d;
      pick_pairs(rng, n, J, &seen, pairs);
      size_t jbest = 0, j;
      double dbest = INFINITY;
      for (j = 0; j < J; ++j) {
        if (j % CHECK_EVERY == CHECK_EVERY - 1 && (end = run_ends(s, &clk)) != GO_ON) break;
        double dl = exchange_delta(&e, c, pairs[2 * j], pairs[2 * j + 1]);
        if (dl < dbest) {
          dbest = dl;
          jbest = j;
        }
      }
      stats->tried += (double)j;
      if (end != GO_ON) break; /* the iteration unfinished: no exchange */
      double phi_try = phi_cell(&e, e.sum + dbest);
      if (!(phi_try - phi <= th * sfdopt_rng_uniform(rng))) continue;
      exchange(&e, c, pairs[2 * jbest], pairs[2 * jbest + 1]);
      phi = phi_cell(&e, e.sum);
      ++n_acpt;
      if (phi < phi_best) {
        phi_best = phi;
        ++n_imp;
      }
      keep_if_better(&e, s, phi, &best);
    }
    /* A stop request ends the run as SFDOPT_ECANCELLED; the time budget ends it
     * normally, after this outer iteration's bookkeeping. */
    if (end == END_STOP) status = SFDOPT_ECANCELLED;
    if (status) break;
    ++stats->outer_done;

    /* Exploration control (sect. 4.2): while the best improves, lower Th
     * when many exchanges are accepted that do not improve it; otherwise
     * raise Th fast (alpha3) until most exchanges are accepted, then lower
     * it slowly (alpha2) until few are. */
    const double ratio = (double)n_acpt / (double)M;
    if (phi_oldbest - phi_best > s->tol * phi_oldbest) {
      if (ratio >= 0.1 && n_imp < n_acpt)
        th *= s->alpha1;
      else if (!(ratio >= 0.1 && n_imp == n_acpt))
        th /= s->alpha1;
    } else {
      if (ratio < 0.1) explore_up = 1;
      if (ratio > 0.8) explore_up = 0;
      th = explore_up ? th / s->alpha3 : th * s->alpha2;
    }

    /* Renew the sum (and the scale once d_min has moved) against drift. */
    const double m = global_min(&e);
    if (m > 2 * e.s2 || m < 0.5 * e.s2)
      rescale(&e);
    else
      resum(&e);
    phi = phi_cell(&e, e.sum);

    if (s->progress &&
        s->progress(s->userdata, stats->outer_done, sqrt(best.dmin2) / (double)n,
                    best.phi * (double)n) != 0)
      status = SFDOPT_ECANCELLED;
  }
  memcpy(cols, best.col, n * d * sizeof *cols);
  ese_free(&e);
  free(best.col);
  free(pairs);
  free(seen.slot);
  return status;
}
