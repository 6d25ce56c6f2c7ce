#include "tsc_airport.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "ts_alloc.h"
#include "tsc_ini.h"

#define PI 3.14159265358979323846
#define WGS84_A 6378137.0
#define WGS84_F (1.0 / 298.257223563)
#define MAX_RING 4096

static void ecef(double lon, double lat, double p[3])
{
  const double e2 = WGS84_F * (2.0 - WGS84_F), ph = lat * PI / 180.0, la = lon * PI / 180.0;
  const double n = WGS84_A / sqrt(1.0 - e2 * sin(ph) * sin(ph));
  p[0] = n * cos(ph) * cos(la);
  p[1] = n * cos(ph) * sin(la);
  p[2] = n * (1.0 - e2) * sin(ph);
}

void tsc_airport_project(const tsc_origin *o, double lon, double lat, double *x, double *y)
{
  double p0[3], p[3];
  ecef(o->longitude, o->latitude, p0);
  ecef(lon, lat, p);
  const double dx = p[0] - p0[0], dy = p[1] - p0[1], dz = p[2] - p0[2];
  const double ph = o->latitude * PI / 180.0, la = o->longitude * PI / 180.0;
  const double e = -sin(la) * dx + cos(la) * dy;
  const double n = -sin(ph) * cos(la) * dx - sin(ph) * sin(la) * dy + cos(ph) * dz;
  *x = n * cos(o->heading) + e * sin(o->heading);
  *y = -n * sin(o->heading) + e * cos(o->heading);
}

/* What one feature is, from its properties. */
typedef struct feature_info {
  int skip;                     /* nothing taxisim uses */
  ts_area_kind kind;
  double width;                 /* [m], 0 when not given */
  char ref[TS_PAVE_REF_BYTES];
  char label[96];               /* "aeroway=taxiway ref=A" for messages */
} feature_info;

static const char *prop_text(const cJSON *props, const char *key)
{
  const cJSON *v = cJSON_GetObjectItemCaseSensitive(props, key);
  return cJSON_IsString(v) ? v->valuestring : NULL;
}

typedef struct ctx {
  const char *name;
  int index;                    /* 1-based feature number */
  const feature_info *fi;
  const tsc_origin *o;
  ts_pavement *pv;
  tsc_error *err;
  double x[MAX_RING], y[MAX_RING];
} ctx;

static int feature_fail(ctx *c, const char *what)
{
  return tsc_fail(c->err, "%s: feature %d (%s): %s", c->name, c->index, c->fi ? c->fi->label : "?", what);
}

static int classify(ctx *c, const cJSON *props, feature_info *fi)
{
  memset(fi, 0, sizeof *fi);
  fi->skip = 1;
  if (!cJSON_IsObject(props))
    return 0;
  static const char *const aeroways[] = { "runway", "taxiway", "taxilane", "apron", "holding_position", NULL };
  static const ts_area_kind kinds[] = { TS_AREA_RUNWAY, TS_AREA_TAXIWAY, TS_AREA_TAXIWAY, TS_AREA_APRON,
                                        TS_AREA_HOLDING };
  const char *aw = prop_text(props, "aeroway");
  for (int i = 0; aw && aeroways[i]; i++)
    if (strcmp(aw, aeroways[i]) == 0) {
      fi->skip = 0;
      fi->kind = kinds[i];
      snprintf(fi->label, sizeof fi->label, "aeroway=%.40s", aw);
    }
  if (fi->skip) {
    static const char *const obstacle_tags[] = { "building", "obstacle", "man_made", NULL };
    for (int i = 0; obstacle_tags[i]; i++) {
      const char *v = prop_text(props, obstacle_tags[i]);
      if (v && strcmp(v, "no") != 0) {
        fi->skip = 0;
        fi->kind = TS_AREA_OBSTACLE;
        snprintf(fi->label, sizeof fi->label, "%s=%.40s", obstacle_tags[i], v);
        break;
      }
    }
  }
  if (fi->skip)
    return 0;
  const char *ref = prop_text(props, "ref");
  if (ref) {
    if (strlen(ref) >= sizeof fi->ref)
      return tsc_fail(c->err, "%s: feature %d (%s): ref is longer than %zu characters", c->name, c->index,
                      fi->label, sizeof fi->ref - 1);
    strcpy(fi->ref, ref);
    size_t n = strlen(fi->label);
    snprintf(fi->label + n, sizeof fi->label - n, " ref=%.23s", ref);
  }
  const cJSON *w = cJSON_GetObjectItemCaseSensitive(props, "width");
  if (w) {
    char *end = NULL;
    double v = cJSON_IsNumber(w) ? w->valuedouble : cJSON_IsString(w) ? strtod(w->valuestring, &end) : NAN;
    if (end) {
      while (*end == ' ')
        end++;
      if (*end == 'm')
        end++;
      if (*end != '\0' || end == w->valuestring)
        v = NAN;
    }
    if (!(v > 0.5 && v <= 200.0))
      return tsc_fail(c->err, "%s: feature %d (%s): width must be a number of metres, 0.5 to 200 (\"23\" or \"23 m\")",
                      c->name, c->index, fi->label);
    fi->width = v;
  }
  return 0;
}

/* A GeoJSON position array into sim axes. */
static int position(ctx *c, const cJSON *pos, double *x, double *y)
{
  const cJSON *lon = cJSON_GetArrayItem(pos, 0), *lat = cJSON_GetArrayItem(pos, 1);
  if (!cJSON_IsArray(pos) || !cJSON_IsNumber(lon) || !cJSON_IsNumber(lat) || !(fabs(lon->valuedouble) <= 180.0)
      || !(fabs(lat->valuedouble) <= 90.0))
    return feature_fail(c, "a position must be [longitude, latitude] in degrees (WGS-84)");
  tsc_airport_project(c->o, lon->valuedouble, lat->valuedouble, x, y);
  if (hypot(*x, *y) > TSC_AIRPORT_MAX_KM * 1e3)
    return feature_fail(c, "a position lies more than 50 km from the [location] origin");
  return 0;
}

static int line_points(ctx *c, const cJSON *arr, int *n)
{
  *n = 0;
  if (!cJSON_IsArray(arr))
    return feature_fail(c, "coordinates must be an array of positions");
  const cJSON *pos;
  cJSON_ArrayForEach(pos, arr) {
    if (*n >= MAX_RING)
      return feature_fail(c, "more than 4096 positions in one line or ring");
    if (position(c, pos, &c->x[*n], &c->y[*n]) != 0)
      return -1;
    (*n)++;
  }
  return 0;
}

static int full(ctx *c)
{
  return tsc_fail(c->err, "%s: feature %d (%s): the layout is larger than taxisim holds (%d vertices, %d rings)",
                  c->name, c->index, c->fi->label, TS_PAVE_MAX_POINTS, TS_PAVE_MAX_RINGS);
}

static int polygon(ctx *c, const cJSON *rings)
{
  if (!cJSON_IsArray(rings) || cJSON_GetArraySize(rings) < 1)
    return feature_fail(c, "a Polygon's coordinates must be an array of rings");
  if (cJSON_GetArraySize(rings) > 1)
    return feature_fail(c, "polygons with holes are not supported (split the area into polygons without holes)");
  int n;
  if (line_points(c, cJSON_GetArrayItem(rings, 0), &n) != 0)
    return -1;
  const int rc = ts_pavement_add_ring(c->pv, c->x, c->y, n, c->fi->kind, c->index);
  if (rc == -2)
    return feature_fail(c, "a polygon needs at least 3 distinct positions enclosing an area");
  return rc == 0 ? 0 : full(c);
}

static int feature(ctx *c, const cJSON *f)
{
  feature_info fi;
  c->fi = NULL;
  if (!cJSON_IsObject(f))
    return feature_fail(c, "a feature must be an object");
  if (classify(c, cJSON_GetObjectItemCaseSensitive(f, "properties"), &fi) != 0)
    return -1;
  if (fi.skip)
    return 0;
  c->fi = &fi;
  const cJSON *g = cJSON_GetObjectItemCaseSensitive(f, "geometry");
  if (cJSON_IsNull(g))
    return 0;   /* an unlocated feature (GeoJSON allows it): nothing to place */
  const char *type = cJSON_IsObject(g) ? prop_text(g, "type") : NULL;
  if (!type)
    return feature_fail(c, "has no geometry");
  const cJSON *co = cJSON_GetObjectItemCaseSensitive(g, "coordinates");
  if (strcmp(type, "Point") == 0 || strcmp(type, "MultiPoint") == 0)
    return 0;
  if (strcmp(type, "Polygon") == 0)
    return polygon(c, co);
  if (strcmp(type, "MultiPolygon") == 0) {
    if (!cJSON_IsArray(co))
      return feature_fail(c, "a MultiPolygon's coordinates must be an array of polygons");
    const cJSON *p;
    cJSON_ArrayForEach(p, co) {
      if (polygon(c, p) != 0)
        return -1;
    }
    return 0;
  }
  if (strcmp(type, "LineString") == 0) {
    if (fi.kind == TS_AREA_OBSTACLE)
      return feature_fail(c, "an obstacle must be a Polygon or MultiPolygon");
    if (fi.kind == TS_AREA_APRON)
      return feature_fail(c, "an apron must be a Polygon or MultiPolygon");
    if (fi.kind != TS_AREA_HOLDING && fi.width <= 0.0)
      return feature_fail(c, "a centreline (LineString) needs width, in metres");
    int n;
    if (line_points(c, co, &n) != 0)
      return -1;
    const int rc = ts_pavement_add_strip(c->pv, c->x, c->y, n, fi.kind == TS_AREA_HOLDING ? 0.0 : fi.width,
                                         fi.kind, fi.ref, c->index);
    if (rc == -2)
      return feature_fail(c, "a line needs at least 2 positions, no two consecutive ones equal");
    return rc == 0 ? 0 : full(c);
  }
  char why[160];
  snprintf(why, sizeof why, "geometry type %.32s is not supported (Polygon, MultiPolygon, LineString)", type);
  return feature_fail(c, why);
}

int tsc_airport_parse(const char *name, const char *text, size_t len, const tsc_origin *o, ts_pavement *pv,
                      tsc_error *err)
{
  ts_pavement_init(pv);
  const char *end = NULL;
  cJSON *root = cJSON_ParseWithLengthOpts(text, len, &end, 0);
  if (!root) { /* where the parser stopped: line and column (1-based, in bytes) */
    size_t at = end && end >= text && end <= text + len ? (size_t)(end - text) : 0;
    int line = 1, col = 1;
    for (size_t i = 0; i < at; i++, col++)
      if (text[i] == '\n') {
        line++;
        col = 0;
      }
    char near[24] = "";
    size_t k = 0;
    for (size_t i = at; i < len && k < sizeof near - 1 && text[i] != '\n' && text[i] != '\r'; i++)
      near[k++] = (unsigned char)text[i] >= 0x20 && (unsigned char)text[i] < 0x7f ? text[i] : '?';
    near[k] = '\0';
    size_t rest = at;
    while (rest < len && (text[rest] == ' ' || text[rest] == '\t' || text[rest] == '\n' || text[rest] == '\r'))
      rest++;
    if (rest >= len)
      return tsc_fail(err, "%s:%d:%d: not valid JSON (GeoJSON expected): the file ends inside a value", name, line, col);
    return tsc_fail(err, "%s:%d:%d: not valid JSON (GeoJSON expected) near '%s'", name, line, col, near);
  }
  int rc = 0;
  const cJSON *feats = cJSON_GetObjectItemCaseSensitive(root, "features");
  const char *type = prop_text(root, "type");
  if (!type || strcmp(type, "FeatureCollection") != 0 || !cJSON_IsArray(feats))
    rc = tsc_fail(err, "%s: a GeoJSON FeatureCollection with a features array is expected", name);
  ctx *c = rc == 0 ? ts_malloc(sizeof *c) : NULL;
  if (rc == 0 && !c)
    rc = tsc_fail(err, "%s: out of memory", name);
  if (rc == 0) {
    c->name = name;
    c->o = o;
    c->pv = pv;
    c->err = err;
    c->index = 0;
    const cJSON *f;
    cJSON_ArrayForEach(f, feats) {
      c->index++;
      if ((rc = feature(c, f)) != 0)
        break;
    }
  }
  ts_free(c);
  cJSON_Delete(root);
  if (rc == 0 && pv->nrings == pv->nobstacles)
    rc = tsc_fail(err, "%s: no pavement (aeroway = runway, taxiway, taxilane or apron, as an area or a centreline "
                  "with width)", name);
  if (rc == 0 && ts_pavement_finish(pv) != 0)
    rc = tsc_fail(err, "%s: the pavement's outline has more than %d pieces", name, TS_PAVE_MAX_EDGES);
  return rc;
}

int tsc_airport_load(const char *path, const tsc_origin *o, ts_pavement *pv, tsc_error *err)
{
  size_t n = 0;
  tsc_read_status why;
  char *buf = tsc_read_file(path, TSC_AIRPORT_MAX_BYTES, "GeoJSON airport file", &n, &why, err->msg,
                            sizeof err->msg);
  if (!buf)
    return -1; /* err says why: "PATH: cannot open: No such file or directory", ... */
  const int rc = tsc_airport_parse(path, buf, n, o, pv, err);
  ts_free(buf);
  return rc;
}
