/* ts_steer.h: the nose-wheel steering law (physics-notes-2 6, docs/model.md N1-N4).
 *
 *   tiller authority fT(V) = 1 up to tiller_full_speed, linear to 0 at tiller_zero_speed
 *   pedal authority  fP(V) = 1 up to pedal_full_speed, linear to 0 at pedal_zero_speed
 *   command  delta_cmd = clip(fT(V) map(tiller) + fP(V) pedal_steer_max pedal, +/-steer_max)
 *            (or the `steering` schedule in place of the tiller term)
 *   servo    d delta/dt = clip((delta_cmd - delta) / steer_tau, +/-steer_rate)
 * V is the ground speed [m/s]; angles in radians; + = wheel turned right. Pure functions. */
#ifndef TS_STEER_H
#define TS_STEER_H

#include "ts_model.h"

/* Authority 0..1 of the tiller and of the pedals at ground speed v [m/s]. */
double ts_steer_tiller_authority(const ts_aircraft *ac, double v);
double ts_steer_pedal_authority(const ts_aircraft *ac, double v);

/* Wheel angle [rad] the handwheel angle h [rad] asks for at full authority: the aircraft's map,
 * odd in h, held at its last point beyond it. */
double ts_steer_tiller_map(const ts_aircraft *ac, double h);

/* Handwheel angle [rad] whose map is the wheel angle w [rad]: the inverse of ts_steer_tiller_map on
 * its increasing part (the smallest such handwheel angle), odd in w, the last point's handwheel
 * angle for w at or beyond its wheel angle; 0 for w = 0 (inside the dead band). */
double ts_steer_tiller_inverse(const ts_aircraft *ac, double w);

/* The commanded nose-wheel angle [rad] at time t [s] and ground speed v [m/s]. */
double ts_steer_command(const ts_model *m, double t, double v);

/* The servo's slew rate [rad/s] from the achieved angle delta towards the command. */
double ts_steer_slew(const ts_model *m, double cmd, double delta);

/* The nose-wheel angle at time t: under the slewed law (ctl.steer_law = 1) the integrated angle
 * `slewed` [rad], else the `steering` schedule itself. */
double ts_steer_angle(const ts_model *m, double t, double slewed);

#endif
