/* ts_excursion.h: pavement margins, obstacle clearances and path cross-track errors of a sample,
 * and their run summary (docs/model.md, "Margins", E1-E4).
 *
 * Per sample (ts_excursion_sample, called by ts_sim_sample_at): each gear's margin is the signed
 * distance of its tyres' outer edges to the pavement's edge (the smaller of the two edges
 * +/- wheel_span/2 across the gear; + on the pavement, - off it); the wing tips, nose and tail
 * clearances are their distances to the nearest obstacle; the cross-track errors are the signed
 * distances of the nose gear and of the main-gear midpoint from the pilot's path (+ right of it).
 * NaN where the scenario has no [airport] (margins, clearances) or no [pilot] (cross-track).
 *
 * The summary (ts_excursion_add) is a fold over the samples in time order: a pure function of the
 * trajectory. An excursion is a sample whose gear margin is negative after one that was not. */
#ifndef TS_EXCURSION_H
#define TS_EXCURSION_H

#include "ts_model.h"

#define TS_EXCURSION_MAX 16

typedef enum ts_clear_point {
  TS_CLEAR_WINGTIP_LEFT = 0, TS_CLEAR_WINGTIP_RIGHT, TS_CLEAR_NOSE, TS_CLEAR_TAIL, TS_CLEAR_COUNT
} ts_clear_point;

/* Summary names of the clearance points, indexed by ts_clear_point. */
extern const char *const ts_clear_names[];

typedef struct ts_excursion_event {
  int gear;                       /* ts_gear_id */
  double t;                       /* [s] first sample off the pavement */
  double x, y;                    /* [m] the gear's position then (sim axes) */
} ts_excursion_event;

typedef struct ts_excursion {
  double lxn, lxm, lym;           /* [m] gear arms, from the model */
  int has_pavement, has_obstacles, has_path;
  double min_margin[TS_GEAR_COUNT];
  double min_margin_t[TS_GEAR_COUNT];      /* [s] where it happened */
  double min_clearance[TS_CLEAR_COUNT];
  double max_cross_track_nose, max_cross_track_main; /* [m] |.| */
  int nevents;
  ts_excursion_event events[TS_EXCURSION_MAX];
  int off[TS_GEAR_COUNT];         /* the gear was off the pavement at the previous sample */
} ts_excursion;

/* Margins, clearances and cross-track errors of state s into out (the fields margin, clear_*, xtrack_*). */
/* The pavement the gear margins are taken against: the [airport]'s, else the generated runway's
 * rectangle (m->runway_area), else NULL (no margins). */
const struct ts_pavement *ts_excursion_pavement(const ts_model *m);

void ts_excursion_sample(const ts_model *m, const ts_state *s, ts_sample *out);

void ts_excursion_init(ts_excursion *ex, const ts_model *m);
void ts_excursion_add(ts_excursion *ex, const ts_sample *smp);

#endif
