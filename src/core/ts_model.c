#include "ts_model.h"

#include <string.h>

#include "ts_atmosphere.h"
#include "ts_gear.h"
#include "ts_tyre.h"

void ts_model_defaults(ts_model *m)
{
  memset(m, 0, sizeof *m);
  m->tyres = TS_TYRE_SATURATING;
  m->load_transfer = 1;
  m->env.rolling_resistance = 0.02;
  m->env.runway = TS_RWY_DRY;
  m->env.gravity = TS_G0;
  m->solver.rel_tol = 1e-9;
  m->solver.abs_tol = 1e-9;
  m->solver.slip_speed_min = 1.0;
  m->solver.roll_speed_eps = 0.05;
  m->solver.rest_speed = 0.05;
  m->sample_rate = 50.0;
  ts_schedule_constant(&m->ctl.steering, 0.0);
  ts_schedule_constant(&m->ctl.throttle_left, 0.0);
  ts_schedule_constant(&m->ctl.throttle_right, 0.0);
  ts_schedule_constant(&m->ctl.brake_left, 0.0);
  ts_schedule_constant(&m->ctl.brake_right, 0.0);
  ts_schedule_constant(&m->ctl.reverse, 0.0);
  m->ctl.autobrake = TS_AUTOBRAKE_OFF;
  ts_schedule_constant(&m->env.gust, 0.0);
  ts_schedule_constant(&m->ctl.rudder, 0.0);
  ts_schedule_constant(&m->ctl.tiller, 0.0);
  ts_schedule_constant(&m->ctl.pedals, 0.0);
  m->ctl.engine_failure[0] = m->ctl.engine_failure[1] = -1.0;
}

double ts_model_izz_estimate(const ts_aircraft *ac, double m_kg)
{
  const double rz = 0.25 * (ac->span + ac->length) * ac->gyration_ratio;
  return m_kg * rz * rz;
}

int ts_model_derive(ts_model *m)
{
  m->lxm = m->ac.mlg_aft_lemac - m->cg * m->ac.mac;
  m->lxn = m->ac.wheelbase - m->lxm;
  m->lym = m->ac.half_track;
  m->lye = m->ac.engine_arm;
  m->izz = m->izz_override > 0.0 ? m->izz_override : ts_model_izz_estimate(&m->ac, m->mass);
  ts_atmosphere a = ts_atmosphere_at(m->env.elevation, m->env.isa_deviation);
  m->rho = a.density;
  m->pressure = a.pressure;
  m->temperature = a.temperature;
  m->sound_speed = a.sound_speed;
  m->cl = m->ac.cl[m->flaps];
  m->cd = m->drag_buildup ? m->ac.cd_buildup[m->flaps] : m->ac.cd[m->flaps];
  if (!(m->lxm > 0.0 && m->lxn > 0.0))
    return -1;
  ts_gear_loads(m, 0.0, m->static_load);
  for (int g = 0; g < TS_GEAR_COUNT; g++) {
    const int nose = g == TS_GEAR_NOSE, n = nose ? m->ac.nose_tyres : m->ac.main_tyres;
    m->cornering_stiffness[g] = n > 0 ? n * ts_tyre_stiffness(nose ? &m->ac.nose_fit : &m->ac.main_fit,
                                                              m->static_load[g] / n) : 0.0;
  }
  return 0;
}
