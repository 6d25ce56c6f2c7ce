/* Scenario files: a valid file resolves to SI, and every bad input of issue 2 fails with one
 * message that names the file, the line, the key, the value and what is allowed. */
#include "tt.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ts_excursion.h"
#include "ts_pavement.h"
#include "tsc_scenario.h"
#include "tt_scenario.h"

static const char *const base = tt_base_scenario;
static tsc_scenario sc;

static void valid_file_resolves_to_si(void **st)
{
  (void)st;
  tsc_error err;
  if (tsc_scenario_load(tt_write("ok.ini", base), NULL, &sc, &err) != 0)
    fail_msg("%s", err.msg);
  const ts_model *m = &sc.model;
  assert_string_equal(sc.name, "test_case");
  assert_near(m->duration, 20, 0);
  assert_near(m->sample_rate, 25, 0);
  assert_near(m->mass, 62400, 0);
  assert_near(m->cg, 0.21, 1e-15);
  assert_near(m->initial.psi, TS_PI / 2, 1e-15);
  assert_near(m->initial.r, TT_DEG, 1e-15);
  assert_near(m->ctl.throttle_left.v[0], 0.182, 1e-15);
  assert_near(m->ctl.throttle_right.v[0], 0.182, 1e-15);
  assert_int_equal(m->ctl.steering.n, 4);
  assert_near(m->ctl.steering.v[2], 10 * TT_DEG, 1e-15);
  assert_near(m->env.isa_deviation, 5.9, 0);
  assert_near(m->lxm, 2.52 - 0.21 * 4.1935, 1e-12);
  assert_rel(m->izz, 3.74e6, 3e-3);
}

static void separate_engines_and_izz_override(void **st)
{
  (void)st;
  tsc_error err;
  const char *p = tt_variant("thrust", "thrust_left = 0:10, 5:20\nthrust_right = 15");
  if (tsc_scenario_load(p, NULL, &sc, &err) != 0)
    fail_msg("%s", err.msg);
  assert_int_equal(sc.model.ctl.throttle_left.n, 2);
  assert_near(sc.model.ctl.throttle_right.v[0], 0.15, 1e-15);
  p = tt_variant("flaps", "flaps = 1+F\nizz = 4e6");
  if (tsc_scenario_load(p, NULL, &sc, &err) != 0)
    fail_msg("%s", err.msg);
  assert_near(sc.model.izz, 4e6, 0);
  assert_int_equal(sc.model.flaps, TS_FLAPS_CONF1F);
  assert_near(sc.model.cl, 0.58, 0);
}

static void unreadable_empty_binary(void **st)
{
  (void)st;
  EXPECT("/no/such/dir/x.ini", "/no/such/dir/x.ini: cannot open: No such file or directory");
  EXPECT(tt_write("empty.ini", ""), "empty.ini: the file is empty");
  const char *p = tt_write("bin.ini", "");
  FILE *f = fopen(p, "wb");
  for (int i = 0; i < 512; i++)
    fputc((i * 7919) & 0xff, f);
  fclose(f);
  EXPECT(p, "bin.ini:", "binary");
  EXPECT(tt_tmpdir(), "cannot read");
}

static void unknown_section_and_key(void **st)
{
  (void)st;
  EXPECT(tt_variant("elevation", "[wind]\nspeed = 3"), "bad.ini:18: unknown section [wind]", "[scenario]", "[environment]");
  EXPECT(tt_variant("mass", "mas = 62400"), "bad.ini:7: [aircraft] mas: unknown key", "mass, cg");
  EXPECT(tt_variant("cg", "cg = 21\ncg = 22"), "bad.ini:9: [aircraft] cg: given twice (first at line 8)");
}

static void non_numeric_values(void **st)
{
  (void)st;
  EXPECT(tt_variant("mass", "mass = heavy"), "bad.ini:7: [aircraft] mass = heavy: 'heavy' is not a number", "35400 to 75500 kg");
  EXPECT(tt_variant("mass", "mass = nan"), "bad.ini:7: [aircraft] mass = nan:", "not a number");
  EXPECT(tt_variant("vx", "vx = inf"), "bad.ini:11: [initial] vx = inf:", "not a number");
  EXPECT(tt_variant("duration", "duration = 1e999"), "bad.ini:3: [scenario] duration = 1e999:", "out of the range");
  EXPECT(tt_variant("steering", "steering = 0:0, 2:ten"), "bad.ini:16: [controls] steering = 0:0, 2:ten: point 2", "not a number");
}

static void mass_limits(void **st)
{
  (void)st;
  EXPECT(tt_variant("mass", "mass = 0"), "bad.ini:7: [aircraft] mass = 0:", "out of range; allowed 35400 to 75500 kg");
  EXPECT(tt_variant("mass", "mass = -62400"), "bad.ini:7: [aircraft] mass = -62400:", "35400 to 75500 kg");
  EXPECT(tt_variant("mass", "mass = 35399"), "bad.ini:7:", "35400 to 75500 kg");
  EXPECT(tt_variant("mass", "mass = 75501"), "bad.ini:7:", "35400 to 75500 kg");
}

static void cg_limits(void **st)
{
  (void)st;
  EXPECT(tt_variant("cg", "cg = 14.9"), "bad.ini:8: [aircraft] cg = 14.9:", "allowed 15 to 41 % MAC");
  EXPECT(tt_variant("cg", "cg = 42"), "bad.ini:8: [aircraft] cg = 42:", "allowed 15 to 41 % MAC");
  /* a yaw inertia the integrator cannot follow (1e-3: non-finite at 2 s, exit 1) is bad input */
  EXPECT(tt_variant("flaps", "flaps = 1+F\nizz = 1e-3"), "bad.ini:10: [aircraft] izz = 1e-3:", "allowed 1000 to 1e+09 kg m^2");
}

static void steering_limit(void **st)
{
  (void)st;
  EXPECT(tt_variant("steering", "steering = 0:0, 2:76"), "bad.ini:16: [controls] steering = 0:0, 2:76: point 2: 76 deg",
         "steering limit (-75 to 75 deg)");
  EXPECT(tt_variant("steering", "steering = -80"), "bad.ini:16:", "-80 deg is outside", "-75 to 75 deg");
}

static void thrust_limits(void **st)
{
  (void)st;
  EXPECT(tt_variant("thrust", "thrust = 101"), "bad.ini:15: [controls] thrust = 101: 101 % is outside", "0 to 100 %");
  EXPECT(tt_variant("thrust", "thrust = 0:10, 5:-1"), "bad.ini:15:", "point 2: -1 %", "0 to 100 %");
  EXPECT(tt_variant("thrust", "thrust_left = 10"), "[controls] thrust_right: required key missing");
  EXPECT(tt_variant("thrust", "thrust = 10\nthrust_left = 10\nthrust_right = 10"), "bad.ini:16: [controls] thrust_left = 10:",
         "not both");
}

static void duration_and_rate(void **st)
{
  (void)st;
  EXPECT(tt_variant("duration", "duration = 0"), "bad.ini:3: [scenario] duration = 0:", "more than 0 and at most 3600 s");
  EXPECT(tt_variant("duration", "duration = 3600.5"), "bad.ini:3:", "more than 0 and at most 3600 s");
  EXPECT(tt_variant("sample_rate", "sample_rate = 0"), "bad.ini:4: [scenario] sample_rate = 0:", "more than 0 and at most 1000 Hz");
  EXPECT(tt_variant("sample_rate", "sample_rate = 1001"), "bad.ini:4:", "at most 1000 Hz");
}

static void schedule_times(void **st)
{
  (void)st;
  EXPECT(tt_variant("steering", "steering = 0:0, 4:10, 3:0"), "bad.ini:16: [controls] steering = 0:0, 4:10, 3:0: point 3: time 3 s",
         "strictly increase");
  EXPECT(tt_variant("steering", "steering = 0:0, 4:10, 4:0"), "bad.ini:16:", "strictly increase");
}

static void aircraft_type(void **st)
{
  (void)st;
  EXPECT(tt_variant("type", "type = a320"), "bad.ini:6: [aircraft] type = a320: unknown aircraft type 'a320'", "a320.ini");
  EXPECT(tt_variant("type", "type = ../a319"), "bad.ini:6:", "not a valid name");
}

static void missing_required(void **st)
{
  (void)st;
  EXPECT(tt_variant("mass", ""), "bad.ini:5: [aircraft] mass: required key missing", "35400 to 75500 kg");
  EXPECT(tt_variant("duration", ""), "bad.ini:1: [scenario] duration: required key missing");
  EXPECT(tt_variant("name", ""), "[scenario] name: required key missing");
  EXPECT(tt_variant("thrust", ""), "bad.ini:14: [controls] thrust: required key missing");
  EXPECT(tt_variant("type", ""), "[aircraft] type: required key missing");
  EXPECT(tt_variant("cg", ""), "[aircraft] cg: required key missing", "15 to 41 % MAC");
}

/* base with its "duration = 20\nsample_rate = 25" lines replaced */
static const char *with_timing(const char *timing, const char *extra)
{
  static char out[4096];
  const char *at = strstr(base, "duration = 20\nsample_rate = 25\n");
  snprintf(out, sizeof out, "%.*s%s\n%s%s", (int)(at - base), base, timing,
           at + strlen("duration = 20\nsample_rate = 25\n"), extra);
  return tt_write("limits.ini", out);
}

static void resource_limits(void **st)
{
  (void)st;
  EXPECT(with_timing("duration = 3600\nsample_rate = 1000", ""), "limits.ini:4: [scenario] sample_rate = 1000:",
         "3600001 samples; at most 1000000");
  EXPECT(with_timing("duration = 3600\nsample_rate = 10", "[render]\nfps = 240\n"), "[render] fps = 240:",
         "864001 frames at 240 frames/s; at most 216001");
  EXPECT(with_timing("duration = 20\nsample_rate = 25", "[render]\nwidth = 7680\nheight = 7680\n"), "[render] width = 7680:",
         "more than 33177600 pixels");
  static char long_schedule[8000];
  size_t n = (size_t)snprintf(long_schedule, sizeof long_schedule, "steering = 0:0");
  for (int i = 1; i <= 300; i++)
    n += (size_t)snprintf(long_schedule + n, sizeof long_schedule - n, "%s%d:1", i % 10 ? ", " : ",\n  ", i);
  EXPECT(tt_variant("steering", long_schedule), "[controls] steering = ", "more than 256 points");
}

static void captions(void **st)
{
  (void)st;
  tsc_error err;
  if (tsc_scenario_load(tt_write("cap.ini", strcat(strcpy((char[4096]){ 0 }, base),
                                                   "[captions]\n2 = ramp\n9.5 = reverse\n")), NULL, &sc, &err) != 0)
    fail_msg("%s", err.msg);
  assert_int_equal(sc.ncaptions, 2);
  assert_near(sc.caption_t[1], 9.5, 0);
  assert_string_equal(sc.caption_text[1], "reverse");
  EXPECT(tt_write("c1.ini", strcat(strcpy((char[4096]){ 0 }, base), "[captions]\nsoon = ramp\n")),
         "c1.ini:22: [captions] soon = ramp:", "a number of seconds from 0 to 20");
  EXPECT(tt_write("c2.ini", strcat(strcpy((char[4096]){ 0 }, base), "[captions]\n5 = a\n4 = b\n")),
         "c2.ini:23: [captions] 4 = b:", "must increase");
  EXPECT(tt_write("c3.ini", strcat(strcpy((char[4096]){ 0 }, base), "[captions]\n25 = late\n")), "from 0 to 20");
}

static void other_values(void **st)
{
  (void)st;
  EXPECT(tt_variant("flaps", "flaps = 2"), "bad.ini:9: [aircraft] flaps = 2: unknown flap configuration; allowed: clean | 1+F");
  EXPECT(tt_variant("name", "name = ../etc"), "bad.ini:2: [scenario] name = ../etc:", "letters, digits");
  EXPECT(tt_variant("rolling_resistance", "rolling_resistance = 0.9"), "bad.ini:20:", "0 to 0.5");
}

/* Without [airport] the gear margins are taken against the drawn runway: 45 m wide, [render]
 * runway_length (3000 m) long from threshold_behind (100 m) behind the start, along runway_heading
 * (the initial heading, here 090: the runway runs east, along sim Y); no clearances, nothing drawn */
static void generated_runway_for_the_margins(void **st)
{
  (void)st;
  tsc_error err;
  if (tsc_scenario_load(tt_write("ok.ini", base), NULL, &sc, &err) != 0)
    fail_msg("%s", err.msg);
  const ts_model *m = &sc.model;
  assert_null(m->pavement);
  const ts_pavement *pv = m->runway_area;
  assert_non_null(pv);
  assert_ptr_equal(ts_excursion_pavement(m), pv);
  assert_near(ts_pavement_margin(pv, 0, 0), 22.5, 1e-9);
  assert_near(ts_pavement_margin(pv, 10, 500), 12.5, 1e-9);
  assert_near(ts_pavement_margin(pv, -30, 500), -7.5, 1e-9);
  assert_near(ts_pavement_margin(pv, 0, -105), -5, 1e-9);           /* behind the threshold */
  assert_near(ts_pavement_margin(pv, 0, 2890), 10, 1e-9);           /* 3000 - 100 m: the far end */
  assert_near(ts_pavement_margin(pv, 30, 3000), -hypot(7.5, 100), 1e-9);
  /* E1 on the centreline: W/2 - half the nose wheel span, W/2 - (lym + half the main wheel span) */
  ts_sample smp;
  memset(&smp, 0, sizeof smp);
  ts_excursion_sample(m, &m->initial, &smp);
  assert_near(smp.margin[TS_GEAR_NOSE], 22.5 - 0.5 * m->ac.nose_wheel_span, 1e-9);
  assert_near(smp.margin[TS_GEAR_LEFT], 22.5 - m->lym - 0.5 * m->ac.main_wheel_span, 1e-9);
  assert_true(isnan(smp.clear_wl) && isnan(smp.clear_tail));
  /* [render] moves it: a 1000 m runway with the threshold 10 m behind */
  char text[1024]; /* the base (under 400 bytes) and three lines */
  snprintf(text, sizeof text, "%s[render]\nrunway_length = 1000\nthreshold_behind = 10\n", base);
  if (tsc_scenario_load(tt_write("ok.ini", text), NULL, &sc, &err) != 0)
    fail_msg("%s", err.msg);
  assert_near(ts_pavement_margin(sc.model.runway_area, 0, -15), -5, 1e-9);
  assert_near(ts_pavement_margin(sc.model.runway_area, 0, 985), 5, 1e-9);
}

static void physics2_defaults(void **st)
{
  (void)st;
  tsc_error err;
  if (tsc_scenario_load(tt_write("ok.ini", base), NULL, &sc, &err) != 0)
    fail_msg("%s", err.msg);
  const ts_model *m = &sc.model;
  assert_int_equal(m->tyres, TS_TYRE_SATURATING);
  assert_int_equal(m->load_transfer, 1);
  assert_int_equal(m->env.runway, TS_RWY_DRY);
  assert_near(m->env.friction, 0, 0);
  assert_int_equal(m->ctl.autobrake, TS_AUTOBRAKE_OFF);
  assert_near(ts_schedule_max_abs(&m->ctl.brake_left), 0, 0);
  assert_near(ts_schedule_max_abs(&m->ctl.reverse), 0, 0);
  /* the aircraft file's new data, in SI */
  assert_near(m->ac.cg_height, 3.0, 0);
  assert_near(m->ac.thrust_height, 1.8, 0);
  assert_near(m->ac.main_pressure, 200 * 6894.757, 1e-6);
  assert_near(m->ac.antiskid_speed_min, 20 * 0.514444, 1e-12);
  assert_near(m->ac.brake_deadband, 0.084, 1e-15);
  assert_near(m->ac.reverse_fraction, 0.25, 1e-15);
  assert_near(m->ac.autobrake[TS_AUTOBRAKE_MED].decel, 3.0, 0);
}

static void physics2_keys(void **st)
{
  (void)st;
  tsc_error err;
  const char *p = tt_variant("flaps", "flaps = clean\ntyres = linear\nload_transfer = off");
  if (tsc_scenario_load(p, NULL, &sc, &err) != 0)
    fail_msg("%s", err.msg);
  assert_int_equal(sc.model.tyres, TS_TYRE_LINEAR);
  assert_int_equal(sc.model.load_transfer, 0);
  p = tt_variant("steering", "steering = 0\nbrake_left = 0:0, 5:100\nbrake_right = 40\nautobrake = med\n"
                          "autobrake_from = 2.5\nreverse = 0:0, 3:80");
  if (tsc_scenario_load(p, NULL, &sc, &err) != 0)
    fail_msg("%s", err.msg);
  assert_near(sc.model.ctl.brake_left.v[1], 1.0, 1e-15);
  assert_near(sc.model.ctl.brake_right.v[0], 0.4, 1e-15);
  assert_int_equal(sc.model.ctl.autobrake, TS_AUTOBRAKE_MED);
  assert_near(sc.model.ctl.autobrake_from, 2.5, 0);
  assert_near(sc.model.ctl.reverse.v[1], 0.8, 1e-15);
  p = tt_variant("rolling_resistance", "rolling_resistance = 0.02\nrunway_condition = slush\nfriction = 0.3");
  if (tsc_scenario_load(p, NULL, &sc, &err) != 0)
    fail_msg("%s", err.msg);
  assert_int_equal(sc.model.env.runway, TS_RWY_SLUSH);
  assert_near(sc.model.env.friction, 0.3, 0);
  assert_near(sc.model.env.contaminant_depth, 12.7e-3, 1e-15);   /* the condition's default depth */
  p = tt_variant("rolling_resistance", "runway_condition = standing_water\ncontaminant_depth = 10");
  if (tsc_scenario_load(p, NULL, &sc, &err) != 0)
    fail_msg("%s", err.msg);
  assert_near(sc.model.env.contaminant_depth, 10e-3, 1e-15);
}

static void physics2_bad_values(void **st)
{
  (void)st;
  EXPECT(tt_variant("flaps", "tyres = rankin"), "bad.ini:9: [aircraft] tyres = rankin: unknown tyre law; allowed: linear | saturating");
  EXPECT(tt_variant("flaps", "load_transfer = yes"), "bad.ini:9: [aircraft] load_transfer = yes:", "allowed: off | on");
  EXPECT(tt_variant("steering", "brake = 101"), "bad.ini:16: [controls] brake = 101: 101 % is outside the brake pedal travel (0 to 100 %)");
  EXPECT(tt_variant("steering", "brake = 0:0, 2:-5"), "bad.ini:16:", "point 2: -5 %");
  EXPECT(tt_variant("steering", "brake = 50\nbrake_left = 50"), "bad.ini:17: [controls] brake_left = 50:", "not both (brake is at line 16)");
  EXPECT(tt_variant("steering", "brake_right = 50"), "[controls] brake_left: required key missing", "go together");
  EXPECT(tt_variant("steering", "autobrake = high"), "bad.ini:16: [controls] autobrake = high: unknown autobrake mode; allowed: off | lo | med | max");
  EXPECT(tt_variant("steering", "autobrake_from = 3"), "bad.ini:16: [controls] autobrake_from = 3: needs autobrake = lo, med or max");
  EXPECT(tt_variant("steering", "autobrake = lo\nautobrake_from = 25"), "bad.ini:17: [controls] autobrake_from = 25:",
         "0 to 20 s");
  EXPECT(tt_variant("steering", "reverse = 0:0, 4:120"), "bad.ini:16: [controls] reverse = 0:0, 4:120: point 2: 120 %",
         "the reverse thrust range (0 to 100 %)");
  EXPECT(tt_variant("rolling_resistance", "runway_condition = mud"), "bad.ini:20: [environment] runway_condition = mud:",
         "allowed: dry | wet | wet_grooved | standing_water | slush | compacted_snow | dry_snow | ice | wet_ice");
  EXPECT(tt_variant("rolling_resistance", "friction = 0.01"), "bad.ini:20: [environment] friction = 0.01:", "0.02 to 1");
  EXPECT(tt_variant("rolling_resistance", "friction = 1.5"), "bad.ini:20:", "0.02 to 1");
  EXPECT(tt_variant("rolling_resistance", "contaminant_depth = 5"), "bad.ini:20: [environment] contaminant_depth = 5:",
         "standing_water, slush or dry_snow only");
  EXPECT(tt_variant("rolling_resistance", "runway_condition = slush\ncontaminant_depth = 60"), "bad.ini:21:", "0 to 50 mm");
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(valid_file_resolves_to_si),
    cmocka_unit_test(separate_engines_and_izz_override),
    cmocka_unit_test(unreadable_empty_binary),
    cmocka_unit_test(unknown_section_and_key),
    cmocka_unit_test(non_numeric_values),
    cmocka_unit_test(mass_limits),
    cmocka_unit_test(cg_limits),
    cmocka_unit_test(steering_limit),
    cmocka_unit_test(thrust_limits),
    cmocka_unit_test(duration_and_rate),
    cmocka_unit_test(schedule_times),
    cmocka_unit_test(aircraft_type),
    cmocka_unit_test(missing_required),
    cmocka_unit_test(resource_limits),
    cmocka_unit_test(captions),
    cmocka_unit_test(other_values),
    cmocka_unit_test(generated_runway_for_the_margins),
    cmocka_unit_test(physics2_defaults),
    cmocka_unit_test(physics2_keys),
    cmocka_unit_test(physics2_bad_values),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
