#include "tsv_frame.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "tsv_hud.h"
#include "tsv_excursion.h"
#include "tsv_pavement.h"
#include "ts_utf8.h"

static const tsv_rgba compare_colors[TSV_CHART_CASES] = { 0x3d8bffffu, 0xff8c1affu, 0x3ddc84ffu,
                                                           0xe05cffffu, 0xffd83dffu, 0x2ee6e6ffu };

tsv_rgba tsv_compare_color(int i) { return compare_colors[i % TSV_CHART_CASES]; }

void tsv_frames_init(tsv_frames *f, const ts_model *m, const ts_outline *o, const ts_trajectory *tr,
                     const tsv_view *view)
{
  f->view = *view;
  tsv_view *v = &f->view;
  if (!v->width) v->width = 1280;
  if (!v->height) v->height = 720;
  if (v->view_width <= 0) v->view_width = 120;
  if (v->runway_length <= 0) v->runway_length = 3000;
  if (!v->title) v->title = "";
  f->model = m;
  f->outline = o;
  f->traj = tr;
  tsv_runway_place(&f->runway, &tr->s[0].s, v->runway_heading, v->threshold_behind, v->runway_length);
  tsv_pavement_runway(&f->runway, m ? m->pavement : NULL);   /* an [airport]'s runway, when it has one */

  /* overview: the whole path, runway direction pointing right, 15 % margin, at least 60 m */
  double lo_f = 1e300, hi_f = -1e300, lo_r = 1e300, hi_r = -1e300;
  tsv_camera c = { 0, 0, v->runway_heading - 0.5 * TS_PI, 1.0, v->width, v->height };
  const int ncases = v->ncompare > 0 ? v->ncompare : 1;
  for (int j = 0; j < ncases; j++) {
    const ts_trajectory *tj = v->ncompare > 0 ? v->compare_traj[j] : tr;
    for (size_t i = 0; i < tj->n; i++) {
      double px, py;
      tsv_camera_to_px(&c, tj->s[i].s.x, tj->s[i].s.y, &px, &py);
      lo_r = fmin(lo_r, px); hi_r = fmax(hi_r, px);
      lo_f = fmin(lo_f, py); hi_f = fmax(hi_f, py);
    }
  }
  const double span_r = fmax(hi_r - lo_r + 40.0, 60.0), span_f = fmax(hi_f - lo_f + 40.0, 60.0);
  c.mpp = 1.15 * fmax(span_r / v->width, span_f / v->height);
  /* centre: the box middle, back in earth axes */
  const double mr = 0.5 * (lo_r + hi_r) - 0.5 * v->width, mf = 0.5 * (lo_f + hi_f) - 0.5 * v->height;
  const double cs = cos(c.up), sn = sin(c.up);
  c.cx = mf * cs - mr * sn;
  c.cy = mf * sn + mr * cs;
  f->overview = c;

  if (v->ncompare > 0)
    v->camera = TS_CAMERA_OVERVIEW; /* one camera frames them all */
  const double view_m = v->camera == TS_CAMERA_OVERVIEW ? c.mpp * v->width : v->view_width;
  f->mpp = view_m / v->width;
  /* the grid is laid in the display unit, so that its label is a round number of it */
  const double unit = v->aviation_units ? TSV_FT : 1.0;
  f->grid = tsv_nice_step(view_m / 14.0 / unit) * unit;

  double vmax = 1.0, fmax_n = 1e4; /* a straight run has no side force: keep a legible scale */
  for (size_t i = 0; i < tr->n; i++) {
    vmax = fmax(vmax, hypot(tr->s[i].s.vx, tr->s[i].s.vy));
    for (int g = 0; g < TS_GEAR_COUNT; g++)
      fmax_n = fmax(fmax_n, fabs(tr->s[i].fy[g]));
  }
  f->scales.travel_s = tsv_nice_floor(0.12 * view_m / vmax);
  const double ct0 = v->chart_t1 > v->chart_t0 ? v->chart_t0 : tr->s[0].s.t;
  const double ct1 = v->chart_t1 > v->chart_t0 ? v->chart_t1 : tr->s[tr->n - 1].s.t;
  const ts_trajectory *one[1] = { tr };
  if (v->ncompare > 0)
    tsv_charts_init(&f->charts, v->charts, v->ncharts, v->compare_traj, v->ncompare, compare_colors, ct0, ct1,
                    v->aviation_units);
  else
    tsv_charts_init(&f->charts, v->charts, v->ncharts, one, 1, NULL, ct0, ct1, v->aviation_units);
  f->scales.n_per_m = tsv_nice_step(fmax_n / (0.12 * view_m));
}

tsv_camera tsv_frames_camera(const tsv_frames *f, const ts_sample *s)
{
  if (f->view.camera == TS_CAMERA_OVERVIEW)
    return f->overview;
  tsv_camera c = { s->s.x, s->s.y, f->view.camera == TS_CAMERA_FOLLOW ? s->s.psi : 0.0, f->mpp, f->view.width,
                   f->view.height };
  return c;
}

static void build_ground(tsv_frames *f, tsv_scene *sc)
{
  const ts_trajectory *tr = f->traj;
  double n0, n1, e0, e1;
  ts_trajectory_bounds(tr, &n0, &n1, &e0, &e1);
  /* cover what any camera can show: the path plus a view diagonal, or the overview frame */
  double reach = f->mpp * hypot(f->view.width, f->view.height);
  if (f->view.camera == TS_CAMERA_OVERVIEW) {
    n0 = n1 = f->overview.cx;
    e0 = e1 = f->overview.cy;
  }
  n0 -= reach; n1 += reach; e0 -= reach; e1 += reach;
  sc->ground.n = 0;
  sc->ground.failed = 0;
  sc->ground.unit_per_px = f->mpp;
  tsv_pavement_build(&sc->ground, f->model ? f->model->pavement : NULL);   /* an [airport]'s, under the runway */
  tsv_ground_build(&sc->ground, &f->runway, f->view.apron, f->grid, n0, n1, e0, e1);
  sc->ground_version++;
}

/* The overlays every frame shares: charts, captions, cards. */
static void overlays(tsv_frames *f, double t, tsv_scene *sc, double fs)
{
  if (f->charts.n > 0) { /* down the right side, between the north arrow and the scale bar */
    const double w = 0.27 * f->view.width;
    tsv_charts_draw(sc, &f->charts, f->traj, t, f->view.width - w - 0.6 * fs, 4.6 * fs, f->view.width - 0.6 * fs,
                    f->view.height - 5.0 * fs, 0.8 * fs);
  }
  /* the latest caption whose window holds t */
  const double show = f->view.caption_seconds > 0 ? f->view.caption_seconds : 3.0;
  for (int i = f->view.ncaptions - 1; i >= 0; i--)
    if (f->view.caption_t[i] <= t + 1e-9) {
      if (t < f->view.caption_t[i] + show)
        tsv_hud_caption(sc, f->view.caption_text[i], f->view.ncompare > 0); /* the compare legend has the top */
      break;
    }
  if (f->view.ntitle > 0 && t < f->view.title_until)
    tsv_hud_card(sc, f->view.title_lines, f->view.ntitle);
  else if (f->view.nend > 0 && t >= f->view.end_from)
    tsv_hud_card(sc, f->view.end_lines, f->view.nend);
}

/* Several cases on one runway: each aircraft and trail in its colour, a legend naming them. */
static int build_compare(tsv_frames *f, double t, tsv_scene *sc, double fs)
{
  const tsv_view *v = &f->view;
  for (int j = 0; j < v->ncompare; j++) {
    ts_sample s;
    ts_trajectory_at(v->compare_traj[j], t, &s);
    tsv_trail_draw_color(&sc->world, v->compare_traj[j], &s, compare_colors[j % TSV_CHART_CASES]);
  }
  for (int j = 0; j < v->ncompare; j++) {
    ts_sample s;
    ts_trajectory_at(v->compare_traj[j], t, &s);
    tsv_aircraft_draw_tinted(&sc->world, v->compare_model[j], v->compare_outline[j], &s,
                             (compare_colors[j % TSV_CHART_CASES] & 0xffffff00u) | 0xa0u);
  }
  /* legend: colour, name, mass, CG, and each case's state now */
  const double lh = 1.35 * fs, pad = 0.6 * fs;
  char line[TSV_CHART_CASES][100];
  size_t wmax = 0;
  for (int j = 0; j < v->ncompare; j++) {
    ts_sample s;
    ts_trajectory_at(v->compare_traj[j], t, &s);
    char name[TSV_TEXT_BYTES];
    tsv_text_fit(name, sizeof name, v->compare_name[j], 22);
    for (size_t k = ts_utf8_chars(name); k < 22 && strlen(name) + 1 < sizeof name; k++)
      strcat(name, " "); /* pad by characters, not bytes */
    snprintf(line[j], sizeof line[j], "%s %6.0f kg CG %4.1f %%  Vx %5.2f  r %+6.2f  psi %+6.1f",
             name, v->compare_model[j]->mass, 100 * v->compare_model[j]->cg, s.s.vx,
             fabs(s.s.r) < 5e-5 ? 0.0 : s.s.r * 180 / TS_PI, s.s.psi * 180 / TS_PI);
    if (ts_utf8_chars(line[j]) > wmax)
      wmax = ts_utf8_chars(line[j]);
  }
  const double w = tsv_text_width(wmax, fs) + 3.0 * fs, h = (v->ncompare + 1) * lh + 2 * pad;
  const double top = v->height - pad;
  tsv_rect(&sc->screen, pad, top - h, pad + w, top, 0x0d1117c8u);
  tsv_text_add(sc, TSV_SCREEN, 2 * pad, top - pad - fs, fs, TSV_LEFT, 0xf0f3f6ffu,
               "t %6.2f s   (Vx m/s, r deg/s, psi deg)", t);
  for (int j = 0; j < v->ncompare; j++) {
    const double y = top - pad - (j + 2) * lh + 0.3 * fs;
    tsv_rect(&sc->screen, 2 * pad, y, 2 * pad + 1.6 * fs, y + 0.7 * fs, compare_colors[j % TSV_CHART_CASES]);
    tsv_text_add(sc, TSV_SCREEN, 2 * pad + 2.2 * fs, y, fs, TSV_LEFT, 0xd8dee6ffu, "%s", line[j]);
  }
  overlays(f, t, sc, fs);
  return tsv_scene_failed(sc) ? -1 : 0;
}

int tsv_frames_build(tsv_frames *f, double t, tsv_scene *sc)
{
  ts_sample s;
  ts_trajectory_at(f->traj, t, &s);
  sc->cam = tsv_frames_camera(f, &s);
  sc->clear = tsv_ground_clear(f->view.apron);
  if (sc->ground_version == 0)
    build_ground(f, sc);
  tsv_scene_clear_frame(sc);
  sc->world.unit_per_px = f->mpp;
  sc->screen.unit_per_px = 1.0;

  tsv_ground_texts(sc, &f->runway);
  const double fs = tsv_hud_text_px(f->view.height);
  if (f->view.ncompare > 0)
    return build_compare(f, t, sc, fs);
  tsv_trail_draw(&sc->world, f->model, f->traj, &s);
  tsv_aircraft_draw(&sc->world, f->model, f->outline, &s);
  tsv_gear_vectors_draw(sc, &sc->world, f->model, &s, &f->scales, 0.9 * fs);
  tsv_excursion_draw(sc, f->model, f->traj, &s, fs);   /* a gear off an [airport]'s pavement */

  tsv_hud_info info = { f->view.title, f->model, &s, f->scales, f->grid, f->view.speed, f->view.aviation_units };
  tsv_hud_draw(sc, &info);
  overlays(f, t, sc, fs);
  return tsv_scene_failed(sc) ? -1 : 0;
}
