/* Allocation failure injection for a test executable: include once, in the
 * file that has main. It defines malloc and calloc, which take precedence
 * over the C library's for the libraries under test too; they forward to
 * glibc's (or, in an ASan build, to GCC's libasan's) own entry points, except
 * that the k-th allocation after arm(k) fails. Elsewhere (no glibc, or
 * clang) CAN_INJECT is 0 and SKIP_WITHOUT_INJECTION() says so and returns. */
#ifndef TEST_ALLOC_FAILURE_H
#define TEST_ALLOC_FAILURE_H

#include <stdlib.h>

#if defined(__GLIBC__) && defined(__GNUC__) && !defined(__clang__)
#define CAN_INJECT 1
#if defined(__SANITIZE_ADDRESS__)
void *__interceptor_malloc(size_t n);
void *__interceptor_calloc(size_t n, size_t size);
#define REAL_MALLOC __interceptor_malloc
#define REAL_CALLOC __interceptor_calloc
#else
void *__libc_malloc(size_t n);
void *__libc_calloc(size_t n, size_t size);
#define REAL_MALLOC __libc_malloc
#define REAL_CALLOC __libc_calloc
#endif

static long armed_allocs, fail_at; /* fail_at 0: disarmed */

static int inject(void) { return fail_at > 0 && ++armed_allocs == fail_at; }

void *malloc(size_t n) { return inject() ? NULL : REAL_MALLOC(n); }
void *calloc(size_t n, size_t size) { return inject() ? NULL : REAL_CALLOC(n, size); }
#else
#define CAN_INJECT 0
static long armed_allocs, fail_at;
#endif

#define SKIP_WITHOUT_INJECTION()                                                    \
  do {                                                                              \
    if (!CAN_INJECT) {                                                              \
      print_message("allocation failure injection needs glibc and GCC, skipped\n"); \
      return;                                                                       \
    }                                                                               \
  } while (0)

/* The next k-th allocation fails (k >= 1); disarm() returns how many
 * allocations were made while armed. */
static void arm(long k) {
  armed_allocs = 0;
  fail_at = k;
}
static long disarm(void) {
  fail_at = 0;
  return armed_allocs;
}

#endif
