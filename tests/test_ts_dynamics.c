/* Equations of motion: corrected kinematics, transport terms, moments (physics-notes 6, 7.3). */
#include "tt.h"

#include <math.h>
#include <stdio.h>

#include <string.h>

#include "ts_dynamics.h"
#include "ts_gear.h"
#include "ts_loads.h"

static void kinematics_rotate_body_velocity(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 60000, 25);
  ts_forces f = { 0 };
  ts_state s = { 0, 0, 0, 0.0, 0.0, 2.0, 0.0 };           /* pure Vy at psi = 0 */
  ts_state_rate d = ts_dynamics_rate(&m, &s, &f);
  assert_near(d.x, 0.0, 1e-15);
  assert_near(d.y, 2.0, 1e-15);                            /* the paper's eq. (2) gives -2 */
  s.psi = TS_PI / 2;                                       /* heading east, moving forward */
  s.vx = 3.0;
  s.vy = 0.0;
  d = ts_dynamics_rate(&m, &s, &f);
  assert_near(d.x, 0.0, 1e-12);
  assert_near(d.y, 3.0, 1e-12);
}

static void transport_terms(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 60000, 25);
  ts_forces f = { 0 };                                     /* no forces at all */
  ts_state s = { 0, 0, 0, 0, 10.0, 0.5, 0.2 };
  ts_state_rate d = ts_dynamics_rate(&m, &s, &f);
  assert_near(d.vx, 0.5 * 0.2, 1e-15);                     /* + Vy r */
  assert_near(d.vy, -10.0 * 0.2, 1e-15);                   /* - Vx r */
  assert_near(d.r, 0.0, 0.0);
}

static void straight_symmetric_has_no_lateral_force(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 62400, 21);
  tt_throttle(&m, 0.2);
  ts_state s = { 1.0, 0, 0, 0, 10.0, 0, 0 };
  ts_forces f;
  ts_dynamics_forces(&m, &s, &f);
  assert_true(f.sum_fy == 0.0);
  assert_true(f.sum_mz == 0.0);
  for (int g = 0; g < TS_GEAR_COUNT; g++)
    assert_true(f.alpha[g] == 0.0);
  /* longitudinal balance: thrust - drag - muR (W - L) */
  const double w = 62400 * TS_G0 - f.aero.lift;
  assert_rel(f.sum_fx, f.thrust_left + f.thrust_right - f.aero.drag - 0.02 * w, 1e-12);
}

static void engine_asymmetry_moment(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 62200, 21);
  m.ac.lapse = TS_LAPSE_NONE;
  ts_schedule_constant(&m.ctl.throttle_left, 1.0);
  ts_schedule_constant(&m.ctl.throttle_right, 0.0);
  ts_state s = { 0, 0, 0, 0, 10.0, 0, 0 };
  ts_forces f;
  ts_dynamics_forces(&m, &s, &f);
  /* physics-notes 7.3: one engine at 97.9 kN gives 5.75 x 97.9 = 563 kN m, nose right */
  assert_rel(f.sum_mz, 563e3, 1e-3);
}

static void steering_right_turns_right(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 62400, 21);
  ts_schedule_constant(&m.ctl.steering, 10 * TT_DEG);
  ts_state s = { 0, 0, 0, 0, 10.0, 0, 0 };
  ts_forces f;
  ts_dynamics_forces(&m, &s, &f);
  assert_true(f.alpha[TS_GEAR_NOSE] > 0.0);
  assert_true(f.fy[TS_GEAR_NOSE] > 0.0);
  assert_true(f.sum_mz > 0.0);                             /* nose-right yaw acceleration */
  assert_true(f.sum_fy > 0.0);
}

static void mirror_state_mirrors_forces(void **st)
{
  (void)st;
  ts_model a, b;
  tt_a319(&a, 55000, 30);
  tt_a319(&b, 55000, 30);
  ts_schedule_constant(&a.ctl.steering, 7 * TT_DEG);
  ts_schedule_constant(&b.ctl.steering, -7 * TT_DEG);
  tt_throttle(&a, 0.15);
  tt_throttle(&b, 0.15);
  ts_state sa = { 0, 0, 0, 0.3, 9.0, 0.4, 0.05 };
  ts_state sb = { 0, 0, 0, -0.3, 9.0, -0.4, -0.05 };
  ts_forces fa, fb;
  ts_dynamics_forces(&a, &sa, &fa);
  ts_dynamics_forces(&b, &sb, &fb);
  assert_rel(fb.sum_fx, fa.sum_fx, 1e-12);
  assert_rel(-fb.sum_fy, fa.sum_fy, 1e-12);
  assert_rel(-fb.sum_mz, fa.sum_mz, 1e-12);
  assert_rel(fb.fy[TS_GEAR_LEFT], -fa.fy[TS_GEAR_RIGHT], 1e-12);
}

/* A braking, turning, reversing state on a wet runway. */
static void busy_model(ts_model *m, ts_state *s)
{
  tt_a319(m, 62400, 30);
  m->env.runway = TS_RWY_WET;
  ts_schedule_constant(&m->ctl.steering, 6 * TT_DEG);
  ts_schedule_constant(&m->ctl.brake_left, 1.0);
  ts_schedule_constant(&m->ctl.brake_right, 0.4);
  ts_schedule_constant(&m->ctl.reverse, 1.0);
  tt_throttle(m, 0.05);
  *s = (ts_state){ 1.0, 0, 0, 0, 40.0, -0.6, 0.05 };
}

static void load_transfer_loop_is_resolved(void **st)
{
  (void)st;
  ts_model m;
  ts_state s;
  busy_model(&m, &s);
  ts_forces f;
  ts_dynamics_forces(&m, &s, &f);
  /* the loads it used are those its own ground forces transfer (docs/model.md, L4) */
  double gx = 0, gy = 0;
  for (int g = 0; g < TS_GEAR_COUNT; g++) {
    const double w = g == TS_GEAR_NOSE ? f.delta : 0.0;
    gx += f.fx[g] * cos(w) - f.fy[g] * sin(w);
    gy += f.fx[g] * sin(w) + f.fy[g] * cos(w);
  }
  const double v = hypot(s.vx, s.vy);
  gx -= f.drag_runway * s.vx / v;
  gy -= f.drag_runway * s.vy / v;
  double fz[TS_GEAR_COUNT];
  ts_loads_transfer(&m, f.aero.lift, f.thrust_left + f.thrust_right - f.thrust_reverse, gx, gy, fz);
  const double w = m.mass * TS_G0;
  for (int g = 0; g < TS_GEAR_COUNT; g++)
    assert_near(f.fz[g], fz[g], 1e-5 * w);     /* measured 4e-6 W: one secant step */
  assert_true(fz[TS_GEAR_NOSE] > 1.3 * w * m.lxm / (m.lxn + m.lxm));   /* and it is a real transfer */
  assert_rel(f.fz[0] + f.fz[1] + f.fz[2], w - f.aero.lift, 1e-12);
}

static void forces_are_a_pure_function(void **st)
{
  (void)st;
  ts_model m;
  ts_state s, other = { 2.0, 5, 5, 0.3, 12.0, 0.4, -0.1 };
  busy_model(&m, &s);
  ts_forces a, b, c;
  memset(&a, 0, sizeof a);
  memset(&b, 0, sizeof b);
  ts_dynamics_forces(&m, &s, &a);
  ts_dynamics_forces(&m, &other, &c);
  ts_dynamics_forces(&m, &s, &b);
  assert_true(memcmp(&a, &b, sizeof a) == 0);   /* no state carried from call to call */
}

static void autobrake_regulates_the_deceleration(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 62200, 21);
  m.ctl.autobrake = TS_AUTOBRAKE_MED;
  ts_schedule_constant(&m.ctl.reverse, 1.0);
  ts_state s = { 10.0, 0, 0, 0, 50.0, 0, 0 };
  ts_forces f;
  ts_dynamics_forces(&m, &s, &f);
  /* brakes + reverse + drag + rolling: 3.0 m/s^2 in all, whatever the reverse and drag give */
  assert_rel(f.sum_fx, -3.0 * m.mass, 1e-12);
  assert_true(f.thrust_reverse > 40e3 && f.brake[TS_GEAR_LEFT] > 0.0);
  assert_near(f.brake[TS_GEAR_LEFT], f.brake[TS_GEAR_RIGHT], 1e-6);
}

/* Left engine failed long ago (windmilling), right at full thrust, at sea level and speed v. */
static double engine_out_moment(ts_model *m, double v, double rudder_deg)
{
  ts_schedule_constant(&m->ctl.rudder, rudder_deg * TT_DEG);
  ts_state s = { 100.0, 0, 0, 0, v, 0, 0 };
  ts_forces f;
  ts_dynamics_forces(m, &s, &f);
  return f.sum_mz;
}

static void engine_out_yaw_and_rudder(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 62200, 36);
  m.load_transfer = 0;
  m.lateral_aero = 1;
  tt_throttle(&m, 1.0);
  m.ctl.engine_failure[0] = 0.0;
  const double kt = 0.514444;
  /* notes-2 10.9: left engine out, nose yaws left (r-dot < 0); right rudder 30 deg reverses it
   * above the static VMCG, not below it */
  assert_true(engine_out_moment(&m, 90 * kt, 0.0) < 0.0);
  assert_true(engine_out_moment(&m, 130 * kt, 0.0) < 0.0);
  assert_true(engine_out_moment(&m, 130 * kt, 30.0) > 0.0);
  assert_true(engine_out_moment(&m, 90 * kt, 30.0) < 0.0);
  /* the static rudder-only balance q S b Cn_dr 30 deg = lyE (T(V) + D_wm): 110 kt for the 5B5 with
   * Cn_dr 0.11 (notes-2 5.2, [D]); bisect the model's own yaw moment */
  double lo = 80 * kt, hi = 140 * kt;
  for (int i = 0; i < 60; i++) {
    const double mid = 0.5 * (lo + hi);
    if (engine_out_moment(&m, mid, 30.0) < 0.0)
      lo = mid;
    else
      hi = mid;
  }
  printf("  static VMCG (rudder 30 deg, moments only): %.1f kt\n", lo / kt);
  assert_near(lo / kt, 110.0, 1.5);
  /* with the A320's 25 deg the notes' speeds rise by x1.095 (notes-2 5.2): about 120.5 kt */
  const double v30 = lo;
  lo = 80 * kt, hi = 160 * kt;
  for (int i = 0; i < 60; i++) {
    const double mid = 0.5 * (lo + hi);
    if (engine_out_moment(&m, mid, 25.0) < 0.0)
      lo = mid;
    else
      hi = mid;
  }
  printf("  static VMCG (rudder 25 deg): %.1f kt, x%.3f\n", lo / kt, lo / v30);
  assert_near(lo / v30, 1.095, 0.01);
  /* the right engine failed: the mirror image */
  m.ctl.engine_failure[0] = -1.0;
  m.ctl.engine_failure[1] = 0.0;
  assert_true(engine_out_moment(&m, 100 * kt, 0.0) > 0.0);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(kinematics_rotate_body_velocity),
    cmocka_unit_test(engine_out_yaw_and_rudder),
    cmocka_unit_test(transport_terms),
    cmocka_unit_test(straight_symmetric_has_no_lateral_force),
    cmocka_unit_test(engine_asymmetry_moment),
    cmocka_unit_test(steering_right_turns_right),
    cmocka_unit_test(mirror_state_mirrors_forces),
    cmocka_unit_test(load_transfer_loop_is_resolved),
    cmocka_unit_test(forces_are_a_pure_function),
    cmocka_unit_test(autobrake_regulates_the_deceleration),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
