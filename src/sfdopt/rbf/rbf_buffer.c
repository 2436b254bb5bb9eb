/* Buffers of the RBF surrogate's (n + q)^2 matrices, and the ones a handle
 * keeps across fits.
 *
 * Why: a fit writes every element of a freshly allocated (n + q)^2 matrix,
 * and the first touch of each 4 KiB page is a page fault (about 12 us each
 * on the 2-core VM of docs/sfdopt-rbf.md: 0.09 s for n = 2,000, a third of
 * the fit). Large blocks are therefore aligned to 2 MiB and advised as
 * transparent huge pages (one fault per 2 MiB; numpy does the same for its
 * arrays), and the handle keeps the matrix and LAPACK's workspace of one fit
 * for the next, so repeated fits and the epsilon search touch no new pages. */
#define _DEFAULT_SOURCE /* posix_memalign, madvise */
#include <stdint.h>
#include <stdlib.h>
#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "rbf_internal.h"

#define RBF_HUGE_PAGE ((size_t)2 << 20)

void *sfdopt_rbf_big_alloc(size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  /* From half a huge page on, round up to whole ones: the kernel backs only
   * aligned 2 MiB ranges lying wholly inside the block. */
  if (bytes >= RBF_HUGE_PAGE / 2 && bytes <= SIZE_MAX - RBF_HUGE_PAGE) {
    size_t len = (bytes + RBF_HUGE_PAGE - 1) / RBF_HUGE_PAGE * RBF_HUGE_PAGE;
    void *p;
    if (posix_memalign(&p, RBF_HUGE_PAGE, len) != 0) return NULL;
    (void)madvise(p, len, MADV_HUGEPAGE); /* advice: without THP, 4 KiB pages */
    return p;
  }
#endif
  return malloc(bytes);
}

int sfdopt_rbf_reserve(double **buf, size_t *cap, size_t len) {
  if (*cap >= len) return SFDOPT_OK;
  /* A quarter more, so that fits of slowly growing n (a surrogate refitted
   * with each new point) do not reallocate every time; pages never touched
   * cost no memory. */
  size_t want = len / 4 <= SIZE_MAX / sizeof(double) - len ? len + len / 4 : len;
  free(*buf);
  *cap = 0;
  if (!(*buf = sfdopt_rbf_big_alloc(want * sizeof(double)))) return SFDOPT_ENOMEM;
  *cap = want;
  return SFDOPT_OK;
}

void sfdopt_rbf_work_init(rbf_work *w) {
  w->matrix = w->scratch = NULL;
  w->matrix_len = w->scratch_len = 0;
}

void sfdopt_rbf_work_free(rbf_work *w) {
  free(w->matrix);
  free(w->scratch);
  sfdopt_rbf_work_init(w);
}

void sfdopt_rbf_model_retire(rbf_model *mo, rbf_work *w) {
  if (mo->factor_len > w->matrix_len) {
    free(w->matrix);
    w->matrix = mo->factor;
    w->matrix_len = mo->factor_len;
    mo->factor = NULL;
  }
  sfdopt_rbf_model_free(mo);
}
