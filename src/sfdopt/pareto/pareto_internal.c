#include "pareto_internal.h"

#include <string.h>

/* Bottom-up merge sort with insertion-sorted runs: O(n log n), stable. */
#define RUN 16

void sfdopt_pareto_argsort(size_t *idx, size_t n, const double *key, size_t stride, size_t *tmp) {
  for (size_t lo = 0; lo < n; lo += RUN) {
    size_t hi = lo + RUN < n ? lo + RUN : n;
    for (size_t i = lo + 1; i < hi; ++i) {
      size_t v = idx[i];
      double kv = key[v * stride];
      size_t j = i;
      while (j > lo && key[idx[j - 1] * stride] > kv) {
        idx[j] = idx[j - 1];
        --j;
      }
      idx[j] = v;
    }
  }
  size_t *src = idx, *dst = tmp;
  for (size_t w = RUN; w < n; w *= 2) {
    for (size_t lo = 0; lo < n; lo += 2 * w) {
      size_t mid = lo + w < n ? lo + w : n, hi = lo + 2 * w < n ? lo + 2 * w : n;
      size_t a = lo, b = mid, k = lo;
      while (a < mid && b < hi)
        dst[k++] = key[src[b] * stride] < key[src[a] * stride] ? src[b++] : src[a++];
      while (a < mid) dst[k++] = src[a++];
      while (b < hi) dst[k++] = src[b++];
    }
    size_t *t = src;
    src = dst;
    dst = t;
  }
  if (src != idx) memcpy(idx, src, n * sizeof *idx);
}

void sfdopt_pareto_group_by_rank(const int *rank, size_t n, size_t *order, size_t *count) {
  memset(count, 0, (n + 1) * sizeof *count);
  for (size_t i = 0; i < n; ++i) ++count[rank[i] + 1];
  for (size_t r = 1; r <= n; ++r) count[r] += count[r - 1];
  for (size_t i = 0; i < n; ++i) order[count[rank[i]]++] = i;
}
