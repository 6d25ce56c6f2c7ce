/* The excursion overlay: nothing while the gears are on the pavement, a red disc per gear off it and
 * a caption naming the gear and the first sample of its excursion. */
#include "tt.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ts_pavement.h"
#include "tsv_excursion.h"

static ts_pavement pv;

static void marks_a_gear_off_the_pavement(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 60000, 30);
  ts_pavement_init(&pv);
  const double x[] = { 0, 3000 }, y[] = { 0, 0 };
  assert_int_equal(ts_pavement_add_strip(&pv, x, y, 2, 45, TS_AREA_RUNWAY, "09", 1), 0);
  assert_int_equal(ts_pavement_finish(&pv), 0);
  m.pavement = &pv;
  m.initial = (ts_state){ 0, 100, 0, 5 * TT_DEG, 10, 0, 0 };
  m.duration = 40;
  m.sample_rate = 10;
  ts_trajectory tr = { 0 };
  assert_int_equal(ts_trajectory_simulate(&m, &tr), 0);
  /* the first sample with the right main gear off */
  size_t k = 0;
  while (k < tr.n && !(tr.s[k].margin[TS_GEAR_RIGHT] < 0))
    k++;
  assert_true(k > 0 && k + 20 < tr.n);
  tsv_scene sc;
  tsv_scene_init(&sc);
  sc.cam.w = 800;
  sc.cam.h = 600;
  sc.world.unit_per_px = 0.1;
  tsv_layout_reset(&sc.layout, 800, 600);
  tsv_excursion_draw(&sc, &m, &tr, &tr.s[k - 1], 14);
  assert_int_equal(sc.world.n, 0);
  assert_int_equal(sc.ntexts, 0);
  tsv_excursion_draw(&sc, &m, &tr, &tr.s[k + 10], 14);
  assert_true(sc.world.n > 0 && sc.ntexts == 1);
  char want[64];
  snprintf(want, sizeof want, "right main gear off the pavement since %.2f s", tr.s[k].s.t);
  assert_non_null(strstr(sc.texts[0].s, want));
  /* the caption keeps off the panels: a panel where it goes (under the top caption) makes it the brief
   * form; panels all over the top leave the red marks alone */
  tsv_scene_clear_frame(&sc);
  tsv_layout_reset(&sc.layout, 800, 600);
  assert_int_equal(tsv_layout_reserve(&sc.layout, TSV_BOX_PANEL, "telemetry", 0, 520, 300, 600), 1);
  tsv_excursion_draw(&sc, &m, &tr, &tr.s[k + 10], 14);
  assert_int_equal(sc.ntexts, 1);
  snprintf(want, sizeof want, "off the pavement: right %.2f s", tr.s[k].s.t);
  assert_string_equal(sc.texts[0].s, want);
  tsv_scene_clear_frame(&sc);
  tsv_layout_reset(&sc.layout, 800, 600);
  assert_int_equal(tsv_layout_reserve(&sc.layout, TSV_BOX_PANEL, "charts", 0, 0, 800, 600), 1);
  tsv_excursion_draw(&sc, &m, &tr, &tr.s[k + 10], 14);
  assert_true(sc.world.n > 0 && sc.ntexts == 0);
  /* the least margin so far: drifting right, the last sample's right main gear, but only once it is
   * 1 s behind the frame (here the trajectory cut after sample k - 1, the frame 2 s later) */
  tsv_scene_clear_frame(&sc);
  tsv_layout_reset(&sc.layout, 800, 600);
  sc.cam = (tsv_camera){ tr.s[k].s.x, tr.s[k].s.y, 0, 0.1, 800, 600 };
  assert_int_equal(tsv_excursion_min_draw(&sc, &m, &tr, tr.s[k - 1].s.t, 14, 0), -1);
  assert_true(sc.world.n == 0 && sc.ntexts == 0);
  const size_t full = tr.n;
  tr.n = k;
  assert_int_equal(tsv_excursion_min_draw(&sc, &m, &tr, tr.s[k - 1].s.t + 2.0, 14, 0), (long)(k - 1));
  assert_true(sc.world.n > 0 && sc.ntexts == 1);
  snprintf(want, sizeof want, "min %.2f m", tr.s[k - 1].margin[TS_GEAR_RIGHT]);
  assert_string_equal(sc.texts[0].s, want);
  assert_true(tr.s[k - 1].margin[TS_GEAR_RIGHT] < tr.s[k - 1].margin[TS_GEAR_LEFT]);
  /* --units aviation: in feet, as the scale bar and the telemetry */
  tsv_scene_clear_frame(&sc);
  tsv_layout_reset(&sc.layout, 800, 600);
  assert_int_equal(tsv_excursion_min_draw(&sc, &m, &tr, tr.s[k - 1].s.t + 2.0, 14, 1), (long)(k - 1));
  snprintf(want, sizeof want, "min %.1f ft", tr.s[k - 1].margin[TS_GEAR_RIGHT] / 0.3048);
  assert_string_equal(sc.texts[0].s, want);
  /* a panel over the whole frame: the mark stays, its value is left out */
  tsv_scene_clear_frame(&sc);
  tsv_layout_reset(&sc.layout, 800, 600);
  assert_int_equal(tsv_layout_reserve(&sc.layout, TSV_BOX_PANEL, "charts", 0, 0, 800, 600), 1);
  assert_int_equal(tsv_excursion_min_draw(&sc, &m, &tr, tr.s[k - 1].s.t + 2.0, 14, 0), (long)(k - 1));
  assert_true(sc.world.n > 0 && sc.ntexts == 0);
  /* only on an [airport]: the generated runway gets no least-margin mark */
  tsv_scene_clear_frame(&sc);
  tsv_layout_reset(&sc.layout, 800, 600);
  m.runway_area = &pv;
  m.pavement = NULL;
  assert_int_equal(tsv_excursion_min_draw(&sc, &m, &tr, tr.s[k - 1].s.t + 2.0, 14, 0), -1);
  tr.n = full;
  m.runway_area = NULL;
  m.pavement = &pv;
  /* no pavement: nothing */
  tsv_scene_clear_frame(&sc);
  m.pavement = NULL;
  tsv_excursion_draw(&sc, &m, &tr, &tr.s[k + 10], 14);
  assert_int_equal(sc.ntexts, 0);
  tsv_scene_free(&sc);
  ts_trajectory_free(&tr);
}

int main(void)
{
  const struct CMUnitTest tests[] = { cmocka_unit_test(marks_a_gear_off_the_pavement) };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
