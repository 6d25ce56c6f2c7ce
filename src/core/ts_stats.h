/* ts_stats.h: running key figures of a trajectory (peaks, stop, events, final state), fed one
 * sample at a time. Fixed size: no allocation. The |value| peaks are those of the fields with a
 * summary key in TS_SAMPLE_FIELDS (ts_fields.h). */
#ifndef TS_STATS_H
#define TS_STATS_H

#include <stddef.h>

#include "ts_excursion.h"
#include "ts_model.h"

typedef enum ts_event_kind {
  TS_EVENT_BRAKES_ON = 0,         /* first brake demand on either main gear */
  TS_EVENT_AUTOBRAKE = 1,         /* the autobrake engages */
  TS_EVENT_FRICTION_LIMIT = 2,    /* a gear's force first becomes friction-limited */
  TS_EVENT_FRICTION_EXCEEDED = 3, /* a gear's force first exceeds the friction bound (linear tyres) */
  TS_EVENT_HYDROPLANING = 4,      /* a gear's tyres pass their hydroplaning speed */
  TS_EVENT_STOP = 5,              /* the aircraft comes to rest after moving */
  TS_EVENT_ENGINE_FAILURE = 6,    /* an engine fails (gear holds TS_GEAR_LEFT or TS_GEAR_RIGHT: its side) */
  TS_EVENT_ROTATION = 7,          /* the pitch starts to rise at rotate_speed */
  TS_EVENT_LIFT_OFF = 8,          /* the gear leaves the ground */
  TS_EVENT_KINDS = 9
} ts_event_kind;

/* Names of the kinds, indexed by ts_event_kind, for the summary. */
extern const char *const ts_event_names[];

typedef struct ts_event {
  double t;                       /* [s] sample time */
  ts_event_kind kind;
  int gear;                       /* ts_gear_id, or -1 */
  double value;                   /* friction use (limit, exceeded), ground speed [m/s] (hydroplaning,
                                     engine failure, rotation, lift-off), distance along the path [m]
                                     (stop), 0 otherwise */
  double distance;                /* [m] along the path at the event */
  double airspeed;                /* [m/s] true airspeed at the event */
} ts_event;

#define TS_STATS_MAX_EVENTS 16
#define TS_FRICTION_TOLERANCE 1e-9  /* use above 1 + this exceeds the bound */

typedef struct ts_stats {
  size_t samples;
  double peak[TS_FIELD_COUNT];      /* max |value| per field row (SI); 0 for rows without a peak */
  double peak_decel;                /* [m/s^2] max deceleration along the path (0 if it never slows) */
  double peak_use[TS_GEAR_COUNT];   /* max friction use per gear */
  double distance;                  /* [m] along the CG path so far (sum of chords between samples) */
  double t_stop;                    /* [s] time the aircraft came to rest after moving, < 0 if it did not */
  double stop_distance;             /* [m] path distance at t_stop */
  double exceed_t[TS_GEAR_COUNT];   /* [s] first sample over the friction bound per gear, < 0 if none */
  int nevents;
  ts_event events[TS_STATS_MAX_EVENTS];
  int moved;                        /* some sample was not at rest */
  unsigned long long seen;          /* events already recorded, one bit per (kind, gear) */
  ts_sample last;
  ts_excursion pavement;            /* margins, clearances, cross-track (ts_excursion_init sets it up) */
} ts_stats;

void ts_stats_init(ts_stats *st);
void ts_stats_add(ts_stats *st, const ts_sample *smp);

/* 1 when some gear went over the friction bound (a linear-law run): st->exceed_t says when. */
int ts_stats_exceeded(const ts_stats *st);

#endif
