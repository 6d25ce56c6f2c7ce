/* Gear geometry, loads and slip angles: physics-notes 2 and 6. */
#include "tt.h"

#include <math.h>

#include "ts_gear.h"

static void cg_sets_arms(void **st)
{
  (void)st;
  ts_model m;
  /* physics-notes 2: lxM = 2.52 - c MAC, lxN = 11.04 - lxM; its table (lxM 1.636 / 1.007 m at
   * 21 / 36 %) was worked with the MLG at 2.517 m, hence the 5 mm tolerance on the table values */
  tt_a319(&m, 62200, 21);
  assert_near(m.lxm, 2.52 - 0.21 * 4.1935, 1e-12);
  assert_near(m.lxn + m.lxm, 11.04, 1e-12);
  assert_near(m.lxm, 1.636, 5e-3);
  assert_near(m.lxn, 9.404, 5e-3);
  assert_near(m.lym, 3.795, 0.0);
  tt_a319(&m, 62200, 36);
  assert_near(m.lxm, 1.007, 5e-3);
  assert_near(m.lxn, 10.033, 5e-3);
}

static void static_loads_balance(void **st)
{
  (void)st;
  ts_model m;
  const double cgs[] = { 15, 21, 36, 41 };
  for (int i = 0; i < 4; i++) {
    tt_a319(&m, 62200, cgs[i]);
    double fz[TS_GEAR_COUNT];
    ts_gear_loads(&m, 0.0, fz);
    const double w = 62200 * TS_G0;
    assert_rel(fz[0] + fz[1] + fz[2], w, 1e-12);                       /* vertical balance */
    assert_rel(fz[0] * m.lxn, (fz[1] + fz[2]) * m.lxm, 1e-12);         /* pitch moment about the CG */
    assert_near(fz[1], fz[2], 0.0);
  }
  tt_a319(&m, 62200, 21);   /* physics-notes 2: nose share 14.8 %, 90.4 kN at 62.2 t */
  double fz[TS_GEAR_COUNT];
  ts_gear_loads(&m, 0.0, fz);
  assert_rel(fz[0], 90.4e3, 2e-3);
}

static void lift_unloads_and_never_pulls(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 62200, 25);
  double fz[TS_GEAR_COUNT];
  const double w = 62200 * TS_G0;
  ts_gear_loads(&m, 0.25 * w, fz);
  assert_rel(fz[0] + fz[1] + fz[2], 0.75 * w, 1e-12);
  ts_gear_loads(&m, 2.0 * w, fz);
  assert_near(fz[0] + fz[1] + fz[2], 0.0, 0.0);
}

static void contact_velocities(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 62200, 21);
  ts_state s = { 0, 0, 0, 0, 10.0, 0.2, 0.1 };
  double u, v;
  ts_gear_velocity(&m, TS_GEAR_NOSE, &s, &u, &v);   /* (Vx, Vy + lxN r) */
  assert_near(u, 10.0, 1e-12);
  assert_near(v, 0.2 + m.lxn * 0.1, 1e-12);
  ts_gear_velocity(&m, TS_GEAR_LEFT, &s, &u, &v);   /* (Vx + lyM r, Vy - lxM r) */
  assert_near(u, 10.0 + 3.795 * 0.1, 1e-12);
  assert_near(v, 0.2 - m.lxm * 0.1, 1e-12);
  ts_gear_velocity(&m, TS_GEAR_RIGHT, &s, &u, &v);  /* (Vx - lyM r, Vy - lxM r) */
  assert_near(u, 10.0 - 3.795 * 0.1, 1e-12);
}

static void slip_sign_and_nose_form(void **st)
{
  (void)st;
  double uw;
  /* wheel sliding to its left (v < 0): positive slip, force to the right */
  assert_true(ts_gear_slip(0.0, 10.0, -0.5, 1.0, &uw) > 0.0);
  /* nose: alpha = delta - atan2(v, u) for forward rolling (physics-notes 6, eq. 5) */
  const double d = 10 * TT_DEG;
  assert_near(ts_gear_slip(d, 10.0, 1.2, 1.0, &uw), d - atan2(1.2, 10.0), 1e-12);
  assert_near(uw, 10.0 * cos(d) + 1.2 * sin(d), 1e-12);
}

static void slip_stays_finite_at_rest(void **st)
{
  (void)st;
  double uw;
  const double a = ts_gear_slip(30 * TT_DEG, 0.0, 0.0, 1.0, &uw);
  assert_true(isfinite(a));
  assert_near(a, 0.0, 0.0);
  /* below the floor speed the slip becomes a lateral damper: alpha ~ -v / speed_min */
  assert_near(ts_gear_slip(0.0, 0.01, 0.02, 1.0, &uw), -atan(0.02), 1e-12);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(cg_sets_arms),
    cmocka_unit_test(static_loads_balance),
    cmocka_unit_test(lift_unloads_and_never_pulls),
    cmocka_unit_test(contact_velocities),
    cmocka_unit_test(slip_sign_and_nose_form),
    cmocka_unit_test(slip_stays_finite_at_rest),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
