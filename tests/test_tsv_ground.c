#include "tt.h"

#include <math.h>
#include <stdlib.h>

#include "tsv_ground.h"

static void runway_is_placed_and_numbered(void **st)
{
  (void)st;
  ts_state start = { 0, 500.0, -20.0, 0.0, 0, 0, 0 };
  tsv_runway rw;
  tsv_runway_place(&rw, &start, 0.0, 100.0, 3000.0);
  assert_int_equal(rw.number, 36);
  assert_near(rw.n0, 400.0, 1e-12);
  assert_near(rw.e0, -20.0, 1e-12);
  double n, e;
  tsv_runway_point(&rw, 100.0, 22.5, &n, &e);     /* the start, at the right edge */
  assert_near(n, 500.0, 1e-9);
  assert_near(e, 2.5, 1e-9);
  tsv_runway_place(&rw, &start, 92 * TT_DEG, 0.0, 3000.0);
  assert_int_equal(rw.number, 9);
  tsv_runway_place(&rw, &start, 264 * TT_DEG, 0.0, 3000.0);
  assert_int_equal(rw.number, 26);
}

static void markings_stay_on_the_runway(void **st)
{
  (void)st;
  ts_state start = { 0 };
  tsv_runway rw;
  tsv_runway_place(&rw, &start, 30 * TT_DEG, 50.0, 2000.0);
  tsv_layer l = { 0 };
  l.unit_per_px = 0.1;
  tsv_ground_build(&l, &rw, 0, 10.0, 1, -1, 1, -1); /* an empty box: no grid lines */
  assert_true(l.n > 100);
  const double c = cos(rw.bearing), s = sin(rw.bearing);
  for (size_t i = 0; i < l.n; i++) {
    const double dn = l.v[i].y - rw.n0, de = l.v[i].x - rw.e0;
    const double along = dn * c + de * s, right = -dn * s + de * c;
    /* 45 m wide and 2000 m long, give or take the 1 px rims (0.2 m) */
    assert_true(fabs(right) <= 22.5 + 0.2 + 1e-6);
    assert_true(along >= -0.2 - 1e-6 && along <= 2000.2 + 1e-6);
  }
  free(l.v);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(runway_is_placed_and_numbered),
    cmocka_unit_test(markings_stay_on_the_runway),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
