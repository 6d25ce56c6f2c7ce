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

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(a319_file_loads_with_paper_numbers),
    cmocka_unit_test(missing_and_unknown_keys),
    cmocka_unit_test(old_tyre_law_key_is_pointed_to_the_scenario),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
