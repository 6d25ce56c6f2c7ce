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
  /* the sim's X axis along a true 183 deg ([location] heading): a runway along X is runway 18 */
  tsv_runway_number(&rw, 0.0 + 183 * TT_DEG);
  assert_int_equal(rw.number, 18);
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

static int count_kind(const tsv_mark *m, int n, int kind, double *first)
{
  int k = 0;
  *first = 1e300;
  for (int i = 0; i < n; i++)
    if (m[i].kind == kind) {
      k++;
      *first = fmin(*first, m[i].a0);
    }
  return k;
}

/* Annex 14 5.2: threshold stripes by width, aiming point (Table 5-2) and touchdown-zone pairs
 * (Table 5-3) by length; nothing of one end past the middle, so the two ends never overlap */
static void markings_follow_annex_14(void **st)
{
  (void)st;
  static const struct { double len, aim, aim_len, aim_w, inner; int tdz_bars; } cases[] = {
    { 500, 150, 30, 4, 3, 0 },     /* 1 pair at 150 m, coincident with the aiming point: left out */
    { 1000, 250, 45, 6, 4.5, 3 },  /* 2 pairs: 150 m (3 bars) and 300 m (within 50 m of the aiming point) */
    { 1800, 300, 45, 6, 9, 3 + 2 + 2 + 2 - 2 }, /* 4 pairs; 300 m is the aiming point's */
    { 3000, 400, 60, 10, 9, 3 + 2 + 2 + 1 + 1 }, /* 6 pairs, 450 m left out */
  };
  for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
    tsv_mark m[64];
    const int n = tsv_runway_marks(45.0, cases[c].len, m, 64);
    double first;
    assert_int_equal(count_kind(m, n, 0, &first), 12);  /* 45 m wide: 12 stripes from 6 m */
    assert_near(first, 6.0, 0);
    assert_int_equal(count_kind(m, n, 1, &first), 2);
    assert_near(first, cases[c].aim, 0);
    if (count_kind(m, n, 2, &first) != 2 * cases[c].tdz_bars)
      fail_msg("%g m: %d touchdown-zone bars, want %d", cases[c].len, count_kind(m, n, 2, &first),
               2 * cases[c].tdz_bars);
    for (int i = 0; i < n; i++) {
      assert_true(m[i].a1 <= 0.5 * cases[c].len);
      if (m[i].kind == 1) {
        assert_near(m[i].a1 - m[i].a0, cases[c].aim_len, 1e-12);
        assert_near(m[i].r1 - m[i].r0, cases[c].aim_w, 1e-12);
        assert_near(fmin(fabs(m[i].r0), fabs(m[i].r1)), cases[c].inner, 1e-12);
      }
      assert_true(fabs(m[i].r0) <= 22.5 && fabs(m[i].r1) <= 22.5);
    }
  }
  tsv_mark m[64];
  assert_int_equal(count_kind(m, tsv_runway_marks(30.0, 3000, m, 64), 0, &(double){ 0 }), 8);
  assert_int_equal(count_kind(m, tsv_runway_marks(18.0, 3000, m, 64), 0, &(double){ 0 }), 4);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(runway_is_placed_and_numbered),
    cmocka_unit_test(markings_stay_on_the_runway),
    cmocka_unit_test(markings_follow_annex_14),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
