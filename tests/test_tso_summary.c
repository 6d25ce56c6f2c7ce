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

/* Every object's keys are distinct: a JSON reader keeps one of two equal keys, which one it likes
 * (found: model.cd written twice). */
static void no_duplicate_keys(const cJSON *o, const char *where)
{
  for (const cJSON *a = o ? o->child : NULL; a; a = a->next) {
    if (cJSON_IsObject(o) && a->string)
      for (const cJSON *b = a->next; b; b = b->next)
        if (b->string && strcmp(a->string, b->string) == 0)
          fail_msg("%s.%s appears twice", where, a->string);
    if (cJSON_IsObject(a) || cJSON_IsArray(a))
      no_duplicate_keys(a, a->string ? a->string : where);
  }
}

static void summary_reports_peaks_and_resolved_model(void **st)
{
  (void)st;
  /* the paper's light, forward-CG lane change: 49 920 kg, CG 21 %, 14.6 % thrust, 30 s, linear tyres */
  static ts_model m;
  tt_scenario_model("scenarios/lane_change_light_fwd.ini", &m);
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
  no_duplicate_keys(j, "summary");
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
  assert_true(cJSON_IsNull(cJSON_GetObjectItem(j, "stop")));
  assert_near(num(j, "peaks.decel_mps2"), stats.peak_decel, 0);
  assert_int_equal(cJSON_GetArraySize(cJSON_GetObjectItem(j, "events")), 0);
  assert_int_equal(cJSON_GetArraySize(cJSON_GetObjectItem(j, "warnings")), 0);
  cJSON *model = cJSON_GetObjectItem(j, "model");
  assert_string_equal(cJSON_GetObjectItem(model, "tyre_law")->valuestring, "linear");
  assert_true(cJSON_IsFalse(cJSON_GetObjectItem(model, "load_transfer")));
  assert_string_equal(cJSON_GetObjectItem(model, "runway_condition")->valuestring, "dry");
  assert_near(num(j, "model.rwycc"), 6, 0);
  assert_near(num(j, "model.hydroplaning_speed_mps.main"), 127.28 * 0.514444, 0.05);
  cJSON_Delete(j);
  free(txt);
}

static void summary_reports_the_stop_and_events(void **st)
{
  (void)st;
  static ts_model m;
  tt_scenario_model("scenarios/rto_wet.ini", &m);
  ts_sim sim;
  ts_sim_init(&sim, &m);
  ts_stats stats;
  ts_stats_init(&stats);
  ts_sample smp;
  while (ts_sim_next(&sim, &smp) == TS_SIM_SAMPLE)
    ts_stats_add(&stats, &smp);
  ts_sim_free(&sim);
  const tso_summary_meta meta = { "rto_wet", "", "a319", "Airbus A319-100", "CFM56-5B5/P" };
  char *txt = tso_summary_json(&meta, &m, &stats);
  cJSON *j = cJSON_Parse(txt);
  assert_non_null(j);
  no_duplicate_keys(j, "summary");
  assert_true(stats.t_stop > 0);
  assert_near(num(j, "stop.t_s"), stats.t_stop, 0);
  assert_near(num(j, "stop.distance_m"), stats.stop_distance, 0);
  assert_near(num(j, "peaks.decel_mps2"), stats.peak_decel, 0);
  const cJSON *ev = cJSON_GetObjectItem(j, "events");
  assert_int_equal(cJSON_GetArraySize(ev), stats.nevents);
  const cJSON *last = cJSON_GetArrayItem(ev, stats.nevents - 1);
  assert_string_equal(cJSON_GetObjectItem(last, "kind")->valuestring, "stop");
  assert_near(cJSON_GetObjectItem(last, "distance_m")->valuedouble, stats.stop_distance, 0);
  const cJSON *lim = cJSON_GetArrayItem(ev, 2);
  assert_string_equal(cJSON_GetObjectItem(lim, "kind")->valuestring, "friction_limit");
  assert_non_null(cJSON_GetObjectItem(lim, "gear"));
  assert_string_equal(cJSON_GetObjectItem(cJSON_GetObjectItem(j, "model"), "autobrake")->valuestring, "max");
  cJSON_Delete(j);
  free(txt);
}

static void summary_reports_engine_failure_and_lateral_peaks(void **st)
{
  (void)st;
  static ts_model m;
  tt_scenario_model("scenarios/engine_failure_takeoff.ini", &m);
  ts_sim sim;
  ts_sim_init(&sim, &m);
  ts_stats stats;
  ts_stats_init(&stats);
  ts_sample smp;
  double dev = 0, beta = 0, v_fail = 0;
  while (ts_sim_next(&sim, &smp) == TS_SIM_SAMPLE) {
    ts_stats_add(&stats, &smp);
    dev = fmax(dev, fabs(smp.lateral_dev));
    beta = fmax(beta, fabs(smp.beta));
    if (fabs(smp.s.t - 1.0) < 1e-9)
      v_fail = hypot(smp.s.vx, smp.s.vy);
  }
  ts_sim_free(&sim);
  const tso_summary_meta meta = { "engine_failure_takeoff", "", "a319", "Airbus A319-100", "CFM56-5B5/P" };
  char *txt = tso_summary_json(&meta, &m, &stats);
  cJSON *j = cJSON_Parse(txt);
  assert_non_null(j);
  no_duplicate_keys(j, "summary");
  assert_near(num(j, "peaks.abs_lateral_deviation_m"), dev, 1e-9);
  assert_near(num(j, "peaks.abs_sideslip_deg"), beta * 180 / TS_PI, 1e-9);
  cJSON *ev = cJSON_GetArrayItem(cJSON_GetObjectItem(j, "events"), 0);
  assert_string_equal(cJSON_GetObjectItem(ev, "kind")->valuestring, "engine_failure");
  assert_string_equal(cJSON_GetObjectItem(ev, "engine")->valuestring, "left");
  assert_near(num(ev, "t_s"), 1.0, 0);
  assert_near(num(ev, "ground_speed_mps"), v_fail, 1e-9);
  assert_true(num(ev, "distance_m") > 56.59);            /* 1 s from 56.59 m/s, accelerating */
  assert_true(cJSON_IsTrue(cJSON_GetObjectItem(cJSON_GetObjectItem(j, "model"), "lateral_aero")));
  assert_true(cJSON_IsFalse(cJSON_GetObjectItem(cJSON_GetObjectItem(j, "model"), "nose_wheel_steering")));
  cJSON_Delete(j);
  free(txt);
}

/* An [airport] run: pavement {min_margin_m, excursions}, clearance_min_m and path from the fold;
 * null where the scenario has no airport or no pilot */
static void summary_reports_margins_and_excursions(void **st)
{
  (void)st;
  static ts_model m;
  tt_scenario_model("scenarios/turn_180_runway45_fast.ini", &m);
  ts_sim sim;
  ts_sim_init(&sim, &m);
  ts_stats stats;
  ts_stats_init(&stats);
  ts_excursion_init(&stats.pavement, &m);
  ts_sample smp;
  while (ts_sim_next(&sim, &smp) == TS_SIM_SAMPLE)
    ts_stats_add(&stats, &smp);
  ts_sim_free(&sim);
  const tso_summary_meta meta = { "t", "", "a319", "Airbus A319-100", "CFM56-5B5/P" };
  char *txt = tso_summary_json(&meta, &m, &stats);
  cJSON *j = cJSON_Parse(txt);
  assert_non_null(j);
  no_duplicate_keys(j, "summary");
  const ts_excursion *ex = &stats.pavement;
  assert_near(num(j, "pavement.min_margin_m.nose"), ex->min_margin[0], 1e-9);
  assert_near(num(j, "pavement.min_margin_m.right"), ex->min_margin[2], 1e-9);
  const cJSON *a = cJSON_GetObjectItem(cJSON_GetObjectItem(j, "pavement"), "excursions");
  assert_true(ex->nevents >= 1);
  assert_int_equal(cJSON_GetArraySize(a), ex->nevents);
  const cJSON *e0 = cJSON_GetArrayItem(a, 0);
  assert_string_equal(cJSON_GetObjectItem(e0, "gear")->valuestring, "nose");
  assert_true(cJSON_IsTrue(cJSON_GetObjectItem(cJSON_GetObjectItem(j, "pavement"), "left_pavement")));
  assert_near(cJSON_GetObjectItem(e0, "t_s")->valuedouble, ex->events[0].t, 0);
  assert_near(cJSON_GetObjectItem(e0, "x_m")->valuedouble, ex->events[0].x, 1e-9);   /* cJSON prints 15 digits */
  assert_near(num(j, "clearance_min_m.wingtip_left"), ex->min_clearance[0], 1e-9);
  assert_near(num(j, "clearance_min_m.tail"), ex->min_clearance[3], 1e-9);
  assert_true(cJSON_IsNull(cJSON_GetObjectItem(j, "path")));
  cJSON_Delete(j);
  free(txt);
  /* without [airport]: margins against the generated runway, no clearances; with neither: null */
  ts_stats_init(&stats);
  tt_scenario_model("scenarios/lane_change_light_fwd.ini", &m);
  assert_non_null(m.runway_area);
  ts_excursion_init(&stats.pavement, &m);
  txt = tso_summary_json(&meta, &m, &stats);
  j = cJSON_Parse(txt);
  assert_true(cJSON_IsObject(cJSON_GetObjectItem(j, "pavement")));
  assert_true(cJSON_IsNull(cJSON_GetObjectItem(j, "clearance_min_m")));
  cJSON_Delete(j);
  free(txt);
  m.runway_area = NULL;
  ts_stats_init(&stats);
  ts_excursion_init(&stats.pavement, &m);
  txt = tso_summary_json(&meta, &m, &stats);
  j = cJSON_Parse(txt);
  assert_true(cJSON_IsNull(cJSON_GetObjectItem(j, "pavement")));
  assert_true(cJSON_IsNull(cJSON_GetObjectItem(j, "clearance_min_m")));
  cJSON_Delete(j);
  free(txt);
}

/* a metric's path: a value any run can have passes (a stop distance, pavement margins, a
 * rotation speed), a typo fails with the keys at that level, a group or a list names why */
static void paths_checked_against_every_key(void **st)
{
  (void)st;
  char why[1024];
  static const char *const ok[] = { "final.y_m", "final.at_rest", "stop.distance_m", "stopped_at_s",
                                    "peaks.abs_slip_deg.nose", "pavement.min_margin_m.left", "pavement.left_pavement",
                                    "model.rotate_speed_mps", "model.friction_override", "model.flaps",
                                    "path.max_cross_track_m.main_gear", "scenario", NULL };
  for (int i = 0; ok[i]; i++)
    if (tso_summary_check_path(ok[i], why, sizeof why) != 0)
      fail_msg("%s refused: %s", ok[i], why);
  assert_int_equal(tso_summary_check_path("final.nope", why, sizeof why), -1);
  assert_non_null(strstr(why, "summary.json has no final.nope; final has t_s, x_m, y_m"));
  assert_int_equal(tso_summary_check_path("nope", why, sizeof why), -1);
  assert_non_null(strstr(why, "its top level has scenario, description"));
  assert_int_equal(tso_summary_check_path("final.x_m.z", why, sizeof why), -1);
  assert_int_equal(tso_summary_check_path("peaks.abs_slip_deg", why, sizeof why), -2);
  assert_non_null(strstr(why, "give one of its members: nose, left, right"));
  assert_int_equal(tso_summary_check_path("events", why, sizeof why), -2);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(summary_reports_engine_failure_and_lateral_peaks), cmocka_unit_test(summary_reports_peaks_and_resolved_model),
    cmocka_unit_test(summary_reports_the_stop_and_events), cmocka_unit_test(summary_reports_margins_and_excursions),
    cmocka_unit_test(paths_checked_against_every_key) };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
