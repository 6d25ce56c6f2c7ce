/* Aerodynamics from the airspeed: the side force and yawing moment of physics-notes-2 4.2 against
 * its worked example, the weathercock and rudder signs (notes-2 10.8), the rudder limiter (4.3). */
#include "tt.h"

#include <math.h>
#include <stdio.h>

#include "ts_aero.h"
#include "ts_wind.h"

static ts_model lateral(void)
{
  ts_model m;
  tt_a319(&m, 62200, 25);
  m.lateral_aero = 1;
  m.rho = 1.225;
  return m;
}

static void worked_example(void **st)
{
  (void)st;
  ts_model m = lateral();
  /* notes-2 4.2: V = 60 m/s, crosswind 15 m/s from the right: beta 14.0 deg, Y = -45 kN,
   * N = +273 kN m; holding heading needs -14.5 deg of rudder */
  m.env.wind_speed = 15.0;
  m.env.wind_from = 90 * TT_DEG;
  ts_state s = { 0, 0, 0, 0, 60.0, 0, 0 };
  ts_air air = ts_wind_air(&m, &s);
  assert_near(air.beta / TT_DEG, 14.0, 0.05);
  ts_aero_forces a = ts_aero_full(&m, &air, 0.0, 0.0);
  printf("  notes-2 4.2 example: beta %.2f deg, Y %.1f kN, N %.1f kN m\n", air.beta / TT_DEG, a.side / 1e3, a.mz / 1e3);
  assert_near(a.side, -45e3, 0.5e3);
  assert_near(a.mz, 273e3, 1.5e3);
  a = ts_aero_full(&m, &air, 0.0, -14.5 * TT_DEG);
  assert_true(fabs(a.mz) < 0.01 * 273e3);
  /* the side force of the drag is separate: fy = side - D va / V_a */
  assert_near(a.fy - a.side, -a.drag * air.va / air.speed, 1e-6 * a.drag);
}

static void weathercock_and_rudder_signs(void **st)
{
  (void)st;
  ts_model m = lateral();
  /* notes-2 10.8: heading 000, wind 090/15 kt, 30 m/s, no rudder: beta > 0, N > 0, Y < 0 */
  m.env.wind_speed = 15 * 0.514444;
  m.env.wind_from = 90 * TT_DEG;
  ts_state s = { 0, 0, 0, 0, 30.0, 0, 0 };
  ts_air air = ts_wind_air(&m, &s);
  ts_aero_forces a = ts_aero_full(&m, &air, 0.0, 0.0);
  assert_true(air.beta > 0.0);
  assert_true(a.mz > 0.0);
  assert_true(a.side < 0.0);
  /* right rudder (+): nose-right moment, side force to the left; in still air */
  m.env.wind_speed = 0.0;
  air = ts_wind_air(&m, &s);
  a = ts_aero_full(&m, &air, 0.0, 10 * TT_DEG);
  const double q = 0.5 * 1.225 * 30.0 * 30.0 * 122.6;
  assert_near(a.mz, q * 34.10 * 0.11 * 10 * TT_DEG, 1e-6 * a.mz);
  assert_near(a.side, q * -0.30 * 10 * TT_DEG, 1e-6 * fabs(a.side));
  /* yaw damping: nose-right rate gives a nose-left moment */
  a = ts_aero_full(&m, &air, 0.1, 0.0);
  assert_near(a.mz, q * 34.10 * -0.15 * 0.1 * 34.10 / 60.0, 1e-6 * fabs(a.mz));
  /* off: drag and lift only */
  m.lateral_aero = 0;
  a = ts_aero_full(&m, &air, 0.1, 10 * TT_DEG);
  assert_true(a.side == 0.0 && a.mz == 0.0 && a.rudder == 0.0);
}

static void rudder_limiter(void **st)
{
  (void)st;
  ts_model m = lateral();
  const double kt = 0.514444;
  /* notes-2 4.3 (AMM 27-90-00): 30 deg to 140 kt, 14.5 at 200 kt, 8.8 at 240 kt */
  assert_near(ts_aero_rudder_limit(&m, 100 * kt) / TT_DEG, 30.0, 1e-9);
  assert_near(ts_aero_rudder_limit(&m, 140 * kt) / TT_DEG, 30.0, 1e-9);
  assert_near(ts_aero_rudder_limit(&m, 200 * kt) / TT_DEG, 14.5, 0.3);
  assert_near(ts_aero_rudder_limit(&m, 240 * kt) / TT_DEG, 8.8, 1.5);
  /* the command is clipped at the limit */
  ts_state s = { 0, 0, 0, 0, 200 * kt, 0, 0 };
  m.rho = 1.225;
  ts_air air = ts_wind_air(&m, &s);
  ts_aero_forces a = ts_aero_full(&m, &air, 0.0, 30 * TT_DEG);
  assert_near(a.rudder, ts_aero_rudder_limit(&m, 200 * kt), 1e-12);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(worked_example),
    cmocka_unit_test(weathercock_and_rudder_signs),
    cmocka_unit_test(rudder_limiter),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
