/* ts_stats.h: running key figures of a trajectory (peaks, final state), fed one sample at a time.
 * The peaks are those of the fields with a summary key in TS_SAMPLE_FIELDS (ts_fields.h). */
#ifndef TS_STATS_H
#define TS_STATS_H

#include <stddef.h>

#include "ts_model.h"

typedef struct ts_stats {
  size_t samples;
  double peak[TS_FIELD_COUNT];      /* max |value| per field row (SI); 0 for rows without a peak */
  double t_stop;                    /* [s] time the aircraft came to rest, < 0 if it did not */
  ts_sample last;
} ts_stats;

void ts_stats_init(ts_stats *st);
void ts_stats_add(ts_stats *st, const ts_sample *smp);

#endif
