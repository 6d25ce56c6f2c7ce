#include "tt.h"

#include <string.h>

#include "tsc_outline.h"

static void a319_outline(void **st)
{
  (void)st;
  ts_outline o;
  tsc_error err;
  if (tsc_outline_load(tt_source("assets/aircraft/a319_outline.ini"), &o, &err) != 0)
    fail_msg("%s", err.msg);
  assert_int_equal(o.nparts, 8);     /* fuselage, 2 wings, 2 tailplanes, 2 engines, fin */
  assert_near(o.lemac_from_nose, 14.71, 0);
  /* mirrored parts are reflections */
  assert_string_equal(o.part[2].name, "wing_left");
  assert_near(o.part[2].y[0], -o.part[1].y[o.part[1].n - 1], 0);
}

static void rejects_bad_parts(void **st)
{
  (void)st;
  ts_outline o;
  tsc_error err;
  const char *concave = tt_write("c.ini", "[outline]\nlemac_from_nose = 1\n[p]\nshade = wing\npoints = 0:0, 2:0, 1:1, 2:2, 0:2\n");
  assert_int_equal(tsc_outline_load(concave, &o, &err), -1);
  assert_non_null(strstr(err.msg, "c.ini:5: [p] points = "));
  assert_non_null(strstr(err.msg, "not convex"));
  const char *few = tt_write("f.ini", "[outline]\nlemac_from_nose = 1\n[p]\nshade = wing\npoints = 0:0, 2:0\n");
  assert_int_equal(tsc_outline_load(few, &o, &err), -1);
  assert_non_null(strstr(err.msg, "at least 3 points"));
  const char *shade = tt_write("s.ini", "[outline]\nlemac_from_nose = 1\n[p]\nshade = gold\npoints = 0:0, 2:0, 1:1\n");
  assert_int_equal(tsc_outline_load(shade, &o, &err), -1);
  assert_non_null(strstr(err.msg, "unknown shade"));
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(a319_outline),
    cmocka_unit_test(rejects_bad_parts),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
