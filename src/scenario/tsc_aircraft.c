#include "tsc_aircraft.h"

#include <stdio.h>
#include <string.h>

#include "ts_runway.h"
#include "tsc_ini.h"
#include "tsc_value.h"

#define DEG (TS_PI / 180.0)

typedef struct num_key {
  const char *section, *key;
  double *dst;
  tsc_range range;
  double scale;     /* file unit -> SI */
} num_key;

static int copy_text(tsc_ini *ini, const char *section, const char *key, char *dst, size_t cap,
                     tsc_error *err)
{
  tsc_entry *e = tsc_ini_find(ini, section, key);
  if (!e)
    return tsc_ini_fail_missing(ini, section, key, "text", err);
  if (strlen(e->value) >= cap)
    return tsc_ini_fail(ini, e, err, "longer than %zu bytes", cap - 1);
  strcpy(dst, e->value);
  return 0;
}

/* [steering] tiller_map = "handwheel:wheel, ..." in degrees, both >= 0 and up to steering_max,
 * the wheel angle not decreasing (the law is odd: the map is given for the right hand). */
static int read_tiller_map(tsc_ini *ini, ts_aircraft *ac, tsc_error *err)
{
  tsc_entry *e = tsc_ini_find(ini, "steering", "tiller_map");
  if (!e)
    return tsc_ini_fail_missing(ini, "steering", "tiller_map",
                                "handwheel:wheel angle pairs in degrees, e.g. 1:0, 20:4, 40:15, 66:45, 75:75", err);
  char why[320];
  if (tsc_parse_schedule(e->value, &ac->tiller_map, why, sizeof why) != 0)
    return tsc_ini_fail(ini, e, err, "%s (here: handwheel angle in deg : wheel angle in deg)", why);
  const double lim = ac->steer_max / DEG;
  double prev = 0.0;   /* [deg] the previous point's wheel angle (the stored ones are in radians) */
  for (int i = 0; i < ac->tiller_map.n; i++) {
    const double h = ac->tiller_map.t[i], w = ac->tiller_map.v[i];
    const int decreasing = w < prev;
    prev = w;
    if (h > 180 || w < 0 || w > lim + 1e-9 || decreasing)
      return tsc_ini_fail(ini, e, err, "point %d: the handwheel angle is 0 to 180 deg and the wheel angle 0 to "
                          "steering_max (%g deg), not decreasing", i + 1, lim);
    ac->tiller_map.t[i] = h * DEG;
    ac->tiller_map.v[i] = w * DEG;
  }
  return 0;
}

int tsc_aircraft_load(const char *path, ts_aircraft *ac, tsc_aircraft_info *info, tsc_error *err)
{
  static const char *const k_aircraft[] = { "name", NULL };
  static const char *const k_geometry[] = { "span", "length", "wing_area", "mac", "wheelbase", "mlg_aft_lemac",
                                            "half_track", "engine_arm", "cg_height", "thrust_line_height", NULL };
  static const char *const k_limits[] = { "mass_min", "mass_max", "cg_min", "cg_max", "steering_max", "rudder_max",
                                          "rudder_full_speed", "pitch_rate", "pitch_max", NULL };
  static const char *const k_inertia[] = { "gyration_ratio", NULL };
  static const char *const k_gear[] = { "nose_tyres", "main_tyres", "nose_tyre_width", "main_tyre_width",
                                        "main_rolling_radius", NULL };
  static const char *const k_tyres[] = { "law", "nose_fmax_a2", "nose_fmax_a1", "nose_aopt_a2", "nose_aopt_a1",
                                         "nose_aopt_a0", "main_fmax_a2", "main_fmax_a1", "main_aopt_a2",
                                         "main_aopt_a1", "main_aopt_a0", "nose_pressure", "main_pressure", NULL };
  static const char *const k_brakes[] = { "torque_max", "pedal_deadband", "antiskid_slip", "antiskid_speed_min",
                                          "autobrake_lo_decel", "autobrake_lo_delay", "autobrake_lo_ramp",
                                          "autobrake_med_decel", "autobrake_med_delay", "autobrake_med_ramp",
                                          "autobrake_max_ramp", NULL };
  static const char *const k_engines[] = { "designation", "max_thrust", "bypass_ratio", "lapse", "reverse_fraction",
                                           "reverse_speed_min", "reverse_speed_full", "spool_down", "windmill_cd",
                                           "fan_area", NULL };
  static const char *const k_aero[] = { "cl_clean", "cd_clean", "cl_conf1f", "cd_conf1f", "cy_beta", "cn_beta",
                                        "cy_r", "cn_r", "cy_rudder", "cn_rudder", "cd_conf1f_buildup", "cl_alpha",
                                        "cd_induced", NULL };
  static const char *const k_steering[] = { "tiller_map", "tiller_full_speed", "tiller_zero_speed", "pedal_max",
                                            "pedal_full_speed", "pedal_zero_speed", "slew_rate", "servo_time", NULL };
  static const char *const k_points[] = { "nose_wheel_span", "main_wheel_span", "nose_ahead_nlg", "tail_aft_mlg",
                                          "wingtip_aft_mlg", NULL };
  static const tsc_schema schema[] = { { "aircraft", k_aircraft, NULL }, { "geometry", k_geometry, NULL },
                                       { "limits", k_limits, NULL }, { "inertia", k_inertia, NULL },
                                       { "gear", k_gear, NULL }, { "tyres", k_tyres, NULL },
                                       { "brakes", k_brakes, NULL }, { "engines", k_engines, NULL },
                                       { "aero", k_aero, NULL }, { "steering", k_steering, NULL },
                                       { "points", k_points, NULL } };
  static const char *const lapses[] = { "none", "bartel_young", NULL };
  memset(ac, 0, sizeof *ac);
  memset(info, 0, sizeof *info);

  tsc_ini ini;
  int rc = tsc_ini_load(&ini, path, err);
  double nose_tyres = 0, main_tyres = 0;
  const tsc_range len = { 0, 200, 1, "m", "length" };
  const tsc_range coef = { -10, 10, 0, "", "coefficient" };
  const tsc_range fit = { -1e3, 1e3, 0, "", "fit coefficient" };
  const tsc_range width = { 0.05, 1, 0, "m", "tyre width" };
  const tsc_range height = { 0, 10, 0, "m", "height above the ground" };
  const tsc_range psi = { 50, 300, 0, "psi", "tyre pressure (the 14 CFR 25.109(c) range)" };
  const tsc_range delay = { 0, 10, 0, "s", "autobrake timing" };
  const tsc_range decel = { 0.5, 6, 0, "m/s^2", "autobrake deceleration" };
  const tsc_range kt = { 0, 200, 0, "kt", "ground speed" };
  const num_key keys[] = {
    { "geometry", "span", &ac->span, len, 1 },
    { "geometry", "length", &ac->length, len, 1 },
    { "geometry", "wing_area", &ac->wing_area, { 0, 2000, 1, "m^2", "wing area" }, 1 },
    { "geometry", "mac", &ac->mac, len, 1 },
    { "geometry", "wheelbase", &ac->wheelbase, len, 1 },
    { "geometry", "mlg_aft_lemac", &ac->mlg_aft_lemac, { -50, 50, 0, "m", "length" }, 1 },
    { "geometry", "half_track", &ac->half_track, len, 1 },
    { "geometry", "engine_arm", &ac->engine_arm, { 0, 100, 0, "m", "length" }, 1 },
    { "limits", "mass_min", &ac->mass_min, { 0, 1e6, 1, "kg", "mass" }, 1 },
    { "limits", "mass_max", &ac->mass_max, { 0, 1e6, 1, "kg", "mass" }, 1 },
    { "limits", "cg_min", &ac->cg_min, { -100, 200, 0, "% MAC", "CG" }, 0.01 },
    { "limits", "cg_max", &ac->cg_max, { -100, 200, 0, "% MAC", "CG" }, 0.01 },
    { "limits", "steering_max", &ac->steer_max, { 0, 90, 1, "deg", "steering angle" }, DEG },
    { "inertia", "gyration_ratio", &ac->gyration_ratio, { 0, 1, 1, "", "radius of gyration ratio" }, 1 },
    { "gear", "nose_tyres", &nose_tyres, { 1, 4, 0, "", "tyre count" }, 1 },
    { "gear", "main_tyres", &main_tyres, { 1, 8, 0, "", "tyre count" }, 1 },
    { "gear", "nose_tyre_width", &ac->nose_tyre_width, width, 1 },
    { "gear", "main_tyre_width", &ac->main_tyre_width, width, 1 },
    { "gear", "main_rolling_radius", &ac->main_rolling_radius, { 0.1, 2, 0, "m", "rolling radius" }, 1 },
    { "geometry", "cg_height", &ac->cg_height, { 0.5, 10, 0, "m", "CG height above the ground" }, 1 },
    { "geometry", "thrust_line_height", &ac->thrust_height, height, 1 },
    { "tyres", "nose_fmax_a2", &ac->nose_fit.fmax_a2, fit, 1 },
    { "tyres", "nose_fmax_a1", &ac->nose_fit.fmax_a1, fit, 1 },
    { "tyres", "nose_aopt_a2", &ac->nose_fit.aopt_a2, fit, 1 },
    { "tyres", "nose_aopt_a1", &ac->nose_fit.aopt_a1, fit, 1 },
    { "tyres", "nose_aopt_a0", &ac->nose_fit.aopt_a0, fit, 1 },
    { "tyres", "main_fmax_a2", &ac->main_fit.fmax_a2, fit, 1 },
    { "tyres", "main_fmax_a1", &ac->main_fit.fmax_a1, fit, 1 },
    { "tyres", "main_aopt_a2", &ac->main_fit.aopt_a2, fit, 1 },
    { "tyres", "main_aopt_a1", &ac->main_fit.aopt_a1, fit, 1 },
    { "tyres", "main_aopt_a0", &ac->main_fit.aopt_a0, fit, 1 },
    { "tyres", "nose_pressure", &ac->nose_pressure, psi, TS_PSI },
    { "tyres", "main_pressure", &ac->main_pressure, psi, TS_PSI },
    { "brakes", "torque_max", &ac->brake_torque_max, { 0, 1e6, 1, "N m", "brake torque per wheel" }, 1 },
    { "brakes", "pedal_deadband", &ac->brake_deadband, { 0, 50, 0, "%", "pedal dead band" }, 0.01 },
    { "brakes", "antiskid_slip", &ac->antiskid_slip, { 0.05, 0.3, 0, "", "anti-skid slip ratio" }, 1 },
    { "brakes", "antiskid_speed_min", &ac->antiskid_speed_min, kt, TS_KT },
    { "brakes", "autobrake_lo_decel", &ac->autobrake[TS_AUTOBRAKE_LO].decel, decel, 1 },
    { "brakes", "autobrake_lo_delay", &ac->autobrake[TS_AUTOBRAKE_LO].delay, delay, 1 },
    { "brakes", "autobrake_lo_ramp", &ac->autobrake[TS_AUTOBRAKE_LO].ramp, delay, 1 },
    { "brakes", "autobrake_med_decel", &ac->autobrake[TS_AUTOBRAKE_MED].decel, decel, 1 },
    { "brakes", "autobrake_med_delay", &ac->autobrake[TS_AUTOBRAKE_MED].delay, delay, 1 },
    { "brakes", "autobrake_med_ramp", &ac->autobrake[TS_AUTOBRAKE_MED].ramp, delay, 1 },
    { "brakes", "autobrake_max_ramp", &ac->autobrake[TS_AUTOBRAKE_MAX].ramp, delay, 1 },
    { "engines", "max_thrust", &ac->max_thrust, { 0, 2e6, 1, "N", "thrust" }, 1 },
    { "engines", "bypass_ratio", &ac->bypass_ratio, { 0, 20, 0, "", "bypass ratio" }, 1 },
    { "engines", "reverse_fraction", &ac->reverse_fraction, { 0, 60, 0, "% of max_thrust", "reverse thrust" }, 0.01 },
    { "engines", "reverse_speed_min", &ac->reverse_speed_min, kt, TS_KT },
    { "engines", "reverse_speed_full", &ac->reverse_speed_full, kt, TS_KT },
    { "aero", "cl_clean", &ac->cl[TS_FLAPS_CLEAN], coef, 1 },
    { "aero", "cd_clean", &ac->cd[TS_FLAPS_CLEAN], { 0, 10, 0, "", "coefficient" }, 1 },
    { "aero", "cl_conf1f", &ac->cl[TS_FLAPS_CONF1F], coef, 1 },
    { "aero", "cd_conf1f", &ac->cd[TS_FLAPS_CONF1F], { 0, 10, 0, "", "coefficient" }, 1 },
    { "aero", "cy_beta", &ac->cy_beta, { -10, 0, 0, "/rad", "side force per sideslip (negative: pushed downwind)" }, 1 },
    { "aero", "cn_beta", &ac->cn_beta, { 0, 2, 0, "/rad", "weathercock stability (positive)" }, 1 },
    { "aero", "cy_r", &ac->cy_r, coef, 1 },
    { "aero", "cn_r", &ac->cn_r, { -10, 0, 0, "", "yaw damping (negative)" }, 1 },
    { "aero", "cy_rudder", &ac->cy_rudder, { -10, 0, 0, "/rad", "rudder side force (trailing edge right pushes left)" }, 1 },
    { "aero", "cn_rudder", &ac->cn_rudder, { 0, 2, 0, "/rad", "rudder yawing moment (trailing edge right: nose right)" }, 1 },
    { "aero", "cd_conf1f_buildup", &ac->cd_buildup[TS_FLAPS_CONF1F], { 0, 10, 0, "", "coefficient" }, 1 },
    { "aero", "cl_alpha", &ac->cl_alpha, { 0, 20, 0, "/rad", "lift slope" }, 1 },
    { "aero", "cd_induced", &ac->cd_induced, { 0, 1, 0, "", "induced drag factor" }, 1 },
    { "limits", "pitch_rate", &ac->pitch_rate, { 0, 10, 1, "deg/s", "rotation rate" }, DEG },
    { "limits", "pitch_max", &ac->pitch_max, { 0, 30, 1, "deg", "take-off pitch" }, DEG },
    { "limits", "rudder_max", &ac->rudder_max, { 0, 45, 1, "deg", "rudder travel" }, DEG },
    { "limits", "rudder_full_speed", &ac->rudder_full_speed, { 0, 400, 1, "kt", "airspeed" }, TS_KT },
    { "engines", "spool_down", &ac->spool_down, { 0, 10, 0, "s", "spool-down time constant" }, 1 },
    { "engines", "windmill_cd", &ac->windmill_cd, { 0, 1, 0, "", "windmill drag coefficient" }, 1 },
    { "engines", "fan_area", &ac->fan_area, { 0, 20, 0, "m^2", "fan area" }, 1 },
    { "steering", "tiller_full_speed", &ac->tiller_full_speed, kt, TS_KT },
    { "steering", "tiller_zero_speed", &ac->tiller_zero_speed, kt, TS_KT },
    { "steering", "pedal_max", &ac->pedal_steer_max, { 0, 30, 0, "deg", "nose-wheel angle at full pedal" }, DEG },
    { "steering", "pedal_full_speed", &ac->pedal_full_speed, kt, TS_KT },
    { "steering", "pedal_zero_speed", &ac->pedal_zero_speed, kt, TS_KT },
    { "steering", "slew_rate", &ac->steer_rate, { 0, 200, 1, "deg/s", "nose-wheel slew rate" }, DEG },
    { "steering", "servo_time", &ac->steer_tau, { 0, 2, 0, "s", "steering servo time constant" }, 1 },
  };
  if (rc == 0)
    rc = tsc_ini_check_schema(&ini, schema, (int)(sizeof schema / sizeof schema[0]), err);
  tsc_entry *law = rc == 0 ? tsc_ini_find(&ini, "tyres", "law") : NULL;
  if (law)
    rc = tsc_ini_fail(&ini, law, err, "the tyre law is chosen by each scenario now ([aircraft] tyres = saturating | "
                      "linear); remove this key");
  if (rc == 0)
    rc = copy_text(&ini, "aircraft", "name", info->name, sizeof info->name, err);
  if (rc == 0)
    rc = copy_text(&ini, "engines", "designation", info->engine, sizeof info->engine, err);
  for (size_t i = 0; rc == 0 && i < sizeof keys / sizeof keys[0]; i++) {
    double v = 0;
    if (tsc_ini_number(&ini, keys[i].section, keys[i].key, 1, keys[i].range, &v, err) < 0)
      rc = -1;
    else
      *keys[i].dst = v * keys[i].scale;
  }
  /* [points]: optional, 0 (the gear's or the CG's line) when absent */
  const num_key points[] = {
    { "points", "nose_wheel_span", &ac->nose_wheel_span, { 0, 10, 0, "m", "wheel span" }, 1 },
    { "points", "main_wheel_span", &ac->main_wheel_span, { 0, 10, 0, "m", "wheel span" }, 1 },
    { "points", "nose_ahead_nlg", &ac->nose_ahead_nlg, { 0, 50, 0, "m", "length" }, 1 },
    { "points", "tail_aft_mlg", &ac->tail_aft_mlg, { 0, 100, 0, "m", "length" }, 1 },
    { "points", "wingtip_aft_mlg", &ac->wingtip_aft_mlg, { -50, 50, 0, "m", "length" }, 1 },
  };
  for (size_t i = 0; rc == 0 && i < sizeof points / sizeof points[0]; i++)
    if (tsc_ini_number(&ini, points[i].section, points[i].key, 0, points[i].range, points[i].dst, err) < 0)
      rc = -1;
  int lapse = 0;
  if (rc == 0 && tsc_ini_choice(&ini, "engines", "lapse", 1, lapses, "thrust lapse law", &lapse, err) < 0)
    rc = -1;
  if (rc == 0 && (nose_tyres != (int)nose_tyres || main_tyres != (int)main_tyres))
    rc = tsc_fail(err, "%s: [gear] tyre counts must be whole numbers", path);
  if (rc == 0 && (ac->mass_min >= ac->mass_max || ac->cg_min >= ac->cg_max))
    rc = tsc_fail(err, "%s: [limits] each minimum must be below its maximum", path);
  if (rc == 0 && ac->reverse_speed_min >= ac->reverse_speed_full)
    rc = tsc_ini_fail(&ini, tsc_ini_find(&ini, "engines", "reverse_speed_full"), err,
                      "must be above reverse_speed_min (%g kt)", ac->reverse_speed_min / TS_KT);
  if (rc == 0 && ac->tiller_full_speed >= ac->tiller_zero_speed)
    rc = tsc_ini_fail(&ini, tsc_ini_find(&ini, "steering", "tiller_zero_speed"), err,
                      "must be above tiller_full_speed (%g kt)", ac->tiller_full_speed / TS_KT);
  if (rc == 0 && ac->pedal_full_speed >= ac->pedal_zero_speed)
    rc = tsc_ini_fail(&ini, tsc_ini_find(&ini, "steering", "pedal_zero_speed"), err,
                      "must be above pedal_full_speed (%g kt)", ac->pedal_full_speed / TS_KT);
  if (rc == 0)
    rc = read_tiller_map(&ini, ac, err);
  ac->cd_buildup[TS_FLAPS_CLEAN] = ac->cd[TS_FLAPS_CLEAN];   /* the clean value is the build-up's */
  ac->nose_tyres = (int)nose_tyres;
  ac->main_tyres = (int)main_tyres;
  ac->lapse = (ts_lapse_law)lapse;
  tsc_ini_free(&ini);
  return rc;
}
