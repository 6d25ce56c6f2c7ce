#include "tt.h"

#include <math.h>
#include <string.h>

#include "tsv_plot.h"

static void axes_end_on_ticks(void **st)
{
  (void)st;
  double a0, a1, step;
  tsv_plot_axis(-12.7, 11.4, &a0, &a1, &step);   /* 24.1 / 6 -> a 5 step */
  assert_near(step, 5.0, 1e-12);
  assert_near(a0, -15.0, 1e-12);
  assert_near(a1, 15.0, 1e-12);
  tsv_plot_axis(0.0, 30.0, &a0, &a1, &step);
  assert_near(step, 5.0, 1e-12);
  assert_near(a0, 0.0, 1e-12);
  assert_near(a1, 30.0, 1e-12);
  tsv_plot_axis(3.0, 3.0, &a0, &a1, &step);      /* a constant still gets an axis */
  assert_true(a1 > a0);
}

static void lines_labels_and_equal_aspect(void **st)
{
  (void)st;
  const double x[3] = { 0, 100, 200 }, y[3] = { 0, 50, 100 };
  tsv_plot p = { .title = "title", .xlabel = "east Y [m]", .ylabel = "north X [m]",
                 .s = { { x, y, 3, 0xff0000ffu, "case one" } }, .ns = 1, .equal_aspect = 1 };
  tsv_scene sc;
  tsv_scene_init(&sc);
  tsv_plot_build(&sc, &p, 800, 500);
  int title = 0, xlabel = 0, legend = 0;
  for (size_t i = 0; i < sc.ntexts; i++) {
    title |= strcmp(sc.texts[i].s, "title") == 0;
    xlabel |= strcmp(sc.texts[i].s, "east Y [m]") == 0;
    legend |= strcmp(sc.texts[i].s, "case one") == 0;
  }
  assert_true(title && xlabel && legend);
  /* the red line's ends: equal aspect means its slope on screen is the data's, 0.5 */
  double x0 = 1e9, y0 = 0, x1 = -1e9, y1 = 0;
  for (size_t i = 0; i < sc.screen.n; i++) {
    const tsv_vertex *v = &sc.screen.v[i];
    if (v->rgba[0] == 0xff && v->rgba[1] == 0 && v->rgba[2] == 0 && v->hw < 2.0f) {
      if (v->x < x0) { x0 = v->x; y0 = v->y; }
      if (v->x > x1) { x1 = v->x; y1 = v->y; }
    }
  }
  assert_near((y1 - y0) / (x1 - x0), 0.5, 0.02);
  tsv_scene_free(&sc);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(axes_end_on_ticks),
    cmocka_unit_test(lines_labels_and_equal_aspect),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
