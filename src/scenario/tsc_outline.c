#include "tsc_outline.h"

#include <stdio.h>
#include <string.h>

#include "tsc_ini.h"
#include "tsc_value.h"

static int parse_points(tsc_ini *ini, tsc_entry *e, ts_outline_part *p, tsc_error *err)
{
  const char *s = e->value;
  p->n = 0;
  for (int k = 1;; k++) {
    const char *comma = strchr(s, ',');
    size_t len = comma ? (size_t)(comma - s) : strlen(s);
    char item[64], why[160];
    if (len >= sizeof item)
      return tsc_ini_fail(ini, e, err, "point %d is too long", k);
    memcpy(item, s, len);
    item[len] = '\0';
    char *colon = strchr(item, ':');
    if (!colon)
      return tsc_ini_fail(ini, e, err, "point %d '%s' is not 'x:y'", k, item);
    *colon = '\0';
    if (p->n == TS_OUTLINE_MAX_POINTS)
      return tsc_ini_fail(ini, e, err, "more than %d points", TS_OUTLINE_MAX_POINTS);
    if (tsc_parse_number(item, &p->x[p->n], why, sizeof why) != 0
        || tsc_parse_number(colon + 1, &p->y[p->n], why, sizeof why) != 0)
      return tsc_ini_fail(ini, e, err, "point %d: %s", k, why);
    p->n++;
    if (!comma)
      break;
    s = comma + 1;
  }
  if (p->n < 3)
    return tsc_ini_fail(ini, e, err, "a part needs at least 3 points");
  /* convex, one winding: every turn has the same sign */
  int sign = 0;
  for (int i = 0; i < p->n; i++) {
    const int j = (i + 1) % p->n, k = (i + 2) % p->n;
    const double cross = (p->x[j] - p->x[i]) * (p->y[k] - p->y[j]) - (p->y[j] - p->y[i]) * (p->x[k] - p->x[j]);
    const int s2 = cross > 1e-12 ? 1 : cross < -1e-12 ? -1 : 0;
    if (s2 == 0)
      continue;
    if (sign == 0)
      sign = s2;
    else if (s2 != sign)
      return tsc_ini_fail(ini, e, err, "the part is not convex at point %d; split it into convex parts", j + 1);
  }
  if (sign == 0)
    return tsc_ini_fail(ini, e, err, "the points enclose no area");
  return 0;
}

int tsc_outline_load(const char *path, ts_outline *out, tsc_error *err)
{
  static const char *const shades[] = { "fuselage", "wing", "tail", "engine", "fin", NULL };
  static const char *const yesno[] = { "no", "yes", NULL };
  memset(out, 0, sizeof *out);
  tsc_ini ini;
  int rc = tsc_ini_load(&ini, path, err);
  if (rc == 0 && tsc_ini_number(&ini, "outline", "lemac_from_nose", 1, (tsc_range){ 0, 200, 0, "m", "MAC leading edge" },
                                &out->lemac_from_nose, err) < 0)
    rc = -1;
  for (int s = 0; rc == 0 && s < ini.nsections; s++) {
    const char *name = ini.sections[s].name;
    if (strcmp(name, "outline") == 0)
      continue;
    int shade = 0, mirror = 0;
    tsc_entry *pts = tsc_ini_find(&ini, name, "points");
    if (!pts) {
      rc = tsc_ini_fail_missing(&ini, name, "points", "x:y, x:y, ... in metres", err);
      break;
    }
    if (tsc_ini_choice(&ini, name, "shade", 1, shades, "shade", &shade, err) < 0
        || tsc_ini_choice(&ini, name, "mirror", 0, yesno, "mirror", &mirror, err) < 0) {
      rc = -1;
      break;
    }
    if (out->nparts + 1 + mirror > TS_OUTLINE_MAX_PARTS) {
      rc = tsc_fail(err, "%s:%d: more than %d parts", path, ini.sections[s].line, TS_OUTLINE_MAX_PARTS);
      break;
    }
    ts_outline_part *p = &out->part[out->nparts];
    snprintf(p->name, sizeof p->name, "%.31s", name);
    p->shade = (ts_outline_shade)shade;
    if (parse_points(&ini, pts, p, err) != 0) {
      rc = -1;
      break;
    }
    out->nparts++;
    if (mirror) {
      ts_outline_part *q = &out->part[out->nparts++];
      *q = *p;
      snprintf(q->name, sizeof q->name, "%.24s_left", name);
      for (int i = 0; i < p->n; i++) {   /* reflect and reverse, keeping the winding */
        q->x[i] = p->x[p->n - 1 - i];
        q->y[i] = -p->y[p->n - 1 - i];
      }
    }
  }
  for (int i = 0; rc == 0 && i < ini.count; i++) {
    const tsc_entry *e = &ini.entries[i];
    const char *k = e->key;
    int ok = strcmp(e->section, "outline") == 0 ? strcmp(k, "lemac_from_nose") == 0
                                                 : (strcmp(k, "points") == 0 || strcmp(k, "shade") == 0 || strcmp(k, "mirror") == 0);
    if (!ok)
      rc = tsc_fail(err, "%s:%d: [%s] %s: unknown key; parts take points, shade, mirror", path, e->line, e->section, k);
  }
  if (rc == 0 && out->nparts == 0)
    rc = tsc_fail(err, "%s: no parts", path);
  tsc_ini_free(&ini);
  return rc;
}
