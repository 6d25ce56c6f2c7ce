/* ts_aero.h: aerodynamic drag and lift at ground attitude, q = 0.5 rho V^2. No wind: the airspeed
 * is the ground speed. Drag acts against the velocity, lift upward through the CG. */
#ifndef TS_AERO_H
#define TS_AERO_H

#include "ts_model.h"

typedef struct ts_aero_forces {
  double drag;       /* [N] magnitude, opposite the velocity */
  double lift;       /* [N] upward */
  double fx, fy;     /* [N] drag resolved in body axes */
} ts_aero_forces;

ts_aero_forces ts_aero_eval(const ts_model *m, double vx, double vy);

#endif
