#include "tsv_excursion.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define RED 0xff3030ffu

static const char *const gear_names[TS_GEAR_COUNT] = { "nose gear", "left main gear", "right main gear" };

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
  if (!m || !m->pavement)
    return;
  char line[TSV_TEXT_BYTES];
  size_t n = 0;
  line[0] = '\0';
  for (int g = 0; g < TS_GEAR_COUNT; g++) {
    if (!(s->margin[g] < 0.0))
      continue;
    const double bx = g == TS_GEAR_NOSE ? m->lxn : -m->lxm;
    const double by = g == TS_GEAR_NOSE ? 0.0 : g == TS_GEAR_LEFT ? -m->lym : m->lym;
    const double c = cos(s->s.psi), sn = sin(s->s.psi);
    const double north = s->s.x + bx * c - by * sn, east = s->s.y + bx * sn + by * c;
    tsv_disc(&sc->world, east, north, 1.2, RED);
    if (n < sizeof line)
      n += (size_t)snprintf(line + n, sizeof line - n, "%s%s off the pavement since %.2f s", n ? "; " : "",
                            gear_names[g], left_at(tr, g, s->s.t));
  }
  if (n == 0)
    return;
  const double w = sc->cam.w, y = sc->cam.h - 4.0 * fs;   /* under the top caption */
  const double half = 0.5 * tsv_text_width_of(line, fs) + fs;
  tsv_rect(&sc->screen, 0.5 * w - half, y - 0.5 * fs, 0.5 * w + half, y + 1.3 * fs, 0x0d1117d0u);
  tsv_text_add(sc, TSV_SCREEN, 0.5 * w, y, fs, TSV_CENTER, RED, "%s", line);
}
