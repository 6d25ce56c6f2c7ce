/* Sweeps in-process: a case's file is a function of the case alone (threads or not), a case's
 * summary carries the model its override made, merge names the missing cases. */
#include "tt.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cJSON.h>

#include "ts_alloc.h"
#include "tsp_sweep.h"

static tsp_sweep sw;

static void open_plan(const char *out)
{
  char text[1024];
  snprintf(text, sizeof text,
           "[sweep]\nname = t\nbase = %s\nmetrics = model.mass_kg, model.cg_pct_mac, final.y_m\n"
           "[vary]\nscenario.duration = 20\naircraft.mass = 50000, 60000\naircraft.cg = 20:5:30\n",
           tt_source("scenarios/lane_change_heavy_fwd.ini"));
  const char *plan = tt_write("plan.ini", text);
  char err[1400];
  tsp_sweep_options o = { .out_dir = out };
  if (tsp_sweep_open(&sw, plan, &o, err, sizeof err) != 0)
    fail_msg("%s", err);
}

static char *slurp(const char *path)
{
  FILE *f = fopen(path, "rb");
  if (!f)
    return NULL;
  static char buf[1 << 17];
  const size_t n = fread(buf, 1, sizeof buf - 1, f);
  fclose(f);
  buf[n] = '\0';
  return strdup(buf);
}

static void case_carries_its_values(void **st)
{
  (void)st;
  open_plan(tt_tmpdir());
  assert_int_equal(sw.plan.ncases, 6);
  int failed = -1;
  char *a = tsp_sweep_case_json(&sw, 4, NULL, NULL, NULL, NULL, &failed);   /* mass 60000, cg 25 */
  assert_non_null(a);
  assert_int_equal(failed, 0);
  char *b = tsp_sweep_case_json(&sw, 4, NULL, NULL, NULL, NULL, &failed);
  assert_string_equal(a, b);
  cJSON *j = cJSON_Parse(a);
  assert_near(cJSON_GetObjectItem(cJSON_GetObjectItem(j, "model"), "mass_kg")->valuedouble, 60000, 0);
  assert_near(cJSON_GetObjectItem(cJSON_GetObjectItem(j, "model"), "cg_pct_mac")->valuedouble, 25, 1e-12);
  assert_near(cJSON_GetObjectItem(j, "duration_s")->valuedouble, 20, 0);
  cJSON *sv = cJSON_GetObjectItem(cJSON_GetObjectItem(j, "sweep"), "values");
  assert_string_equal(cJSON_GetObjectItem(sv, "aircraft.mass_kg")->valuestring, "60000");
  assert_string_equal(cJSON_GetObjectItem(sv, "aircraft.cg_pct_mac")->valuestring, "25");
  cJSON_Delete(j);
  ts_free(a);
  ts_free(b);
  tsp_sweep_close(&sw);
}

static void threads_give_the_same_files(void **st)
{
  (void)st;
  char d1[600], d3[600], err[1400];
  snprintf(d1, sizeof d1, "%s/j1", tt_tmpdir());
  snprintf(d3, sizeof d3, "%s/j3", tt_tmpdir());
  tsp_sweep_counts c;
  open_plan(d1);
  tsp_sweep_options o1 = { .out_dir = d1, .jobs = 1 };
  assert_int_equal(tsp_sweep_prepare(&sw, &o1, err, sizeof err), 0);
  assert_int_equal(tsp_sweep_run(&sw, 0, 5, &o1, &c, err, sizeof err), 0);
  assert_int_equal(c.ran, 6);
  tsp_sweep_close(&sw);
  open_plan(d3);
  tsp_sweep_options o3 = { .out_dir = d3, .jobs = 3 };
  assert_int_equal(tsp_sweep_prepare(&sw, &o3, err, sizeof err), 0);
  assert_int_equal(tsp_sweep_run(&sw, 0, 5, &o3, &c, err, sizeof err), 0);
  assert_int_equal(c.ran, 6);
  /* again: every case skipped */
  assert_int_equal(tsp_sweep_run(&sw, 0, 5, &o3, &c, err, sizeof err), 0);
  assert_int_equal(c.skipped, 6);
  tsp_sweep_close(&sw);
  for (int k = 0; k < 6; k++) {
    char p1[700], p3[700];
    snprintf(p1, sizeof p1, "%s/t/cases/%d/summary.json", d1, k);
    snprintf(p3, sizeof p3, "%s/t/cases/%d/summary.json", d3, k);
    char *a = slurp(p1), *b = slurp(p3);
    assert_non_null(a);
    assert_non_null(b);
    assert_string_equal(a, b);
    free(a);
    free(b);
  }
  /* merge: every row; then two cases gone */
  char dir[700], csvp[800];
  snprintf(dir, sizeof dir, "%s/t", d3);
  long rows = 0;
  assert_int_equal(tsp_sweep_merge(dir, &rows, err, sizeof err), 0);
  assert_int_equal(rows, 6);
  snprintf(csvp, sizeof csvp, "%s/results.csv", dir);
  char *csv = slurp(csvp);
  assert_non_null(strstr(csv, "case,scenario.duration_s,aircraft.mass_kg,aircraft.cg_pct_mac,model.mass_kg,model.cg_pct_mac,final.y_m,error\n"));
  assert_non_null(strstr(csv, "\n5,20,60000,30,60000,30,"));
  free(csv);
  snprintf(csvp, sizeof csvp, "%s/cases/1/summary.json", dir);
  unlink(csvp);
  snprintf(csvp, sizeof csvp, "%s/cases/4/summary.json", dir);
  unlink(csvp);
  assert_int_equal(tsp_sweep_merge(dir, &rows, err, sizeof err), 1);
  assert_int_equal(rows, 4);
  assert_non_null(strstr(err, "2 of 6 cases missing: 1, 4"));
}

/* the default metrics are keys a case can have; a plan's misspelt one is refused at its line */
static void metrics_are_checked(void **st)
{
  (void)st;
  open_plan(tt_tmpdir());
  char why[1400];
  for (int i = 0; tsc_plan_default_metrics[i]; i++)
    if (tsp_sweep_check_metric(&sw, tsc_plan_default_metrics[i], why, sizeof why) != 0)
      fail_msg("default metric %s refused: %s", tsc_plan_default_metrics[i], why);
  assert_int_equal(tsp_sweep_check_metric(&sw, "sweep.values.aircraft.cg_pct_mac", why, sizeof why), 0);
  assert_int_equal(tsp_sweep_check_metric(&sw, "sweep.case", why, sizeof why), 0);
  assert_int_equal(tsp_sweep_check_metric(&sw, "sweep.values.aircraft.cg", why, sizeof why), -1);
  assert_non_null(strstr(why, "sweep.values.aircraft.mass_kg, sweep.values.aircraft.cg_pct_mac"));
  tsp_sweep_close(&sw);
  char text[1024];
  snprintf(text, sizeof text, "[sweep]\nname = t\nbase = %s\nmetrics = final.y_m,\n  final.nope\n[vary]\naircraft.cg = 20, 30\n",
           tt_source("scenarios/lane_change_heavy_fwd.ini"));
  const char *plan = tt_write("nope.ini", text);
  tsp_sweep_options o = { .out_dir = tt_tmpdir() };
  assert_int_equal(tsp_sweep_open(&sw, plan, &o, why, sizeof why), -1);
  assert_non_null(strstr(why, "nope.ini:4: [sweep] metrics: unknown metric final.nope: summary.json has no final.nope"));
  tsp_sweep_close(&sw);
}

int main(void)
{
  const struct CMUnitTest tests[] = { cmocka_unit_test(case_carries_its_values),
                                      cmocka_unit_test(threads_give_the_same_files),
                                      cmocka_unit_test(metrics_are_checked) };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
