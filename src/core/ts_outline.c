#include "ts_outline.h"

void ts_outline_extent(const ts_outline *o, double *length, double *span)
{
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  int first = 1;
  for (int p = 0; p < o->nparts; p++)
    for (int i = 0; i < o->part[p].n; i++) {
      const double x = o->part[p].x[i], y = o->part[p].y[i];
      if (first || x < x0) x0 = x;
      if (first || x > x1) x1 = x;
      if (first || y < y0) y0 = y;
      if (first || y > y1) y1 = y;
      first = 0;
    }
  *length = x1 - x0;
  *span = y1 - y0;
}
