/* Bartel & Young lapse against its published form (physics-notes 4.1); reverse thrust against
 * physics-notes-2 3.5. */
#include "tt.h"

#include <math.h>

#include "ts_runway.h"
#include "ts_thrust.h"

static void static_sea_level_is_full_thrust(void **st)
{
  (void)st;
  assert_near(ts_thrust_lapse_bartel_young(5.9, 0.0, 1.0), 1.0, 1e-3);
}

static void sea_level_polynomial(void **st)
{
  (void)st;
  /* Bartel & Young's sea-level form (openap thrust.py) is 1 - 1.0814 M + 0.6916 M^2 at BPR 5.9.
   * The pressure-ratio form used here has fitted polynomials with Z(1) = 1.0067, X(1) = 1.0006,
   * so the two published forms differ by up to 0.0022 at M = 0.3; hold the code to that. */
  const double g0 = 0.0606 * 5.9 + 0.6337;
  const double c1 = 0.377 * 6.9 / sqrt((1 + 0.82 * 5.9) * g0), c2 = 0.23 + 0.19 * sqrt(5.9);
  assert_near(c1, 1.0814, 1e-4);
  for (double mach = 0.0; mach <= 0.3; mach += 0.05)
    assert_near(ts_thrust_lapse_bartel_young(5.9, mach, 1.0), 1.0 - c1 * mach + c2 * mach * mach, 2.3e-3);
  /* physics-notes 4.1: 0.921 at 26.4 m/s (M 0.077), 0.785 at 80.6 m/s (M 0.235) */
  assert_near(ts_thrust_lapse_bartel_young(5.9, 0.077, 1.0), 0.921, 1e-3);
  assert_near(ts_thrust_lapse_bartel_young(5.9, 0.235, 1.0), 0.785, 3e-3);
}

static void lower_pressure_lowers_thrust(void **st)
{
  (void)st;
  assert_true(ts_thrust_lapse_bartel_young(5.9, 0.1, 0.8) < ts_thrust_lapse_bartel_young(5.9, 0.1, 1.0));
}

static void engine_thrust_scales_with_throttle(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 60000, 25);
  m.ac.lapse = TS_LAPSE_NONE;
  assert_near(ts_thrust_engine(&m, 0.5, 50.0), 0.5 * 97890.0, 1e-6);
  m.ac.lapse = TS_LAPSE_BARTEL_YOUNG;
  const double mach = 50.0 / m.sound_speed;
  assert_near(ts_thrust_engine(&m, 1.0, 50.0), 97890.0 * ts_thrust_lapse_bartel_young(5.9, mach, 1.0), 1e-6);
  assert_near(ts_thrust_engine(&m, 0.0, 50.0), 0.0, 0.0);
}

static void reverse_thrust(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 62200, 21);
  /* 25 % of 97.89 kN per engine at 60-130 kt: 2 x 24.5 = 49 kN, 0.79 m/s^2 at 62.2 t */
  assert_near(ts_thrust_reverse(&m, 1.0, 100 * TS_KT), 0.25 * 97890, 1e-6);
  assert_near(2 * ts_thrust_reverse(&m, 1.0, 130 * TS_KT) / 62200, 0.79, 0.005);
  /* -0.25 T clamp((V - 30) / 40, 0, 1): half at 50 kt, nothing at or below 30 kt */
  assert_near(ts_thrust_reverse(&m, 1.0, 50 * TS_KT), 0.5 * 0.25 * 97890, 1e-6);
  assert_near(ts_thrust_reverse(&m, 1.0, 30 * TS_KT), 0.0, 1e-9);
  assert_near(ts_thrust_reverse(&m, 1.0, 0.0), 0.0, 0);
  assert_near(ts_thrust_reverse(&m, 0.4, 100 * TS_KT), 0.4 * 0.25 * 97890, 1e-6);
  assert_near(ts_thrust_reverse(&m, 0.0, 100 * TS_KT), 0.0, 0);
}

static void engine_failure_decays_to_windmill_drag(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 62200, 25);
  m.ctl.engine_failure[0] = 2.0;
  const double q = 0.5 * 1.225 * 60.0 * 60.0;
  /* notes-2 5.1: D_wm = 0.15 q 2.36 m^2, about 0.8 kN at 60 m/s */
  const double wm = 0.15 * q * 2.36;
  assert_near(wm, 0.8e3, 0.03e3);
  assert_near(ts_thrust_failed(&m, 0, 1.999, 80e3, q), 80e3, 0.0);      /* before: running */
  assert_near(ts_thrust_failed(&m, 0, 2.0, 80e3, q), 80e3, 1e-9);
  /* tau = 1 s: T = T_wm + (T0 - T_wm) e^-1 after 1 s; down to 5 % after 3 s */
  assert_near(ts_thrust_failed(&m, 0, 3.0, 80e3, q), -wm + (80e3 + wm) * exp(-1.0), 1e-6);
  assert_near((ts_thrust_failed(&m, 0, 5.0, 80e3, q) + wm) / (80e3 + wm), 0.05, 0.001);
  assert_near(ts_thrust_failed(&m, 0, 60.0, 80e3, q), -wm, 1e-9);
  /* the other engine keeps its setting */
  assert_near(ts_thrust_failed(&m, 1, 60.0, 80e3, q), 80e3, 0.0);
  assert_int_equal(ts_thrust_engine_out(&m, 0, 2.0), 1);
  assert_int_equal(ts_thrust_engine_out(&m, 0, 1.9), 0);
  assert_int_equal(ts_thrust_engine_out(&m, 1, 60.0), 0);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(static_sea_level_is_full_thrust),
    cmocka_unit_test(sea_level_polynomial),
    cmocka_unit_test(lower_pressure_lowers_thrust),
    cmocka_unit_test(engine_thrust_scales_with_throttle),
    cmocka_unit_test(reverse_thrust),
    cmocka_unit_test(engine_failure_decays_to_windmill_drag),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
