#include "ts_loads.h"

void ts_loads_transfer(const ts_model *m, double lift, double thrust, double gx, double gy, double fz[TS_GEAR_COUNT])
{
  double w = m->mass * m->env.gravity - lift;
  if (w < 0.0)
    w = 0.0;
  const double l = m->lxn + m->lxm;
  const double h = m->ac.cg_height;
  double nose = (w * m->lxm - h * gx - (h - m->ac.thrust_height) * thrust) / l;
  if (nose < 0.0)
    nose = 0.0;
  else if (nose > w)
    nose = w;
  const double mains = w - nose;
  const double half = 0.5 * h * gy / m->lym;   /* + loads the left gear: the outer one in a right turn */
  double left = 0.5 * mains + half;
  if (left < 0.0)
    left = 0.0;
  else if (left > mains)
    left = mains;
  fz[TS_GEAR_NOSE] = nose;
  fz[TS_GEAR_LEFT] = left;
  fz[TS_GEAR_RIGHT] = mains - left;
}
