/* Integration against closed forms (physics-notes 7): straight run, kinematic turn, linear
 * single-track steady state, symmetry, output-rate independence, stopping. */
#include "tt.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "ts_aero.h"
#include "ts_gear.h"
#include "ts_sim.h"
#include "ts_thrust.h"
#include "ts_tyre.h"

/* Runs m to its end; returns the last sample, and the sample nearest t_probe in *probe. */
static ts_sample run(const ts_model *m, double t_probe, ts_sample *probe)
{
  ts_sim sim;
  assert_int_equal(ts_sim_init(&sim, m), 0);
  ts_sample smp, last = { 0 };
  ts_sim_status s;
  while ((s = ts_sim_next(&sim, &smp)) == TS_SIM_SAMPLE) {
    for (int i = 0; i < 6; i++)
      assert_true(isfinite((&smp.s.x)[i]));
    if (probe && fabs(smp.s.t - t_probe) < 0.5 / m->sample_rate)
      *probe = smp;
    last = smp;
  }
  assert_int_equal(s, TS_SIM_DONE);
  ts_sim_free(&sim);
  return last;
}

/* physics-notes 7.4: V(t) = Vt tanh(atanh(V0/Vt) + k Vt t / m) */
static double straight_run_speed(double mass, double thrust, double rho, double s, double cd, double cl,
                                 double mu, double v0, double t)
{
  const double k = 0.5 * rho * s * (cd - mu * cl);
  const double f0 = thrust - mu * mass * TS_G0;
  const double vt = sqrt(f0 / k);
  return vt * tanh(atanh(v0 / vt) + k * vt * t / mass);
}

static void straight_run_matches_closed_form(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 62200, 25);
  m.env.elevation = 25;
  m.env.isa_deviation = 5.9;
  m.flaps = TS_FLAPS_CONF1F;
  ts_model_derive(&m);
  m.cd = 0.073;
  m.cl = 0.58;
  m.ac.lapse = TS_LAPSE_NONE;
  tt_throttle(&m, 75e3 / m.ac.max_thrust);   /* 150 kN in all */
  m.initial.vx = 26.4;
  m.duration = 30;
  ts_sample at15, end = run(&m, 15.0, &at15);
  /* published test vectors (physics-notes 7.4): V(15) 57.604, V(30) 85.171, s(30) 1709.8 m */
  assert_rel(at15.s.vx, 57.604, 1e-3);
  assert_rel(end.s.vx, 85.171, 1e-3);
  assert_rel(end.s.x, 1709.8, 1e-3);
  assert_rel(end.s.vx, straight_run_speed(62200, 150e3, m.rho, 122.6, 0.073, 0.58, 0.02, 26.4, 30.0), 1e-6);
  assert_true(end.s.vy == 0.0 && end.s.r == 0.0 && end.s.psi == 0.0 && end.s.y == 0.0);
}

static void no_aero_straight_run(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 62200, 25);
  m.env.isa_deviation = 5.9;
  m.env.elevation = 25;
  ts_model_derive(&m);
  m.cd = m.cl = 0.0;
  m.ac.lapse = TS_LAPSE_NONE;
  tt_throttle(&m, 75e3 / m.ac.max_thrust);
  m.initial.vx = 26.4;
  m.duration = 30;
  ts_sample at15, end = run(&m, 15.0, &at15);
  /* k = 0: V = V0 + F0/m t; published 59.632 / 92.863 m/s (physics-notes 7.4) */
  assert_rel(at15.s.vx, 59.632, 1e-4);
  assert_rel(end.s.vx, 92.863, 1e-4);
}

static void kinematic_low_speed_turn(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 62400, 21);
  ts_schedule_constant(&m.ctl.steering, 10 * TT_DEG);
  tt_throttle(&m, 0.02 * 62400 * TS_G0 / (2 * m.ac.max_thrust)); /* about rolling resistance */
  m.initial.vx = 2.0;
  m.duration = 20;
  ts_sample p, end = run(&m, 20.0, &p);
  const double l = m.lxn + m.lxm;
  assert_rel(end.s.r, end.s.vx * tan(10 * TT_DEG) / l, 0.02);    /* r = V tan(delta) / l */
  assert_true(end.s.vx > 1.0 && end.s.vx < 3.0);
}

/* Linear single-track steady state r/delta = U / (l + K U^2), K = (m/l)(b/C_N - a/C_M),
 * with the model's own cornering stiffnesses at the loads at speed U (physics-notes 7.2). */
static void check_single_track(double mass, double cg, double u)
{
  ts_model m;
  tt_a319(&m, mass, cg);
  m.tyres = TS_TYRE_LINEAR;    /* the paper's model, whose closed form this is */
  m.load_transfer = 0;
  const double delta = 2 * TT_DEG;
  m.ctl.steering.n = 2;
  m.ctl.steering.t[0] = 0.5; m.ctl.steering.v[0] = 0.0;
  m.ctl.steering.t[1] = 1.5; m.ctl.steering.v[1] = delta;
  ts_aero_forces aero = ts_aero_eval(&m, u, 0.0);
  const double need = 0.02 * (mass * TS_G0 - aero.lift) + aero.drag;
  tt_throttle(&m, need / (2 * ts_thrust_engine(&m, 1.0, u)));
  m.initial.vx = u;
  m.duration = 25;
  ts_sample p, end = run(&m, 25.0, &p);

  double fz[TS_GEAR_COUNT];
  ts_gear_loads(&m, ts_aero_eval(&m, end.s.vx, 0.0).lift, fz);
  const double cn = 2 * ts_tyre_stiffness(&m.ac.nose_fit, fz[0] / 2);
  const double cm = 2 * 2 * ts_tyre_stiffness(&m.ac.main_fit, fz[1] / 2);
  const double a = m.lxn, b = m.lxm, l = a + b;
  const double k = mass / l * (b / cn - a / cm);
  const double uu = end.s.vx;
  assert_rel(end.s.r, uu / (l + k * uu * uu) * delta, 0.01);
  /* CG lateral velocity v = b r - U alpha_M, alpha_M = m U r a / (C_M l) */
  const double alpha_m = mass * uu * end.s.r * a / (cm * l);
  const double v_expect = b * end.s.r - uu * alpha_m;
  assert_near(end.s.vy, v_expect, 0.01 * fabs(v_expect) + 1e-3);
}

static void single_track_light_fwd(void **st) { (void)st; check_single_track(49920, 21, 15.0); }
static void single_track_heavy_rwd(void **st) { (void)st; check_single_track(62400, 36, 15.0); }
static void single_track_fast(void **st) { (void)st; check_single_track(55000, 25, 30.0); }

static void straight_line_stays_exactly_straight(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 62400, 36);
  tt_throttle(&m, 0.3);
  m.initial.vx = 10;
  m.duration = 30;
  ts_sample end = run(&m, 0, NULL);
  assert_true(end.s.vy == 0.0);
  assert_true(end.s.r == 0.0);
  assert_true(end.s.psi == 0.0);
  assert_true(end.s.y == 0.0);
  assert_true(end.s.vx > 10.0);
}

static void mirror_symmetry(void **st)
{
  (void)st;
  ts_model a, b;
  tt_a319(&a, 49920, 21);
  tt_a319(&b, 49920, 21);
  const double pts[][2] = { { 0, 0 }, { 2, 0 }, { 4, 10 }, { 8, 10 }, { 10, -10 } };
  a.ctl.steering.n = b.ctl.steering.n = 5;
  for (int i = 0; i < 5; i++) {
    a.ctl.steering.t[i] = b.ctl.steering.t[i] = pts[i][0];
    a.ctl.steering.v[i] = pts[i][1] * TT_DEG;
    b.ctl.steering.v[i] = -pts[i][1] * TT_DEG;
  }
  tt_throttle(&a, 0.146);
  tt_throttle(&b, 0.146);
  a.initial.vx = b.initial.vx = 10;
  a.duration = b.duration = 14;
  ts_sample ea = run(&a, 0, NULL), eb = run(&b, 0, NULL);
  assert_true(fabs(ea.s.y) > 10.0);
  assert_near(eb.s.x, ea.s.x, 1e-7 * fabs(ea.s.x));
  assert_near(eb.s.y, -ea.s.y, 1e-7 * fabs(ea.s.y));
  assert_near(eb.s.psi, -ea.s.psi, 1e-9);
  assert_near(eb.s.vy, -ea.s.vy, 1e-9);
  assert_near(eb.s.r, -ea.s.r, 1e-9);
  assert_near(eb.alpha[TS_GEAR_LEFT], -ea.alpha[TS_GEAR_RIGHT], 1e-9);
}

static void output_rate_does_not_change_results(void **st)
{
  (void)st;
  ts_model fast, slow;
  tt_a319(&fast, 49920, 21);
  const double pts[][2] = { { 0, 0 }, { 2, 0 }, { 4, 10 }, { 9, 10 }, { 11, -10 }, { 15.2, -10 }, { 17.2, 0 } };
  fast.ctl.steering.n = 7;
  for (int i = 0; i < 7; i++) {
    fast.ctl.steering.t[i] = pts[i][0];
    fast.ctl.steering.v[i] = pts[i][1] * TT_DEG;
  }
  tt_throttle(&fast, 0.146);
  fast.initial.vx = 10;
  fast.duration = 20;
  slow = fast;
  fast.sample_rate = 200;
  slow.sample_rate = 4;
  ts_sim a, b;
  assert_int_equal(ts_sim_init(&a, &fast), 0);
  assert_int_equal(ts_sim_init(&b, &slow), 0);
  ts_sample sa, sb;
  int compared = 0;
  while (ts_sim_next(&b, &sb) == TS_SIM_SAMPLE) {
    do
      assert_int_equal(ts_sim_next(&a, &sa), TS_SIM_SAMPLE);
    while (sa.s.t < sb.s.t - 1e-9);
    assert_near(sa.s.t, sb.s.t, 1e-12);
    assert_near(sa.s.x, sb.s.x, 1e-5);
    assert_near(sa.s.y, sb.s.y, 1e-5);
    assert_near(sa.s.psi, sb.s.psi, 1e-7);
    assert_near(sa.s.vx, sb.s.vx, 1e-7);
    assert_near(sa.s.vy, sb.s.vy, 1e-7);
    assert_near(sa.s.r, sb.s.r, 1e-7);
    compared++;
  }
  assert_int_equal(compared, 81);
  ts_sim_free(&a);
  ts_sim_free(&b);
}

static void sample_count_and_times(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 60000, 25);
  m.duration = 2.0;
  m.sample_rate = 30;
  assert_int_equal(ts_sim_sample_count(&m), 61);
  /* a duration off the rate's grid ends with a shorter step, exactly at the duration */
  m.duration = 0.1;
  m.sample_rate = 1;
  assert_int_equal(ts_sim_sample_count(&m), 2);
  assert_true(ts_sim_sample_time(&m, 1) == 0.1);
  m.duration = 10.019;
  m.sample_rate = 50;
  assert_int_equal(ts_sim_sample_count(&m), 502);
  assert_true(ts_sim_sample_time(&m, 500) == 10.0);
  assert_true(ts_sim_sample_time(&m, 501) == 10.019);
  ts_sim sim;
  assert_int_equal(ts_sim_init(&sim, &m), 0);
  ts_sample smp;
  size_t n = 0;
  double last = -1;
  while (ts_sim_next(&sim, &smp) == TS_SIM_SAMPLE) {
    n++;
    last = smp.s.t;
  }
  ts_sim_free(&sim);
  assert_int_equal(n, 502);
  assert_true(last == 10.019);
  /* on the grid, no extra sample: 30 s at 50 Hz is 1501 samples, the last at 30 s */
  m.duration = 30.0;
  assert_int_equal(ts_sim_sample_count(&m), 1501);
  assert_true(ts_sim_sample_time(&m, 1500) == 30.0);
}

static void rolls_to_a_clean_stop(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 62400, 21);
  ts_schedule_constant(&m.ctl.steering, 20 * TT_DEG);
  m.initial.vx = 5.0;
  m.duration = 60;
  ts_sim sim;
  assert_int_equal(ts_sim_init(&sim, &m), 0);
  ts_sample smp, stop = { 0 };
  int stopped = 0;
  double x_at_stop = 0;
  while (ts_sim_next(&sim, &smp) == TS_SIM_SAMPLE) {
    for (int g = 0; g < TS_GEAR_COUNT; g++)
      assert_true(isfinite(smp.alpha[g]) && isfinite(smp.fy[g]));
    if (smp.at_rest && !stopped) {
      stopped = 1;
      stop = smp;
      x_at_stop = smp.s.x;
    }
    if (stopped) {
      assert_true(smp.at_rest);
      assert_true(smp.s.vx == 0.0 && smp.s.vy == 0.0 && smp.s.r == 0.0);
      assert_near(smp.s.x, x_at_stop, 0.0);
    }
  }
  ts_sim_free(&sim);
  assert_true(stopped);
  /* decelerating at about muR g (turning adds a little): V0 / (muR g) = 25.5 s */
  assert_true(stop.s.t > 15.0 && stop.s.t < 27.0);
}

static void straight_stop_distance(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 62400, 21);
  m.initial.vx = 5.0;
  m.duration = 40;
  ts_sample end = run(&m, 0, NULL);
  assert_true(end.at_rest);
  /* s = V0^2 / (2 muR g) = 63.7 m; the fade below 0.05 m/s adds under 0.1 m */
  assert_rel(end.s.x, 25.0 / (2 * 0.02 * TS_G0), 0.005);
}

static void starts_from_rest_when_thrust_breaks_away(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 62400, 21);
  m.ctl.throttle_left.n = m.ctl.throttle_right.n = 2;
  m.ctl.throttle_left.t[0] = m.ctl.throttle_right.t[0] = 2.0;
  m.ctl.throttle_left.v[0] = m.ctl.throttle_right.v[0] = 0.0;
  m.ctl.throttle_left.t[1] = m.ctl.throttle_right.t[1] = 3.0;
  m.ctl.throttle_left.v[1] = m.ctl.throttle_right.v[1] = 0.3;
  m.duration = 10;
  ts_sample at1, end = run(&m, 1.0, &at1);
  assert_true(at1.at_rest);
  assert_true(!end.at_rest);
  assert_true(end.s.vx > 1.0);
}

static void rolling_at_idle_slows_down(void **st)
{
  (void)st;
  /* physics-notes-2 10.14: 62.2 t, dry, 2 x 5 kN idle (5.1 % of 97.89 kN) from 10 kt: a = -0.035 */
  ts_model m;
  tt_a319(&m, 62200, 21);
  tt_throttle(&m, 0.051);
  m.initial.vx = 10 * 0.514444;
  m.duration = 10;
  ts_sample p, end = run(&m, 5.0, &p);
  const double a = (end.s.vx - m.initial.vx) / 10;
  assert_near(a, -0.035, 0.005);   /* the notes take 10 kN; the lapse takes 1.6 % of it at Mach 0.015 */
  const double v = p.s.vx;
  const double expect = (2 * ts_thrust_engine(&m, 0.051, v) - 0.02 * (62200 * TS_G0 - ts_aero_eval(&m, v, 0).lift)
                         - ts_aero_eval(&m, v, 0).drag) / 62200;
  assert_rel(a, expect, 2e-3);
  assert_true(!end.at_rest);
}

/* Bitwise equality of every field (not of the padding). */
static int same_sample(const ts_sample *a, const ts_sample *b)
{
#define SAME(f) (memcmp(&a->f, &b->f, sizeof a->f) == 0)
  return SAME(s) && SAME(delta) && SAME(alpha) && SAME(fx) && SAME(fy) && SAME(fz) && SAME(drag) && SAME(lift)
      && SAME(thrust_left) && SAME(thrust_right) && SAME(at_rest) && SAME(brake) && SAME(brake_cmd) && SAME(slip)
      && SAME(mu_x) && SAME(mu_y) && SAME(use) && SAME(flim) && SAME(at_limit) && SAME(planing)
      && SAME(thrust_reverse) && SAME(drag_runway) && SAME(decel) && SAME(autobrake);
#undef SAME
}

/* Every sample of a run with brakes, reverse, steering and a wet runway, twice: bit-identical. */
static void deterministic_with_brakes(void **st)
{
  (void)st;
  static ts_model m;
  tt_a319(&m, 62400, 30);
  m.env.runway = TS_RWY_STANDING_WATER;
  m.env.contaminant_depth = 6.3e-3;
  m.initial.vx = 40;
  m.duration = 30;
  m.ctl.autobrake = TS_AUTOBRAKE_MED;
  m.ctl.autobrake_from = 1.0;
  ts_schedule_constant(&m.ctl.reverse, 0.7);
  const double pts[][2] = { { 0, 0 }, { 3, 0 }, { 4, 8 }, { 9, -8 } };
  m.ctl.steering.n = 4;
  for (int i = 0; i < 4; i++) {
    m.ctl.steering.t[i] = pts[i][0];
    m.ctl.steering.v[i] = pts[i][1] * TT_DEG;
  }
  static ts_sample a[1600];
  size_t n = 0;
  for (int run = 0; run < 2; run++) {
    ts_sim sim;
    assert_int_equal(ts_sim_init(&sim, &m), 0);
    ts_sample s;
    size_t i = 0;
    while (ts_sim_next(&sim, &s) == TS_SIM_SAMPLE) {
      assert_true(i < 1600);
      if (run == 0)
        a[i] = s;
      else
        assert_true(same_sample(&a[i], &s));
      i++;
    }
    ts_sim_free(&sim);
    if (run == 0)
      n = i;
    else
      assert_int_equal(i, n);
  }
  assert_int_equal(n, 1501);
}

int main(void)
{
  gsl_set_error_handler_off();
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(straight_run_matches_closed_form),
    cmocka_unit_test(no_aero_straight_run),
    cmocka_unit_test(kinematic_low_speed_turn),
    cmocka_unit_test(single_track_light_fwd),
    cmocka_unit_test(single_track_heavy_rwd),
    cmocka_unit_test(single_track_fast),
    cmocka_unit_test(straight_line_stays_exactly_straight),
    cmocka_unit_test(mirror_symmetry),
    cmocka_unit_test(output_rate_does_not_change_results),
    cmocka_unit_test(sample_count_and_times),
    cmocka_unit_test(rolls_to_a_clean_stop),
    cmocka_unit_test(straight_stop_distance),
    cmocka_unit_test(starts_from_rest_when_thrust_breaks_away),
    cmocka_unit_test(deterministic_with_brakes),
    cmocka_unit_test(rolling_at_idle_slows_down),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
