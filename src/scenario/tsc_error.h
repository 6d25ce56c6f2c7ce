/* tsc_error.h: one human-readable error message, "FILE:LINE: [section] key = value: problem". */
#ifndef TSC_ERROR_H
#define TSC_ERROR_H

typedef struct tsc_error {
  char msg[1024];
} tsc_error;

#if defined(__GNUC__)
#define TSC_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#define TSC_PRINTF(a, b)
#endif

/* Sets the message (printf format). Returns -1 so callers can `return tsc_fail(...)`. */
int tsc_fail(tsc_error *err, const char *fmt, ...) TSC_PRINTF(2, 3);

#endif
