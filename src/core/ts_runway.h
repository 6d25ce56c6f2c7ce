/* ts_runway.h: runway condition -> the friction the tyres see, hydroplaning and contaminant drag
 * (physics-notes-2 section 2; docs/model.md, R1-R6). Speeds in m/s and pressures in Pa at this
 * interface; the published fits inside are written in knots and psi, as their sources print them.
 * Speed is the aircraft's ground speed (14 CFR 25.109(c) uses true ground speed). */
#ifndef TS_RUNWAY_H
#define TS_RUNWAY_H

#include "ts_model.h"

#define TS_KT 0.514444      /* [m/s] per knot */
#define TS_PSI 6894.757     /* [Pa] per psi */

/* Scenario names of the conditions, indexed by ts_runway_condition, NULL-terminated. */
extern const char *const ts_runway_names[];

/* What a tyre can transmit on a surface at one speed. */
typedef struct ts_surface {
  double mu_peak;   /* peak braking friction mu_B,max: the friction ellipse's x axis */
  double mu_brake;  /* airplane braking coefficient with anti-skid, mu_B,eff (<= mu_peak) */
  double slide;     /* locked-wheel friction / mu_peak: the slide ratio r(V) */
  double lateral;   /* factor on the Rankin fit's Fmax (1 on a dry runway) */
  double floor;     /* post-peak lateral floor k_sl, fraction of the (scaled) Fmax */
  double planing;   /* hydroplaning weight 0..1: 0 below V_P - 5 kt, 1 above V_P + 5 kt */
} ts_surface;

/* ICAO runway condition code (RCAM) 0..6; compacted snow is 4 at or below -15 C (oat [K]), else 3. */
int ts_runway_rwycc(ts_runway_condition c, double oat);

/* Dry peak braking friction at ground speed v [m/s] and tyre pressure p [Pa] (ESDU-type fit, written
 * in the fit's own units: 0.912 (1 - 0.0011 p_psi) - 0.00079 V_kt, the conversions inside). */
double ts_runway_mu_dry(double v, double p);

/* 14 CFR 25.109(c) wet maximum tyre-to-ground braking coefficient at ground speed v [m/s] and tyre
 * pressure p [Pa], interpolated linearly between the rule's 50, 100, 200 and 300 psi lines (clamped
 * to them), the speed clamped to the rule's 0..200 kt. */
double ts_runway_mu_wet(double v, double p);

/* Hydroplaning speed [m/s] (Horne): 9 sqrt(p_psi) kt for a rotating tyre, 7.7 sqrt(p_psi) kt
 * for a non-rotating one (spin_up, touchdown). */
double ts_runway_planing_speed(double p, int spin_up);

/* Friction of condition c at ground speed v for a tyre at pressure p; friction > 0 overrides the
 * condition's peak (constant with speed, no hydroplaning drop) and keeps its anti-skid efficiency,
 * slide ratio and floor. oat [K] selects the compacted-snow code. */
ts_surface ts_runway_surface(ts_runway_condition c, double friction, double oat, double v, double p);

/* Contaminant density [kg/m^3] (0 for conditions without displacement drag) and the default
 * depth [m] a scenario gets when it names none. */
double ts_runway_density(ts_runway_condition c);
double ts_runway_default_depth(ts_runway_condition c);

/* Displacement drag [N] of one tyre of width b [m] at pressure p in depth d [m]:
 * 0.75 * 0.5 rho_c V^2 b d, times (V_P / V)^2 above the tyre's hydroplaning speed. */
double ts_runway_displacement_drag(ts_runway_condition c, double d, double v, double p, double b);

/* Total contaminant drag [N] of model m at ground speed v: every tyre's displacement drag plus
 * spray impingement on the airframe (0.75 x the nose gear's displacement drag). */
double ts_runway_contaminant_drag(const ts_model *m, double v);

#endif
