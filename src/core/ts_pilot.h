/* ts_pilot.h: a pilot that follows a path on the ground: pure-pursuit steering (a wanted nose-wheel
 * angle, turned into a handwheel angle through the steering law's map and authority, or given to the
 * nose wheel directly) and speed hold with thrust and brakes (docs/model.md, "Pilot", P1-P6).
 *
 * The pilot samples the state at `rate` and holds its commands until the next look (a zero-order
 * hold, like a person's reaction), so the dynamics between looks are smooth. It sees the path only
 * up to its lookahead. Techniques:
 *   cockpit_over_centreline: pursuit from the nose gear (which stands in for the cockpit a few
 *     metres ahead of it): the nose wheel is pointed at the goal point, so the nose gear follows
 *     the line and the main gear cuts inside in a turn;
 *   oversteer: classic pure pursuit from the main-gear midpoint, delta = atan(2 l sin(eta) / Ld):
 *     the main gear follows the line and the nose gear swings past it (judgemental oversteering).
 * Units SI and radians; positions in sim axes (ts_state's X, Y). */
#ifndef TS_PILOT_H
#define TS_PILOT_H

#include "ts_model.h"

#define TS_PILOT_MAX_POINTS 512

typedef enum ts_technique { TS_TECH_COCKPIT = 0, TS_TECH_OVERSTEER = 1 } ts_technique;

/* What the pilot's steering order drives (docs/model.md P6): the tiller (handwheel) through the
 * steering law N1-N3 (authority fade, servo slew), or the nose-wheel angle itself (`steering`,
 * followed exactly: an idealised nose-wheel controller with no fade). */
typedef enum ts_steer_with { TS_STEER_WITH_TILLER = 0, TS_STEER_WITH_NOSE_WHEEL = 1 } ts_steer_with;

typedef struct ts_pilot {
  int n;                                  /* path vertices, >= 2 */
  double x[TS_PILOT_MAX_POINTS], y[TS_PILOT_MAX_POINTS]; /* [m] sim axes */
  double s[TS_PILOT_MAX_POINTS];          /* [m] distance along the path at each vertex */
  ts_schedule speed;                      /* target ground speed [m/s] against distance along the path [m] */
  ts_technique technique;
  ts_steer_with steer_with;               /* default TS_STEER_WITH_TILLER */
  double lookahead_time;                  /* [s] Ld = max(lookahead_min, lookahead_time * V) */
  double lookahead_min;                   /* [m] */
  double rate;                            /* [Hz] looks per second */
  double steer_rate;                      /* [rad/s] largest change of the nose-wheel command */
  double speed_gain;                      /* [1/s] a_cmd = speed_gain (V_target - V) */
  double accel_max;                       /* [m/s^2] |a_cmd| limit */
  double throttle_max;                    /* fraction of maximum thrust per engine */
} ts_pilot;

/* What the pilot remembers between looks. */
typedef struct ts_pilot_memory {
  double progress;                        /* [m] path distance of the reference point */
  double delta;                           /* [rad] last nose-wheel command */
} ts_pilot_memory;

typedef struct ts_pilot_cmd {
  double delta;                           /* [rad] nose-wheel angle wanted, + right */
  double tiller;                          /* [rad] handwheel angle asking for delta through the law (P6) */
  double throttle;                        /* both engines, 0..1 */
  double brake;                           /* pedal fraction, both mains, 0..1 */
  double target_speed;                    /* [m/s] */
  double goal_x, goal_y;                  /* [m] the pursuit's goal point */
} ts_pilot_cmd;

/* Defaults of the law's parameters (docs/model.md P1-P6); the path and speed are left empty. */
void ts_pilot_defaults(ts_pilot *p);

/* Fills p->s from the vertices. Returns 0, or -1 when a segment has zero length. */
int ts_pilot_finish(ts_pilot *p);

/* Point (x, y) [m, sim axes] at path distance s [m] (extended straight past both ends). */
void ts_pilot_point(const ts_pilot *p, double s, double *x, double *y);

/* Nearest point of the path to (x, y) [m] among path distances [s_lo, s_hi] [m]: returns its distance
 * along the path [m]; *offset (may be NULL) the signed distance from the path [m], + to its right. */
double ts_pilot_project(const ts_pilot *p, double x, double y, double s_lo, double s_hi, double *offset);

/* One look at state s: the commands, with mem updated (progress, last delta); dt [s] the time since
 * the previous look (0 at the first). */
void ts_pilot_look(const ts_model *m, const ts_pilot *p, const ts_state *s, double dt, ts_pilot_memory *mem,
                   ts_pilot_cmd *out);

/* Earth (sim) position of body point (bx forward, by right) [m] relative to the CG. */
void ts_body_point(const ts_state *s, double bx, double by, double *x, double *y);

#endif
