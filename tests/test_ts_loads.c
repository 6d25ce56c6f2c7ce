/* Load transfer (physics-notes-2 7.2, 7.3, 10.4): the published numbers, the signs, the balances,
 * and the same in simulation. */
#include "tt.h"

#include <math.h>

#include <gsl/gsl_errno.h>

#include "ts_gear.h"
#include "ts_loads.h"
#include "ts_sim.h"

static void static_balance_is_exact(void **st)
{
  (void)st;
  ts_model m;
  const double cgs[] = { 15, 21, 36, 41 };
  for (int i = 0; i < 4; i++) {
    tt_a319(&m, 62200, cgs[i]);
    double fz[TS_GEAR_COUNT], paper[TS_GEAR_COUNT];
    ts_loads_transfer(&m, 0.0, 0.0, 0.0, 0.0, fz);
    ts_gear_loads(&m, 0.0, paper);
    const double w = 62200 * TS_G0;
    assert_rel(fz[0] + fz[1] + fz[2], w, 1e-15);
    assert_rel(fz[0] * m.lxn, (fz[1] + fz[2]) * m.lxm, 1e-12);
    assert_true(fz[1] == fz[2]);
    for (int g = 0; g < TS_GEAR_COUNT; g++)
      assert_rel(fz[g], paper[g], 1e-12);
  }
}

static void published_numbers(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 62200, 21);
  const double w = 62200 * TS_G0, l = 11.04;
  double fz0[TS_GEAR_COUNT], fz[TS_GEAR_COUNT];
  ts_loads_transfer(&m, 0.0, 0.0, 0.0, 0.0, fz0);
  assert_rel(fz0[0], 90.4e3, 2e-3);                      /* static nose load, 62.2 t, 21 % */
  /* 10.4: braking at 4 m/s^2, thrust idle: +67.6 kN on the nose (x 1.75) */
  ts_loads_transfer(&m, 0.0, 0.0, -62200 * 4.0, 0.0, fz);
  assert_near(fz[0] - fz0[0], 67.6e3, 50);
  assert_near(fz[0] / fz0[0], 1.75, 0.01);
  assert_rel(fz[0] + fz[1] + fz[2], w, 1e-15);
  /* 7.2: take-off thrust 163 kN, rolling resistance 12 kN: -14.5 kN on the nose */
  ts_loads_transfer(&m, 0.0, 163e3, -12e3, 0.0, fz);
  assert_near(fz[0] - fz0[0], -14.5e3, 50);
  assert_near(fz[0] - fz0[0], (12e3 * 3.0 - 163e3 * (3.0 - 1.8)) / l, 1e-6);
  /* 7.3: 10 m/s at r = 0.16 rad/s, a_y = 1.6 m/s^2 to the right: +-39.3 kN, the left (outer) gear up */
  ts_loads_transfer(&m, 0.0, 0.0, 0.0, 62200 * 1.6, fz);
  assert_near(fz[1] - fz0[1], 39.3e3, 50);
  assert_near(fz[2] - fz0[2], -39.3e3, 50);
  assert_near(fz[0], fz0[0], 1e-9);                       /* the nose carries no roll moment */
  /* reverse thrust (T < 0) below the CG pitches the nose down */
  ts_loads_transfer(&m, 0.0, -49e3, 0.0, 0.0, fz);
  assert_true(fz[0] > fz0[0]);
}

static void loads_never_negative(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 62200, 36);
  const double w = 62200 * TS_G0;
  double fz[TS_GEAR_COUNT];
  const double cases[][3] = { { 2e6, 0, 0 }, { -5e6, 0, 0 }, { 0, 0, 3e6 }, { 0, 0, -3e6 }, { 1e6, 3e6, -3e6 } };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    ts_loads_transfer(&m, 0.1 * w, cases[i][0], cases[i][1], cases[i][2], fz);
    for (int g = 0; g < TS_GEAR_COUNT; g++)
      assert_true(fz[g] >= 0.0);
    assert_rel(fz[0] + fz[1] + fz[2], 0.9 * w, 1e-12);
  }
  ts_loads_transfer(&m, 2 * w, 0, -1e5, 1e5, fz);         /* past lift-off: nothing */
  assert_true(fz[0] == 0.0 && fz[1] == 0.0 && fz[2] == 0.0);
}

/* Mean of fz[gear] over samples with t0 <= t <= t1. */
static double mean_load(const ts_model *m, int gear, double t0, double t1)
{
  ts_sim sim;
  assert_int_equal(ts_sim_init(&sim, m), 0);
  ts_sample s;
  double sum = 0;
  int n = 0;
  while (ts_sim_next(&sim, &s) == TS_SIM_SAMPLE)
    if (s.s.t >= t0 && s.s.t <= t1) {
      sum += s.fz[gear];
      n++;
    }
  ts_sim_free(&sim);
  assert_true(n > 0);
  return sum / n;
}

static void signs_in_simulation(void **st)
{
  (void)st;
  static ts_model m;
  tt_a319(&m, 62200, 21);
  m.cd = m.cl = 0.0;
  double fz0[TS_GEAR_COUNT];
  ts_gear_loads(&m, 0.0, fz0);
  m.duration = 5;
  /* braking loads the nose */
  m.initial.vx = 30;
  ts_schedule_constant(&m.ctl.brake_left, 1.0);
  ts_schedule_constant(&m.ctl.brake_right, 1.0);
  assert_true(mean_load(&m, TS_GEAR_NOSE, 1, 4) > 1.5 * fz0[TS_GEAR_NOSE]);
  /* take-off thrust unloads it */
  ts_schedule_constant(&m.ctl.brake_left, 0.0);
  ts_schedule_constant(&m.ctl.brake_right, 0.0);
  tt_throttle(&m, 0.946);
  assert_true(mean_load(&m, TS_GEAR_NOSE, 1, 4) < 0.9 * fz0[TS_GEAR_NOSE]);
  /* a right turn loads the left (outer) main gear */
  tt_throttle(&m, 0.0);
  m.initial.vx = 10;
  ts_schedule_constant(&m.ctl.steering, 10 * TT_DEG);
  m.duration = 8;
  const double left = mean_load(&m, TS_GEAR_LEFT, 4, 8), right = mean_load(&m, TS_GEAR_RIGHT, 4, 8);
  print_message("  right turn at 10 m/s, 10 deg: left main %.1f kN, right main %.1f kN\n", left / 1e3, right / 1e3);
  assert_true(left > right + 20e3);
  /* without load transfer the mains stay equal, as in the paper */
  m.load_transfer = 0;
  assert_near(mean_load(&m, TS_GEAR_LEFT, 4, 8), mean_load(&m, TS_GEAR_RIGHT, 4, 8), 0);
}

static void at_rest_the_loads_are_static(void **st)
{
  (void)st;
  static ts_model m;
  tt_a319(&m, 62200, 21);
  m.initial.vx = 3;
  m.duration = 20;
  ts_schedule_constant(&m.ctl.brake_left, 0.3);
  ts_schedule_constant(&m.ctl.brake_right, 0.3);
  double fz0[TS_GEAR_COUNT];
  ts_gear_loads(&m, 0.0, fz0);
  ts_sim sim;
  assert_int_equal(ts_sim_init(&sim, &m), 0);
  ts_sample s;
  int rest = 0;
  while (ts_sim_next(&sim, &s) == TS_SIM_SAMPLE)
    if (s.at_rest) {
      rest++;
      for (int g = 0; g < TS_GEAR_COUNT; g++)
        assert_rel(s.fz[g], fz0[g], 1e-12);
      assert_true(s.fz[1] == s.fz[2]);
    }
  ts_sim_free(&sim);
  assert_true(rest > 100);
  /* held by the brakes against thrust T: the ground holds T at ground level, so the thrust line's
   * height h_T pitches the nose down: FzN = (W lxM + h_T T) / l */
  m.initial.vx = 0;
  tt_throttle(&m, 0.2);
  const double t = 2 * 0.2 * m.ac.max_thrust, l = m.lxn + m.lxm;
  assert_int_equal(ts_sim_init(&sim, &m), 0);
  while (ts_sim_next(&sim, &s) == TS_SIM_SAMPLE) {
    assert_true(s.at_rest);
    assert_rel(s.fz[TS_GEAR_NOSE], (62200 * TS_G0 * m.lxm + 1.8 * t) / l, 1e-12);
    assert_rel(s.fx[TS_GEAR_LEFT], -0.5 * t, 1e-12);
  }
  ts_sim_free(&sim);
}

int main(void)
{
  gsl_set_error_handler_off();
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(static_balance_is_exact),
    cmocka_unit_test(published_numbers),
    cmocka_unit_test(loads_never_negative),
    cmocka_unit_test(signs_in_simulation),
    cmocka_unit_test(at_rest_the_loads_are_static),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
