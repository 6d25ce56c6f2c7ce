#include "ts_wind.h"

#include <math.h>

ts_air ts_wind_air(const ts_model *m, const ts_state *s)
{
  ts_air a;
  a.wind = m->env.wind_speed + ts_schedule_eval(&m->env.gust, s->t);
  if (a.wind == 0.0) {
    /* no wind: the air-relative velocity is the ground velocity, bit for bit */
    a.wx = a.wy = a.headwind = a.crosswind = 0.0;
    a.ua = s->vx;
    a.va = s->vy;
  } else {
    const double wn = -a.wind * cos(m->env.wind_from), we = -a.wind * sin(m->env.wind_from);
    const double c = cos(s->psi), sn = sin(s->psi);
    a.wx = wn * c + we * sn;
    a.wy = -wn * sn + we * c;
    a.ua = s->vx - a.wx;
    a.va = s->vy - a.wy;
    a.headwind = a.wind * cos(m->env.wind_from - s->psi);
    a.crosswind = a.wind * sin(m->env.wind_from - s->psi);
  }
  a.speed = hypot(a.ua, a.va);
  a.beta = a.speed > 0.0 ? atan2(a.va, a.ua) : 0.0;
  return a;
}
