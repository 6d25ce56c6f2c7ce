#include "ts_aero.h"

#include <math.h>

#define TS_RHO0 1.225 /* [kg/m^3] ISA sea-level density, for the equivalent airspeed */

static ts_aero_forces eval_c(const ts_model *m, double ua, double va, double cl, double cd)
{
  const double v = hypot(ua, va);
  const double half_rho_s = 0.5 * m->rho * m->ac.wing_area;
  ts_aero_forces a;
  a.drag = half_rho_s * cd * v * v;
  a.lift = half_rho_s * cl * v * v;
  /* -D * (ua, va)/|v| written without the division, so it is smooth through v = 0 */
  a.fx = -half_rho_s * cd * v * ua;
  a.fy = -half_rho_s * cd * v * va;
  a.side = a.mz = a.rudder = 0.0;
  return a;
}

ts_aero_forces ts_aero_eval(const ts_model *m, double ua, double va) { return eval_c(m, ua, va, m->cl, m->cd); }

void ts_aero_coefficients(const ts_model *m, double alpha, double *cl, double *cd)
{
  *cl = m->cl;
  *cd = m->cd;
  if (alpha == 0.0)
    return;
  *cl = m->cl + m->ac.cl_alpha * alpha;
  *cd = m->cd + m->ac.cd_induced * (*cl * *cl - m->cl * m->cl);
}

double ts_aero_rudder_limit(const ts_model *m, double eas)
{
  const double v0 = m->ac.rudder_full_speed;
  if (eas <= v0 || eas <= 0.0)
    return m->ac.rudder_max;
  return m->ac.rudder_max * (v0 / eas) * (v0 / eas);
}

ts_aero_forces ts_aero_full(const ts_model *m, const ts_air *air, double r, double rudder_cmd)
{
  return ts_aero_pitched(m, air, r, rudder_cmd, 0.0);
}

ts_aero_forces ts_aero_pitched(const ts_model *m, const ts_air *air, double r, double rudder_cmd, double alpha)
{
  double cl, cd;
  ts_aero_coefficients(m, alpha, &cl, &cd);
  ts_aero_forces a = eval_c(m, air->ua, air->va, cl, cd);
  if (!m->lateral_aero)
    return a;
  const ts_aircraft *ac = &m->ac;
  const double v = air->speed;
  const double lim = ts_aero_rudder_limit(m, v * sqrt(m->rho / TS_RHO0));
  a.rudder = rudder_cmd > lim ? lim : rudder_cmd < -lim ? -lim : rudder_cmd;
  const double half_rho_s = 0.5 * m->rho * ac->wing_area;
  /* q sin(beta) = 0.5 rho V_a va and q r b / (2 V_a) = 0.25 rho V_a r b: smooth through V_a = 0;
   * the yaw-rate terms fade linearly below 5 m/s (physics-notes-2 4.2) */
  const double fade = v < 5.0 ? v / 5.0 : 1.0;
  const double q = half_rho_s * v * v;
  const double qsb = half_rho_s * v * air->va;
  const double qr = 0.5 * half_rho_s * v * r * ac->span * fade;
  a.side = ac->cy_beta * qsb + ac->cy_rudder * q * a.rudder + ac->cy_r * qr;
  a.mz = ac->span * (ac->cn_beta * qsb + ac->cn_rudder * q * a.rudder + ac->cn_r * qr);
  a.fy += a.side;
  return a;
}
