/* The frame layout: panels reserve rectangles, labels avoid them and each other, the cameras frame
 * the aircraft in the free area. Checked on real runs (the heavy lane change, with its slip
 * labels; the dry RTO, with brakes and a stop; the crosswind take-off, with its wind panel) at 640x360, 1280x720 and 1920x1080, for the follow,
 * overview and compare views with charts, captions and cards: no panel overlaps a panel, no label
 * a panel, a card or another label, every label and panel is inside the frame, and the aircraft's
 * box overlaps no panel. */
#include "tt.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ts_sim.h"
#include "ts_stats.h"
#include "tsv_frame.h"
#include "tsv_hud.h"

static ts_model lc, rto, xw;
static ts_outline o;
static ts_trajectory tr_lc, tr_rto, tr_xw;

static void simulate(const ts_model *m, ts_trajectory *tr)
{
  ts_sim sim;
  assert_int_equal(ts_sim_init(&sim, m), 0);
  *tr = (ts_trajectory){ 0 };
  ts_sample s;
  while (ts_sim_next(&sim, &s) == TS_SIM_SAMPLE)
    ts_trajectory_push(tr, &s);
  ts_sim_free(&sim);
  assert_true(tr->n > 100);
}

static int setup(void **st)
{
  (void)st;
  tt_scenario_model("scenarios/lane_change_heavy_fwd.ini", &lc);
  tt_scenario_model("scenarios/rto_dry.ini", &rto);
  tt_outline(&o);
  simulate(&lc, &tr_lc);
  simulate(&rto, &tr_rto);
  tt_scenario_model("scenarios/crosswind_takeoff_25kt.ini", &xw);
  simulate(&xw, &tr_xw);
  return 0;
}

static int teardown(void **st)
{
  (void)st;
  ts_trajectory_free(&tr_lc);
  ts_trajectory_free(&tr_rto);
  ts_trajectory_free(&tr_xw);
  return 0;
}

/* --- the module's own rules -------------------------------------------------------------- */

static void panels_refuse_overlaps_and_labels_take_a_free_place(void **st)
{
  (void)st;
  tsv_layout l;
  tsv_layout_reset(&l, 640, 360);
  assert_int_equal(tsv_layout_reserve(&l, TSV_BOX_PANEL, "a", 0, 200, 200, 360), 1);
  assert_int_equal(tsv_layout_reserve(&l, TSV_BOX_PANEL, "b", 150, 250, 300, 300), 0); /* overlaps a */
  assert_int_equal(tsv_layout_reserve(&l, TSV_BOX_PANEL, "c", 600, 300, 700, 360), 0); /* leaves the frame */
  assert_int_equal(tsv_layout_reserve(&l, TSV_BOX_CARD, "d", 100, 100, 300, 220), 0);  /* a card over a panel */
  assert_int_equal(l.n, 1);
  /* the first candidate is on the panel, the second leaves the frame, the third is free */
  const double xs[3] = { 50, 630, 300 }, ys[3] = { 300, 100, 100 };
  assert_int_equal(tsv_layout_place(&l, "x", xs, ys, 3, 40, 10), 2);
  assert_int_equal(tsv_layout_place(&l, "y", xs, ys, 3, 40, 10), -1); /* the third is taken now */
  /* a tall panel on the left is a column: the free area starts at its right edge */
  double x0, y0, x1, y1;
  tsv_layout_free(&l, &x0, &y0, &x1, &y1);
  assert_near(x0, 200, 0);
  assert_near(x1, 640, 0);
  assert_near(y0, 0, 0);
  assert_near(y1, 360, 0);
  /* a short wide one at the top is a band */
  assert_int_equal(tsv_layout_reserve(&l, TSV_BOX_PANEL, "band", 250, 330, 600, 360), 1);
  tsv_layout_free(&l, &x0, &y0, &x1, &y1);
  assert_near(y1, 330, 0);
  /* the grid's area: the tall panel a column, the small corner panels bands (never columns) */
  tsv_layout g;
  tsv_layout_reset(&g, 640, 360);
  assert_int_equal(tsv_layout_reserve(&g, TSV_BOX_PANEL, "clock", 5, 330, 200, 355), 1);
  assert_int_equal(tsv_layout_reserve(&g, TSV_BOX_PANEL, "north", 600, 320, 635, 355), 1);
  assert_int_equal(tsv_layout_reserve(&g, TSV_BOX_PANEL, "scale", 560, 5, 635, 40), 1);
  tsv_layout_free_tiles(&g, &x0, &y0, &x1, &y1);
  assert_true(x0 == 0 && x1 == 640 && y0 == 40 && y1 == 320);
  assert_int_equal(tsv_layout_reserve(&g, TSV_BOX_PANEL, "charts", 460, 45, 635, 315), 1);
  tsv_layout_free_tiles(&g, &x0, &y0, &x1, &y1);
  assert_true(x0 == 0 && x1 == 460 && y0 == 0 && y1 == 330); /* the scale and north now beside the tiles */
  /* a label that must lie on the aircraft (a main gear's, inside the aircraft's box) still keeps
   * off the arrows: the first candidate is on an arrow, the second only on the aircraft */
  tsv_layout a;
  tsv_layout_reset(&a, 640, 360);
  tsv_layout_reserve(&a, TSV_BOX_AIRCRAFT, "aircraft", 200, 100, 440, 300);
  tsv_layout_reserve(&a, TSV_BOX_MARK, "arrow", 300, 150, 340, 250);
  const double ax[2] = { 310, 250 }, ay[2] = { 200, 200 };
  assert_int_equal(tsv_layout_place(&a, "slip label", ax, ay, 2, 30, 10), 1);
  /* with nothing else left, on the arrow rather than not at all */
  const double bx[1] = { 305 }, by[1] = { 160 };
  assert_int_equal(tsv_layout_place(&a, "slip label", bx, by, 1, 30, 10), 0);
}

/* --- whole frames ------------------------------------------------------------------------ */

static const char cap_t[3] = { 0 };
static const double cap_times[2] = { 0.0, 8.0 };
static const char cap_text[2][TSV_TEXT_BYTES] = { "steering step to +10 deg, a long caption line", "reverse" };
static const char card[7][TSV_TEXT_BYTES] = { "lane_change_heavy_fwd", "Lane change, heavy, forward CG",
                                              "Airbus A319-100, CFM56-5B5/P", "mass 62400 kg   CG 21.0 % MAC",
                                              "thrust 14.6 % left, 14.6 % right (of maximum)",
                                              "steering (s:deg) 0:0, 2:10, 9:-10, 16:0", "from 10.0 m/s, 30 s" };

static void check_frame(const tsv_scene *sc, const char *what, double t)
{
  const tsv_layout *l = &sc->layout;
  int labels = 0;
  for (int i = 0; i < l->n; i++) {
    const tsv_box *a = &l->box[i];
    if (a->kind & (TSV_BOX_PANEL | TSV_BOX_CARD | TSV_BOX_LABEL | TSV_BOX_TILE)) {
      if (a->x0 < -0.5 || a->y0 < -0.5 || a->x1 > l->w + 0.5 || a->y1 > l->h + 0.5)
        fail_msg("%s t %g: %s leaves the %dx%d frame (%g %g %g %g)", what, t, a->what, l->w, l->h, a->x0, a->y0,
                 a->x1, a->y1);
    }
    labels += a->kind == TSV_BOX_LABEL;
    for (int j = 0; j < l->n; j++) {
      const tsv_box *b = &l->box[j];
      if (i == j || !tsv_box_overlap(a, b, 0.0))
        continue;
      const int pp = (a->kind & (TSV_BOX_PANEL | TSV_BOX_CARD)) && (b->kind & TSV_BOX_PANEL);
      const int lp = a->kind == TSV_BOX_LABEL && (b->kind & (TSV_BOX_PANEL | TSV_BOX_CARD | TSV_BOX_LABEL));
      const int ap = a->kind == TSV_BOX_AIRCRAFT && b->kind == TSV_BOX_PANEL;
      const int tp = a->kind == TSV_BOX_TILE && (b->kind & (TSV_BOX_PANEL | TSV_BOX_TILE));
      if (pp || lp || ap || tp)
        fail_msg("%s %dx%d t %g: %s (%.0f %.0f %.0f %.0f) overlaps %s (%.0f %.0f %.0f %.0f)", what, l->w, l->h, t,
                 a->what, a->x0, a->y0, a->x1, a->y1, b->what, b->x0, b->y0, b->x1, b->y1);
    }
  }
  (void)labels;
}

static int count(const tsv_scene *sc, const char *what)
{
  int n = 0;
  for (int i = 0; i < sc->layout.n; i++)
    n += strcmp(sc->layout.box[i].what, what) == 0;
  return n;
}

static void run_views(const ts_model *m, const ts_trajectory *tr, const double *times, int nt, int stop)
{
  /* the three 16:9 sizes of the goldens, 4K, 16:10, 4:3, a portrait and a square frame */
  static const int sizes[8][2] = { { 640, 360 }, { 1280, 720 }, { 1920, 1080 }, { 3840, 2160 }, { 1280, 800 },
                                   { 1024, 768 }, { 720, 1280 }, { 1000, 1000 } };
  static const ts_camera_mode cams[3] = { TS_CAMERA_FOLLOW, TS_CAMERA_OVERVIEW, TS_CAMERA_FOLLOW_NORTH };
  const ts_trajectory *ctr[4] = { tr, tr, tr, tr };
  const ts_model *cm[4] = { m, m, m, m };
  const ts_outline *co[4] = { &o, &o, &o, &o };
  const char *cn[4] = { "case one", "case two", "case three with a long name", "case four" };
  for (int z = 0; z < 8; z++)
    for (int k = 0; k < 5; k++) { /* follow, overview, follow north, compare, compare grid */
      tsv_view v = { 0 };
      v.width = sizes[z][0];
      v.height = sizes[z][1];
      v.camera = cams[k % 3];
      v.title = "lane_change_heavy_fwd";
      v.ncharts = 3;
      v.charts[0] = TS_F_vx;
      v.charts[1] = TS_F_r;
      v.charts[2] = TS_F_delta;
      v.ncaptions = 2;
      v.caption_t = cap_times;
      v.caption_text = cap_text;
      v.caption_seconds = 3;
      v.ntitle = 7;
      v.title_lines = card;
      v.title_until = 1.0;
      v.nend = 4;
      v.end_lines = card;
      v.end_from = times[nt - 1] - 0.5;
      v.stop = stop;
      v.stop_t = stop ? 50.0 : 0;
      v.stop_distance = 1000;
      if (k >= 3) {
        v.ncompare = k == 3 ? 2 : 4;
        v.compare_grid = k == 4;
        v.compare_traj = ctr;
        v.compare_model = cm;
        v.compare_outline = co;
        v.compare_name = cn;
      }
      tsv_frames f;
      tsv_frames_init(&f, m, &o, tr, &v);
      tsv_scene sc;
      tsv_scene_init(&sc);
      for (int i = 0; i < nt; i++) {
        assert_int_equal(tsv_frames_build(&f, times[i], &sc), 0);
        char what[64];
        snprintf(what, sizeof what, "camera %d%s", (int)v.camera, k == 3 ? " compare" : k == 4 ? " grid" : "");
        check_frame(&sc, what, times[i]);
        /* at 1280x720 and above every panel is there, and the charts in every view */
        assert_int_equal(count(&sc, "charts"), 1);
        if (k < 3)
          assert_int_equal(count(&sc, "telemetry") + count(&sc, "legend"), 2);
        if (k == 4) /* one clock, four tiles, a label on each but under a card */
          assert_true(count(&sc, "clock") == 1 && count(&sc, "tile") == 4 &&
                      (count(&sc, "card") > 0 || count(&sc, "tile label") == 4));
        assert_int_equal(count(&sc, "north") + count(&sc, "scale"), 2);
        /* the wind panel under the north arrow in the single-case views of a run with wind */
        assert_int_equal(count(&sc, "wind"), k < 3 && tsv_hud_has_wind(m));
        if (times[i] < 1.0)
          assert_int_equal(count(&sc, "card"), 1);
        if (k < 3 && m == &lc && !count(&sc, "card") && count(&sc, "slip label") != 3) /* none dropped but under a card */
          fail_msg("%s %dx%d t %g: %d slip labels", what, v.width, v.height, times[i], count(&sc, "slip label"));
      }
      tsv_scene_free(&sc);
    }
}

static void lane_change_frames_have_no_overlaps(void **st)
{
  (void)st;
  const double times[] = { 0.5, 3.0, 8.5, 12.0, 16.0, 22.0, 29.8 };
  run_views(&lc, &tr_lc, times, (int)(sizeof times / sizeof times[0]), 0);
}

static void rto_frames_have_no_overlaps(void **st)
{
  (void)st;
  const double times[] = { 0.5, 20.0, 33.0, 36.0, 45.0, 59.8 };
  run_views(&rto, &tr_rto, times, (int)(sizeof times / sizeof times[0]), 1);
}

/* the crosswind take-off: the wind panel with the charts below it, the rudder and pedal lines */
static void crosswind_frames_have_no_overlaps(void **st)
{
  (void)st;
  assert_true(tsv_hud_has_wind(&xw));
  const double times[] = { 0.5, 10.0, 20.0, 29.8 };
  run_views(&xw, &tr_xw, times, (int)(sizeof times / sizeof times[0]), 0);
}

/* the overview keeps the whole path in the free area: no path point under a panel */
static void overview_keeps_the_path_in_the_free_area(void **st)
{
  (void)st;
  tsv_view v = { 0 };
  v.width = 640;
  v.height = 360;
  v.camera = TS_CAMERA_OVERVIEW;
  v.ncharts = 3;
  v.charts[0] = TS_F_vx;
  v.charts[1] = TS_F_vy;
  v.charts[2] = TS_F_r;
  tsv_frames f;
  tsv_frames_init(&f, &lc, &o, &tr_lc, &v);
  for (size_t i = 0; i < tr_lc.n; i += 10) {
    double px, py;
    tsv_camera_to_px(&f.overview, tr_lc.s[i].s.x, tr_lc.s[i].s.y, &px, &py);
    assert_true(px >= f.free[0] && px <= f.free[2] && py >= f.free[1] && py <= f.free[3]);
  }
  assert_true(f.free[2] < 640 - 0.27 * 640 + 1); /* left of the chart column */
}

/* the grid's rectangles: near square, equal, inside the area, `gap` apart, row by row */
static void grid_tiles_are_equal_and_apart(void **st)
{
  (void)st;
  static const int want_cols[7] = { 0, 1, 2, 2, 2, 3, 3 }, want_rows[7] = { 0, 1, 1, 2, 2, 2, 2 };
  const double ax0 = 10, ay0 = 20, ax1 = 1010, ay1 = 620, gap = 8;
  for (int n = 1; n <= TSV_TILES_MAX; n++) {
    double t[TSV_TILES_MAX][4];
    int rows = 0;
    assert_int_equal(tsv_layout_grid(ax0, ay0, ax1, ay1, n, gap, t, &rows), want_cols[n]);
    assert_int_equal(rows, want_rows[n]);
    const double w = (ax1 - ax0 - (want_cols[n] + 1) * gap) / want_cols[n];
    const double h = (ay1 - ay0 - (want_rows[n] + 1) * gap) / want_rows[n];
    for (int i = 0; i < n; i++) {
      assert_near(t[i][2] - t[i][0], w, 1e-9);
      assert_near(t[i][3] - t[i][1], h, 1e-9);
      assert_true(t[i][0] >= ax0 + gap - 1e-9 && t[i][2] <= ax1 - gap + 1e-9);
      assert_true(t[i][1] >= ay0 + gap - 1e-9 && t[i][3] <= ay1 - gap + 1e-9);
      for (int j = 0; j < i; j++) { /* apart by the gap at least, one way or the other */
        const double dx = fmax(t[i][0] - t[j][2], t[j][0] - t[i][2]), dy = fmax(t[i][1] - t[j][3], t[j][1] - t[i][3]);
        assert_true(fmax(dx, dy) >= gap - 1e-9);
      }
    }
    assert_true(t[0][0] < t[n - 1][0] + 1e-9 && t[0][3] >= t[n - 1][3] - 1e-9); /* from the top left */
  }
  double t[TSV_TILES_MAX][4];
  int rows = 0;
  assert_int_equal(tsv_layout_grid(ax0, ay0, ax1, ay1, 0, gap, t, &rows), 0);
  assert_int_equal(tsv_layout_grid(ax0, ay0, ax1, ay1, TSV_TILES_MAX + 1, gap, t, &rows), 0);
  assert_int_equal(tsv_layout_grid(0, 0, 20, 20, 4, 8, t, &rows), 0); /* no room for the gaps */
}

/* the compare grid on real runs: one tile a case inside the frame and clear of every panel, one
 * scale in every tile (the scale bar's too), each case's whole path inside its tile below its label,
 * and the scene's tiles (the renderer's cameras and clip rectangles) the same, their world parts
 * one after another */
static void grid_tiles_frame_each_path_at_one_scale(void **st)
{
  (void)st;
  static const int sizes[3][2] = { { 640, 360 }, { 1280, 720 }, { 1920, 1080 } };
  const ts_trajectory *ctr[4] = { &tr_lc, &tr_rto, &tr_lc, &tr_rto };
  const ts_model *cm[4] = { &lc, &rto, &lc, &rto };
  const ts_outline *co[4] = { &o, &o, &o, &o };
  const char *cn[4] = { "lc", "rto", "lc again", "rto again" };
  for (int z = 0; z < 3; z++)
    for (int charts = 0; charts < 2; charts++) {
      tsv_view v = { 0 };
      v.width = sizes[z][0];
      v.height = sizes[z][1];
      v.ncompare = 4;
      v.compare_grid = 1;
      v.compare_traj = ctr;
      v.compare_model = cm;
      v.compare_outline = co;
      v.compare_name = cn;
      v.ncharts = charts ? 2 : 0;
      v.charts[0] = TS_F_vx;
      v.charts[1] = TS_F_r;
      tsv_frames f;
      tsv_frames_init(&f, &lc, &o, &tr_lc, &v);
      assert_int_equal(f.ntiles, 4);
      const double fs = tsv_hud_text_px(v.width, v.height), lh = tsv_frames_tile_label_px(fs);
      for (int j = 0; j < 4; j++) {
        assert_true(f.tile_cam[j].mpp == f.tile_cam[0].mpp);
        assert_true(f.tile[j][0] >= f.free[0] && f.tile[j][2] <= f.free[2] && f.tile[j][1] >= f.free[1] &&
                    f.tile[j][3] <= f.free[3]);
        for (size_t i = 0; i < ctr[j]->n; i++) {
          double px, py;
          tsv_camera_to_px(&f.tile_cam[j], ctr[j]->s[i].s.x, ctr[j]->s[i].s.y, &px, &py);
          if (!(px >= f.tile[j][0] && px <= f.tile[j][2] && py >= f.tile[j][1] && py <= f.tile[j][3] - lh))
            fail_msg("%dx%d case %d t %g: (%.0f, %.0f) outside its tile", v.width, v.height, j, ctr[j]->s[i].s.t, px,
                     py);
        }
      }
      /* the longest path (rto) sets the scale: its tile is filled across, within the 10 % margin */
      double lo = 1e300, hi = -1e300;
      for (size_t i = 0; i < tr_rto.n; i++) {
        double px, py;
        tsv_camera_to_px(&f.tile_cam[1], tr_rto.s[i].s.x, tr_rto.s[i].s.y, &px, &py);
        lo = fmin(lo, px);
        hi = fmax(hi, px);
      }
      assert_true(hi - lo > 0.75 * (f.tile[1][2] - f.tile[1][0]));
      tsv_scene sc;
      tsv_scene_init(&sc);
      const double times[3] = { 5.0, 25.0, 59.0 };
      for (int i = 0; i < 3; i++) {
        assert_int_equal(tsv_frames_build(&f, times[i], &sc), 0);
        check_frame(&sc, "grid", times[i]);
        assert_int_equal(sc.ntiles, 4);
        assert_true(sc.cam.mpp == f.tile_cam[0].mpp); /* the scale bar's scale */
        assert_int_equal(count(&sc, "scale"), 1);
        size_t w = 0;
        for (int j = 0; j < 4; j++) {
          assert_true(fabs(sc.tile[j].x0 - f.tile[j][0]) <= 0.5 && fabs(sc.tile[j].y1 - f.tile[j][3]) <= 0.5);
          assert_true(sc.tile[j].cam.mpp == f.tile_cam[0].mpp);
          assert_true(sc.tile[j].world0 == w && sc.tile[j].world1 > w);
          w = sc.tile[j].world1;
        }
        assert_true(w == sc.world.n);
      }
      tsv_scene_free(&sc);
    }
}

/* 1 if the rectangle b comes within d pixels of the segment (x0, y0) .. (x1, y1) */
static int near_segment(const tsv_box *b, double x0, double y0, double x1, double y1, double d)
{
  for (int i = 0; i <= 200; i++) {
    const double x = x0 + (x1 - x0) * i / 200.0, y = y0 + (y1 - y0) * i / 200.0;
    const double dx = fmax(fmax(b->x0 - x, x - b->x1), 0.0), dy = fmax(fmax(b->y0 - y, y - b->y1), 0.0);
    if (hypot(dx, dy) < d)
      return 1;
  }
  return 0;
}

/* the stop label of a braking run and of the 90 deg fillet: beside its bar, never on it, on a gear's
 * friction ring or arrow, or on the aircraft, at every size, in the follow and overview cameras,
 * before, at and after the stop (the aircraft at rest on the bar) */
static void stop_label_keeps_off_its_bar_and_the_marks(void **st)
{
  (void)st;
  static const int sizes[4][2] = { { 640, 360 }, { 1280, 720 }, { 1920, 1080 }, { 3840, 2160 } };
  static const ts_camera_mode cams[2] = { TS_CAMERA_FOLLOW, TS_CAMERA_OVERVIEW };
  ts_model fil;
  ts_trajectory tr_fil;
  tt_scenario_model("scenarios/taxiway_90_fillet.ini", &fil);
  simulate(&fil, &tr_fil);
  const ts_model *ms[2] = { &rto, &fil };
  const ts_trajectory *trs[2] = { &tr_rto, &tr_fil };
  for (int r = 0; r < 2; r++) {
    ts_stats stt;
    ts_stats_init(&stt);
    for (size_t i = 0; i < trs[r]->n; i++)
      ts_stats_add(&stt, &trs[r]->s[i]);
    assert_true(stt.t_stop > 0);
    const double times[5] = { 0.6 * stt.t_stop, stt.t_stop - 2.0, stt.t_stop - 0.5, stt.t_stop,
                              trs[r]->s[trs[r]->n - 1].s.t };
    for (int z = 0; z < 4; z++)
      for (int k = 0; k < 2; k++) {
        tsv_view v = { 0 };
        v.width = sizes[z][0];
        v.height = sizes[z][1];
        v.camera = cams[k];
        v.title = "stop";
        v.ncharts = 4;
        v.charts[0] = TS_F_delta;
        v.charts[1] = TS_F_r;
        v.charts[2] = TS_F_alpha_n;
        v.charts[3] = TS_F_vx;
        v.stop = 1;
        v.stop_t = stt.t_stop;
        v.stop_distance = stt.stop_distance;
        tsv_frames f;
        tsv_frames_init(&f, ms[r], &o, trs[r], &v);
        tsv_scene sc;
        tsv_scene_init(&sc);
        const double fs = tsv_hud_text_px(v.width, v.height), ring = 1.1 * 0.9 * fs;
        for (int i = 0; i < 5; i++) {
          assert_int_equal(tsv_frames_build(&f, times[i], &sc), 0);
          const tsv_box *lab = NULL;
          for (int j = 0; j < sc.layout.n; j++)
            if (strcmp(sc.layout.box[j].what, "stop label") == 0)
              lab = &sc.layout.box[j];
          char what[96];
          snprintf(what, sizeof what, "%s %dx%d camera %d t %.1f", r ? "fillet" : "rto", v.width, v.height,
                   (int)v.camera, times[i]);
          /* its bar, as drawn: across the path at the stop, the runway's width, 4 px wide */
          ts_sample s;
          ts_trajectory_at(trs[r], stt.t_stop, &s);
          const double half = 0.5 * TSV_RUNWAY_WIDTH, cs = cos(s.s.psi), sn = sin(s.s.psi);
          double x0, y0, x1, y1;
          tsv_camera_to_px(&sc.cam, s.s.x + half * sn, s.s.y - half * cs, &x0, &y0);
          tsv_camera_to_px(&sc.cam, s.s.x - half * sn, s.s.y + half * cs, &x1, &y1);
          const double xm = 0.5 * (x0 + x1), ym = 0.5 * (y0 + y1);
          const int in_view = xm > 0.1 * v.width && xm < 0.9 * v.width && ym > 0.1 * v.height && ym < 0.9 * v.height;
          if (!lab && in_view)
            fail_msg("%s: no stop label", what);
          if (!lab)
            continue;
          if (near_segment(lab, x0, y0, x1, y1, 2.5))
            fail_msg("%s: the stop label (%.0f %.0f %.0f %.0f) is on its bar", what, lab->x0, lab->y0, lab->x1,
                     lab->y1);
          /* the gear's friction rings now, and the arrows and the aircraft */
          ts_sample now;
          ts_trajectory_at(trs[r], times[i], &now);
          for (int g = 0; g < TS_GEAR_COUNT && now.airborne < 0.5; g++) {
            tsv_gear_geom q;
            tsv_gear_geometry(ms[r], &now, (ts_gear_id)g, &f.scales, &q);
            double gx, gy;
            tsv_camera_to_px(&sc.cam, q.north, q.east, &gx, &gy);
            const double dx = fmax(fmax(lab->x0 - gx, gx - lab->x1), 0.0), dy = fmax(fmax(lab->y0 - gy, gy - lab->y1), 0.0);
            if (hypot(dx, dy) < ring + 1.5)
              fail_msg("%s: the stop label (%.0f %.0f %.0f %.0f) is on gear %d's ring", what, lab->x0, lab->y0,
                       lab->x1, lab->y1, g);
          }
          for (int j = 0; j < sc.layout.n; j++) {
            const tsv_box *b = &sc.layout.box[j];
            if ((b->kind & (TSV_BOX_MARK | TSV_BOX_AIRCRAFT)) && tsv_box_overlap(lab, b, 0.0))
              fail_msg("%s: the stop label overlaps %s", what, b->what);
          }
          check_frame(&sc, what, times[i]);
        }
        tsv_scene_free(&sc);
      }
  }
  ts_trajectory_free(&tr_fil);
}

int main(void)
{
  (void)cap_t;
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(panels_refuse_overlaps_and_labels_take_a_free_place),
    cmocka_unit_test(lane_change_frames_have_no_overlaps),
    cmocka_unit_test(rto_frames_have_no_overlaps),
    cmocka_unit_test(crosswind_frames_have_no_overlaps),
    cmocka_unit_test(overview_keeps_the_path_in_the_free_area),
    cmocka_unit_test(grid_tiles_are_equal_and_apart),
    cmocka_unit_test(grid_tiles_frame_each_path_at_one_scale),
    cmocka_unit_test(stop_label_keeps_off_its_bar_and_the_marks),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
