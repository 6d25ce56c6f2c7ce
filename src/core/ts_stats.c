#include "ts_stats.h"

#include <math.h>
#include <string.h>

void ts_stats_init(ts_stats *st)
{
  memset(st, 0, sizeof *st);
  st->t_stop = -1.0;
}

void ts_stats_add(ts_stats *st, const ts_sample *smp)
{
  st->samples++;
  for (int f = 0; f < TS_FIELD_COUNT; f++)
    if (ts_fields[f].peak)
      st->peak[f] = fmax(st->peak[f], fabs(TS_FIELD_VALUE(smp, f)));
  if (smp->at_rest && st->t_stop < 0.0)
    st->t_stop = smp->s.t;
  st->last = *smp;
}
