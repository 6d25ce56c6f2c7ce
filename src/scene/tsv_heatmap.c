#include "tsv_heatmap.h"

#include <math.h>
#include <stdio.h>

#include "tsv_camera.h"

#define INK 0x202428ffu
#define AXIS 0x60666cffu

/* viridis at 0, 0.25, 0.5, 0.75, 1 (matplotlib's table) */
static const unsigned char stops[5][3] = {
  { 68, 1, 84 }, { 59, 82, 139 }, { 33, 145, 140 }, { 94, 201, 98 }, { 253, 231, 37 }
};

tsv_rgba tsv_heatmap_color(double t)
{
  if (!(t > 0))
    t = 0;
  if (t > 1)
    t = 1;
  const double s = t * 4.0;
  int k = (int)floor(s);
  if (k > 3)
    k = 3;
  const double f = s - k;
  unsigned c[3];
  for (int i = 0; i < 3; i++)
    c[i] = (unsigned)lround(stops[k][i] + f * (stops[k + 1][i] - stops[k][i]));
  return (tsv_rgba)(c[0] << 24 | c[1] << 16 | c[2] << 8 | 0xffu);
}

static void value_text(char *buf, size_t cap, double v)
{
  snprintf(buf, cap, "%.6g", v);
}

void tsv_heatmap_build(tsv_scene *sc, const tsv_heatmap *hm, int w, int h)
{
  tsv_scene_clear_frame(sc);
  sc->cam = (tsv_camera){ 0, 0, 0, 1.0, w, h };
  sc->clear = 0xffffffffu;
  sc->screen.unit_per_px = 1.0;
  const double fs = floor(h / 42.0 + 0.5) < 10 ? 10 : floor(h / 42.0 + 0.5);
  const double X0 = 7.0 * fs, X1 = w - 9.0 * fs, Y0 = 4.2 * fs, Y1 = h - 3.2 * fs;
  double lo = INFINITY, hi = -INFINITY;
  for (int k = 0; k < hm->nx * hm->ny; k++)
    if (!isnan(hm->z[k])) {
      lo = fmin(lo, hm->z[k]);
      hi = fmax(hi, hm->z[k]);
    }
  const double span = hi > lo ? hi - lo : 1.0;
  const double cw = (X1 - X0) / hm->nx, ch = (Y1 - Y0) / hm->ny;
  char buf[32];
  for (int j = 0; j < hm->ny; j++)
    for (int i = 0; i < hm->nx; i++) {
      const double z = hm->z[j * hm->nx + i];
      const tsv_rgba c = isnan(z) ? TSV_HEATMAP_NONE : tsv_heatmap_color((z - lo) / span);
      tsv_rect(&sc->screen, X0 + i * cw, Y0 + j * ch, X0 + (i + 1) * cw, Y0 + (j + 1) * ch, c);
    }
  /* tick labels at the cell centres, thinned so that they do not overlap */
  const int xstep = (int)ceil(5.0 * fs / cw), ystep = (int)ceil(1.6 * fs / ch);
  for (int i = 0; i < hm->nx; i += xstep > 0 ? xstep : 1) {
    value_text(buf, sizeof buf, hm->x[i]);
    tsv_text_add(sc, TSV_SCREEN, X0 + (i + 0.5) * cw, Y0 - 1.3 * fs, fs, TSV_CENTER, INK, "%s", buf);
  }
  for (int j = 0; j < hm->ny; j += ystep > 0 ? ystep : 1) {
    value_text(buf, sizeof buf, hm->y[j]);
    tsv_text_add(sc, TSV_SCREEN, X0 - 0.5 * fs, Y0 + (j + 0.5) * ch - 0.35 * fs, fs, TSV_RIGHT, INK, "%s", buf);
  }
  const double bx[5] = { X0, X1, X1, X0, X0 }, by[5] = { Y0, Y0, Y1, Y1, Y0 };
  tsv_polyline(&sc->screen, bx, by, 5, 1.5, AXIS);
  /* the colour bar, right of the map */
  const double B0 = X1 + 1.5 * fs, B1 = B0 + 1.5 * fs;
  const int nb = 64;
  for (int k = 0; k < nb; k++)
    tsv_rect(&sc->screen, B0, Y0 + k * (Y1 - Y0) / nb, B1, Y0 + (k + 1) * (Y1 - Y0) / nb + 0.5,
             tsv_heatmap_color((k + 0.5) / nb));
  if (hi >= lo) {
    value_text(buf, sizeof buf, lo);
    tsv_text_add(sc, TSV_SCREEN, B1 + 0.4 * fs, Y0, fs, TSV_LEFT, INK, "%s", buf);
    value_text(buf, sizeof buf, hi);
    tsv_text_add(sc, TSV_SCREEN, B1 + 0.4 * fs, Y1 - fs, fs, TSV_LEFT, INK, "%s", buf);
  }
  tsv_text_add(sc, TSV_SCREEN, B0, Y1 + 0.6 * fs, fs, TSV_LEFT, INK, "%s", hm->zlabel ? hm->zlabel : "");
  tsv_text_add(sc, TSV_SCREEN, 0.5 * (X0 + X1), Y0 - 2.8 * fs, 1.1 * fs, TSV_CENTER, INK, "%s", hm->xlabel);
  tsv_text_add(sc, TSV_SCREEN, X0, Y1 + 0.6 * fs, 1.1 * fs, TSV_LEFT, INK, "%s", hm->ylabel);
  tsv_text_add(sc, TSV_SCREEN, 0.5 * w, h - 1.6 * fs, 1.3 * fs, TSV_CENTER, INK, "%s", hm->title);
}
