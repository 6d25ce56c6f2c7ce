/* The nose-wheel steering law against physics-notes-2 6 and its check 10.12. */
#include "tt.h"

#include <math.h>

#include "ts_steer.h"

static const double kt = 0.514444;

static void authority_curves(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 62200, 25);
  /* notes-2 10.12: tiller 75 deg at <= 20 kt, 37.5 at 45 kt, 0 at >= 70 kt */
  const double v[] = { 0, 10, 20, 45, 70, 90 };
  const double tiller[] = { 75, 75, 75, 37.5, 0, 0 };
  for (int i = 0; i < 6; i++)
    assert_near(ts_steer_tiller_authority(&m.ac, v[i] * kt) * ts_steer_tiller_map(&m.ac, 75 * TT_DEG) / TT_DEG,
                tiller[i], 1e-9);
  /* pedals: 6 deg at <= 40 kt, 3 at 85 kt, 0 at 130 kt */
  const double vp[] = { 0, 40, 85, 130, 150 };
  const double ped[] = { 6, 6, 3, 0, 0 };
  for (int i = 0; i < 5; i++)
    assert_near(ts_steer_pedal_authority(&m.ac, vp[i] * kt) * m.ac.pedal_steer_max / TT_DEG, ped[i], 1e-9);
}

static void tiller_map_is_odd_and_follows_the_table(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 62200, 25);
  /* notes-2 6: +/-1 -> 0, 20 -> 4, 40 -> 15, 66 -> 45, 75 -> 75 */
  const double h[] = { 0.5, 1, 20, 30, 40, 66, 75 };
  const double w[] = { 0, 0, 4, 9.5, 15, 45, 75 };
  for (int i = 0; i < 7; i++) {
    assert_near(ts_steer_tiller_map(&m.ac, h[i] * TT_DEG) / TT_DEG, w[i], 1e-9);
    assert_near(ts_steer_tiller_map(&m.ac, -h[i] * TT_DEG) / TT_DEG, -w[i], 1e-9);
  }
}

static void command_sums_and_clips(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 62200, 25);
  m.ctl.steer_tiller = 1;
  m.ctl.steer_law = 1;
  ts_schedule_constant(&m.ctl.tiller, 75 * TT_DEG);
  ts_schedule_constant(&m.ctl.pedals, 1.0);
  /* 75 + 6 clipped to the mechanical 75 at 10 kt; at 45 kt 37.5 + 6 x 85/90 */
  assert_near(ts_steer_command(&m, 0, 10 * kt) / TT_DEG, 75.0, 1e-9);
  assert_near(ts_steer_command(&m, 0, 45 * kt) / TT_DEG, 37.5 + 6.0 * 85.0 / 90.0, 1e-9);
  assert_near(ts_steer_command(&m, 0, 100 * kt) / TT_DEG, 6.0 * 30.0 / 90.0, 1e-9);
  /* `steering` in place of the tiller: not faded */
  m.ctl.steer_tiller = 0;
  ts_schedule_constant(&m.ctl.steering, 10 * TT_DEG);
  ts_schedule_constant(&m.ctl.pedals, 0.0);
  assert_near(ts_steer_command(&m, 0, 100 * kt) / TT_DEG, 10.0, 1e-9);
}

static void slew_rate_limit(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 62200, 25);
  /* notes-2 6: 12 deg/s; inside it a 0.05 s servo */
  assert_near(ts_steer_slew(&m, 75 * TT_DEG, 0.0) / TT_DEG, 12.0, 1e-9);
  assert_near(ts_steer_slew(&m, -75 * TT_DEG, 0.0) / TT_DEG, -12.0, 1e-9);
  assert_near(ts_steer_slew(&m, 0.3 * TT_DEG, 0.0) / TT_DEG, 0.3 / 0.05, 1e-9);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(authority_curves),
    cmocka_unit_test(tiller_map_is_odd_and_follows_the_table),
    cmocka_unit_test(command_sums_and_clips),
    cmocka_unit_test(slew_rate_limit),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
