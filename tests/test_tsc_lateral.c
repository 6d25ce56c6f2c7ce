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
#include "tt_scenario.h"

static const char *const base = tt_base_scenario;
static tsc_scenario sc;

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
  const char *p = tt_variant("steering", "tiller = 0:0, 2:75\npedals = -50\nrudder = 0:0, 3:-20\n"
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
  p = tt_variant("steering", "pedals = 0:0, 1:100");
  if (tsc_scenario_load(p, NULL, &sc, &err) != 0)
    fail_msg("%s", err.msg);
  assert_near(sc.model.ctl.rudder.v[1], 30 * TT_DEG, 1e-12);
  /* a steering step steeper than 12 deg/s slews */
  p = tt_variant("steering", "steering = 0:0, 1:0, 1.5:10");
  if (tsc_scenario_load(p, NULL, &sc, &err) != 0)
    fail_msg("%s", err.msg);
  assert_int_equal(sc.model.ctl.steer_law, 1);
  assert_int_equal(sc.model.ctl.steer_tiller, 0);
  /* wind: true direction, turned into the sim frame by [location] heading */
  p = tt_variant("rolling_resistance", "wind_speed = 12\nwind_from = 270\ngust = 0:0, 5:6\n[location]\nlatitude = 50\n"
                                    "longitude = 5\nheading = 180");
  if (tsc_scenario_load(p, NULL, &sc, &err) != 0)
    fail_msg("%s", err.msg);
  assert_near(sc.model.env.wind_speed, 12, 0);
  assert_near(sc.model.env.wind_from, 90 * TT_DEG, 1e-12);
  assert_near(sc.model.env.gust.v[1], 6, 0);
  p = tt_variant("flaps", "flaps = clean\nlateral_aero = off");
  if (tsc_scenario_load(p, NULL, &sc, &err) != 0)
    fail_msg("%s", err.msg);
  assert_int_equal(sc.model.lateral_aero, 0);
  p = tt_variant("steering", "nws = off\nrudder = 30");
  if (tsc_scenario_load(p, NULL, &sc, &err) != 0)
    fail_msg("%s", err.msg);
  assert_int_equal(sc.model.ctl.nws_off, 1);
  assert_int_equal(sc.model.ctl.steer_law, 0);
  p = tt_variant("flaps", "flaps = 1+F\ndrag = buildup");
  if (tsc_scenario_load(p, NULL, &sc, &err) != 0)
    fail_msg("%s", err.msg);
  assert_near(sc.model.cd, 0.073, 1e-15);
  p = tt_variant("steering", "rotate_speed = 74\npitch_rate = 2.5");
  if (tsc_scenario_load(p, NULL, &sc, &err) != 0)
    fail_msg("%s", err.msg);
  assert_near(sc.model.ctl.rotate_speed, 74, 0);
  assert_near(sc.model.ctl.pitch_rate, 2.5 * TT_DEG, 1e-15);
}

static void physics3_bad_values(void **st)
{
  (void)st;
  EXPECT(tt_variant("steering", "rudder = 31"), "bad.ini:16: [controls] rudder = 31: point 1: 31 deg is outside the rudder travel (-30 to 30 deg)");
  EXPECT(tt_variant("steering", "rudder = 0:0, 2:x"), "bad.ini:16: [controls] rudder = 0:0, 2:x:");
  EXPECT(tt_variant("thrust", "thrust = 18.2\ntiller = 10"), "bad.ini:16: [controls] tiller = 10:",
         "not both (steering is at line 17)");
  EXPECT(tt_variant("steering", "tiller = 0:0, 1:80"), "bad.ini:16:", "point 2: 80 deg is outside the handwheel travel");
  EXPECT(tt_variant("steering", "pedals = 101"), "bad.ini:16: [controls] pedals = 101:", "the pedal travel (-100 to 100 %)");
  EXPECT(tt_variant("steering", "engine_failure_left = 21"), "bad.ini:16: [controls] engine_failure_left = 21:", "0 to 20 s");
  EXPECT(tt_variant("steering", "engine_failure_right = -1"), "bad.ini:16: [controls] engine_failure_right = -1:");
  EXPECT(tt_variant("steering", "nws = maybe"), "bad.ini:16: [controls] nws = maybe:", "allowed: off | on");
  EXPECT(tt_variant("thrust", "thrust = 18.2\nnws = off"), "bad.ini:16: [controls] nws = off:", "cannot go with steering");
  EXPECT(tt_variant("rolling_resistance", "wind_speed = 51"), "bad.ini:20: [environment] wind_speed = 51:", "0 to 50 m/s");
  EXPECT(tt_variant("rolling_resistance", "wind_speed = 5\nwind_from = 361"), "bad.ini:21: [environment] wind_from = 361:",
         "0 to 360 deg");
  EXPECT(tt_variant("rolling_resistance", "wind_from = 90"), "[environment] wind_speed: required key missing");
  EXPECT(tt_variant("rolling_resistance", "wind_speed = 5\ngust = 0:0, 2:-3"), "bad.ini:21: [environment] gust = 0:0, 2:-3:",
         "point 2: -3 m/s is outside the gust range (0 to 30 m/s)");
  EXPECT(tt_variant("flaps", "lateral_aero = yes"), "bad.ini:9: [aircraft] lateral_aero = yes:", "allowed: off | on");
  EXPECT(tt_variant("flaps", "drag = fitted"), "bad.ini:9: [aircraft] drag = fitted:", "allowed: calibrated | buildup");
  EXPECT(tt_variant("steering", "rotate_speed = 0"), "bad.ini:16: [controls] rotate_speed = 0:", "more than 0 and at most 120 m/s");
  EXPECT(tt_variant("steering", "pitch_rate = 2"), "bad.ini:16: [controls] pitch_rate = 2: needs rotate_speed");
  EXPECT(tt_variant("steering", "rotate_speed = 70\npitch_rate = 12"), "bad.ini:17: [controls] pitch_rate = 12:", "at most 10 deg/s");
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(physics3_keys),
    cmocka_unit_test(physics3_bad_values),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
