#include "tsv_aircraft.h"

#include <math.h>

#include "ts_gear.h"

static const tsv_rgba shade_color[] = { 0xf3f5f7ffu, 0xd5dbe2ffu, 0xd0d6ddffu, 0x8e98a3ffu, 0xa9b2bcffu };
#define RIM 0x4d5661ffu
#define TYRE 0x141414ffu

void tsv_body_to_earth(const ts_sample *s, double xb, double yb, double *north, double *east)
{
  const double c = cos(s->s.psi), sn = sin(s->s.psi);
  *north = s->s.x + xb * c - yb * sn;
  *east = s->s.y + xb * sn + yb * c;
}

static void gear_body(const ts_model *m, ts_gear_id g, double *xb, double *yb)
{
  *xb = g == TS_GEAR_NOSE ? m->lxn : -m->lxm;
  *yb = g == TS_GEAR_NOSE ? 0.0 : g == TS_GEAR_LEFT ? -m->lym : m->lym;
}

void tsv_gear_geometry(const ts_model *m, const ts_sample *s, ts_gear_id g, const tsv_vector_scales *vs,
                       tsv_gear_geom *out)
{
  double xb, yb;
  gear_body(m, g, &xb, &yb);
  tsv_body_to_earth(s, xb, yb, &out->north, &out->east);
  const double u = s->gear_u[g], v = s->gear_v[g];
  const double wheel = ts_gear_wheel_angle(g, s->delta);
  out->wheel_bearing = s->s.psi + wheel;
  out->speed = hypot(u, v);
  out->vel_bearing = out->speed > 0.0 ? s->s.psi + atan2(v, u) : out->wheel_bearing;
  out->vel_len = out->speed * vs->travel_s;
  /* alpha is the angle from the velocity to the wheel heading */
  out->arc_to = out->wheel_bearing;
  out->arc_from = out->wheel_bearing - s->alpha[g];
  const double fy = s->fy[g];
  out->force_bearing = out->wheel_bearing + (fy >= 0.0 ? 0.5 : -0.5) * TS_PI;
  out->force_len = fabs(fy) / vs->n_per_m;
}

static void draw_aircraft(tsv_layer *l, const ts_model *m, const ts_outline *o, const ts_sample *s, tsv_rgba tint);

void tsv_aircraft_draw(tsv_layer *l, const ts_model *m, const ts_outline *o, const ts_sample *s)
{
  draw_aircraft(l, m, o, s, 0);
}

void tsv_aircraft_draw_tinted(tsv_layer *l, const ts_model *m, const ts_outline *o, const ts_sample *s, tsv_rgba tint)
{
  draw_aircraft(l, m, o, s, tint);
}

/* tint 0: the natural colours; otherwise every part in the tint */
static void draw_aircraft(tsv_layer *l, const ts_model *m, const ts_outline *o, const ts_sample *s, tsv_rgba tint)
{
  /* outline coordinates are aft of the nose tip; the CG sits cg * MAC aft of the LEMAC */
  const double x_cg = o->lemac_from_nose + m->cg * m->ac.mac;
  for (int p = 0; p < o->nparts; p++) {
    const ts_outline_part *part = &o->part[p];
    double n[TS_OUTLINE_MAX_POINTS], e[TS_OUTLINE_MAX_POINTS];
    for (int i = 0; i < part->n; i++)
      tsv_body_to_earth(s, x_cg - part->x[i], part->y[i], &n[i], &e[i]);
    const tsv_rgba fill = tint ? tint : shade_color[part->shade], rim = tint ? (tint | 0xffu) : RIM;
    tsv_convex(l, e, n, part->n, fill);
    tsv_polyline(l, e, n, part->n, 1.0, rim);
    tsv_stroke(l, e[part->n - 1], n[part->n - 1], e[0], n[0], 1.0, rim);
  }
  /* tyres: nose 30x8.8R15 (0.76 x 0.22 m), main 46x17R20 (1.17 x 0.43 m), twin, 0.6 / 0.93 m apart */
  for (int g = 0; g < TS_GEAR_COUNT; g++) {
    const int nose = g == TS_GEAR_NOSE;
    const double len = nose ? 0.76 : 1.17, wid = nose ? 0.22 : 0.43, gap = nose ? 0.30 : 0.465;
    const double wheel = ts_gear_wheel_angle((ts_gear_id)g, s->delta);
    double xb, yb;
    gear_body(m, (ts_gear_id)g, &xb, &yb);
    const double c = cos(wheel), sn = sin(wheel);
    for (int k = -1; k <= 1; k += 2) {
      /* tyre centre offset sideways in wheel axes, corners along/across the wheel */
      const double cx = xb - k * gap * sn, cy = yb + k * gap * c;
      double n[4], e[4];
      const double a[4][2] = { { 0.5, 0.5 }, { 0.5, -0.5 }, { -0.5, -0.5 }, { -0.5, 0.5 } };
      for (int i = 0; i < 4; i++) {
        const double px = a[i][0] * len, py = a[i][1] * wid;
        tsv_body_to_earth(s, cx + px * c - py * sn, cy + px * sn + py * c, &n[i], &e[i]);
      }
      tsv_convex_aa(l, e, n, 4, TYRE);
    }
  }
}

static void ray(double n, double e, double bearing, double len, double *n1, double *e1)
{
  *n1 = n + len * cos(bearing);
  *e1 = e + len * sin(bearing);
}

void tsv_gear_vectors_draw(tsv_scene *sc, tsv_layer *l, const ts_model *m, const ts_sample *s,
                           const tsv_vector_scales *vs, double label_px)
{
  const double upp = l->unit_per_px;
  for (int g = 0; g < TS_GEAR_COUNT; g++) {
    tsv_gear_geom q;
    tsv_gear_geometry(m, s, (ts_gear_id)g, vs, &q);
    const double head_len = fmax(q.vel_len, 60.0 * upp);
    double n1, e1;
    ray(q.north, q.east, q.wheel_bearing, head_len, &n1, &e1);
    tsv_stroke(l, q.east, q.north, e1, n1, 1.5, TSV_COLOR_HEADING);
    if (q.vel_len > 2.0 * upp) {
      ray(q.north, q.east, q.vel_bearing, q.vel_len, &n1, &e1);
      tsv_arrow(l, q.east, q.north, e1, n1, 2.0, 9.0, TSV_COLOR_VELOCITY);
    }
    const double radius = fmax(0.75 * fmin(head_len, fmax(q.vel_len, 40.0 * upp)), 25.0 * upp);
    tsv_arc(l, q.east, q.north, radius, q.arc_from, q.arc_to, 2.0, TSV_COLOR_SLIP);
    if (q.force_len > 2.0 * upp) {
      ray(q.north, q.east, q.force_bearing, q.force_len, &n1, &e1);
      tsv_arrow(l, q.east, q.north, e1, n1, 2.5, 10.0, TSV_COLOR_FORCE);
    }
    /* slip label beyond the arc's outer end, in pixels so that it stays legible */
    double nl, el, px, py;
    const double mid = 0.5 * (q.arc_from + q.arc_to);
    ray(q.north, q.east, mid, radius + 14.0 * upp, &nl, &el);
    tsv_camera_to_px(&sc->cam, nl, el, &px, &py);
    const double side = sin(mid - sc->cam.up) >= 0 ? 1.0 : -1.0;
    const double deg = s->alpha[g] * 180.0 / TS_PI;
    tsv_text_add(sc, TSV_SCREEN, px + side * 4.0, py - 0.35 * label_px, label_px, side > 0 ? TSV_LEFT : TSV_RIGHT,
                 TSV_COLOR_SLIP, "%+.1f\xc2\xb0", fabs(deg) < 0.05 ? 0.0 : deg);
  }
}

void tsv_trail_draw(tsv_layer *l, const ts_model *m, const ts_trajectory *tr, const ts_sample *now)
{
  enum { MAXP = 1500 };
  static const double side[2] = { -1.0, 1.0 };
  const size_t last = ts_trajectory_index(tr, now->s.t);
  const size_t step = last / MAXP + 1;
  double n[MAXP + 2], e[MAXP + 2];
  for (int track = 0; track < 3; track++) {
    int k = 0;
    for (size_t i = 0; i <= last && k < MAXP; i += step) {
      const ts_sample *s = &tr->s[i];
      if (track == 2) {
        n[k] = s->s.x;
        e[k] = s->s.y;
      } else {
        tsv_body_to_earth(s, -m->lxm, side[track] * m->lym, &n[k], &e[k]);
      }
      k++;
    }
    if (track == 2) {
      n[k] = now->s.x;
      e[k] = now->s.y;
    } else {
      tsv_body_to_earth(now, -m->lxm, side[track] * m->lym, &n[k], &e[k]);
    }
    k++;
    tsv_polyline(l, e, n, k, track == 2 ? 3.0 : 1.5, track == 2 ? TSV_COLOR_TRAIL : TSV_COLOR_TRACK);
  }
}

void tsv_trail_draw_color(tsv_layer *l, const ts_trajectory *tr, const ts_sample *now, tsv_rgba c)
{
  enum { MAXP = 1500 };
  const size_t last = ts_trajectory_index(tr, now->s.t);
  const size_t step = last / MAXP + 1;
  double n[MAXP + 2], e[MAXP + 2];
  int k = 0;
  for (size_t i = 0; i <= last && k < MAXP; i += step) {
    n[k] = tr->s[i].s.x;
    e[k] = tr->s[i].s.y;
    k++;
  }
  n[k] = now->s.x;
  e[k] = now->s.y;
  k++;
  tsv_polyline(l, e, n, k, 3.0, c);
}
