#include "tt.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "ts_sim.h"
#include "tso_summary.h"

static double num(const cJSON *o, const char *path)
{
  char buf[128];
  strcpy(buf, path);
  const cJSON *c = o;
  for (char *k = strtok(buf, "."); k; k = strtok(NULL, "."))
    c = cJSON_GetObjectItemCaseSensitive(c, k);
  if (!cJSON_IsNumber(c))
    fail_msg("%s is not a number", path);
  return c->valuedouble;
}

static void summary_reports_peaks_and_resolved_model(void **st)
{
  (void)st;
  /* the paper's light, forward-CG lane change: 49 920 kg, CG 21 %, 14.6 % thrust, 30 s */
  ts_model m;
  tt_a319(&m, 49920, 21);
  tt_throttle(&m, 0.146);
  m.duration = 30;
  m.initial.vx = 10;
  m.ctl.steering = (ts_schedule){ 3, { 0, 2, 4 }, { 0, 0, 10 * TT_DEG } }; /* a turn, so that r has a peak */
  ts_sim sim;
  ts_sim_init(&sim, &m);
  ts_stats stats;
  ts_stats_init(&stats);
  ts_sample smp;
  double peak_r = 0;
  while (ts_sim_next(&sim, &smp) == TS_SIM_SAMPLE) {
    ts_stats_add(&stats, &smp);
    peak_r = fmax(peak_r, fabs(smp.s.r));
  }
  ts_sim_free(&sim);
  const tso_summary_meta meta = { "lane_change_light_fwd", "", "a319", "Airbus A319-100", "CFM56-5B5/P" };
  char *txt = tso_summary_json(&meta, &m, &stats);
  cJSON *j = cJSON_Parse(txt);
  assert_non_null(j);
  assert_string_equal(cJSON_GetObjectItem(j, "scenario")->valuestring, "lane_change_light_fwd");
  assert_near(num(j, "samples"), 1501, 0);
  assert_true(peak_r > 0.1);
  assert_near(num(j, "peaks.abs_yaw_rate_degps"), peak_r * 180 / TS_PI, 1e-9);
  assert_string_equal(cJSON_GetObjectItem(cJSON_GetObjectItem(j, "aircraft"), "engine")->valuestring, "CFM56-5B5/P");
  assert_near(num(j, "model.mass_kg"), 49920, 0);
  assert_near(num(j, "model.cg_pct_mac"), 21, 1e-12);
  assert_near(num(j, "model.lxm_m"), 2.52 - 0.21 * 4.1935, 1e-12);
  assert_near(num(j, "model.lym_m"), 3.795, 0);
  assert_rel(num(j, "model.izz_kgm2"), 2.99e6, 3e-3);
  /* physics-notes 1.1: 49.92 t at 21 % gives C_N 3.23e5 (gear), C_M 2.23e6 (both mains) */
  assert_rel(num(j, "model.cornering_stiffness_Nprad.nose"), 3.23e5, 5e-3);
  assert_rel(2 * num(j, "model.cornering_stiffness_Nprad.left"), 2.23e6, 5e-3);
  assert_near(num(j, "model.max_thrust_per_engine_N"), 97890, 0);
  assert_near(num(j, "final.t_s"), 30, 1e-12);
  assert_true(cJSON_IsNull(cJSON_GetObjectItem(j, "stopped_at_s")));
  cJSON_Delete(j);
  free(txt);
}

int main(void)
{
  const struct CMUnitTest tests[] = { cmocka_unit_test(summary_reports_peaks_and_resolved_model) };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
