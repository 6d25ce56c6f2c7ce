#include "ts_turning.h"

#include <math.h>

ts_turn_radii ts_turning_radii(const ts_turn_geometry *g, double delta)
{
  ts_turn_radii r;
  const double l = g->wheelbase;
  r.rc = l / tan(delta);
  r.inner_main = r.rc - g->main_outer;
  r.outer_main = r.rc + g->main_outer;
  r.nose_gear = l / sin(delta);
  r.wingtip = hypot(g->wingtip_x, r.rc + g->wingtip_y);
  r.nose = hypot(g->nose_x, r.rc);
  r.tail = hypot(g->tail_x, r.rc + g->tail_y);
  r.w180 = r.outer_main + r.nose_gear + g->nose_outer;
  return r;
}

double ts_circle_radius(const double p[6])
{
  const double ax = p[0], ay = p[1], bx = p[2], by = p[3], cx = p[4], cy = p[5];
  const double d = 2.0 * (ax * (by - cy) + bx * (cy - ay) + cx * (ay - by));
  if (fabs(d) < 1e-12)
    return 0.0;
  const double a2 = ax * ax + ay * ay, b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
  const double ux = (a2 * (by - cy) + b2 * (cy - ay) + c2 * (ay - by)) / d;
  const double uy = (a2 * (cx - bx) + b2 * (ax - cx) + c2 * (bx - ax)) / d;
  return hypot(ax - ux, ay - uy);
}
