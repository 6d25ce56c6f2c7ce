/* [airport] GeoJSON files: the tangent-plane projection against the WGS-84 meridian and parallel
 * radii, OSM-style polygons and centrelines giving the same margins, and bad files naming the
 * file and the feature. */
#include "tt.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "tsc_airport.h"
#include "tsc_scenario.h"

static ts_pavement pv, pv2;

/* Meridian radius M = a (1 - e2) / (1 - e2 sin^2)^1.5 and prime-vertical N = a / sqrt(1 - e2 sin^2) */
static void projection_matches_the_ellipsoid_radii(void **st)
{
  (void)st;
  const double a = 6378137.0, f = 1 / 298.257223563, e2 = f * (2 - f), ph = 45.0 * TT_DEG;
  const double w = 1 - e2 * sin(ph) * sin(ph), M = a * (1 - e2) / pow(w, 1.5), N = a / sqrt(w);
  const tsc_origin north = { 45.0, 10.0, 0.0 };
  double x, y;
  const double dlat = 0.001;   /* ~111 m: the plane's error is below 1 mm there */
  tsc_airport_project(&north, 10.0, 45.0 + dlat, &x, &y);
  assert_near(x, M * dlat * TT_DEG, 2e-3);
  assert_near(y, 0.0, 1e-3);
  tsc_airport_project(&north, 10.0 + dlat, 45.0, &x, &y);
  assert_near(y, N * cos(ph) * dlat * TT_DEG, 2e-3);
  assert_near(x, 0.0, 0.01);   /* the parallel curves away from the tangent plane's east axis: ~ y^2 tan(ph) / 2N */
  /* X axis towards true heading 090: east is +X, north is -Y (Y is to the right of X) */
  const tsc_origin east = { 45.0, 10.0, 90 * TT_DEG };
  tsc_airport_project(&east, 10.0 + dlat, 45.0, &x, &y);
  assert_near(x, N * cos(ph) * dlat * TT_DEG, 2e-3);
  tsc_airport_project(&east, 10.0, 45.0 + dlat, &x, &y);
  assert_near(y, -M * dlat * TT_DEG, 2e-3);
}

/* A 45 m runway 1000 m long as a centreline with width and as the same rectangle drawn as a polygon */
static const char *runway_geojson(int polygon, char *buf, size_t cap)
{
  const double a = 6378137.0, f = 1 / 298.257223563, e2 = f * (2 - f), ph = 45.0 * TT_DEG;
  const double w = 1 - e2 * sin(ph) * sin(ph), M = a * (1 - e2) / pow(w, 1.5), N = a / sqrt(w);
  const double dlon = 1000.0 / (N * cos(ph)) / TT_DEG, dlat = 22.5 / M / TT_DEG;
  if (polygon)
    snprintf(buf, cap,
             "{\"type\":\"FeatureCollection\",\"features\":[{\"type\":\"Feature\",\"properties\":{\"aeroway\":\"runway\","
             "\"ref\":\"09/27\"},\"geometry\":{\"type\":\"Polygon\",\"coordinates\":[[[10,%.12f],[%.12f,%.12f],"
             "[%.12f,%.12f],[10,%.12f],[10,%.12f]]]}}]}",
             45 + dlat, 10 + dlon, 45 + dlat, 10 + dlon, 45 - dlat, 45 - dlat, 45 + dlat);
  else
    snprintf(buf, cap,
             "{\"type\":\"FeatureCollection\",\"features\":[{\"type\":\"Feature\",\"properties\":{\"aeroway\":\"runway\","
             "\"ref\":\"09/27\",\"width\":\"45 m\"},\"geometry\":{\"type\":\"LineString\",\"coordinates\":[[10,45],"
             "[%.12f,45]]}}, {\"type\":\"Feature\",\"properties\":{\"amenity\":\"cafe\"},\"geometry\":null}]}",
             10 + dlon);
  return buf;
}

static void polygon_and_centreline_forms_give_the_same_margins(void **st)
{
  (void)st;
  const tsc_origin o = { 45.0, 10.0, 90 * TT_DEG };
  char buf[1024];
  tsc_error err;
  runway_geojson(1, buf, sizeof buf);
  assert_int_equal(tsc_airport_parse("poly.geojson", buf, strlen(buf), &o, &pv, &err), 0);
  runway_geojson(0, buf, sizeof buf);
  assert_int_equal(tsc_airport_parse("line.geojson", buf, strlen(buf), &o, &pv2, &err), 0);
  /* a parallel bends off the tangent plane's east axis by x^2 tan(45 deg) / (2N) = 0.08 m at 1000 m,
   * the same for the polygon's edges and the centreline: the two forms agree to well under that */
  for (double yy = -20; yy <= 20; yy += 5) {
    const double m1 = ts_pavement_margin(&pv, 300, yy), m2 = ts_pavement_margin(&pv2, 300, yy);
    assert_near(m1, m2, 0.01);
    assert_near(m2, 22.5 - fabs(yy), 0.08);
  }
  assert_int_equal(ts_pavement_find_line(&pv2, TS_AREA_RUNWAY, "09/27"), 0);
}

static void expect_error(const char *text, const char *needle)
{
  const tsc_origin o = { 45.0, 10.0, 0.0 };
  tsc_error err;
  memset(&err, 0, sizeof err);
  if (tsc_airport_parse("bad.geojson", text, strlen(text), &o, &pv, &err) != -1)
    fail_msg("accepted: %s", text);
  if (!strstr(err.msg, needle) || !strstr(err.msg, "bad.geojson"))
    fail_msg("message \"%s\" lacks \"%s\"", err.msg, needle);
}

#define FC(feats) "{\"type\":\"FeatureCollection\",\"features\":[" feats "]}"
#define TAXI(props, geom) "{\"type\":\"Feature\",\"properties\":{\"aeroway\":\"taxiway\"" props "},\"geometry\":" geom "}"

static void bad_files_name_the_feature(void **st)
{
  (void)st;
  expect_error("{\"type\": ", "bad.geojson:1:9: not valid JSON (GeoJSON expected): the file ends inside a value");
  /* where the parser stopped, and what stands there */
  expect_error("{\"type\": \"FeatureCollection\",\n \"features\": [ {,] }", "bad.geojson:2:18: not valid JSON (GeoJSON expected) near '] }'");
  expect_error("{\"type\":\"Feature\"}", "FeatureCollection");
  expect_error(FC(TAXI(",\"ref\":\"A\"", "{\"type\":\"LineString\",\"coordinates\":[[10,45],[10.001,45]]}")),
               "feature 1 (aeroway=taxiway ref=A): a centreline (LineString) needs width");
  expect_error(FC(TAXI(",\"width\":\"wide\"", "{\"type\":\"LineString\",\"coordinates\":[[10,45],[10.001,45]]}")),
               "feature 1 (aeroway=taxiway): width must be");
  expect_error(FC("{\"type\":\"Feature\",\"properties\":{\"building\":\"yes\"},\"geometry\":null}, "
                  TAXI("", "{\"type\":\"Polygon\",\"coordinates\":[[[10,45],[10.001,45],[10.001,45.001],[10,45]],"
                           "[[10.0002,45.0002],[10.0003,45.0002],[10.0003,45.0003],[10.0002,45.0002]]]}")),
               "feature 2 (aeroway=taxiway): polygons with holes");
  expect_error(FC(TAXI("", "{\"type\":\"GeometryCollection\",\"geometries\":[]}")), "GeometryCollection is not supported");
  expect_error(FC(TAXI(",\"width\":15", "{\"type\":\"LineString\",\"coordinates\":[[10,45],[\"x\",45]]}")),
               "[longitude, latitude]");
  expect_error(FC(TAXI(",\"width\":15", "{\"type\":\"LineString\",\"coordinates\":[[10,45],[11,45]]}")),
               "more than 50 km");
  expect_error(FC(TAXI("", "{\"type\":\"Polygon\",\"coordinates\":[[[10,45],[10,45.001],[10,45.002],[10,45]]]}")),
               "enclosing an area");
  expect_error(FC("{\"type\":\"Feature\",\"properties\":{\"building\":\"yes\"},\"geometry\":{\"type\":\"LineString\","
                  "\"coordinates\":[[10,45],[10.001,45]]}}"),
               "an obstacle must be a Polygon");
  expect_error(FC("{\"type\":\"Feature\",\"properties\":{\"building\":\"yes\"},\"geometry\":{\"type\":\"Polygon\","
                  "\"coordinates\":[[[10,45],[10.001,45],[10.001,45.001],[10,45]]]}}"),
               "no pavement");
}

static void the_shipped_example_loads(void **st)
{
  (void)st;
  const tsc_origin o = { 45.0, 10.0, 90 * TT_DEG };
  tsc_error err;
  if (tsc_airport_load(tt_source("scenarios/airports/example.geojson"), &o, &pv, &err) != 0)
    fail_msg("%s", err.msg);
  assert_true(pv.nobstacles == 2);
  /* runway centre line: 22.5 m; the apron beside taxiway A is pavement; B1's holding position is kept */
  assert_near(ts_pavement_margin(&pv, 1000, 0), 22.5, 1e-3);
  assert_near(ts_pavement_margin(&pv, 1000, 168), 7.5, 1e-3);
  assert_true(ts_pavement_margin(&pv, 750, 180) > 7.5);
  assert_true(ts_pavement_find_line(&pv, TS_AREA_HOLDING, "B1") >= 0);
  assert_true(ts_pavement_find_line(&pv, TS_AREA_TAXIWAY, "C") >= 0);
}


static tsc_scenario sc;

#define SCEN_HEAD "[scenario]\nname = ap\nduration = 5\nsample_rate = 10\n[aircraft]\ntype = a319\nmass = 60000\ncg = 30\n" \
                  "[initial]\nvx = 5\nx = 1000\n"
#define LOC "[location]\nlatitude = 45\nlongitude = 10\nheading = 90\n"

static void expect_scenario_error(const char *text, const char *needle)
{
  tsc_error err;
  memset(&err, 0, sizeof err);
  const char *path = tt_write("ap.ini", text);
  if (tsc_scenario_load(path, NULL, &sc, &err) == 0)
    fail_msg("accepted: %s", text);
  if (!strstr(err.msg, needle))
    fail_msg("message \"%s\" lacks \"%s\"", err.msg, needle);
}

/* [airport] file is found beside the scenario; model.pavement and model.pilot point into the scenario */
static void a_scenario_places_its_airport_and_pilot(void **st)
{
  (void)st;
  char json[1024];
  tt_write("rw.geojson", runway_geojson(0, json, sizeof json));
  const char *path = tt_write("ap.ini", SCEN_HEAD "[pilot]\npath = 0:0, 1000:0\nspeed = 0:5, 500:3\n" LOC
                                        "[airport]\nfile = rw.geojson\n");
  tsc_error err;
  if (tsc_scenario_load(path, NULL, &sc, &err) != 0)
    fail_msg("%s", err.msg);
  assert_ptr_equal(sc.model.pavement, &sc.pavement);
  assert_ptr_equal(sc.model.pilot, &sc.pilot);
  assert_non_null(strstr(sc.airport_path, "/rw.geojson"));
  assert_near(ts_pavement_margin(sc.model.pavement, 500, 0), 22.5, 0.05);
  /* the aircraft file's [points] (notes-2 8.1) */
  assert_near(sc.model.ac.main_wheel_span, 1.36, 1e-12);
  assert_near(sc.model.ac.nose_wheel_span, 1.0, 1e-12);
}

static void scenario_errors(void **st)
{
  (void)st;
  char json[1024];
  tt_write("rw.geojson", runway_geojson(0, json, sizeof json));
  expect_scenario_error(SCEN_HEAD "[controls]\nthrust = 5\n[airport]\nfile = rw.geojson\n",
                        "ap.ini:15: [airport] file = rw.geojson: needs a [location]");
  expect_scenario_error(SCEN_HEAD "[controls]\nthrust = 5\n" LOC "[airport]\nfile = nothere.geojson\n",
                        "nothere.geojson: cannot open: No such file or directory");
  tt_write("bad.geojson", FC(TAXI("", "{\"type\":\"LineString\",\"coordinates\":[[10,45],[10.001,45]]}")));
  expect_scenario_error(SCEN_HEAD "[controls]\nthrust = 5\n" LOC "[airport]\nfile = bad.geojson\n",
                        "[airport] file = bad.geojson: ");
  expect_scenario_error(SCEN_HEAD "[controls]\nthrust = 5\n" LOC "[airport]\nfile = bad.geojson\n",
                        "bad.geojson: feature 1 (aeroway=taxiway): a centreline");
  expect_scenario_error(SCEN_HEAD "[controls]\nthrust = 5\n" LOC "[airport]\n", "[airport] file");
  expect_scenario_error(SCEN_HEAD "[controls]\nthrust = 5\n" LOC "[airport]\nfile = rw.geojson\nwidth = 3\n", "width");
  expect_scenario_error(SCEN_HEAD "[controls]\nthrust = 5\n[pilot]\npath = 0:0, 9:0\nspeed = 5\n",
                        "ap.ini:13: [controls] thrust = 5: the [pilot] (line 14) sets");
  expect_scenario_error(SCEN_HEAD "[pilot]\npath = taxiway:A\nspeed = 5\n", "needs an [airport]");
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(projection_matches_the_ellipsoid_radii),
    cmocka_unit_test(polygon_and_centreline_forms_give_the_same_margins),
    cmocka_unit_test(bad_files_name_the_feature),
    cmocka_unit_test(the_shipped_example_loads),
    cmocka_unit_test(a_scenario_places_its_airport_and_pilot),
    cmocka_unit_test(scenario_errors),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
