#include "ts_gear.h"

#include <math.h>

void ts_gear_loads(const ts_model *m, double lift, double fz[TS_GEAR_COUNT])
{
  double w = m->mass * m->env.gravity - lift;
  if (w < 0.0)
    w = 0.0;
  const double l = m->lxn + m->lxm;
  fz[TS_GEAR_NOSE] = w * m->lxm / l;
  fz[TS_GEAR_LEFT] = 0.5 * w * m->lxn / l;
  fz[TS_GEAR_RIGHT] = fz[TS_GEAR_LEFT];
}

double ts_gear_wheel_angle(ts_gear_id g, double delta) { return g == TS_GEAR_NOSE ? delta : 0.0; }

void ts_gear_velocity(const ts_model *m, ts_gear_id g, const ts_state *s, double *u, double *v)
{
  /* v_contact = v_cg + r x p, p = (px, py): (vx - r py, vy + r px) */
  double px, py;
  switch (g) {
  case TS_GEAR_NOSE: px = m->lxn; py = 0.0; break;
  case TS_GEAR_LEFT: px = -m->lxm; py = -m->lym; break;
  default: px = -m->lxm; py = m->lym; break;
  }
  *u = s->vx - s->r * py;
  *v = s->vy + s->r * px;
}

double ts_gear_slip(double wheel, double u, double v, double speed_min, double *u_wheel)
{
  const double c = cos(wheel), sn = sin(wheel);
  const double uw = u * c + v * sn;   /* rolling speed along the wheel heading */
  const double vw = -u * sn + v * c;  /* sideways speed, + to the wheel's right */
  *u_wheel = uw;
  return atan2(-vw, fmax(fabs(uw), speed_min));
}
