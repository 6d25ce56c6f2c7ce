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
  st->peak_r = fmax(st->peak_r, fabs(smp->s.r));
  st->peak_vy = fmax(st->peak_vy, fabs(smp->s.vy));
  st->peak_psi = fmax(st->peak_psi, fabs(smp->s.psi));
  for (int g = 0; g < TS_GEAR_COUNT; g++)
    st->peak_alpha[g] = fmax(st->peak_alpha[g], fabs(smp->alpha[g]));
  if (smp->at_rest && st->t_stop < 0.0)
    st->t_stop = smp->s.t;
  st->last = *smp;
}
