/* Tyre forces against the Rankin-fit tables of physics-notes 1.1. */
#include "tt.h"

#include <math.h>

#include "ts_tyre.h"

static ts_tyre_fit nose_fit(void) { return (ts_tyre_fit){ -3.53e-6, 0.883, 3.52e-9, 2.8e-5, 13.8 }; }
static ts_tyre_fit main_fit(void) { return (ts_tyre_fit){ -7.39e-7, 0.511, 1.34e-10, 1.06e-5, 6.72 }; }

static void stiffness_matches_published_table(void **st)
{
  (void)st;
  ts_tyre_fit n = nose_fit(), m = main_fit();
  /* physics-notes 1.1 per-tyre table, C [N/rad] (three significant digits) */
  assert_rel(ts_tyre_stiffness(&n, 20e3), 1.18e5, 5e-3);
  assert_rel(ts_tyre_stiffness(&n, 30e3), 1.50e5, 5e-3);
  assert_rel(ts_tyre_stiffness(&n, 50e3), 1.69e5, 5e-3);
  assert_rel(ts_tyre_stiffness(&m, 80e3), 4.92e5, 5e-3);
  assert_rel(ts_tyre_stiffness(&m, 100e3), 5.49e5, 5e-3);
  assert_rel(ts_tyre_stiffness(&m, 160e3), 6.08e5, 5e-3);
  assert_near(ts_tyre_stiffness(&m, 0.0), 0.0, 0.0);
}

static void linear_law_is_stiffness_times_slip(void **st)
{
  (void)st;
  ts_tyre_fit m = main_fit();
  const double a = 1.5 * TT_DEG;
  assert_rel(ts_tyre_lateral(&m, 2, 200e3, a), 2 * ts_tyre_stiffness(&m, 100e3) * a, 1e-12);
  assert_rel(ts_tyre_lateral(&m, 2, 200e3, -a), -2 * ts_tyre_stiffness(&m, 100e3) * a, 1e-12);
}

static void rankin_peaks_at_alpha_opt(void **st)
{
  (void)st;
  ts_tyre_fit n = nose_fit();
  const double fz = 30e3;                         /* per tyre: mu_pk 0.777 at 17.8 deg */
  const double aopt = (3.52e-9 * fz + 2.8e-5) * fz + 13.8;
  const double peak = ts_tyre_lateral_saturating(&n, 2, 2 * fz, aopt * TT_DEG, 1.0, 0.0);
  assert_rel(peak / (2 * fz), 0.777, 1e-3);
  assert_true(ts_tyre_lateral_saturating(&n, 2, 2 * fz, (aopt - 1) * TT_DEG, 1.0, 0.0) < peak);
  assert_true(ts_tyre_lateral_saturating(&n, 2, 2 * fz, (aopt + 1) * TT_DEG, 1.0, 0.0) < peak);
  /* same initial slope as the linear law */
  const double small = 1e-4 * TT_DEG;
  assert_rel(ts_tyre_lateral_saturating(&n, 2, 2 * fz, small, 1.0, 0.6),
             ts_tyre_lateral(&n, 2, 2 * fz, small), 1e-6);
}

static void unloaded_tyre_gives_no_force(void **st)
{
  (void)st;
  ts_tyre_fit n = nose_fit();
  assert_near(ts_tyre_lateral(&n, 2, 0.0, 0.1), 0.0, 0.0);
  assert_near(ts_tyre_lateral_saturating(&n, 2, -5.0, 0.1, 1.0, 0.6), 0.0, 0.0);
}

static void rolling_resistance_opposes_motion(void **st)
{
  (void)st;
  assert_near(ts_tyre_rolling(0.02, 100e3, 10.0, 0.05), -2000.0, 1e-9);
  assert_near(ts_tyre_rolling(0.02, 100e3, -10.0, 0.05), 2000.0, 1e-9);
  assert_near(ts_tyre_rolling(0.02, 100e3, 0.025, 0.05), -1000.0, 1e-9); /* faded inside eps */
  assert_near(ts_tyre_rolling(0.02, 100e3, 0.0, 0.05), 0.0, 0.0);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(stiffness_matches_published_table),
    cmocka_unit_test(linear_law_is_stiffness_times_slip),
    cmocka_unit_test(rankin_peaks_at_alpha_opt),
    cmocka_unit_test(unloaded_tyre_gives_no_force),
    cmocka_unit_test(rolling_resistance_opposes_motion),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
