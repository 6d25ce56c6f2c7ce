/* ts_brake.h: main-wheel brakes: pedal -> brake force demand, the autobrake's command against time,
 * and what the brakes can hold at standstill (physics-notes-2 3.1-3.4; docs/model.md, B1-B4).
 * The nose wheels are unbraked. A demand is a force, torque / rolling radius, summed over the
 * gear's wheels; what the tyre transmits is decided by ts_tyre_wheel (anti-skid, friction). */
#ifndef TS_BRAKE_H
#define TS_BRAKE_H

#include "ts_model.h"

/* [N] demand of one main gear at full pressure: main_tyres * brake_torque_max / rolling radius. */
double ts_brake_force_max(const ts_aircraft *ac);

/* [N] demand of one main gear at pedal fraction p (0..1): linear from the dead band to full. */
double ts_brake_pedal(const ts_aircraft *ac, double p);

/* The autobrake at time t [s]. Returns 0 when it is off or not yet engaged. Otherwise 1, with *decel
 * the deceleration target [m/s^2] in force now (0 during the delay, rising over the ramp), or,
 * for MAX, *decel = 0 and *pressure the fraction of full pressure (0..1). */
int ts_brake_autobrake(const ts_model *m, double t, double *decel, double *pressure);

/* The next autobrake phase change (engagement, end of delay, end of ramp) strictly after t, or
 * t_end: the integrator stops there so that no step straddles a kink. */
double ts_brake_next_break(const ts_model *m, double t, double t_end);

/* [N] brake demand of each main gear at standstill at time t: the larger of the pedal's and the
 * autobrake's (a LO/MED autobrake holds with its target force m a / 2 a gear, MAX with full). */
void ts_brake_demand_at_rest(const ts_model *m, double t, double *left, double *right);

#endif
