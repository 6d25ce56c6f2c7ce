#include "tt.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ts_sim.h"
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
  /* lengths follow --units too: the lateral deviation in feet */
  s.lateral_dev = 3.048;
  assert_near(tsv_channel_display(TS_F_lateral_dev, &s, 1), 10.0, 1e-9);
  assert_near(tsv_channel_display(TS_F_lateral_dev, &s, 0), 3.048, 1e-12);
  assert_string_equal(tsv_channel_unit(TS_F_lateral_dev, 1), "ft");
  assert_string_equal(tsv_channel_unit(TS_F_lateral_dev, 0), "m");
  assert_near(tsv_channel_min_span(TS_F_lateral_dev, 0), 1.0, 0);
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

/* Stacked charts share one time axis: their tick labels (right-aligned at the plot's left edge)
 * stand at one x whatever their widths ("15" against "-2.5"), so the "now" cursors line up (they
 * stood 2-5 px apart) */
static void stacked_charts_share_one_time_axis(void **st)
{
  (void)st;
  ramp();
  const tsv_channel ch[3] = { TS_F_vx, TS_F_r, TS_F_alpha_l };
  tsv_charts c;
  const ts_trajectory *trs[1] = { &tr };
  tsv_charts_init(&c, ch, 3, trs, 1, NULL, 0.0, 10.0, 0);
  tsv_scene sc;
  tsv_scene_init(&sc);
  tsv_charts_draw(&sc, &c, &tr, 5.0, 900, 100, 1260, 600, 14);
  double x = NAN, wmin = INFINITY, wmax = 0;
  int labels = 0;
  for (size_t i = 0; i < sc.ntexts; i++) {
    if (sc.texts[i].align != TSV_RIGHT)
      continue;
    if (labels++ == 0)
      x = sc.texts[i].x;
    assert_near(sc.texts[i].x, x, 1e-9);
    const double w = tsv_text_width_of(sc.texts[i].s, sc.texts[i].size);
    wmin = fmin(wmin, w);
    wmax = fmax(wmax, w);
  }
  assert_true(labels >= 6);
  assert_true(wmax > wmin + 1.0); /* labels of different widths, or the test would prove nothing */
  tsv_scene_free(&sc);
  ts_trajectory_free(&tr);
}

/* the ticks of any range: two at least, 1-2-5 steps, inside the range, evenly spaced */
static void every_axis_gets_two_ticks(void **st)
{
  (void)st;
  double ticks[TSV_CHART_TICKS], step;
  /* the slip angle of the 90 deg fillet, padded: the 3.5th of its span rounds up to 5, and only the
   * 0 was a multiple of 5 inside it */
  assert_int_equal(tsv_chart_ticks(-2.6, 4.5, &step, ticks), 4);
  assert_near(step, 2.0, 0);
  assert_near(ticks[0], -2.0, 1e-12);
  assert_near(ticks[3], 4.0, 1e-12);
  for (int e = -3; e <= 4; e++)
    for (int i = 0; i < 400; i++) {
      const double span = pow(10.0, e) * (1.0 + 9.0 * (i % 40) / 40.0), lo = span * (-1.2 + 0.06 * (i / 40) - 0.013 * i);
      const double hi = lo + span;
      const int n = tsv_chart_ticks(lo, hi, &step, ticks);
      if (n < 2 || n > 6)
        fail_msg("%g .. %g: %d ticks", lo, hi, n);
      const double m = step / pow(10.0, floor(log10(step) + 1e-9));
      assert_true(fabs(m - 1) < 1e-9 || fabs(m - 2) < 1e-9 || fabs(m - 5) < 1e-9);
      for (int k = 0; k < n; k++) {
        assert_true(ticks[k] >= lo - 1e-9 * span && ticks[k] <= hi + 1e-9 * span);
        assert_near(ticks[k] / step, round(ticks[k] / step), 1e-6);
        if (k > 0)
          assert_near(ticks[k] - ticks[k - 1], step, 1e-9 * span);
      }
    }
}

/* each chart of real runs' slip angles (the 90 deg fillet, the lane changes) and the other channels
 * drawn with two labelled ticks at least */
static void slip_charts_show_two_labelled_ticks(void **st)
{
  (void)st;
  static const char *const runs[3] = { "scenarios/taxiway_90_fillet.ini", "scenarios/lane_change_heavy_fwd.ini",
                                        "scenarios/lane_change_light_rwd.ini" };
  const tsv_channel ch[7] = { TS_F_alpha_n, TS_F_alpha_l, TS_F_alpha_r, TS_F_delta, TS_F_r, TS_F_vx, TS_F_vy };
  for (int k = 0; k < 3; k++) {
    ts_model m;
    tt_scenario_model(runs[k], &m);
    ts_sim sim;
    assert_int_equal(ts_sim_init(&sim, &m), 0);
    ts_trajectory run = { 0 };
    ts_sample s;
    while (ts_sim_next(&sim, &s) == TS_SIM_SAMPLE)
      ts_trajectory_push(&run, &s);
    ts_sim_free(&sim);
    const ts_trajectory *one[1] = { &run };
    for (int i = 0; i < 7; i++) {
      tsv_charts c;
      tsv_charts_init(&c, &ch[i], 1, one, 1, NULL, run.s[0].s.t, run.s[run.n - 1].s.t, 0);
      tsv_scene sc;
      tsv_scene_init(&sc);
      tsv_charts_draw(&sc, &c, &run, run.s[run.n / 2].s.t, 900, 100, 1260, 250, 14);
      int labels = 0;
      for (size_t j = 0; j < sc.ntexts; j++) {
        double v;
        labels += sc.texts[j].align == TSV_RIGHT && sscanf(sc.texts[j].s, "%lf", &v) == 1;
      }
      char name[32];
      ts_field_chart_name(ch[i], name, sizeof name);
      if (labels < 2)
        fail_msg("%s: the %s chart (%.2f .. %.2f) has %d tick labels", runs[k], name, c.lo[0], c.hi[0], labels);
      tsv_scene_free(&sc);
    }
    ts_trajectory_free(&run);
  }
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(channels),
    cmocka_unit_test(curves_fit_their_boxes),
    cmocka_unit_test(stacked_charts_share_one_time_axis),
    cmocka_unit_test(axes_never_below_their_minimum_span),
    cmocka_unit_test(every_axis_gets_two_ticks),
    cmocka_unit_test(slip_charts_show_two_labelled_ticks),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
