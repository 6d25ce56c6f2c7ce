#include "tsv_plot.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "tsv_camera.h"
#include "ts_utf8.h"

#define INK 0x202428ffu
#define GRID 0xd8dce0ffu
#define AXIS 0x60666cffu

void tsv_plot_axis(double lo, double hi, double *a0, double *a1, double *step)
{
  if (!(hi > lo)) {
    lo -= 1.0;
    hi += 1.0;
  }
  *step = tsv_nice_step((hi - lo) / 6.0);
  *a0 = floor(lo / *step + 1e-9) * *step;
  *a1 = ceil(hi / *step - 1e-9) * *step;
  if (*a1 <= *a0)
    *a1 = *a0 + *step;
}

static void range(const tsv_plot *p, int which, double *lo, double *hi)
{
  *lo = 1e300;
  *hi = -1e300;
  for (int i = 0; i < p->ns; i++)
    for (int k = 0; k < p->s[i].n; k++) {
      const double v = which ? p->s[i].y[k] : p->s[i].x[k];
      *lo = fmin(*lo, v);
      *hi = fmax(*hi, v);
    }
}

static void label_value(char *buf, size_t cap, double v, double step)
{
  const int dec = step >= 1 ? 0 : (int)ceil(-log10(step) - 1e-9);
  snprintf(buf, cap, "%.*f", dec, fabs(v) < 0.5 * step ? 0.0 : v);
}

void tsv_plot_build(tsv_scene *sc, const tsv_plot *p, int w, int h)
{
  tsv_scene_clear_frame(sc);
  sc->cam = (tsv_camera){ 0, 0, 0, 1.0, w, h };
  sc->clear = 0xffffffffu;
  sc->screen.unit_per_px = 1.0;
  const double fs = floor(h / 42.0 + 0.5) < 10 ? 10 : floor(h / 42.0 + 0.5);
  /* plot area: room for tick labels and titles left and below, the title above */
  double X0 = 6.5 * fs, X1 = w - 1.5 * fs, Y0 = 4.2 * fs, Y1 = h - 3.2 * fs;
  double xl, xh, yl, yh, xs, ys, x0, x1, y0, y1;
  range(p, 0, &xl, &xh);
  range(p, 1, &yl, &yh);
  tsv_plot_axis(xl, xh, &x0, &x1, &xs);
  tsv_plot_axis(yl, yh, &y0, &y1, &ys);
  if (p->equal_aspect) { /* widen one axis so that a metre is as long on both */
    const double kx = (x1 - x0) / (X1 - X0), ky = (y1 - y0) / (Y1 - Y0);
    if (kx > ky) {
      const double mid = 0.5 * (y0 + y1), half = 0.5 * kx * (Y1 - Y0);
      tsv_plot_axis(mid - half, mid + half, &y0, &y1, &ys);
    } else {
      const double mid = 0.5 * (x0 + x1), half = 0.5 * ky * (X1 - X0);
      tsv_plot_axis(mid - half, mid + half, &x0, &x1, &xs);
    }
    const double k = fmax((x1 - x0) / (X1 - X0), (y1 - y0) / (Y1 - Y0));
    const double cx = 0.5 * (X0 + X1), cy = 0.5 * (Y0 + Y1);
    X0 = cx - 0.5 * (x1 - x0) / k;
    X1 = cx + 0.5 * (x1 - x0) / k;
    Y0 = cy - 0.5 * (y1 - y0) / k;
    Y1 = cy + 0.5 * (y1 - y0) / k;
  }
  const double sx = (X1 - X0) / (x1 - x0), sy = (Y1 - Y0) / (y1 - y0);
  char buf[32];
  for (double v = x0; v <= x1 + 1e-9 * xs; v += xs) {
    const double X = X0 + (v - x0) * sx;
    tsv_stroke(&sc->screen, X, Y0, X, Y1, 1.0, GRID);
    label_value(buf, sizeof buf, v, xs);
    tsv_text_add(sc, TSV_SCREEN, X, Y0 - 1.3 * fs, fs, TSV_CENTER, INK, "%s", buf);
  }
  for (double v = y0; v <= y1 + 1e-9 * ys; v += ys) {
    const double Y = Y0 + (v - y0) * sy;
    tsv_stroke(&sc->screen, X0, Y, X1, Y, 1.0, GRID);
    label_value(buf, sizeof buf, v, ys);
    tsv_text_add(sc, TSV_SCREEN, X0 - 0.5 * fs, Y - 0.35 * fs, fs, TSV_RIGHT, INK, "%s", buf);
  }
  const double bx[5] = { X0, X1, X1, X0, X0 }, by[5] = { Y0, Y0, Y1, Y1, Y0 };
  tsv_polyline(&sc->screen, bx, by, 5, 1.5, AXIS);
  tsv_text_add(sc, TSV_SCREEN, 0.5 * (X0 + X1), Y0 - 2.8 * fs, 1.1 * fs, TSV_CENTER, INK, "%s", p->xlabel);
  tsv_text *yl_t = tsv_text_add(sc, TSV_SCREEN, 1.2 * fs, 0.5 * (Y0 + Y1), 1.1 * fs, TSV_CENTER, INK, "%s", p->ylabel);
  (void)yl_t; /* screen text is not rotated: the y title reads across, left of the axis */
  if (yl_t) {
    yl_t->x = X0;
    yl_t->y = Y1 + 0.6 * fs;
    yl_t->align = TSV_LEFT;
  }
  tsv_text_add(sc, TSV_SCREEN, 0.5 * w, h - 1.6 * fs, 1.3 * fs, TSV_CENTER, INK, "%s", p->title);
  /* the lines, clipped to the plot area by construction (the axes hold all the data) */
  for (int i = 0; i < p->ns; i++) {
    const tsv_series *s = &p->s[i];
    double px[2048], py[2048];
    const int step = s->n / 2000 + 1;
    int k = 0;
    for (int j = 0; j < s->n && k < 2047; j += step, k++) {
      px[k] = X0 + (s->x[j] - x0) * sx;
      py[k] = Y0 + (s->y[j] - y0) * sy;
    }
    px[k] = X0 + (s->x[s->n - 1] - x0) * sx;
    py[k] = Y0 + (s->y[s->n - 1] - y0) * sy;
    tsv_polyline(&sc->screen, px, py, k + 1, 2.0, s->color);
  }
  /* legend, top right inside the plot */
  size_t wmax = 0;
  for (int i = 0; i < p->ns; i++)
    if (p->s[i].label && ts_utf8_chars(p->s[i].label) > wmax)
      wmax = ts_utf8_chars(p->s[i].label);
  if (wmax > 0) {
    const double lw = tsv_text_width(wmax, fs) + 3.5 * fs, lh = 1.35 * fs;
    const double lx1 = X1 - 0.6 * fs, ly1 = Y1 - 0.6 * fs, lx0 = lx1 - lw, ly0 = ly1 - p->ns * lh - 0.6 * fs;
    tsv_rect(&sc->screen, lx0, ly0, lx1, ly1, 0xffffffe8u);
    const double lbx[5] = { lx0, lx1, lx1, lx0, lx0 }, lby[5] = { ly0, ly0, ly1, ly1, ly0 };
    tsv_polyline(&sc->screen, lbx, lby, 5, 1.0, GRID);
    for (int i = 0; i < p->ns; i++) {
      const double y = ly1 - 0.3 * fs - (i + 0.5) * lh;
      tsv_stroke(&sc->screen, lx0 + 0.5 * fs, y, lx0 + 2.3 * fs, y, 2.5, p->s[i].color);
      tsv_text_add(sc, TSV_SCREEN, lx0 + 2.8 * fs, y - 0.35 * fs, fs, TSV_LEFT, INK, "%s", p->s[i].label ? p->s[i].label : "");
    }
  }
}
