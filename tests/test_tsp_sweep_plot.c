/* A sweep's results as a figure: the statistics at each point against their definitions, the
 * results file read as RFC 4180 CSV, and the errors a user meets. */
#include "tt.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tso_png.h"
#include "tsp_sweep_plot.h"

static void percentiles_and_groups(void **st)
{
  (void)st;
  /* x = 2: z = 1..11 (shuffled); x = 1: z = 4, 8 */
  const double x[13] = { 2, 2, 1, 2, 2, 2, 2, 2, 2, 2, 1, 2, 2 };
  const double z[13] = { 5, 1, 8, 11, 2, 9, 3, 10, 4, 7, 4, 6, 8 };
  tsp_sweep_point p[4];
  assert_int_equal(tsp_sweep_points(x, NULL, z, 13, 0, p, 4), 2);
  assert_true(p[0].x == 1 && p[0].n == 2 && p[1].x == 2 && p[1].n == 11);
  /* type 7 on 1..11: h = 10 p, so the 10th percentile is the 2nd value, the median the 6th */
  assert_true(p[1].min == 1 && p[1].max == 11 && p[1].median == 6 && p[1].p10 == 2 && p[1].p90 == 10);
  assert_true(p[1].mean == 6);
  /* two values: the median halfway, the 10th percentile a tenth of the way */
  assert_true(p[0].median == 6);
  assert_near(p[0].p10, 4.4, 1e-12);
  assert_true(isnan(p[0].lo95)); /* not a flag */
}

static void flags_get_wilson_intervals(void **st)
{
  (void)st;
  double x[40], z[40];
  for (int i = 0; i < 40; i++) {
    x[i] = i < 20 ? 0 : 1;
    z[i] = i < 20 ? 0 : (i % 2); /* 0 of 20, then 10 of 20 */
  }
  tsp_sweep_point p[2];
  assert_int_equal(tsp_sweep_points(x, NULL, z, 40, 1, p, 2), 2);
  /* Wilson (1927) at 95 %: 0/20 gives [0, 0.1611], 10/20 gives [0.2993, 0.7007] */
  assert_true(p[0].mean == 0 && p[0].lo95 == 0);
  assert_near(p[0].hi95, 0.1611, 1e-4);
  assert_true(p[1].mean == 0.5);
  assert_near(p[1].lo95, 0.2993, 1e-4);
  assert_near(p[1].hi95, 0.7007, 1e-4);
}

static void figures_and_errors(void **st)
{
  (void)st;
  const char *csv = tt_write("results.csv",
                              "case,environment.wind_speed_mps,aircraft.cg_pct,peaks.abs_r_degps,flag,error\n"
                              "0,0,21,1.5,0,\n1,0,36,2.5,1,\n2,10,21,3.5,0,\n"
                              "4,10,36,,1,\"integration failed, at \"\"t = 3 s\"\"\"\n3,10,36,4.5,1,\n");
  char path[4600], err[4600];
  tsp_sweep_plot_counts out;
  tsp_sweep_plot_options o = { .results = csv, .x = "environment.wind_speed", .y = "aircraft.cg",
                               .metric = "peaks.abs_r_degps", .width = 320, .height = 200 };
  assert_int_equal(tsp_sweep_plot(&o, path, sizeof path, &out, err, sizeof err), 0);
  /* the failed case left out, its quoted error holding a comma and quotes; the row after it read */
  assert_int_equal(out.left_out, 1);
  assert_int_equal(out.plotted, 4);
  assert_non_null(strstr(path, "/peaks.abs_r_degps_by_environment.wind_speed_and_aircraft.cg.png"));
  int w, h;
  uint8_t *rgba = NULL;
  assert_int_equal(tso_png_read(path, &rgba, &w, &h, err, sizeof err), 0);
  assert_true(w == 320 && h == 200);
  free(rgba);
  o.y = NULL;
  o.metric = "flag";
  assert_int_equal(tsp_sweep_plot(&o, path, sizeof path, &out, err, sizeof err), 0);
  assert_non_null(strstr(path, "/flag_by_environment.wind_speed.png"));

  o.x = "wind";
  assert_int_equal(tsp_sweep_plot(&o, path, sizeof path, &out, err, sizeof err), -2);
  assert_non_null(strstr(err, "--x wind: no such column in "));
  assert_non_null(strstr(err, "its columns: environment.wind_speed_mps, aircraft.cg_pct, peaks.abs_r_degps, flag"));
  o.x = "environment.wind_speed";
  o.results = tt_write("bad.csv", "case,a_m,b,error\n0,1,2,\n1,2,x,\n");
  o.x = "a";
  o.metric = "b";
  assert_int_equal(tsp_sweep_plot(&o, path, sizeof path, &out, err, sizeof err), -2);
  assert_non_null(strstr(err, "bad.csv:3: b = 'x' is not a number"));
  /* an axis of texts (a runway condition) is an axis of categories, in the cases' order */
  o.results = tt_write("rwy.csv", "case,environment.runway_condition,environment.wind_speed_mps,m,error\n"
                                   "0,wet,0,1,\n1,dry,0,2,\n2,wet,5,3,\n3,dry,5,4,\n");
  o.x = "environment.wind_speed";
  o.y = "environment.runway_condition";
  o.metric = "m";
  assert_int_equal(tsp_sweep_plot(&o, path, sizeof path, &out, err, sizeof err), 0);
  assert_int_equal(out.plotted, 4);
  o.x = "environment.runway_condition";
  o.y = NULL; /* text along x alone: a heat map of one row */
  assert_int_equal(tsp_sweep_plot(&o, path, sizeof path, &out, err, sizeof err), 0);
  assert_non_null(strstr(path, "/m_by_environment.runway_condition.png"));
  o.x = "a";
  o.metric = "b";
  o.results = tt_write("ragged.csv", "case,a,b,error\n0,1,2,\n1,2\n");
  assert_int_equal(tsp_sweep_plot(&o, path, sizeof path, &out, err, sizeof err), -2);
  assert_non_null(strstr(err, "ragged.csv:3: 2 fields; the header has 4"));
  o.results = tt_write("empty_metric.csv", "case,a,b,error\n0,1,,\n1,2,,\n");
  assert_int_equal(tsp_sweep_plot(&o, path, sizeof path, &out, err, sizeof err), -2);
  assert_non_null(strstr(err, "no case with a value of b"));
  o.results = "/nonexistent/results.csv";
  assert_int_equal(tsp_sweep_plot(&o, path, sizeof path, &out, err, sizeof err), -2);
  assert_non_null(strstr(err, "/nonexistent/results.csv: cannot open: No such file or directory"));
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(percentiles_and_groups),
    cmocka_unit_test(flags_get_wilson_intervals),
    cmocka_unit_test(figures_and_errors),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
