#include "tsv_hud.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ts_atmosphere.h"
#include "ts_runway.h"
#include "ts_schedule.h"
#include "tsv_camera.h"
#include "ts_utf8.h"

#define DEG (180.0 / TS_PI)
#define PANEL TSV_PANEL_RGBA
#define TEXT 0xf0f3f6ffu
#define DIM 0xaab4bfffu
#define WIND 0x82aaffffu

double tsv_hud_text_px(int w, int h)
{
  const double hw = h < 0.625 * w ? h : 0.625 * w;
  double px = floor(hw / 42.0 + 0.5);
  return px < 7.0 ? 7.0 : px;
}

double tsv_hud_line_scale(int w, int h)
{
  const double s = tsv_hud_text_px(w, h) / 17.0;
  return s > 1.0 ? s : 1.0;
}

static tsv_layout *lay(tsv_scene *sc)
{
  if (sc->layout.w != sc->cam.w || sc->layout.h != sc->cam.h) {
    sc->layout.w = sc->cam.w;
    sc->layout.h = sc->cam.h;
  }
  return &sc->layout;
}

/* reserves the panel; draws its background only when it fits */
static int panel(tsv_scene *sc, const char *what, double x0, double y0, double x1, double y1)
{
  if (!tsv_layout_reserve(lay(sc), TSV_BOX_PANEL, what, x0, y0, x1, y1))
    return 0;
  tsv_rect(&sc->screen, x0, y0, x1, y1, PANEL);
  return 1;
}

/* v rounded to the shown decimals never prints as "-0.00" */
static double shown(double v, double step) { return fabs(v) < 0.5 * step ? 0.0 : v; }

const char *tsv_hud_runway_text(char *buf, size_t cap, const ts_model *m)
{
  const ts_runway_condition c = m->env.runway < TS_RWY_COUNT ? m->env.runway : TS_RWY_DRY;
  const double oat = ts_atmosphere_at(m->env.elevation, m->env.isa_deviation).temperature;
  if (m->env.friction > 0)
    snprintf(buf, cap, "runway %s  mu %.2f (set)", ts_runway_names[c], m->env.friction);
  else
    snprintf(buf, cap, "runway %s  RWYCC %d", ts_runway_names[c], ts_runway_rwycc(c, oat));
  return buf;
}

static void telemetry(tsv_scene *sc, const tsv_hud_info *in, double fs)
{
  static const char *const ab[] = { "off", "LO", "MED", "MAX" };
  const ts_sample *s = in->sample;
  const ts_model *m = in->model;
  char lines[20][64];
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
  /* true heading: the sim's heading plus the true bearing of its X axis ([location] heading) */
  snprintf(lines[n++], 64, "heading %7.1f deg", fmod(fmod((s->s.psi + in->x_true_bearing) * DEG, 360.0) + 360.0, 360.0));
  /* the nose-wheel angle achieved, and the command beside it while the slew limit holds it back */
  if (m->ctl.nws_off)
    snprintf(lines[n++], 64, "delta   %7.1f deg  castering", shown(s->delta * DEG, 0.1));
  else if (fabs(s->delta_cmd - s->delta) * DEG >= 0.05)
    snprintf(lines[n++], 64, "delta   %7.1f deg  cmd %5.1f", shown(s->delta * DEG, 0.1), shown(s->delta_cmd * DEG, 0.1));
  else
    snprintf(lines[n++], 64, "delta   %7.1f deg", shown(s->delta * DEG, 0.1));
  if (tsv_hud_has_rudder(m))
    snprintf(lines[n++], 64, "rudder  %7.1f deg", shown(s->rudder * DEG, 0.1));
  if (ts_schedule_max_abs(&m->ctl.tiller) > 0 || ts_schedule_max_abs(&m->ctl.pedals) > 0)
    snprintf(lines[n++], 64, "tiller  %7.1f deg  pedals %4.0f %%", shown(s->tiller * DEG, 0.1),
             shown(100.0 * s->pedals, 1.0));
  if (m->ctl.rotate_speed > 0) { /* a take-off with rotation: height and pitch once it rotates */
    if (in->aviation_units)
      snprintf(lines[n++], 64, "height  %7.0f ft  pitch %4.1f deg", shown(s->height / TSV_FT, 1.0), shown(s->pitch * DEG, 0.1));
    else
      snprintf(lines[n++], 64, "height  %7.1f m  pitch %4.1f deg", shown(s->height, 0.1), shown(s->pitch * DEG, 0.1));
  }
  if (s->engine_out_left > 0.5)
    snprintf(lines[n++], 64, "thrust L %5.1f kN failed", s->thrust_left / 1e3);
  else
    snprintf(lines[n++], 64, "thrust L %5.1f kN %4.1f %%", s->thrust_left / 1e3, 100.0 * s->throttle_left);
  if (s->engine_out_right > 0.5)
    snprintf(lines[n++], 64, "thrust R %5.1f kN failed", s->thrust_right / 1e3);
  else
    snprintf(lines[n++], 64, "thrust R %5.1f kN %4.1f %%", s->thrust_right / 1e3, 100.0 * s->throttle_right);
  if (in->brakes) {
    snprintf(lines[n++], 64, "brake L %6.1f kN slip %4.2f", s->brake[TS_GEAR_LEFT] / 1e3, s->slip[TS_GEAR_LEFT]);
    snprintf(lines[n++], 64, "brake R %6.1f kN slip %4.2f", s->brake[TS_GEAR_RIGHT] / 1e3, s->slip[TS_GEAR_RIGHT]);
    const int mode = m->ctl.autobrake >= 0 && m->ctl.autobrake < TS_AUTOBRAKE_COUNT ? (int)m->ctl.autobrake : 0;
    snprintf(lines[n++], 64, "autobrake %-3s %s  rev %4.1f kN", ab[mode],
             mode == 0 ? "   " : s->autobrake > 0.5 ? " on" : "arm", s->thrust_reverse / 1e3);
  }
  snprintf(lines[n++], 64, "friction use n %4.2f l %4.2f r %4.2f", s->use[TS_GEAR_NOSE], s->use[TS_GEAR_LEFT],
           s->use[TS_GEAR_RIGHT]);
  tsv_hud_runway_text(lines[n++], 64, m);
  if (in->stop) {
    if (in->aviation_units)
      snprintf(lines[n++], 64, "stop %6.0f ft at %.1f s", in->stop_distance / TSV_FT, in->stop_t);
    else
      snprintf(lines[n++], 64, "stop %6.0f m at %.1f s", in->stop_distance, in->stop_t);
  }
  snprintf(lines[n++], 64, "mass %6.0f kg  CG %4.1f %% MAC", m->mass, 100.0 * m->cg);
  const double lh = 1.3 * fs, pad = 0.6 * fs;
  /* a frame too small for every line keeps the first ones (time and speeds) */
  const int room = (int)floor((sc->cam.h - 2 * pad - 2 * pad - 0.3 * fs) / lh) - 1;
  if (n > room)
    n = room > 1 ? room : 1;
  char title[TSV_TEXT_BYTES + 16], name[TSV_TEXT_BYTES];
  tsv_text_fit(name, sizeof name, in->scenario, 32); /* UTF-8: cut by characters */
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
  if (!panel(sc, "telemetry", pad, top - h, pad + w, top))
    return;
  double y = top - pad - fs;
  tsv_text_add(sc, TSV_SCREEN, 2 * pad, y, fs, TSV_LEFT, TEXT, "%s", title);
  y -= lh + 0.3 * fs;
  for (int i = 0; i < n; i++, y -= lh)
    tsv_text_add(sc, TSV_SCREEN, 2 * pad, y, fs, TSV_LEFT, i == 0 ? TEXT : DIM, "%s", lines[i]);
}

static void legend(tsv_scene *sc, const tsv_hud_info *in, double fs)
{
  enum { N = 9 };
  char lines[N][64];
  int n = 0;
  snprintf(lines[n++], 64, "wheel heading");
  snprintf(lines[n++], 64, "gear velocity (travel in %g s)", in->scales.travel_s);
  snprintf(lines[n++], 64, "slip angle, deg");
  /* per metre or per foot of arrow, as the scale bar and grid (forces stay in N and kN) */
  const double per = in->scales.n_per_m * (in->aviation_units ? TSV_FT : 1.0);
  const char *len = in->aviation_units ? "ft" : "m";
  if (per >= 1000.0)
    snprintf(lines[n++], 64, "lateral tyre force (%g kN per %s)", per / 1e3, len);
  else
    snprintf(lines[n++], 64, "lateral tyre force (%g N per %s)", per, len);
  snprintf(lines[n++], 64, "friction use |F|/(mu Fz), ring");
  if (in->brakes)
    snprintf(lines[n++], 64, "brake force, aft (4 radii = load)");
  snprintf(lines[n++], 64, "CG trail");
  snprintf(lines[n++], 64, "main-gear tracks");
  const int swept = in->model && in->model->pavement; /* an [airport]: the swept paths are drawn */
  if (swept)
    snprintf(lines[n++], 64, "wing tips, nose, tail");
  tsv_rgba col[N] = { TSV_COLOR_HEADING, TSV_COLOR_VELOCITY, TSV_COLOR_SLIP, TSV_COLOR_FORCE, 0,
                      in->brakes ? TSV_COLOR_BRAKE : TSV_COLOR_TRAIL, in->brakes ? TSV_COLOR_TRAIL : TSV_COLOR_TRACK,
                      TSV_COLOR_TRACK, 0 };
  if (swept)
    col[n - 1] = TSV_COLOR_SWEPT;
  const double lh = 1.3 * fs, pad = 0.6 * fs, sw = 2.2 * fs;
  size_t wmax = 0;
  for (int i = 0; i < n; i++)
    if (ts_utf8_chars(lines[i]) > wmax)
      wmax = ts_utf8_chars(lines[i]);
  const double w = sw + 0.6 * fs + tsv_text_width(wmax, fs) + 2 * pad, h = n * lh + 2 * pad;
  if (!panel(sc, "legend", pad, pad, pad + w, pad + h))
    return;
  for (int i = 0; i < n; i++) {
    const double y = pad + h - pad - (i + 0.5) * lh;
    const double x0 = 2 * pad, x1 = 2 * pad + sw;
    const int brake = in->brakes && i == 5;
    if (i == 1 || i == 3 || brake)
      tsv_arrow(&sc->screen, brake ? x1 : x0, y, brake ? x0 : x1, y, i == 1 ? 2.0 : 2.5, 0.6 * fs, col[i]);
    else if (i == 2)
      tsv_arc(&sc->screen, x0, y - 0.9 * fs, 1.4 * fs, 0.15, 0.75, 2.0, col[i]);
    else if (i == 4) {
      const double r = 0.45 * fs, cx = 0.5 * (x0 + x1);
      tsv_arc(&sc->screen, cx - 0.6 * fs, y, r, 0.0, 2 * TS_PI, 1.5, 0xffffff50u);
      tsv_arc(&sc->screen, cx - 0.6 * fs, y, r, 0.0, 0.3 * 2 * TS_PI, 2.5, tsv_use_color(0.3));
      tsv_arc(&sc->screen, cx + 0.6 * fs, y, r, 0.0, 2 * TS_PI, 2.5, tsv_use_color(1.0));
    } else
      tsv_stroke(&sc->screen, x0, y, x1, y, col[i] == TSV_COLOR_TRAIL ? 3.0 : 1.5, col[i]);
    tsv_text_add(sc, TSV_SCREEN, x1 + 0.6 * fs, y - 0.35 * fs, fs, TSV_LEFT, TEXT, "%s", lines[i]);
  }
}

static void scale_bar(tsv_scene *sc, double grid_m, int aviation_units, double fs)
{
  const tsv_camera *c = &sc->cam;
  const double unit = aviation_units ? TSV_FT : 1.0;
  const char *uname = aviation_units ? "ft" : "m";
  const double len_u = tsv_nice_floor(0.14 * c->mpp * c->w / unit);
  const double len_px = len_u * unit / c->mpp, pad = 0.6 * fs;
  const double x1 = c->w - 2 * pad, x0 = x1 - len_px, y = 2 * pad + 0.6 * fs;
  char grid[48];
  snprintf(grid, sizeof grid, "grid %g %s", grid_m / unit, uname);
  const double w = fmax(len_px, tsv_text_width_of(grid, fs)) + 2 * pad;
  if (!panel(sc, "scale", x1 + pad - w, pad, x1 + pad, pad + 3.6 * fs))
    return;
  tsv_rect(&sc->screen, x0, y, x1, y + 0.35 * fs, TEXT);
  tsv_rect(&sc->screen, x0, y, x0 + 2, y + 0.8 * fs, TEXT);
  tsv_rect(&sc->screen, x1 - 2, y, x1, y + 0.8 * fs, TEXT);
  tsv_text_add(sc, TSV_SCREEN, 0.5 * (x0 + x1), y + 1.0 * fs, fs, TSV_CENTER, TEXT, "%g %s", len_u, uname);
  tsv_text_add(sc, TSV_SCREEN, x1, pad + 0.35 * fs, 0.85 * fs, TSV_RIGHT, DIM, "%s", grid);
}

/* x_true_bearing: the sim's X axis is drawn as the camera's "north"; true north lies that far to its left */
static void north_arrow(tsv_scene *sc, double fs, double x_true_bearing)
{
  const tsv_camera *c = &sc->cam;
  const double r = 1.6 * fs, R = r + 0.3 * fs, cx = c->w - 0.6 * fs - R, cy = c->h - 0.6 * fs - R;
  if (!tsv_layout_reserve(lay(sc), TSV_BOX_PANEL, "north", cx - R, cy - R, cx + R, cy + R))
    return;
  tsv_disc(&sc->screen, cx, cy, R, PANEL);
  const double a = -c->up - x_true_bearing, sa = sin(a), ca = cos(a); /* screen bearing of true north */
  /* the arrow from the tail to its head, the "N" beyond the head, both inside the disc */
  tsv_arrow(&sc->screen, cx - 0.85 * r * sa, cy - 0.85 * r * ca, cx + 0.25 * r * sa, cy + 0.25 * r * ca, 2.0,
            0.6 * fs, TEXT);
  const double ns = 0.8 * fs;
  tsv_text_add(sc, TSV_SCREEN, cx + 0.62 * r * sa, cy + 0.62 * r * ca - 0.36 * ns, ns, TSV_CENTER, TEXT, "N");
}

int tsv_hud_has_rudder(const ts_model *m)
{
  return ts_schedule_max_abs(&m->ctl.rudder) > 0 || ts_schedule_max_abs(&m->ctl.pedals) > 0 ||
         ts_schedule_max_abs(&m->ctl.tiller) > 0 || tsv_hud_has_wind(m) || m->ctl.engine_failure[0] >= 0 ||
         m->ctl.engine_failure[1] >= 0;
}

int tsv_hud_has_wind(const ts_model *m)
{
  return m->env.wind_speed > 0 || ts_schedule_max_abs(&m->env.gust) > 0;
}

int tsv_hud_wind(const ts_sample *s, double *speed, double *towards)
{
  /* headwind = W cos(from - psi), crosswind = W sin(from - psi); the air moves towards from + pi */
  *speed = hypot(s->headwind, s->crosswind);
  *towards = *speed > 0 ? s->s.psi + atan2(-s->crosswind, -s->headwind) : 0.0;
  if (*towards < 0)
    *towards += 2 * TS_PI;
  return *speed >= 0.05;
}

/* under the north arrow: the wind's arrow (downwind, in the camera's frame) and its speed */
static void wind_panel(tsv_scene *sc, const tsv_hud_info *in, double fs)
{
  if (!tsv_hud_has_wind(in->model))
    return;
  const tsv_camera *c = &sc->cam;
  double speed, towards;
  const int blows = tsv_hud_wind(in->sample, &speed, &towards);
  char txt[32];
  const double shown_v = in->aviation_units ? speed / TSV_KT : speed;
  snprintf(txt, sizeof txt, shown_v < 9.95 && !in->aviation_units ? "%.1f %s" : "%.0f %s", shown_v,
           in->aviation_units ? "kt" : "m/s");
  const double ts = 0.8 * fs, r = 1.6 * fs, R = r + 0.3 * fs, lh = 1.15 * ts, pad = 0.6 * fs;
  const double w = fmax(2 * R, fmax(tsv_text_width_of(txt, ts), tsv_text_width_of("wind", ts)) + 0.8 * fs);
  const double x1 = c->w - pad, x0 = x1 - w, top = c->h - pad - 2 * R - 0.4 * fs, h = 2 * r + 2 * lh + 0.8 * fs;
  if (!panel(sc, "wind", x0, top - h, x1, top))
    return;
  const double cx = 0.5 * (x0 + x1), cy = top - 0.3 * fs - lh - r;
  tsv_text_add(sc, TSV_SCREEN, cx, top - 0.3 * fs - 0.85 * ts, ts, TSV_CENTER, DIM, "wind");
  if (blows) {
    const double a = towards - c->up, sa = sin(a), ca = cos(a); /* screen bearing downwind */
    tsv_arrow(&sc->screen, cx - 0.8 * r * sa, cy - 0.8 * r * ca, cx + 0.8 * r * sa, cy + 0.8 * r * ca, 2.5, 0.7 * fs,
              WIND);
  }
  tsv_text_add(sc, TSV_SCREEN, cx, top - h + 0.4 * fs + 0.2 * ts, ts, TSV_CENTER, TEXT, "%s", txt);
}

void tsv_hud_compass(tsv_scene *sc, double grid, int aviation_units, double x_true_bearing)
{
  const double fs = tsv_hud_text_px(sc->cam.w, sc->cam.h);
  north_arrow(sc, fs, x_true_bearing);
  scale_bar(sc, grid, aviation_units, fs);
}

void tsv_hud_draw(tsv_scene *sc, const tsv_hud_info *in)
{
  const double fs = tsv_hud_text_px(sc->cam.w, sc->cam.h);
  telemetry(sc, in, fs);
  north_arrow(sc, fs, in->x_true_bearing);
  wind_panel(sc, in, fs);
  scale_bar(sc, in->grid, in->aviation_units, fs);
  legend(sc, in, fs);
}

void tsv_hud_caption(tsv_scene *sc, const char *text, int bottom)
{
  const double fs = 1.25 * tsv_hud_text_px(sc->cam.w, sc->cam.h), pad = 0.5 * fs;
  double fx0, fy0, fx1, fy1;
  tsv_layout_free(lay(sc), &fx0, &fy0, &fx1, &fy1);
  /* a caption wider than the free area ends with an ellipsis */
  char fit[TSV_TEXT_BYTES];
  const double room = fx1 - fx0 - 0.8 * fs - 2 * pad;
  text = tsv_text_fit(fit, sizeof fit, text, (size_t)fmax(1.0, floor(room / tsv_text_width(1, fs))));
  const double w = tsv_text_width_of(text, fs) + 2 * pad, cx = 0.5 * (fx0 + fx1);
  const double top = bottom ? fy0 + 0.4 * fs + 1.6 * fs : fy1 - 0.6 * fs;
  if (!tsv_layout_reserve(lay(sc), TSV_BOX_PANEL, "caption", cx - 0.5 * w, top - 1.6 * fs, cx + 0.5 * w, top))
    return;
  tsv_rect(&sc->screen, cx - 0.5 * w, top - 1.6 * fs, cx + 0.5 * w, top, 0x1a2a44e0u);
  tsv_text_add(sc, TSV_SCREEN, cx, top - 1.15 * fs, fs, TSV_CENTER, 0xffffffffu, "%s", text);
}

/* The body lines (lines[1..n-1]) broken at spaces into lines of at most `chars` characters, the
 * continuations indented by two; a word longer than that stays whole (the card cuts it). Returns
 * the count, at most cap. */
#define CARD_WRAPPED 40
static int wrap_lines(const char (*lines)[TSV_TEXT_BYTES], int n, size_t chars, char (*out)[TSV_TEXT_BYTES], int cap)
{
  int k = 0;
  for (int i = 1; i < n && k < cap; i++) {
    const char *p = lines[i];
    int first = 1;
    while (*p && k < cap) {
      char *o = out[k];
      size_t used = 0, len = 0; /* bytes and characters in o */
      if (!first) {
        memcpy(o, "  ", 2);
        used = len = 2;
      }
      o[used] = '\0';
      while (*p == ' ' && !first)
        p++;
      for (int words = 0; *p;) {
        const char *e = p;
        while (*e == ' ')
          e++;
        while (*e && *e != ' ')
          e++;
        char word[TSV_TEXT_BYTES];
        const size_t wb = (size_t)(e - p) < sizeof word ? (size_t)(e - p) : sizeof word - 1;
        memcpy(word, p, wb);
        word[wb] = '\0';
        const size_t wc = ts_utf8_chars(word);
        if (words > 0 && len + wc > chars)
          break;
        if (used + wb >= TSV_TEXT_BYTES)
          break;
        memcpy(o + used, p, wb);
        used += wb;
        len += wc;
        o[used] = '\0';
        p = e;
        words++;
      }
      k++;
      first = 0;
    }
  }
  return k;
}

/* the height of a card of nb body lines at text size fs [px] */
static double card_height(int nb, double fs) { return 1.8 * fs + 0.6 * fs + nb * 1.45 * fs + 2 * 1.2 * fs; }

/* A card of the title and nb body lines at text size fs, w wide, placed in the free area f (x0, y0,
 * x1, y1): centred, or above or below the aircraft when that keeps it clear. Lines wider than the
 * card end with an ellipsis. Returns 1, or 0 when it does not fit (nothing drawn). */
static int place_card(tsv_scene *sc, const char *title, const char (*body)[TSV_TEXT_BYTES], int nb, double fs,
                      double w, const double f[4])
{
  const double big = 1.8 * fs, lh = 1.45 * fs, pad = 1.2 * fs, h = card_height(nb, fs);
  if (w < 8 * fs)
    return 0;
  const double x0 = 0.5 * (f[0] + f[2] - w);
  const double tops[3] = { 0.5 * (f[1] + f[3] + h), f[3], f[1] + h };
  double y1 = tops[0];
  for (int k = 0; k < 3; k++)
    if (tops[k] - h >= f[1] - 1e-9 && tops[k] <= f[3] + 1e-9 &&
        tsv_layout_hit(lay(sc), x0, tops[k] - h, x0 + w, tops[k], TSV_BOX_AIRCRAFT) < 0) {
      y1 = tops[k];
      break;
    }
  if (!tsv_layout_reserve(lay(sc), TSV_BOX_CARD, "card", x0, y1 - h, x0 + w, y1))
    return 0;
  tsv_rect(&sc->screen, x0, y1 - h, x0 + w, y1, TSV_PANEL_RGBA);
  char fit[TSV_TEXT_BYTES];
  const double inner = w - 2 * pad;
  tsv_text_add(sc, TSV_SCREEN, x0 + pad, y1 - pad - big * 0.8, big, TSV_LEFT, 0xffffffffu, "%s",
               tsv_text_fit(fit, sizeof fit, title, (size_t)fmax(1.0, floor(inner / tsv_text_width(1, big)))));
  double y = y1 - pad - big - 0.6 * fs - 0.8 * fs;
  for (int i = 0; i < nb; i++, y -= lh)
    tsv_text_add(sc, TSV_SCREEN, x0 + pad, y, fs, TSV_LEFT, 0xd8dee6ffu, "%s",
                 tsv_text_fit(fit, sizeof fit, body[i], (size_t)fmax(1.0, floor(inner / tsv_text_width(1, fs)))));
  return 1;
}

/* the width of a card of this title and these body lines at text size fs [px] */
static double card_width(const char *title, const char (*body)[TSV_TEXT_BYTES], int nb, double fs)
{
  size_t wmax = 0;
  for (int i = 0; i < nb; i++)
    if (ts_utf8_chars(body[i]) > wmax)
      wmax = ts_utf8_chars(body[i]);
  return fmax(tsv_text_width(wmax, fs), tsv_text_width_of(title, 1.8 * fs)) + 2 * 1.2 * fs;
}

int tsv_hud_card(tsv_scene *sc, const char (*lines)[TSV_TEXT_BYTES], int n)
{
  if (n <= 0)
    return 0;
  double f[4];
  tsv_layout_free(lay(sc), &f[0], &f[1], &f[2], &f[3]);
  const double base = tsv_hud_text_px(sc->cam.w, sc->cam.h), gap = 0.5 * base;
  f[0] += gap; f[1] += gap; f[2] -= gap; f[3] -= gap;
  const double room = f[2] - f[0];
  /* first at the full text size with the long lines broken at spaces to the free width (a long
   * description shrank the whole card's text to 7 px, or was cut with an ellipsis beside free room) */
  for (int tries = 0; tries < 2; tries++) {
    const double fs = fmax(fmin(base, 7.0), base * (tries == 0 ? 1.0 : 0.85));
    const size_t chars = (size_t)fmax(8.0, floor((room - 2 * 1.2 * fs) / tsv_text_width(1, fs)));
    char body[CARD_WRAPPED][TSV_TEXT_BYTES];
    const int nb = wrap_lines(lines, n, chars, body, CARD_WRAPPED);
    const char(*wrapped)[TSV_TEXT_BYTES] = (const char(*)[TSV_TEXT_BYTES])body;
    if (nb < CARD_WRAPPED && card_height(nb, fs) <= f[3] - f[1]
        && place_card(sc, lines[0], wrapped, nb, fs, fmin(card_width(lines[0], wrapped, nb, fs), room), f))
      return 1;
  }
  /* then smaller, then with fewer lines, cut with an ellipsis */
  for (int tries = 0; tries < 6; tries++) {
    const double fs = fmax(fmin(base, 7.0), base * pow(0.85, tries < 3 ? tries : 2)); /* never below 7 px */
    const int nl = tries < 3 ? n : n - (tries - 2) * 2 > 1 ? n - (tries - 2) * 2 : 1;
    const double w = card_width(lines[0], lines + 1, nl - 1, fs);
    if (w > room && tries < 2)
      continue; /* smaller text before lines cut with an ellipsis */
    if (place_card(sc, lines[0], lines + 1, nl - 1, fs, fmin(w, room), f))
      return 1;
  }
  return 0;
}
