/* The scenario -> view mapping: the [render] settings, the cards, compare mode. */
#include "tt.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ts_stats.h"
#include "tsp_show.h"

static tsc_scenario sc[2];
static ts_trajectory tr[2];

static int setup(void **st)
{
  (void)st;
  const char *names[2] = { "scenarios/lane_change_heavy_fwd.ini", "scenarios/lane_change_light_rwd.ini" };
  for (int i = 0; i < 2; i++) {
    tsc_error e;
    if (tsc_scenario_load(tt_source(names[i]), NULL, &sc[i], &e) != 0)
      return -1;
    tr[i] = (ts_trajectory){ 0 };
    if (ts_trajectory_simulate(&sc[i].model, &tr[i]) != 0)
      return -1;
  }
  return 0;
}

static int teardown(void **st)
{
  (void)st;
  ts_trajectory_free(&tr[0]);
  ts_trajectory_free(&tr[1]);
  return 0;
}

static void one_scenario(void **st)
{
  (void)st;
  ts_stats stats;
  ts_stats_init(&stats);
  for (size_t i = 0; i < tr[0].n; i++)
    ts_stats_add(&stats, &tr[0].s[i]);
  tsp_show show = tsp_show_one(&sc[0], &tr[0], &stats);
  assert_true(show.timeline.end == 30.0 && show.timeline.fps == 30.0);
  tsp_view v;
  tsp_view_of(&v, &show);
  assert_int_equal(v.view.ntitle + v.view.nend, 0); /* a plain show has no cards */
  show.look.title_card_s = 2;
  show.look.end_card_s = 1;
  show.timeline.speed = 0.5;
  tsp_view_of(&v, &show);
  assert_int_equal(v.view.width, 1280);
  assert_int_equal(v.view.camera, TS_CAMERA_FOLLOW);
  assert_string_equal(v.view.title, "lane_change_heavy_fwd");
  assert_int_equal(v.view.ncaptions, sc[0].ncaptions);
  assert_true(v.view.ntitle >= 5);
  assert_string_equal(v.title[0], "lane_change_heavy_fwd");
  assert_near(v.view.title_until, 1.0, 1e-12);   /* 2 s of video at half speed: 1 s simulated */
  assert_true(v.view.nend >= 5);
  assert_near(v.view.end_from, 29.5, 1e-12);
  assert_non_null(strstr(v.ending[1], "peak yaw rate"));
  assert_non_null(strstr(v.ending[1], "0.574 m/s"));
  /* the final heading true, as the telemetry shows it: the sim's 1.3 deg plus the [location]'s
   * 183 deg (the card said 1.3 under a telemetry showing 184.3) */
  {
    char want[64];
    const double psi = tr[0].s[tr[0].n - 1].s.psi * 180.0 / TS_PI;
    assert_true(sc[0].has_location);
    snprintf(want, sizeof want, "heading %.1f deg", fmod(psi + sc[0].location_heading * 180.0 / TS_PI + 360.0, 360.0));
    if (!strstr(v.ending[4], want))
      fail_msg("end card '%s' lacks '%s'", v.ending[4], want);
  }
  show.look.aviation_units = 1;                  /* the end card follows --units: 0.574 m/s = 1.116 kt */
  tsp_view_of(&v, &show);
  assert_null(strstr(v.ending[1], "m/s"));
  assert_non_null(strstr(v.ending[1], "kt"));
  assert_non_null(strstr(v.ending[4], " ft"));
  assert_non_null(strstr(v.title[v.view.ntitle - 1], "from 19.4 kt"));  /* 10 m/s */
  show.look.aviation_units = 0;
  show.look.title_card_s = 0;                    /* none */
  tsp_view_of(&v, &show);
  assert_int_equal(v.view.ntitle, 0);
  assert_int_equal(v.view.stop, 0);              /* the lane change never stops */
}

/* a run that comes to rest has its stop point marked where the summary puts it */
static void the_stop_point_comes_from_the_summary(void **st)
{
  (void)st;
  ts_stats stats;
  ts_stats_init(&stats);
  for (size_t i = 0; i < tr[0].n; i++)
    ts_stats_add(&stats, &tr[0].s[i]);
  stats.t_stop = 21.5;
  stats.stop_distance = 250.0;
  tsp_show show = tsp_show_one(&sc[0], &tr[0], &stats);
  tsp_view v;
  tsp_view_of(&v, &show);
  assert_int_equal(v.view.stop, 1);
  assert_near(v.view.stop_t, 21.5, 0);
  assert_near(v.view.stop_distance, 250.0, 0);
}

static void charts_come_from_the_scenario(void **st)
{
  (void)st;
  sc[0].render.ncharts = 2;
  sc[0].render.charts[0] = TS_F_vx;
  sc[0].render.charts[1] = TS_F_r;
  tsp_show show = tsp_show_one(&sc[0], &tr[0], NULL);
  tsp_view v;
  tsp_view_of(&v, &show);
  assert_int_equal(v.view.ncharts, 2);
  assert_int_equal(v.view.charts[1], TS_F_r);
  assert_true(v.view.chart_t0 == 0 && v.view.chart_t1 == 30);
  sc[0].render.ncharts = 0;
}

static void compare_mode(void **st)
{
  (void)st;
  tsp_show show = { .name = "compare", .ncases = 2, .timeline = { 0, 30, 30, 1, 0 }, .look = { .title_card_s = 2 } };
  show.cases[0] = (tsp_case){ &sc[0], &tr[0], NULL };
  show.cases[1] = (tsp_case){ &sc[1], &tr[1], NULL };
  tsp_view v;
  tsp_view_of(&v, &show);
  assert_int_equal(v.view.ncompare, 2);
  assert_ptr_equal(v.view.compare_outline[1], &sc[1].outline); /* each case its own silhouette */
  assert_ptr_equal(v.view.compare_model[1], &sc[1].model);
  assert_string_equal(v.title[0], "compare: 2 cases");
  assert_int_equal(v.view.nend, 0);
  assert_int_equal(v.view.compare_grid, 0); /* overlaid unless asked */
  show.look.compare_grid = 1;
  tsp_view_of(&v, &show);
  assert_int_equal(v.view.compare_grid, 1);
  /* the scene builder then lays out one tile a case */
  tsv_frames f;
  tsp_frames_init(&f, &show, &v);
  assert_int_equal(f.ntiles, 2);
}

/* The title card says what drives the run: a [pilot]'s path and speed, or the tiller's schedule
 * when the command is the tiller law (both said "steering (s:deg) 0:0", and the pilot's card
 * "thrust 0.0 %" for a run the pilot drove at 6 %) */
static int card_has(const tsp_view *v, const char *needle)
{
  for (int i = 0; i < v->view.ntitle; i++)
    if (strstr(v->title[i], needle))
      return 1;
  return 0;
}

static void title_card_says_what_drives_the_run(void **st)
{
  (void)st;
  static tsc_scenario pilot, tiller;
  tsc_error e;
  assert_int_equal(tsc_scenario_load(tt_source("scenarios/taxiway_90_fillet.ini"), NULL, &pilot, &e), 0);
  assert_int_equal(tsc_scenario_load(tt_source("scenarios/turn_180_runway45.ini"), NULL, &tiller, &e), 0);
  static ts_trajectory none; /* the title card needs no trajectory */
  ts_sample s0 = { 0 };
  ts_trajectory_push(&none, &s0);
  tsp_show show = tsp_show_one(&pilot, &none, NULL);
  show.look.title_card_s = 2;
  static tsp_view v;
  tsp_view_of(&v, &show);
  assert_true(card_has(&v, "pilot: a "));
  assert_true(card_has(&v, "steering with the tiller"));
  assert_false(card_has(&v, "steering (s:deg)"));
  show = tsp_show_one(&tiller, &none, NULL);
  show.look.title_card_s = 2;
  tsp_view_of(&v, &show);
  assert_true(card_has(&v, "tiller (s:deg) 0:0, 1:0, 2:75, 9:75, 15:0"));
  ts_trajectory_free(&none);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(one_scenario),
    cmocka_unit_test(charts_come_from_the_scenario),
    cmocka_unit_test(the_stop_point_comes_from_the_summary),
    cmocka_unit_test(compare_mode),
    cmocka_unit_test(title_card_says_what_drives_the_run),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
