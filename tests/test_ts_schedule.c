#include "tt.h"

#include "ts_schedule.h"

static ts_schedule ramp(void)
{
  ts_schedule s = { 0 };
  s.n = 3;
  s.t[0] = 1; s.v[0] = 0;
  s.t[1] = 3; s.v[1] = 10;
  s.t[2] = 4; s.v[2] = -10;
  return s;
}

static void interpolates_and_holds(void **st)
{
  (void)st;
  ts_schedule s = ramp();
  assert_near(ts_schedule_eval(&s, 0.0), 0.0, 0.0);    /* held before the first point */
  assert_near(ts_schedule_eval(&s, 2.0), 5.0, 1e-12);
  assert_near(ts_schedule_eval(&s, 3.0), 10.0, 0.0);
  assert_near(ts_schedule_eval(&s, 3.5), 0.0, 1e-12);
  assert_near(ts_schedule_eval(&s, 99.0), -10.0, 0.0); /* held after the last */
  assert_near(ts_schedule_max_abs(&s), 10.0, 0.0);
}

static void constant(void **st)
{
  (void)st;
  ts_schedule s;
  ts_schedule_constant(&s, 0.3);
  assert_near(ts_schedule_eval(&s, -1), 0.3, 0.0);
  assert_near(ts_schedule_eval(&s, 1e6), 0.3, 0.0);
}

static void next_breakpoint(void **st)
{
  (void)st;
  ts_schedule s = ramp();
  assert_near(ts_schedule_next_break(&s, 0.0, 10.0), 1.0, 0.0);
  assert_near(ts_schedule_next_break(&s, 1.0, 10.0), 3.0, 0.0);
  assert_near(ts_schedule_next_break(&s, 3.5, 3.8), 3.8, 0.0);
  assert_near(ts_schedule_next_break(&s, 4.0, 10.0), 10.0, 0.0);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(interpolates_and_holds),
    cmocka_unit_test(constant),
    cmocka_unit_test(next_breakpoint),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
