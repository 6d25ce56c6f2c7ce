/* ts_dynamics.h: forces, moments and state derivatives of the 3-DOF ground model
 * (docs/model.md, equations M1-M8 and the Physics II sections). Pure function of the model, the
 * time and the state: the loop between load transfer and tyre forces is solved inside each call
 * with a fixed number of evaluations (docs/model.md, L4), never with state kept between calls. */
#ifndef TS_DYNAMICS_H
#define TS_DYNAMICS_H

#include "ts_aero.h"
#include "ts_model.h"

typedef struct ts_forces {
  double delta;                              /* [rad] nose-wheel angle achieved at this time */
  double delta_cmd;                          /* [rad] nose-wheel angle commanded (ts_steer.h) */
  ts_air air;                                /* wind and air-relative velocity */
  double theta, gamma, h;                    /* [rad, rad, m] pitch, flight-path angle, height (RC1-RC4) */
  double lift_excess;                        /* [N] L + T sin(theta - gamma) - W cos(gamma) */
  int airborne;                              /* 1 once off the ground: no gear forces */
  int rotating;                              /* 1 while the pitch rises */
  double alpha[TS_GEAR_COUNT];               /* [rad] slip angles */
  double fx[TS_GEAR_COUNT], fy[TS_GEAR_COUNT], fz[TS_GEAR_COUNT]; /* [N] wheel axes */
  ts_aero_forces aero;
  double thrust_left, thrust_right;          /* [N] forward thrust */
  double thrust_reverse;                     /* [N] reverse thrust, both engines, acting aft */
  double drag_runway;                        /* [N] contaminant drag, against the velocity */
  double brake[TS_GEAR_COUNT];               /* [N] brake force transmitted, >= 0 */
  double brake_cmd[TS_GEAR_COUNT];           /* [N] brake demand */
  double mu_x[TS_GEAR_COUNT], mu_y[TS_GEAR_COUNT]; /* friction-ellipse axes */
  double slide[TS_GEAR_COUNT];               /* locked-wheel friction / peak */
  double planing[TS_GEAR_COUNT];             /* hydroplaning weight 0..1 */
  int capped[TS_GEAR_COUNT];                 /* anti-skid holding the wheel at its slip target */
  int locked[TS_GEAR_COUNT];                 /* wheel locked (anti-skid off, demand above the peak) */
  int limited[TS_GEAR_COUNT];                /* friction-limited in any way */
  int autobrake;                             /* 1 while engaged */
  double sum_fx, sum_fy;                     /* [N] total force, body axes */
  double sum_mz;                             /* [N m] total yaw moment about the CG, + nose right */
} ts_forces;

typedef struct ts_state_rate {
  double x, y, psi, vx, vy, r;               /* d/dt of the ts_state fields */
  double delta;                              /* d/dt of the slewed nose-wheel angle (0 if it does not slew) */
  double theta, gamma, h;                    /* d/dt of pitch, flight-path angle, height */
} ts_state_rate;

/* The integrator's states beside ts_state: the slewed nose-wheel angle (used when ctl.steer_law =
 * 1; otherwise the schedule holds), the pitch, the flight-path angle and the height (all 0 on the
 * ground before rotation). */
typedef struct ts_extra {
  double delta, theta, gamma, h;             /* [rad, rad, rad, m] */
} ts_extra;

/* Forces at state s (s->t is the time for the control schedules) and the extra states x. */
void ts_dynamics_forces_x(const ts_model *m, const ts_state *s, const ts_extra *x, ts_forces *f);

/* The same with the nose wheel where it is commanded (no slew lag). */
void ts_dynamics_forces(const ts_model *m, const ts_state *s, ts_forces *f);

/* State derivative from the forces: Newton-Euler in the rotating body frame plus kinematics. */
ts_state_rate ts_dynamics_rate(const ts_model *m, const ts_state *s, const ts_forces *f);

#endif
