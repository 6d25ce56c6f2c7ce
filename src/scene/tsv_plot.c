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
  for (int i = 0; i < p->nb; i++)
    for (int k = 0; k < p->b[i].n; k++) {
      *lo = fmin(*lo, which ? p->b[i].lo[k] : p->b[i].x[k]);
      *hi = fmax(*hi, which ? p->b[i].hi[k] : p->b[i].x[k]);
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
  char title[TSV_TEXT_BYTES];
  tsv_text_add(sc, TSV_SCREEN, 0.5 * w, h - 1.6 * fs, 1.3 * fs, TSV_CENTER, INK, "%s",
               tsv_text_fit(title, sizeof title, p->title, (size_t)((w - 2 * fs) / tsv_text_width(1, 1.3 * fs))));
  /* the bands, then the lines, clipped to the plot area by construction (the axes hold all the data) */
  for (int i = 0; i < p->nb; i++) {
    const tsv_band *b = &p->b[i];
    for (int k = 0; k + 1 < b->n; k++) {
      const double qx[4] = { X0 + (b->x[k] - x0) * sx, X0 + (b->x[k + 1] - x0) * sx, X0 + (b->x[k + 1] - x0) * sx,
                             X0 + (b->x[k] - x0) * sx };
      const double qy[4] = { Y0 + (b->lo[k] - y0) * sy, Y0 + (b->lo[k + 1] - y0) * sy, Y0 + (b->hi[k + 1] - y0) * sy,
                             Y0 + (b->hi[k] - y0) * sy };
      tsv_convex(&sc->screen, qx, qy, 4, b->color);
    }
  }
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
    if (p->markers)
      for (int j = 0; j < s->n && j < 2048; j++)
        tsv_disc(&sc->screen, X0 + (s->x[j] - x0) * sx, Y0 + (s->y[j] - y0) * sy, 3.5, s->color);
  }
  /* legend, top right inside the plot */
  size_t wmax = 0;
  for (int i = 0; i < p->ns; i++)
    if (p->s[i].label && ts_utf8_chars(p->s[i].label) > wmax)
      wmax = ts_utf8_chars(p->s[i].label);
  int nbl = 0;
  for (int i = 0; i < p->nb; i++)
    if (p->b[i].label) {
      nbl++;
      if (ts_utf8_chars(p->b[i].label) > wmax)
        wmax = ts_utf8_chars(p->b[i].label);
    }
  if (wmax > 0) {
    const double lw = tsv_text_width(wmax, fs) + 3.5 * fs, lh = 1.35 * fs;
    const double lhh = (p->ns + nbl) * lh + 0.6 * fs;
    /* the corner that covers the fewest points of the data: top right, top left, bottom right, bottom left */
    int best = 0, fewest = -1;
    for (int corner = 0; corner < 4; corner++) {
      const double cx1 = corner & 1 ? X0 + 0.6 * fs + lw : X1 - 0.6 * fs, cy1 = corner & 2 ? Y0 + 0.6 * fs + lhh : Y1 - 0.6 * fs;
      int count = 0;
      for (int i = 0; i < p->ns; i++)
        for (int k = 0; k < p->s[i].n; k++) {
          const double X = X0 + (p->s[i].x[k] - x0) * sx, Y = Y0 + (p->s[i].y[k] - y0) * sy;
          count += X >= cx1 - lw && X <= cx1 && Y >= cy1 - lhh && Y <= cy1;
        }
      for (int i = 0; i < p->nb; i++)
        for (int k = 0; k < p->b[i].n; k++) {
          const double X = X0 + (p->b[i].x[k] - x0) * sx;
          const double Ylo = Y0 + (p->b[i].lo[k] - y0) * sy, Yhi = Y0 + (p->b[i].hi[k] - y0) * sy;
          count += X >= cx1 - lw && X <= cx1 && Yhi >= cy1 - lhh && Ylo <= cy1;
        }
      if (fewest < 0 || count < fewest) {
        fewest = count;
        best = corner;
      }
    }
    const double lx1 = best & 1 ? X0 + 0.6 * fs + lw : X1 - 0.6 * fs, ly1 = best & 2 ? Y0 + 0.6 * fs + lhh : Y1 - 0.6 * fs;
    const double lx0 = lx1 - lw, ly0 = ly1 - lhh;
    tsv_rect(&sc->screen, lx0, ly0, lx1, ly1, 0xffffffe8u);
    const double lbx[5] = { lx0, lx1, lx1, lx0, lx0 }, lby[5] = { ly0, ly0, ly1, ly1, ly0 };
    tsv_polyline(&sc->screen, lbx, lby, 5, 1.0, GRID);
    for (int i = 0; i < p->ns; i++) {
      const double y = ly1 - 0.3 * fs - (i + 0.5) * lh;
      tsv_stroke(&sc->screen, lx0 + 0.5 * fs, y, lx0 + 2.3 * fs, y, 2.5, p->s[i].color);
      tsv_text_add(sc, TSV_SCREEN, lx0 + 2.8 * fs, y - 0.35 * fs, fs, TSV_LEFT, INK, "%s", p->s[i].label ? p->s[i].label : "");
    }
    for (int i = 0, row = p->ns; i < p->nb; i++) {
      if (!p->b[i].label)
        continue;
      const double y = ly1 - 0.3 * fs - (row++ + 0.5) * lh;
      tsv_rect(&sc->screen, lx0 + 0.5 * fs, y - 0.4 * fs, lx0 + 2.3 * fs, y + 0.4 * fs, p->b[i].color);
      tsv_text_add(sc, TSV_SCREEN, lx0 + 2.8 * fs, y - 0.35 * fs, fs, TSV_LEFT, INK, "%s", p->b[i].label);
    }
  }
}
