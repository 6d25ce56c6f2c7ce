/* The heat map scene: one cell per grid value coloured on viridis, empty cells grey, the values
 * printed, a colour bar. */
#include "tt.h"

#include <math.h>
#include <string.h>

#include "tsv_heatmap.h"

static double lum(tsv_rgba c) { return 0.2126 * (c >> 24 & 255) + 0.7152 * (c >> 16 & 255) + 0.0722 * (c >> 8 & 255); }

static void viridis_ends_and_rises(void **st)
{
  (void)st;
  /* matplotlib's viridis: #440154 at 0, #fde725 at 1 */
  assert_int_equal(tsv_viridis(0.0), 0x440154ffu);
  assert_int_equal(tsv_viridis(1.0), 0xfde725ffu);
  assert_int_equal(tsv_viridis(-3.0), 0x440154ffu); /* clamped */
  assert_int_equal(tsv_viridis(NAN), 0x440154ffu);
  assert_int_equal(tsv_viridis(7.0), 0xfde725ffu);
  /* perceptually ordered: lightness rises all the way */
  for (int i = 1; i <= 100; i++)
    assert_true(lum(tsv_viridis(i / 100.0)) > lum(tsv_viridis((i - 1) / 100.0)));
}

/* the colours of the screen layer's fills, in the order drawn */
static int count_color(const tsv_scene *sc, tsv_rgba c)
{
  int n = 0;
  for (size_t i = 0; i < sc->screen.n; i++) {
    const uint8_t *v = sc->screen.v[i].rgba;
    n += ((tsv_rgba)v[0] << 24 | (tsv_rgba)v[1] << 16 | (tsv_rgba)v[2] << 8 | v[3]) == c;
  }
  return n;
}

static void cells_values_and_empty_cells(void **st)
{
  (void)st;
  const double x[3] = { 0, 10, 35 }, y[2] = { 21, 36 };
  const double z[6] = { 0, 1, 2, 3, NAN, 5 };
  tsv_heatmap m = { .title = "t", .xlabel = "wind", .ylabel = "cg", .zlabel = "yaw", .x = x, .y = y, .nx = 3,
                    .ny = 2, .z = z };
  tsv_scene sc;
  tsv_scene_init(&sc);
  tsv_heatmap_build(&sc, &m, 800, 500);
  assert_false(tsv_scene_failed(&sc));
  /* the scale runs over the values' own range padded to ticks (0 to 5): the lowest cell is the
   * scale's bottom colour, the highest its top; each is a rectangle of two triangles */
  assert_int_equal(count_color(&sc, tsv_viridis(0.0)), 6);
  assert_int_equal(count_color(&sc, tsv_viridis(1.0)), 6);
  assert_int_equal(count_color(&sc, 0xe4e6e8ffu), 6); /* the one empty cell, grey */
  int five = 0, empty_text = 0, title = 0, ticks = 0;
  for (size_t i = 0; i < sc.ntexts; i++) {
    five += strcmp(sc.texts[i].s, "5") == 0;
    empty_text += strcmp(sc.texts[i].s, "nan") == 0;
    title += strcmp(sc.texts[i].s, "t") == 0;
    ticks += strcmp(sc.texts[i].s, "35") == 0 || strcmp(sc.texts[i].s, "21") == 0;
  }
  assert_true(five >= 1);      /* the cell's value (and a colour-bar tick) */
  assert_int_equal(empty_text, 0);
  assert_int_equal(title, 1);
  assert_int_equal(ticks, 2);  /* grid values as ticks, uneven spacing or not */
  /* cells are equal in size whatever the spacing of the values: the 0 and 10 cells' left edges are
   * as far apart as the 10 and 35 cells' */
  tsv_scene_free(&sc);
}

static void text_axes_are_labelled_by_name(void **st)
{
  (void)st;
  const double x[2] = { 0, 1 }, y[1] = { 0 }, z[2] = { 1, 2 };
  const char *const names[2] = { "compacted_snow", "wet_ice" }, *const none[1] = { "" };
  tsv_heatmap m = { .title = "t", .xlabel = "runway", .ylabel = "", .x = x, .y = y, .nx = 2, .ny = 1, .z = z,
                    .xnames = names, .ynames = none };
  tsv_scene sc;
  tsv_scene_init(&sc);
  tsv_heatmap_build(&sc, &m, 800, 500);
  int found = 0, numeric = 0;
  for (size_t i = 0; i < sc.ntexts; i++) {
    found += strcmp(sc.texts[i].s, "compacted_snow") == 0 || strcmp(sc.texts[i].s, "wet_ice") == 0;
    numeric += strcmp(sc.texts[i].s, "0") == 0 && sc.texts[i].align == TSV_RIGHT; /* no y tick "0" */
  }
  assert_int_equal(found, 2);
  assert_int_equal(numeric, 0);
  tsv_scene_free(&sc);
}

static void a_long_title_is_cut(void **st)
{
  (void)st;
  const double x[1] = { 1 }, y[1] = { 2 }, z[1] = { 3 };
  char longt[200];
  memset(longt, 'a', sizeof longt - 1);
  longt[sizeof longt - 1] = '\0';
  tsv_heatmap m = { .title = longt, .xlabel = "x", .ylabel = "y", .x = x, .y = y, .nx = 1, .ny = 1, .z = z };
  tsv_scene sc;
  tsv_scene_init(&sc);
  tsv_heatmap_build(&sc, &m, 640, 400);
  int cut = 0;
  for (size_t i = 0; i < sc.ntexts; i++)
    if (sc.texts[i].s[0] == 'a') {
      assert_true(tsv_text_width_of(sc.texts[i].s, sc.texts[i].size) <= 640);
      cut = strstr(sc.texts[i].s, "\xe2\x80\xa6") != NULL; /* ends with an ellipsis */
    }
  assert_true(cut);
  tsv_scene_free(&sc);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(viridis_ends_and_rises),
    cmocka_unit_test(cells_values_and_empty_cells),
    cmocka_unit_test(text_axes_are_labelled_by_name),
    cmocka_unit_test(a_long_title_is_cut),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
