#include "ts_excursion.h"

#include <math.h>
#include <string.h>

#include "ts_pavement.h"
#include "ts_pilot.h"

const char *const ts_clear_names[] = { "wingtip_left", "wingtip_right", "nose", "tail", NULL };

/* Body points (x forward of the CG, y right) of gear g's outer tyre edges and its centre. */
static void gear_edges(const ts_model *m, int g, double bx[3], double by[3])
{
  const ts_aircraft *ac = &m->ac;
  if (g == TS_GEAR_NOSE) {
    const double h = 0.5 * ac->nose_wheel_span;
    bx[0] = bx[1] = bx[2] = m->lxn;
    by[0] = -h; by[1] = h; by[2] = 0.0;
    return;
  }
  const double side = g == TS_GEAR_LEFT ? -1.0 : 1.0, h = 0.5 * ac->main_wheel_span;
  bx[0] = bx[1] = bx[2] = -m->lxm;
  by[0] = side * (m->lym - h); by[1] = side * (m->lym + h); by[2] = side * m->lym;
}

const ts_pavement *ts_excursion_pavement(const ts_model *m)
{
  return m->pavement ? m->pavement : m->runway_area;
}

void ts_excursion_sample(const ts_model *m, const ts_state *s, ts_sample *out)
{
  const ts_pavement *pv = ts_excursion_pavement(m);
  const ts_aircraft *ac = &m->ac;
  for (int g = 0; g < TS_GEAR_COUNT; g++) {
    out->margin[g] = NAN;
    if (!pv)
      continue;
    double bx[3], by[3], best = INFINITY;
    gear_edges(m, g, bx, by);
    for (int k = 0; k < 3; k++) {
      double x, y;
      ts_body_point(s, bx[k], by[k], &x, &y);
      best = fmin(best, ts_pavement_margin(pv, x, y));
    }
    out->margin[g] = best;
  }
  const double px[TS_CLEAR_COUNT] = { -m->lxm - ac->wingtip_aft_mlg, -m->lxm - ac->wingtip_aft_mlg,
                                      m->lxn + ac->nose_ahead_nlg, -m->lxm - ac->tail_aft_mlg };
  const double py[TS_CLEAR_COUNT] = { -0.5 * ac->span, 0.5 * ac->span, 0.0, 0.0 };
  double c[TS_CLEAR_COUNT];
  for (int k = 0; k < TS_CLEAR_COUNT; k++) {
    double x, y;
    ts_body_point(s, px[k], py[k], &x, &y);
    c[k] = m->pavement ? ts_pavement_clearance(m->pavement, x, y) : NAN;   /* an [airport]'s only */
  }
  out->clear_wl = c[TS_CLEAR_WINGTIP_LEFT];
  out->clear_wr = c[TS_CLEAR_WINGTIP_RIGHT];
  out->clear_nose = c[TS_CLEAR_NOSE];
  out->clear_tail = c[TS_CLEAR_TAIL];
  out->xtrack_nose = out->xtrack_main = NAN;
  const ts_pilot *p = m->pilot;
  if (p) {
    double x, y;
    ts_body_point(s, m->lxn, 0.0, &x, &y);
    ts_pilot_project(p, x, y, -1e9, 1e9, &out->xtrack_nose);
    ts_body_point(s, -m->lxm, 0.0, &x, &y);
    ts_pilot_project(p, x, y, -1e9, 1e9, &out->xtrack_main);
  }
}

void ts_excursion_init(ts_excursion *ex, const ts_model *m)
{
  memset(ex, 0, sizeof *ex);
  ex->lxn = m->lxn;
  ex->lxm = m->lxm;
  ex->lym = m->lym;
  ex->has_pavement = ts_excursion_pavement(m) != NULL;
  ex->has_obstacles = m->pavement && m->pavement->nobstacles > 0;
  ex->has_path = m->pilot != NULL;
  for (int g = 0; g < TS_GEAR_COUNT; g++)
    ex->min_margin[g] = INFINITY;
  for (int k = 0; k < TS_CLEAR_COUNT; k++)
    ex->min_clearance[k] = INFINITY;
}

void ts_excursion_add(ts_excursion *ex, const ts_sample *smp)
{
  if (ex->has_pavement) {
    for (int g = 0; g < TS_GEAR_COUNT; g++) {
      const double mg = smp->margin[g];
      if (mg < ex->min_margin[g]) {
        ex->min_margin[g] = mg;
        ex->min_margin_t[g] = smp->s.t;
      }
      const int off = mg < 0.0;
      if (off && !ex->off[g] && ex->nevents < TS_EXCURSION_MAX) {
        ts_excursion_event *e = &ex->events[ex->nevents++];
        e->gear = g;
        e->t = smp->s.t;
        const double bx = g == TS_GEAR_NOSE ? ex->lxn : -ex->lxm;
        const double by = g == TS_GEAR_NOSE ? 0.0 : g == TS_GEAR_LEFT ? -ex->lym : ex->lym;
        ts_body_point(&smp->s, bx, by, &e->x, &e->y);   /* the gear's centre */
      }
      ex->off[g] = off;
    }
    const double c[TS_CLEAR_COUNT] = { smp->clear_wl, smp->clear_wr, smp->clear_nose, smp->clear_tail };
    for (int k = 0; k < TS_CLEAR_COUNT; k++)
      if (!isnan(c[k]))
        ex->min_clearance[k] = fmin(ex->min_clearance[k], c[k]);
  }
  if (ex->has_path) {
    ex->max_cross_track_nose = fmax(ex->max_cross_track_nose, fabs(smp->xtrack_nose));
    ex->max_cross_track_main = fmax(ex->max_cross_track_main, fabs(smp->xtrack_main));
  }
}
