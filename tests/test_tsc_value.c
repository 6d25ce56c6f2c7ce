#include "tt.h"

#include <stdio.h>
#include <string.h>

#include "tsc_value.h"

static void numbers(void **st)
{
  (void)st;
  double v;
  char why[160];
  assert_int_equal(tsc_parse_number("62400", &v, why, sizeof why), 0);
  assert_near(v, 62400, 0);
  assert_int_equal(tsc_parse_number(" -1.5e-3 ", &v, why, sizeof why), 0);
  assert_near(v, -1.5e-3, 0);
  const char *bad[] = { "", "abc", "12kg", "nan", "inf", "-inf", "0x10", "1e999", "1,5", "1.2.3" };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    assert_int_equal(tsc_parse_number(bad[i], &v, why, sizeof why), -1);
    assert_true(strlen(why) > 0);
  }
  tsc_parse_number("1e999", &v, why, sizeof why);
  assert_non_null(strstr(why, "out of the range"));
}

static void schedules(void **st)
{
  (void)st;
  ts_schedule s;
  char why[320];
  assert_int_equal(tsc_parse_schedule("0:0, 2:0, 4:10, 9.5:-10", &s, why, sizeof why), 0);
  assert_int_equal(s.n, 4);
  assert_near(s.t[3], 9.5, 0);
  assert_near(s.v[3], -10, 0);
  assert_int_equal(tsc_parse_schedule("18.2", &s, why, sizeof why), 0);
  assert_int_equal(s.n, 1);
  assert_near(s.v[0], 18.2, 0);
}

static void bad_schedules(void **st)
{
  (void)st;
  ts_schedule s;
  char why[320];
  assert_int_equal(tsc_parse_schedule("0:0, 2:1, 2:3", &s, why, sizeof why), -1);
  assert_non_null(strstr(why, "point 3"));
  assert_non_null(strstr(why, "strictly increase"));
  assert_int_equal(tsc_parse_schedule("0:0, 3:1, 1:3", &s, why, sizeof why), -1);
  assert_non_null(strstr(why, "does not increase"));
  assert_int_equal(tsc_parse_schedule("0:0, 2", &s, why, sizeof why), -1);
  assert_non_null(strstr(why, "'time:value'"));
  assert_int_equal(tsc_parse_schedule("0:0, 2:x", &s, why, sizeof why), -1);
  assert_non_null(strstr(why, "point 2"));
  assert_int_equal(tsc_parse_schedule("-1:0", &s, why, sizeof why), -1);
  assert_non_null(strstr(why, "negative"));
  assert_int_equal(tsc_parse_schedule("0:0,, 1:1", &s, why, sizeof why), -1);
}

static void schedule_capacity(void **st)
{
  (void)st;
  static char text[TS_SCHEDULE_MAX_POINTS * 16];
  ts_schedule s;
  char why[320];
  size_t n = 0;
  for (int i = 0; i <= TS_SCHEDULE_MAX_POINTS; i++)
    n += (size_t)snprintf(text + n, sizeof text - n, "%s%d:1", i ? "," : "", i);
  assert_int_equal(tsc_parse_schedule(text, &s, why, sizeof why), -1);
  assert_non_null(strstr(why, "at most"));
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(numbers),
    cmocka_unit_test(schedules),
    cmocka_unit_test(bad_schedules),
    cmocka_unit_test(schedule_capacity),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
