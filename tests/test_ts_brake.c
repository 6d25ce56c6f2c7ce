/* Brakes, anti-skid and autobrake: the pedal law and the autobrake's timing, then stops against
 * closed forms (physics-notes-2 10.1, 10.2, 10.13; docs/model.md "A braking stop with load
 * transfer") and the hold at standstill. */
#include "tt.h"

#include <math.h>

#include <gsl/gsl_errno.h>

#include "ts_brake.h"
#include "ts_runway.h"
#include "ts_sim.h"

static void pedal_law(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 62200, 21);
  /* two wheels x 50 kN m / 0.51 m */
  const double full = 2 * 50e3 / 0.51;
  assert_near(ts_brake_force_max(&m.ac), full, 1e-9);
  assert_near(ts_brake_pedal(&m.ac, 0.0), 0.0, 0);
  assert_near(ts_brake_pedal(&m.ac, 0.084), 0.0, 0);        /* inside the dead band */
  assert_near(ts_brake_pedal(&m.ac, 1.0), full, 1e-9);
  assert_near(ts_brake_pedal(&m.ac, 1.3), full, 1e-9);
  assert_rel(ts_brake_pedal(&m.ac, 0.084 + 0.5 * 0.916), 0.5 * full, 1e-12);
}

static void autobrake_timing(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 62200, 21);
  double a, p;
  assert_int_equal(ts_brake_autobrake(&m, 10.0, &a, &p), 0);   /* off */
  m.ctl.autobrake = TS_AUTOBRAKE_LO;
  m.ctl.autobrake_from = 5.0;
  assert_int_equal(ts_brake_autobrake(&m, 4.99, &a, &p), 0);
  assert_int_equal(ts_brake_autobrake(&m, 5.0, &a, &p), 1);
  assert_near(a, 0.0, 0);
  ts_brake_autobrake(&m, 9.0, &a, &p);                           /* LO: 4 s delay */
  assert_near(a, 0.0, 0);
  ts_brake_autobrake(&m, 10.5, &a, &p);                          /* then a 3 s ramp to 1.7 */
  assert_near(a, 0.85, 1e-12);
  ts_brake_autobrake(&m, 12.0, &a, &p);
  assert_near(a, 1.7, 1e-12);
  ts_brake_autobrake(&m, 100.0, &a, &p);
  assert_near(a, 1.7, 0);
  assert_near(p, 0.0, 0);
  assert_near(ts_brake_next_break(&m, 0.0, 100), 5.0, 0);
  assert_near(ts_brake_next_break(&m, 5.0, 100), 9.0, 0);
  assert_near(ts_brake_next_break(&m, 9.0, 100), 12.0, 0);
  assert_near(ts_brake_next_break(&m, 12.0, 100), 100.0, 0);
  m.ctl.autobrake = TS_AUTOBRAKE_MED;                            /* MED: 2 s, 2 s, 3.0 */
  ts_brake_autobrake(&m, 8.0, &a, &p);
  assert_near(a, 1.5, 1e-12);
  m.ctl.autobrake = TS_AUTOBRAKE_MAX;                            /* MAX: full pressure in 0.5 s */
  ts_brake_autobrake(&m, 5.25, &a, &p);
  assert_near(a, 0.0, 0);
  assert_near(p, 0.5, 1e-12);
  ts_brake_autobrake(&m, 6.0, &a, &p);
  assert_near(p, 1.0, 0);
}

/* Clean aircraft without aero, thrust or reverse, from vx0 on `friction` over a wet runway (anti-skid
 * efficiency 0.8 at any speed), full pedal. */
static void braking_model(ts_model *m, double v0, double friction)
{
  tt_a319(m, 62200, 21);
  m->cd = m->cl = 0.0;
  m->env.runway = TS_RWY_WET;
  m->env.friction = friction;
  m->initial.vx = v0;
  m->duration = 60;
  ts_schedule_constant(&m->ctl.brake_left, 1.0);
  ts_schedule_constant(&m->ctl.brake_right, 1.0);
}

/* Deceleration of the closed form: mains at mu Fz_M, nose at muR Fz_N, Fz_N = Fz_N0 + h m a / l. */
static double closed_form_decel(const ts_model *m, double mu)
{
  const double w = m->mass * TS_G0, l = m->lxn + m->lxm, h = m->ac.cg_height, mu_r = 0.02;
  const double fzn0 = w * m->lxm / l, fzm0 = w - fzn0;
  return (mu * fzm0 + mu_r * fzn0) / (m->mass * (1 + (mu - mu_r) * h / l));
}

static void max_braking_stop_with_load_transfer(void **st)
{
  (void)st;
  static ts_model m;
  /* anti-skid down to standstill: one constant deceleration, s = V0^2 / (2 a) */
  braking_model(&m, 60, 0.5);
  m.ac.antiskid_speed_min = 0.0;
  const double a = closed_form_decel(&m, 0.8 * 0.5);
  ts_sim sim;
  assert_int_equal(ts_sim_init(&sim, &m), 0);
  ts_sample s, stop = { 0 };
  int mid = 0;
  while (ts_sim_next(&sim, &s) == TS_SIM_SAMPLE) {
    if (s.at_rest && !stop.at_rest)
      stop = s;
    if (!mid && s.s.vx < 30) {
      mid = 1;
      assert_rel(s.decel, a, 1e-6);                                   /* the plateau */
      const double l = m.lxn + m.lxm;
      assert_rel(s.fz[TS_GEAR_NOSE], 62200 * TS_G0 * m.lxm / l + 3.0 * 62200 * a / l, 1e-6);
      assert_near(s.slip[TS_GEAR_LEFT], 0.13, 0);                     /* held at the anti-skid target */
      assert_true(s.at_limit[TS_GEAR_LEFT] && s.at_limit[TS_GEAR_RIGHT]);
    }
  }
  ts_sim_free(&sim);
  print_message("  max braking, friction 0.5 (mu_B,eff 0.4), load transfer: a = %.4f m/s^2, stop %.2f m "
                "(closed form %.2f m, %.2f m without transfer)\n", a, stop.s.x, 3600 / (2 * a),
                3600 / (2 * (0.4 * (62200 * TS_G0 - 62200 * TS_G0 * m.lxm / (m.lxn + m.lxm))
                             + 0.02 * 62200 * TS_G0 * m.lxm / (m.lxn + m.lxm)) / 62200));
  assert_true(stop.at_rest);
  assert_rel(stop.s.x, 3600 / (2 * a), 1e-3);
  assert_rel(stop.s.t, 60 / a, 0.02 / stop.s.t + 1e-3);               /* within a sample */
}

/* 14 CFR 25.109(c) 200 psi line and the wet locked-wheel ratio, written out here */
static double wet_slide(double v)
{
  const double kt = v / TS_KT, x = kt / 100;
  const double mu = ((-0.0331 * x + 0.252) * x - 0.658) * x + 0.692;
  const double r = (23.2 - 0.031 * 200) / (26.5 + kt) / mu;
  return r < 0.25 ? 0.25 : r > 0.8 ? 0.8 : r;
}

static void wheels_lock_below_20_kt(void **st)
{
  (void)st;
  static ts_model m;
  braking_model(&m, 60, 0.5);
  const double vas = 20 * TS_KT;
  /* closed form in two parts: anti-skid to 20 kt, then locked wheels at r(V) mu_peak */
  const double a1 = closed_form_decel(&m, 0.4);
  double tail = 0;
  const int n = 4000;
  for (int i = 0; i < n; i++) {                                       /* midpoint rule of V dV / a(V) */
    const double v = (i + 0.5) * vas / n;
    tail += v / closed_form_decel(&m, wet_slide(v) * 0.5) * vas / n;
  }
  const double expect = (3600 - vas * vas) / (2 * a1) + tail;
  ts_sim sim;
  assert_int_equal(ts_sim_init(&sim, &m), 0);
  ts_sample s, stop = { 0 };
  int checked = 0;
  while (ts_sim_next(&sim, &s) == TS_SIM_SAMPLE) {
    if (s.at_rest && !stop.at_rest)
      stop = s;
    if (!s.at_rest && s.s.vx < vas - 0.5 && s.s.vx > 1) {
      assert_near(s.slip[TS_GEAR_LEFT], 1.0, 0);                      /* locked (10.13) */
      assert_rel(s.decel, closed_form_decel(&m, wet_slide(s.s.vx) * 0.5), 1e-6);
      checked++;
    }
  }
  ts_sim_free(&sim);
  print_message("  with the 20 kt anti-skid cut-out: stop %.2f m (closed form %.2f m)\n", stop.s.x, expect);
  assert_true(checked > 10);
  assert_rel(stop.s.x, expect, 1e-3);
}

/* Autobrake stop from 130 kt on a dry runway without aero: rolling resistance gives muR g during
 * the delay and until the ramp passes it, then the target. */
static void autobrake_stop(ts_autobrake_mode mode, double target, double td, double tr, double notes_s, double notes_t)
{
  static ts_model m;
  tt_a319(&m, 62200, 21);
  m.cd = m.cl = 0.0;
  const double v0 = 130 * TS_KT;
  m.initial.vx = v0;
  m.duration = 60;
  m.ctl.autobrake = mode;
  m.ctl.autobrake_from = 0.0;
  /* physics-notes-2 10.2: s = V0 td + (V0 tr - a tr^2/6) + (V0 - a tr/2)^2 / (2a), no other drag */
  const double s_notes = v0 * td + (v0 * tr - target * tr * tr / 6) + pow(v0 - target * tr / 2, 2) / (2 * target);
  assert_near(s_notes, notes_s, 1.0);
  assert_near(td + tr + (v0 - target * tr / 2) / target, notes_t, 0.1);
  /* the same with muR g wherever it exceeds the ramp */
  const double a0 = 0.02 * TS_G0, tau = a0 * tr / target;
  double v = v0 - a0 * (td + tau), s = v0 * (td + tau) - 0.5 * a0 * pow(td + tau, 2);
  const double rest = tr - tau;                                       /* ramp from a0 to the target */
  s += v * rest - a0 * rest * rest / 2 - target / tr * pow(rest, 3) / 6;
  v -= a0 * rest + target / tr * rest * rest / 2;
  const double s_exact = s + v * v / (2 * target);
  ts_sim sim;
  assert_int_equal(ts_sim_init(&sim, &m), 0);
  ts_sample smp, stop = { 0 };
  while (ts_sim_next(&sim, &smp) == TS_SIM_SAMPLE) {
    if (smp.at_rest && !stop.at_rest)
      stop = smp;
    if (smp.s.t > td + tr + 0.1 && smp.s.vx > 1.0)
      assert_near(smp.decel, target, 1e-6);   /* 10.2 asks 0.05 m/s^2; the ideal regulator is exact */
  }
  ts_sim_free(&sim);
  print_message("  autobrake %s from 130 kt: stop %.1f m at %.2f s; notes' formula %.1f m, with rolling "
                "resistance %.1f m\n", mode == TS_AUTOBRAKE_LO ? "LO" : "MED", stop.s.x, stop.s.t, s_notes, s_exact);
  assert_rel(stop.s.x, s_notes, 0.03);
  assert_rel(stop.s.x, s_exact, 2e-3);
}

static void autobrake_lo_and_med(void **st)
{
  (void)st;
  autobrake_stop(TS_AUTOBRAKE_LO, 1.7, 4, 3, 1683, 44.8);
  autobrake_stop(TS_AUTOBRAKE_MED, 3.0, 2, 2, 946, 25.3);
}

static void autobrake_limited_by_wet_friction(void **st)
{
  (void)st;
  /* 10.2: where friction is short of the target the deceleration is mu_B,eff Fz_M plus the rest */
  static ts_model m;
  tt_a319(&m, 62200, 21);
  m.cd = m.cl = 0.0;
  m.env.runway = TS_RWY_WET;
  m.initial.vx = 65;
  m.duration = 20;
  m.ctl.autobrake = TS_AUTOBRAKE_MED;
  int limited = 0;
  ts_sim sim;
  assert_int_equal(ts_sim_init(&sim, &m), 0);
  ts_sample s;
  while (ts_sim_next(&sim, &s) == TS_SIM_SAMPLE) {
    if (s.s.t < 4.1 || !s.at_limit[TS_GEAR_LEFT])
      continue;
    const double mu = 0.8 * ts_runway_mu_wet(hypot(s.s.vx, s.s.vy), 200 * TS_PSI);
    assert_rel(m.mass * s.decel, mu * (s.fz[1] + s.fz[2]) + 0.02 * s.fz[0], 1e-6);
    assert_true(s.decel < 3.0);
    limited++;
  }
  ts_sim_free(&sim);
  assert_true(limited > 100);
}

static void held_at_standstill(void **st)
{
  (void)st;
  static ts_model m;
  tt_a319(&m, 62200, 21);
  /* hold = 2 min(demand, mu_peak Fz); 30 % pedal: 2 x 46.2 kN, plus muR W = 12.2 kN: 104.6 kN */
  const double hold = 2 * ts_brake_pedal(&m.ac, 0.3) + 0.02 * 62200 * TS_G0;
  ts_schedule_constant(&m.ctl.brake_left, 0.3);
  ts_schedule_constant(&m.ctl.brake_right, 0.3);
  m.duration = 10;
  const double tmax = 2 * m.ac.max_thrust;
  const double below = 0.95 * hold / tmax, above = 1.05 * hold / tmax;
  tt_throttle(&m, below);
  ts_sim sim;
  ts_sample s;
  assert_int_equal(ts_sim_init(&sim, &m), 0);
  while (ts_sim_next(&sim, &s) == TS_SIM_SAMPLE) {
    assert_true(s.at_rest);
    assert_true(s.s.x == 0.0 && s.s.vx == 0.0 && s.s.vy == 0.0 && s.s.r == 0.0);
    assert_rel(s.fx[TS_GEAR_LEFT], -0.5 * below * tmax, 1e-9);        /* the mains hold the thrust, */
    assert_rel(s.brake[TS_GEAR_LEFT], ts_brake_pedal(&m.ac, 0.3), 1e-12); /* the brakes up to their demand */
  }
  ts_sim_free(&sim);
  tt_throttle(&m, above);
  assert_int_equal(ts_sim_init(&sim, &m), 0);
  while (ts_sim_next(&sim, &s) == TS_SIM_SAMPLE)
    ;
  ts_sim_free(&sim);
  assert_true(!s.at_rest && s.s.x > 1.0);
}

static void stops_without_creep_or_jitter(void **st)
{
  (void)st;
  /* a braking stop with idle thrust: never backwards, then latched at rest for good */
  static ts_model m;
  tt_a319(&m, 62200, 21);
  tt_throttle(&m, 0.051);
  m.initial.vx = 10;
  m.duration = 30;
  ts_schedule_constant(&m.ctl.brake_left, 0.5);
  ts_schedule_constant(&m.ctl.brake_right, 0.5);
  ts_sim sim;
  assert_int_equal(ts_sim_init(&sim, &m), 0);
  ts_sample s, first = { 0 };
  while (ts_sim_next(&sim, &s) == TS_SIM_SAMPLE) {
    assert_true(s.s.vx >= 0.0);
    if (s.at_rest && !first.at_rest)
      first = s;
    if (first.at_rest) {
      assert_true(s.at_rest);
      assert_true(s.s.x == first.s.x && s.s.y == first.s.y && s.s.psi == first.s.psi);
      assert_true(s.s.vx == 0.0 && s.s.vy == 0.0 && s.s.r == 0.0);
    }
  }
  ts_sim_free(&sim);
  assert_true(first.at_rest && first.s.t < 10.0);
}

int main(void)
{
  gsl_set_error_handler_off();
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(pedal_law),
    cmocka_unit_test(autobrake_timing),
    cmocka_unit_test(max_braking_stop_with_load_transfer),
    cmocka_unit_test(wheels_lock_below_20_kt),
    cmocka_unit_test(autobrake_lo_and_med),
    cmocka_unit_test(autobrake_limited_by_wet_friction),
    cmocka_unit_test(held_at_standstill),
    cmocka_unit_test(stops_without_creep_or_jitter),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
