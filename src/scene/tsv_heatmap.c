#include "tsv_heatmap.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "tsv_plot.h"

#define INK 0x202428ffu
#define AXIS 0x60666cffu
#define EMPTY 0xe4e6e8ffu

tsv_rgba tsv_viridis(double t)
{
  /* viridis (matplotlib, van der Walt and Smith) at nine stops, linear between them */
  static const unsigned char stop[9][3] = { { 68, 1, 84 },    { 71, 44, 122 },  { 59, 81, 139 },
                                            { 44, 113, 142 }, { 33, 144, 141 }, { 39, 173, 129 },
                                            { 92, 200, 99 },  { 170, 220, 50 }, { 253, 231, 37 } };
  if (!(t > 0))
    t = 0;
  if (t > 1)
    t = 1;
  const double f = t * 8;
  const int i = f >= 8 ? 7 : (int)f;
  const double u = f - i;
  unsigned c[3];
  for (int k = 0; k < 3; k++)
    c[k] = (unsigned)lround(stop[i][k] + u * (stop[i + 1][k] - stop[i][k]));
  return (tsv_rgba)(c[0] << 24 | c[1] << 16 | c[2] << 8 | 0xffu);
}


static void value_text(char *buf, size_t cap, double v, double step)
{
  const int dec = step >= 1 ? 0 : (int)ceil(-log10(step) - 1e-9);
  snprintf(buf, cap, "%.*f", dec, fabs(v) < 0.5 * step ? 0.0 : v);
}

/* a cell's text, dark on light cells and light on dark ones */
static tsv_rgba text_on(tsv_rgba bg)
{
  const double lum = 0.2126 * (bg >> 24 & 255) + 0.7152 * (bg >> 16 & 255) + 0.0722 * (bg >> 8 & 255);
  return lum > 140 ? INK : 0xffffffffu;
}

void tsv_heatmap_build(tsv_scene *sc, const tsv_heatmap *m, int w, int h)
{
  tsv_scene_clear_frame(sc);
  sc->cam = (tsv_camera){ 0, 0, 0, 1.0, w, h };
  sc->clear = 0xffffffffu;
  sc->screen.unit_per_px = 1.0;
  const double fs = floor(h / 42.0 + 0.5) < 10 ? 10 : floor(h / 42.0 + 0.5);
  /* plot area: tick labels and titles left and below, the title above, the colour bar right */
  double ylw = 0; /* the widest y tick label sets the left margin */
  char buf[64];
  for (int j = 0; j < m->ny && j < 512; j++) {
    if (m->ynames)
      snprintf(buf, sizeof buf, "%s", m->ynames[j]);
    else
      snprintf(buf, sizeof buf, "%.6g", m->y[j]);
    ylw = fmax(ylw, tsv_text_width_of(buf, fs));
  }
  const double X0 = fmax(6.5 * fs, ylw + 1.5 * fs), X1 = w - 9.0 * fs, Y0 = 4.2 * fs, Y1 = h - 3.2 * fs;
  if (m->nx < 1 || m->ny < 1 || m->nx > 512 || m->ny > 512 || X1 <= X0 || Y1 <= Y0)
    return;
  double zl = m->zmin, zh = m->zmax;
  if (!(zh > zl)) {
    zl = INFINITY;
    zh = -INFINITY;
    for (int k = 0; k < m->nx * m->ny; k++)
      if (!isnan(m->z[k])) {
        zl = fmin(zl, m->z[k]);
        zh = fmax(zh, m->z[k]);
      }
    if (!(zh >= zl))
      zl = 0, zh = 1;
  }
  double z0, z1, zs;
  tsv_plot_axis(zl, zh, &z0, &z1, &zs);
  /* one cell per grid value, all the same size: a sweep's grid is a table, whatever its spacing */
  const double cw = (X1 - X0) / m->nx, ch = (Y1 - Y0) / m->ny;
  const char *fmt = m->zformat ? m->zformat : "%.3g";
  for (int j = 0; j < m->ny; j++)
    for (int i = 0; i < m->nx; i++) {
      const double cx0 = X0 + i * cw, cx1 = X0 + (i + 1) * cw, cy0 = Y0 + j * ch, cy1 = Y0 + (j + 1) * ch;
      const double z = m->z[j * m->nx + i];
      if (isnan(z)) { /* no value: grey with a diagonal, never a colour of the scale */
        tsv_rect(&sc->screen, cx0, cy0, cx1, cy1, EMPTY);
        tsv_stroke(&sc->screen, cx0, cy0, cx1, cy1, 1.0, 0xb0b4b8ffu);
        continue;
      }
      const tsv_rgba c = tsv_viridis((z - z0) / (z1 - z0));
      tsv_rect(&sc->screen, cx0, cy0, cx1, cy1, c);
      snprintf(buf, sizeof buf, fmt, z);
      const double tw = tsv_text_width_of(buf, 0.9 * fs);
      if (tw < 0.9 * (cx1 - cx0) && 1.4 * fs < cy1 - cy0)
        tsv_text_add(sc, TSV_SCREEN, 0.5 * (cx0 + cx1), 0.5 * (cy0 + cy1) - 0.35 * fs, 0.9 * fs, TSV_CENTER,
                     text_on(c), "%s", buf);
    }
  /* cell borders, thin white, then the frame */
  for (int i = 1; i < m->nx; i++)
    tsv_stroke(&sc->screen, X0 + i * cw, Y0, X0 + i * cw, Y1, 1.0, 0xffffffffu);
  for (int j = 1; j < m->ny; j++)
    tsv_stroke(&sc->screen, X0, Y0 + j * ch, X1, Y0 + j * ch, 1.0, 0xffffffffu);
  const double bx[5] = { X0, X1, X1, X0, X0 }, by[5] = { Y0, Y0, Y1, Y1, Y0 };
  tsv_polyline(&sc->screen, bx, by, 5, 1.5, AXIS);
  /* tick labels at the cells' centres, thinned so that neighbours never overlap */
  double wmax = 0;
  for (int i = 0; i < m->nx; i++) {
    if (m->xnames)
      snprintf(buf, sizeof buf, "%s", m->xnames[i]);
    else
      snprintf(buf, sizeof buf, "%.6g", m->x[i]);
    wmax = fmax(wmax, tsv_text_width_of(buf, fs));
  }
  const int every = (int)ceil((wmax + fs) / cw);
  for (int i = 0; i < m->nx; i += every > 1 ? every : 1) {
    const double X = X0 + (i + 0.5) * cw;
    tsv_stroke(&sc->screen, X, Y0, X, Y0 - 0.4 * fs, 1.0, AXIS);
    if (m->xnames)
      tsv_text_add(sc, TSV_SCREEN, X, Y0 - 1.3 * fs, fs, TSV_CENTER, INK, "%s", m->xnames[i]);
    else
      tsv_text_add(sc, TSV_SCREEN, X, Y0 - 1.3 * fs, fs, TSV_CENTER, INK, "%.6g", m->x[i]);
  }
  const int yevery = (int)ceil(1.3 * fs / ch);
  for (int j = 0; j < m->ny; j += yevery > 1 ? yevery : 1) {
    const double Y = Y0 + (j + 0.5) * ch;
    tsv_stroke(&sc->screen, X0, Y, X0 - 0.4 * fs, Y, 1.0, AXIS);
    if (m->ynames)
      tsv_text_add(sc, TSV_SCREEN, X0 - 0.6 * fs, Y - 0.35 * fs, fs, TSV_RIGHT, INK, "%s", m->ynames[j]);
    else
      tsv_text_add(sc, TSV_SCREEN, X0 - 0.6 * fs, Y - 0.35 * fs, fs, TSV_RIGHT, INK, "%.6g", m->y[j]);
  }
  tsv_text_add(sc, TSV_SCREEN, 0.5 * (X0 + X1), Y0 - 2.8 * fs, 1.1 * fs, TSV_CENTER, INK, "%s", m->xlabel);
  tsv_text_add(sc, TSV_SCREEN, X0, Y1 + 0.6 * fs, 1.1 * fs, TSV_LEFT, INK, "%s", m->ylabel);
  char title[TSV_TEXT_BYTES];
  tsv_text_add(sc, TSV_SCREEN, 0.5 * w, h - 1.6 * fs, 1.3 * fs, TSV_CENTER, INK, "%s",
               tsv_text_fit(title, sizeof title, m->title, (size_t)((w - 2 * fs) / tsv_text_width(1, 1.3 * fs))));
  /* colour bar: 64 bands from z0 to z1, ticks on the right */
  const double B0 = X1 + 1.5 * fs, B1 = B0 + 1.4 * fs;
  for (int k = 0; k < 64; k++) {
    const double y0 = Y0 + (Y1 - Y0) * k / 64.0, y1 = Y0 + (Y1 - Y0) * (k + 1) / 64.0 + 0.5;
    tsv_rect(&sc->screen, B0, y0, B1, y1, tsv_viridis((k + 0.5) / 64.0));
  }
  const double cbx[5] = { B0, B1, B1, B0, B0 }, cby[5] = { Y0, Y0, Y1, Y1, Y0 };
  tsv_polyline(&sc->screen, cbx, cby, 5, 1.0, AXIS);
  for (double v = z0; v <= z1 + 1e-9 * zs; v += zs) {
    const double Y = Y0 + (v - z0) / (z1 - z0) * (Y1 - Y0);
    tsv_stroke(&sc->screen, B1, Y, B1 + 0.4 * fs, Y, 1.0, AXIS);
    value_text(buf, sizeof buf, v, zs);
    tsv_text_add(sc, TSV_SCREEN, B1 + 0.6 * fs, Y - 0.35 * fs, fs, TSV_LEFT, INK, "%s", buf);
  }
  tsv_text_add(sc, TSV_SCREEN, w - 0.5 * fs, Y1 + 0.6 * fs, fs, TSV_RIGHT, INK, "%s", m->zlabel ? m->zlabel : "");
}
