#include "ts_steer.h"

#include <math.h>

static double fade(double v, double full, double zero)
{
  if (v <= full)
    return 1.0;
  if (v >= zero)
    return 0.0;
  return (zero - v) / (zero - full);
}

double ts_steer_tiller_authority(const ts_aircraft *ac, double v)
{
  return fade(v, ac->tiller_full_speed, ac->tiller_zero_speed);
}

double ts_steer_pedal_authority(const ts_aircraft *ac, double v)
{
  return fade(v, ac->pedal_full_speed, ac->pedal_zero_speed);
}

double ts_steer_tiller_map(const ts_aircraft *ac, double h)
{
  const ts_schedule *map = &ac->tiller_map;
  if (map->n < 1)
    return h;
  const double a = fabs(h);
  double w;
  if (a <= map->t[0])
    w = map->t[0] > 0.0 ? map->v[0] * a / map->t[0] : map->v[0];
  else
    w = ts_schedule_eval(map, a);
  return h < 0.0 ? -w : w;
}

double ts_steer_tiller_inverse(const ts_aircraft *ac, double w)
{
  const ts_schedule *map = &ac->tiller_map;
  if (map->n < 1)
    return w;
  const double a = fabs(w);
  double h = map->t[map->n - 1];
  if (a <= 0.0)
    h = 0.0;
  else if (a < map->v[0])
    h = map->t[0] * a / map->v[0];           /* the segment from the origin */
  else
    for (int i = 0; i + 1 < map->n; i++)
      if (a < map->v[i + 1] && map->v[i + 1] > map->v[i]) {   /* the first increasing segment past a */
        h = map->t[i] + (map->t[i + 1] - map->t[i]) * (a - map->v[i]) / (map->v[i + 1] - map->v[i]);
        break;
      }
  return w < 0.0 ? -h : h;
}

double ts_steer_command(const ts_model *m, double t, double v)
{
  const ts_aircraft *ac = &m->ac;
  double cmd = m->ctl.steer_tiller ? ts_steer_tiller_authority(ac, v) * ts_steer_tiller_map(ac, ts_schedule_eval(&m->ctl.tiller, t))
                                   : ts_schedule_eval(&m->ctl.steering, t);
  cmd += ts_steer_pedal_authority(ac, v) * ac->pedal_steer_max * ts_schedule_eval(&m->ctl.pedals, t);
  return cmd > ac->steer_max ? ac->steer_max : cmd < -ac->steer_max ? -ac->steer_max : cmd;
}

double ts_steer_slew(const ts_model *m, double cmd, double delta)
{
  const double rate = m->ac.steer_rate;
  const double d = m->ac.steer_tau > 0.0 ? (cmd - delta) / m->ac.steer_tau : (cmd - delta) * 1e3;
  return d > rate ? rate : d < -rate ? -rate : d;
}

double ts_steer_angle(const ts_model *m, double t, double slewed)
{
  return m->ctl.steer_law ? slewed : ts_schedule_eval(&m->ctl.steering, t);
}
