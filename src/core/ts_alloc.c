#include "ts_alloc.h"

#include <stdlib.h>
#include <string.h>

/* the one piece of process-wide state in the core: fault-injection settings for tests */
static long counter, fail_at;
static int failed;

static int should_fail(void)
{
  const long k = __atomic_add_fetch(&counter, 1, __ATOMIC_RELAXED);
  const long at = __atomic_load_n(&fail_at, __ATOMIC_RELAXED);
  if (at > 0 && k == at) {
    __atomic_store_n(&failed, 1, __ATOMIC_RELAXED);
    return 1;
  }
  return 0;
}

void *ts_malloc(size_t n) { return should_fail() ? NULL : malloc(n); }
void *ts_calloc(size_t n, size_t size) { return should_fail() ? NULL : calloc(n, size); }
void *ts_realloc(void *p, size_t n) { return should_fail() ? NULL : realloc(p, n); }
void ts_free(void *p) { free(p); }

char *ts_strdup(const char *s)
{
  const size_t n = strlen(s) + 1;
  char *d = ts_malloc(n);
  if (d)
    memcpy(d, s, n);
  return d;
}

void ts_alloc_fail_at(long n)
{
  __atomic_store_n(&counter, 0, __ATOMIC_RELAXED);
  __atomic_store_n(&failed, 0, __ATOMIC_RELAXED);
  __atomic_store_n(&fail_at, n, __ATOMIC_RELAXED);
}

long ts_alloc_count(void) { return __atomic_load_n(&counter, __ATOMIC_RELAXED); }
int ts_alloc_failed(void) { return __atomic_load_n(&failed, __ATOMIC_RELAXED); }
