#include "tso_summary.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "ts_alloc.h"
#include "ts_brake.h"
#include "ts_runway.h"

#define DEG (180.0 / TS_PI)

static cJSON *gear_triplet(const double v[TS_GEAR_COUNT], double scale)
{
  cJSON *o = cJSON_CreateObject();
  cJSON_AddNumberToObject(o, "nose", v[TS_GEAR_NOSE] * scale);
  cJSON_AddNumberToObject(o, "left", v[TS_GEAR_LEFT] * scale);
  cJSON_AddNumberToObject(o, "right", v[TS_GEAR_RIGHT] * scale);
  return o;
}

static cJSON *model_json(const ts_model *m)
{
  const ts_aircraft *ac = &m->ac;
  cJSON *o = cJSON_CreateObject();
  cJSON_AddNumberToObject(o, "mass_kg", m->mass);
  cJSON_AddNumberToObject(o, "cg_pct_mac", m->cg * 100.0);
  cJSON_AddStringToObject(o, "flaps", m->flaps == TS_FLAPS_CONF1F ? "1+F" : "clean");
  cJSON_AddNumberToObject(o, "lxn_m", m->lxn);
  cJSON_AddNumberToObject(o, "lxm_m", m->lxm);
  cJSON_AddNumberToObject(o, "lym_m", m->lym);
  cJSON_AddNumberToObject(o, "lye_m", m->lye);
  cJSON_AddNumberToObject(o, "wheelbase_m", m->lxn + m->lxm);
  cJSON_AddNumberToObject(o, "izz_kgm2", m->izz);
  cJSON_AddBoolToObject(o, "izz_overridden", m->izz_override > 0.0);
  cJSON_AddItemToObject(o, "static_load_N", gear_triplet(m->static_load, 1.0));
  cJSON_AddStringToObject(o, "tyre_law", m->tyres == TS_TYRE_SATURATING ? "saturating" : "linear");
  cJSON_AddBoolToObject(o, "load_transfer", m->load_transfer);
  cJSON_AddBoolToObject(o, "lateral_aero", m->lateral_aero);
  cJSON_AddStringToObject(o, "drag", m->drag_buildup ? "buildup" : "calibrated");
  cJSON_AddNumberToObject(o, "wind_speed_mps", m->env.wind_speed);
  cJSON_AddNumberToObject(o, "wind_from_deg", m->env.wind_from * 180.0 / TS_PI);   /* the sim's frame */
  cJSON_AddBoolToObject(o, "nose_wheel_steering", !m->ctl.nws_off);
  if (m->ctl.rotate_speed > 0.0)
    cJSON_AddNumberToObject(o, "rotate_speed_mps", m->ctl.rotate_speed);
  cJSON_AddItemToObject(o, "cornering_stiffness_Nprad", gear_triplet(m->cornering_stiffness, 1.0));
  cJSON_AddNumberToObject(o, "max_thrust_per_engine_N", ac->max_thrust);
  cJSON_AddStringToObject(o, "thrust_lapse", ac->lapse == TS_LAPSE_BARTEL_YOUNG ? "bartel_young" : "none");
  cJSON_AddNumberToObject(o, "cl", m->cl);
  cJSON_AddNumberToObject(o, "cd", m->cd);
  cJSON_AddNumberToObject(o, "rolling_resistance", m->env.rolling_resistance);
  cJSON_AddStringToObject(o, "runway_condition", ts_runway_names[m->env.runway]);
  cJSON_AddNumberToObject(o, "rwycc", ts_runway_rwycc(m->env.runway, m->temperature));
  if (m->env.friction > 0.0)
    cJSON_AddNumberToObject(o, "friction_override", m->env.friction);
  else
    cJSON_AddNullToObject(o, "friction_override");
  cJSON_AddNumberToObject(o, "contaminant_depth_mm", m->env.contaminant_depth * 1e3);
  cJSON *vp = cJSON_AddObjectToObject(o, "hydroplaning_speed_mps");
  cJSON_AddNumberToObject(vp, "nose", ts_runway_planing_speed(ac->nose_pressure, 0));
  cJSON_AddNumberToObject(vp, "main", ts_runway_planing_speed(ac->main_pressure, 0));
  cJSON_AddNumberToObject(o, "cg_height_m", ac->cg_height);
  cJSON_AddNumberToObject(o, "thrust_line_height_m", ac->thrust_height);
  cJSON_AddNumberToObject(o, "brake_force_max_per_gear_N", ts_brake_force_max(ac));
  static const char *const modes[] = { "off", "lo", "med", "max" };
  cJSON_AddStringToObject(o, "autobrake", modes[m->ctl.autobrake]);
  cJSON_AddNumberToObject(o, "autobrake_from_s", m->ctl.autobrake_from);
  cJSON_AddNumberToObject(o, "air_density_kgpm3", m->rho);
  cJSON_AddNumberToObject(o, "air_temperature_K", m->temperature);
  cJSON_AddNumberToObject(o, "air_pressure_Pa", m->pressure);
  return o;
}

/* The peak of every field the table gives a summary key, in the field's unit (ts_fields.h). */
static void add_peaks(cJSON *pk, const ts_stats *st)
{
  for (int f = 0; f < TS_FIELD_COUNT; f++) {
    const ts_field *d = &ts_fields[f];
    if (!d->peak || d->gear > 0)
      continue;
    if (d->gear == 0)
      cJSON_AddItemToObject(pk, d->peak, gear_triplet(&st->peak[f], d->scale));
    else
      cJSON_AddNumberToObject(pk, d->peak, st->peak[f] * d->scale);
  }
}

static const char *const gear_names[] = { "nose", "left", "right" };

static cJSON *events_json(const ts_stats *st)
{
  cJSON *a = cJSON_CreateArray();
  for (int i = 0; i < st->nevents; i++) {
    const ts_event *e = &st->events[i];
    cJSON *o = cJSON_CreateObject();
    cJSON_AddNumberToObject(o, "t_s", e->t);
    cJSON_AddStringToObject(o, "kind", ts_event_names[e->kind]);
    if (e->kind == TS_EVENT_ENGINE_FAILURE || e->kind == TS_EVENT_ROTATION || e->kind == TS_EVENT_LIFT_OFF) {
      if (e->kind == TS_EVENT_ENGINE_FAILURE)
        cJSON_AddStringToObject(o, "engine", gear_names[e->gear]);
      cJSON_AddNumberToObject(o, "ground_speed_mps", e->value);
      cJSON_AddNumberToObject(o, "airspeed_mps", e->airspeed);
      cJSON_AddNumberToObject(o, "distance_m", e->distance);
    } else if (e->gear >= 0)
      cJSON_AddStringToObject(o, "gear", gear_names[e->gear]);
    if (e->kind == TS_EVENT_FRICTION_LIMIT || e->kind == TS_EVENT_FRICTION_EXCEEDED)
      cJSON_AddNumberToObject(o, "friction_use", e->value);
    else if (e->kind == TS_EVENT_HYDROPLANING)
      cJSON_AddNumberToObject(o, "ground_speed_mps", e->value);
    else if (e->kind == TS_EVENT_STOP)
      cJSON_AddNumberToObject(o, "distance_m", e->value);
    cJSON_AddItemToArray(a, o);
  }
  return a;
}

/* pavement, clearance_min_m and path: null when the scenario has no [airport] / [pilot] */
static void add_excursions(cJSON *root, const ts_excursion *ex)
{
  if (ex->has_pavement) {
    cJSON *pv = cJSON_AddObjectToObject(root, "pavement");
    cJSON_AddItemToObject(pv, "min_margin_m", gear_triplet(ex->min_margin, 1.0));
    cJSON_AddItemToObject(pv, "min_margin_t_s", gear_triplet(ex->min_margin_t, 1.0));
    /* a flag for sweeps: the probability of an excursion is the mean of this column */
    cJSON_AddBoolToObject(pv, "left_pavement", ex->nevents > 0);
    cJSON *a = cJSON_AddArrayToObject(pv, "excursions");
    for (int i = 0; i < ex->nevents; i++) {
      cJSON *o = cJSON_CreateObject();
      cJSON_AddStringToObject(o, "gear", gear_names[ex->events[i].gear]);
      cJSON_AddNumberToObject(o, "t_s", ex->events[i].t);
      cJSON_AddNumberToObject(o, "x_m", ex->events[i].x);
      cJSON_AddNumberToObject(o, "y_m", ex->events[i].y);
      cJSON_AddItemToArray(a, o);
    }
  } else {
    cJSON_AddNullToObject(root, "pavement");
  }
  if (ex->has_obstacles) {
    cJSON *c = cJSON_AddObjectToObject(root, "clearance_min_m");
    for (int k = 0; k < TS_CLEAR_COUNT; k++)
      cJSON_AddNumberToObject(c, ts_clear_names[k], ex->min_clearance[k]);
  } else {
    cJSON_AddNullToObject(root, "clearance_min_m");
  }
  if (ex->has_path) {
    cJSON *p = cJSON_AddObjectToObject(root, "path");
    cJSON *x = cJSON_AddObjectToObject(p, "max_cross_track_m");
    cJSON_AddNumberToObject(x, "nose_gear", ex->max_cross_track_nose);
    cJSON_AddNumberToObject(x, "main_gear", ex->max_cross_track_main);
  } else {
    cJSON_AddNullToObject(root, "path");
  }
}

int tso_summary_warning(const ts_stats *st, char *buf, size_t cap)
{
  if (!ts_stats_exceeded(st) || cap == 0)
    return 0;
  static const char *const gear[] = { "nose gear", "left main gear", "right main gear" };
  size_t n = (size_t)snprintf(buf, cap, "tyres = linear goes past the tyre friction bound (|F| <= mu Fz):");
  const char *sep = " ";
  for (int g = 0; g < TS_GEAR_COUNT && n < cap; g++) {
    if (st->exceed_t[g] < 0.0)
      continue;
    n += (size_t)snprintf(buf + n, cap - n, "%s%s from t = %.2f s (up to %.2f times)", sep, gear[g], st->exceed_t[g],
                          st->peak_use[g]);
    sep = ", ";
  }
  if (n < cap)
    snprintf(buf + n, cap - n, "; tyres = saturating keeps the forces within it");
  return 1;
}

static cJSON *summary_tree(const tso_summary_meta *meta, const ts_model *m, const ts_stats *st)
{
  cJSON *root = cJSON_CreateObject();
  if (!root)
    return NULL;
  cJSON_AddStringToObject(root, "scenario", meta->scenario);
  cJSON_AddStringToObject(root, "description", meta->description ? meta->description : "");
  cJSON *ac = cJSON_AddObjectToObject(root, "aircraft");
  cJSON_AddStringToObject(ac, "type", meta->aircraft_type);
  cJSON_AddStringToObject(ac, "name", meta->aircraft_name);
  cJSON_AddStringToObject(ac, "engine", meta->engine);
  cJSON_AddNumberToObject(root, "duration_s", m->duration);
  cJSON_AddNumberToObject(root, "sample_rate_hz", m->sample_rate);
  cJSON_AddNumberToObject(root, "samples", (double)st->samples);
  cJSON *pk = cJSON_AddObjectToObject(root, "peaks");
  add_peaks(pk, st);
  cJSON_AddNumberToObject(pk, "decel_mps2", st->peak_decel);
  cJSON_AddItemToObject(pk, "friction_use", gear_triplet(st->peak_use, 1.0));

  const ts_state *s = &st->last.s;
  cJSON *fin = cJSON_AddObjectToObject(root, "final");
  cJSON_AddNumberToObject(fin, "t_s", s->t);
  cJSON_AddNumberToObject(fin, "x_m", s->x);
  cJSON_AddNumberToObject(fin, "y_m", s->y);
  cJSON_AddNumberToObject(fin, "psi_deg", s->psi * DEG);
  cJSON_AddNumberToObject(fin, "vx_mps", s->vx);
  cJSON_AddNumberToObject(fin, "vy_mps", s->vy);
  cJSON_AddNumberToObject(fin, "r_degps", s->r * DEG);
  cJSON_AddBoolToObject(fin, "at_rest", st->last.at_rest);
  if (st->t_stop >= 0.0) {
    cJSON_AddNumberToObject(root, "stopped_at_s", st->t_stop);
    cJSON *stop = cJSON_AddObjectToObject(root, "stop");
    cJSON_AddNumberToObject(stop, "t_s", st->t_stop);
    cJSON_AddNumberToObject(stop, "distance_m", st->stop_distance);
  } else {
    cJSON_AddNullToObject(root, "stopped_at_s");
    cJSON_AddNullToObject(root, "stop");
  }
  cJSON_AddItemToObject(root, "events", events_json(st));
  add_excursions(root, &st->pavement);
  cJSON *warn = cJSON_AddArrayToObject(root, "warnings");
  char line[512];
  if (tso_summary_warning(st, line, sizeof line))
    cJSON_AddItemToArray(warn, cJSON_CreateString(line));
  cJSON_AddItemToObject(root, "model", model_json(m));
  return root;
}

char *tso_summary_json(const tso_summary_meta *meta, const ts_model *m, const ts_stats *st)
{
  cJSON *root = summary_tree(meta, m, st);
  if (!root)
    return NULL;
  char *txt = cJSON_Print(root);
  cJSON_Delete(root);
  if (!txt)
    return NULL;
  size_t n = strlen(txt);
  char *out = ts_malloc(n + 2);
  if (out) {
    memcpy(out, txt, n);
    out[n] = '\n';
    out[n + 1] = '\0';
  }
  cJSON_free(txt);
  return out;
}

/* the members of an object, comma-separated, into buf */
static void members(const cJSON *o, char *buf, size_t cap)
{
  size_t n = 0;
  buf[0] = '\0';
  for (const cJSON *it = o->child; it && n + 1 < cap; it = it->next) {
    const int w = snprintf(buf + n, cap - n, "%s%s", n ? ", " : "", it->string);
    if (w < 0 || (size_t)w >= cap - n) {
      if (cap > 4)
        snprintf(buf + cap - 4, 4, "...");
      return;
    }
    n += (size_t)w;
  }
}

int tso_summary_check_path(const char *path, char *why, size_t cap)
{
  /* a run that has every optional part: it stops, rotates, has an [airport] with obstacles and a
   * [pilot] path, a friction override (the values are placeholders; only the keys matter) */
  ts_model *m = ts_calloc(1, sizeof *m);
  ts_stats *st = ts_calloc(1, sizeof *st);
  cJSON *root = NULL;
  if (m && st) {
    m->ctl.rotate_speed = 1;
    m->env.friction = 0.5;
    st->t_stop = 1;
    st->pavement.has_pavement = st->pavement.has_obstacles = st->pavement.has_path = 1;
    const tso_summary_meta meta = { "", "", "", "", "" };
    root = summary_tree(&meta, m, st);
  }
  ts_free(m);
  ts_free(st);
  if (!root) {
    snprintf(why, cap, "out of memory");
    return -1;
  }
  char part[128], have[1024], at[256] = "";
  const cJSON *j = root;
  int rc = 0;
  for (const char *p = path; rc == 0 && *p;) {
    const size_t len = strcspn(p, ".");
    snprintf(part, sizeof part, "%.*s", (int)len, p);
    const cJSON *next = cJSON_IsObject(j) ? cJSON_GetObjectItemCaseSensitive(j, part) : NULL;
    if (!next) {
      if (cJSON_IsObject(j)) {
        members(j, have, sizeof have);
        if (at[0])
          snprintf(why, cap, "summary.json has no %s.%s; %s has %s", at, part, at, have);
        else
          snprintf(why, cap, "summary.json has no %s; its top level has %s", part, have);
      } else {
        snprintf(why, cap, "%s is a %s, it has no members", at, cJSON_IsArray(j) ? "list" : "value");
      }
      rc = -1;
      break;
    }
    j = next;
    snprintf(at + strlen(at), sizeof at - strlen(at), "%s%s", at[0] ? "." : "", part);
    p += len + (p[len] == '.');
  }
  if (rc == 0 && cJSON_IsObject(j)) {
    members(j, have, sizeof have);
    snprintf(why, cap, "%s is a group of values; give one of its members: %s", path, have);
    rc = -2;
  } else if (rc == 0 && cJSON_IsArray(j)) {
    snprintf(why, cap, "%s is a list; a metric is a number, a flag or a text", path);
    rc = -2;
  }
  cJSON_Delete(root);
  return rc;
}
