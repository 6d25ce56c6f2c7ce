/* The pilot: path geometry (projection, points), the law's output against its closed forms, and
 * path following in the full dynamics: settling on a straight, a 90 deg turn, oversteering. */
#include "tt.h"

#include <math.h>
#include <string.h>

#include "ts_excursion.h"
#include "ts_pilot.h"
#include "ts_sim.h"
#include "ts_steer.h"

static ts_pilot pilot;

static void path(const double *x, const double *y, int n)
{
  ts_pilot_defaults(&pilot);
  pilot.n = n;
  memcpy(pilot.x, x, (size_t)n * sizeof *x);
  memcpy(pilot.y, y, (size_t)n * sizeof *y);
  assert_int_equal(ts_pilot_finish(&pilot), 0);
}

static void projection_and_points(void **st)
{
  (void)st;
  const double x[] = { 0, 100, 100 }, y[] = { 0, 0, 50 };
  path(x, y, 3);
  assert_near(pilot.s[2], 150, 1e-12);
  double off, px, py;
  assert_near(ts_pilot_project(&pilot, 40, -3, 0, 150, &off), 40, 1e-12);
  assert_near(off, -3, 1e-12);                       /* left of a path along +X (Y is to the right) */
  assert_near(ts_pilot_project(&pilot, 103, 20, 0, 150, &off), 120, 1e-12);
  assert_near(off, -3, 1e-12);                       /* path along +Y: right is -X */
  assert_near(ts_pilot_project(&pilot, 100, 70, 0, 1e9, &off), 170, 1e-12);   /* past the end: extended */
  ts_pilot_point(&pilot, 130, &px, &py);
  assert_near(px, 100, 1e-12);
  assert_near(py, 30, 1e-12);
  ts_pilot_point(&pilot, 160, &px, &py);
  assert_near(py, 60, 1e-12);
  const double bad[] = { 0, 0 };
  ts_pilot_defaults(&pilot);
  pilot.n = 2;
  memcpy(pilot.x, bad, sizeof bad);
  memcpy(pilot.y, bad, sizeof bad);
  assert_int_equal(ts_pilot_finish(&pilot), -1);
}

/* One look: oversteer is pure pursuit, delta = atan(2 l sin(eta) / Ld); cockpit points the wheel at the goal */
static void one_look_is_pure_pursuit(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 60000, 30);
  const double x[] = { 0, 1000 }, y[] = { 5, 5 };
  path(x, y, 2);
  pilot.speed.v[0] = 5;
  const ts_state s = { 0, 100, 0, 0, 4, 0, 0 };   /* 5 m left of the path, at 4 m/s */
  ts_pilot_memory mem = { 0, 0 };
  ts_pilot_cmd c;
  pilot.technique = TS_TECH_OVERSTEER;
  ts_pilot_look(&m, &pilot, &s, 0.0, &mem, &c);
  const double l = m.lxn + m.lxm, ld = fmax(pilot.lookahead_min, pilot.lookahead_time * 4.0) + l;
  const double mx = 100 - m.lxm, gx = mx + ld, eta = atan2(5, gx - mx);
  assert_near(c.goal_x, gx, 1e-9);
  assert_near(c.delta, atan(2 * l * sin(eta) / hypot(gx - mx, 5)), 1e-9);
  mem = (ts_pilot_memory){ 0, 0 };
  pilot.technique = TS_TECH_COCKPIT;
  ts_pilot_look(&m, &pilot, &s, 0.0, &mem, &c);
  assert_near(c.delta, atan2(5, ld - l), 1e-9);
  /* the command moves at most steer_rate dt from the last one */
  mem.delta = 0;
  ts_pilot_look(&m, &pilot, &s, 0.1, &mem, &c);
  assert_near(c.delta, pilot.steer_rate * 0.1, 1e-12);
  /* speed: below target, thrust for m k (Vt - V) + muR m g, no brakes */
  assert_true(c.brake == 0 && c.throttle > 0);
  const ts_state fast = { 0, 100, 5, 0, 9, 0, 0 };
  ts_pilot_look(&m, &pilot, &fast, 0.1, &mem, &c);
  assert_true(c.throttle == 0 && c.brake > m.ac.brake_deadband);
}

/* P6: the handwheel the pilot turns gives its wanted angle through the law: map(h) fT(V) = delta
 * (notes-2 6: fT = 1 to 20 kt, 0.5 at 45 kt, 0 from 70 kt, where the pilot turns the wheel fully) */
static void one_look_writes_the_tiller(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 60000, 30);
  const double x[] = { 0, 1000 }, y[] = { 5, 5 };
  path(x, y, 2);
  pilot.speed.v[0] = 5;
  const double speeds[] = { 4.0, 45 * 0.514444, 75 * 0.514444 }, ft[] = { 1.0, 0.5, 0.0 };
  for (int i = 0; i < 3; i++) {
    const ts_state s = { 0, 100, 0, 0, speeds[i], 0, 0 };
    ts_pilot_memory mem = { 0, 0 };
    ts_pilot_cmd c;
    ts_pilot_look(&m, &pilot, &s, 0.0, &mem, &c);
    assert_true(c.delta > 0.0);
    if (ft[i] > 0)
      assert_near(ft[i] * ts_steer_tiller_map(&m.ac, c.tiller), c.delta, 1e-9);
    else
      assert_near(c.tiller, 75 * TT_DEG, 1e-9);
  }
}

/* The tiller pilot's wheel is the law's: it slews at no more than 12 deg/s and lags its command;
 * steer_with = nose_wheel follows the pilot's angle exactly (delta = delta_cmd) */
static void the_tiller_goes_through_the_law(void **st)
{
  (void)st;
  for (int with = 0; with < 2; with++) {
    ts_model m;
    tt_a319(&m, 60000, 30);
    const double x[] = { 0, 400 }, y[] = { 0, 0 };
    path(x, y, 2);
    pilot.speed.v[0] = 5.144;
    pilot.steer_with = (ts_steer_with)with;
    pilot.steer_rate = 100 * TT_DEG;   /* the pilot's own limit out of the way: only the law's is left */
    m.pilot = &pilot;
    m.initial = (ts_state){ 0, 20, 3.0, 0, 5.144, 0, 0 };
    m.duration = 10;
    m.sample_rate = 20;
    ts_sim sim;
    assert_int_equal(ts_sim_init(&sim, &m), 0);
    ts_sample smp, prev = { 0 };
    double lag = 0, jump = 0;
    int k = 0;
    while (ts_sim_next(&sim, &smp) == TS_SIM_SAMPLE) {
      lag = fmax(lag, fabs(smp.delta - smp.delta_cmd));
      if (k++ > 0)
        jump = fmax(jump, fabs(smp.delta - prev.delta) * m.sample_rate);
      prev = smp;
    }
    ts_sim_free(&sim);
    if (with == TS_STEER_WITH_TILLER) {
      assert_true(jump <= 12 * TT_DEG * (1 + 1e-6));
      assert_true(lag > 0.1 * TT_DEG);
    } else {
      assert_true(jump > 12 * TT_DEG);   /* 100 deg/s allowed: the wheel steps with the pilot */
      assert_near(lag, 0, 1e-12);
    }
  }
}

/* Runs m; the largest |cross-track| of nose and main gear after t_settle, and the last sample */
static ts_sample fly(const ts_model *m, double t_settle, double *nose, double *main)
{
  ts_sim sim;
  assert_int_equal(ts_sim_init(&sim, m), 0);
  ts_sample smp, last = { 0 };
  *nose = *main = 0;
  while (ts_sim_next(&sim, &smp) == TS_SIM_SAMPLE) {
    if (smp.s.t >= t_settle) {
      *nose = fmax(*nose, fabs(smp.xtrack_nose));
      *main = fmax(*main, fabs(smp.xtrack_main));
    }
    last = smp;
  }
  ts_sim_free(&sim);
  return last;
}

static void settles_on_a_straight(void **st)
{
  (void)st;
  for (int tech = 0; tech < 2; tech++) {
    ts_model m;
    tt_a319(&m, 60000, 30);
    const double x[] = { 0, 400 }, y[] = { 0, 0 };
    path(x, y, 2);
    pilot.speed.v[0] = 5.144;
    pilot.technique = (ts_technique)tech;
    m.pilot = &pilot;
    m.initial = (ts_state){ 0, 20, 3.0, 0, 5.144, 0, 0 };   /* 3 m right of the line */
    m.duration = 45;
    m.sample_rate = 10;
    double nose, main;
    const ts_sample last = fly(&m, 25, &nose, &main);
    assert_true(nose < 0.3 && main < 0.3);
    assert_true(fly(&m, 0, &nose, &main).s.t > 0 && main >= 3.0 - 1e-6);   /* the start was off */
    (void)last;
  }
}

/* 90 deg right turn on a 27.5 m arc at 10 kt: it completes (heading +90, on the outgoing leg, stopped at
 * the end); oversteering keeps the main gear closer to the line than cockpit-over-centreline */
static double turn(ts_technique tech, ts_sample *last)
{
  ts_model m;
  tt_a319(&m, 60000, 30);
  double x[12], y[12];
  int n = 0;
  x[n] = 0; y[n++] = 0;
  x[n] = 150; y[n++] = 0;
  for (int k = 1; k <= 8; k++) {
    const double a = TS_PI / 2 * k / 8;
    x[n] = 150 + 27.5 * sin(a);
    y[n++] = 27.5 - 27.5 * cos(a);
  }
  x[n] = 177.5; y[n++] = 150;
  path(x, y, n);
  pilot.speed.v[0] = 5.144;
  pilot.technique = tech;
  m.pilot = &pilot;
  m.initial = (ts_state){ 0, 20, 0, 0, 5.144, 0, 0 };
  m.duration = 80;
  m.sample_rate = 10;
  double nose, main;
  *last = fly(&m, 0, &nose, &main);
  return main;
}

static void turns_ninety_and_oversteer_helps_the_main_gear(void **st)
{
  (void)st;
  ts_sample a, b;
  const double cockpit = turn(TS_TECH_COCKPIT, &a), over = turn(TS_TECH_OVERSTEER, &b);
  for (int i = 0; i < 2; i++) {
    const ts_sample *s = i ? &b : &a;
    assert_near(remainder(s->s.psi, 2 * TS_PI), TS_PI / 2, 2 * TT_DEG);
    assert_true(s->at_rest);
    assert_near(s->s.x, 177.5, 0.5);
    assert_true(s->s.y > 120 && s->s.y < 155);
  }
  /* no-slip geometry: the main gear runs sqrt(R^2 - l^2) from the centre when the nose gear is on R */
  ts_model m;
  tt_a319(&m, 60000, 30);
  const double l = m.lxn + m.lxm, inside = 27.5 - sqrt(27.5 * 27.5 - l * l);
  assert_true(cockpit > 0.8 * inside);
  assert_true(over < 0.5 * cockpit);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(projection_and_points),
    cmocka_unit_test(one_look_is_pure_pursuit),
    cmocka_unit_test(one_look_writes_the_tiller),
    cmocka_unit_test(the_tiller_goes_through_the_law),
    cmocka_unit_test(settles_on_a_straight),
    cmocka_unit_test(turns_ninety_and_oversteer_helps_the_main_gear),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
