#include "tt.h"

#include <math.h>
#include <string.h>

#include "tsv_charts.h"

static ts_trajectory tr;

static void ramp(void)
{
  tr = (ts_trajectory){ 0 };
  for (int i = 0; i <= 100; i++) {   /* vx 10 -> 20 m/s over 10 s, r = 0.1 rad/s */
    ts_sample s = { 0 };
    s.s.t = i * 0.1;
    s.s.vx = 10.0 + i * 0.1;
    s.s.r = 0.1;
    s.alpha[TS_GEAR_LEFT] = -2.0 * TT_DEG;
    ts_trajectory_push(&tr, &s);
  }
}

static void channels(void **st)
{
  (void)st;
  ts_sample s = { 0 };
  s.s.r = 0.1;
  s.s.vx = TSV_KT;
  s.alpha[TS_GEAR_LEFT] = 0.05;
  assert_near(tsv_channel_display(TS_F_r, &s, 0), 0.1 * 180 / TS_PI, 1e-12);        /* deg/s */
  assert_near(tsv_channel_display(TS_F_alpha_l, &s, 0), 0.05 * 180 / TS_PI, 1e-12);  /* deg */
  assert_near(tsv_channel_display(TS_F_vx, &s, 1), 1.0, 1e-12);                      /* 1 kt */
  assert_near(tsv_channel_display(TS_F_r, &s, 1), 0.1 * 180 / TS_PI, 1e-12);         /* not a speed */
  assert_string_equal(tsv_channel_unit(TS_F_vx, 1), "kt");
  assert_string_equal(tsv_channel_unit(TS_F_vx, 0), "m/s");
  assert_string_equal(tsv_channel_unit(TS_F_alpha_l, 1), "deg");
  s.brake[TS_GEAR_LEFT] = 98700.0;                                                   /* forces in kN */
  assert_near(tsv_channel_display(TS_F_brake_l, &s, 0), 98.7, 1e-12);
  assert_string_equal(tsv_channel_unit(TS_F_brake_l, 0), "kN");
}

/* a flat or nearly flat channel gets its minimum span, centred on the data (no +-6e-05 deg axes) */
static void axes_never_below_their_minimum_span(void **st)
{
  (void)st;
  ramp(); /* r is constant: 5.73 deg/s */
  const tsv_channel ch[2] = { TS_F_r, TS_F_vx };
  const ts_trajectory *one[1] = { &tr };
  tsv_charts c;
  tsv_charts_init(&c, ch, 2, one, 1, NULL, 0.0, 10.0, 0);
  const double r = 0.1 * 180 / TS_PI, span = tsv_channel_min_span(TS_F_r, 0);
  assert_near(span, 1.0, 0);
  assert_near(c.hi[0] - c.lo[0], 1.16 * span, 1e-9);  /* the span and 8 % on each side */
  assert_near(0.5 * (c.lo[0] + c.hi[0]), r, 1e-9);
  assert_near(c.hi[1] - c.lo[1], 1.16 * 10.0, 1e-9);  /* 10 m/s of data: wider than the minimum */
  /* a case that ends at 10 s on a 20 s axis: its line stops half way */
  const ts_trajectory *two[2] = { &tr, &tr };
  tsv_charts_init(&c, ch, 2, two, 2, NULL, 0.0, 20.0, 0);
  assert_int_equal(c.case_points[0], (TSV_CHART_POINTS - 1) / 2 + 1);
  ts_trajectory_free(&tr);
}

static void curves_fit_their_boxes(void **st)
{
  (void)st;
  ramp();
  const tsv_channel ch[2] = { TS_F_vx, TS_F_r };
  tsv_charts c;
  const ts_trajectory *trs[1] = { &tr };
  tsv_charts_init(&c, ch, 2, trs, 1, NULL, 0.0, 10.0, 0);
  assert_int_equal(c.n, 2);
  assert_true(c.lo[0] < 10.0 && c.hi[0] > 20.0);          /* the range holds the data */
  assert_near(c.pt[0][0][0], 10.0, 1e-12);
  assert_near(c.pt[0][0][TSV_CHART_POINTS - 1], 20.0, 1e-12);
  assert_true(c.lo[1] < c.pt[0][1][0] && c.hi[1] > c.pt[0][1][0]); /* a flat line gets a range */
  tsv_scene sc;
  tsv_scene_init(&sc);
  tsv_charts_draw(&sc, &c, &tr, 5.0, 900, 100, 1260, 600, 14);
  for (size_t i = 0; i < sc.screen.n; i++) {
    assert_true(sc.screen.v[i].x >= 900 - 3 && sc.screen.v[i].x <= 1260 + 3);
    assert_true(sc.screen.v[i].y >= 100 - 3 && sc.screen.v[i].y <= 600 + 3);
  }
  int found = 0;
  for (size_t i = 0; i < sc.ntexts; i++)
    found |= strcmp(sc.texts[i].s, "vx +15.00 m/s") == 0;   /* the current value at 5 s */
  assert_true(found);
  /* aviation units: the speed in knots, labelled */
  tsv_charts_init(&c, ch, 2, trs, 1, NULL, 0.0, 10.0, 1);
  assert_near(c.pt[0][0][0], 10.0 / 0.514444444444, 1e-9);
  tsv_scene_clear_frame(&sc);
  tsv_charts_draw(&sc, &c, &tr, 5.0, 900, 100, 1260, 600, 14);
  found = 0;
  for (size_t i = 0; i < sc.ntexts; i++)
    found |= strcmp(sc.texts[i].s, "vx +29.16 kt") == 0;   /* 15 m/s */
  assert_true(found);
  tsv_scene_free(&sc);
  ts_trajectory_free(&tr);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(channels),
    cmocka_unit_test(curves_fit_their_boxes),
    cmocka_unit_test(axes_never_below_their_minimum_span),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
