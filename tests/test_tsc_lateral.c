/* The Physics III keys (tsc_lateral: wind, rudder, tiller, pedals, nws, engine failure, rotation,
 * drag, lateral_aero): defaults, values in SI, and every bad input failing with one message that
 * names the file, the line, the key, the value and what is allowed. The base file is that of
 * test_tsc_scenario.c. */
#include "tt.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tsc_scenario.h"

static const char base[] =
  "[scenario]\n"                    /* 1 */
  "name = test_case\n"              /* 2 */
  "duration = 20\n"                 /* 3 */
  "sample_rate = 25\n"              /* 4 */
  "[aircraft]\n"                    /* 5 */
  "type = a319\n"                   /* 6 */
  "mass = 62400\n"                  /* 7 */
  "cg = 21\n"                       /* 8 */
  "flaps = clean\n"                 /* 9 */
  "[initial]\n"                     /* 10 */
  "vx = 10\n"                       /* 11 */
  "heading = 90\n"                  /* 12 */
  "yaw_rate = 1\n"                  /* 13 */
  "[controls]\n"                    /* 14 */
  "thrust = 18.2\n"                 /* 15 */
  "steering = 0:0, 2:0, 4:10, 9:10\n" /* 16 */
  "[environment]\n"                 /* 17 */
  "elevation = 25\n"                /* 18 */
  "isa_deviation = 5.9\n"           /* 19 */
  "rolling_resistance = 0.02\n";    /* 20 */

static tsc_scenario sc;

/* base with the line starting with `key =` replaced by `line` (or removed when line is "") */
static const char *variant(const char *key, const char *line)
{
  static char out[4096];
  out[0] = '\0';
  char copy[sizeof base];
  strcpy(copy, base);
  size_t klen = strlen(key);
  int replaced = 0;
  for (char *l = strtok(copy, "\n"); l; l = strtok(NULL, "\n")) {
    if (!replaced && strncmp(l, key, klen) == 0 && l[klen] == ' ') {
      replaced = 1;
      if (line[0])
        strcat(strcat(out, line), "\n");
      continue;
    }
    strcat(strcat(out, l), "\n");
  }
  if (!replaced)
    fail_msg("no key %s in base", key);
  return tt_write("bad.ini", out);
}

static void expect_error(const char *path, const char *const *needles)
{
  tsc_error err;
  assert_int_equal(tsc_scenario_load(path, NULL, &sc, &err), -1);
  for (; *needles; needles++)
    if (!strstr(err.msg, *needles))
      fail_msg("message\n  %s\nlacks\n  %s", err.msg, *needles);
}

#define EXPECT(path, ...) expect_error((path), (const char *const[]){ __VA_ARGS__, NULL })

static void physics3_keys(void **st)
{
  (void)st;
  tsc_error err;
  /* defaults: lateral aerodynamics on, no wind, no rudder, no failure, `steering` followed exactly */
  if (tsc_scenario_load(tt_write("ok.ini", base), NULL, &sc, &err) != 0)
    fail_msg("%s", err.msg);
  assert_int_equal(sc.model.lateral_aero, 1);
  assert_near(sc.model.env.wind_speed, 0, 0);
  assert_near(ts_schedule_max_abs(&sc.model.ctl.rudder), 0, 0);
  assert_true(sc.model.ctl.engine_failure[0] < 0 && sc.model.ctl.engine_failure[1] < 0);
  assert_int_equal(sc.model.ctl.steer_law, 0);   /* 5 deg/s, within the 12 deg/s slew */
  const char *p = variant("steering", "tiller = 0:0, 2:75\npedals = -50\nrudder = 0:0, 3:-20\n"
                                      "engine_failure_right = 4.5");
  if (tsc_scenario_load(p, NULL, &sc, &err) != 0)
    fail_msg("%s", err.msg);
  assert_int_equal(sc.model.ctl.steer_law, 1);
  assert_int_equal(sc.model.ctl.steer_tiller, 1);
  assert_near(sc.model.ctl.tiller.v[1], 75 * TT_DEG, 1e-15);
  assert_near(sc.model.ctl.pedals.v[0], -0.5, 1e-15);
  assert_near(sc.model.ctl.rudder.v[1], -20 * TT_DEG, 1e-15);
  assert_near(sc.model.ctl.engine_failure[1], 4.5, 0);
  /* pedals without rudder move the rudder: full pedal, full travel */
  p = variant("steering", "pedals = 0:0, 1:100");
  if (tsc_scenario_load(p, NULL, &sc, &err) != 0)
    fail_msg("%s", err.msg);
  assert_near(sc.model.ctl.rudder.v[1], 30 * TT_DEG, 1e-12);
  /* a steering step steeper than 12 deg/s slews */
  p = variant("steering", "steering = 0:0, 1:0, 1.5:10");
  if (tsc_scenario_load(p, NULL, &sc, &err) != 0)
    fail_msg("%s", err.msg);
  assert_int_equal(sc.model.ctl.steer_law, 1);
  assert_int_equal(sc.model.ctl.steer_tiller, 0);
  /* wind: true direction, turned into the sim frame by [location] heading */
  p = variant("rolling_resistance", "wind_speed = 12\nwind_from = 270\ngust = 0:0, 5:6\n[location]\nlatitude = 50\n"
                                    "longitude = 5\nheading = 180");
  if (tsc_scenario_load(p, NULL, &sc, &err) != 0)
    fail_msg("%s", err.msg);
  assert_near(sc.model.env.wind_speed, 12, 0);
  assert_near(sc.model.env.wind_from, 90 * TT_DEG, 1e-12);
  assert_near(sc.model.env.gust.v[1], 6, 0);
  p = variant("flaps", "flaps = clean\nlateral_aero = off");
  if (tsc_scenario_load(p, NULL, &sc, &err) != 0)
    fail_msg("%s", err.msg);
  assert_int_equal(sc.model.lateral_aero, 0);
  p = variant("steering", "nws = off\nrudder = 30");
  if (tsc_scenario_load(p, NULL, &sc, &err) != 0)
    fail_msg("%s", err.msg);
  assert_int_equal(sc.model.ctl.nws_off, 1);
  assert_int_equal(sc.model.ctl.steer_law, 0);
  p = variant("flaps", "flaps = 1+F\ndrag = buildup");
  if (tsc_scenario_load(p, NULL, &sc, &err) != 0)
    fail_msg("%s", err.msg);
  assert_near(sc.model.cd, 0.073, 1e-15);
  p = variant("steering", "rotate_speed = 74\npitch_rate = 2.5");
  if (tsc_scenario_load(p, NULL, &sc, &err) != 0)
    fail_msg("%s", err.msg);
  assert_near(sc.model.ctl.rotate_speed, 74, 0);
  assert_near(sc.model.ctl.pitch_rate, 2.5 * TT_DEG, 1e-15);
}

static void physics3_bad_values(void **st)
{
  (void)st;
  EXPECT(variant("steering", "rudder = 31"), "bad.ini:16: [controls] rudder = 31: point 1: 31 deg is outside the rudder travel (-30 to 30 deg)");
  EXPECT(variant("steering", "rudder = 0:0, 2:x"), "bad.ini:16: [controls] rudder = 0:0, 2:x:");
  EXPECT(variant("thrust", "thrust = 18.2\ntiller = 10"), "bad.ini:16: [controls] tiller = 10:",
         "not both (steering is at line 17)");
  EXPECT(variant("steering", "tiller = 0:0, 1:80"), "bad.ini:16:", "point 2: 80 deg is outside the handwheel travel");
  EXPECT(variant("steering", "pedals = 101"), "bad.ini:16: [controls] pedals = 101:", "the pedal travel (-100 to 100 %)");
  EXPECT(variant("steering", "engine_failure_left = 21"), "bad.ini:16: [controls] engine_failure_left = 21:", "0 to 20 s");
  EXPECT(variant("steering", "engine_failure_right = -1"), "bad.ini:16: [controls] engine_failure_right = -1:");
  EXPECT(variant("steering", "nws = maybe"), "bad.ini:16: [controls] nws = maybe:", "allowed: off | on");
  EXPECT(variant("thrust", "thrust = 18.2\nnws = off"), "bad.ini:16: [controls] nws = off:", "cannot go with steering");
  EXPECT(variant("rolling_resistance", "wind_speed = 51"), "bad.ini:20: [environment] wind_speed = 51:", "0 to 50 m/s");
  EXPECT(variant("rolling_resistance", "wind_speed = 5\nwind_from = 361"), "bad.ini:21: [environment] wind_from = 361:",
         "0 to 360 deg");
  EXPECT(variant("rolling_resistance", "wind_from = 90"), "[environment] wind_speed: required key missing");
  EXPECT(variant("rolling_resistance", "wind_speed = 5\ngust = 0:0, 2:-3"), "bad.ini:21: [environment] gust = 0:0, 2:-3:",
         "point 2: -3 m/s is outside the gust range (0 to 30 m/s)");
  EXPECT(variant("flaps", "lateral_aero = yes"), "bad.ini:9: [aircraft] lateral_aero = yes:", "allowed: off | on");
  EXPECT(variant("flaps", "drag = fitted"), "bad.ini:9: [aircraft] drag = fitted:", "allowed: calibrated | buildup");
  EXPECT(variant("steering", "rotate_speed = 0"), "bad.ini:16: [controls] rotate_speed = 0:", "more than 0 and at most 120 m/s");
  EXPECT(variant("steering", "pitch_rate = 2"), "bad.ini:16: [controls] pitch_rate = 2: needs rotate_speed");
  EXPECT(variant("steering", "rotate_speed = 70\npitch_rate = 12"), "bad.ini:17: [controls] pitch_rate = 12:", "at most 10 deg/s");
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(physics3_keys),
    cmocka_unit_test(physics3_bad_values),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
