/* ts_gear.h: landing-gear geometry, normal loads and per-gear kinematics.
 * Gear contact points relative to the CG, body axes: nose (+lxN, 0), left main (-lxM, -lyM),
 * right main (-lxM, +lyM). */
#ifndef TS_GEAR_H
#define TS_GEAR_H

#include "ts_model.h"

/* Normal loads [N] on nose, left and right gear from the static moment balance about the CG with
 * the weight reduced by lift [N]; the mains share equally (no roll, paper's assumption). Loads
 * never go negative: past lift-off they are all zero. */
void ts_gear_loads(const ts_model *m, double lift, double fz[TS_GEAR_COUNT]);

/* Heading of each gear's wheel relative to the body x axis [rad]: delta on the nose, 0 on the mains. */
double ts_gear_wheel_angle(ts_gear_id g, double delta);

/* Velocity of gear g's contact point [m/s] in body axes (u forward, v right). */
void ts_gear_velocity(const ts_model *m, ts_gear_id g, const ts_state *s, double *u, double *v);

/* Slip angle [rad] of a wheel with heading angle wheel (body axes) and contact velocity (u, v).
 * The rolling speed is floored at speed_min [m/s] so that alpha stays finite and tends to a lateral
 * damper as the aircraft stops (docs/model.md, low-speed treatment). */
double ts_gear_slip(double wheel, double u, double v, double speed_min, double *u_wheel);

#endif
