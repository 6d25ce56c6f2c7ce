/* ts_fields.h: every quantity of a trajectory sample, once (in the manner of MuJoCo's mjxmacro.h).
 *
 * From this one list come: the members of ts_sample (ts_model.h), its interpolation
 * (ts_trajectory_at), the CSV header and rows (tso_csv), the strip-chart and plot channels
 * (tsv_charts, taxisim plot), the chart names a scenario accepts ([render] charts) and the peaks
 * of the summary (ts_stats, tso_summary). Adding a quantity is one line here plus the code that
 * computes it (ts_sim_sample_at).
 *
 *   F(kind, member, csv, csv_unit, scale, unit, chart, speed, color, peak, text)
 *     kind      STATE: a member of ts_state (integrated), VALUE: a double, GEAR: one double per
 *               gear, nose, left, right (names get _n, _l, _r), MAIN: the same member, its two
 *               main gears only (the nose has no brakes), FLAG: a double that is 0 or 1, held from
 *               the earlier sample rather than interpolated
 *     csv       CSV column stem, or NULL: not in the CSV; the column is csv[_gear]_csv_unit
 *     csv_unit  the unit as spelled in the column name ("deg", "mps", "N")
 *     scale     SI -> the CSV and display unit (180/pi for degrees, 1 otherwise)
 *     unit      display unit after scaling
 *     chart     strip chart / plot channel stem, or NULL: not a channel
 *     speed     1: a speed, shown in knots with --units aviation
 *     color     chart line colour 0xRRGGBBAA; for GEAR and MAIN fields three, (nose, left, right)
 *     peak      summary key of the run's peak |value| (in `unit`), or NULL
 *     text      what it is, with its sign convention
 * The order is the CSV column order; new CSV columns go at the end of the table so that the
 * columns before them keep their place. */
#ifndef TS_FIELDS_H
#define TS_FIELDS_H

#include <stddef.h>

#define TS_RAD2DEG (180.0 / 3.14159265358979323846) /* the same double as 180.0 / TS_PI */

#define TS_SAMPLE_FIELDS(F)                                                                                       \
  F(STATE, t, "t", "s", 1.0, "s", NULL, 0, 0u, NULL, "time since the start")                                     \
  F(STATE, x, "x", "m", 1.0, "m", NULL, 0, 0u, NULL, "CG position, north")                                       \
  F(STATE, y, "y", "m", 1.0, "m", NULL, 0, 0u, NULL, "CG position, east")                                        \
  F(STATE, psi, "psi", "deg", TS_RAD2DEG, "deg", "psi", 0, 0xff9a1fffu, "abs_psi_deg",                         \
    "heading, clockwise from north")                                                                              \
  F(STATE, vx, "vx", "mps", 1.0, "m/s", "vx", 1, 0x22d3ffffu, NULL, "CG velocity forward (body x)")            \
  F(STATE, vy, "vy", "mps", 1.0, "m/s", "vy", 1, 0x9fe6ffffu, "abs_vy_mps", "CG velocity to the right (body y)") \
  F(STATE, r, "r", "degps", TS_RAD2DEG, "deg/s", "r", 0, 0xffd83dffu, "abs_yaw_rate_degps",                    \
    "yaw rate, + nose right")                                                                                     \
  F(VALUE, delta, "delta", "deg", TS_RAD2DEG, "deg", "delta", 0, 0xffffffffu, NULL,                           \
    "nose-wheel angle, + wheel turned right")                                                                     \
  F(GEAR, alpha, "alpha", "deg", TS_RAD2DEG, "deg", "alpha", 0, (0xff4fd8ffu, 0xb8f05affu, 0x7ae2a0ffu), "abs_slip_deg",                   \
    "slip angle, + when the tyre force is to the wheel's right")                                                  \
  F(GEAR, fx, "fx", "N", 1.0, "N", NULL, 0, (0u, 0u, 0u), NULL, "tyre force along the wheel (rolling resistance)")       \
  F(GEAR, fy, "fy", "N", 1.0, "N", NULL, 0, (0u, 0u, 0u), NULL, "tyre force across the wheel (cornering), + right")      \
  F(GEAR, fz, "fz", "N", 1.0, "N", NULL, 0, (0u, 0u, 0u), NULL, "normal load")                                           \
  F(VALUE, drag, "drag", "N", 1.0, "N", NULL, 0, 0u, NULL, "aerodynamic drag, against the velocity")            \
  F(VALUE, lift, "lift", "N", 1.0, "N", NULL, 0, 0u, NULL, "aerodynamic lift")                                  \
  F(VALUE, thrust_left, "thrust_l", "N", 1.0, "N", NULL, 0, 0u, NULL, "thrust of the left engine")             \
  F(VALUE, thrust_right, "thrust_r", "N", 1.0, "N", NULL, 0, 0u, NULL, "thrust of the right engine")           \
  F(VALUE, throttle_left, NULL, "", 100.0, "%", NULL, 0, 0u, NULL, "thrust setting, left engine, of maximum")  \
  F(VALUE, throttle_right, NULL, "", 100.0, "%", NULL, 0, 0u, NULL, "thrust setting, right engine, of maximum") \
  F(GEAR, gear_u, NULL, "", 1.0, "m/s", NULL, 1, (0u, 0u, 0u), NULL, "contact-point velocity forward (body x)")          \
  F(GEAR, gear_v, NULL, "", 1.0, "m/s", NULL, 1, (0u, 0u, 0u), NULL, "contact-point velocity to the right (body y)") \
  F(MAIN, brake, "brake", "N", 1.0, "N", "brake", 0, (0u, 0xff6b6bffu, 0xffa07affu), NULL,                       \
    "brake force transmitted, against the rolling direction")                                                     \
  F(MAIN, brake_cmd, "brake_cmd", "N", 1.0, "N", NULL, 0, (0u, 0u, 0u), NULL,                                    \
    "brake demand (pedal or autobrake): brake torque / rolling radius")                                           \
  F(MAIN, slip, "slip", "ratio", 1.0, "", "slip", 0, (0u, 0xe0a0ffffu, 0xa0c0ffffu), NULL,                       \
    "wheel slip ratio: 0 free rolling, 1 locked")                                                                 \
  F(GEAR, use, "use", "ratio", 1.0, "", "use", 0, (0xff4fd8ffu, 0xb8f05affu, 0x7ae2a0ffu), NULL,                  \
    "friction use: the friction-ellipse norm of the tyre force, 1 at the limit")                                  \
  F(GEAR, flim, "flim", "N", 1.0, "N", NULL, 0, (0u, 0u, 0u), NULL, "friction limit along the tyre force's direction") \
  F(VALUE, thrust_reverse, "thrust_rev", "N", 1.0, "N", NULL, 0, 0u, NULL, "reverse thrust of both engines, aft") \
  F(VALUE, drag_runway, "drag_rwy", "N", 1.0, "N", NULL, 0, 0u, NULL, "contaminant drag (displacement, spray)")  \
  F(VALUE, decel, "decel", "mps2", 1.0, "m/s^2", "decel", 0, 0xffb347ffu, NULL,                                  \
    "deceleration along the path, -dV/dt (V the ground speed)")                                                   \
  F(FLAG, autobrake, "autobrake", "on", 1.0, "", NULL, 0, 0u, NULL, "1 while the autobrake is engaged")          \
  F(GEAR, mu_x, NULL, "", 1.0, "", NULL, 0, (0u, 0u, 0u), NULL, "peak braking friction coefficient")            \
  F(GEAR, mu_y, NULL, "", 1.0, "", NULL, 0, (0u, 0u, 0u), NULL, "peak lateral friction coefficient")            \
  F(GEAR, planing, NULL, "", 1.0, "", NULL, 0, (0u, 0u, 0u), NULL, "hydroplaning weight: 0 none, 1 fully planing") \
  F(VALUE, rudder, "rudder", "deg", TS_RAD2DEG, "deg", "rudder", 0, 0x7fd1aeffu, NULL,                          \
    "rudder deflection after the speed limiter, + trailing edge right (nose-right moment)")                      \
  F(VALUE, beta, "beta", "deg", TS_RAD2DEG, "deg", "beta", 0, 0xc792eaffu, "abs_sideslip_deg",                  \
    "sideslip of the air-relative velocity, + relative wind from the right")                                    \
  F(VALUE, airspeed, "airspeed", "mps", 1.0, "m/s", "airspeed", 1, 0x82aaffffu, NULL, "true airspeed")         \
  F(VALUE, delta_cmd, "delta_cmd", "deg", TS_RAD2DEG, "deg", "delta_cmd", 0, 0xbbbbbbffu, NULL,                 \
    "nose-wheel angle commanded (delta is the angle achieved), + wheel turned right")                           \
  F(VALUE, lateral_dev, "ydev", "m", 1.0, "m", "ydev", 0, 0xf78c6cffu, "abs_lateral_deviation_m",               \
    "CG distance from the initial track, + right of it")                                                         \
  F(VALUE, headwind, "wind_head", "mps", 1.0, "m/s", NULL, 1, 0u, NULL, "headwind component, + on the nose")  \
  F(VALUE, crosswind, "wind_cross", "mps", 1.0, "m/s", NULL, 1, 0u, NULL, "crosswind component, + from the right") \
  F(VALUE, aero_side, "aero_y", "N", 1.0, "N", NULL, 0, 0u, NULL,                                               \
    "aerodynamic side force from sideslip, yaw rate and rudder, + right")                                        \
  F(VALUE, aero_mz, "aero_n", "Nm", 1.0, "N m", NULL, 0, 0u, NULL, "aerodynamic yawing moment, + nose right")  \
  F(VALUE, tiller, NULL, "", TS_RAD2DEG, "deg", NULL, 0, 0u, NULL, "tiller (handwheel) angle, + right")        \
  F(VALUE, pedals, NULL, "", 100.0, "%", NULL, 0, 0u, NULL, "pedal travel, + right")                            \
  F(FLAG, engine_out_left, NULL, "", 1.0, "", NULL, 0, 0u, NULL, "1 once the left engine has failed")           \
  F(FLAG, engine_out_right, NULL, "", 1.0, "", NULL, 0, 0u, NULL, "1 once the right engine has failed")  \
  F(VALUE, height, "h", "m", 1.0, "m", "h", 0, 0x89ddffffu, "height_m", "height of the gear above the runway")  \
  F(VALUE, pitch, "theta", "deg", TS_RAD2DEG, "deg", "theta", 0, 0xffcb6bffu, NULL, "pitch attitude, + nose up") \
  F(VALUE, gamma, "gamma", "deg", TS_RAD2DEG, "deg", NULL, 0, 0u, NULL, "flight-path angle, + climbing")       \
  F(FLAG, airborne, NULL, "", 1.0, "", NULL, 0, 0u, NULL, "1 once the aircraft has lifted off")  \
  F(GEAR, margin, "margin", "m", 1.0, "m", "margin", 0, (0xff4fd8ffu, 0xb8f05affu, 0x7ae2a0ffu), NULL,             \
    "pavement margin of the gear's outer tyre edges: + on the pavement, - off it (NaN without [airport])")     \
  F(VALUE, clear_wl, "clear_wl", "m", 1.0, "m", NULL, 0, 0u, NULL, "left wing tip to the nearest obstacle")   \
  F(VALUE, clear_wr, "clear_wr", "m", 1.0, "m", NULL, 0, 0u, NULL, "right wing tip to the nearest obstacle")  \
  F(VALUE, clear_nose, "clear_nose", "m", 1.0, "m", NULL, 0, 0u, NULL, "nose tip to the nearest obstacle")    \
  F(VALUE, clear_tail, "clear_tail", "m", 1.0, "m", NULL, 0, 0u, NULL, "tail cone to the nearest obstacle")   \
  F(VALUE, xtrack_nose, "xtrack_nose", "m", 1.0, "m", "xtrack_nose", 0, 0xff4fd8ffu, NULL,                     \
    "nose gear's distance from the pilot's path, + right of it (NaN without [pilot])")                        \
  F(VALUE, xtrack_main, "xtrack_main", "m", 1.0, "m", "xtrack_main", 0, 0x7ae2a0ffu, NULL,                     \
    "main-gear midpoint's distance from the pilot's path, + right of it (NaN without [pilot])")

/* Gear suffixes in ts_gear_id order (nose, left, right). */
#define TS_GEAR_LETTERS "nlr"

/* One id per scalar row; a GEAR field gives three (TS_F_alpha_n, TS_F_alpha_l, TS_F_alpha_r), a
 * MAIN field two (TS_F_brake_l, TS_F_brake_r). */
typedef enum ts_field_id {
#define TS_FIELD_ID_STATE(m) TS_F_##m,
#define TS_FIELD_ID_VALUE(m) TS_F_##m,
#define TS_FIELD_ID_GEAR(m) TS_F_##m##_n, TS_F_##m##_l, TS_F_##m##_r,
#define TS_FIELD_ID_MAIN(m) TS_F_##m##_l, TS_F_##m##_r,
#define TS_FIELD_ID_FLAG(m) TS_F_##m,
#define TS_FIELD_ID(kind, m, ...) TS_FIELD_ID_##kind(m)
  TS_SAMPLE_FIELDS(TS_FIELD_ID)
#undef TS_FIELD_ID
#undef TS_FIELD_ID_STATE
#undef TS_FIELD_ID_VALUE
#undef TS_FIELD_ID_GEAR
#undef TS_FIELD_ID_MAIN
#undef TS_FIELD_ID_FLAG
  TS_FIELD_COUNT
} ts_field_id;

typedef struct ts_field {
  size_t offset;             /* of the double in ts_sample */
  const char *csv;           /* column stem, NULL when not in the CSV */
  const char *csv_unit;
  double scale;              /* SI -> unit */
  const char *unit;
  const char *chart;         /* channel stem, NULL when not a channel */
  int speed;
  unsigned color;
  const char *peak;          /* summary key, NULL when none; the three rows of a GEAR field share it */
  int gear;                  /* 0, 1, 2 on GEAR and MAIN rows; -1 otherwise */
  int held;                  /* a FLAG: held from the earlier sample, not interpolated */
  const char *text;
} ts_field;

/* The table: TS_FIELD_COUNT rows in CSV order. */
extern const ts_field ts_fields[TS_FIELD_COUNT];

/* The value of row f of a sample, in SI. */
#define TS_FIELD_VALUE(sample, f) (*(const double *)((const char *)(sample) + ts_fields[f].offset))

/* Column name ("alpha_n_deg") and channel name ("alpha_n") of row f into buf; "" when it has none. */
const char *ts_field_csv_name(int f, char *buf, size_t cap);
const char *ts_field_chart_name(int f, char *buf, size_t cap);

/* The row whose channel is called `name`, or -1. */
int ts_field_by_chart(const char *name);

/* All channel names, comma-separated ("vx, vy, r, ..."), for messages. */
const char *ts_field_chart_list(char *buf, size_t cap);

#endif
