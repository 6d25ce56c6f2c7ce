#include "tso_summary.h"

#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "ts_gear.h"
#include "ts_tyre.h"

#define DEG (180.0 / TS_PI)

static cJSON *gear_triplet(const double v[TS_GEAR_COUNT], double scale)
{
  cJSON *o = cJSON_CreateObject();
  cJSON_AddNumberToObject(o, "nose", v[TS_GEAR_NOSE] * scale);
  cJSON_AddNumberToObject(o, "left", v[TS_GEAR_LEFT] * scale);
  cJSON_AddNumberToObject(o, "right", v[TS_GEAR_RIGHT] * scale);
  return o;
}

static cJSON *model_json(const tsc_scenario *sc)
{
  const ts_model *m = &sc->model;
  const ts_aircraft *ac = &m->ac;
  double fz[TS_GEAR_COUNT], c[TS_GEAR_COUNT];
  ts_gear_loads(m, 0.0, fz);
  c[TS_GEAR_NOSE] = ac->nose_tyres * ts_tyre_stiffness(&ac->nose_fit, fz[TS_GEAR_NOSE] / ac->nose_tyres);
  c[TS_GEAR_LEFT] = ac->main_tyres * ts_tyre_stiffness(&ac->main_fit, fz[TS_GEAR_LEFT] / ac->main_tyres);
  c[TS_GEAR_RIGHT] = c[TS_GEAR_LEFT];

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
  cJSON_AddItemToObject(o, "static_load_N", gear_triplet(fz, 1.0));
  cJSON_AddStringToObject(o, "tyre_law", m->tyres == TS_TYRE_SATURATING ? "saturating" : "linear");
  cJSON_AddBoolToObject(o, "load_transfer", m->load_transfer);
  cJSON_AddItemToObject(o, "cornering_stiffness_Nprad", gear_triplet(c, 1.0));
  cJSON_AddNumberToObject(o, "max_thrust_per_engine_N", ac->max_thrust);
  cJSON_AddStringToObject(o, "thrust_lapse", ac->lapse == TS_LAPSE_BARTEL_YOUNG ? "bartel_young" : "none");
  cJSON_AddNumberToObject(o, "cl", m->cl);
  cJSON_AddNumberToObject(o, "cd", m->cd);
  cJSON_AddNumberToObject(o, "rolling_resistance", m->env.rolling_resistance);
  cJSON_AddNumberToObject(o, "air_density_kgpm3", m->rho);
  cJSON_AddNumberToObject(o, "air_temperature_K", m->temperature);
  cJSON_AddNumberToObject(o, "air_pressure_Pa", m->pressure);
  return o;
}

char *tso_summary_json(const tsc_scenario *sc, const ts_stats *st)
{
  const ts_model *m = &sc->model;
  cJSON *root = cJSON_CreateObject();
  if (!root)
    return NULL;
  cJSON_AddStringToObject(root, "scenario", sc->name);
  cJSON_AddStringToObject(root, "description", sc->description);
  cJSON *ac = cJSON_AddObjectToObject(root, "aircraft");
  cJSON_AddStringToObject(ac, "type", sc->aircraft_type);
  cJSON_AddStringToObject(ac, "name", sc->aircraft.name);
  cJSON_AddStringToObject(ac, "engine", sc->aircraft.engine);
  cJSON_AddNumberToObject(root, "duration_s", m->duration);
  cJSON_AddNumberToObject(root, "sample_rate_hz", m->sample_rate);
  cJSON_AddNumberToObject(root, "samples", (double)st->samples);

  cJSON *pk = cJSON_AddObjectToObject(root, "peaks");
  cJSON_AddNumberToObject(pk, "abs_yaw_rate_degps", st->peak_r * DEG);
  cJSON_AddNumberToObject(pk, "abs_vy_mps", st->peak_vy);
  cJSON_AddNumberToObject(pk, "abs_psi_deg", st->peak_psi * DEG);
  cJSON_AddItemToObject(pk, "abs_slip_deg", gear_triplet(st->peak_alpha, DEG));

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
  if (st->t_stop >= 0.0)
    cJSON_AddNumberToObject(root, "stopped_at_s", st->t_stop);
  else
    cJSON_AddNullToObject(root, "stopped_at_s");
  cJSON_AddItemToObject(root, "model", model_json(sc));

  char *txt = cJSON_Print(root);
  cJSON_Delete(root);
  if (!txt)
    return NULL;
  size_t n = strlen(txt);
  char *out = malloc(n + 2);
  if (out) {
    memcpy(out, txt, n);
    out[n] = '\n';
    out[n + 1] = '\0';
  }
  cJSON_free(txt);
  return out;
}
