#include "tsc_scenario.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ts_runway.h"
#include "ts_sim.h"
#include "ts_utf8.h"
#include "tsc_airport.h"
#include "tsc_assets.h"
#include "tsc_ini.h"
#include "tsc_lateral.h"
#include "tsc_outline.h"
#include "tsc_pilot.h"
#include "tsc_value.h"

#define DEG (TS_PI / 180.0)

/* [render]: each key through its validator (tsc_render_set), the line kept for later messages */
static int read_render(tsc_ini *ini, tsc_scenario *sc, tsc_error *err)
{
  tsc_render *r = &sc->render;
  tsc_render_defaults(r, sc->model.initial.psi);
  char why[512];
  for (int k = 0; k < TSC_R_COUNT; k++) {
    tsc_entry *e = tsc_ini_find(ini, "render", tsc_render_keys[k]);
    if (!e)
      continue;
    if (tsc_render_set(r, (tsc_render_key)k, e->value, why, sizeof why) != 0)
      return tsc_ini_fail(ini, e, err, "%s", why);
    r->line[k] = e->line;
  }
  tsc_render_key blame;
  /* the frame count is checked here only for a rate the file sets; run checks its own window */
  const double frames = r->line[TSC_R_FPS] ? floor(sc->model.duration * r->fps + 1e-9) + 1 : 0;
  if (tsc_render_check(r, frames, why, sizeof why, &blame) != 0)
    return tsc_ini_fail(ini, tsc_ini_find(ini, "render", tsc_render_keys[blame]), err, "%s", why);
  return 0;
}

/* [captions]: every key a time in seconds within the run, every value at most 63 characters */
static int read_captions(tsc_ini *ini, tsc_scenario *sc, tsc_error *err)
{
  for (int i = 0; i < ini->count; i++) {
    tsc_entry *e = &ini->entries[i];
    if (strcmp(e->section, "captions") != 0)
      continue;
    double t;
    char why[160];
    if (tsc_parse_number(e->key, &t, why, sizeof why) != 0 || t < 0 || t > sc->model.duration)
      return tsc_ini_fail(ini, e, err, "a caption's key is its time: a number of seconds from 0 to %g (the duration)",
                          sc->model.duration);
    if (ts_utf8_chars(e->value) > TSC_CAPTION_CHARS || strlen(e->value) >= sizeof sc->caption_text[0])
      return tsc_ini_fail(ini, e, err, "a caption is at most %d characters (it has %zu)", TSC_CAPTION_CHARS,
                          ts_utf8_chars(e->value));
    if (sc->ncaptions == TSC_MAX_CAPTIONS)
      return tsc_ini_fail(ini, e, err, "more than %d captions", TSC_MAX_CAPTIONS);
    if (sc->ncaptions > 0 && !(t > sc->caption_t[sc->ncaptions - 1]))
      return tsc_ini_fail(ini, e, err, "caption times must increase (previous caption at %g s)",
                          sc->caption_t[sc->ncaptions - 1]);
    sc->caption_t[sc->ncaptions] = t;
    strcpy(sc->caption_text[sc->ncaptions], e->value);
    sc->ncaptions++;
  }
  return 0;
}

static int read_location(tsc_ini *ini, tsc_scenario *sc, tsc_error *err)
{
  if (!tsc_ini_section_line(ini, "location"))
    return 0;
  double heading = 0;
  if (tsc_ini_number(ini, "location", "latitude", 1, (tsc_range){ -89, 89, 0, "deg", "latitude, north positive" },
                     &sc->latitude, err) < 0
      || tsc_ini_number(ini, "location", "longitude", 1, (tsc_range){ -180, 180, 0, "deg", "longitude, east positive" },
                        &sc->longitude, err) < 0
      || tsc_ini_number(ini, "location", "heading", 1, (tsc_range){ 0, 360, 0, "deg", "true heading of the X axis" },
                        &heading, err) < 0)
    return -1;
  sc->location_heading = heading * DEG;
  sc->has_location = 1;
  return 0;
}

/* Without [airport]: the runway the frames draw (tsv_ground), TSC_RUNWAY_WIDTH wide and [render]
 * runway_length long, from threshold_behind behind the start along runway_heading, as a rectangle
 * for the gear margins (docs/model.md E5). */
#define TSC_RUNWAY_WIDTH 45.0   /* [m] the drawn runway's width (TSV_RUNWAY_WIDTH) */
static void generated_runway(tsc_scenario *sc)
{
  const tsc_render *r = &sc->render;
  const ts_state *s0 = &sc->model.initial;
  const double c = cos(r->runway_heading), sn = sin(r->runway_heading), hw = 0.5 * TSC_RUNWAY_WIDTH;
  const double n0 = s0->x - r->threshold_behind * c, e0 = s0->y - r->threshold_behind * sn;
  const double along[4] = { 0.0, r->runway_length, r->runway_length, 0.0 }, right[4] = { -hw, -hw, hw, hw };
  double x[4], y[4];
  for (int k = 0; k < 4; k++) {
    x[k] = n0 + along[k] * c - right[k] * sn;
    y[k] = e0 + along[k] * sn + right[k] * c;
  }
  ts_pavement_init(&sc->pavement);
  if (ts_pavement_add_ring(&sc->pavement, x, y, 4, TS_AREA_RUNWAY, 0) == 0 && ts_pavement_finish(&sc->pavement) == 0)
    sc->model.runway_area = &sc->pavement;
}

/* [airport] file (GeoJSON, beside the scenario) placed by [location]; then [pilot] */
static int read_airport(tsc_ini *ini, const char *path, tsc_scenario *sc, tsc_error *err)
{
  if (tsc_ini_section_line(ini, "airport")) {
    tsc_entry *e = tsc_ini_find(ini, "airport", "file");
    if (!e)
      return tsc_ini_fail_missing(ini, "airport", "file", "a GeoJSON file, relative to the scenario file", err);
    if (!sc->has_location)
      return tsc_ini_fail(ini, e, err, "needs a [location] (latitude, longitude, heading) to place the file");
    const char *slash = strrchr(path, '/');
    const int dir = e->value[0] == '/' || !slash ? 0 : (int)(slash - path + 1);
    if (snprintf(sc->airport_path, sizeof sc->airport_path, "%.*s%s", dir, path, e->value)
        >= (int)sizeof sc->airport_path)
      return tsc_ini_fail(ini, e, err, "path too long");
    const tsc_origin o = { sc->latitude, sc->longitude, sc->location_heading };
    tsc_error why;
    if (tsc_airport_load(sc->airport_path, &o, &sc->pavement, &why) != 0)
      return tsc_ini_fail(ini, e, err, "%s", why.msg);
    sc->model.pavement = &sc->pavement;
  } else {
    generated_runway(sc);   /* four points always fit; were it to fail, no margins */
  }
  const int rc = tsc_pilot_read(ini, sc->model.pavement, &sc->pilot, err);
  if (rc > 0)
    sc->model.pilot = &sc->pilot;
  return rc < 0 ? -1 : 0;
}

static int read_name(tsc_ini *ini, tsc_scenario *sc, tsc_error *err)
{
  tsc_entry *e = tsc_ini_find(ini, "scenario", "name");
  if (!e)
    return tsc_ini_fail_missing(ini, "scenario", "name", "the scenario's name, used for output folders", err);
  size_t n = strlen(e->value);
  if (n == 0 || n >= sizeof sc->name || e->value[0] == '.'
      || strspn(e->value, "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.") != n)
    return tsc_ini_fail(ini, e, err,
                        "a name is 1 to %zu ASCII letters, digits, '_', '-' or '.', not starting with '.' (it names "
                        "the output folder; description and captions take any UTF-8 text)",
                        sizeof sc->name - 1);
  strcpy(sc->name, e->value);
  sc->name_line = e->line;
  e = tsc_ini_find(ini, "scenario", "description");
  if (e) {
    if (strlen(e->value) >= sizeof sc->description)
      return tsc_ini_fail(ini, e, err, "description longer than %zu bytes (a non-ASCII character takes 2 to 4)", sizeof sc->description - 1);
    strcpy(sc->description, e->value);
  }
  return 0;
}

/* A schedule key: values checked against [lo, hi] in the file's unit, then scaled to SI. */
static int read_schedule(tsc_ini *ini, tsc_entry *e, double lo, double hi, const char *unit,
                         const char *limit_name, double scale, ts_schedule *out, tsc_error *err)
{
  char why[320];
  if (tsc_parse_schedule(e->value, out, why, sizeof why) != 0)
    return tsc_ini_fail(ini, e, err, "%s", why);
  for (int i = 0; i < out->n; i++) {
    if (out->v[i] < lo || out->v[i] > hi) {
      if (out->n == 1)
        return tsc_ini_fail(ini, e, err, "%g %s is outside %s (%g to %g %s)", out->v[i], unit, limit_name, lo, hi, unit);
      return tsc_ini_fail(ini, e, err, "point %d: %g %s is outside %s (%g to %g %s)", i + 1, out->v[i], unit,
                          limit_name, lo, hi, unit);
    }
    out->v[i] *= scale;
  }
  return 0;
}

static int read_aircraft(tsc_ini *ini, const char *assets_dir, tsc_scenario *sc, tsc_error *err)
{
  ts_model *m = &sc->model;
  tsc_entry *e = tsc_ini_find(ini, "aircraft", "type");
  if (!e)
    return tsc_ini_fail_missing(ini, "aircraft", "type", "a file name under assets/aircraft/, e.g. a319", err);
  tsc_error why;
  if (strlen(e->value) >= sizeof sc->aircraft_type
      || tsc_assets_aircraft(assets_dir, e->value, sc->aircraft_path, sizeof sc->aircraft_path, &why) != 0)
    return tsc_ini_fail(ini, e, err, "%s", strlen(e->value) >= sizeof sc->aircraft_type ? "name too long" : why.msg);
  strcpy(sc->aircraft_type, e->value);
  if (tsc_aircraft_load(sc->aircraft_path, &m->ac, &sc->aircraft, err) != 0)
    return -1;
  char outline[64];
  snprintf(outline, sizeof outline, "%s_outline", sc->aircraft_type);
  if (tsc_assets_aircraft(assets_dir, outline, sc->outline_path, sizeof sc->outline_path, &why) != 0)
    return tsc_ini_fail(ini, e, err, "the aircraft's silhouette: %s", why.msg);
  if (tsc_outline_load(sc->outline_path, &sc->outline, err) != 0)
    return -1;

  const ts_aircraft *ac = &m->ac;
  char what[128];
  snprintf(what, sizeof what, "%s operating mass", sc->aircraft.name);
  if (tsc_ini_number(ini, "aircraft", "mass", 1, (tsc_range){ ac->mass_min, ac->mass_max, 0, "kg", what },
                     &m->mass, err) < 0)
    return -1;
  double cg = 0;
  snprintf(what, sizeof what, "centre of gravity (%s limits)", sc->aircraft.name);
  if (tsc_ini_number(ini, "aircraft", "cg", 1, (tsc_range){ ac->cg_min * 100, ac->cg_max * 100, 0, "% MAC", what },
                     &cg, err) < 0)
    return -1;
  m->cg = cg / 100.0;
  static const char *const flaps[] = { "clean", "1+F", NULL };
  int f = TS_FLAPS_CLEAN;
  if (tsc_ini_choice(ini, "aircraft", "flaps", 0, flaps, "flap configuration", &f, err) < 0)
    return -1;
  m->flaps = (ts_flaps)f;
  /* at least 1000 kg m^2 (a light aircraft's; the A319's is about 4e6): far below, the yaw mode
   * is so stiff that the integrator takes steps of nanoseconds or fails (izz = 1e-3: non-finite at
   * 2 s; izz = 1: the fast 180-degree turn ran for minutes) */
  if (tsc_ini_number(ini, "aircraft", "izz", 0, (tsc_range){ 1e3, 1e9, 0, "kg m^2", "yaw inertia" },
                     &m->izz_override, err) < 0)
    return -1;
  static const char *const tyres[] = { "linear", "saturating", NULL };
  static const char *const onoff[] = { "off", "on", NULL };
  int law = (int)m->tyres, transfer = m->load_transfer;
  if (tsc_ini_choice(ini, "aircraft", "tyres", 0, tyres, "tyre law", &law, err) < 0
      || tsc_ini_choice(ini, "aircraft", "load_transfer", 0, onoff, "load transfer setting", &transfer, err) < 0)
    return -1;
  m->tyres = (ts_tyre_law)law;
  m->load_transfer = transfer;
  return 0;
}

static int read_initial(tsc_ini *ini, ts_model *m, tsc_error *err)
{
  double yaw_rate = 0, heading = 0;
  if (tsc_ini_number(ini, "initial", "vx", 0, (tsc_range){ 0, 120, 0, "m/s", "forward speed" }, &m->initial.vx, err) < 0
      || tsc_ini_number(ini, "initial", "vy", 0, (tsc_range){ -20, 20, 0, "m/s", "lateral speed" }, &m->initial.vy, err) < 0
      || tsc_ini_number(ini, "initial", "yaw_rate", 0, (tsc_range){ -60, 60, 0, "deg/s", "yaw rate" }, &yaw_rate, err) < 0
      || tsc_ini_number(ini, "initial", "x", 0, (tsc_range){ -1e6, 1e6, 0, "m", "north position" }, &m->initial.x, err) < 0
      || tsc_ini_number(ini, "initial", "y", 0, (tsc_range){ -1e6, 1e6, 0, "m", "east position" }, &m->initial.y, err) < 0
      || tsc_ini_number(ini, "initial", "heading", 0, (tsc_range){ -360, 360, 0, "deg", "heading" }, &heading, err) < 0)
    return -1;
  m->initial.r = yaw_rate * DEG;
  m->initial.psi = heading * DEG;
  return 0;
}

/* [controls] brake, brake_left/brake_right, autobrake, autobrake_from, reverse: all optional */
static int read_brakes(tsc_ini *ini, ts_model *m, tsc_error *err)
{
  tsc_entry *both = tsc_ini_find(ini, "controls", "brake");
  tsc_entry *left = tsc_ini_find(ini, "controls", "brake_left");
  tsc_entry *right = tsc_ini_find(ini, "controls", "brake_right");
  if (both && (left || right))
    return tsc_ini_fail(ini, left ? left : right, err,
                        "give either brake (both main gears) or brake_left and brake_right, not both (brake is at line %d)",
                        both->line);
  if (!both && (left || right) && (!left || !right))
    return tsc_ini_fail_missing(ini, "controls", left ? "brake_right" : "brake_left",
                                "brake_left and brake_right go together, % of brake pedal travel, 0 to 100", err);
  if (both) {
    if (read_schedule(ini, both, 0, 100, "%", "the brake pedal travel", 0.01, &m->ctl.brake_left, err) != 0)
      return -1;
    m->ctl.brake_right = m->ctl.brake_left;
  } else if (left && (read_schedule(ini, left, 0, 100, "%", "the brake pedal travel", 0.01, &m->ctl.brake_left, err) != 0
                      || read_schedule(ini, right, 0, 100, "%", "the brake pedal travel", 0.01, &m->ctl.brake_right, err) != 0)) {
    return -1;
  }
  tsc_entry *rev = tsc_ini_find(ini, "controls", "reverse");
  if (rev && read_schedule(ini, rev, 0, 100, "%", "the reverse thrust range", 0.01, &m->ctl.reverse, err) != 0)
    return -1;
  static const char *const modes[] = { "off", "lo", "med", "max", NULL };
  int mode = TS_AUTOBRAKE_OFF;
  if (tsc_ini_choice(ini, "controls", "autobrake", 0, modes, "autobrake mode", &mode, err) < 0)
    return -1;
  m->ctl.autobrake = (ts_autobrake_mode)mode;
  tsc_entry *from = tsc_ini_find(ini, "controls", "autobrake_from");
  if (from && mode == TS_AUTOBRAKE_OFF)
    return tsc_ini_fail(ini, from, err, "needs autobrake = lo, med or max");
  if (tsc_ini_number(ini, "controls", "autobrake_from", 0,
                     (tsc_range){ 0, m->duration, 0, "s", "autobrake engagement time (within the duration)" },
                     &m->ctl.autobrake_from, err) < 0)
    return -1;
  return 0;
}

static int read_controls(tsc_ini *ini, ts_model *m, tsc_error *err)
{
  if (tsc_ini_section_line(ini, "pilot"))
    return tsc_pilot_check_controls(ini, err) != 0 ? -1 : read_brakes(ini, m, err);
  tsc_entry *both = tsc_ini_find(ini, "controls", "thrust");
  tsc_entry *left = tsc_ini_find(ini, "controls", "thrust_left");
  tsc_entry *right = tsc_ini_find(ini, "controls", "thrust_right");
  if (both && (left || right))
    return tsc_ini_fail(ini, left ? left : right, err,
                        "give either thrust (both engines) or thrust_left and thrust_right, not both (thrust is at line %d)",
                        both->line);
  if (!both && !left && !right)
    return tsc_ini_fail_missing(ini, "controls", "thrust",
                                "% of maximum thrust, 0 to 100, a number or a schedule 't:value, ...'; "
                                "or thrust_left and thrust_right", err);
  if (!both && (!left || !right))
    return tsc_ini_fail_missing(ini, "controls", left ? "thrust_right" : "thrust_left",
                                "thrust_left and thrust_right go together, % of maximum thrust, 0 to 100", err);
  if (both) {
    if (read_schedule(ini, both, 0, 100, "%", "the thrust range", 0.01, &m->ctl.throttle_left, err) != 0)
      return -1;
    m->ctl.throttle_right = m->ctl.throttle_left;
  } else if (read_schedule(ini, left, 0, 100, "%", "the thrust range", 0.01, &m->ctl.throttle_left, err) != 0
             || read_schedule(ini, right, 0, 100, "%", "the thrust range", 0.01, &m->ctl.throttle_right, err) != 0) {
    return -1;
  }
  tsc_entry *steer = tsc_ini_find(ini, "controls", "steering");
  if (steer) {
    const double lim = m->ac.steer_max / DEG;
    if (read_schedule(ini, steer, -lim, lim, "deg", "the nose-wheel steering limit", DEG, &m->ctl.steering, err) != 0)
      return -1;
  }
  return read_brakes(ini, m, err);
}

static int read_environment(tsc_ini *ini, ts_model *m, tsc_error *err)
{
  if (tsc_ini_number(ini, "environment", "elevation", 0, (tsc_range){ -500, 4500, 0, "m", "airport elevation" },
                     &m->env.elevation, err) < 0
      || tsc_ini_number(ini, "environment", "isa_deviation", 0, (tsc_range){ -60, 60, 0, "K", "ISA temperature deviation" },
                        &m->env.isa_deviation, err) < 0
      || tsc_ini_number(ini, "environment", "rolling_resistance", 0, (tsc_range){ 0, 0.5, 0, "", "rolling resistance coefficient" },
                        &m->env.rolling_resistance, err) < 0)
    return -1;
  int rwy = TS_RWY_DRY;
  if (tsc_ini_choice(ini, "environment", "runway_condition", 0, ts_runway_names, "runway condition", &rwy, err) < 0
      || tsc_ini_number(ini, "environment", "friction", 0,
                        (tsc_range){ 0.02, 1.0, 0, "", "maximum tyre-runway friction coefficient" }, &m->env.friction,
                        err) < 0)
    return -1;
  m->env.runway = (ts_runway_condition)rwy;
  m->env.contaminant_depth = ts_runway_default_depth(m->env.runway);
  tsc_entry *depth = tsc_ini_find(ini, "environment", "contaminant_depth");
  if (depth && ts_runway_density(m->env.runway) <= 0.0)
    return tsc_ini_fail(ini, depth, err, "applies to runway_condition = standing_water, slush or dry_snow only");
  double mm = m->env.contaminant_depth * 1e3;
  if (tsc_ini_number(ini, "environment", "contaminant_depth", 0, (tsc_range){ 0, 50, 0, "mm", "contaminant depth" },
                     &mm, err) < 0)
    return -1;
  m->env.contaminant_depth = mm * 1e-3;
  return 0;
}

/* The sections of a scenario file and the keys of each. */
static const char *const k_scenario[] = { "name", "description", "duration", "sample_rate", NULL };
static const char *const k_aircraft[] = { "type", "mass", "cg", "flaps", "izz", "tyres", "load_transfer",
                                          "lateral_aero", "drag", NULL };
static const char *const k_initial[] = { "vx", "vy", "yaw_rate", "x", "y", "heading", NULL };
static const char *const k_controls[] = { "thrust", "thrust_left", "thrust_right", "steering", "brake", "brake_left",
                                          "brake_right", "autobrake", "autobrake_from", "reverse",
                                          "rudder", "tiller", "pedals", "engine_failure_left", "engine_failure_right",
                                          "nws", "rotate_speed", "pitch_rate", NULL };
static const char *const k_environment[] = { "elevation", "isa_deviation", "rolling_resistance", "runway_condition",
                                             "friction", "contaminant_depth", "wind_speed", "wind_from", "gust",
                                             NULL };

static const char *const k_location[] = { "latitude", "longitude", "heading", NULL };
static const char *const k_airport[] = { "file", NULL };
static const char *const m_scenario[] = { "description", NULL };
static const char *const m_controls[] = { "thrust", "thrust_left", "thrust_right", "steering", "brake",
                                          "brake_left", "brake_right", "reverse", "rudder", "tiller", "pedals",
                                          NULL };
static const char *const m_environment[] = { "gust", NULL };
static const tsc_schema schema[] = { { "scenario", k_scenario, m_scenario }, { "aircraft", k_aircraft, NULL },
                                     { "initial", k_initial, NULL }, { "controls", k_controls, m_controls },
                                     { "environment", k_environment, m_environment }, { "render", tsc_render_keys, NULL },
                                     { "location", k_location, NULL }, { "captions", NULL, NULL },
                                     { "airport", k_airport, NULL }, { "pilot", tsc_pilot_keys, tsc_pilot_multiline } };
#define NSCHEMA ((int)(sizeof schema / sizeof schema[0]))

int tsc_scenario_check_key(const char *section, const char *key, char *why, size_t cap)
{
  return tsc_schema_check_key(schema, NSCHEMA, section, key, why, cap);
}

static int build(tsc_ini *ini, int rc, const char *path, const char *assets_dir, tsc_scenario *sc, tsc_error *err);

int tsc_scenario_load(const char *path, const char *assets_dir, tsc_scenario *sc, tsc_error *err)
{
  tsc_ini ini;
  const int rc = tsc_ini_load(&ini, path, err);
  return build(&ini, rc, path, assets_dir, sc, err);
}

int tsc_scenario_parse(const char *name, const char *text, size_t len, const char *assets_dir, tsc_scenario *sc,
                       tsc_error *err)
{
  tsc_ini ini;
  const int rc = tsc_ini_parse(&ini, name, text, len, err);
  return build(&ini, rc, name, assets_dir, sc, err);
}

int tsc_scenario_parse_with(const char *name, const char *text, size_t len, const char *assets_dir,
                            const tsc_override *ov, int nov, tsc_scenario *sc, tsc_error *err)
{
  tsc_ini ini;
  int rc = tsc_ini_parse(&ini, name, text, len, err);
  for (int i = 0; rc == 0 && i < nov; i++)
    rc = tsc_ini_set(&ini, &ov[i], err);
  return build(&ini, rc, name, assets_dir, sc, err);
}

/* Validates a parsed file into sc; frees ini. rc is the parse result. */
static int build(tsc_ini *ini_p, int rc, const char *path, const char *assets_dir, tsc_scenario *sc, tsc_error *err)
{
  memset(sc, 0, sizeof *sc);
  ts_model *m = &sc->model;
  ts_model_defaults(m);
  tsc_ini ini = *ini_p;
  if (rc == 0)
    rc = tsc_ini_check_schema(&ini, schema, NSCHEMA, err);
  if (rc == 0)
    rc = read_name(&ini, sc, err);
  if (rc == 0 && tsc_ini_number(&ini, "scenario", "duration", 1, (tsc_range){ 0, 3600, 1, "s", "duration" },
                                &m->duration, err) < 0)
    rc = -1;
  if (rc == 0 && tsc_ini_number(&ini, "scenario", "sample_rate", 0, (tsc_range){ 0, 1000, 1, "Hz", "output sample rate" },
                                &m->sample_rate, err) < 0)
    rc = -1;
  if (rc == 0 && (double)ts_sim_sample_count(m) > TSC_MAX_SAMPLES) {
    tsc_entry *e = tsc_ini_find(&ini, "scenario", "sample_rate");
    if (!e)
      e = tsc_ini_find(&ini, "scenario", "duration");
    rc = tsc_ini_fail(&ini, e, err, "%g s at %g samples/s is %.0f samples; at most %ld (lower the sample rate)",
                      m->duration, m->sample_rate, (double)ts_sim_sample_count(m), TSC_MAX_SAMPLES);
  }
  if (rc == 0)
    rc = read_aircraft(&ini, assets_dir, sc, err);
  if (rc == 0)
    rc = read_initial(&ini, m, err);
  if (rc == 0)
    rc = read_controls(&ini, m, err);
  if (rc == 0)
    rc = read_environment(&ini, m, err);
  if (rc == 0)
    rc = read_render(&ini, sc, err);
  if (rc == 0)
    rc = read_location(&ini, sc, err);
  if (rc == 0)
    rc = tsc_lateral_read(&ini, sc, err);
  if (rc == 0)
    rc = read_airport(&ini, path, sc, err);
  if (rc == 0)
    rc = read_captions(&ini, sc, err);
  if (rc == 0 && ts_model_derive(m) != 0)
    rc = tsc_fail(err, "%s: the CG at %.1f %% MAC lies outside the gear base of %s", path, m->cg * 100,
                  sc->aircraft_path);
  tsc_ini_free(&ini);
  return rc;
}
