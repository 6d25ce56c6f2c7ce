/* tsc_outline.h: reads an aircraft silhouette file (assets/aircraft/<type>_outline.ini). */
#ifndef TSC_OUTLINE_H
#define TSC_OUTLINE_H

#include "ts_outline.h"
#include "tsc_error.h"

/* Returns 0, or -1 with a file:line message (bad numbers, fewer than 3 points, a part that is
 * not convex, too many parts or points). */
int tsc_outline_load(const char *path, ts_outline *out, tsc_error *err);

#endif
