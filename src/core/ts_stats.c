#include "ts_stats.h"

#include <math.h>
#include <string.h>

const char *const ts_event_names[] = { "brakes_on", "autobrake_engaged", "friction_limit", "friction_exceeded",
                                       "hydroplaning", "stop", "engine_failure", "rotation", "lift_off", NULL };

void ts_stats_init(ts_stats *st)
{
  memset(st, 0, sizeof *st);
  st->t_stop = -1.0;
  for (int g = 0; g < TS_GEAR_COUNT; g++)
    st->exceed_t[g] = -1.0;
}

/* Records (kind, gear) once. */
static void event(ts_stats *st, const ts_sample *smp, ts_event_kind kind, int gear, double value)
{
  const unsigned long long bit = 1ull << (kind * (TS_GEAR_COUNT + 1) + (gear + 1));
  if ((st->seen & bit) || st->nevents >= TS_STATS_MAX_EVENTS)
    return;
  st->seen |= bit;
  st->events[st->nevents++] = (ts_event){ smp->s.t, kind, gear, value, st->distance, smp->airspeed };
}

void ts_stats_add(ts_stats *st, const ts_sample *smp)
{
  const double t = smp->s.t;
  if (st->samples > 0)
    st->distance += hypot(smp->s.x - st->last.s.x, smp->s.y - st->last.s.y);
  st->samples++;
  ts_excursion_add(&st->pavement, smp);
  for (int f = 0; f < TS_FIELD_COUNT; f++)
    if (ts_fields[f].peak)
      st->peak[f] = fmax(st->peak[f], fabs(TS_FIELD_VALUE(smp, f)));
  st->peak_decel = fmax(st->peak_decel, smp->decel);
  for (int g = 0; g < TS_GEAR_COUNT; g++)
    st->peak_use[g] = fmax(st->peak_use[g], smp->use[g]);
  if (smp->brake_cmd[TS_GEAR_LEFT] > 0.0 || smp->brake_cmd[TS_GEAR_RIGHT] > 0.0)
    event(st, smp, TS_EVENT_BRAKES_ON, -1, 0.0);
  if (smp->autobrake)
    event(st, smp, TS_EVENT_AUTOBRAKE, -1, 0.0);
  for (int g = 0; g < TS_GEAR_COUNT; g++) {
    if (smp->at_limit[g])
      event(st, smp, TS_EVENT_FRICTION_LIMIT, g, smp->use[g]);
    if (smp->use[g] > 1.0 + TS_FRICTION_TOLERANCE) {
      if (st->exceed_t[g] < 0.0)
        st->exceed_t[g] = t;
      event(st, smp, TS_EVENT_FRICTION_EXCEEDED, g, smp->use[g]);
    }
    if (smp->planing[g] >= 0.5)
      event(st, smp, TS_EVENT_HYDROPLANING, g, hypot(smp->s.vx, smp->s.vy));
  }
  if (smp->engine_out_left)
    event(st, smp, TS_EVENT_ENGINE_FAILURE, TS_GEAR_LEFT, hypot(smp->s.vx, smp->s.vy));
  if (smp->engine_out_right)
    event(st, smp, TS_EVENT_ENGINE_FAILURE, TS_GEAR_RIGHT, hypot(smp->s.vx, smp->s.vy));
  if (smp->pitch > 0.0)
    event(st, smp, TS_EVENT_ROTATION, -1, hypot(smp->s.vx, smp->s.vy));
  if (smp->airborne)
    event(st, smp, TS_EVENT_LIFT_OFF, -1, hypot(smp->s.vx, smp->s.vy));
  if (!smp->at_rest)
    st->moved = 1;
  else if (st->moved && st->t_stop < 0.0) {
    st->t_stop = t;
    st->stop_distance = st->distance;
    event(st, smp, TS_EVENT_STOP, -1, st->distance);
  }
  st->last = *smp;
}

int ts_stats_exceeded(const ts_stats *st)
{
  for (int g = 0; g < TS_GEAR_COUNT; g++)
    if (st->exceed_t[g] >= 0.0)
      return 1;
  return 0;
}
