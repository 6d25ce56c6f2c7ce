#include "tsv_frame.h"

#include <math.h>

#include "tsv_hud.h"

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

  /* overview: the whole path, runway direction pointing right, 15 % margin, at least 60 m */
  double lo_f = 1e300, hi_f = -1e300, lo_r = 1e300, hi_r = -1e300;
  tsv_camera c = { 0, 0, v->runway_heading - 0.5 * TS_PI, 1.0, v->width, v->height };
  for (size_t i = 0; i < tr->n; i++) {
    double px, py;
    tsv_camera_to_px(&c, tr->s[i].s.x, tr->s[i].s.y, &px, &py);
    lo_r = fmin(lo_r, px); hi_r = fmax(hi_r, px);
    lo_f = fmin(lo_f, py); hi_f = fmax(hi_f, py);
  }
  const double span_r = fmax(hi_r - lo_r + 40.0, 60.0), span_f = fmax(hi_f - lo_f + 40.0, 60.0);
  c.mpp = 1.15 * fmax(span_r / v->width, span_f / v->height);
  /* centre: the box middle, back in earth axes */
  const double mr = 0.5 * (lo_r + hi_r) - 0.5 * v->width, mf = 0.5 * (lo_f + hi_f) - 0.5 * v->height;
  const double cs = cos(c.up), sn = sin(c.up);
  c.cx = mf * cs - mr * sn;
  c.cy = mf * sn + mr * cs;
  f->overview = c;

  const double view_m = v->camera == TSV_CAM_OVERVIEW ? c.mpp * v->width : v->view_width;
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
  tsv_charts_init(&f->charts, v->charts, v->ncharts, tr, ct0, ct1);
  f->scales.n_per_m = tsv_nice_step(fmax_n / (0.12 * view_m));
}

tsv_camera tsv_frames_camera(const tsv_frames *f, const ts_sample *s)
{
  if (f->view.camera == TSV_CAM_OVERVIEW)
    return f->overview;
  tsv_camera c = { s->s.x, s->s.y, f->view.camera == TSV_CAM_FOLLOW ? s->s.psi : 0.0, f->mpp, f->view.width,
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
  if (f->view.camera == TSV_CAM_OVERVIEW) {
    n0 = n1 = f->overview.cx;
    e0 = e1 = f->overview.cy;
  }
  n0 -= reach; n1 += reach; e0 -= reach; e1 += reach;
  sc->ground.n = 0;
  sc->ground.failed = 0;
  sc->ground.unit_per_px = f->mpp;
  tsv_ground_build(&sc->ground, &f->runway, f->view.apron, f->grid, n0, n1, e0, e1);
  sc->ground_version++;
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
  tsv_trail_draw(&sc->world, f->model, f->traj, &s);
  tsv_aircraft_draw(&sc->world, f->model, f->outline, &s);
  const double fs = tsv_hud_text_px(f->view.height);
  tsv_gear_vectors_draw(sc, &sc->world, f->model, &s, &f->scales, 0.9 * fs);

  tsv_hud_info info = { f->view.title, f->model, &s,
                        ts_schedule_eval(&f->model->ctl.throttle_left, t),
                        ts_schedule_eval(&f->model->ctl.throttle_right, t), f->scales, f->grid, f->view.speed,
                        f->view.aviation_units };
  tsv_hud_draw(sc, &info);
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
        tsv_hud_caption(sc, f->view.caption_text[i]);
      break;
    }
  if (f->view.ntitle > 0 && t < f->view.title_until)
    tsv_hud_card(sc, f->view.title_lines, f->view.ntitle);
  else if (f->view.nend > 0 && t >= f->view.end_from)
    tsv_hud_card(sc, f->view.end_lines, f->view.nend);
  return tsv_scene_failed(sc) ? -1 : 0;
}
