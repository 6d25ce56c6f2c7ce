#include "tsv_excursion.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ts_excursion.h"
#include "ts_pilot.h"
#include "tsv_camera.h"

#define RED 0xff3030ffu
#define AMBER 0xffb020ffu
#define TSV_MIN_MARGIN_AGE 1.0   /* [s] the least margin is marked once it is this far behind */

static const char *const gear_names[TS_GEAR_COUNT] = { "nose gear", "left main gear", "right main gear" };
static const char *const short_names[TS_GEAR_COUNT] = { "nose", "left", "right" };

/* [s] time of the first sample of the excursion of gear g that is under way at time t */
static double left_at(const ts_trajectory *tr, int g, double t)
{
  size_t k = 0;
  while (k + 1 < tr->n && tr->s[k + 1].s.t <= t + 1e-9)
    k++;
  while (k > 0 && tr->s[k - 1].margin[g] < 0.0)
    k--;
  return tr->s[k].s.t;
}

void tsv_excursion_draw(tsv_scene *sc, const ts_model *m, const ts_trajectory *tr, const ts_sample *s, double fs)
{
  if (!m || !ts_excursion_pavement(m))   /* an [airport]'s pavement or the generated runway */
    return;
  char line[TSV_TEXT_BYTES], brief[TSV_TEXT_BYTES];
  size_t n = 0, nb = 0;
  double first = INFINITY;   /* [s] the earliest of the excursions under way */
  line[0] = brief[0] = '\0';
  for (int g = 0; g < TS_GEAR_COUNT; g++) {
    if (!(s->margin[g] < 0.0))
      continue;
    const double bx = g == TS_GEAR_NOSE ? m->lxn : -m->lxm;
    const double by = g == TS_GEAR_NOSE ? 0.0 : g == TS_GEAR_LEFT ? -m->lym : m->lym;
    const double c = cos(s->s.psi), sn = sin(s->s.psi);
    const double north = s->s.x + bx * c - by * sn, east = s->s.y + bx * sn + by * c;
    tsv_disc(&sc->world, east, north, 1.2, RED);
    const double t = left_at(tr, g, s->s.t);
    first = fmin(first, t);
    if (n < sizeof line)
      n += (size_t)snprintf(line + n, sizeof line - n, "%s%s off the pavement since %.2f s", n ? "; " : "",
                            gear_names[g], t);
    if (nb < sizeof brief)
      nb += (size_t)snprintf(brief + nb, sizeof brief - nb, "%s%s %.2f s", nb ? ", " : "off the pavement: ",
                             short_names[g], t);
  }
  if (n == 0)
    return;
  /* the caption under the top caption, through the layout: the long form, else the brief one, there
   * or a little lower in the free area's middle, else only the earliest time (the red discs say which
   * gears); none over a panel (then only the red gear marks) */
  double fx0, fy0, fx1, fy1;
  tsv_layout_free(&sc->layout, &fx0, &fy0, &fx1, &fy1);
  const double w = sc->cam.w, top = sc->cam.h - 4.0 * fs;
  char tiny[48];
  snprintf(tiny, sizeof tiny, "off the pavement since %.2f s", first);
  const char *const text[8] = { line, brief, line, brief, brief, brief, tiny, tiny };
  const double mid = 0.5 * (fx0 + fx1);
  const double cx[8] = { 0.5 * w, 0.5 * w, mid, mid, mid, mid, mid, mid };
  const double cy[8] = { top, top, top - 2.0 * fs, top - 2.0 * fs, top - 4.0 * fs, fy1 - 1.5 * fs, top - 2.0 * fs,
                         fy1 - 1.5 * fs };
  for (int k = 0; k < 8; k++) {
    const double half = 0.5 * tsv_text_width_of(text[k], fs) + fs;
    const double x0 = cx[k] - half, y0 = cy[k] - 0.5 * fs, x1 = cx[k] + half, y1 = cy[k] + 1.3 * fs;
    if (x0 < 0.0 || x1 > w || y0 < 0.0 || y1 > sc->cam.h
        || tsv_layout_hit(&sc->layout, x0, y0, x1, y1, TSV_BOX_LABEL | TSV_BOX_MARK) >= 0   /* placed labels too */
        || !tsv_layout_reserve(&sc->layout, TSV_BOX_PANEL, "excursion caption", x0, y0, x1, y1))
      continue;
    tsv_rect(&sc->screen, x0, y0, x1, y1, TSV_PANEL_RGBA);
    tsv_text_add(sc, TSV_SCREEN, cx[k], cy[k], fs, TSV_CENTER, RED, "%s", text[k]);
    return;
  }
}

long tsv_excursion_min_draw(tsv_scene *sc, const ts_model *m, const ts_trajectory *tr, double t, double fs,
                            int aviation_units)
{
  if (!m || !m->pavement || tr->n == 0)
    return -1;
  long at = -1;
  int gear = 0;
  double best = INFINITY;
  for (size_t k = 0; k < tr->n && tr->s[k].s.t <= t + 1e-9; k++)
    for (int g = 0; g < TS_GEAR_COUNT; g++)
      if (tr->s[k].margin[g] < best) {
        best = tr->s[k].margin[g];
        at = (long)k;
        gear = g;
      }
  if (at < 0 || tr->s[at].s.t > t - TSV_MIN_MARGIN_AGE)   /* where the aircraft is now: its gears speak */
    return -1;
  const ts_state *st = &tr->s[at].s;
  double north, east;
  ts_body_point(st, gear == TS_GEAR_NOSE ? m->lxn : -m->lxm,
                gear == TS_GEAR_NOSE ? 0.0 : gear == TS_GEAR_LEFT ? -m->lym : m->lym, &north, &east);
  tsv_disc(&sc->world, east, north, 0.7, AMBER);
  char txt[32];
  if (aviation_units)
    snprintf(txt, sizeof txt, "min %.1f ft", best / TSV_FT);
  else
    snprintf(txt, sizeof txt, "min %.2f m", best);
  double x, y;
  tsv_camera_to_px(&sc->cam, north, east, &x, &y);
  const double ls = 0.8 * fs, tw = tsv_text_width_of(txt, ls), th = 1.05 * ls;
  /* right of the mark, left of it, above, below: clear of the disc (0.7 m) by 3 px */
  const double d = 3.0 + (sc->cam.mpp > 0.0 ? 0.7 / sc->cam.mpp : 0.0);
  const double xs[4] = { x + d, x - d - tw, x - 0.5 * tw, x - 0.5 * tw };
  const double ys[4] = { y - 0.5 * th, y - 0.5 * th, y + d, y - d - th };
  const int k = tsv_layout_place(&sc->layout, "least margin", xs, ys, 4, tw, th);
  if (k >= 0)
    tsv_text_add(sc, TSV_SCREEN, xs[k], ys[k] + 0.3 * ls, ls, TSV_LEFT, AMBER, "%s", txt);
  return at;
}
