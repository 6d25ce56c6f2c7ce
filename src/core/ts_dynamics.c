#include "ts_dynamics.h"

#include <math.h>

#include "ts_gear.h"
#include "ts_thrust.h"
#include "ts_tyre.h"

void ts_dynamics_forces(const ts_model *m, const ts_state *s, ts_forces *f)
{
  const ts_aircraft *ac = &m->ac;
  f->delta = ts_schedule_eval(&m->ctl.steering, s->t);
  f->aero = ts_aero_eval(m, s->vx, s->vy);

  const double v = hypot(s->vx, s->vy);
  f->thrust_left = ts_thrust_engine(m, ts_schedule_eval(&m->ctl.throttle_left, s->t), v);
  f->thrust_right = ts_thrust_engine(m, ts_schedule_eval(&m->ctl.throttle_right, s->t), v);

  ts_gear_loads(m, f->aero.lift, f->fz);

  double bx[TS_GEAR_COUNT], by[TS_GEAR_COUNT]; /* gear forces in body axes */
  for (int g = 0; g < TS_GEAR_COUNT; g++) {
    const ts_gear_id id = (ts_gear_id)g;
    const int nose = id == TS_GEAR_NOSE;
    double u, vl, uw;
    ts_gear_velocity(m, id, s, &u, &vl);
    const double wheel = ts_gear_wheel_angle(id, f->delta);
    f->alpha[g] = ts_gear_slip(wheel, u, vl, m->solver.slip_speed_min, &uw);
    f->fx[g] = ts_tyre_rolling(m->env.rolling_resistance, f->fz[g], uw, m->solver.roll_speed_eps);
    f->fy[g] = ts_tyre_lateral(ac->tyre_law, nose ? &ac->nose_fit : &ac->main_fit,
                               nose ? ac->nose_tyres : ac->main_tyres, f->fz[g], f->alpha[g]);
    const double c = cos(wheel), sn = sin(wheel);
    bx[g] = f->fx[g] * c - f->fy[g] * sn;
    by[g] = f->fx[g] * sn + f->fy[g] * c;
  }

  f->sum_fx = f->thrust_left + f->thrust_right + f->aero.fx
            + bx[TS_GEAR_NOSE] + (bx[TS_GEAR_LEFT] + bx[TS_GEAR_RIGHT]);
  f->sum_fy = f->aero.fy + by[TS_GEAR_NOSE] + (by[TS_GEAR_LEFT] + by[TS_GEAR_RIGHT]);
  /* Mz = sum(x_i Fy_i - y_i Fx_i); engines at y = -lyE (left) and +lyE (right) */
  f->sum_mz = m->lxn * by[TS_GEAR_NOSE]
            - m->lxm * (by[TS_GEAR_LEFT] + by[TS_GEAR_RIGHT])
            + m->lym * (bx[TS_GEAR_LEFT] - bx[TS_GEAR_RIGHT])
            + m->lye * (f->thrust_left - f->thrust_right);
}

ts_state_rate ts_dynamics_rate(const ts_model *m, const ts_state *s, const ts_forces *f)
{
  const double c = cos(s->psi), sn = sin(s->psi);
  ts_state_rate d;
  d.x = s->vx * c - s->vy * sn;
  d.y = s->vx * sn + s->vy * c;
  d.psi = s->r;
  d.vx = f->sum_fx / m->mass + s->vy * s->r;
  d.vy = f->sum_fy / m->mass - s->vx * s->r;
  d.r = f->sum_mz / m->izz;
  return d;
}
