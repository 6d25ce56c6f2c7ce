/* ISA values against the published standard atmosphere (ICAO Doc 7488 / US 1976 tables). */
#include "tt.h"

#include "ts_atmosphere.h"

static void sea_level_standard(void **st)
{
  (void)st;
  ts_atmosphere a = ts_atmosphere_at(0.0, 0.0);
  assert_near(a.temperature, 288.15, 1e-9);
  assert_near(a.pressure, 101325.0, 1e-6);
  assert_rel(a.density, 1.2250, 1e-4);      /* tabulated 1.2250 kg/m^3 */
  assert_rel(a.sound_speed, 340.294, 1e-5); /* tabulated 340.294 m/s */
}

static void one_kilometre(void **st)
{
  (void)st;
  ts_atmosphere a = ts_atmosphere_at(1000.0, 0.0);
  assert_near(a.temperature, 281.65, 1e-9);
  assert_rel(a.pressure, 89874.6, 1e-4);    /* tabulated 89 875 Pa */
  assert_rel(a.density, 1.1117, 2e-4);      /* tabulated 1.1117 kg/m^3 */
}

static void hot_day_changes_density_not_pressure(void **st)
{
  (void)st;
  ts_atmosphere std = ts_atmosphere_at(25.0, 0.0);
  ts_atmosphere hot = ts_atmosphere_at(25.0, 5.9);
  assert_near(hot.pressure, std.pressure, 1e-9);
  assert_near(hot.temperature, std.temperature + 5.9, 1e-9);
  /* physics-notes 4.2, Table II airport: T 293.89 K, p 101 025 Pa, rho 1.1975 kg/m^3, a 343.7 m/s */
  assert_rel(hot.pressure, 101025.0, 2e-5);
  assert_rel(hot.density, 1.1975, 1e-4);
  assert_rel(hot.sound_speed, 343.7, 2e-4);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(sea_level_standard),
    cmocka_unit_test(one_kilometre),
    cmocka_unit_test(hot_day_changes_density_not_pressure),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
