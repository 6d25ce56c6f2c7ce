/* Frame composition: cameras and completeness of a frame's scene. */
#include "tt.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ts_utf8.h"
#include "tsv_frame.h"
#include "tsv_hud.h"

static ts_model m;
static ts_outline o;
static ts_trajectory tr;

static int setup(void **st)
{
  (void)st;
  tt_a319(&m, 62400, 21);
  tt_outline(&o);
  tr = (ts_trajectory){ 0 };
  for (int i = 0; i <= 300; i++) {   /* a quarter circle of radius 100 m at 10 m/s */
    const double a = i * 0.005;
    ts_sample p = { 0 };
    p.s = (ts_state){ i * 0.05, 100 * sin(a), 100 * (1 - cos(a)), a, 10.0, 0.0, 0.1 };
    ts_trajectory_push(&tr, &p);
  }
  return 0;
}

static int teardown(void **st)
{
  (void)st;
  ts_trajectory_free(&tr);
  return 0;
}

static void follow_centres_on_the_cg(void **st)
{
  (void)st;
  tsv_view v = { 0 };
  v.view_width = 120;
  tsv_frames f;
  tsv_frames_init(&f, &m, &o, &tr, &v);
  ts_sample s;
  ts_trajectory_at(&tr, 7.5, &s);
  tsv_camera c = tsv_frames_camera(&f, &s);
  double px, py; /* the CG at the centre of the free area, left of the north arrow and scale bar */
  tsv_camera_to_px(&c, s.s.x, s.s.y, &px, &py);
  assert_near(px, 0.5 * (f.free[0] + f.free[2]), 1e-6);
  assert_near(py, 0.5 * (f.free[1] + f.free[3]), 1e-6);
  assert_true(f.free[0] > 0 && f.free[2] < c.w && f.free[2] > f.free[0] + 0.3 * c.w);
  assert_near(c.up, s.s.psi, 1e-12);        /* heading up */
  assert_near(c.mpp * c.w, 120.0, 1e-9);    /* metres across the frame */
  v.camera = TS_CAMERA_FOLLOW_NORTH;
  tsv_frames_init(&f, &m, &o, &tr, &v);
  c = tsv_frames_camera(&f, &s);
  assert_near(c.up, 0.0, 0.0);
}

static void overview_frames_the_whole_path(void **st)
{
  (void)st;
  tsv_view v = { 0 };
  v.camera = TS_CAMERA_OVERVIEW;
  v.width = 640;
  v.height = 360;
  tsv_frames f;
  tsv_frames_init(&f, &m, &o, &tr, &v);
  for (size_t i = 0; i < tr.n; i++) {
    tsv_camera c = tsv_frames_camera(&f, &tr.s[i]);
    double px, py;
    tsv_camera_to_px(&c, tr.s[i].s.x, tr.s[i].s.y, &px, &py);
    assert_true(px > 0 && px < 640 && py > 0 && py < 360);
  }
}

static void a_frame_has_every_layer(void **st)
{
  (void)st;
  tsv_view v = { 0 };
  v.width = 640;
  v.height = 360;
  v.title = "test";
  tsv_frames f;
  tsv_frames_init(&f, &m, &o, &tr, &v);
  tsv_scene sc;
  tsv_scene_init(&sc);
  assert_int_equal(tsv_frames_build(&f, 5.0, &sc), 0);
  const unsigned version = sc.ground_version;
  assert_true(sc.ground.n > 0 && sc.world.n > 0 && sc.screen.n > 0 && sc.ntexts > 10);
  assert_int_equal(tsv_frames_build(&f, 6.0, &sc), 0);
  assert_int_equal(sc.ground_version, version);  /* the ground is built once */
  int found_title = 0;
  for (size_t i = 0; i < sc.ntexts; i++)
    found_title |= strcmp(sc.texts[i].s, "test") == 0;
  assert_true(found_title);
  tsv_scene_free(&sc);
}

static int has_text(const tsv_scene *sc, const char *s)
{
  for (size_t i = 0; i < sc->ntexts; i++)
    if (strcmp(sc->texts[i].s, s) == 0)
      return 1;
  return 0;
}

static void captions_show_for_their_window(void **st)
{
  (void)st;
  static const double ct[2] = { 2.0, 9.0 };
  static const char cx[2][TSV_TEXT_BYTES] = { "first", "second" };
  tsv_view v = { 0 };
  v.ncaptions = 2;
  v.caption_t = ct;
  v.caption_text = cx;
  v.caption_seconds = 3.0;
  tsv_frames f;
  tsv_frames_init(&f, &m, &o, &tr, &v);
  tsv_scene sc;
  tsv_scene_init(&sc);
  const struct { double t; const char *want; } cases[] = { { 1.9, NULL }, { 2.0, "first" }, { 4.9, "first" },
                                                          { 5.1, NULL }, { 9.5, "second" }, { 12.5, NULL } };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    assert_int_equal(tsv_frames_build(&f, cases[i].t, &sc), 0);
    assert_int_equal(has_text(&sc, "first"), cases[i].want && strcmp(cases[i].want, "first") == 0);
    assert_int_equal(has_text(&sc, "second"), cases[i].want && strcmp(cases[i].want, "second") == 0);
  }
  tsv_scene_free(&sc);
}

/* the stop point: a labelled bar, the distance in the telemetry panel */
static void the_stop_point_is_marked(void **st)
{
  (void)st;
  tsv_view v = { 0 };
  v.title = "stops";
  v.stop = 1;
  v.stop_t = 10.0;
  v.stop_distance = 100.0;
  tsv_frames f;
  tsv_frames_init(&f, &m, &o, &tr, &v);
  tsv_scene sc;
  tsv_scene_init(&sc);
  assert_int_equal(tsv_frames_build(&f, 10.0, &sc), 0);
  assert_true(has_text(&sc, "stop"));
  assert_true(has_text(&sc, "stop    100 m at 10.0 s"));
  tsv_scene_free(&sc);
}

static const tsv_box *box_named(const tsv_scene *sc, const char *what)
{
  for (int i = 0; i < sc->layout.n; i++)
    if (strcmp(sc->layout.box[i].what, what) == 0)
      return &sc->layout.box[i];
  return NULL;
}

/* the screen texts whose anchor lies in box b: each inside it with the box's left margin on its
 * right too (measured as the renderer lays it out: TSV_MONO_ADVANCE em a character); their count */
static int texts_inside(const tsv_scene *sc, const tsv_box *b, double margin, const char *what, int w, int h)
{
  int n = 0;
  for (size_t i = 0; i < sc->ntexts; i++) {
    const tsv_text *t = &sc->texts[i];
    if (t->space != TSV_SCREEN || t->x < b->x0 || t->x > b->x1 || t->y < b->y0 || t->y > b->y1)
      continue;
    const double tw = tsv_text_width_of(t->s, t->size);
    const double x0 = t->align == TSV_LEFT ? t->x : t->align == TSV_CENTER ? t->x - 0.5 * tw : t->x - tw;
    if (x0 < b->x0 || x0 + tw > b->x1 - margin + 1e-9)
      fail_msg("%dx%d %s: \"%s\" spans %.1f .. %.1f, the box %.1f .. %.1f (margin %.1f)", w, h, what, t->s, x0,
               x0 + tw, b->x0, b->x1, margin);
    n++;
  }
  return n;
}

/* the compare legend at every size: as wide as its widest line plus its margins; names sharing a
 * prefix cut in the middle, so that they still differ; the grid's tile names too */
static void compare_names_fit_and_differ(void **st)
{
  (void)st;
  static const int sizes[6][2] = { { 640, 360 }, { 1280, 720 }, { 1920, 1080 }, { 3840, 2160 }, { 1000, 1000 },
                                   { 720, 1280 } };
  const ts_trajectory *ctr[4] = { &tr, &tr, &tr, &tr };
  const ts_model *cm[4] = { &m, &m, &m, &m };
  const ts_outline *co[4] = { &o, &o, &o, &o };
  const char *cn[4] = { "engine_failure_takeoff_no_rudder", "engine_failure_takeoff_no_rudder_wet",
                        "engine_failure_takeoff_no_rudder_ice", "engine_failure_takeoff" };
  for (int z = 0; z < 6; z++)
    for (int grid = 0; grid < 2; grid++) {
      tsv_view v = { 0 };
      v.width = sizes[z][0];
      v.height = sizes[z][1];
      v.ncharts = 3;
      v.charts[0] = TS_F_vy;
      v.charts[1] = TS_F_r;
      v.charts[2] = TS_F_psi;
      v.ncompare = 4;
      v.compare_grid = grid;
      v.compare_traj = ctr;
      v.compare_model = cm;
      v.compare_outline = co;
      v.compare_name = cn;
      tsv_frames f;
      tsv_frames_init(&f, &m, &o, &tr, &v);
      tsv_scene sc;
      tsv_scene_init(&sc);
      assert_int_equal(tsv_frames_build(&f, 8.0, &sc), 0);
      const double fs = tsv_hud_text_px(v.width, v.height);
      /* each case's name: the text that starts it (the legend's line, the tile's first line) */
      char names[4][TSV_TEXT_BYTES];
      int found = 0;
      if (!grid) {
        const tsv_box *b = box_named(&sc, "compare legend");
        assert_non_null(b);
        assert_int_equal(texts_inside(&sc, b, 0.6 * fs, "compare legend", v.width, v.height), 5);
        for (size_t i = 0; i < sc.ntexts && found < 4; i++)
          if (sc.texts[i].s[0] == 'e')
            sscanf(sc.texts[i].s, "%255s", names[found++]);
      } else {
        for (size_t i = 0; i < sc.ntexts && found < 4; i++)
          if (sc.texts[i].s[0] == 'e')
            snprintf(names[found++], sizeof names[0], "%s", sc.texts[i].s);
      }
      assert_int_equal(found, 4);
      for (int a = 0; a < 4; a++)
        for (int b = 0; b < a; b++)
          if (strcmp(names[a], names[b]) == 0)
            fail_msg("%dx%d %s: cases %d and %d both read \"%s\"", v.width, v.height, grid ? "grid" : "legend", b, a,
                     names[a]);
      tsv_scene_free(&sc);
    }
}

static int one_two_five(double v)
{
  const double mant = v / pow(10.0, floor(log10(v) + 1e-9));
  return fabs(mant - 1) < 1e-9 || fabs(mant - 2) < 1e-9 || fabs(mant - 5) < 1e-9;
}

/* --units aviation: the force arrows' scale in the legend per ft, a round number of it, as the scale
 * bar and grid; SI: per m */
static void the_force_scale_follows_the_units(void **st)
{
  (void)st;
  static const int sizes[4][2] = { { 640, 360 }, { 1280, 720 }, { 1920, 1080 }, { 3840, 2160 } };
  for (int z = 0; z < 4; z++)
    for (int av = 0; av < 2; av++)
      for (int cam = 0; cam < 2; cam++) {
        tsv_view v = { 0 };
        v.width = sizes[z][0];
        v.height = sizes[z][1];
        v.aviation_units = av;
        v.camera = cam ? TS_CAMERA_OVERVIEW : TS_CAMERA_FOLLOW;
        tsv_frames f;
        tsv_frames_init(&f, &m, &o, &tr, &v);
        const double per = f.scales.n_per_m * (av ? TSV_FT : 1.0); /* N per display unit of arrow */
        assert_true(one_two_five(per));
        tsv_scene sc;
        tsv_scene_init(&sc);
        assert_int_equal(tsv_frames_build(&f, 5.0, &sc), 0);
        char want[64];
        if (per >= 1000)
          snprintf(want, sizeof want, "lateral tyre force (%g kN per %s)", per / 1e3, av ? "ft" : "m");
        else
          snprintf(want, sizeof want, "lateral tyre force (%g N per %s)", per, av ? "ft" : "m");
        if (!has_text(&sc, want))
          fail_msg("%dx%d units %d: no legend line '%s'", v.width, v.height, av, want);
        tsv_scene_free(&sc);
      }
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(follow_centres_on_the_cg),
    cmocka_unit_test(overview_frames_the_whole_path),
    cmocka_unit_test(a_frame_has_every_layer),
    cmocka_unit_test(captions_show_for_their_window),
    cmocka_unit_test(the_stop_point_is_marked),
    cmocka_unit_test(compare_names_fit_and_differ),
    cmocka_unit_test(the_force_scale_follows_the_units),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
