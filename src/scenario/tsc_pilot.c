#include "tsc_pilot.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tsc_value.h"

#define DEG (TS_PI / 180.0)

const char *const tsc_pilot_keys[] = { "path", "speed", "technique", "lookahead_time", "lookahead_min", "rate",
                                       "steer_rate", "steer_with", "speed_gain", "accel_max", "throttle_max", NULL };
const char *const tsc_pilot_multiline[] = { "path", "speed", NULL };

static int named_path(tsc_ini *ini, tsc_entry *e, const ts_pavement *pv, ts_pilot *p, tsc_error *err)
{
  const int rwy = strncmp(e->value, "runway:", 7) == 0;
  const char *ref = e->value + (rwy ? 7 : 8);
  if (!pv)
    return tsc_ini_fail(ini, e, err, "a named path needs an [airport] file");
  const int i = ts_pavement_find_line(pv, rwy ? TS_AREA_RUNWAY : TS_AREA_TAXIWAY, ref);
  if (i < 0)
    return tsc_ini_fail(ini, e, err, "the [airport] file has no %s centreline (LineString) with ref = %s",
                        rwy ? "runway" : "taxiway", ref);
  const ts_centreline *c = &pv->lines[i];
  if (c->n > TS_PILOT_MAX_POINTS)
    return tsc_ini_fail(ini, e, err, "that centreline has more than %d points", TS_PILOT_MAX_POINTS);
  p->n = c->n;
  memcpy(p->x, pv->px + c->first, (size_t)c->n * sizeof p->x[0]);
  memcpy(p->y, pv->py + c->first, (size_t)c->n * sizeof p->y[0]);
  return 0;
}

/* "x:y, x:y, ..." */
static int polyline(tsc_ini *ini, tsc_entry *e, ts_pilot *p, tsc_error *err)
{
  const char *s = e->value;
  p->n = 0;
  while (*s) {
    char item[96];
    size_t k = strcspn(s, ",");
    if (k >= sizeof item)
      return tsc_ini_fail(ini, e, err, "point %d is too long", p->n + 1);
    memcpy(item, s, k);
    item[k] = '\0';
    s += k + (s[k] == ',');
    char *colon = strchr(item, ':');
    double x, y;
    char why[160];
    if (colon)
      *colon = '\0';
    char *a = item, *b = colon ? colon + 1 : NULL;
    while (*a == ' ' || *a == '\t')
      a++;
    if (!b || tsc_parse_number(a, &x, why, sizeof why) != 0 || tsc_parse_number(b + strspn(b, " \t"), &y, why, sizeof why) != 0
        || fabs(x) > 1e5 || fabs(y) > 1e5)
      return tsc_ini_fail(ini, e, err,
                          "point %d: a path is x:y pairs in metres (sim axes, |x|, |y| <= 100000) separated by "
                          "commas, or taxiway:REF / runway:REF", p->n + 1);
    if (p->n >= TS_PILOT_MAX_POINTS)
      return tsc_ini_fail(ini, e, err, "more than %d points", TS_PILOT_MAX_POINTS);
    p->x[p->n] = x;
    p->y[p->n] = y;
    p->n++;
  }
  return 0;
}

int tsc_pilot_read(tsc_ini *ini, const ts_pavement *pv, ts_pilot *p, tsc_error *err)
{
  ts_pilot_defaults(p);
  if (!tsc_ini_section_line(ini, "pilot"))
    return 0;
  tsc_entry *e = tsc_ini_find(ini, "pilot", "path");
  if (!e)
    return tsc_ini_fail_missing(ini, "pilot", "path", "x:y, x:y, ... in metres, or taxiway:REF / runway:REF", err);
  const int named = strncmp(e->value, "taxiway:", 8) == 0 || strncmp(e->value, "runway:", 7) == 0;
  if ((named ? named_path(ini, e, pv, p, err) : polyline(ini, e, p, err)) != 0)
    return -1;
  if (p->n < 2 || ts_pilot_finish(p) != 0)
    return tsc_ini_fail(ini, e, err, "a path needs at least 2 points, no two consecutive ones equal");

  tsc_entry *sp = tsc_ini_find(ini, "pilot", "speed");
  if (!sp)
    return tsc_ini_fail_missing(ini, "pilot", "speed",
                                "target ground speed in m/s, a number or a schedule 'distance_m:speed, ...' along the path",
                                err);
  char why[320];
  if (tsc_parse_schedule(sp->value, &p->speed, why, sizeof why) != 0)
    return tsc_ini_fail(ini, sp, err, "%s (here the keys are distances along the path in m)", why);
  for (int i = 0; i < p->speed.n; i++)
    if (!(p->speed.v[i] >= 0.0 && p->speed.v[i] <= 40.0))
      return tsc_ini_fail(ini, sp, err, "point %d: %g m/s is outside 0 to 40 m/s", i + 1, p->speed.v[i]);

  static const char *const techniques[] = { "cockpit_over_centreline", "oversteer", NULL };
  int tech = TS_TECH_COCKPIT;
  if (tsc_ini_choice(ini, "pilot", "technique", 0, techniques, "steering technique", &tech, err) < 0)
    return -1;
  p->technique = (ts_technique)tech;
  static const char *const withs[] = { "tiller", "nose_wheel", NULL };
  int with = TS_STEER_WITH_TILLER;
  if (tsc_ini_choice(ini, "pilot", "steer_with", 0, withs, "what the pilot steers with", &with, err) < 0)
    return -1;
  p->steer_with = (ts_steer_with)with;
  double steer = p->steer_rate / DEG, thr = p->throttle_max * 100.0;
  if (tsc_ini_number(ini, "pilot", "lookahead_time", 0, (tsc_range){ 0, 10, 0, "s", "lookahead time" },
                     &p->lookahead_time, err) < 0
      || tsc_ini_number(ini, "pilot", "lookahead_min", 0, (tsc_range){ 1, 200, 0, "m", "shortest lookahead" },
                        &p->lookahead_min, err) < 0
      || tsc_ini_number(ini, "pilot", "rate", 0, (tsc_range){ 1, 100, 0, "Hz", "looks per second" }, &p->rate, err) < 0
      || tsc_ini_number(ini, "pilot", "steer_rate", 0, (tsc_range){ 1, 200, 0, "deg/s", "nose-wheel command rate" },
                        &steer, err) < 0
      || tsc_ini_number(ini, "pilot", "speed_gain", 0, (tsc_range){ 0.01, 10, 0, "1/s", "speed gain" }, &p->speed_gain,
                        err) < 0
      || tsc_ini_number(ini, "pilot", "accel_max", 0, (tsc_range){ 0.05, 5, 0, "m/s^2", "acceleration limit" },
                        &p->accel_max, err) < 0
      || tsc_ini_number(ini, "pilot", "throttle_max", 0, (tsc_range){ 1, 100, 0, "%", "thrust the pilot may set" },
                        &thr, err) < 0)
    return -1;
  p->steer_rate = steer * DEG;
  p->throttle_max = thr / 100.0;
  return 1;
}

int tsc_pilot_check_controls(tsc_ini *ini, tsc_error *err)
{
  static const char *const taken[] = { "thrust", "thrust_left", "thrust_right", "steering", "tiller", "brake",
                                       "brake_left", "brake_right", NULL };
  for (int i = 0; taken[i]; i++) {
    tsc_entry *e = tsc_ini_find(ini, "controls", taken[i]);
    if (e)
      return tsc_ini_fail(ini, e, err, "the [pilot] (line %d) sets steering (tiller or nose wheel), thrust and brakes; remove this key",
                          tsc_ini_section_line(ini, "pilot"));
  }
  return 0;
}
