#include "ts_thrust.h"

#include <math.h>

#include "ts_atmosphere.h"

double ts_thrust_lapse_bartel_young(double bpr, double mach, double p_ratio)
{
  const double g0 = 0.0606 * bpr + 0.6337;
  const double dp = p_ratio;
  const double a = -0.4327 * dp * dp + 1.3855 * dp + 0.0472;
  const double z = 0.9106 * dp * dp * dp - 1.7736 * dp * dp + 1.8697 * dp;
  const double x = 0.1377 * dp * dp * dp - 0.4374 * dp * dp + 1.3003 * dp;
  return a - 0.377 * (1.0 + bpr) / sqrt((1.0 + 0.82 * bpr) * g0) * z * mach
           + (0.23 + 0.19 * sqrt(bpr)) * x * mach * mach;
}

double ts_thrust_engine(const ts_model *m, double throttle, double v)
{
  double lapse = 1.0;
  if (m->ac.lapse == TS_LAPSE_BARTEL_YOUNG)
    lapse = ts_thrust_lapse_bartel_young(m->ac.bypass_ratio, v / m->sound_speed,
                                         m->pressure / TS_ISA_P0);
  return throttle * m->ac.max_thrust * lapse;
}

double ts_thrust_reverse(const ts_model *m, double fraction, double v)
{
  const ts_aircraft *ac = &m->ac;
  if (fraction <= 0.0)
    return 0.0;
  const double span = ac->reverse_speed_full - ac->reverse_speed_min;
  double w = span > 0.0 ? (v - ac->reverse_speed_min) / span : (v >= ac->reverse_speed_full ? 1.0 : 0.0);
  w = w < 0.0 ? 0.0 : w > 1.0 ? 1.0 : w;
  return fraction * ac->reverse_fraction * ac->max_thrust * w;
}

int ts_thrust_engine_out(const ts_model *m, int e, double t)
{
  const double tf = m->ctl.engine_failure[e];
  return tf >= 0.0 && t >= tf;
}

double ts_thrust_failed(const ts_model *m, int e, double t, double running, double q)
{
  if (!ts_thrust_engine_out(m, e, t))
    return running;
  const double wm = -m->ac.windmill_cd * q * m->ac.fan_area;
  const double tau = m->ac.spool_down;
  const double k = tau > 0.0 ? exp(-(t - m->ctl.engine_failure[e]) / tau) : 0.0;
  return wm + (running - wm) * k;
}
