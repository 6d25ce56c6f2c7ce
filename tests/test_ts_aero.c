/* Aerodynamics from the airspeed: the side force and yawing moment of physics-notes-2 4.2 against
 * its worked example, the weathercock and rudder signs (notes-2 10.8), the rudder limiter (4.3);
 * simulated: the crosswind crab held by rudder against its closed form, free weathercocking. */
#include "tt.h"

#include <math.h>
#include <stdio.h>

#include "ts_aero.h"
#include "ts_gear.h"
#include "ts_sim.h"
#include "ts_tyre.h"
#include "ts_wind.h"

static ts_sample run(const ts_model *m, double t_probe, ts_sample *probe)
{
  ts_sim sim;
  assert_int_equal(ts_sim_init(&sim, m), 0);
  ts_sample smp, last = { 0 };
  ts_sim_status s;
  while ((s = ts_sim_next(&sim, &smp)) == TS_SIM_SAMPLE) {
    if (probe && fabs(smp.s.t - t_probe) < 0.5 / m->sample_rate)
      *probe = smp;
    last = smp;
  }
  assert_int_equal(s, TS_SIM_DONE);
  ts_sim_free(&sim);
  return last;
}


static ts_model lateral(void)
{
  ts_model m;
  tt_a319(&m, 62200, 25);
  m.lateral_aero = 1;
  m.rho = 1.225;
  return m;
}

static void worked_example(void **st)
{
  (void)st;
  ts_model m = lateral();
  /* notes-2 4.2: V = 60 m/s, crosswind 15 m/s from the right: beta 14.0 deg, Y = -45 kN,
   * N = +273 kN m; holding heading needs -14.5 deg of rudder */
  m.env.wind_speed = 15.0;
  m.env.wind_from = 90 * TT_DEG;
  ts_state s = { 0, 0, 0, 0, 60.0, 0, 0 };
  ts_air air = ts_wind_air(&m, &s);
  assert_near(air.beta / TT_DEG, 14.0, 0.05);
  ts_aero_forces a = ts_aero_full(&m, &air, 0.0, 0.0);
  printf("  notes-2 4.2 example: beta %.2f deg, Y %.1f kN, N %.1f kN m\n", air.beta / TT_DEG, a.side / 1e3, a.mz / 1e3);
  assert_near(a.side, -45e3, 0.5e3);
  assert_near(a.mz, 273e3, 1.5e3);
  a = ts_aero_full(&m, &air, 0.0, -14.5 * TT_DEG);
  assert_true(fabs(a.mz) < 0.01 * 273e3);
  /* the side force of the drag is separate: fy = side - D va / V_a */
  assert_near(a.fy - a.side, -a.drag * air.va / air.speed, 1e-6 * a.drag);
}

static void weathercock_and_rudder_signs(void **st)
{
  (void)st;
  ts_model m = lateral();
  /* notes-2 10.8: heading 000, wind 090/15 kt, 30 m/s, no rudder: beta > 0, N > 0, Y < 0 */
  m.env.wind_speed = 15 * 0.514444;
  m.env.wind_from = 90 * TT_DEG;
  ts_state s = { 0, 0, 0, 0, 30.0, 0, 0 };
  ts_air air = ts_wind_air(&m, &s);
  ts_aero_forces a = ts_aero_full(&m, &air, 0.0, 0.0);
  assert_true(air.beta > 0.0);
  assert_true(a.mz > 0.0);
  assert_true(a.side < 0.0);
  /* right rudder (+): nose-right moment, side force to the left; in still air */
  m.env.wind_speed = 0.0;
  air = ts_wind_air(&m, &s);
  a = ts_aero_full(&m, &air, 0.0, 10 * TT_DEG);
  const double q = 0.5 * 1.225 * 30.0 * 30.0 * 122.6;
  assert_near(a.mz, q * 34.10 * 0.11 * 10 * TT_DEG, 1e-6 * a.mz);
  assert_near(a.side, q * -0.30 * 10 * TT_DEG, 1e-6 * fabs(a.side));
  /* yaw damping: nose-right rate gives a nose-left moment */
  a = ts_aero_full(&m, &air, 0.1, 0.0);
  assert_near(a.mz, q * 34.10 * -0.15 * 0.1 * 34.10 / 60.0, 1e-6 * fabs(a.mz));
  /* off: drag and lift only */
  m.lateral_aero = 0;
  a = ts_aero_full(&m, &air, 0.1, 10 * TT_DEG);
  assert_true(a.side == 0.0 && a.mz == 0.0 && a.rudder == 0.0);
}

static void rudder_limiter(void **st)
{
  (void)st;
  ts_model m = lateral();
  const double kt = 0.514444;
  /* notes-2 4.3 (AMM 27-90-00): 30 deg to 140 kt, 14.5 at 200 kt, 8.8 at 240 kt */
  assert_near(ts_aero_rudder_limit(&m, 100 * kt) / TT_DEG, 30.0, 1e-9);
  assert_near(ts_aero_rudder_limit(&m, 140 * kt) / TT_DEG, 30.0, 1e-9);
  assert_near(ts_aero_rudder_limit(&m, 200 * kt) / TT_DEG, 14.5, 0.3);
  assert_near(ts_aero_rudder_limit(&m, 240 * kt) / TT_DEG, 8.8, 1.5);
  /* the command is clipped at the limit */
  ts_state s = { 0, 0, 0, 0, 200 * kt, 0, 0 };
  m.rho = 1.225;
  ts_air air = ts_wind_air(&m, &s);
  ts_aero_forces a = ts_aero_full(&m, &air, 0.0, 30 * TT_DEG);
  assert_near(a.rudder, ts_aero_rudder_limit(&m, 200 * kt), 1e-12);
}

/* Crosswind held by the rudder, closed form: straight run at ground speed U, wind W from the right,
 * linear tyres at the loads under the lift, all three at one slip alpha = atan2(-vy, U) (r = 0,
 * delta = 0). Side force and yaw moment balance (physics-notes-2 4.2 with the tyres):
 *   (C_N + C_M) alpha + q_a S [(CY_beta - CD) sin(beta) + CY_dr dr] = 0
 *   (lxn C_N - lxm C_M) alpha + q_a S b [Cn_beta sin(beta) + Cn_dr dr] = 0
 * with v_a = vy + W, V_a^2 = U^2 + v_a^2, sin(beta) = v_a / V_a. Solved here by bisection in vy. */
typedef struct crab { double vy, dr, lift; } crab;

static double crab_residual(const ts_model *m, double u, double w, double vy, crab *c)
{
  const ts_aircraft *ac = &m->ac;
  const double va = vy + w, v2 = u * u + va * va, sb = va / sqrt(v2);
  const double qs = 0.5 * m->rho * v2 * ac->wing_area;
  double fz[TS_GEAR_COUNT];
  c->lift = qs * m->cl;
  ts_gear_loads(m, c->lift, fz);
  const double cn = 2 * ts_tyre_stiffness(&ac->nose_fit, fz[0] / 2);
  const double cm = 2 * 2 * ts_tyre_stiffness(&ac->main_fit, fz[1] / 2);
  const double alpha = atan2(-vy, u);
  c->vy = vy;
  c->dr = -((m->lxn * cn - m->lxm * cm) * alpha / (qs * ac->span) + ac->cn_beta * sb) / ac->cn_rudder;
  return (cn + cm) * alpha + qs * ((ac->cy_beta - m->cd) * sb + ac->cy_rudder * c->dr);
}

static void crosswind_crab_held_by_rudder(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 62200, 25);
  m.tyres = TS_TYRE_LINEAR;
  m.load_transfer = 0;
  m.lateral_aero = 1;
  m.ac.lapse = TS_LAPSE_NONE;
  m.env.rolling_resistance = 0.0;
  const double u = 50.0, w = 10.0;
  m.env.wind_speed = w;
  m.env.wind_from = 90 * TT_DEG;
  crab c;
  double lo = -w, hi = w;
  const double r_lo = crab_residual(&m, u, w, lo, &c);
  for (int i = 0; i < 80; i++) {
    const double mid = 0.5 * (lo + hi);
    if ((crab_residual(&m, u, w, mid, &c) < 0) == (r_lo < 0))
      lo = mid;
    else
      hi = mid;
  }
  crab_residual(&m, u, w, lo, &c);
  /* thrust for the drag along x: 2 T = 0.5 rho V_a S CD u */
  const double va = c.vy + w, vv = sqrt(u * u + va * va);
  tt_throttle(&m, 0.5 * m.rho * vv * m.ac.wing_area * m.cd * u / (2 * m.ac.max_thrust));
  ts_schedule_constant(&m.ctl.rudder, c.dr);
  m.initial.vx = u;
  m.initial.vy = c.vy;
  m.duration = 20;
  ts_sample p, end = run(&m, 10.0, &p);
  const double crab_deg = atan2(-c.vy, u) / TT_DEG;
  printf("  crab held by rudder: vy %.4f m/s, heading %.3f deg right of the track, rudder %.2f deg;"
         " after 20 s r %.2e deg/s, vy %.4f m/s, psi %.4f deg\n", c.vy, crab_deg, c.dr / TT_DEG,
         end.s.r / TT_DEG, end.s.vy, end.s.psi / TT_DEG);
  /* into the wind (nose right of the track, drifting left in body axes) with left rudder */
  assert_true(c.vy < 0.0 && c.dr < 0.0);
  assert_near(end.s.r, 0.0, 1e-4 * TT_DEG);
  assert_near(end.s.vy, c.vy, 1e-4);
  assert_near(end.s.psi, 0.0, 1e-3 * TT_DEG);
  assert_near(end.s.vx, u, 1e-3);
  /* the sample's sideslip and wind components */
  assert_near(end.beta, atan2(va, u), 1e-6);
  assert_near(end.crosswind, w, 1e-9);
  assert_near(end.headwind, 0.0, 1e-9);
}

/* Free weathercocking: no rudder, nose wheel straight; wind from the right turns the nose right. */
static void weathercock_turns_into_the_wind(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 62200, 25);
  m.lateral_aero = 1;
  m.env.wind_speed = 15.0;
  m.env.wind_from = 90 * TT_DEG;
  tt_throttle(&m, 0.3);
  m.initial.vx = 30.0;
  m.duration = 10;
  ts_sample p, end = run(&m, 1.0, &p);
  assert_true(p.aero_mz > 0.0 && p.aero_side < 0.0);
  assert_true(end.s.psi > 0.0);
  /* and from the left, the mirror image */
  m.env.wind_from = 270 * TT_DEG;
  ts_sample q, end2 = run(&m, 1.0, &q);
  assert_rel(end2.s.psi, -end.s.psi, 1e-9);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(worked_example),
    cmocka_unit_test(weathercock_and_rudder_signs),
    cmocka_unit_test(rudder_limiter),
    cmocka_unit_test(crosswind_crab_held_by_rudder),
    cmocka_unit_test(weathercock_turns_into_the_wind),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
