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

#endif
