#include "tt.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ts_utf8.h"
#include "tsv_scene.h"

static void stroke_is_two_triangles_with_a_faded_rim(void **st)
{
  (void)st;
  tsv_layer l = { 0 };
  l.unit_per_px = 0.5;                    /* metres per pixel */
  tsv_stroke(&l, 0, 0, 10, 0, 4.0, 0x11223344u);
  assert_int_equal(l.n, 6);
  /* half width 2 px plus 1 px of fade = 3 px = 1.5 m either side; square caps of 1 m */
  double ymax = 0, xmin = 0;
  for (size_t i = 0; i < l.n; i++) {
    ymax = fmax(ymax, fabs(l.v[i].y));
    xmin = fmin(xmin, l.v[i].x);
    assert_near(fabs(l.v[i].d), 3.0, 1e-6);
    assert_near(l.v[i].hw, 2.0, 1e-6);
    assert_true(l.v[i].u < 0);
    assert_int_equal(l.v[i].rgba[0], 0x11);
    assert_int_equal(l.v[i].rgba[3], 0x44);
  }
  assert_near(ymax, 1.5, 1e-6);
  assert_near(xmin, -1.0, 1e-6);
  /* a layer of a larger frame draws its strokes wider by its line scale (the fade stays 1 px) */
  l.n = 0;
  l.line_scale = 1.5;
  tsv_stroke(&l, 0, 0, 10, 0, 4.0, 0x11223344u);
  for (size_t i = 0; i < l.n; i++) {
    assert_near(l.v[i].hw, 3.0, 1e-6);
    assert_near(fabs(l.v[i].d), 4.0, 1e-6);
  }
  free(l.v);
}

static void convex_fill_is_a_fan(void **st)
{
  (void)st;
  tsv_layer l = { 0 };
  l.unit_per_px = 1;
  const double xs[5] = { 0, 2, 3, 2, 0 }, ys[5] = { 0, 0, 1, 2, 2 };
  tsv_convex(&l, xs, ys, 5, 0xffffffffu);
  assert_int_equal(l.n, 9);
  for (size_t i = 0; i < l.n; i++)
    assert_true(l.v[i].hw >= TSV_FILL);
  free(l.v);
}

static void arc_runs_between_its_bearings(void **st)
{
  (void)st;
  tsv_layer l = { 0 };
  l.unit_per_px = 0.01;
  tsv_arc(&l, 0, 0, 10, 0.0, TS_PI / 2, 2.0, 0xffffffffu);  /* north to east, radius 10 */
  assert_true(l.n >= 6);
  for (size_t i = 0; i < l.n; i++) {
    const double r = hypot(l.v[i].x, l.v[i].y);
    assert_true(r > 10 - 0.03 && r < 10 + 0.03);  /* within the stroke's 3 px */
    assert_true(l.v[i].x > -0.04 && l.v[i].y > -0.04);
  }
  free(l.v);
}

static void text_items(void **st)
{
  (void)st;
  tsv_scene sc;
  tsv_scene_init(&sc);
  tsv_text *t = tsv_text_add(&sc, TSV_SCREEN, 10, 20, 16, TSV_RIGHT, 0xff0000ffu, "V %5.2f m/s", 12.3456);
  assert_non_null(t);
  assert_string_equal(t->s, "V 12.35 m/s");
  assert_int_equal(sc.ntexts, 1);
  assert_near(tsv_text_width(10, 16), 10 * 0.6021 * 16, 1e-9);
  tsv_scene_clear_frame(&sc);
  assert_int_equal(sc.ntexts, 0);
  tsv_scene_free(&sc);
}

/* captions are UTF-8: measured and cut by characters, never inside one, with an ellipsis to say so */
static void text_is_measured_and_cut_by_characters(void **st)
{
  (void)st;
  const char *greek = "\xce\xb4 = 10\xc2\xb0 \xe2\x86\x92 ok"; /* "δ = 10° → ok": 12 characters, 16 bytes */
  assert_near(tsv_text_width_of(greek, 10), tsv_text_width(12, 10), 1e-12);
  char buf[TSV_TEXT_BYTES];
  assert_string_equal(tsv_text_fit(buf, sizeof buf, greek, 12), greek);
  assert_string_equal(tsv_text_fit(buf, sizeof buf, greek, 8), "\xce\xb4 = 10\xc2\xb0\xe2\x80\xa6");
  assert_string_equal(tsv_text_fit(buf, sizeof buf, greek, 1), "\xe2\x80\xa6");
  assert_string_equal(tsv_text_fit(buf, sizeof buf, greek, 0), "");
  /* a buffer too small for the next character stops before it, still whole */
  char small[5];
  tsv_text_fit(small, sizeof small, greek, 100);
  assert_string_equal(small, "\xce\xb4 =");
  /* a formatted text longer than its storage is cut at a character, with an ellipsis */
  tsv_scene sc;
  tsv_scene_init(&sc);
  char longs[400] = "";
  for (int i = 0; i < 150; i++)
    strcat(longs, "\xce\xb1"); /* 150 alphas, 300 bytes */
  const tsv_text *t = tsv_text_add(&sc, TSV_SCREEN, 0, 0, 10, TSV_LEFT, 0xffffffffu, "%s", longs);
  assert_true(strlen(t->s) < TSV_TEXT_BYTES);
  const size_t n = strlen(t->s);
  assert_string_equal(t->s + n - 3, "\xe2\x80\xa6");
  for (size_t i = 0; i + 3 < n; i += 2)
    assert_memory_equal(t->s + i, "\xce\xb1", 2);
  tsv_scene_free(&sc);
}

/* a name cut in the middle keeps its end: two names with a common prefix still differ */
static void names_are_cut_in_the_middle(void **st)
{
  (void)st;
  char a[TSV_TEXT_BYTES], b[TSV_TEXT_BYTES];
  const char *n1 = "engine_failure_takeoff", *n2 = "engine_failure_takeoff_no_rudder";
  assert_string_equal(tsv_text_fit_middle(a, sizeof a, n1, 22), n1);   /* it fits: whole */
  assert_string_equal(tsv_text_fit_middle(b, sizeof b, n2, 19), "engine_fa\xe2\x80\xa6no_rudder");
  assert_int_equal(ts_utf8_chars(b), 19);
  for (size_t k = 4; k <= 21; k++) {   /* at every length the legend and tiles use, the two differ */
    tsv_text_fit_middle(a, sizeof a, n1, k);
    tsv_text_fit_middle(b, sizeof b, n2, k);
    assert_int_equal(ts_utf8_chars(a), k);
    assert_int_equal(ts_utf8_chars(b), k);
    assert_string_not_equal(a, b);
  }
  assert_string_equal(tsv_text_fit_middle(a, sizeof a, n2, 6), "en\xe2\x80\xa6" "der");
  /* UTF-8: by characters, never inside one */
  assert_string_equal(tsv_text_fit_middle(a, sizeof a, "\xce\xb1\xce\xb2\xce\xb3\xce\xb4\xce\xb5", 4),
                      "\xce\xb1\xe2\x80\xa6\xce\xb4\xce\xb5");
  assert_string_equal(tsv_text_fit_middle(a, sizeof a, n2, 2), "e\xe2\x80\xa6");   /* too short: the plain cut */
  char small[8];   /* a buffer too small for the middle cut: the plain one, whole characters */
  assert_string_equal(tsv_text_fit_middle(small, sizeof small, n2, 12), "engi\xe2\x80\xa6");
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(stroke_is_two_triangles_with_a_faded_rim),
    cmocka_unit_test(convex_fill_is_a_fan),
    cmocka_unit_test(arc_runs_between_its_bearings),
    cmocka_unit_test(text_items),
    cmocka_unit_test(text_is_measured_and_cut_by_characters),
    cmocka_unit_test(names_are_cut_in_the_middle),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
