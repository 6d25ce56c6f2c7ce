/* Drawing the pavement: ear clipping covers a concave outline exactly, the layer gets the areas,
 * lines and obstacles, and a 45 m runway centreline places the generated runway on it. */
#include "tt.h"

#include <math.h>
#include <string.h>

#include "tsv_pavement.h"

static ts_pavement pv;

static double tri_area(const double *x, const double *y, const int *t)
{
  return 0.5 * fabs((x[t[1]] - x[t[0]]) * (y[t[2]] - y[t[0]]) - (x[t[2]] - x[t[0]]) * (y[t[1]] - y[t[0]]));
}

/* A fillet-like concave polygon (corner, then a quarter circle bulging towards the corner): the
 * triangles' areas sum to the polygon's (its shoelace area and its closed form) */
static void triangulation_covers_a_concave_ring(void **st)
{
  (void)st;
  double x[20], y[20];
  int n = 0;
  const double r = 20;
  x[n] = 0; y[n++] = 0;
  x[n] = r; y[n++] = 0;
  for (int k = 1; k < 16; k++) {
    const double a = TS_PI / 2 * k / 16;
    x[n] = r - r * sin(a);
    y[n++] = r - r * cos(a);
  }
  x[n] = 0; y[n++] = r;
  int tri[3 * 20];
  const int nt = tsv_pavement_triangulate(x, y, n, tri);
  assert_int_equal(nt, n - 2);
  double sum = 0;
  for (int t = 0; t < nt; t++)
    sum += tri_area(x, y, tri + 3 * t);
  double poly = 0;   /* shoelace of the polygon itself */
  for (int i = 0; i < n; i++)
    poly += x[i] * y[(i + 1) % n] - x[(i + 1) % n] * y[i];
  assert_near(sum, 0.5 * fabs(poly), 1e-9);
  /* the square minus the 16 triangles of the inscribed quarter polygon: r^2 - 8 r^2 sin(pi / 32) */
  assert_near(sum, r * r - 8 * r * r * sin(TS_PI / 32), 1e-9);
}

static void builds_and_places_the_runway(void **st)
{
  (void)st;
  ts_pavement_init(&pv);
  const double rx[] = { 0, 2000 }, ry[] = { 0, 0 };
  assert_int_equal(ts_pavement_add_strip(&pv, rx, ry, 2, 45, TS_AREA_RUNWAY, "09", 1), 0);
  const double tx[] = { 100, 100 }, ty[] = { 0, 168 };
  assert_int_equal(ts_pavement_add_strip(&pv, tx, ty, 2, 15, TS_AREA_TAXIWAY, "B", 2), 0);
  const double ox[] = { 500, 520, 520, 500 }, oy[] = { 200, 200, 230, 230 };
  assert_int_equal(ts_pavement_add_ring(&pv, ox, oy, 4, TS_AREA_OBSTACLE, 3), 0);
  assert_int_equal(ts_pavement_finish(&pv), 0);
  tsv_runway rw;
  memset(&rw, 0, sizeof rw);
  assert_int_equal(tsv_pavement_runway(&rw, NULL), 0);
  assert_int_equal(tsv_pavement_runway(&rw, &pv), 1);
  assert_near(rw.n0, 0, 1e-12);
  assert_near(rw.length, 2000, 1e-9);
  assert_near(rw.bearing, 0, 1e-12);
  assert_int_equal(rw.number, 9);   /* from the ref "09", not from the bearing in sim axes (36) */
  tsv_scene sc;
  tsv_scene_init(&sc);
  sc.ground.unit_per_px = 0.1;
  tsv_pavement_build(&sc.ground, &pv);
  assert_false(sc.ground.failed);
  /* runway rectangle, taxiway rectangle (2 triangles each), the obstacle, plus the lines */
  assert_true(sc.ground.n >= 3 * (2 + 2 + 2));
  /* a taxiway 15 m wide: no 45 m runway, so the generated one is moved away */
  ts_pavement_init(&pv);
  assert_int_equal(ts_pavement_add_strip(&pv, tx, ty, 2, 15, TS_AREA_TAXIWAY, "B", 2), 0);
  assert_int_equal(tsv_pavement_runway(&rw, &pv), 1);
  assert_true(rw.n0 > 1e8);
  tsv_scene_free(&sc);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(triangulation_covers_a_concave_ring),
    cmocka_unit_test(builds_and_places_the_runway),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
