#include "tsc_lateral.h"

#include <math.h>
#include <string.h>

#include "ts_runway.h"
#include "tsc_value.h"

#define DEG (TS_PI / 180.0)

/* A schedule within [lo, hi] in the file's unit, scaled to SI. */
static int schedule(tsc_ini *ini, tsc_entry *e, double lo, double hi, const char *unit, const char *what,
                    double scale, ts_schedule *out, tsc_error *err)
{
  char why[320];
  if (tsc_parse_schedule(e->value, out, why, sizeof why) != 0)
    return tsc_ini_fail(ini, e, err, "%s", why);
  for (int i = 0; i < out->n; i++) {
    if (out->v[i] < lo || out->v[i] > hi)
      return tsc_ini_fail(ini, e, err, "point %d: %g %s is outside %s (%g to %g %s)", i + 1, out->v[i], unit, what,
                          lo, hi, unit);
    out->v[i] *= scale;
  }
  return 0;
}

/* 1 when some segment of s [rad] is steeper than rate [rad/s]. */
static int steeper_than(const ts_schedule *s, double rate)
{
  for (int i = 1; i < s->n; i++)
    if (fabs(s->v[i] - s->v[i - 1]) > rate * (s->t[i] - s->t[i - 1]) * (1.0 + 1e-12))
      return 1;
  return 0;
}

static int read_controls(tsc_ini *ini, ts_model *m, tsc_error *err)
{
  ts_controls *c = &m->ctl;
  const ts_aircraft *ac = &m->ac;
  tsc_entry *tiller = tsc_ini_find(ini, "controls", "tiller");
  tsc_entry *steering = tsc_ini_find(ini, "controls", "steering");
  tsc_entry *pedals = tsc_ini_find(ini, "controls", "pedals");
  tsc_entry *rudder = tsc_ini_find(ini, "controls", "rudder");
  if (tiller && steering)
    return tsc_ini_fail(ini, tiller, err, "give either tiller (the handwheel, through the steering law) or steering "
                        "(the nose-wheel angle itself), not both (steering is at line %d)", steering->line);
  const double hmax = ac->tiller_map.n > 0 ? ac->tiller_map.t[ac->tiller_map.n - 1] / DEG + 1e-9 : 75.0;
  if (tiller && schedule(ini, tiller, -hmax, hmax, "deg", "the handwheel travel", DEG, &c->tiller, err) != 0)
    return -1;
  if (pedals && schedule(ini, pedals, -100, 100, "%", "the pedal travel", 0.01, &c->pedals, err) != 0)
    return -1;
  const double rmax = ac->rudder_max / DEG + 1e-9; /* 30 deg round-trips to 30.000000000000004 */
  if (rudder) {
    if (schedule(ini, rudder, -rmax, rmax, "deg", "the rudder travel", DEG, &c->rudder, err) != 0)
      return -1;
  } else if (pedals) {
    /* the pedals move the rudder too: full pedal, full travel (the limiter cuts it at speed) */
    c->rudder = c->pedals;
    for (int i = 0; i < c->rudder.n; i++)
      c->rudder.v[i] *= ac->rudder_max;
  }
  static const char *const onoff[] = { "off", "on", NULL };
  int nws = 1;
  if (tsc_ini_choice(ini, "controls", "nws", 0, onoff, "nose-wheel steering (off: the nose wheel casters)", &nws, err) < 0)
    return -1;
  tsc_entry *nws_e = tsc_ini_find(ini, "controls", "nws");
  if (!nws && (tiller || steering))
    return tsc_ini_fail(ini, nws_e, err, "nws = off (castering) cannot go with %s (line %d)", tiller ? "tiller" : "steering",
                        (tiller ? tiller : steering)->line);
  c->nws_off = !nws;
  c->steer_tiller = tiller != NULL;
  c->steer_law = !c->nws_off && (tiller || pedals || steeper_than(&c->steering, ac->steer_rate));
  static const char *const side[] = { "engine_failure_left", "engine_failure_right" };
  for (int e = 0; e < 2; e++) {
    double t = -1.0;
    if (tsc_ini_number(ini, "controls", side[e], 0,
                       (tsc_range){ 0, m->duration, 0, "s", "engine failure time (within the duration)" }, &t, err) < 0)
      return -1;
    c->engine_failure[e] = t;
  }
  return 0;
}

int tsc_lateral_read(tsc_ini *ini, tsc_scenario *sc, tsc_error *err)
{
  ts_model *m = &sc->model;
  static const char *const onoff[] = { "off", "on", NULL };
  int lat = 1;
  if (tsc_ini_choice(ini, "aircraft", "lateral_aero", 0, onoff, "lateral aerodynamics setting", &lat, err) < 0)
    return -1;
  m->lateral_aero = lat;
  static const char *const drags[] = { "calibrated", "buildup", NULL };
  int drag = 0;
  if (tsc_ini_choice(ini, "aircraft", "drag", 0, drags, "drag coefficient source", &drag, err) < 0)
    return -1;
  m->drag_buildup = drag;
  double vr = 0.0, rate = m->ac.pitch_rate / DEG;
  if (tsc_ini_number(ini, "controls", "rotate_speed", 0, (tsc_range){ 0, 120, 1, "m/s", "true airspeed to rotate at" },
                     &vr, err) < 0
      || tsc_ini_number(ini, "controls", "pitch_rate", 0, (tsc_range){ 0, 10, 1, "deg/s", "rotation rate" }, &rate,
                        err) < 0)
    return -1;
  tsc_entry *pr = tsc_ini_find(ini, "controls", "pitch_rate");
  if (pr && vr <= 0.0)
    return tsc_ini_fail(ini, pr, err, "needs rotate_speed");
  m->ctl.rotate_speed = vr;
  m->ctl.pitch_rate = rate * DEG;
  if (read_controls(ini, m, err) != 0)
    return -1;
  double from = 0.0;
  if (tsc_ini_number(ini, "environment", "wind_speed", 0, (tsc_range){ 0, 50, 0, "m/s", "steady wind speed" },
                     &m->env.wind_speed, err) < 0
      || tsc_ini_number(ini, "environment", "wind_from", 0,
                        (tsc_range){ 0, 360, 0, "deg", "true direction the wind comes from" }, &from, err) < 0)
    return -1;
  /* true bearing -> the sim's frame: [location] heading is the true bearing of the X axis */
  m->env.wind_from = (from - (sc->has_location ? sc->location_heading / DEG : 0.0)) * DEG;
  tsc_entry *gust = tsc_ini_find(ini, "environment", "gust");
  if (gust && schedule(ini, gust, 0, 30, "m/s", "the gust range", 1.0, &m->env.gust, err) != 0)
    return -1;
  tsc_entry *dir = tsc_ini_find(ini, "environment", "wind_from");
  if ((dir || gust) && !tsc_ini_find(ini, "environment", "wind_speed"))
    return tsc_ini_fail_missing(ini, "environment", "wind_speed",
                                "the steady wind in m/s (0 to 50) that wind_from and gust go with", err);
  return 0;
}
