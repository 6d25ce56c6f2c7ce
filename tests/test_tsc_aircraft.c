#include "tt.h"

#include <stdio.h>
#include <string.h>

#include "tsc_aircraft.h"

static void a319_file_loads_with_paper_numbers(void **st)
{
  (void)st;
  ts_aircraft ac;
  tsc_aircraft_info info;
  tsc_error err;
  if (tsc_aircraft_load(tt_source("assets/aircraft/a319.ini"), &ac, &info, &err) != 0)
    fail_msg("%s", err.msg);
  assert_string_equal(info.name, "Airbus A319-100");
  /* paper Table I */
  assert_near(ac.span, 34.1, 0);
  assert_near(ac.wing_area, 122.6, 0);
  assert_near(ac.mac, 4.1935, 0);
  assert_near(ac.wheelbase, 11.04, 0);
  assert_near(ac.engine_arm, 5.75, 0);
  assert_near(2 * ac.half_track, 7.59, 1e-12);   /* the wheel track, not the "1.9712" typo */
  assert_int_equal(ac.nose_tyres, 2);
  assert_int_equal(ac.main_tyres, 2);
  assert_near(ac.steer_max, 75 * TT_DEG, 1e-12);
  assert_near(ac.cg_min, 0.15, 1e-12);
  assert_near(ac.cg_max, 0.41, 1e-12);
  assert_int_equal(ac.lapse, TS_LAPSE_BARTEL_YOUNG);
  /* Raymer: Izz 3.74e6 kg m^2 at 62.4 t, 2.99e6 at 49.92 t (physics-notes 3) */
  assert_rel(ts_model_izz_estimate(&ac, 62400), 3.74e6, 3e-3);
  assert_rel(ts_model_izz_estimate(&ac, 49920), 2.99e6, 3e-3);
}

static void missing_and_unknown_keys(void **st)
{
  (void)st;
  ts_aircraft ac;
  tsc_aircraft_info info;
  tsc_error err;
  assert_int_equal(tsc_aircraft_load(tt_write("ac.ini", "[aircraft]\nname = X\n"), &ac, &info, &err), -1);
  assert_non_null(strstr(err.msg, "required key missing"));
  assert_int_equal(tsc_aircraft_load(tt_write("ac2.ini", "[aircraft]\nname = X\nwingspan = 3\n"), &ac, &info, &err), -1);
  assert_non_null(strstr(err.msg, "ac2.ini:3: [aircraft] wingspan: unknown key"));
}

static void old_tyre_law_key_is_pointed_to_the_scenario(void **st)
{
  (void)st;
  /* the a319 file with the key it had before Physics II */
  FILE *f = fopen(tt_source("assets/aircraft/a319.ini"), "r");
  assert_non_null(f);
  static char text[16384];
  size_t n = fread(text, 1, sizeof text - 1, f);
  fclose(f);
  text[n] = '\0';
  char *at = strstr(text, "[tyres]\n");
  assert_non_null(at);
  static char old[17000];
  snprintf(old, sizeof old, "%.*s[tyres]\nlaw = linear\n%s", (int)(at - text), text, at + strlen("[tyres]\n"));
  ts_aircraft ac;
  tsc_aircraft_info info;
  tsc_error err;
  assert_int_equal(tsc_aircraft_load(tt_write("old.ini", old), &ac, &info, &err), -1);
  assert_non_null(strstr(err.msg, "[tyres] law = linear: the tyre law is chosen by each scenario now ([aircraft] tyres"));
  /* and a key of the new data out of range */
  snprintf(old, sizeof old, "%.*s[tyres]\n%s", (int)(at - text), text, at + strlen("[tyres]\n"));
  char *p = strstr(old, "main_pressure = 200");
  assert_non_null(p);
  memcpy(p, "main_pressure = 400", strlen("main_pressure = 400"));
  assert_int_equal(tsc_aircraft_load(tt_write("hot.ini", old), &ac, &info, &err), -1);
  assert_non_null(strstr(err.msg, "[tyres] main_pressure = 400: tyre pressure (the 14 CFR 25.109(c) range) out of range; allowed 50 to 300 psi"));
}

/* The a319 file's text with `from` replaced by `to` (which must be there). */
static const char *a319_with(const char *name, const char *from, const char *to)
{
  FILE *f = fopen(tt_source("assets/aircraft/a319.ini"), "r");
  assert_non_null(f);
  static char text[32768], out[33000];
  size_t n = fread(text, 1, sizeof text - 1, f);
  fclose(f);
  text[n] = '\0';
  char *at = strstr(text, from);
  if (!at)
    fail_msg("no '%s' in a319.ini", from);
  snprintf(out, sizeof out, "%.*s%s%s", (int)(at - text), text, to, at + strlen(from));
  return tt_write(name, out);
}

static void physics3_keys(void **st)
{
  (void)st;
  ts_aircraft ac;
  tsc_aircraft_info info;
  tsc_error err;
  if (tsc_aircraft_load(tt_source("assets/aircraft/a319.ini"), &ac, &info, &err) != 0)
    fail_msg("%s", err.msg);
  /* physics-notes-2 4.2, 4.3, 5.1, 6, 7.4 */
  assert_near(ac.cy_beta, -0.65, 0);
  assert_near(ac.cn_beta, 0.115, 0);
  assert_near(ac.cn_rudder, 0.11, 0);
  assert_near(ac.cy_rudder, -0.30, 0);
  assert_near(ac.rudder_max, 30 * TT_DEG, 1e-15);
  assert_near(ac.rudder_full_speed, 140 * 0.514444, 1e-9);
  assert_near(ac.spool_down, 1.0, 0);
  assert_near(ac.fan_area, 2.36, 0);
  assert_near(ac.steer_rate, 12 * TT_DEG, 1e-15);
  assert_int_equal(ac.tiller_map.n, 5);
  assert_near(ac.tiller_map.t[3], 66 * TT_DEG, 1e-15);
  assert_near(ac.tiller_map.v[3], 45 * TT_DEG, 1e-15);
  assert_near(ac.pitch_rate, 3 * TT_DEG, 1e-15);
  assert_near(ac.cd_buildup[TS_FLAPS_CONF1F], 0.073, 0);
  assert_near(ac.cd_buildup[TS_FLAPS_CLEAN], ac.cd[TS_FLAPS_CLEAN], 0);
  /* bad values */
  assert_int_equal(tsc_aircraft_load(a319_with("m1.ini", "tiller_map = 1:0, 20:4, 40:15, 66:45, 75:75",
                                               "tiller_map = 1:0, 20:4, 40:3, 75:75"), &ac, &info, &err), -1);
  assert_non_null(strstr(err.msg, "[steering] tiller_map = 1:0, 20:4, 40:3, 75:75: point 3:"));
  assert_int_equal(tsc_aircraft_load(a319_with("m2.ini", "tiller_map = 1:0, 20:4, 40:15, 66:45, 75:75",
                                               "tiller_map = 1:0, 75:80"), &ac, &info, &err), -1);
  assert_non_null(strstr(err.msg, "not decreasing"));
  assert_int_equal(tsc_aircraft_load(a319_with("m3.ini", "pedal_zero_speed = 130", "pedal_zero_speed = 30"),
                                     &ac, &info, &err), -1);
  assert_non_null(strstr(err.msg, "[steering] pedal_zero_speed = 30: must be above pedal_full_speed (40 kt)"));
  assert_int_equal(tsc_aircraft_load(a319_with("m4.ini", "cn_beta = 0.115", "cn_beta = -0.1"), &ac, &info, &err), -1);
  assert_non_null(strstr(err.msg, "[aero] cn_beta = -0.1: weathercock stability (positive) out of range"));
  assert_int_equal(tsc_aircraft_load(a319_with("m5.ini", "slew_rate = 12\n", ""), &ac, &info, &err), -1);
  assert_non_null(strstr(err.msg, "[steering] slew_rate: required key missing"));
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(a319_file_loads_with_paper_numbers),
    cmocka_unit_test(missing_and_unknown_keys),
    cmocka_unit_test(old_tyre_law_key_is_pointed_to_the_scenario),
    cmocka_unit_test(physics3_keys),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
