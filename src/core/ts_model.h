/* ts_model.h: constant model (aircraft, environment, controls, solver) and time-varying state.
 *
 * Units: SI and radians throughout. Body axes x forward, y right (starboard), z down; yaw rate r
 * positive nose-right. Earth axes X north, Y east; heading psi clockwise from X.
 * A ts_model is filled by the scenario layer, completed by ts_model_derive() and then only read:
 * every core function takes (const ts_model *, state). */
#ifndef TS_MODEL_H
#define TS_MODEL_H

#include "ts_fields.h"
#include "ts_schedule.h"

#define TS_G0 9.80665 /* standard gravity [m/s^2] */
#define TS_PI 3.14159265358979323846

typedef enum ts_gear_id { TS_GEAR_NOSE = 0, TS_GEAR_LEFT = 1, TS_GEAR_RIGHT = 2, TS_GEAR_COUNT = 3 } ts_gear_id;

/* Tyre law, chosen per scenario ([aircraft] tyres). */
typedef enum ts_tyre_law {
  TS_TYRE_LINEAR = 0,    /* the paper's Fy = C(Fz) alpha, C the Rankin fit's initial slope; no friction
                            limit across the wheel (a run records where it exceeds one) */
  TS_TYRE_SATURATING = 1 /* Rankin lateral curve with a post-peak floor, scaled to the runway, and a
                            friction ellipse shared with braking (docs/model.md, T1-T4) */
} ts_tyre_law;

/* Runway surface condition ([environment] runway_condition), physics-notes-2 section 2.1. */
typedef enum ts_runway_condition {
  TS_RWY_DRY = 0, TS_RWY_WET, TS_RWY_WET_GROOVED, TS_RWY_STANDING_WATER, TS_RWY_SLUSH,
  TS_RWY_COMPACTED_SNOW, TS_RWY_DRY_SNOW, TS_RWY_ICE, TS_RWY_WET_ICE, TS_RWY_COUNT
} ts_runway_condition;

typedef enum ts_autobrake_mode {
  TS_AUTOBRAKE_OFF = 0, TS_AUTOBRAKE_LO = 1, TS_AUTOBRAKE_MED = 2, TS_AUTOBRAKE_MAX = 3, TS_AUTOBRAKE_COUNT = 4
} ts_autobrake_mode;

/* One autobrake mode: after engagement, nothing for `delay`, then the target rises linearly over
 * `ramp` and is held. decel = 0 means full brake pressure (MAX) instead of a deceleration target. */
typedef struct ts_autobrake_law {
  double decel;                 /* [m/s^2] */
  double delay, ramp;           /* [s] */
} ts_autobrake_law;

typedef enum ts_lapse_law {
  TS_LAPSE_NONE = 0,        /* thrust independent of speed and pressure */
  TS_LAPSE_BARTEL_YOUNG = 1 /* Bartel & Young (2008) take-off lapse in Mach and p/p0 */
} ts_lapse_law;

typedef enum ts_flaps { TS_FLAPS_CLEAN = 0, TS_FLAPS_CONF1F = 1 } ts_flaps;

/* Rankin-type saturating tyre fit, per tyre, Fz per tyre in N. */
typedef struct ts_tyre_fit {
  double fmax_a2, fmax_a1;             /* Fmax = a2 Fz^2 + a1 Fz            [N]   */
  double aopt_a2, aopt_a1, aopt_a0;    /* alpha_opt = a2 Fz^2 + a1 Fz + a0  [deg] */
} ts_tyre_fit;

/* Aircraft type data, from assets/aircraft/<type>.ini. */
typedef struct ts_aircraft {
  double span, length;          /* [m] wing span, overall length (Izz estimate, drawing) */
  double wing_area;             /* [m^2] reference area S */
  double mac;                   /* [m] mean aerodynamic chord */
  double wheelbase;             /* [m] nose gear to main gear, along x */
  double mlg_aft_lemac;         /* [m] main-gear axle aft of the MAC leading edge */
  double half_track;            /* [m] lyM: main gear lateral offset from the centre line */
  double engine_arm;            /* [m] lyE: engine thrust line lateral offset */
  double gyration_ratio;        /* Raymer Rz-bar: Izz = m ((b + L)/4 Rz-bar)^2 */
  int nose_tyres, main_tyres;   /* tyres on the nose gear, on each main gear */
  ts_tyre_fit nose_fit, main_fit;
  double nose_pressure, main_pressure; /* [Pa] tyre inflation pressure (friction, hydroplaning) */
  double nose_tyre_width, main_tyre_width; /* [m] tyre section width (contaminant drag) */
  double main_rolling_radius;   /* [m] loaded radius of a main tyre: brake torque -> force */
  double cg_height;             /* [m] CG above the ground (load transfer) */
  double thrust_height;         /* [m] engine thrust line above the ground */
  double brake_torque_max;      /* [N m] per braked (main) wheel at full pressure */
  double brake_deadband;        /* pedal fraction below which no torque builds */
  double antiskid_slip;         /* wheel slip ratio the anti-skid holds */
  double antiskid_speed_min;    /* [m/s] ground speed below which the anti-skid is off */
  ts_autobrake_law autobrake[TS_AUTOBRAKE_COUNT]; /* indexed by ts_autobrake_mode (OFF unused) */
  double steer_max;             /* [rad] nose-wheel steering authority (tiller) */
  double max_thrust;            /* [N] static sea-level thrust of one engine */
  double bypass_ratio;          /* engine BPR, for the lapse law */
  ts_lapse_law lapse;
  double reverse_fraction;      /* full reverse thrust of one engine, fraction of max_thrust */
  double reverse_speed_min;     /* [m/s] reverse thrust fades to 0 below this ground speed... */
  double reverse_speed_full;    /* [m/s] ...and is full above this one */
  double cl[2], cd[2];          /* ground-attitude lift and drag coefficients per ts_flaps */
  double cd_buildup[2];         /* ground-attitude drag from the aerodynamic build-up, per ts_flaps */
  double cl_alpha;              /* [/rad] lift slope in ground effect, per pitch above the flight path */
  double cd_induced;            /* k of CD = CD_g + k (CL^2 - CL_g^2) when pitched */
  double pitch_rate;            /* [rad/s] default rotation rate */
  double pitch_max;             /* [rad] pitch held after rotation */
  /* lateral-directional aerodynamics (docs/model.md, A1-A4), reference S and span b; body y right,
   * N + nose right; rudder dr + = trailing edge right (nose-right moment) */
  double cy_beta, cn_beta;      /* [/rad] side force and yawing moment per sin(sideslip) */
  double cy_r, cn_r;            /* per r b / (2 V_a) */
  double cy_rudder, cn_rudder;  /* [/rad] per rudder deflection */
  double rudder_max;            /* [rad] rudder travel at and below rudder_full_speed */
  double rudder_full_speed;     /* [m/s] equivalent airspeed above which the limiter cuts travel as 1/V^2 */
  /* nose-wheel steering law (docs/model.md, N1-N4), ground speed */
  ts_schedule tiller_map;       /* handwheel [rad] (t) -> wheel angle [rad] (v), points for >= 0, odd */
  double tiller_full_speed, tiller_zero_speed; /* [m/s] tiller authority 1 up to, 0 from */
  double pedal_steer_max;       /* [rad] nose-wheel angle at full pedal */
  double pedal_full_speed, pedal_zero_speed;   /* [m/s] pedal steering authority 1 up to, 0 from */
  double steer_rate;            /* [rad/s] nose-wheel slew-rate limit */
  double steer_tau;             /* [s] time constant of the steering servo inside the rate limit */
  /* engine failure (docs/model.md, E1-E2) */
  double spool_down;            /* [s] first-order thrust decay after a failure */
  double windmill_cd;           /* windmill drag coefficient on the fan area */
  double fan_area;              /* [m^2] */
  double mass_min, mass_max;    /* [kg] accepted operating masses */
  double cg_min, cg_max;        /* accepted CG range, fraction of MAC */
  /* outline points for pavement margins and clearances (aircraft file [points], 0 when absent) */
  double nose_wheel_span;       /* [m] across the outer edges of the nose tyres */
  double main_wheel_span;       /* [m] across the outer edges of one main gear's tyres */
  double nose_ahead_nlg;        /* [m] nose tip ahead of the nose gear */
  double tail_aft_mlg;          /* [m] tail cone aft of the main-gear axle */
  double wingtip_aft_mlg;       /* [m] wing tips aft of the main-gear axle (at +/- span/2) */
} ts_aircraft;

typedef struct ts_environment {
  double elevation;             /* [m] airport elevation (pressure altitude) */
  double isa_deviation;         /* [K] temperature above ISA */
  double rolling_resistance;    /* muR, dimensionless */
  double gravity;               /* [m/s^2] */
  ts_runway_condition runway;
  double friction;              /* peak tyre-runway friction override (0.02..1); 0 = the condition's */
  double contaminant_depth;     /* [m] water, slush or snow depth, for displacement drag */
  double wind_speed;            /* [m/s] steady wind */
  double wind_from;             /* [rad] direction the wind comes from, clockwise from the sim's X axis */
  ts_schedule gust;             /* [m/s] extra wind speed against time, same direction (default 0) */
} ts_environment;

typedef struct ts_controls {
  ts_schedule steering;         /* nose-wheel angle delta(t) [rad], + = wheel turned right */
  ts_schedule throttle_left;    /* fraction of maximum thrust, 0..1 */
  ts_schedule throttle_right;
  ts_schedule brake_left;       /* brake pedal fraction, 0..1, left main gear */
  ts_schedule brake_right;
  ts_schedule reverse;          /* fraction of full reverse thrust, 0..1, both engines */
  ts_autobrake_mode autobrake;
  double autobrake_from;        /* [s] engagement time */
  ts_schedule rudder;           /* [rad] rudder command, + = nose-right moment (clipped by the limiter) */
  ts_schedule tiller;           /* [rad] handwheel angle, + = right */
  ts_schedule pedals;           /* pedal travel -1..1, + = right (nose-wheel steering) */
  int steer_law;                /* 0: `steering` is the wheel angle, followed exactly (its slopes are
                                   within steer_rate); 1: the wheel angle is a state (ts_sim's 7th, beside ts_state) slewing towards
                                   the command (tiller and pedals, or `steering` steeper than the rate) */
  int steer_tiller;             /* 1: the command is the tiller and pedal law; 0: `steering` (+ pedals) */
  double engine_failure[2];     /* [s] failure time of the left, right engine; < 0: none */
  int nws_off;                  /* 1: nose-wheel steering off, the nose wheel casters (no side force) */
  double rotate_speed;          /* [m/s] true airspeed at which rotation starts; 0: no rotation */
  double pitch_rate;            /* [rad/s] rotation rate */
} ts_controls;

typedef struct ts_solver {
  double rel_tol, abs_tol;      /* GSL odeiv2 error control */
  double slip_speed_min;        /* [m/s] floor on the wheel's rolling speed in the slip angle */
  double roll_speed_eps;        /* [m/s] rolling resistance fades linearly to 0 below this */
  double rest_speed;            /* [m/s] below this, with thrust under breakaway, the aircraft is at rest */
} ts_solver;

typedef struct ts_state {
  double t;                     /* [s] */
  double x, y;                  /* [m] CG position, earth axes (north, east) */
  double psi;                   /* [rad] heading */
  double vx, vy;                /* [m/s] CG velocity, body axes */
  double r;                     /* [rad/s] yaw rate */
} ts_state;

/* Everything the renderer and the CSV need at one output time: the state and every derived
 * quantity worth showing, one member per line of TS_SAMPLE_FIELDS (ts_fields.h), so that nothing
 * downstream calls back into the physics. Gear forces are in wheel axes: fx along the wheel's
 * heading (rolling resistance), fy across it (cornering), fz the normal load. */
#define TS_SAMPLE_MEMBER_STATE(m)
#define TS_SAMPLE_MEMBER_VALUE(m) double m;
#define TS_SAMPLE_MEMBER_GEAR(m) double m[TS_GEAR_COUNT];
#define TS_SAMPLE_MEMBER_MAIN(m) double m[TS_GEAR_COUNT];
#define TS_SAMPLE_MEMBER_FLAG(m) double m;
#define TS_SAMPLE_MEMBER(kind, m, ...) TS_SAMPLE_MEMBER_##kind(m)
typedef struct ts_sample {
  ts_state s;
  TS_SAMPLE_FIELDS(TS_SAMPLE_MEMBER)
  int at_rest;                  /* 1 once the aircraft has stopped and is held by static friction */
  int at_limit[TS_GEAR_COUNT];  /* 1 when the force is friction-limited (anti-skid, locked, ellipse) */
} ts_sample;
#undef TS_SAMPLE_MEMBER
#undef TS_SAMPLE_MEMBER_STATE
#undef TS_SAMPLE_MEMBER_VALUE
#undef TS_SAMPLE_MEMBER_GEAR
#undef TS_SAMPLE_MEMBER_MAIN
#undef TS_SAMPLE_MEMBER_FLAG

typedef struct ts_model {
  ts_tyre_law tyres;            /* default TS_TYRE_SATURATING */
  int load_transfer;            /* 1 (default): nose/main and left/right load transfer; 0: the paper's split */
  int drag_buildup;             /* 1: the configuration's build-up drag (cd_buildup); 0: cd (may be calibrated) */
  int lateral_aero;             /* 1: side force and yawing moment from sideslip, yaw rate and rudder;
                                   0 (ts_model_defaults; the paper's model): none */
  ts_aircraft ac;
  ts_environment env;
  ts_controls ctl;
  ts_solver solver;
  double mass;                  /* [kg] */
  double cg;                    /* CG position, fraction of MAC aft of its leading edge */
  ts_flaps flaps;
  double izz_override;          /* [kg m^2]; 0 = Raymer estimate scaled with mass */
  ts_state initial;
  double duration;              /* [s] */
  double sample_rate;           /* [Hz] output samples */
  const struct ts_pavement *pavement; /* [airport] geometry (ts_pavement.h), NULL: none */
  const struct ts_pavement *runway_area; /* without [airport]: the generated runway's rectangle, for the
                                            gear margins only (no obstacles, no clearances); NULL: none */
  const struct ts_pilot *pilot; /* [pilot] (ts_pilot.h), NULL: the [controls] schedules drive */

  /* derived by ts_model_derive() */
  double lxn, lxm;              /* [m] nose gear ahead of, main gear behind the CG */
  double lym, lye;              /* [m] main-gear and engine lateral arms */
  double izz;                   /* [kg m^2] */
  double rho, pressure, temperature, sound_speed; /* airport atmosphere, SI */
  double cl, cd;                /* coefficients of the selected configuration */
  double static_load[TS_GEAR_COUNT]; /* [N] normal loads at rest (no lift) */
  double cornering_stiffness[TS_GEAR_COUNT]; /* [N/rad] dFy/dalpha of each gear at its static load */
} ts_model;

/* Defaults for the parts a scenario may leave out (environment, solver). Zeroes everything else. */
void ts_model_defaults(ts_model *m);

/* Completes the derived fields. Returns 0, or -1 when the geometry is inconsistent (CG behind
 * the main gear or ahead of the nose gear), in which case the model must not be used. */
int ts_model_derive(ts_model *m);

/* Yaw inertia at mass m_kg from the radius of gyration (physics-notes section 3). */
double ts_model_izz_estimate(const ts_aircraft *ac, double m_kg);

#endif
