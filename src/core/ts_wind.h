/* ts_wind.h: the air's motion relative to the ground and the aircraft's air-relative velocity
 * (physics-notes-2 4.1, docs/model.md W1-W3). The wind is meteorological: it comes FROM
 * env.wind_from (clockwise from the sim's X axis) at env.wind_speed plus the gust schedule.
 * Pure: a function of the model, the time and the state. */
#ifndef TS_WIND_H
#define TS_WIND_H

#include "ts_model.h"

typedef struct ts_air {
  double wind;             /* [m/s] wind speed at this time (steady + gust) */
  double wx, wy;           /* [m/s] velocity of the air, body axes (x forward, y right) */
  double ua, va;           /* [m/s] aircraft velocity relative to the air, body axes */
  double speed;            /* [m/s] true airspeed V_a = |(ua, va)| */
  double beta;             /* [rad] sideslip atan2(va, ua): + when the relative wind comes from the right */
  double headwind;         /* [m/s] W cos(wind_from - psi), + on the nose */
  double crosswind;        /* [m/s] W sin(wind_from - psi), + from the right */
} ts_air;

ts_air ts_wind_air(const ts_model *m, const ts_state *s);

#endif
