/* Pavement geometry against closed forms: point in polygon, signed distance to the union's edge,
 * polygon and centreline+width forms alike, junctions, round joins, obstacles. */
#include "tt.h"

#include <math.h>
#include <string.h>

#include "ts_pavement.h"

static ts_pavement pv, pv2;

/* A runway 45 m wide from X = 0 to 1000 along Y = 0: margin = 22.5 - |y| inside, away from the ends */
static void rectangle_and_centreline_give_the_same_margins(void **st)
{
  (void)st;
  ts_pavement_init(&pv);
  const double rx[] = { 0, 1000, 1000, 0 }, ry[] = { -22.5, -22.5, 22.5, 22.5 };
  assert_int_equal(ts_pavement_add_ring(&pv, rx, ry, 4, TS_AREA_RUNWAY, 1), 0);
  assert_int_equal(ts_pavement_finish(&pv), 0);
  ts_pavement_init(&pv2);
  const double cx[] = { 0, 400, 1000 }, cy[] = { 0, 0, 0 };   /* an interior vertex: a round join */
  assert_int_equal(ts_pavement_add_strip(&pv2, cx, cy, 3, 45.0, TS_AREA_RUNWAY, "09/27", 1), 0);
  assert_int_equal(ts_pavement_finish(&pv2), 0);
  const double ys[] = { 0, 3.2, -10, 22.0, -22.4, 25, -40 };
  for (size_t i = 0; i < sizeof ys / sizeof ys[0]; i++)
    for (double x = 100; x <= 900; x += 150) {
      const double want = 22.5 - fabs(ys[i]);
      assert_near(ts_pavement_margin(&pv, x, ys[i]), want, 1e-9);
      assert_near(ts_pavement_margin(&pv2, x, ys[i]), want, 1e-9);
    }
  /* beyond the end: the distance to the end's edge, negative */
  assert_near(ts_pavement_margin(&pv, -5, 0), -5.0, 1e-9);
  assert_near(ts_pavement_margin(&pv2, 1003, 10), -3.0, 1e-9);
  assert_int_equal(ts_pavement_find_line(&pv2, TS_AREA_RUNWAY, "09/27"), 0);
  assert_int_equal(ts_pavement_find_line(&pv2, TS_AREA_TAXIWAY, "09/27"), -1);
}

/* A taxiway 15 m wide (x = -7.5..7.5) meeting the runway's side at y = 22.5: inside the junction the
 * margin is the distance to the union's edge, not to either piece's own edge */
static void a_junction_measures_to_the_union_edge(void **st)
{
  (void)st;
  ts_pavement_init(&pv);
  const double rx[] = { -500, 500, 500, -500 }, ry[] = { -22.5, -22.5, 22.5, 22.5 };
  const double tx[] = { -7.5, 7.5, 7.5, -7.5 }, ty[] = { 10, 10, 200, 200 };  /* overlaps the runway */
  assert_int_equal(ts_pavement_add_ring(&pv, rx, ry, 4, TS_AREA_RUNWAY, 1), 0);
  assert_int_equal(ts_pavement_add_ring(&pv, tx, ty, 4, TS_AREA_TAXIWAY, 2), 0);
  assert_int_equal(ts_pavement_finish(&pv), 0);
  /* on the runway's side line in the mouth of the taxiway: nearest edge is the taxiway corner region */
  assert_near(ts_pavement_margin(&pv, 0, 22.5), 7.5, 1e-9);
  /* just inside the taxiway, 3 m past the runway edge: 7.5 m to either taxiway edge */
  assert_near(ts_pavement_margin(&pv, 0, 25.5), 7.5, 1e-9);
  /* near the re-entrant corner (7.5, 22.5): distance to the corner point */
  assert_near(ts_pavement_margin(&pv, 10.5, 18.5), 4.0, 1e-9);
  assert_near(ts_pavement_margin(&pv, 10.5, 26.5), -3.0, 1e-9);
  assert_true(ts_pavement_contains(&pv, 0, 100));
  assert_false(ts_pavement_contains(&pv, 20, 100));
}

/* A 90 deg bend of a 20 m strip: the round join fills the outer corner to radius 10 (16-gon) */
static void a_bend_has_a_round_join(void **st)
{
  (void)st;
  ts_pavement_init(&pv);
  const double x[] = { 0, 100, 100 }, y[] = { 0, 0, 100 };
  assert_int_equal(ts_pavement_add_strip(&pv, x, y, 3, 20.0, TS_AREA_TAXIWAY, "A", 1), 0);
  assert_int_equal(ts_pavement_finish(&pv), 0);
  /* the outer corner (110, -10) is off the pavement; the 16-gon's vertex at 45 deg lies at r = 10 */
  assert_true(ts_pavement_margin(&pv, 110, -10) < 0);
  /* 6 m out from the join's centre towards its vertex at -45 deg: the two edges beside that vertex
   * have the apothem 10 cos(pi/16) and lie pi/16 off the ray, so the margin is (10 - 6) cos(pi/16) */
  assert_near(ts_pavement_margin(&pv, 100 + 6 * cos(-TS_PI / 4), 6 * sin(-TS_PI / 4)), 4.0 * cos(TS_PI / 16), 1e-9);
  /* the inner corner (90, 10): off the pavement diagonally from it, each edge is 3/sqrt(2) away */
  assert_near(ts_pavement_margin(&pv, 90 - 3 / sqrt(2.0), 10 + 3 / sqrt(2.0)), -3 / sqrt(2.0), 1e-9);
  assert_near(ts_pavement_margin(&pv, 88, 8), 2.0, 1e-9);
  assert_near(ts_pavement_margin(&pv, 50, 4), 6.0, 1e-9);
}

/* Obstacles: distance to the nearest, negative inside; nothing: TS_CLEARANCE_FAR */
static void obstacle_clearance(void **st)
{
  (void)st;
  ts_pavement_init(&pv);
  const double rx[] = { 0, 100, 100, 0 }, ry[] = { -10, -10, 10, 10 };
  assert_int_equal(ts_pavement_add_ring(&pv, rx, ry, 4, TS_AREA_APRON, 1), 0);
  assert_near(ts_pavement_clearance(&pv, 50, 0), TS_CLEARANCE_FAR, 0);
  const double ox[] = { 40, 60, 60, 40, 40 }, oy[] = { 30, 30, 50, 50, 30 };   /* closed ring, repeated vertex */
  assert_int_equal(ts_pavement_add_ring(&pv, ox, oy, 5, TS_AREA_OBSTACLE, 2), 0);
  assert_int_equal(ts_pavement_finish(&pv), 0);
  assert_int_equal(pv.nobstacles, 1);
  assert_near(ts_pavement_clearance(&pv, 50, 0), 30.0, 1e-12);
  assert_near(ts_pavement_clearance(&pv, 63, 54), 5.0, 1e-12);
  assert_near(ts_pavement_clearance(&pv, 50, 45), -5.0, 1e-12);
  /* obstacles are not pavement */
  assert_near(ts_pavement_margin(&pv, 50, 40), -30.0, 1e-12);
}

static void degenerate_geometry_is_refused(void **st)
{
  (void)st;
  ts_pavement_init(&pv);
  const double x[] = { 0, 1, 2 }, y[] = { 0, 1, 2 };   /* collinear: no area */
  assert_int_equal(ts_pavement_add_ring(&pv, x, y, 3, TS_AREA_APRON, 1), -2);
  assert_int_equal(ts_pavement_add_ring(&pv, x, y, 2, TS_AREA_APRON, 1), -2);
  const double lx[] = { 0, 0 }, ly[] = { 5, 5 };
  assert_int_equal(ts_pavement_add_strip(&pv, lx, ly, 2, 10, TS_AREA_TAXIWAY, NULL, 1), -2);
  double bx[TS_PAVE_MAX_POINTS + 1], by[TS_PAVE_MAX_POINTS + 1];
  for (int i = 0; i <= TS_PAVE_MAX_POINTS; i++) {
    bx[i] = cos(2 * TS_PI * i / (TS_PAVE_MAX_POINTS + 1));
    by[i] = sin(2 * TS_PI * i / (TS_PAVE_MAX_POINTS + 1));
  }
  assert_int_equal(ts_pavement_add_ring(&pv, bx, by, TS_PAVE_MAX_POINTS + 1, TS_AREA_APRON, 1), -1);
  assert_int_equal(pv.nrings, 0);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(rectangle_and_centreline_give_the_same_margins),
    cmocka_unit_test(a_junction_measures_to_the_union_edge),
    cmocka_unit_test(a_bend_has_a_round_join),
    cmocka_unit_test(obstacle_clearance),
    cmocka_unit_test(degenerate_geometry_is_refused),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
