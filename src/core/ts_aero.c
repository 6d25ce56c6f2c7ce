#include "ts_aero.h"

#include <math.h>

ts_aero_forces ts_aero_eval(const ts_model *m, double vx, double vy)
{
  const double v = hypot(vx, vy);
  const double half_rho_s = 0.5 * m->rho * m->ac.wing_area;
  ts_aero_forces a;
  a.drag = half_rho_s * m->cd * v * v;
  a.lift = half_rho_s * m->cl * v * v;
  /* -D * (vx, vy)/|v| written without the division, so it is smooth through v = 0 */
  a.fx = -half_rho_s * m->cd * v * vx;
  a.fy = -half_rho_s * m->cd * v * vy;
  return a;
}
