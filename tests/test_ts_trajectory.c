#include "tt.h"

#include "ts_trajectory.h"

static void interpolates_between_samples(void **st)
{
  (void)st;
  ts_trajectory tr = { 0 };
  for (int i = 0; i < 3000; i++) {  /* grows past its first allocation */
    ts_sample s = { 0 };
    s.s.t = i * 0.02;
    s.s.x = 2.0 * i;
    s.s.psi = 0.01 * i;
    s.alpha[1] = -0.001 * i;
    s.at_rest = i >= 2000;
    assert_int_equal(ts_trajectory_push(&tr, &s), 0);
  }
  ts_sample out;
  ts_trajectory_at(&tr, 0.03, &out);     /* halfway between samples 1 and 2 */
  assert_near(out.s.t, 0.03, 1e-15);
  assert_near(out.s.x, 3.0, 1e-12);
  assert_near(out.s.psi, 0.015, 1e-12);
  assert_near(out.alpha[1], -0.0015, 1e-12);
  ts_trajectory_at(&tr, -5, &out);       /* clamped */
  assert_near(out.s.x, 0.0, 0);
  ts_trajectory_at(&tr, 1e9, &out);
  assert_near(out.s.x, 5998.0, 0);
  assert_true(out.at_rest);
  assert_int_equal(ts_trajectory_index(&tr, 0.05), 2);
  double x0, x1, y0, y1;
  ts_trajectory_bounds(&tr, &x0, &x1, &y0, &y1);
  assert_near(x0, 0, 0);
  assert_near(x1, 5998, 0);
  ts_trajectory_free(&tr);
}

static void simulate_fills_every_sample(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 60000, 25);
  tt_throttle(&m, 0.2);
  m.duration = 3.0;
  m.sample_rate = 20;
  ts_trajectory tr = { 0 };
  assert_int_equal(ts_trajectory_simulate(&m, &tr), 0);
  assert_int_equal(tr.n, 61);
  assert_near(tr.s[60].s.t, 3.0, 1e-12);
  assert_true(tr.s[60].s.vx > 0.0);
  ts_trajectory_free(&tr);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(interpolates_between_samples),
    cmocka_unit_test(simulate_fills_every_sample),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
