/* The renderer on hand-made scenes: pixels where they should be, identical across repeats and
 * backends, MSAA clamped, failures reported. */
#include "tt.h"

#include <stdlib.h>
#include <string.h>

#include "tsr_renderer.h"

enum { W = 64, H = 32 };

static void scene(tsv_scene *sc)
{
  tsv_scene_init(sc);
  sc->cam = (tsv_camera){ 0, 0, 0, 1.0, W, H };   /* 1 m per pixel, north up, centred */
  sc->clear = 0x204060ffu;
  sc->screen.unit_per_px = 1;
  sc->world.unit_per_px = 1;
  tsv_rect(&sc->screen, 0, 0, 8, 4, 0xff0000ffu);          /* bottom-left, pixels */
  tsv_rect(&sc->world, 10, 4, 20, 12, 0x00ff00ffu);       /* world: east 10..20, north 4..12 */
  tsv_stroke(&sc->world, -30, -10, 30, 10, 2.0, 0xffffff80u);
  tsv_text_add(sc, TSV_SCREEN, 2, H - 12, 10, TSV_LEFT, 0xffff00ffu, "Ag");
}

static uint8_t *render(tsr_backend b, int msaa, tsv_scene *sc, int *samples)
{
  char err[600];
  tsr_options o = { W, H, b, msaa, 0 };
  tsr_renderer *r = tsr_renderer_create(&o, err, sizeof err);
  if (!r)
    fail_msg("%s", err);
  uint8_t *px = malloc(W * H * 4);
  if (tsr_renderer_draw(r, sc, px, err, sizeof err) != 0)
    fail_msg("%s", err);
  if (samples)
    *samples = tsr_renderer_samples(r);
  tsr_renderer_destroy(r);
  return px;
}

static const uint8_t *at(const uint8_t *px, int x, int y) { return px + (y * W + x) * 4; } /* y from the bottom */

static void pixels_land_where_they_should(void **st)
{
  (void)st;
  tsv_scene sc;
  scene(&sc);
  uint8_t *px = render(TSR_BACKEND_OSMESA, 0, &sc, NULL);
  const uint8_t red[3] = { 255, 0, 0 }, green[3] = { 0, 255, 0 }, clear[3] = { 0x20, 0x40, 0x60 };
  assert_memory_equal(at(px, 3, 1), red, 3);           /* row 0 of the readback is the bottom */
  assert_memory_equal(at(px, 32 + 15, 16 + 8), green, 3);
  assert_memory_equal(at(px, 60, 2), clear, 3);
  /* text drew something yellowish near the top-left */
  int yellow = 0;
  for (int y = H - 14; y < H; y++)
    for (int x = 0; x < 20; x++)
      yellow += at(px, x, y)[0] > 150 && at(px, x, y)[1] > 150 && at(px, x, y)[2] < 120;
  assert_true(yellow > 5);
  free(px);
  tsv_scene_free(&sc);
}

static void same_frame_twice_and_on_both_backends(void **st)
{
  (void)st;
  tsv_scene sc;
  scene(&sc);
  uint8_t *a = render(TSR_BACKEND_OSMESA, 0, &sc, NULL);
  uint8_t *b = render(TSR_BACKEND_OSMESA, 0, &sc, NULL);
  uint8_t *c = render(TSR_BACKEND_EGL, 0, &sc, NULL);
  assert_memory_equal(a, b, W * H * 4);
  assert_memory_equal(a, c, W * H * 4);
  free(a);
  free(b);
  free(c);
  tsv_scene_free(&sc);
}


/* Triangles are culled only when wholly beyond one edge of the view: one whose corners are all
 * outside, on different sides, still covers the frame; one beyond the right edge draws nothing. */
static void culling_keeps_what_reaches_the_frame(void **st)
{
  (void)st;
  tsv_scene sc;
  tsv_scene_init(&sc);
  sc.cam = (tsv_camera){ 0, 0, 0, 1.0, W, H };
  sc.clear = 0x000000ffu;
  sc.world.unit_per_px = 1;
  tsv_tri(&sc.world, -500, -500, 500, -500, 0, 500, 0x00ff00ffu);     /* corners far outside */
  tsv_rect(&sc.world, W, -H, 3 * W, H, 0xff0000ffu);                 /* beyond the right edge */
  tsv_rect(&sc.world, W / 2 - 1.0, -4, W / 2 + 8.0, 4, 0x0000ffffu);  /* straddles the edge */
  uint8_t *px = render(TSR_BACKEND_OSMESA, 0, &sc, NULL);
  const uint8_t green[3] = { 0, 255, 0 }, blue[3] = { 0, 0, 255 };
  assert_memory_equal(at(px, 0, 0), green, 3);
  assert_memory_equal(at(px, W - 1, H - 1), green, 3);
  assert_memory_equal(at(px, W / 2 + 5, H / 2), green, 3);
  assert_memory_equal(at(px, W - 1, H / 2), blue, 3);
  free(px);
  tsv_scene_free(&sc);
}

static void msaa_is_clamped_to_the_limit(void **st)
{
  (void)st;
  tsv_scene sc;
  scene(&sc);
  int samples = 0;
  uint8_t *px = render(TSR_BACKEND_OSMESA, 16, &sc, &samples);
  assert_true(samples >= 1 && samples <= 16);   /* llvmpipe grants 4 */
  const uint8_t green[3] = { 0, 255, 0 };
  assert_memory_equal(at(px, 32 + 15, 16 + 8), green, 3);
  free(px);
  tsv_scene_free(&sc);
}

static void context_failure_names_the_backend(void **st)
{
  (void)st;
  setenv("GALLIUM_DRIVER", "swrast", 1);
  char err[600];
  tsr_options o = { W, H, TSR_BACKEND_OSMESA, 0, 0 };
  assert_null(tsr_renderer_create(&o, err, sizeof err));
  assert_non_null(strstr(err, "backend osmesa"));
  unsetenv("GALLIUM_DRIVER");
}

/* a minus sign at a small size, at every tenth of a pixel of height: never lost between two rows
 * of pixel centres (it was, in a heat map's "-6.35" at some heights) */
static void thin_glyphs_never_vanish(void **st)
{
  (void)st;
  enum { TW = 220, TH = 40 };
  tsv_scene sc;
  tsv_scene_init(&sc);
  sc.cam = (tsv_camera){ 0, 0, 0, 1.0, TW, TH };
  sc.clear = 0x000000ffu;
  sc.screen.unit_per_px = 1;
  for (int i = 0; i < 10; i++) /* 10 px text from a 15 px atlas: the bar is under a pixel high */
    tsv_text_add(&sc, TSV_SCREEN, 10 + 20 * i, 12 + 0.1 * i, 10, TSV_LEFT, 0xffffffffu, "-");
  char err[600];
  tsr_options o = { TW, TH, TSR_BACKEND_OSMESA, 0, 15 };
  tsr_renderer *r = tsr_renderer_create(&o, err, sizeof err);
  if (!r)
    fail_msg("%s", err);
  uint8_t *px = malloc(TW * TH * 4);
  if (tsr_renderer_draw(r, &sc, px, err, sizeof err) != 0)
    fail_msg("%s", err);
  for (int i = 0; i < 10; i++) {
    int brightest = 0;
    for (int y = 0; y < TH; y++)
      for (int x = 10 + 20 * i; x < 22 + 20 * i; x++)
        if (px[4 * (y * TW + x)] > brightest)
          brightest = px[4 * (y * TW + x)];
    if (brightest < 64)
      fail_msg("the minus at +%.1f px is lost (brightest %d)", 0.1 * i, brightest);
  }
  free(px);
  tsr_renderer_destroy(r);
  tsv_scene_free(&sc);
}

/* a line of text ends where the scene measures its end (tsv_text_width_of), at the em sizes of the
 * frames from 640x360 to 3840x2160: the scene sizes panels by it (at 26 px the glyphs advanced
 * 16 px instead of 15.65 and the compare legend's last digits ran past its panel's edge) */
static void text_ends_where_the_scene_measures_it(void **st)
{
  (void)st;
  enum { TW = 2000, TH = 80 };
  static const int sizes[4] = { 9, 17, 26, 51 };
  const char *line = "62200 kg CG 41.0 %  Vx 53.76  r  -5.25  psi  -43.0  MWil0";
  for (int k = 0; k < 4; k++) {
    tsv_scene sc;
    tsv_scene_init(&sc);
    sc.cam = (tsv_camera){ 0, 0, 0, 1.0, TW, TH };
    sc.clear = 0x000000ffu;
    sc.screen.unit_per_px = 1;
    tsv_text_add(&sc, TSV_SCREEN, 10, 20, sizes[k], TSV_LEFT, 0xffffffffu, "%s", line);
    char err[600];
    tsr_options o = { TW, TH, TSR_BACKEND_OSMESA, 0, sizes[k] };
    tsr_renderer *r = tsr_renderer_create(&o, err, sizeof err);
    if (!r)
      fail_msg("%s", err);
    uint8_t *px = malloc((size_t)TW * TH * 4);
    if (tsr_renderer_draw(r, &sc, px, err, sizeof err) != 0)
      fail_msg("%s", err);
    int last = -1;
    for (int y = 0; y < TH; y++)
      for (int x = 0; x < TW; x++)
        if (px[4 * (y * TW + x)] > 32 && x > last)
          last = x;
    const double end = 10 + tsv_text_width_of(line, sizes[k]);
    /* the last glyph ("0") stops short of its advance; it ends no further than the scene measured */
    if (last < 0 || last > end || last < end - 0.3 * sizes[k])
      fail_msg("at %d px the line ends at x %d, the scene measures %.1f", sizes[k], last, end);
    free(px);
    tsr_renderer_destroy(r);
    tsv_scene_free(&sc);
  }
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(pixels_land_where_they_should),
    cmocka_unit_test(culling_keeps_what_reaches_the_frame),
    cmocka_unit_test(same_frame_twice_and_on_both_backends),
    cmocka_unit_test(msaa_is_clamped_to_the_limit),
    cmocka_unit_test(thin_glyphs_never_vanish),
    cmocka_unit_test(text_ends_where_the_scene_measures_it),
    cmocka_unit_test(context_failure_names_the_backend),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
