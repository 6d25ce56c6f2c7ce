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

/* Reverse thrust [N], a magnitude acting aft, of one engine at `fraction` (0..1) of full reverse
 * and ground speed v [m/s]: fraction * reverse_fraction * Tmax, faded linearly to zero between
 * reverse_speed_full and reverse_speed_min (physics-notes-2 3.5: ram drag goes, re-ingestion). */
double ts_thrust_reverse(const ts_model *m, double fraction, double v);

/* Thrust [N] of engine e (0 left, 1 right) at time t, given what it would give running (`running`)
 * and the dynamic pressure q [Pa]: after its failure time (ctl.engine_failure[e] >= 0) it decays
 * to the windmill drag with the spool-down time constant (physics-notes-2 5.1, docs/model.md E1):
 *   T = T_wm + (running - T_wm) exp(-(t - t_f) / spool_down),  T_wm = -windmill_cd q fan_area */
double ts_thrust_failed(const ts_model *m, int e, double t, double running, double q);

/* 1 when engine e has failed by time t [s]. */
int ts_thrust_engine_out(const ts_model *m, int e, double t);

#endif
