#include "ts_brake.h"

double ts_brake_force_max(const ts_aircraft *ac)
{
  return ac->main_rolling_radius > 0.0 ? ac->main_tyres * ac->brake_torque_max / ac->main_rolling_radius : 0.0;
}

double ts_brake_pedal(const ts_aircraft *ac, double p)
{
  const double db = ac->brake_deadband;
  double f = db < 1.0 ? (p - db) / (1.0 - db) : 0.0;
  f = f < 0.0 ? 0.0 : f > 1.0 ? 1.0 : f;
  return f * ts_brake_force_max(ac);
}

int ts_brake_autobrake(const ts_model *m, double t, double *decel, double *pressure)
{
  *decel = *pressure = 0.0;
  const ts_autobrake_mode mode = m->ctl.autobrake;
  if (mode <= TS_AUTOBRAKE_OFF || mode >= TS_AUTOBRAKE_COUNT || t < m->ctl.autobrake_from)
    return 0;
  const ts_autobrake_law *law = &m->ac.autobrake[mode];
  const double tau = t - m->ctl.autobrake_from - law->delay;
  double w = tau <= 0.0 ? 0.0 : law->ramp > 0.0 && tau < law->ramp ? tau / law->ramp : 1.0;
  if (mode == TS_AUTOBRAKE_MAX || law->decel <= 0.0)
    *pressure = w;
  else
    *decel = w * law->decel;
  return 1;
}

double ts_brake_next_break(const ts_model *m, double t, double t_end)
{
  const ts_autobrake_mode mode = m->ctl.autobrake;
  if (mode <= TS_AUTOBRAKE_OFF || mode >= TS_AUTOBRAKE_COUNT)
    return t_end;
  const ts_autobrake_law *law = &m->ac.autobrake[mode];
  const double at[3] = { m->ctl.autobrake_from, m->ctl.autobrake_from + law->delay,
                         m->ctl.autobrake_from + law->delay + law->ramp };
  for (int i = 0; i < 3; i++)
    if (at[i] > t)
      return at[i] < t_end ? at[i] : t_end;
  return t_end;
}

void ts_brake_demand_at_rest(const ts_model *m, double t, double *left, double *right)
{
  const ts_aircraft *ac = &m->ac;
  *left = ts_brake_pedal(ac, ts_schedule_eval(&m->ctl.brake_left, t));
  *right = ts_brake_pedal(ac, ts_schedule_eval(&m->ctl.brake_right, t));
  double decel, pressure;
  if (ts_brake_autobrake(m, t, &decel, &pressure)) {
    double a = pressure * ts_brake_force_max(ac) + 0.5 * m->mass * decel;
    if (a > ts_brake_force_max(ac))
      a = ts_brake_force_max(ac);
    *left = *left > a ? *left : a;
    *right = *right > a ? *right : a;
  }
}
