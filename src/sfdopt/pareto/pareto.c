/* Non-dominated filtering, fast non-dominated sorting with Deb's constrained
 * domination, crowding distance and IGD (Deb, Pratap, Agarwal & Meyarivan,
 * "A fast and elitist multiobjective genetic algorithm: NSGA-II", IEEE TEC
 * 6(2), 2002, Sec. III-A, III-B and IV-B). */
#include "rotorsfd/sfdopt/pareto.h"

#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>

#include "common/internal.h"
#include "pareto_internal.h"

/* +1: a dominates b, -1: b dominates a, 0: neither (incl. equal). */
static int pareto_compare(const double *a, const double *b, size_t m) {
  int a_better = 0, b_better = 0;
  for (size_t k = 0; k < m; ++k) {
    if (a[k] < b[k])
      a_better = 1;
    else if (b[k] < a[k])
      b_better = 1;
    if (a_better && b_better) return 0;
  }
  return a_better - b_better;
}

/* F is a valid set of n points in m objectives: m > 0, n x m does not
 * overflow, every coordinate finite. */
static int set_ok(const double *F, size_t n, size_t m) {
  size_t nm;
  return m > 0 && (n == 0 || F) && sfdopt_mul_ok(n, m, &nm) &&
         sfdopt_first_nonfinite(F, nm) == nm;
}

int sfdopt_pareto_nondominated(const double *F, size_t n, size_t m, size_t *idx,
                               size_t *count) {
  if (!set_ok(F, n, m) || !count || (n > 0 && !idx)) return SFDOPT_EINVAL;
  size_t c = 0;
  for (size_t i = 0; i < n; ++i) {
    size_t j = 0;
    while (j < n && pareto_compare(F + j * m, F + i * m, m) <= 0) ++j;
    if (j == n) idx[c++] = i;
  }
  *count = c;
  return SFDOPT_OK;
}

/* Sorts the points order[0 .. n) lexicographically: by the first
 * objective, then each run of equal first objectives by the rest (such
 * runs are short). A point can then only be dominated by points before
 * it. */
static void lexicographic_sort(const double *F, size_t m, size_t *order, size_t n, size_t *tmp) {
  sfdopt_pareto_argsort(order, n, F, m, tmp);
  for (size_t lo = 0, hi; lo < n; lo = hi) {
    for (hi = lo + 1; hi < n && F[order[hi] * m] == F[order[lo] * m];) ++hi;
    for (size_t i = lo + 1; i < hi; ++i) /* insertion sort on objectives 1.. */
      for (size_t j = i; j > lo; --j) {
        const double *a = F + order[j - 1] * m, *b = F + order[j] * m;
        size_t k = 1;
        while (k < m && a[k] == b[k]) ++k;
        if (k == m || a[k] < b[k]) break;
        size_t t = order[j];
        order[j] = order[j - 1];
        order[j - 1] = t;
      }
  }
}

/* Efficient non-dominated sort, sequential search (ENS-SS: Zhang, Tian,
 * Cheng & Jin, "An efficient approach to nondominated sorting for
 * evolutionary multiobjective optimization", IEEE TEC 19(2), 2015): in
 * lexicographic order, each point joins the first front none of whose
 * members dominates it, trying members last-added first. In 2-D the
 * last-added member alone decides (it has the front's largest f1 and
 * smallest f2). Same fronts as Deb's fast non-dominated sort, without its
 * n^2 memory. Ranks start at r0; returns the number of fronts. */
static int ens_sort(const double *F, size_t m, const size_t *order, size_t n, int r0,
                    int *rank, size_t *last, size_t *prev) {
  /* front r's members: last[r], prev[last[r]], prev[...] ... SIZE_MAX */
  size_t n_fronts = 0;
  for (size_t t = 0; t < n; ++t) {
    size_t p = order[t], r = 0;
    for (; r < n_fronts; ++r) {
      size_t q = last[r];
      int dominated;
      do {
        dominated = pareto_compare(F + q * m, F + p * m, m) > 0;
        q = prev[q];
      } while (!dominated && m > 2 && q != SIZE_MAX);
      if (!dominated) break;
    }
    if (r == n_fronts) last[n_fronts++] = SIZE_MAX;
    prev[p] = last[r];
    last[r] = p;
    rank[p] = r0 + (int)r;
  }
  return (int)n_fronts;
}

int sfdopt_pareto_rank(const double *F, size_t n, size_t m, const double *cv, int *rank) {
  if (!set_ok(F, n, m) || (n > 0 && !rank) || n > (size_t)INT_MAX) return SFDOPT_EINVAL;
  if (cv) {
    for (size_t i = 0; i < n; ++i)
      if (!(cv[i] >= 0) || isinf(cv[i])) return SFDOPT_EINVAL;
  }
  if (n == 0) return SFDOPT_OK;
  size_t *order = malloc(n * sizeof *order), *tmp = malloc(n * sizeof *tmp);
  size_t *last = malloc(n * sizeof *last), *prev = malloc(n * sizeof *prev);
  if (!order || !tmp || !last || !prev) {
    free(order);
    free(tmp);
    free(last);
    free(prev);
    return SFDOPT_ENOMEM;
  }
  /* Constrained domination (Deb et al. 2002, Sec. IV-B) puts every feasible
   * point before every infeasible one and orders the infeasible ones
   * totally by violation: the feasible points are sorted on their own, and
   * each distinct violation is one more front after theirs. */
  size_t nf = 0, ni = n;
  for (size_t i = 0; i < n; ++i)
    if (!cv || cv[i] == 0) order[nf++] = i;
    else order[--ni] = i;
  lexicographic_sort(F, m, order, nf, tmp);
  int r = ens_sort(F, m, order, nf, 0, rank, last, prev);
  sfdopt_pareto_argsort(order + nf, n - nf, cv, 1, tmp);
  for (size_t k = nf; k < n; ++k) {
    if (k > nf && cv[order[k]] > cv[order[k - 1]]) ++r;
    rank[order[k]] = r;
  }
  free(order);
  free(tmp);
  free(last);
  free(prev);
  return SFDOPT_OK;
}

void sfdopt_pareto_front_crowding(const double *F, size_t m, size_t *idx, size_t len,
                                  double *crowding, size_t *tmp) {
  for (size_t k = 0; k < len; ++k) crowding[idx[k]] = len <= 2 ? INFINITY : 0.0;
  if (len <= 2) return;
  for (size_t obj = 0; obj < m; ++obj) {
    sfdopt_pareto_argsort(idx, len, F + obj, m, tmp);
    double fmin = F[idx[0] * m + obj], span = F[idx[len - 1] * m + obj] - fmin;
    crowding[idx[0]] = crowding[idx[len - 1]] = INFINITY;
    /* a span of finite values can overflow (-1e308 .. 1e308); halved, the
     * differences are exact and their ratios the same */
    const double h = isinf(span) ? 0.5 : 1.0;
    if (h != 1.0) span = h * F[idx[len - 1] * m + obj] - h * fmin;
    if (span > 0)
      for (size_t k = 1; k + 1 < len; ++k)
        crowding[idx[k]] += (h * F[idx[k + 1] * m + obj] - h * F[idx[k - 1] * m + obj]) / span;
  }
}

int sfdopt_pareto_crowding(const double *F, size_t n, size_t m, const int *rank,
                           double *crowding) {
  if (!set_ok(F, n, m) || (n > 0 && (!rank || !crowding))) return SFDOPT_EINVAL;
  for (size_t i = 0; i < n; ++i)
    if (rank[i] < 0 || (size_t)rank[i] >= n) return SFDOPT_EINVAL;
  if (n == 0) return SFDOPT_OK;
  size_t *order = malloc(n * sizeof *order), *tmp = malloc((n + 1) * sizeof *tmp);
  if (!order || !tmp) {
    free(order);
    free(tmp);
    return SFDOPT_ENOMEM;
  }
  sfdopt_pareto_crowding_work(F, n, m, rank, crowding, order, tmp);
  free(order);
  free(tmp);
  return SFDOPT_OK;
}

void sfdopt_pareto_crowding_work(const double *F, size_t n, size_t m, const int *rank,
                                 double *crowding, size_t *order, size_t *tmp) {
  sfdopt_pareto_group_by_rank(rank, n, order, tmp);
  for (size_t lo = 0, hi; lo < n; lo = hi) {
    for (hi = lo + 1; hi < n && rank[order[hi]] == rank[order[lo]];) ++hi;
    sfdopt_pareto_front_crowding(F, m, order + lo, hi - lo, crowding, tmp);
  }
}

/* The sum over R of the distance to the nearest point of F, all
 * coordinates times scale (a power of two: exact). */
static double igd_sum(const double *F, size_t n, const double *R, size_t nr, size_t m,
                      double scale) {
  double sum = 0.0;
  for (size_t r = 0; r < nr; ++r) {
    double best = INFINITY;
    for (size_t i = 0; i < n; ++i) {
      double d2 = 0.0;
      for (size_t k = 0; k < m; ++k) {
        const double t = scale * F[i * m + k] - scale * R[r * m + k];
        d2 += t * t;
      }
      if (d2 < best) best = d2;
    }
    sum += sqrt(best);
  }
  return sum;
}

int sfdopt_pareto_igd(const double *F, size_t n, const double *R, size_t nr, size_t m,
                      double *igd) {
  if (n == 0 || nr == 0 || !set_ok(F, n, m) || !set_ok(R, nr, m) || !igd) return SFDOPT_EINVAL;
  double v = igd_sum(F, n, R, nr, m, 1.0) / (double)nr;
  if (!isfinite(v)) {
    /* squares of finite coordinates overflow beyond 1e154: again with every
     * coordinate scaled below 1 / (4 sqrt(m)), and scaled back */
    double big = 0.0;
    for (size_t i = 0; i < n * m; ++i) big = fmax(big, fabs(F[i]));
    for (size_t i = 0; i < nr * m; ++i) big = fmax(big, fabs(R[i]));
    int e;
    frexp(big, &e); /* big < 2^e */
    e += 2 + (int)ceil(0.5 * log2((double)m));
    v = ldexp(igd_sum(F, n, R, nr, m, ldexp(1.0, -e)) / (double)nr, e);
    if (!isfinite(v)) return SFDOPT_ENONFINITE;
  }
  *igd = v;
  return SFDOPT_OK;
}
