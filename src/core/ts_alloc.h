/* ts_alloc.h: every allocation of taxisim's own code goes through here (and those of cJSON and
 * libpng, through their hooks), so that a test can make the Nth one fail, in the spirit of
 * SQLite's SQLITE_CONFIG_MALLOC and Lua's lua_Alloc: tests/test_faults_alloc.c fails each
 * allocation in turn over scenario loading, scene building and the frame pipeline, and checks
 * that every failure gives a clean error. The fault setting is process-wide test configuration,
 * set before work starts; it is not simulation state, and the step still allocates nothing. */
#ifndef TS_ALLOC_H
#define TS_ALLOC_H

#include <stddef.h>

void *ts_malloc(size_t n);
void *ts_calloc(size_t n, size_t size);
void *ts_realloc(void *p, size_t n);
void ts_free(void *p);
char *ts_strdup(const char *s);

/* Fault injection for tests: from now on, allocation number n (1 = the next) fails, once; 0 turns
 * it off. ts_alloc_count() tells how many allocations were made since the last call, and
 * ts_alloc_failed() whether the fault was reached. Thread-safe. */
void ts_alloc_fail_at(long n);
long ts_alloc_count(void);
int ts_alloc_failed(void);

#endif
