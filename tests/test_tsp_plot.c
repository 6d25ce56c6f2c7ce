/* The paper-style figures: nine PNG files of the requested size. */
#include "tt.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tso_png.h"
#include "tsp_plot.h"

static void nine_figures(void **st)
{
  (void)st;
  static tsc_scenario sc[2];
  tsc_error e;
  if (tsc_scenario_load(tt_source("scenarios/lane_change_heavy_fwd.ini"), NULL, &sc[0], &e) != 0
      || tsc_scenario_load(tt_source("scenarios/lane_change_light_rwd.ini"), NULL, &sc[1], &e) != 0)
    fail_msg("%s", e.msg);
  char dir[600], err[600];
  snprintf(dir, sizeof dir, "%s/figs", tt_tmpdir());
  assert_int_equal(tsp_plot_figures(sc, 2, dir, 320, 200, TSR_BACKEND_OSMESA, err, sizeof err), 0);
  static const char *const names[] = { "vx", "vy", "r", "psi", "xy", "delta", "alpha_n", "alpha_l", "alpha_r" };
  for (int i = 0; i < 9; i++) {
    char path[700];
    snprintf(path, sizeof path, "%s/%s.png", dir, names[i]);
    uint8_t *rgba;
    int w, h;
    if (tso_png_read(path, &rgba, &w, &h, err, sizeof err) != 0)
      fail_msg("%s", err);
    assert_int_equal(w, 320);
    assert_int_equal(h, 200);
    free(rgba);
  }
  assert_int_equal(tsp_plot_figures(sc, 2, "/proc/taxisim-no", 320, 200, TSR_BACKEND_OSMESA, err, sizeof err), -1);
  assert_non_null(strstr(err, "cannot create the folder"));
}

int main(void)
{
  const struct CMUnitTest tests[] = { cmocka_unit_test(nine_figures) };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
