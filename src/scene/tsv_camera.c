#include "tsv_camera.h"

#include <math.h>

void tsv_camera_to_px(const tsv_camera *c, double north, double east, double *px, double *py)
{
  const double dn = north - c->cx, de = east - c->cy;
  const double cs = cos(c->up), sn = sin(c->up);
  const double fwd = dn * cs + de * sn;    /* along the up bearing */
  const double right = -dn * sn + de * cs; /* to its right */
  *px = 0.5 * c->w + right / c->mpp;
  *py = 0.5 * c->h + fwd / c->mpp;
}

void tsv_camera_matrix(const tsv_camera *c, float m[9])
{
  const double cs = cos(c->up), sn = sin(c->up);
  const double kx = 2.0 / (c->mpp * c->w), ky = 2.0 / (c->mpp * c->h);
  /* right = cs*e - sn*n + (sn*cx - cs*cy);  fwd = sn*e + cs*n - (sn*cy + cs*cx) */
  m[0] = (float)(kx * cs);  m[1] = (float)(ky * sn);  m[2] = 0.0f;
  m[3] = (float)(-kx * sn); m[4] = (float)(ky * cs);  m[5] = 0.0f;
  m[6] = (float)(kx * (sn * c->cx - cs * c->cy));
  m[7] = (float)(-ky * (sn * c->cy + cs * c->cx));
  m[8] = 1.0f;
}

double tsv_nice_step(double v)
{
  const double e = pow(10.0, floor(log10(v)));
  const double f = v / e;
  const double s = f <= 1.0 ? 1.0 : f <= 2.0 ? 2.0 : f <= 5.0 ? 5.0 : 10.0;
  return s * e;
}

double tsv_nice_floor(double v)
{
  const double e = pow(10.0, floor(log10(v)));
  const double r = v / e;
  return (r >= 5.0 ? 5.0 : r >= 2.0 ? 2.0 : 1.0) * e;
}
