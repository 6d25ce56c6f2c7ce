#include "ts_atmosphere.h"

#include <math.h>

#include "ts_model.h"

ts_atmosphere ts_atmosphere_at(double h, double dT)
{
  const double t_std = TS_ISA_T0 - TS_ISA_LAPSE * h;
  const double expo = TS_G0 / (TS_ISA_LAPSE * TS_ISA_R);
  ts_atmosphere a;
  a.temperature = t_std + dT;
  a.pressure = TS_ISA_P0 * pow(t_std / TS_ISA_T0, expo);
  a.density = a.pressure / (TS_ISA_R * a.temperature);
  a.sound_speed = sqrt(TS_ISA_GAMMA * TS_ISA_R * a.temperature);
  return a;
}
