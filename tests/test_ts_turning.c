/* No-slip turning radii against physics-notes-2 section 8.2's A319 table and Horonjeff's published
 * A320 figures, and the dynamics (with tyre slip) at 2 m/s against the no-slip geometry. Prints the
 * measured table that docs/validation.md quotes. */
#include "tt.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ts_pilot.h"
#include "ts_sim.h"
#include "ts_turning.h"

/* notes-2 8.1: A319 points relative to the main-gear axle */
static const ts_turn_geometry a319 = { 11.04, 4.475, 0.5, -4.0, 17.05, 16.04, -16.9, 6.22 };

static void a319_table_of_the_notes(void **st)
{
  (void)st;
  /* delta, Rc, R1, R2, R3, R4, R5, R6, W180 (notes-2 8.2, rounded to 0.01 m and 0.1 m) */
  static const double t[4][9] = {
    { 30, 19.12, 14.65, 23.60, 22.08, 36.39, 24.96, 30.46, 46.2 },
    { 50, 9.26, 4.79, 13.74, 14.41, 26.62, 18.52, 22.92, 28.7 },
    { 70, 4.02, -0.46, 8.49, 11.75, 21.44, 16.54, 19.76, 20.7 },
    { 75, 2.96, -1.52, 7.43, 11.43, 20.40, 16.31, 19.23, 19.4 },
  };
  for (int i = 0; i < 4; i++) {
    const ts_turn_radii r = ts_turning_radii(&a319, t[i][0] * TT_DEG);
    assert_near(r.rc, t[i][1], 0.006);
    assert_near(r.inner_main, t[i][2], 0.006);
    assert_near(r.outer_main, t[i][3], 0.006);
    assert_near(r.nose_gear, t[i][4], 0.006);
    assert_near(r.wingtip, t[i][5], 0.006);
    assert_near(r.nose, t[i][6], 0.006);
    assert_near(r.tail, t[i][7], 0.006);
    assert_near(r.w180, t[i][8], 0.06);
  }
  /* the no-slip inner main gear stands still at atan(l / lyM) = 71.0 deg */
  assert_near(atan(11.04 / 3.795) / TT_DEG, 71.0, 0.05);
}

/* A320 (l = 12.64 m, HT tip 19.0 m aft, nose 5.0 m ahead of the nose gear) at 70 deg: Horonjeff &
 * McKelvey Table 2-3, wingtip 22.0 m, nose 18.3 m, tail 21.9 m; 180 deg width 75 ft = 22.9 m */
static void a320_against_horonjeff(void **st)
{
  (void)st;
  const ts_turn_geometry a320 = { 12.64, 4.475, 0.5, -4.0, 17.05, 12.64 + 5.0, -19.0, 6.22 };
  const ts_turn_radii r = ts_turning_radii(&a320, 70 * TT_DEG);
  assert_near(r.wingtip, 22.0, 0.1);
  assert_near(r.nose, 18.3, 0.1);
  assert_near(r.tail, 21.9, 0.1);
  assert_near(r.w180, 22.9, 0.2);
  /* A319 at 70 deg: 68 ft = 20.7 m */
  assert_near(ts_turning_radii(&a319, 70 * TT_DEG).w180, 20.7, 0.1);
}

static void circle_through_three_points(void **st)
{
  (void)st;
  const double p[6] = { 5 + 3, -2, 5, -2 + 3, 5 - 3, -2 };
  assert_near(ts_circle_radius(p), 3.0, 1e-12);
  const double q[6] = { 0, 0, 1, 1, 2, 2 };
  assert_near(ts_circle_radius(q), 0.0, 0);
}

/* points (x from the main axle, y right); a right turn: the outside is on the left */
static const double px[6] = { 0, 0, 11.04, -4.0, 16.04, -16.9 };
static const double py[6] = { 4.475, -4.475, 0, -17.05, 0, -6.22 };

/* Runs the A319 at a constant nose-wheel angle and throttle from 2 m/s; positions of the six points at
 * t = 90, 95 and 100 s into pos; returns the ground speed at 95 s */
static double run_turn(double delta, double throttle, double pos[6][6])
{
  ts_model m;
  tt_a319(&m, 60000, 30);
  ts_schedule_constant(&m.ctl.steering, delta);
  m.initial = (ts_state){ 0, 0, 0, 0, 2.0, 0, 0 };
  m.duration = 100;
  m.sample_rate = 10;
  tt_throttle(&m, throttle);
  ts_sim sim;
  assert_int_equal(ts_sim_init(&sim, &m), 0);
  ts_sample smp;
  double v = 0;
  int k = 0;
  while (ts_sim_next(&sim, &smp) == TS_SIM_SAMPLE) {
    if (k < 3 && fabs(smp.s.t - (90.0 + 5.0 * k)) < 1e-9) {
      for (int j = 0; j < 6; j++)
        ts_body_point(&smp.s, px[j] - m.lxm, py[j], &pos[j][2 * k], &pos[j][2 * k + 1]);
      if (k == 1)
        v = hypot(smp.s.vx, smp.s.vy);
      k++;
    }
  }
  ts_sim_free(&sim);
  assert_int_equal(k, 3);
  return v;
}

/* The dynamics at 2 m/s and a constant nose-wheel angle: each point's path radius (a circle through
 * three positions of the steady turn) against the no-slip radius. The throttle that holds 2 m/s
 * against rolling resistance and tyre scrub is found by bisection. */
static void dynamics_at_two_metres_per_second(void **st)
{
  (void)st;
  static const double deltas[3] = { 30, 50, 70 };
  print_message("delta  point       no-slip   simulated (2 m/s)\n");
  for (int i = 0; i < 3; i++) {
    const double d = deltas[i] * TT_DEG;
    double lo = 0.03, hi = 0.2, pos[6][6], v = 0;
    for (int it = 0; it < 30; it++) {
      const double mid = 0.5 * (lo + hi);
      v = run_turn(d, mid, pos);
      if (fabs(v - 2.0) < 0.05)
        break;
      if (v < 2.0)
        lo = mid;
      else
        hi = mid;
    }
    assert_near(v, 2.0, 0.05);
    const ts_turn_radii nr = ts_turning_radii(&a319, d);
    const double want[6] = { fabs(nr.inner_main), nr.outer_main, nr.nose_gear, nr.wingtip, nr.nose, nr.tail };
    static const char *const names[6] = { "inner main", "outer main", "nose gear", "wing tip", "nose", "HT tip" };
    for (int j = 0; j < 6; j++) {
      const double got = ts_circle_radius(pos[j]);
      print_message("%4.0f   %-10s %7.2f   %7.2f\n", deltas[i], names[j], want[j], got);
      /* slip can only widen the turn (the tyres' lateral forces need slip angles that turn each
       * wheel's path outwards): never inside the no-slip radius, and by little at 30 and 50 deg (4 %);
       * at 70 deg the nose tyres' large slip moves the turn centre out by up to 1.5 m (the "effective
       * steering angle" of notes-2 8.3). The inner main gear, near the centre, is checked in metres. */
      if (j == 0) {
        assert_near(got, want[j], deltas[i] < 60 ? 0.5 : 1.5);
      } else {
        assert_true(got > want[j] - 0.02);
        assert_true(got - want[j] < (deltas[i] < 60 ? 0.04 * want[j] : 1.5));
      }
    }
  }
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(a319_table_of_the_notes),
    cmocka_unit_test(a320_against_horonjeff),
    cmocka_unit_test(circle_through_three_points),
    cmocka_unit_test(dynamics_at_two_metres_per_second),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
