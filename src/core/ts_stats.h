/* ts_stats.h: running key figures of a trajectory (peaks, final state), fed one sample at a time. */
#ifndef TS_STATS_H
#define TS_STATS_H

#include <stddef.h>

#include "ts_model.h"

typedef struct ts_stats {
  size_t samples;
  double peak_r;                    /* [rad/s] max |r| */
  double peak_vy;                   /* [m/s] max |vy| */
  double peak_psi;                  /* [rad] max |psi| */
  double peak_alpha[TS_GEAR_COUNT]; /* [rad] max |alpha| per gear */
  double t_stop;                    /* [s] time the aircraft came to rest, < 0 if it did not */
  ts_sample last;
} ts_stats;

void ts_stats_init(ts_stats *st);
void ts_stats_add(ts_stats *st, const ts_sample *smp);

#endif
