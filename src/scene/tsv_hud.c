#include "tsv_hud.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "tsv_camera.h"
#include "ts_utf8.h"

#define DEG (180.0 / TS_PI)
#define PANEL 0x0d1117c0u
#define TEXT 0xf0f3f6ffu
#define DIM 0xaab4bfffu

double tsv_hud_text_px(int h)
{
  double px = floor(h / 42.0 + 0.5);
  return px < 7.0 ? 7.0 : px;
}

static void panel(tsv_scene *sc, double x0, double y0, double x1, double y1)
{
  tsv_rect(&sc->screen, x0, y0, x1, y1, PANEL);
}

/* v rounded to the shown decimals never prints as "-0.00" */
static double shown(double v, double step) { return fabs(v) < 0.5 * step ? 0.0 : v; }

static void telemetry(tsv_scene *sc, const tsv_hud_info *in, double fs)
{
  const ts_sample *s = in->sample;
  const ts_model *m = in->model;
  char lines[12][64];
  int n = 0;
  snprintf(lines[n++], 64, "t       %7.2f s", s->s.t);
  if (in->aviation_units) {
    snprintf(lines[n++], 64, "Vx      %7.2f kt", shown(s->s.vx / TSV_KT, 0.01));
    snprintf(lines[n++], 64, "Vy      %7.3f kt", shown(s->s.vy / TSV_KT, 0.001));
  } else {
    snprintf(lines[n++], 64, "Vx      %7.2f m/s", shown(s->s.vx, 0.01));
    snprintf(lines[n++], 64, "Vy      %7.3f m/s", shown(s->s.vy, 0.001));
  }
  snprintf(lines[n++], 64, "r       %7.2f deg/s", shown(s->s.r * DEG, 0.01));
  snprintf(lines[n++], 64, "heading %7.1f deg", fmod(fmod(s->s.psi * DEG, 360.0) + 360.0, 360.0));
  snprintf(lines[n++], 64, "delta   %7.1f deg", shown(s->delta * DEG, 0.1));
  snprintf(lines[n++], 64, "thrust L %5.1f kN %4.1f %%", s->thrust_left / 1e3, 100.0 * s->throttle_left);
  snprintf(lines[n++], 64, "thrust R %5.1f kN %4.1f %%", s->thrust_right / 1e3, 100.0 * s->throttle_right);
  snprintf(lines[n++], 64, "mass %6.0f kg  CG %4.1f %% MAC", m->mass, 100.0 * m->cg);
  const double lh = 1.3 * fs, pad = 0.6 * fs;
  char title[TSV_TEXT_BYTES + 16], name[TSV_TEXT_BYTES];
  tsv_text_fit(name, sizeof name, in->scenario, 60); /* UTF-8: cut by characters */
  if (in->speed > 0 && in->speed != 1.0)
    snprintf(title, sizeof title, "%s  %gx", name, in->speed);
  else
    snprintf(title, sizeof title, "%s", name);
  size_t wmax = ts_utf8_chars(title);
  for (int i = 0; i < n; i++)
    if (ts_utf8_chars(lines[i]) > wmax)
      wmax = ts_utf8_chars(lines[i]);
  const double w = tsv_text_width(wmax, fs) + 2 * pad;
  const double top = sc->cam.h - pad, h = (n + 1) * lh + 2 * pad + 0.3 * fs;
  panel(sc, pad, top - h, pad + w, top);
  double y = top - pad - fs;
  tsv_text *t = tsv_text_add(sc, TSV_SCREEN, 2 * pad, y, fs, TSV_LEFT, TEXT, "%s", title);
  if (t)
    t->big = 0;
  y -= lh + 0.3 * fs;
  for (int i = 0; i < n; i++, y -= lh)
    tsv_text_add(sc, TSV_SCREEN, 2 * pad, y, fs, TSV_LEFT, i == 0 ? TEXT : DIM, "%s", lines[i]);
}

static void legend(tsv_scene *sc, const tsv_hud_info *in, double fs)
{
  char lines[6][64];
  snprintf(lines[0], 64, "wheel heading");
  snprintf(lines[1], 64, "gear velocity (travel in %g s)", in->scales.travel_s);
  snprintf(lines[2], 64, "slip angle, deg");
  if (in->scales.n_per_m >= 1000.0)
    snprintf(lines[3], 64, "lateral tyre force (%g kN per m)", in->scales.n_per_m / 1e3);
  else
    snprintf(lines[3], 64, "lateral tyre force (%g N per m)", in->scales.n_per_m);
  snprintf(lines[4], 64, "CG trail");
  snprintf(lines[5], 64, "main-gear tracks");
  static const tsv_rgba col[6] = { TSV_COLOR_HEADING, TSV_COLOR_VELOCITY, TSV_COLOR_SLIP, TSV_COLOR_FORCE,
                                   TSV_COLOR_TRAIL, TSV_COLOR_TRACK };
  const double lh = 1.3 * fs, pad = 0.6 * fs, sw = 2.2 * fs;
  size_t wmax = 0;
  for (int i = 0; i < 6; i++)
    if (ts_utf8_chars(lines[i]) > wmax)
      wmax = ts_utf8_chars(lines[i]);
  const double w = sw + 0.6 * fs + tsv_text_width(wmax, fs) + 2 * pad, h = 6 * lh + 2 * pad;
  panel(sc, pad, pad, pad + w, pad + h);
  for (int i = 0; i < 6; i++) {
    const double y = pad + h - pad - (i + 0.5) * lh;
    const double x0 = 2 * pad, x1 = 2 * pad + sw;
    if (i == 1 || i == 3)
      tsv_arrow(&sc->screen, x0, y, x1, y, i == 1 ? 2.0 : 2.5, 0.6 * fs, col[i]);
    else if (i == 2)
      tsv_arc(&sc->screen, x0, y - 0.9 * fs, 1.4 * fs, 0.15, 0.75, 2.0, col[i]);
    else
      tsv_stroke(&sc->screen, x0, y, x1, y, i == 4 ? 3.0 : 1.5, col[i]);
    tsv_text_add(sc, TSV_SCREEN, x1 + 0.6 * fs, y - 0.35 * fs, fs, TSV_LEFT, TEXT, "%s", lines[i]);
  }
}

static void scale_bar(tsv_scene *sc, const tsv_hud_info *in, double fs)
{
  const tsv_camera *c = &sc->cam;
  const double unit = in->aviation_units ? TSV_FT : 1.0;
  const char *uname = in->aviation_units ? "ft" : "m";
  const double len_u = tsv_nice_floor(0.2 * c->mpp * c->w / unit);
  const double len_px = len_u * unit / c->mpp, pad = 0.6 * fs;
  const double x1 = c->w - 2 * pad, x0 = x1 - len_px, y = 2 * pad + 0.6 * fs;
  char grid[48];
  snprintf(grid, sizeof grid, "grid %g %s", in->grid / unit, uname);
  const double w = fmax(len_px, tsv_text_width_of(grid, fs)) + 2 * pad;
  panel(sc, x1 + pad - w, pad, x1 + pad, pad + 3.6 * fs);
  tsv_rect(&sc->screen, x0, y, x1, y + 0.35 * fs, TEXT);
  tsv_rect(&sc->screen, x0, y, x0 + 2, y + 0.8 * fs, TEXT);
  tsv_rect(&sc->screen, x1 - 2, y, x1, y + 0.8 * fs, TEXT);
  tsv_text_add(sc, TSV_SCREEN, 0.5 * (x0 + x1), y + 1.0 * fs, fs, TSV_CENTER, TEXT, "%g %s", len_u, uname);
  tsv_text_add(sc, TSV_SCREEN, x1, pad + 0.35 * fs, 0.85 * fs, TSV_RIGHT, DIM, "%s", grid);
}

static void north_arrow(tsv_scene *sc, double fs)
{
  const tsv_camera *c = &sc->cam;
  const double r = 1.6 * fs, cx = c->w - 0.6 * fs - r - 0.4 * fs, cy = c->h - 0.6 * fs - r - 0.4 * fs;
  tsv_disc(&sc->screen, cx, cy, r + 0.3 * fs, PANEL);
  const double a = -c->up; /* screen bearing of north */
  const double tx = cx + r * sin(a), ty = cy + r * cos(a);
  tsv_arrow(&sc->screen, cx - 0.6 * r * sin(a), cy - 0.6 * r * cos(a), tx, ty, 2.0, 0.7 * fs, TEXT);
  tsv_text_add(sc, TSV_SCREEN, cx - 1.25 * r * sin(a), cy - 1.25 * r * cos(a) - 0.35 * fs, 0.8 * fs, TSV_CENTER,
               TEXT, "N");
}

void tsv_hud_draw(tsv_scene *sc, const tsv_hud_info *in)
{
  const double fs = tsv_hud_text_px(sc->cam.h);
  telemetry(sc, in, fs);
  legend(sc, in, fs);
  scale_bar(sc, in, fs);
  north_arrow(sc, fs);
}

void tsv_hud_caption(tsv_scene *sc, const char *text, int bottom)
{
  const double fs = 1.25 * tsv_hud_text_px(sc->cam.h), pad = 0.5 * fs;
  /* a caption wider than the frame ends with an ellipsis */
  char fit[TSV_TEXT_BYTES];
  const double room = 0.96 * sc->cam.w - 2 * pad;
  text = tsv_text_fit(fit, sizeof fit, text, (size_t)fmax(1.0, floor(room / tsv_text_width(1, fs))));
  const double w = tsv_text_width_of(text, fs) + 2 * pad, cx = 0.5 * sc->cam.w;
  const double top = bottom ? 2.6 * fs : sc->cam.h - 0.6 * fs;
  tsv_rect(&sc->screen, cx - 0.5 * w, top - 1.6 * fs, cx + 0.5 * w, top, 0x1a2a44e0u);
  tsv_text_add(sc, TSV_SCREEN, cx, top - 1.15 * fs, fs, TSV_CENTER, 0xffffffffu, "%s", text);
}

void tsv_hud_card(tsv_scene *sc, const char (*lines)[TSV_TEXT_BYTES], int n)
{
  if (n <= 0)
    return;
  const double fs = tsv_hud_text_px(sc->cam.h), big = 1.8 * fs, lh = 1.45 * fs, pad = 1.2 * fs;
  size_t wmax = 0;
  for (int i = 1; i < n; i++)
    if (ts_utf8_chars(lines[i]) > wmax)
      wmax = ts_utf8_chars(lines[i]);
  double w = fmax(tsv_text_width(wmax, fs), tsv_text_width_of(lines[0], big)) + 2 * pad;
  if (w > 0.96 * sc->cam.w)
    w = 0.96 * sc->cam.w;
  const double h = big + 0.6 * fs + (n - 1) * lh + 2 * pad;
  const double x0 = 0.5 * (sc->cam.w - w), y1 = 0.5 * (sc->cam.h + h);
  tsv_rect(&sc->screen, x0, y1 - h, x0 + w, y1, 0x0d1117d8u);
  /* lines wider than the card (the frame) end with an ellipsis */
  char fit[TSV_TEXT_BYTES];
  const double room = w - 2 * pad;
  tsv_text_add(sc, TSV_SCREEN, x0 + pad, y1 - pad - big * 0.8, big, TSV_LEFT, 0xffffffffu, "%s",
               tsv_text_fit(fit, sizeof fit, lines[0], (size_t)fmax(1.0, floor(room / tsv_text_width(1, big)))));
  double y = y1 - pad - big - 0.6 * fs - 0.8 * fs;
  for (int i = 1; i < n; i++, y -= lh)
    tsv_text_add(sc, TSV_SCREEN, x0 + pad, y, fs, TSV_LEFT, 0xd8dee6ffu, "%s",
                 tsv_text_fit(fit, sizeof fit, lines[i], (size_t)fmax(1.0, floor(room / tsv_text_width(1, fs)))));
}
