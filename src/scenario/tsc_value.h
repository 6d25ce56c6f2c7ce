/* tsc_value.h: parsing of scalar values and control schedules from text. Pure string functions;
 * on failure they write the reason (without file position) into why. */
#ifndef TSC_VALUE_H
#define TSC_VALUE_H

#include <stddef.h>

#include "ts_schedule.h"

/* A finite decimal number such as 62400, -1.5 or 2.5e-3 (no hex, no nan/inf, nothing after it). */
int tsc_parse_number(const char *text, double *out, char *why, size_t cap);

/* A schedule "t:value, t:value, ..." (times in s, >= 0, strictly increasing), or a single number
 * meaning a constant. Values are stored as written; the caller checks their range and converts. */
int tsc_parse_schedule(const char *text, ts_schedule *out, char *why, size_t cap);

/* Allowed values of a number: lo..hi (lo excluded when lo_open), with its unit and meaning. */
typedef struct tsc_range {
  double lo, hi;
  int lo_open;
  const char *unit;    /* "kg", "% MAC", "" */
  const char *what;    /* "aircraft mass" */
} tsc_range;

/* "35400 to 75500 kg" or "more than 0 and at most 3600 s" */
void tsc_range_text(tsc_range r, char *out, size_t cap);

/* A number within r: the one validator behind scenario keys and command-line values alike, so
 * that both give the same words ("frame size out of range; allowed 16 to 7680 px"). */
int tsc_parse_ranged(const char *text, tsc_range r, double *out, char *why, size_t cap);

#endif
