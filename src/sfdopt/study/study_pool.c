/* Tasks run on a few threads (SFDOPT_STUDY_THREADS), each task's results
 * its own, so that the outcome never depends on which thread ran what: the
 * surrogate candidates of an output (study_surrogate.c). */
#include <pthread.h>
#include <stddef.h>

#include "study/study_internal.h"

typedef struct pool {
  void (*task)(void *ctx, size_t i);
  void *ctx;
  size_t n, next; /* next: taken with an atomic add */
} pool;

static void *worker(void *arg) {
  pool *p = arg;
  for (;;) {
    const size_t i = __atomic_fetch_add(&p->next, 1, __ATOMIC_RELAXED);
    if (i >= p->n) break;
    p->task(p->ctx, i);
  }
  return NULL;
}

void study_pool_run(size_t n, int threads, void (*task)(void *ctx, size_t i), void *ctx) {
  pool p = {task, ctx, n, 0};
  enum { MAX_HELPERS = 255 };
  pthread_t helper[MAX_HELPERS];
  int started = 0;
  const size_t want = threads > 1 ? (size_t)(threads - 1) : 0;
  /* a helper that cannot be started leaves its share to the others */
  for (size_t t = 0; t < want && t < MAX_HELPERS && t + 1 < n; ++t)
    if (pthread_create(&helper[started], NULL, worker, &p) == 0) ++started;
  worker(&p); /* the calling thread works too */
  for (int t = 0; t < started; ++t) pthread_join(helper[t], NULL);
}
