/* ts_aero.h: aerodynamic forces at ground attitude from the air-relative velocity (ts_wind.h),
 * q = 0.5 rho V_a^2. Drag acts against the air-relative velocity, lift upward through the CG.
 * With lateral aerodynamics on (ts_model.lateral_aero), a side force and a yawing moment from the
 * sideslip, the yaw rate and the rudder (physics-notes-2 4.2, docs/model.md A1-A4). */
#ifndef TS_AERO_H
#define TS_AERO_H

#include "ts_model.h"
#include "ts_wind.h"

typedef struct ts_aero_forces {
  double drag;       /* [N] magnitude, opposite the air-relative velocity */
  double lift;       /* [N] upward */
  double fx, fy;     /* [N] drag, plus the side force, in body axes */
  double side;       /* [N] lateral aerodynamic side force, + right (included in fy) */
  double mz;         /* [N m] aerodynamic yawing moment about the CG, + nose right */
  double rudder;     /* [rad] rudder deflection after the speed limiter */
} ts_aero_forces;

/* Drag and lift only, at air-relative body velocity (ua, va) [m/s]. */
ts_aero_forces ts_aero_eval(const ts_model *m, double ua, double va);

/* Lift and drag coefficients at pitch `alpha` [rad] above the flight path (0 on the ground before
 * rotation: exactly the configuration's cl, cd): CL = cl + cl_alpha alpha,
 * CD = cd + cd_induced (CL^2 - cl^2) (physics-notes-2 7.4). */
void ts_aero_coefficients(const ts_model *m, double alpha, double *cl, double *cd);

/* Rudder travel limit [rad] at equivalent airspeed eas [m/s]: rudder_max up to rudder_full_speed,
 * then rudder_max (rudder_full_speed / eas)^2 (the limiter's 1/V^2 law, physics-notes-2 4.3). */
double ts_aero_rudder_limit(const ts_model *m, double eas);

/* Everything: drag, lift, side force and yawing moment at yaw rate r [rad/s] with the rudder
 * command rudder_cmd [rad] (clipped to the limit at this airspeed). */
ts_aero_forces ts_aero_full(const ts_model *m, const ts_air *air, double r, double rudder_cmd);

/* The same at pitch alpha [rad] above the flight path (rotation and climb). */
ts_aero_forces ts_aero_pitched(const ts_model *m, const ts_air *air, double r, double rudder_cmd, double alpha);

#endif
