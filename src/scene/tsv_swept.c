#include "tsv_swept.h"

#include <math.h>
#include <string.h>

#include "tsv_pavement.h"

#define GRASS 0x5d7b48ffu
#define MIN_MARK 0xff3030ffu

/* Earth point (north, east) of outline point (x aft of the nose tip, y right) at sample s */
static void outline_point(const ts_model *m, const ts_outline *o, const ts_state *s, double x, double y, double *n,
                          double *e)
{
  const double x_cg = o->lemac_from_nose + m->cg * m->ac.mac;
  const double bx = x_cg - x, c = cos(s->psi), sn = sin(s->psi);
  *n = s->x + bx * c - y * sn;
  *e = s->y + bx * sn + y * c;
}

static void body_track(tsv_layer *l, const ts_trajectory *tr, double bx, double by, double width_px, tsv_rgba c)
{
  double e0 = 0, n0 = 0;
  for (size_t k = 0; k < tr->n; k++) {
    const ts_state *s = &tr->s[k].s;
    const double n = s->x + bx * cos(s->psi) - by * sin(s->psi), e = s->y + bx * sin(s->psi) + by * cos(s->psi);
    if (k > 0)
      tsv_stroke(l, e0, n0, e, n, width_px, c);
    e0 = e;
    n0 = n;
  }
}

void tsv_swept_build(tsv_scene *sc, const tsv_swept_run *runs, int n, int w, int h, double every)
{
  sc->ground.n = sc->world.n = sc->screen.n = 0;
  sc->ntexts = 0;
  sc->clear = GRASS;
  if (every <= 0.0)
    every = 1.0;
  /* frame: every run's path plus half a span, north up */
  double n0 = 1e300, n1 = -1e300, e0 = 1e300, e1 = -1e300, reach = 0.0;
  for (int i = 0; i < n; i++) {
    double a, b, c, d;
    ts_trajectory_bounds(runs[i].tr, &a, &b, &c, &d);
    n0 = fmin(n0, a); n1 = fmax(n1, b); e0 = fmin(e0, c); e1 = fmax(e1, d);
    reach = fmax(reach, 0.5 * runs[i].m->ac.span + 10.0);
  }
  n0 -= reach; n1 += reach; e0 -= reach; e1 += reach;
  const double mpp = fmax((e1 - e0) / (0.9 * w), (n1 - n0) / (0.85 * h));
  sc->cam = (tsv_camera){ 0.5 * (n0 + n1), 0.5 * (e0 + e1), 0.0, mpp, w, h };
  sc->ground.unit_per_px = sc->world.unit_per_px = mpp;
  sc->screen.unit_per_px = 1.0;
  tsv_pavement_build(&sc->ground, runs[0].m->pavement);
  sc->ground_version++;
  for (int i = 0; i < n; i++) {
    const tsv_swept_run *r = &runs[i];
    const ts_model *m = r->m;
    const tsv_rgba fill = (r->color & 0xffffff00u) | 0x26u;
    double next = 0.0;
    for (size_t k = 0; k < r->tr->n; k++) {
      const ts_state *s = &r->tr->s[k].s;
      if (s->t + 1e-9 < next && k + 1 < r->tr->n)
        continue;
      next = s->t + every;
      for (int p = 0; p < r->o->nparts; p++) {
        const ts_outline_part *pt = &r->o->part[p];
        double xs[TS_OUTLINE_MAX_POINTS], ys[TS_OUTLINE_MAX_POINTS];
        for (int j = 0; j < pt->n; j++) {
          double nn, ee;
          outline_point(m, r->o, s, pt->x[j], pt->y[j], &nn, &ee);
          xs[j] = ee;
          ys[j] = nn;
        }
        tsv_convex(&sc->world, xs, ys, pt->n, fill);
      }
    }
    /* tracks: outer tyre edges (nose, both mains), wing tips, nose tip, tail cone */
    const double hm = 0.5 * m->ac.main_wheel_span, hn = 0.5 * m->ac.nose_wheel_span;
    const double wx = -m->lxm - m->ac.wingtip_aft_mlg, hs = 0.5 * m->ac.span;
    body_track(&sc->world, r->tr, m->lxn, -hn, 1.5, r->color);
    body_track(&sc->world, r->tr, m->lxn, hn, 1.5, r->color);
    body_track(&sc->world, r->tr, -m->lxm, -(m->lym + hm), 2.0, r->color);
    body_track(&sc->world, r->tr, -m->lxm, m->lym + hm, 2.0, r->color);
    body_track(&sc->world, r->tr, wx, -hs, 1.0, 0xffffffc0u);
    body_track(&sc->world, r->tr, wx, hs, 1.0, 0xffffffc0u);
    body_track(&sc->world, r->tr, m->lxn + m->ac.nose_ahead_nlg, 0.0, 1.0, 0xffffffc0u);
    body_track(&sc->world, r->tr, -m->lxm - m->ac.tail_aft_mlg, 0.0, 1.0, 0xffffffc0u);
    /* the least gear margin of the run, marked where it happened */
    double best = INFINITY;
    size_t at = 0;
    int gear = 0;
    for (size_t k = 0; k < r->tr->n; k++)
      for (int g = 0; g < TS_GEAR_COUNT; g++)
        if (r->tr->s[k].margin[g] < best) {
          best = r->tr->s[k].margin[g];
          at = k;
          gear = g;
        }
    if (isfinite(best)) {
      const ts_state *s = &r->tr->s[at].s;
      const double bx = gear == TS_GEAR_NOSE ? m->lxn : -m->lxm;
      const double by = gear == TS_GEAR_NOSE ? 0.0 : gear == TS_GEAR_LEFT ? -m->lym : m->lym;
      const double nn = s->x + bx * cos(s->psi) - by * sin(s->psi), ee = s->y + bx * sin(s->psi) + by * cos(s->psi);
      tsv_disc(&sc->world, ee, nn, fmax(1.0, 4.0 * mpp), MIN_MARK);
      tsv_text *t = tsv_text_add(sc, TSV_SCREEN, 20, h - 30.0 - 24.0 * i, 18, TSV_LEFT, r->color,
                                 "%s: least margin %.2f m (%s gear, t = %.1f s)", r->label ? r->label : "",
                                 best, gear == 0 ? "nose" : gear == 1 ? "left main" : "right main", s->t);
      if (t) /* on a backing: the pavement's edge lines ran through the figures */
        tsv_rect(&sc->screen, 14, h - 36.0 - 24.0 * i, 26 + tsv_text_width_of(t->s, 18), h - 12.0 - 24.0 * i,
                 TSV_PANEL_RGBA);
    }
  }
  /* scale bar, bottom left */
  const double bar = tsv_nice_floor(0.2 * w * mpp);
  tsv_rect(&sc->screen, 20, 20, 20 + bar / mpp, 26, 0xffffffffu);
  tsv_text_add(sc, TSV_SCREEN, 20, 34, 16, TSV_LEFT, 0xffffffffu, "%g m   (north up; outline every %g s)", bar, every);
}
