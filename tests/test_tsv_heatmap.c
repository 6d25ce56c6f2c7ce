#include "tt.h"

#include <math.h>
#include <string.h>

#include "tsv_heatmap.h"

/* the scale's ends are viridis' ends; its brightness rises from low to high */
static void scale_is_ordered(void **st)
{
  (void)st;
  assert_true(tsv_heatmap_color(0.0) == 0x440154ffu);
  assert_true(tsv_heatmap_color(1.0) == 0xfde725ffu);
  assert_true(tsv_heatmap_color(-3.0) == tsv_heatmap_color(0.0));
  assert_true(tsv_heatmap_color(NAN) == tsv_heatmap_color(0.0));
  double last = -1;
  for (int k = 0; k <= 20; k++) {
    const tsv_rgba c = tsv_heatmap_color(k / 20.0);
    /* Rec. 709 luma */
    const double l = 0.2126 * (c >> 24 & 0xff) + 0.7152 * (c >> 16 & 0xff) + 0.0722 * (c >> 8 & 0xff);
    assert_true(l > last);
    last = l;
  }
}

static int has_text(const tsv_scene *sc, const char *s)
{
  for (size_t i = 0; i < sc->ntexts; i++)
    if (strcmp(sc->texts[i].s, s) == 0)
      return 1;
  return 0;
}

/* the lowest cell is the low colour, the highest the high one, a missing one grey; labels there */
static void cells_coloured_by_value(void **st)
{
  (void)st;
  const double x[3] = { 40000, 50000, 60000 }, y[2] = { 20, 30 };
  const double z[6] = { 1, 2, 3, 4, NAN, 7 };
  const tsv_heatmap hm = { "title", "mass", "cg", "r", 3, 2, x, y, z };
  tsv_scene sc;
  tsv_scene_init(&sc);
  tsv_heatmap_build(&sc, &hm, 800, 500);
  assert_false(tsv_scene_failed(&sc));
  int low = 0, high = 0, none = 0;
  for (size_t i = 0; i < sc.screen.n; i++) {
    const uint8_t *c = sc.screen.v[i].rgba;
    const tsv_rgba v = (tsv_rgba)c[0] << 24 | (tsv_rgba)c[1] << 16 | (tsv_rgba)c[2] << 8 | c[3];
    low += v == tsv_heatmap_color(0.0);
    high += v == tsv_heatmap_color(1.0);
    none += v == TSV_HEATMAP_NONE;
  }
  assert_true(low >= 6 && high >= 6 && none >= 6);   /* two triangles a cell at least */
  assert_true(has_text(&sc, "40000") && has_text(&sc, "60000") && has_text(&sc, "30"));
  assert_true(has_text(&sc, "1") && has_text(&sc, "7"));   /* the colour bar's range */
  assert_true(has_text(&sc, "title") && has_text(&sc, "mass"));
  tsv_scene_free(&sc);
}

int main(void)
{
  const struct CMUnitTest tests[] = { cmocka_unit_test(scale_is_ordered), cmocka_unit_test(cells_coloured_by_value) };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
