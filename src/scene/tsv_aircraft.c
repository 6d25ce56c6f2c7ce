#include "tsv_aircraft.h"

#include <math.h>
#include <stdio.h>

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

int tsv_engine_failed(const ts_sample *s, const ts_outline_part *p)
{
  if (p->shade != TS_SHADE_ENGINE || p->n <= 0)
    return 0;
  double y = 0.0;
  for (int i = 0; i < p->n; i++)
    y += p->y[i];
  return (y < 0.0 ? s->engine_out_left : s->engine_out_right) > 0.5;
}

/* a failed engine: red, crossed corner to corner over its extent */
static void failed_engine(tsv_layer *l, const ts_outline_part *part, double x_cg, const ts_sample *s)
{
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (int i = 0; i < part->n; i++) {
    x0 = fmin(x0, part->x[i]); x1 = fmax(x1, part->x[i]);
    y0 = fmin(y0, part->y[i]); y1 = fmax(y1, part->y[i]);
  }
  double n[4], e[4];
  tsv_body_to_earth(s, x_cg - x0, y0, &n[0], &e[0]);
  tsv_body_to_earth(s, x_cg - x1, y1, &n[1], &e[1]);
  tsv_body_to_earth(s, x_cg - x0, y1, &n[2], &e[2]);
  tsv_body_to_earth(s, x_cg - x1, y0, &n[3], &e[3]);
  tsv_stroke(l, e[0], n[0], e[1], n[1], 2.0, TSV_COLOR_FAILED_MARK);
  tsv_stroke(l, e[2], n[2], e[3], n[3], 2.0, TSV_COLOR_FAILED_MARK);
}

/* tint 0: the natural colours; otherwise every part in the tint; a failed engine red in both */
static void draw_aircraft(tsv_layer *l, const ts_model *m, const ts_outline *o, const ts_sample *s, tsv_rgba tint)
{
  /* outline coordinates are aft of the nose tip; the CG sits cg * MAC aft of the LEMAC */
  const double x_cg = o->lemac_from_nose + m->cg * m->ac.mac;
  if (s->height > 0.01) { /* after lift-off: the shadow on the ground, offset by the height, under the aircraft */
    const double d = TSV_SHADOW_PER_M * s->height * 0.70710678118654752;
    for (int p = 0; p < o->nparts; p++) {
      const ts_outline_part *part = &o->part[p];
      double n[TS_OUTLINE_MAX_POINTS], e[TS_OUTLINE_MAX_POINTS];
      for (int i = 0; i < part->n; i++) {
        tsv_body_to_earth(s, x_cg - part->x[i], part->y[i], &n[i], &e[i]);
        n[i] += d;
        e[i] += d;
      }
      tsv_convex(l, e, n, part->n, TSV_COLOR_SHADOW);
    }
  }
  for (int p = 0; p < o->nparts; p++) {
    const ts_outline_part *part = &o->part[p];
    double n[TS_OUTLINE_MAX_POINTS], e[TS_OUTLINE_MAX_POINTS];
    for (int i = 0; i < part->n; i++)
      tsv_body_to_earth(s, x_cg - part->x[i], part->y[i], &n[i], &e[i]);
    const int failed = tsv_engine_failed(s, part);
    const tsv_rgba fill = failed ? TSV_COLOR_FAILED : tint ? tint : shade_color[part->shade];
    const tsv_rgba rim = failed ? TSV_COLOR_FAILED_MARK : tint ? (tint | 0xffu) : RIM;
    tsv_convex(l, e, n, part->n, fill);
    tsv_polyline(l, e, n, part->n, 1.0, rim);
    tsv_stroke(l, e[part->n - 1], n[part->n - 1], e[0], n[0], 1.0, rim);
    if (failed)
      failed_engine(l, part, x_cg, s);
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

tsv_rgba tsv_use_color(double u)
{
  static const double stops[3][3] = { { 0x3d, 0xdc, 0x84 }, { 0xff, 0xd8, 0x3d }, { 0xff, 0x3b, 0x30 } };
  const double x = fmin(fmax(u, 0.0), 1.0) * 2.0;
  const int k = x >= 1.0 ? 1 : 0;
  const double f = x - k;
  tsv_rgba c = 0xffu;
  for (int i = 0; i < 3; i++)
    c |= (tsv_rgba)(stops[k][i] + f * (stops[k + 1][i] - stops[k][i]) + 0.5) << (24 - 8 * i);
  return c;
}

void tsv_aircraft_box(const tsv_camera *c, const ts_model *m, const ts_outline *o, const ts_sample *s, double box[4])
{
  const double x_cg = o->lemac_from_nose + m->cg * m->ac.mac;
  box[0] = box[1] = 1e300;
  box[2] = box[3] = -1e300;
  for (int p = 0; p < o->nparts; p++)
    for (int i = 0; i < o->part[p].n; i++) {
      double n, e, px, py;
      tsv_body_to_earth(s, x_cg - o->part[p].x[i], o->part[p].y[i], &n, &e);
      tsv_camera_to_px(c, n, e, &px, &py);
      box[0] = fmin(box[0], px); box[1] = fmin(box[1], py);
      box[2] = fmax(box[2], px); box[3] = fmax(box[3], py);
    }
}

/* the screen box of a world segment, a mark that labels avoid */
static void mark(tsv_scene *sc, double n0, double e0, double n1, double e1, double pad)
{
  double x0, y0, x1, y1;
  tsv_camera_to_px(&sc->cam, n0, e0, &x0, &y0);
  tsv_camera_to_px(&sc->cam, n1, e1, &x1, &y1);
  tsv_layout_reserve(&sc->layout, TSV_BOX_MARK, "arrow", fmin(x0, x1) - pad, fmin(y0, y1) - pad, fmax(x0, x1) + pad,
                     fmax(y0, y1) + pad);
}

void tsv_gear_vectors_draw(tsv_scene *sc, tsv_layer *l, const ts_model *m, const ts_sample *s,
                           const tsv_vector_scales *vs, double label_px)
{
  const double upp = l->unit_per_px, ring = 1.1 * label_px * upp;
  if (sc->layout.w != sc->cam.w || sc->layout.h != sc->cam.h)
    tsv_layout_reset(&sc->layout, sc->cam.w, sc->cam.h);
  if (s->airborne > 0.5)
    return; /* off the ground: no contact velocity, slip or tyre force to show */
  tsv_gear_geom q[TS_GEAR_COUNT];
  double radius[TS_GEAR_COUNT];
  const double hs = l->line_scale > 0.0 ? l->line_scale : 1.0; /* arrow heads as wide as the strokes grow */
  for (int g = 0; g < TS_GEAR_COUNT; g++) {
    tsv_gear_geometry(m, s, (ts_gear_id)g, vs, &q[g]);
    const double head_len = fmax(q[g].vel_len * 1.15, 60.0 * upp);
    double n1, e1;
    /* velocity under the wheel heading, so that the heading stays visible where they coincide */
    if (q[g].vel_len > 2.0 * upp) {
      ray(q[g].north, q[g].east, q[g].vel_bearing, q[g].vel_len, &n1, &e1);
      tsv_arrow(l, q[g].east, q[g].north, e1, n1, 3.0, 9.0 * hs, TSV_COLOR_VELOCITY);
      mark(sc, q[g].north, q[g].east, n1, e1, 2.0);
    }
    ray(q[g].north, q[g].east, q[g].wheel_bearing, head_len, &n1, &e1);
    tsv_stroke(l, q[g].east, q[g].north, e1, n1, 1.2, TSV_COLOR_HEADING);
    radius[g] = fmax(0.75 * fmin(head_len, fmax(q[g].vel_len, 40.0 * upp)), 25.0 * upp);
    tsv_arc(l, q[g].east, q[g].north, radius[g], q[g].arc_from, q[g].arc_to, 2.0, TSV_COLOR_SLIP);
    if (q[g].force_len > 2.0 * upp) {
      ray(q[g].north, q[g].east, q[g].force_bearing, q[g].force_len, &n1, &e1);
      tsv_arrow(l, q[g].east, q[g].north, e1, n1, 2.5, 10.0 * hs, TSV_COLOR_FORCE);
      mark(sc, q[g].north, q[g].east, n1, e1, 2.0);
    }
    /* brake force aft along the wheel: 4 ring radii at a force equal to the load */
    if (g != TS_GEAR_NOSE && s->brake[g] > 1.0 && s->fz[g] > 0) {
      const double len = 4.0 * ring * fmin(s->brake[g] / s->fz[g], 1.5);
      if (len > 2.0 * upp) {
        ray(q[g].north, q[g].east, q[g].wheel_bearing + TS_PI, len + ring, &n1, &e1);
        double nb, eb;
        ray(q[g].north, q[g].east, q[g].wheel_bearing + TS_PI, ring, &nb, &eb);
        tsv_arrow(l, eb, nb, e1, n1, 3.0, 9.0 * hs, TSV_COLOR_BRAKE);
        mark(sc, nb, eb, n1, e1, 2.0);
      }
    }
    /* friction use: a faint full ring, and the used fraction of it from the top, clockwise */
    const double u = s->use[g];
    tsv_arc(l, q[g].east, q[g].north, ring, 0.0, 2 * TS_PI, 1.5, 0xffffff50u);
    double rx, ry; /* the ring: a mark, like the arrows (the stop label sat on one) */
    tsv_camera_to_px(&sc->cam, q[g].north, q[g].east, &rx, &ry);
    tsv_layout_reserve(&sc->layout, TSV_BOX_MARK, "ring", rx - ring / upp - 2.0, ry - ring / upp - 2.0,
                       rx + ring / upp + 2.0, ry + ring / upp + 2.0);
    if (u > 0.005)
      tsv_arc(l, q[g].east, q[g].north, ring, sc->cam.up, sc->cam.up + 2 * TS_PI * fmin(u, 1.0), 3.0, tsv_use_color(u));
  }
  /* slip labels beyond each arc's outer end, in pixels so that they stay legible, placed clear of
   * the panels, the other labels and (when they can) the arrows */
  for (int g = 0; g < TS_GEAR_COUNT; g++) {
    const double deg = s->alpha[g] * 180.0 / TS_PI;
    char txt[32];
    snprintf(txt, sizeof txt, "%+.1f\xc2\xb0", fabs(deg) < 0.05 ? 0.0 : deg);
    /* on a dark backing a little wider than the text: yellow on the white fuselage did not read */
    const double pad = 0.2 * label_px, tw = tsv_text_width_of(txt, label_px) + 2.0 * pad, th = 1.05 * label_px,
                 asc = 0.3 * label_px;
    const double mid = 0.5 * (q[g].arc_from + q[g].arc_to);
    enum { NC = 24 };
    double xs[NC], ys[NC];
    int nc = 0;
    for (int ring_k = 0; ring_k < 3; ring_k++)
      for (int k = 0; k < 8 && nc < NC; k++) {
        static const double turn[8] = { 0, 0.35, -0.35, 0.8, -0.8, 1.6, -1.6, 3.14159265358979 };
        double nl, el, px, py;
        ray(q[g].north, q[g].east, mid + turn[k], radius[g] + (10.0 + 18.0 * ring_k) * upp, &nl, &el);
        tsv_camera_to_px(&sc->cam, nl, el, &px, &py);
        const double side = sin(mid + turn[k] - sc->cam.up) >= 0 ? 1.0 : -1.0;
        xs[nc] = side > 0 ? px + 2.0 : px - 2.0 - tw;
        ys[nc] = py - 0.5 * th;
        nc++;
      }
    const int at = tsv_layout_place(&sc->layout, "slip label", xs, ys, nc, tw, th);
    if (at >= 0) {
      tsv_rect(&sc->screen, xs[at], ys[at], xs[at] + tw, ys[at] + th, 0x0d1117a0u);
      tsv_text_add(sc, TSV_SCREEN, xs[at] + pad, ys[at] + asc, label_px, TSV_LEFT, TSV_COLOR_SLIP, "%s", txt);
    }
  }
}

/* the path of body point (xb, yb) [m from the CG] up to now */
static void body_path(tsv_layer *l, const ts_trajectory *tr, const ts_sample *now, double xb, double yb, double px,
                      tsv_rgba c)
{
  enum { MAXP = 1500 };
  const size_t last = ts_trajectory_index(tr, now->s.t);
  const size_t step = last / MAXP + 1;
  double n[MAXP + 2], e[MAXP + 2];
  int k = 0;
  for (size_t i = 0; i <= last && k < MAXP; i += step)
    tsv_body_to_earth(&tr->s[i], xb, yb, &n[k], &e[k]), k++;
  tsv_body_to_earth(now, xb, yb, &n[k], &e[k]);
  tsv_polyline(l, e, n, k + 1, px, c);
}

void tsv_trail_draw(tsv_layer *l, const ts_model *m, const ts_trajectory *tr, const ts_sample *now)
{
  enum { MAXP = 1500 };
  static const double side[2] = { -1.0, 1.0 };
  const size_t last = ts_trajectory_index(tr, now->s.t);
  const size_t step = last / MAXP + 1;
  double n[MAXP + 2], e[MAXP + 2];
  if (m->pavement) { /* on an airport's pavement: the swept paths that clearances are taken from */
    const double wx = -m->lxm - m->ac.wingtip_aft_mlg, hs = 0.5 * m->ac.span;
    body_path(l, tr, now, wx, -hs, 1.0, TSV_COLOR_SWEPT);
    body_path(l, tr, now, wx, hs, 1.0, TSV_COLOR_SWEPT);
    body_path(l, tr, now, m->lxn + m->ac.nose_ahead_nlg, 0.0, 1.0, TSV_COLOR_SWEPT);
    body_path(l, tr, now, -m->lxm - m->ac.tail_aft_mlg, 0.0, 1.0, TSV_COLOR_SWEPT);
  }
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
