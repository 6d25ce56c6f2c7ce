/* ts_thrust.h: engine thrust along the body x axis. Each engine gives throttle * Tmax * lapse,
 * where throttle is the fraction of maximum thrust the scenario asks for and lapse follows the
 * aircraft's lapse law (Bartel & Young 2008, physics-notes section 4.1). */
#ifndef TS_THRUST_H
#define TS_THRUST_H

#include "ts_model.h"

/* Thrust lapse T/T0 at Mach number mach and pressure ratio p/p0 for bypass ratio bpr. */
double ts_thrust_lapse_bartel_young(double bpr, double mach, double p_ratio);

/* Thrust [N] of one engine at throttle (0..1) and airspeed v [m/s]. */
double ts_thrust_engine(const ts_model *m, double throttle, double v);

#endif
