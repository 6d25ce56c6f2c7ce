#include "tt.h"

#include <math.h>

#include "ts_stats.h"

static void tracks_peaks_and_stop(void **st)
{
  (void)st;
  ts_stats s;
  ts_stats_init(&s);
  ts_sample a = { 0 }, b = { 0 }, c = { 0 };
  a.s.r = 0.1; a.s.vy = -0.3; a.s.psi = 0.2; a.alpha[1] = -0.05;
  b.s.t = 1; b.s.r = -0.2; b.s.vy = 0.1; b.s.psi = -0.5; b.alpha[0] = 0.04;
  c.s.t = 2; c.at_rest = 1;
  ts_stats_add(&s, &a);
  ts_stats_add(&s, &b);
  assert_true(s.t_stop < 0);
  ts_stats_add(&s, &c);
  assert_int_equal(s.samples, 3);
  assert_near(s.peak[TS_F_r], 0.2, 0.0);
  assert_near(s.peak[TS_F_vy], 0.3, 0.0);
  assert_near(s.peak[TS_F_psi], 0.5, 0.0);
  assert_near(s.peak[TS_F_alpha_n], 0.04, 0.0);
  assert_near(s.peak[TS_F_alpha_l], 0.05, 0.0);
  assert_near(s.peak[TS_F_vx], 0.0, 0.0);   /* no summary key: no peak kept */
  assert_near(s.t_stop, 2.0, 0.0);
  assert_near(s.last.s.t, 2.0, 0.0);
}

static void stop_after_motion_and_path_distance(void **st)
{
  (void)st;
  ts_stats s;
  ts_stats_init(&s);
  ts_sample a = { 0 };
  /* at rest from the start: not a stop */
  a.at_rest = 1;
  ts_stats_add(&s, &a);
  assert_true(s.t_stop < 0);
  /* a quarter circle of radius 100 m in 1000 chords, then rest: distance pi/2 x 100 */
  a.at_rest = 0;
  for (int i = 0; i <= 1000; i++) {
    const double th = TS_PI / 2 * i / 1000;
    a.s.t = 1 + 0.01 * i;
    a.s.x = 100 * sin(th);
    a.s.y = 100 * (1 - cos(th));
    a.decel = i == 500 ? 3.2 : 1.0;
    ts_stats_add(&s, &a);
  }
  assert_rel(s.distance, 50 * TS_PI, 1e-6);
  a.at_rest = 1;
  a.s.t = 20;
  a.decel = 0;
  ts_stats_add(&s, &a);
  ts_stats_add(&s, &a);
  assert_near(s.t_stop, 20, 0);
  assert_rel(s.stop_distance, 50 * TS_PI, 1e-6);
  assert_near(s.peak_decel, 3.2, 0);
  assert_int_equal(s.nevents, 1);
  assert_int_equal(s.events[0].kind, TS_EVENT_STOP);
  assert_rel(s.events[0].value, 50 * TS_PI, 1e-6);
}

static void events_once_each(void **st)
{
  (void)st;
  ts_stats s;
  ts_stats_init(&s);
  ts_sample a = { 0 };
  for (int i = 0; i < 10; i++) {
    a.s.t = i;
    a.brake_cmd[TS_GEAR_RIGHT] = i >= 2 ? 1e4 : 0;
    a.autobrake = i >= 3;
    a.at_limit[TS_GEAR_LEFT] = i >= 4;
    a.use[TS_GEAR_LEFT] = i >= 4 ? 1.0 : 0.5;
    a.use[TS_GEAR_NOSE] = i >= 5 ? 1.0 + 2e-9 * i : 0.1;   /* over the bound from 5 s */
    a.planing[TS_GEAR_RIGHT] = i >= 6 ? 0.5 : 0.49;
    a.s.vx = 70;
    ts_stats_add(&s, &a);
  }
  const struct { ts_event_kind kind; int gear; double t; } want[] = {
    { TS_EVENT_BRAKES_ON, -1, 2 }, { TS_EVENT_AUTOBRAKE, -1, 3 }, { TS_EVENT_FRICTION_LIMIT, TS_GEAR_LEFT, 4 },
    { TS_EVENT_FRICTION_EXCEEDED, TS_GEAR_NOSE, 5 }, { TS_EVENT_HYDROPLANING, TS_GEAR_RIGHT, 6 },
  };
  assert_int_equal(s.nevents, 5);
  for (int i = 0; i < 5; i++) {
    assert_int_equal(s.events[i].kind, want[i].kind);
    assert_int_equal(s.events[i].gear, want[i].gear);
    assert_near(s.events[i].t, want[i].t, 0);
  }
  assert_near(s.events[4].value, 70, 0);
  assert_true(ts_stats_exceeded(&s));
  assert_near(s.exceed_t[TS_GEAR_NOSE], 5, 0);
  assert_true(s.exceed_t[TS_GEAR_LEFT] < 0);              /* exactly at the bound is not over it */
  assert_near(s.peak_use[TS_GEAR_NOSE], 1.0 + 18e-9, 1e-15);
  assert_string_equal(ts_event_names[TS_EVENT_HYDROPLANING], "hydroplaning");
}

static void engine_failure_event(void **st)
{
  (void)st;
  ts_stats stats;
  ts_stats_init(&stats);
  ts_sample smp = { 0 };
  for (int k = 0; k < 5; k++) {
    smp.s.t = k;
    smp.s.x = 50.0 * k;
    smp.s.vx = 50.0 + k;
    smp.airspeed = 55.0 + k;
    smp.lateral_dev = -0.5 * k;
    smp.beta = 0.01 * k;
    smp.engine_out_right = k >= 2;
    ts_stats_add(&stats, &smp);
  }
  assert_int_equal(stats.nevents, 1);
  assert_int_equal(stats.events[0].kind, TS_EVENT_ENGINE_FAILURE);
  assert_int_equal(stats.events[0].gear, TS_GEAR_RIGHT);
  assert_near(stats.events[0].t, 2.0, 0);
  assert_near(stats.events[0].value, 52.0, 1e-12);
  assert_near(stats.events[0].airspeed, 57.0, 1e-12);
  assert_near(stats.events[0].distance, 100.0, 1e-12);
  assert_near(stats.peak[TS_F_lateral_dev], 2.0, 1e-12);
  assert_near(stats.peak[TS_F_beta], 0.04, 1e-12);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(engine_failure_event), cmocka_unit_test(tracks_peaks_and_stop),
                                      cmocka_unit_test(stop_after_motion_and_path_distance),
                                      cmocka_unit_test(events_once_each) };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
