/* tsc_pilot.h: a scenario's [pilot] section (docs/scenarios.md): the path the pilot follows, its
 * target speed, technique and the law's parameters, into a ts_pilot (ts_pilot.h).
 *
 *   path = x:y, x:y, ...      metres in sim axes, at least 2 points; or taxiway:REF / runway:REF,
 *                             the [airport] centreline with that ref, in the order it is drawn
 *   speed = 5 | s:v, s:v      target ground speed [m/s], a number or a schedule over the distance
 *                             along the path [m]
 *   technique = cockpit_over_centreline (default) | oversteer
 *   lookahead_time [s], lookahead_min [m], rate [Hz], steer_rate [deg/s], speed_gain [1/s],
 *   accel_max [m/s^2], throttle_max [%]: the law's parameters (docs/model.md P1-P6) */
#ifndef TSC_PILOT_H
#define TSC_PILOT_H

#include "ts_pavement.h"
#include "ts_pilot.h"
#include "tsc_error.h"
#include "tsc_ini.h"

/* Keys of [pilot], NULL-terminated, and those that may continue on indented lines. */
extern const char *const tsc_pilot_keys[];
extern const char *const tsc_pilot_multiline[];

/* Reads [pilot] into p (finished). pv may be NULL (no [airport]: named paths are refused). Returns
 * 0 when the section is absent, 1 when read, -1 with err naming the line. */
int tsc_pilot_read(tsc_ini *ini, const ts_pavement *pv, ts_pilot *p, tsc_error *err);

/* With a [pilot], [controls] may not set steering, thrust or brakes (autobrake and reverse stay).
 * Returns 0, or -1 naming the first such key. */
int tsc_pilot_check_controls(tsc_ini *ini, tsc_error *err);

#endif
