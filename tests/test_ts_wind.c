/* Wind and the air-relative velocity against physics-notes-2 4.1. */
#include "tt.h"

#include <math.h>

#include "ts_wind.h"

static void wind_from_the_right(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 62200, 25);
  /* notes-2 4.1: heading 000, wind from 090 at W gives w_y = -W, v_a = +W, beta > 0 */
  m.env.wind_speed = 10.0;
  m.env.wind_from = 90 * TT_DEG;
  ts_state s = { 0, 0, 0, 0, 0.0, 0.0, 0 };
  ts_air a = ts_wind_air(&m, &s);
  assert_near(a.wx, 0.0, 1e-12);
  assert_near(a.wy, -10.0, 1e-12);
  assert_near(a.va, 10.0, 1e-12);
  assert_near(a.beta, TS_PI / 2, 1e-12);
  assert_near(a.crosswind, 10.0, 1e-12);
  assert_near(a.headwind, 0.0, 1e-12);
  s.vx = 30.0;
  a = ts_wind_air(&m, &s);
  assert_near(a.beta, atan2(10.0, 30.0), 1e-12);
  assert_near(a.speed, hypot(30.0, 10.0), 1e-12);
}

static void headwind_and_heading(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 62200, 25);
  m.env.wind_speed = 8.0;
  m.env.wind_from = 270 * TT_DEG;        /* from the west */
  ts_state s = { 0, 0, 0, 270 * TT_DEG, 20.0, 0.0, 0 };   /* heading west: a pure headwind */
  ts_air a = ts_wind_air(&m, &s);
  assert_near(a.headwind, 8.0, 1e-12);
  assert_near(a.crosswind, 0.0, 1e-12);
  assert_near(a.ua, 28.0, 1e-12);
  assert_near(a.va, 0.0, 1e-12);
  s.psi = 0.0;                           /* heading north: wind from the left */
  a = ts_wind_air(&m, &s);
  assert_near(a.crosswind, -8.0, 1e-12);
  assert_near(a.va, -8.0, 1e-12);
  assert_true(a.beta < 0.0);
}

static void gust_adds_to_the_speed(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 62200, 25);
  m.env.wind_speed = 5.0;
  m.env.wind_from = 0.0;
  m.env.gust.n = 2;
  m.env.gust.t[0] = 1.0; m.env.gust.v[0] = 0.0;
  m.env.gust.t[1] = 3.0; m.env.gust.v[1] = 4.0;
  ts_state s = { 2.0, 0, 0, 0, 10.0, 0, 0 };
  ts_air a = ts_wind_air(&m, &s);
  assert_near(a.wind, 7.0, 1e-12);
  assert_near(a.ua, 17.0, 1e-12);
}

static void no_wind_is_the_ground_velocity(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 62200, 25);
  ts_state s = { 0, 0, 0, 1.234, 31.7, -0.37, 0.01 };
  ts_air a = ts_wind_air(&m, &s);
  assert_true(a.ua == s.vx && a.va == s.vy);
  assert_true(a.headwind == 0.0 && a.crosswind == 0.0);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(wind_from_the_right),
    cmocka_unit_test(headwind_and_heading),
    cmocka_unit_test(gust_adds_to_the_speed),
    cmocka_unit_test(no_wind_is_the_ground_velocity),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
