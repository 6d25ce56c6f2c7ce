/* The swept-path plan: the pavement in the ground layer, the outline stamped once a second, the
 * tracks, the least-margin mark and its caption; framed to hold the whole path. */
#include "tt.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ts_pavement.h"
#include "ts_sim.h"
#include "tsv_swept.h"

static ts_pavement pv;

static void plans_a_run(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 60000, 30);
  ts_pavement_init(&pv);
  const double x[] = { 0, 1000 }, y[] = { 0, 0 };
  assert_int_equal(ts_pavement_add_strip(&pv, x, y, 2, 45, TS_AREA_RUNWAY, "09", 1), 0);
  assert_int_equal(ts_pavement_finish(&pv), 0);
  m.pavement = &pv;
  m.initial = (ts_state){ 0, 100, 0, 0, 10, 0, 0 };
  m.duration = 10;
  m.sample_rate = 10;
  ts_trajectory tr = { 0 };
  assert_int_equal(ts_trajectory_simulate(&m, &tr), 0);
  ts_outline o;
  tt_outline(&o);
  tsv_scene sc;
  tsv_scene_init(&sc);
  const tsv_swept_run run = { &m, &o, &tr, 0x3d8bffffu, "straight" };
  tsv_swept_build(&sc, &run, 1, 800, 600, 1.0);
  assert_false(tsv_scene_failed(&sc));
  assert_true(sc.ground.n > 0);
  /* 11 stamps (0..10 s) of every part, at least a triangle each, plus 8 tracks of 100 strokes */
  assert_true(sc.world.n >= (size_t)(11 * o.nparts * 3 + 8 * 100 * 6));
  /* the path and half the span plus 10 m either side fit in 90 % of the width, 85 % of the height */
  double x0, x1, y0, y1;
  ts_trajectory_bounds(&tr, &x0, &x1, &y0, &y1);
  assert_true(sc.cam.mpp * 600 * 0.85 >= (x1 - x0) + 2 * (17.05 + 10) - 1e-6);
  assert_true(sc.cam.mpp * 800 * 0.9 >= (y1 - y0) + 2 * (17.05 + 10) - 1e-6);
  assert_near(sc.cam.cx, 0.5 * (x0 + x1), 1e-9);
  /* the caption names the least margin: on the centre line the mains', 22.5 - 4.475 m */
  int found = 0;
  for (size_t i = 0; i < sc.ntexts; i++) {
    const char *p = strstr(sc.texts[i].s, "least margin ");
    if (p) {
      found = 1;
      assert_near(strtod(p + 13, NULL), 22.5 - 4.475, 0.006);   /* printed to 0.01 m */
      /* on a dark backing that covers the line (the pavement's edges ran through it) */
      const double tx = sc.texts[i].x, ty = sc.texts[i].y, tw = tsv_text_width_of(sc.texts[i].s, sc.texts[i].size);
      int backed = 0;
      for (size_t v = 0; v + 5 < sc.screen.n && !backed; v += 6) {
        const tsv_vertex *q = &sc.screen.v[v];
        double qx0 = 1e9, qx1 = -1e9, qy0 = 1e9, qy1 = -1e9;
        for (int k = 0; k < 6; k++) {
          qx0 = fmin(qx0, q[k].x); qx1 = fmax(qx1, q[k].x);
          qy0 = fmin(qy0, q[k].y); qy1 = fmax(qy1, q[k].y);
        }
        backed = q[0].rgba[3] >= 0xc0 && q[0].rgba[0] < 0x30 && qx0 <= tx && qx1 >= tx + tw && qy0 <= ty && qy1 >= ty + 0.7 * sc.texts[i].size;
      }
      assert_true(backed);
    }
  }
  assert_true(found);
  tsv_scene_free(&sc);
  ts_trajectory_free(&tr);
}

int main(void)
{
  const struct CMUnitTest tests[] = { cmocka_unit_test(plans_a_run) };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
