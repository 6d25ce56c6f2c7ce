/* [pilot]: polylines and named centrelines, the speed schedule over distance, every key validated
 * with its line. */
#include "tt.h"

#include <math.h>
#include <string.h>

#include "tsc_pilot.h"

static ts_pavement pv;
static ts_pilot p;

static int read_text(const char *text, const ts_pavement *pav, tsc_error *err)
{
  tsc_ini ini;
  if (tsc_ini_parse(&ini, "s.ini", text, strlen(text), err) != 0) {
    tsc_ini_free(&ini);
    return -2;
  }
  const int rc = tsc_pilot_read(&ini, pav, &p, err);
  tsc_ini_free(&ini);
  return rc;
}

static void reads_a_polyline_and_a_schedule(void **st)
{
  (void)st;
  tsc_error err;
  assert_int_equal(read_text("[pilot]\npath = 0:0, 100:0, 100:50\nspeed = 0:5, 100:2\ntechnique = oversteer\n"
                             "steer_rate = 20\nthrottle_max = 30\n", NULL, &err), 1);
  assert_int_equal(p.n, 3);
  assert_near(p.s[2], 150.0, 1e-12);
  assert_int_equal(p.technique, TS_TECH_OVERSTEER);
  assert_near(ts_schedule_eval(&p.speed, 50), 3.5, 1e-12);
  assert_near(p.steer_rate, 20 * TT_DEG, 1e-12);
  assert_near(p.throttle_max, 0.3, 1e-12);
  assert_int_equal(p.steer_with, TS_STEER_WITH_TILLER);   /* the default */
  assert_int_equal(read_text("[pilot]\npath = 0:0, 100:0\nspeed = 5\nsteer_with = nose_wheel\n", NULL, &err), 1);
  assert_int_equal(p.steer_with, TS_STEER_WITH_NOSE_WHEEL);
  assert_int_equal(read_text("[scenario]\nname = x\n", NULL, &err), 0);
}

static void named_paths_come_from_the_airport(void **st)
{
  (void)st;
  ts_pavement_init(&pv);
  const double x[] = { 0, 50, 80 }, y[] = { 0, 0, 30 };
  assert_int_equal(ts_pavement_add_strip(&pv, x, y, 3, 15, TS_AREA_TAXIWAY, "A", 1), 0);
  tsc_error err;
  assert_int_equal(read_text("[pilot]\npath = taxiway:A\nspeed = 5\n", &pv, &err), 1);
  assert_int_equal(p.n, 3);
  assert_near(p.x[2], 80, 0);
  assert_int_equal(read_text("[pilot]\npath = taxiway:Z\nspeed = 5\n", &pv, &err), -1);
  assert_non_null(strstr(err.msg, "s.ini:2: [pilot] path = taxiway:Z"));
  assert_non_null(strstr(err.msg, "no taxiway centreline"));
  assert_int_equal(read_text("[pilot]\npath = runway:A\nspeed = 5\n", NULL, &err), -1);
  assert_non_null(strstr(err.msg, "needs an [airport]"));
}

static void expect_bad(const char *text, const char *needle)
{
  tsc_error err;
  memset(&err, 0, sizeof err);
  assert_int_equal(read_text(text, NULL, &err), -1);
  if (!strstr(err.msg, needle))
    fail_msg("message \"%s\" lacks \"%s\"", err.msg, needle);
}

static void bad_values_name_the_line(void **st)
{
  (void)st;
  expect_bad("[pilot]\nspeed = 5\n", "path");
  expect_bad("[pilot]\npath = 0:0\nspeed = 5\n", "at least 2 points");
  expect_bad("[pilot]\npath = 0:0, 0:0\nspeed = 5\n", "at least 2 points");
  expect_bad("[pilot]\npath = 0:0, 10\nspeed = 5\n", "s.ini:2: [pilot] path = 0:0, 10: point 2");
  expect_bad("[pilot]\npath = 0:0, 10:x\nspeed = 5\n", "point 2");
  expect_bad("[pilot]\npath = 0:0, 10:0\n", "speed");
  expect_bad("[pilot]\npath = 0:0, 10:0\nspeed = 0:5, 10:50\n", "point 2: 50 m/s is outside 0 to 40");
  expect_bad("[pilot]\npath = 0:0, 10:0\nspeed = 10:5, 5:3\n", "distances along the path");
  expect_bad("[pilot]\npath = 0:0, 10:0\nspeed = 5\ntechnique = hope\n", "cockpit_over_centreline");
  expect_bad("[pilot]\npath = 0:0, 10:0\nspeed = 5\nsteer_with = rudder\n", "s.ini:4: [pilot] steer_with = rudder");
  expect_bad("[pilot]\npath = 0:0, 10:0\nspeed = 5\nsteer_with = rudder\n", "nose_wheel");
  expect_bad("[pilot]\npath = 0:0, 10:0\nspeed = 5\nrate = 0\n", "s.ini:4: [pilot] rate = 0");
  expect_bad("[pilot]\npath = 0:0, 10:0\nspeed = 5\nlookahead_min = 0.5\n", "lookahead");
}

static void controls_the_pilot_sets_are_refused(void **st)
{
  (void)st;
  const char *text = "[controls]\nsteering = 3\n[pilot]\npath = 0:0, 10:0\nspeed = 5\n";
  tsc_ini ini;
  tsc_error err;
  assert_int_equal(tsc_ini_parse(&ini, "s.ini", text, strlen(text), &err), 0);
  assert_int_equal(tsc_pilot_check_controls(&ini, &err), -1);
  assert_non_null(strstr(err.msg, "s.ini:2: [controls] steering = 3: the [pilot] (line 3)"));
  tsc_ini_free(&ini);
  const char *t2 = "[controls]\ntiller = 75\n[pilot]\npath = 0:0, 10:0\nspeed = 5\n";
  assert_int_equal(tsc_ini_parse(&ini, "s.ini", t2, strlen(t2), &err), 0);
  assert_int_equal(tsc_pilot_check_controls(&ini, &err), -1);
  assert_non_null(strstr(err.msg, "s.ini:2: [controls] tiller = 75: the [pilot] (line 3)"));
  tsc_ini_free(&ini);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(reads_a_polyline_and_a_schedule),
    cmocka_unit_test(named_paths_come_from_the_airport),
    cmocka_unit_test(bad_values_name_the_line),
    cmocka_unit_test(controls_the_pilot_sets_are_refused),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
