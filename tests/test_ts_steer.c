/* The nose-wheel steering law against physics-notes-2 6 and its check 10.12. */
#include "tt.h"

#include <math.h>

#include "ts_sim.h"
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

/* The inverse map: map(inverse(w)) = w on the table, and the closed forms between its points */
static void tiller_inverse_undoes_the_map(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 62200, 25);
  const double w[] = { 0.5, 4, 9.5, 15, 30, 45, 60, 74.9 };
  for (int i = 0; i < 8; i++) {
    assert_near(ts_steer_tiller_map(&m.ac, ts_steer_tiller_inverse(&m.ac, w[i] * TT_DEG)) / TT_DEG, w[i], 1e-9);
    assert_near(ts_steer_tiller_map(&m.ac, ts_steer_tiller_inverse(&m.ac, -w[i] * TT_DEG)) / TT_DEG, -w[i], 1e-9);
  }
  /* 15 -> 40; 9.5 -> 30 (halfway 20..40); 60 -> 66 + 9 x 15/30 = 70.5; 2 -> 1 + 19 x 2/4 = 10.5 */
  assert_near(ts_steer_tiller_inverse(&m.ac, 15 * TT_DEG) / TT_DEG, 40, 1e-9);
  assert_near(ts_steer_tiller_inverse(&m.ac, 9.5 * TT_DEG) / TT_DEG, 30, 1e-9);
  assert_near(ts_steer_tiller_inverse(&m.ac, 60 * TT_DEG) / TT_DEG, 70.5, 1e-9);
  assert_near(ts_steer_tiller_inverse(&m.ac, -2 * TT_DEG) / TT_DEG, -10.5, 1e-9);
  assert_near(ts_steer_tiller_inverse(&m.ac, 0.0), 0.0, 0.0);
  assert_near(ts_steer_tiller_inverse(&m.ac, 80 * TT_DEG) / TT_DEG, 75, 1e-9);   /* beyond: full handwheel */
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

/* The slewed nose wheel: a tiller step at 5 kt turns the wheel at 12 deg/s to 75 deg. */
static void tiller_step_slews_at_the_rate(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 62200, 25);
  m.ctl.steer_law = 1;
  m.ctl.steer_tiller = 1;
  m.ctl.tiller.n = 2;
  m.ctl.tiller.t[0] = 1.0; m.ctl.tiller.v[0] = 0.0;
  m.ctl.tiller.t[1] = 1.001; m.ctl.tiller.v[1] = 75 * TT_DEG;
  tt_throttle(&m, 0.08);
  m.initial.vx = 5 * 0.514444;
  m.duration = 9;
  ts_sim sim;
  assert_int_equal(ts_sim_init(&sim, &m), 0);
  ts_sample smp, prev = { 0 };
  int k = 0;
  double at3 = 0, at5 = 0, end = 0;
  while (ts_sim_next(&sim, &smp) == TS_SIM_SAMPLE) {
    if (k++ > 0)
      assert_true(fabs(smp.delta - prev.delta) <= 12 * TT_DEG / m.sample_rate * (1 + 1e-6));
    if (fabs(smp.s.t - 3.0) < 1e-9) at3 = smp.delta;
    if (fabs(smp.s.t - 5.0) < 1e-9) at5 = smp.delta;
    end = smp.delta;
    prev = smp;
  }
  ts_sim_free(&sim);
  /* delta = 12 deg/s (t - 1 s) while far from the command (the 1 ms ramp and the 0.05 s servo
   * start shift it by under 0.05 deg), then 75 deg */
  assert_near(at3 / TT_DEG, 24.0, 0.05);
  assert_near(at5 / TT_DEG, 48.0, 0.05);
  assert_near(end / TT_DEG, 75.0, 0.01);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(authority_curves),
    cmocka_unit_test(tiller_map_is_odd_and_follows_the_table),
    cmocka_unit_test(tiller_inverse_undoes_the_map),
    cmocka_unit_test(command_sums_and_clips),
    cmocka_unit_test(slew_rate_limit),
    cmocka_unit_test(tiller_step_slews_at_the_rate),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
