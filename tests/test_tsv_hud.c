#include "tt.h"

#include <math.h>
#include <string.h>

#include "tsv_hud.h"

static int has_text(const tsv_scene *sc, const char *needle)
{
  for (size_t i = 0; i < sc->ntexts; i++)
    if (strstr(sc->texts[i].s, needle))
      return 1;
  return 0;
}

static void hud_shows_values_with_units(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 62400, 21);
  ts_sample s = { 0 };
  s.s = (ts_state){ 12.5, 0, 0, 28.4 * TT_DEG, 12.12, -0.249, 9.66 * TT_DEG };
  s.delta = 10 * TT_DEG;
  s.thrust_left = s.thrust_right = 17100;
  tsv_scene sc;
  tsv_scene_init(&sc);
  sc.cam = (tsv_camera){ 0, 0, 0, 0.1, 1280, 720 };
  s.throttle_left = s.throttle_right = 0.182;
  tsv_hud_info in = { "lane_change", &m, &s, { 0.5, 10e3 }, 10.0, 0.5, 0, 0, 0, 0, 0, 0 };
  tsv_hud_draw(&sc, &in);
  const char *want[] = { "lane_change  0.5x", "12.50 s", "12.12 m/s", "-0.249 m/s", "9.66 deg/s", "28.4 deg",
                         "10.0 deg", "17.1 kN 18.2 %", "62400 kg", "21.0 % MAC", "travel in 0.5 s",
                         "10 kN per m", "10 m", "grid 10 m", "runway dry  RWYCC 6", "N" };
  for (size_t i = 0; i < sizeof want / sizeof want[0]; i++)
    if (!has_text(&sc, want[i]))
      fail_msg("no HUD text '%s'", want[i]);
  /* aviation units: kt and ft, labelled; 12.12 m/s = 23.56 kt; 0.14 of the 128 m view is 58.8 ft, whose
   * 1-2-5 floor is 50 ft */
  tsv_scene_clear_frame(&sc);
  in.aviation_units = 1;
  in.grid = 3.048;
  in.scales.n_per_m = 2000.0 / TSV_FT; /* as tsv_frames_init sets it: a round number of N per ft */
  tsv_hud_draw(&sc, &in);
  const char *aviation[] = { "23.56 kt", "-0.484 kt", "50 ft", "grid 10 ft", "lateral tyre force (2 kN per ft)" };
  for (size_t i = 0; i < sizeof aviation / sizeof aviation[0]; i++)
    if (!has_text(&sc, aviation[i]))
      fail_msg("no aviation HUD text '%s'", aviation[i]);
  assert_false(has_text(&sc, "m/s"));
  assert_false(has_text(&sc, "per m)"));
  in.scales.n_per_m = 10e3;
  /* brakes: per main gear, force and slip; the autobrake and reverse; the friction use of each gear */
  tsv_scene_clear_frame(&sc);
  in.aviation_units = 0;
  in.brakes = 1;
  s.brake[TS_GEAR_LEFT] = 98700;
  s.brake[TS_GEAR_RIGHT] = 50000;
  s.slip[TS_GEAR_LEFT] = 0.13;
  s.use[TS_GEAR_LEFT] = 0.89;
  s.thrust_reverse = 48900;
  s.autobrake = 1;
  m.ctl.autobrake = TS_AUTOBRAKE_MAX;
  in.stop = 1;
  in.stop_t = 48.08;
  in.stop_distance = 1653.4;
  tsv_hud_draw(&sc, &in);
  const char *brakes[] = { "stop   1653 m at 48.1 s",        "brake L   98.7 kN slip 0.13", "brake R   50.0 kN",
                           "autobrake MAX  on  rev 48.9 kN", "friction use n 0.00 l 0.89",  "brake force, aft" };
  for (size_t i = 0; i < sizeof brakes / sizeof brakes[0]; i++)
    if (!has_text(&sc, brakes[i]))
      fail_msg("no brake HUD text '%s'", brakes[i]);
  /* the runway condition: RWYCC of the condition (ICAO RCAM), or the set friction */
  char buf[64];
  m.env.runway = TS_RWY_WET;
  assert_string_equal(tsv_hud_runway_text(buf, sizeof buf, &m), "runway wet  RWYCC 5");
  m.env.runway = TS_RWY_ICE;
  assert_string_equal(tsv_hud_runway_text(buf, sizeof buf, &m), "runway ice  RWYCC 1");
  m.env.friction = 0.3;
  assert_string_equal(tsv_hud_runway_text(buf, sizeof buf, &m), "runway ice  mu 0.30 (set)");
  assert_near(tsv_hud_text_px(1280, 720), 17.0, 0.0);
  assert_near(tsv_hud_text_px(320, 180), 7.0, 0.0);
  assert_near(tsv_hud_text_px(3840, 2160), 51.0, 0.0);
  assert_near(tsv_hud_text_px(1600, 1000), 24.0, 0.0); /* 16:10: by the height still */
  /* portrait and square: the em of the 16:10 frame of that width (720x450, 1000x625) */
  assert_near(tsv_hud_text_px(720, 1280), 11.0, 0.0);
  assert_near(tsv_hud_text_px(1000, 1000), 15.0, 0.0);
  assert_near(tsv_hud_text_px(1024, 768), 15.0, 0.0);
  /* strokes keep their weight: 1 up to 1280x720 (never thinner), 26/17 at 1080p, 3 at 4K */
  assert_near(tsv_hud_line_scale(640, 360), 1.0, 0.0);
  assert_near(tsv_hud_line_scale(1280, 720), 1.0, 0.0);
  assert_near(tsv_hud_line_scale(1920, 1080), 26.0 / 17.0, 1e-12);
  assert_near(tsv_hud_line_scale(3840, 2160), 3.0, 1e-12);
  tsv_scene_free(&sc);
}

/* a caption wider than the frame ends with an ellipsis inside the frame; one that fits is whole */
static void caption_fits_the_frame(void **st)
{
  (void)st;
  tsv_scene sc;
  tsv_scene_init(&sc);
  sc.cam = (tsv_camera){ 0, 0, 0, 0.1, 640, 360 };
  const char *fits = "\xce\xb4 10\xc2\xb0 \xe2\x86\x92 ok";
  tsv_hud_caption(&sc, fits, 0);
  assert_true(has_text(&sc, fits));
  tsv_scene_clear_frame(&sc);
  sc.cam.w = 320; /* a 63-character caption, the longest a scenario may give, is wider than 320 px */
  sc.cam.h = 180;
  const char *wide = "Lane change, heavy, forward CG: \xce\xb4 10\xc2\xb0 \xe2\x86\x92 r 9.7\xc2\xb0/s at 12 m/s";
  tsv_hud_caption(&sc, wide, 0);
  assert_int_equal(sc.ntexts, 1);
  const tsv_text *t = &sc.texts[0];
  const size_t n = strlen(t->s);
  assert_string_equal(t->s + n - 3, "\xe2\x80\xa6");
  assert_true(strncmp(t->s, wide, n - 3) == 0);
  assert_true(tsv_text_width_of(t->s, t->size) <= 320);
  tsv_scene_free(&sc);
}


/* A card keeps the frame's text size and breaks a long line at spaces rather than shrinking all its
 * text or cutting the line with an ellipsis (a 100-character description made the whole card 7 px
 * at 1280x720) */
static void card_breaks_long_lines_at_full_size(void **st)
{
  (void)st;
  tsv_scene sc;
  tsv_scene_init(&sc);
  sc.cam = (tsv_camera){ 0, 0, 0, 0.1, 1280, 720 };
  tsv_layout_reset(&sc.layout, 1280, 720);
  tsv_layout_reserve(&sc.layout, TSV_BOX_PANEL, "telemetry", 10, 400, 370, 710); /* a left column */
  static const char lines[4][TSV_TEXT_BYTES] = {
    "turn_180_runway45_fast",
    "The same 180 deg turn entered at 19 kt: the nose tyres skid and the aircraft leaves the runway, far side",
    "Airbus A319-100, CFM56-5B5/P", "from 10.0 m/s, 40 s" };
  assert_int_equal(tsv_hud_card(&sc, lines, 4), 1);
  const double fs = tsv_hud_text_px(1280, 720);
  int body = 0;
  char joined[512] = "";
  for (size_t i = 0; i < sc.ntexts; i++) {
    const tsv_text *t = &sc.texts[i];
    assert_null(strstr(t->s, "\xe2\x80\xa6"));        /* nothing cut */
    if (fabs(t->size - fs) < 1e-9) {                   /* a body line at the full size */
      body++;
      const char *p = t->s;
      while (*p == ' ')
        p++;
      if (strncmp(p, "The same", 8) == 0 || (joined[0] && strstr(lines[1], p) && !strstr(joined, p))) {
        if (joined[0])
          strcat(joined, " ");
        strcat(joined, p);
      }
    }
  }
  assert_true(body >= 4);                               /* 3 lines, the long one in two or more */
  assert_string_equal(joined, lines[1]);                /* every word, in order */
  tsv_scene_free(&sc);
}

static int has_box(const tsv_scene *sc, const char *what, tsv_box *out)
{
  for (int i = 0; i < sc->layout.n; i++)
    if (strcmp(sc->layout.box[i].what, what) == 0) {
      if (out)
        *out = sc->layout.box[i];
      return 1;
    }
  return 0;
}

/* Physics III in the HUD: the wind from its components (a wind from 090 blows towards 270 at any
 * heading), its panel under the north arrow only when the model has wind, the rudder, tiller and
 * pedals in display units, the nose-wheel command while the slew limit holds the wheel back, and
 * a failed engine's thrust marked */
/* with a [location] whose X axis points east (true bearing 090), the north arrow points to the
 * left of a north-up frame and the heading is the true one */
static void north_arrow_and_heading_are_true(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 62200, 25);
  ts_sample s = { 0 };
  tsv_scene sc;
  tsv_scene_init(&sc);
  sc.cam = (tsv_camera){ 0, 0, 0, 0.1, 1280, 720 };
  double nx[2] = { 0, 0 }, cx[2] = { 0, 0 };
  for (int k = 0; k < 2; k++) {
    tsv_hud_info in = { "n", &m, &s, { 0.2, 5e3 }, 10.0, 1.0, 0, 0, 0, 0, 0, k ? 90 * TT_DEG : 0.0 };
    tsv_scene_clear_frame(&sc);
    tsv_layout_reset(&sc.layout, 1280, 720);
    tsv_hud_draw(&sc, &in);
    tsv_box b = { 0 };
    assert_true(has_box(&sc, "north", &b));
    cx[k] = 0.5 * (b.x0 + b.x1);
    for (size_t i = 0; i < sc.ntexts; i++)
      if (strcmp(sc.texts[i].s, "N") == 0)
        nx[k] = sc.texts[i].x;
    assert_true(has_text(&sc, k ? "heading    90.0 deg" : "heading     0.0 deg"));
  }
  assert_near(nx[0], cx[0], 1e-9);  /* X is north: the N straight up */
  assert_true(nx[1] < cx[1] - 10.0); /* X is east: north is to the left */
  tsv_scene_free(&sc);
}

/* a take-off with rotation: the height and pitch in the telemetry, in feet with aviation units */
static void hud_shows_height_and_pitch_with_rotation(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 62200, 25);
  ts_sample s = { 0 };
  s.s = (ts_state){ 28.0, 1500, 0, 0, 80.0, 0, 0 };
  s.height = 10.668; /* 35 ft */
  s.pitch = 9.5 * TT_DEG;
  tsv_scene sc;
  tsv_scene_init(&sc);
  sc.cam = (tsv_camera){ 0, 0, 0, 0.1, 1280, 720 };
  tsv_hud_info in = { "to", &m, &s, { 0.2, 5e3 }, 10.0, 1.0, 0, 0, 0, 0, 0, 0 };
  tsv_hud_draw(&sc, &in); /* no rotation in the model: no height line */
  assert_false(has_text(&sc, "height"));
  m.ctl.rotate_speed = 73.3;
  tsv_scene_clear_frame(&sc);
  tsv_hud_draw(&sc, &in);
  assert_true(has_text(&sc, "height     10.7 m  pitch  9.5 deg"));
  in.aviation_units = 1;
  tsv_scene_clear_frame(&sc);
  tsv_hud_draw(&sc, &in);
  assert_true(has_text(&sc, "height       35 ft  pitch  9.5 deg"));
  tsv_scene_free(&sc);
}

static void hud_shows_wind_rudder_and_steering(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 62200, 25);
  const double W = 25 * 0.514444444444; /* 25 kt */
  ts_sample s = { 0 };
  for (int k = 0; k < 4; k++) {
    const double psi = (-40.0 + 30.0 * k) * TT_DEG, from = 90 * TT_DEG;
    s.s.psi = psi;
    s.headwind = W * cos(from - psi);
    s.crosswind = W * sin(from - psi);
    double speed, towards;
    assert_int_equal(tsv_hud_wind(&s, &speed, &towards), 1);
    assert_near(speed, W, 1e-12);
    assert_near(towards, 270 * TT_DEG, 1e-12);
  }
  /* a headwind on a heading of 120 deg: from 120, towards 300 */
  s = (ts_sample){ 0 };
  s.s.psi = 120 * TT_DEG;
  s.headwind = 5.0;
  double speed, towards;
  assert_int_equal(tsv_hud_wind(&s, &speed, &towards), 1);
  assert_near(towards, 300 * TT_DEG, 1e-12);
  s.headwind = 0.0;
  assert_int_equal(tsv_hud_wind(&s, &speed, &towards), 0);

  tsv_scene sc;
  tsv_scene_init(&sc);
  sc.cam = (tsv_camera){ 0, 0, 0, 0.1, 1280, 720 };
  s = (ts_sample){ 0 };
  s.s = (ts_state){ 20.0, 0, 0, 0, 46.0, -0.3, 0 };
  s.crosswind = W;
  s.thrust_left = s.thrust_right = 76200;
  s.throttle_left = s.throttle_right = 0.906;
  tsv_hud_info in = { "xw", &m, &s, { 0.2, 5e3 }, 10.0, 1.0, 1, 0, 0, 0, 0, 0 };
  /* calm model: no wind panel, no rudder line, no steering inputs */
  assert_int_equal(tsv_hud_has_wind(&m), 0);
  assert_int_equal(tsv_hud_has_rudder(&m), 0);
  tsv_hud_draw(&sc, &in);
  assert_false(has_box(&sc, "wind", NULL));
  assert_false(has_text(&sc, "rudder"));
  assert_false(has_text(&sc, "pedals"));
  assert_false(has_text(&sc, "cmd"));
  /* 25 kt from the right, left pedal: its rudder and the pedal-steering command */
  m.env.wind_speed = W;
  ts_schedule_constant(&m.ctl.pedals, -0.49);
  s.rudder = -14.7 * TT_DEG;
  s.pedals = -0.49;
  s.delta = -1.3 * TT_DEG;
  s.delta_cmd = -2.9 * TT_DEG;
  tsv_scene_clear_frame(&sc);
  tsv_hud_draw(&sc, &in);
  tsv_box wind, north;
  assert_true(has_box(&sc, "wind", &wind));
  assert_true(has_box(&sc, "north", &north));
  assert_true(wind.y1 <= north.y0);                    /* under the north arrow */
  assert_true(wind.x1 <= 1280 && wind.x0 >= 0.5 * 1280); /* on the right */
  for (int i = 0; i < sc.layout.n; i++)
    if (strcmp(sc.layout.box[i].what, "wind") != 0)
      assert_false(tsv_box_overlap(&wind, &sc.layout.box[i], 0.0));
  const char *want[] = { "wind", "25 kt", "rudder    -14.7 deg", "tiller      0.0 deg  pedals  -49 %",
                         "delta      -1.3 deg  cmd  -2.9" };
  for (size_t i = 0; i < sizeof want / sizeof want[0]; i++)
    if (!has_text(&sc, want[i]))
      fail_msg("no HUD text '%s'", want[i]);
  /* SI: 12.86 m/s shows as 13 m/s; a command the wheel has reached is not repeated */
  in.aviation_units = 0;
  s.delta_cmd = s.delta + 0.01 * TT_DEG;
  tsv_scene_clear_frame(&sc);
  tsv_hud_draw(&sc, &in);
  assert_true(has_text(&sc, "13 m/s"));
  assert_false(has_text(&sc, "cmd"));
  /* the left engine failed: its thrust marked, the other's setting still shown; castering wheel */
  s.engine_out_left = 1;
  s.thrust_left = 700;
  m.ctl.nws_off = 1;
  tsv_scene_clear_frame(&sc);
  tsv_hud_draw(&sc, &in);
  assert_true(has_text(&sc, "thrust L   0.7 kN failed"));
  assert_true(has_text(&sc, "thrust R  76.2 kN 90.6 %"));
  assert_true(has_text(&sc, "castering"));
  tsv_scene_free(&sc);
}

int main(void)
{
  const struct CMUnitTest tests[] = { cmocka_unit_test(hud_shows_values_with_units), cmocka_unit_test(caption_fits_the_frame),
                                      cmocka_unit_test(card_breaks_long_lines_at_full_size),
                                      cmocka_unit_test(hud_shows_wind_rudder_and_steering),
                                      cmocka_unit_test(hud_shows_height_and_pitch_with_rotation),
                                      cmocka_unit_test(north_arrow_and_heading_are_true) };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
