/* ts_dynamics.h: forces, moments and state derivatives of the 3-DOF ground model
 * (docs/model.md, equations M1-M8). Pure function of the model, the time and the state. */
#ifndef TS_DYNAMICS_H
#define TS_DYNAMICS_H

#include "ts_aero.h"
#include "ts_model.h"

typedef struct ts_forces {
  double delta;                              /* [rad] steering angle at this time */
  double alpha[TS_GEAR_COUNT];               /* [rad] slip angles */
  double fx[TS_GEAR_COUNT], fy[TS_GEAR_COUNT], fz[TS_GEAR_COUNT]; /* [N] wheel axes */
  ts_aero_forces aero;
  double thrust_left, thrust_right;          /* [N] */
  double sum_fx, sum_fy;                     /* [N] total force, body axes */
  double sum_mz;                             /* [N m] total yaw moment about the CG, + nose right */
} ts_forces;

typedef struct ts_state_rate {
  double x, y, psi, vx, vy, r;               /* d/dt of the ts_state fields */
} ts_state_rate;

/* Forces at state s (s->t is the time for the control schedules). */
void ts_dynamics_forces(const ts_model *m, const ts_state *s, ts_forces *f);

/* State derivative from the forces: Newton-Euler in the rotating body frame plus kinematics. */
ts_state_rate ts_dynamics_rate(const ts_model *m, const ts_state *s, const ts_forces *f);

#endif
