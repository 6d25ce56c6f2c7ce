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

static void panels(tsv_frames *f, double t, const ts_sample *s, tsv_scene *sc, double fs, const char *caption);

/* earth position of the camera centre that puts the point at (right, fwd) metres in the camera's
 * axes at pixel (px, py) */
static void centre_for(tsv_camera *c, double right, double fwd, double px, double py)
{
  const double r = right - (px - 0.5 * c->w) * c->mpp, fw = fwd - (py - 0.5 * c->h) * c->mpp;
  const double cs = cos(c->up), sn = sin(c->up);
  c->cx = fw * cs - r * sn;
  c->cy = fw * sn + r * cs;
}

/* the overview camera: the whole path of cases j0 .. j1 - 1 (or the one run), runway direction
 * pointing right, inside the area fr = x0, y0, x1, y1 with a margin; at mpp when it is > 0 */
static tsv_camera paths_camera(const tsv_frames *f, int j0, int j1, const double *fr, double mpp)
{
  const tsv_view *v = &f->view;
  double lo_f = 1e300, hi_f = -1e300, lo_r = 1e300, hi_r = -1e300;
  tsv_camera c = { 0, 0, v->runway_heading - 0.5 * TS_PI, 1.0, v->width, v->height };
  for (int j = j0; j < j1; j++) {
    const ts_trajectory *tj = v->ncompare > 0 ? v->compare_traj[j] : f->traj;
    for (size_t i = 0; i < tj->n; i++) {
      double px, py;
      tsv_camera_to_px(&c, tj->s[i].s.x, tj->s[i].s.y, &px, &py);
      lo_r = fmin(lo_r, px); hi_r = fmax(hi_r, px);
      lo_f = fmin(lo_f, py); hi_f = fmax(hi_f, py);
    }
  }
  /* and the pavement the path starts on: the runway's threshold, across its width */
  for (int k = -1; k <= 1; k += 2) {
    double n, e, px, py;
    tsv_runway_point(&f->runway, 0.0, k * 0.5 * TSV_RUNWAY_WIDTH, &n, &e);
    tsv_camera_to_px(&c, n, e, &px, &py);
    lo_r = fmin(lo_r, px); hi_r = fmax(hi_r, px);
    lo_f = fmin(lo_f, py); hi_f = fmax(hi_f, py);
  }
  /* the aircraft's half length and span around the CG path, at least 60 m */
  const double span_r = fmax(hi_r - lo_r + 40.0, 60.0), span_f = fmax(hi_f - lo_f + 40.0, 60.0);
  const double fw = fmax(fr[2] - fr[0], 16.0), fh = fmax(fr[3] - fr[1], 16.0);
  c.mpp = mpp > 0 ? mpp : 1.1 * fmax(span_r / fw, span_f / fh);
  const double mr = 0.5 * (lo_r + hi_r) - 0.5 * v->width, mf = 0.5 * (lo_f + hi_f) - 0.5 * v->height;
  centre_for(&c, mr, mf, 0.5 * (fr[0] + fr[2]), 0.5 * (fr[1] + fr[3]));
  return c;
}

static tsv_camera overview_camera(const tsv_frames *f, const double *fr)
{
  return paths_camera(f, 0, f->view.ncompare > 0 ? f->view.ncompare : 1, fr, 0.0);
}

double tsv_frames_tile_label_px(double fs) { return 2.9 * fs; }

/* the compare grid: the tiles in the free area, each case's camera framing its whole path below the
 * tile's label, all at the largest metres per pixel any of them needs (one scale); returns it */
static double grid_cameras(tsv_frames *f, double fs)
{
  const tsv_view *v = &f->view;
  int rows = 0;
  f->ntiles = tsv_layout_grid(f->free[0], f->free[1], f->free[2], f->free[3], v->ncompare, 0.5 * fs, f->tile,
                              &rows) > 0 ? v->ncompare : 0;
  if (f->ntiles == 0)
    return f->overview.mpp;
  double inner[TSV_TILES_MAX][4], mpp = 0.0;
  for (int j = 0; j < f->ntiles; j++) {
    memcpy(inner[j], f->tile[j], sizeof inner[j]);
    inner[j][3] = fmax(inner[j][1] + 1.0, inner[j][3] - tsv_frames_tile_label_px(fs));
    mpp = fmax(mpp, paths_camera(f, j, j + 1, inner[j], 0.0).mpp);
  }
  for (int j = 0; j < f->ntiles; j++)
    f->tile_cam[j] = paths_camera(f, j, j + 1, inner[j], mpp);
  return mpp;
}

void tsv_frames_init(tsv_frames *f, const ts_model *m, const ts_outline *o, const ts_trajectory *tr,
                     const tsv_view *view)
{
  memset(f, 0, sizeof *f);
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
  /* its designation from its true bearing: the sim's X axis points along [location] heading */
  tsv_runway_number(&f->runway, v->runway_heading + v->x_true_bearing);
  tsv_pavement_runway(&f->runway, m ? m->pavement : NULL);   /* an [airport]'s runway, when it has one */
  if (v->ncompare > 0)
    v->camera = TS_CAMERA_OVERVIEW; /* one camera frames them all */
  for (size_t i = 0; i < tr->n && !f->brakes; i++)
    f->brakes = tr->s[i].brake_cmd[TS_GEAR_LEFT] > 0 || tr->s[i].brake_cmd[TS_GEAR_RIGHT] > 0 ||
                tr->s[i].thrust_reverse > 0;

  /* the charts: the whole run on their axis, the rendered window marked */
  const ts_trajectory *one[1] = { tr };
  double ct0 = tr->s[0].s.t, ct1 = tr->s[tr->n - 1].s.t;
  for (int j = 0; j < v->ncompare; j++)
    ct1 = fmax(ct1, v->compare_traj[j]->s[v->compare_traj[j]->n - 1].s.t);
  if (v->ncompare > 0)
    tsv_charts_init(&f->charts, v->charts, v->ncharts, v->compare_traj, v->ncompare, compare_colors, ct0, ct1,
                    v->aviation_units);
  else
    tsv_charts_init(&f->charts, v->charts, v->ncharts, one, 1, NULL, ct0, ct1, v->aviation_units);
  if (v->chart_t1 > v->chart_t0 && (v->chart_t0 > ct0 + 1e-9 || v->chart_t1 < ct1 - 1e-9)) {
    f->charts.w0 = v->chart_t0;
    f->charts.w1 = v->chart_t1;
  }

  /* a first camera, the panels it gets (with the longest caption), and the free area they leave */
  double whole[4] = { 0, 0, v->width, v->height };
  f->overview = overview_camera(f, whole);
  double view_m = v->camera == TS_CAMERA_OVERVIEW ? f->overview.mpp * v->width : v->view_width;
  double vmax = 1.0, fmax_n = 1e4; /* a straight run has no side force: keep a legible scale */
  for (size_t i = 0; i < tr->n; i++) {
    vmax = fmax(vmax, hypot(tr->s[i].s.vx, tr->s[i].s.vy));
    for (int g = 0; g < TS_GEAR_COUNT; g++)
      fmax_n = fmax(fmax_n, fabs(tr->s[i].fy[g]));
  }
  for (int pass = 0; pass < 2; pass++) {
    f->mpp = view_m / v->width;
    /* the grid is laid in the display unit, so that its label is a round number of it */
    const double unit = v->aviation_units ? TSV_FT : 1.0;
    f->grid = tsv_nice_step(view_m / 14.0 / unit) * unit;
    f->scales.travel_s = tsv_nice_floor(0.12 * view_m / vmax);
    /* a round force per display unit of arrow: "2 kN per ft" against the grid in ft, not 5 kN per m */
    f->scales.n_per_m = tsv_nice_step(fmax_n * unit / (0.12 * view_m)) / unit;
    if (pass == 1)
      break;
    const char *longest = NULL;
    for (int i = 0; i < v->ncaptions; i++)
      if (!longest || ts_utf8_chars(v->caption_text[i]) > ts_utf8_chars(longest))
        longest = v->caption_text[i];
    tsv_scene sc;
    tsv_scene_init(&sc);
    sc.cam = v->camera == TS_CAMERA_OVERVIEW ? f->overview : (tsv_camera){ 0, 0, 0, f->mpp, v->width, v->height };
    tsv_scene_clear_frame(&sc);
    /* measured, not drawn: the layers and texts refuse everything, so nothing is allocated */
    sc.ground.failed = sc.world.failed = sc.screen.failed = sc.text_failed = 1;
    panels(f, tr->s[0].s.t, &tr->s[0], &sc, tsv_hud_text_px(v->width, v->height), longest);
    if (v->ncompare > 0 && v->compare_grid)
      tsv_layout_free_tiles(&sc.layout, &f->free[0], &f->free[1], &f->free[2], &f->free[3]);
    else
      tsv_layout_free(&sc.layout, &f->free[0], &f->free[1], &f->free[2], &f->free[3]);
    tsv_scene_free(&sc);
    f->overview = overview_camera(f, f->free);
    view_m = v->camera == TS_CAMERA_OVERVIEW ? f->overview.mpp * v->width : v->view_width;
    if (v->ncompare > 0 && v->compare_grid)
      view_m = grid_cameras(f, tsv_hud_text_px(v->width, v->height)) * v->width;
  }
}

tsv_camera tsv_frames_camera(const tsv_frames *f, const ts_sample *s)
{
  if (f->ntiles > 0)
    return f->tile_cam[0];
  if (f->view.camera == TS_CAMERA_OVERVIEW)
    return f->overview;
  tsv_camera c = { s->s.x, s->s.y, f->view.camera == TS_CAMERA_FOLLOW ? s->s.psi : 0.0, f->mpp, f->view.width,
                   f->view.height };
  const double cs = cos(c.up), sn = sin(c.up);
  const double fwd = s->s.x * cs + s->s.y * sn, right = -s->s.x * sn + s->s.y * cs;
  centre_for(&c, right, fwd, 0.5 * (f->free[0] + f->free[2]), 0.5 * (f->free[1] + f->free[3]));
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
  for (int j = 0; j < f->ntiles; j++) { /* every tile's view */
    n0 = fmin(n0, f->tile_cam[j].cx); n1 = fmax(n1, f->tile_cam[j].cx);
    e0 = fmin(e0, f->tile_cam[j].cy); e1 = fmax(e1, f->tile_cam[j].cy);
  }
  n0 -= reach; n1 += reach; e0 -= reach; e1 += reach;
  sc->ground.n = 0;
  sc->ground.failed = 0;
  sc->ground.unit_per_px = f->mpp;
  sc->ground.line_scale = tsv_hud_line_scale(f->view.width, f->view.height);
  tsv_pavement_build(&sc->ground, f->model ? f->model->pavement : NULL);   /* an [airport]'s, under the runway */
  tsv_ground_build(&sc->ground, &f->runway, f->view.apron, f->grid, n0, n1, e0, e1);
  sc->ground_version++;
}

/* the compare legend: colour, name, mass, CG, and each case's state now (greyed once it ended) */
static void compare_legend(tsv_frames *f, double t, tsv_scene *sc, double fs0)
{
  const tsv_view *v = &f->view;
  const int av = v->aviation_units;
  char line[TSV_CHART_CASES][160];
  int ended[TSV_CHART_CASES];
  /* the names cut, then the text made smaller, until the legend fits left of the north arrow */
  const double room = v->width - 6.0 * fs0;
  double fs = fs0;
  for (int tries = 0; tries < 12; tries++) {
    const int name_chars = tries < 5 ? 22 - 4 * tries : 6;
    if (tries >= 5)
      fs = fmax(6.0, fs0 * pow(0.9, tries - 4));
    size_t wmax = 0;
    for (int j = 0; j < v->ncompare; j++) {
      ts_sample s;
      ts_trajectory_at(v->compare_traj[j], t, &s);
      ended[j] = t > v->compare_traj[j]->s[v->compare_traj[j]->n - 1].s.t + 1e-9;
      char name[TSV_TEXT_BYTES];
      /* cut in the middle: cases are often one name with a suffix ("..._no_rudder") */
      tsv_text_fit_middle(name, sizeof name, v->compare_name[j], (size_t)name_chars);
      for (size_t k = ts_utf8_chars(name); k < (size_t)name_chars && strlen(name) + 1 < sizeof name; k++)
        strcat(name, " "); /* pad by characters, not bytes */
      snprintf(line[j], sizeof line[j], "%s %6.0f kg CG %4.1f %%  Vx %5.2f  r %+6.2f  psi %+6.1f%s", name,
               v->compare_model[j]->mass, 100 * v->compare_model[j]->cg, av ? s.s.vx / TSV_KT : s.s.vx,
               fabs(s.s.r) < 5e-5 ? 0.0 : s.s.r * 180 / TS_PI, s.s.psi * 180 / TS_PI, ended[j] ? " ended" : "");
      if (ts_utf8_chars(line[j]) > wmax)
        wmax = ts_utf8_chars(line[j]);
    }
    const double lh = 1.35 * fs, pad = 0.6 * fs0;
    /* the swatch, the widest line, and the left margin again on the right */
    const double w = 2.2 * fs + tsv_text_width(wmax, fs) + 2 * pad, h = (v->ncompare + 1) * lh + 2 * pad;
    const double top = v->height - pad;
    if (w > room && tries < 11)
      continue;
    if (!tsv_layout_reserve(&sc->layout, TSV_BOX_PANEL, "compare legend", pad, top - h, pad + w, top))
      return;
    tsv_rect(&sc->screen, pad, top - h, pad + w, top, TSV_PANEL_RGBA);
    tsv_text_add(sc, TSV_SCREEN, 2 * pad, top - pad - fs, fs, TSV_LEFT, 0xf0f3f6ffu,
                 "t %6.2f s   (Vx %s, r deg/s, psi deg)", t, av ? "kt" : "m/s");
    for (int j = 0; j < v->ncompare; j++) {
      const double y = top - pad - (j + 2) * lh + 0.3 * fs;
      const tsv_rgba c = compare_colors[j % TSV_CHART_CASES];
      tsv_rect(&sc->screen, 2 * pad, y, 2 * pad + 1.6 * fs, y + 0.7 * fs, ended[j] ? (c & 0xffffff00u) | 0x60u : c);
      tsv_text_add(sc, TSV_SCREEN, 2 * pad + 2.2 * fs, y, fs, TSV_LEFT, ended[j] ? 0x7d8590ffu : 0xd8dee6ffu, "%s",
                   line[j]);
    }
    return;
  }
}

/* the compare grid's shared clock: the time, once for the frame, and the units of the tiles' values */
static void grid_clock(tsv_frames *f, double t, tsv_scene *sc, double fs)
{
  const int av = f->view.aviation_units;
  char line[96];
  snprintf(line, sizeof line, "t %6.2f s   (Vx %s, r deg/s, psi deg)", t, av ? "kt" : "m/s");
  const double pad = 0.6 * fs, top = f->view.height - pad, h = 1.35 * fs + 2 * pad;
  const double w = tsv_text_width_of(line, fs) + 2 * pad;
  if (!tsv_layout_reserve(&sc->layout, TSV_BOX_PANEL, "clock", pad, top - h, pad + w, top))
    return;
  tsv_rect(&sc->screen, pad, top - h, pad + w, top, TSV_PANEL_RGBA);
  tsv_text_add(sc, TSV_SCREEN, 2 * pad, top - pad - fs, fs, TSV_LEFT, 0xf0f3f6ffu, "%s", line);
}

/* tile j's outline: the case's colour, grey once it has ended (drawn before the cards: under them) */
static void grid_outline(const tsv_frames *f, int j, double t, tsv_scene *sc)
{
  const double *r = f->tile[j];
  const ts_trajectory *tj = f->view.compare_traj[j];
  const tsv_rgba oc = t > tj->s[tj->n - 1].s.t + 1e-9 ? 0x8a919aa0u : (compare_colors[j % TSV_CHART_CASES] & 0xffffff00u) | 0xc0u;
  tsv_rect(&sc->screen, r[0], r[1], r[2], r[1] + 1.5, oc);
  tsv_rect(&sc->screen, r[0], r[3] - 1.5, r[2], r[3], oc);
  tsv_rect(&sc->screen, r[0], r[1], r[0] + 1.5, r[3], oc);
  tsv_rect(&sc->screen, r[2] - 1.5, r[1], r[2], r[3], oc);
}

/* tile j of the grid: its label band (colour, name, mass, CG; its state now,
 * greyed once the case has ended), left out where a card or panel covers the band */
static void grid_tile(tsv_frames *f, int j, double t, tsv_scene *sc, double fs)
{
  const tsv_view *v = &f->view;
  const double *r = f->tile[j], lh = tsv_frames_tile_label_px(fs), pad = 0.35 * fs;
  const ts_trajectory *tj = v->compare_traj[j];
  const int ended = t > tj->s[tj->n - 1].s.t + 1e-9, av = v->aviation_units;
  const tsv_rgba c = compare_colors[j % TSV_CHART_CASES], grey = 0x7d8590ffu;
  tsv_layout_reserve(&sc->layout, TSV_BOX_TILE, "tile", r[0], r[1], r[2], r[3]);
  /* the label band: one line of name, one of values, cut to the tile's width */
  const double ls = fmin(fs, 0.42 * lh), chars = floor((r[2] - r[0] - 2 * pad - 2.2 * ls) / tsv_text_width(1, ls));
  if (chars >= 4 && tsv_layout_hit(&sc->layout, r[0], r[3] - lh, r[2], r[3], TSV_BOX_PANEL | TSV_BOX_CARD) < 0 &&
      tsv_layout_reserve(&sc->layout, TSV_BOX_LABEL, "tile label", r[0], r[3] - lh, r[2], r[3])) {
    ts_sample s;
    ts_trajectory_at(tj, t, &s);
    char name[TSV_TEXT_BYTES], vals[160], fit[160];
    tsv_text_fit_middle(name, sizeof name, v->compare_name[j], (size_t)(ended ? fmax(1.0, chars - 7) : chars));
    snprintf(vals, sizeof vals, "%.0f kg %.1f %%  Vx %.2f r %+.2f psi %+.1f", v->compare_model[j]->mass,
             100 * v->compare_model[j]->cg, av ? s.s.vx / TSV_KT : s.s.vx, fabs(s.s.r) < 5e-5 ? 0.0 : s.s.r * 180 / TS_PI,
             s.s.psi * 180 / TS_PI);
    tsv_rect(&sc->screen, r[0], r[3] - lh, r[2], r[3], TSV_PANEL_RGBA);
    const double y1 = r[3] - pad - ls, y2 = y1 - 1.25 * ls;
    tsv_rect(&sc->screen, r[0] + pad, y1, r[0] + pad + 1.6 * ls, y1 + 0.7 * ls, ended ? (c & 0xffffff00u) | 0x60u : c);
    tsv_text_add(sc, TSV_SCREEN, r[0] + pad + 2.2 * ls, y1, ls, TSV_LEFT, ended ? grey : 0xf0f3f6ffu, "%s%s", name,
                 ended ? "  ended" : "");
    const size_t room = (size_t)floor((r[2] - r[0] - 2 * pad) / tsv_text_width(1, 0.9 * ls));
    if (ts_utf8_chars(vals) > room) /* a narrow tile: the state now before the mass and CG */
      memmove(vals, strstr(vals, "Vx"), strlen(strstr(vals, "Vx")) + 1);
    tsv_text_add(sc, TSV_SCREEN, r[0] + pad, y2, 0.9 * ls, TSV_LEFT, ended ? grey : 0xd8dee6ffu, "%s",
                 tsv_text_fit(fit, sizeof fit, vals, room));
  }
}

/* the vertical room in the column x0..x1 between the panels above and below the middle */
static void column_room(const tsv_layout *l, double x0, double x1, double gap, double *y0, double *y1)
{
  for (int i = 0; i < l->n; i++) {
    const tsv_box *b = &l->box[i];
    if (b->kind != TSV_BOX_PANEL || b->x1 <= x0 || b->x0 >= x1)
      continue;
    if (0.5 * (b->y0 + b->y1) > 0.5 * l->h)
      *y1 = fmin(*y1, b->y0 - gap);
    else
      *y0 = fmax(*y0, b->y1 + gap);
  }
}

/* the panels: HUD or compare legend, compass, charts, then the caption in the free area */
static void panels(tsv_frames *f, double t, const ts_sample *s, tsv_scene *sc, double fs, const char *caption)
{
  const tsv_view *v = &f->view;
  if (v->ncompare > 0) {
    if (v->compare_grid)
      grid_clock(f, t, sc, fs);
    else
      compare_legend(f, t, sc, fs);
    tsv_hud_compass(sc, f->grid, v->aviation_units, v->x_true_bearing);
  } else {
    tsv_hud_info info = { v->title, f->model, s, f->scales, f->grid, v->speed, v->aviation_units, f->brakes,
                          v->stop, v->stop_t, v->stop_distance, v->x_true_bearing };
    tsv_hud_draw(sc, &info);
  }
  if (f->charts.n > 0) { /* down the right side, between the north arrow and the scale bar */
    const double w = 0.27 * v->width, x0 = v->width - w - 0.6 * fs, x1 = v->width - 0.6 * fs;
    double y0 = 0.6 * fs, y1 = v->height - 0.6 * fs;
    column_room(&sc->layout, x0, x1, 0.4 * fs, &y0, &y1);
    if (y1 - y0 > f->charts.n * 3.0 * fs &&
        tsv_layout_reserve(&sc->layout, TSV_BOX_PANEL, "charts", x0, y0, x1, y1))
      tsv_charts_draw(sc, &f->charts, f->traj, t, x0, y0, x1, y1, 0.8 * fs);
  }
  if (caption)
    tsv_hud_caption(sc, caption, 0);
}

/* the caption whose window holds t, then the cards */
static void overlays(tsv_frames *f, double t, double t_card, tsv_scene *sc)
{
  const double show = f->view.caption_seconds > 0 ? f->view.caption_seconds : 3.0;
  for (int i = f->view.ncaptions - 1; i >= 0; i--)
    if (f->view.caption_t[i] <= t + 1e-9) {
      if (t < f->view.caption_t[i] + show)
        tsv_hud_caption(sc, f->view.caption_text[i], 0);
      break;
    }
  if (f->view.ntitle > 0 && t_card < f->view.title_until)
    tsv_hud_card(sc, f->view.title_lines, f->view.ntitle);
  else if (f->view.nend > 0 && t >= f->view.end_from)
    tsv_hud_card(sc, f->view.end_lines, f->view.nend);
}

/* the stop point: a bar across the path where the aircraft comes to rest, reserved as a mark so
 * that labels keep off it (the label itself is placed by stop_label, once the gear's marks are in) */
static void stop_bar(tsv_frames *f, tsv_scene *sc, double b[4])
{
  ts_sample s;
  ts_trajectory_at(f->traj, f->view.stop_t, &s);
  const double half = 0.5 * TSV_RUNWAY_WIDTH, cs = cos(s.s.psi), sn = sin(s.s.psi);
  const double n0 = s.s.x + half * sn, e0 = s.s.y - half * cs, n1 = s.s.x - half * sn, e1 = s.s.y + half * cs;
  tsv_stroke(&sc->world, e0, n0, e1, n1, 4.0, TSV_COLOR_STOP);
  tsv_stroke(&sc->world, s.s.y, s.s.x, s.s.y + 6.0 * f->mpp * sn, s.s.x + 6.0 * f->mpp * cs, 2.0, TSV_COLOR_STOP);
  /* b: the bar's ends on the screen */
  tsv_camera_to_px(&sc->cam, n0, e0, &b[0], &b[1]);
  tsv_camera_to_px(&sc->cam, n1, e1, &b[2], &b[3]);
  tsv_layout_reserve(&sc->layout, TSV_BOX_MARK, "stop bar", fmin(b[0], b[2]) - 2.5, fmin(b[1], b[3]) - 2.5,
                     fmax(b[0], b[2]) + 2.5, fmax(b[1], b[3]) + 2.5);
}

/* a candidate lower-left corner for a bw x bh box whose side faces (px, py) from gap pixels away
 * in the direction (ux, uy) */
static void beside(double px, double py, double ux, double uy, double gap, double bw, double bh, double *x, double *y)
{
  const double ext = 0.5 * (bw * fabs(ux) + bh * fabs(uy)); /* the box's half size along u */
  *x = px + (gap + ext) * ux - 0.5 * bw;
  *y = py + (gap + ext) * uy - 0.5 * bh;
}

/* "stop" on a dark backing (red text on the runway or grass reads poorly), through the layout: beyond
 * either end of the bar, then beside it from its ends inwards (between the bar's end and the wing
 * tip), then in rings about its middle, each a label height further out: the first place clear of
 * the bar, the gear's rings and arrows and the aircraft */
static void stop_label(tsv_frames *f, tsv_scene *sc, const double b[4], double fs)
{
  ts_sample s;
  ts_trajectory_at(f->traj, f->view.stop_t, &s);
  const char *txt = "stop"; /* its distance and time are in the telemetry panel */
  const double ls = 0.9 * fs, tw = tsv_text_width_of(txt, ls), bw = tw + 0.5 * ls, bh = 1.3 * ls;
  const double xc = 0.5 * (b[0] + b[2]), yc = 0.5 * (b[1] + b[3]);
  double fx, fy; /* the direction of travel on the screen, and the bar's, its right end first */
  tsv_camera_to_px(&sc->cam, s.s.x + cos(s.s.psi), s.s.y + sin(s.s.psi), &fx, &fy);
  fx -= xc;
  fy -= yc;
  const double fl = hypot(fx, fy);
  fx = fl > 0 ? fx / fl : 1.0;
  fy = fl > 0 ? fy / fl : 0.0;
  double bx = fy, by = -fx;
  if (bx < 0 || (bx == 0 && by < 0)) {
    bx = -bx;
    by = -by;
  }
  const double hb = 0.5 * hypot(b[2] - b[0], b[3] - b[1]), gap = 5.0;
  enum { ALONG = 6, RINGS = 6, NC = 2 + 4 * ALONG + 8 * RINGS };
  double xs[NC], ys[NC];
  int nc = 0;
  for (int e = 1; e >= -1; e -= 2) /* beyond the ends */
    beside(xc + e * hb * bx, yc + e * hb * by, e * bx, e * by, gap, bw, bh, &xs[nc], &ys[nc]), nc++;
  for (int k = 0; k < ALONG; k++) /* beside the bar, ahead of it then behind, from its ends inwards */
    for (int e = 1; e >= -1; e -= 2)
      for (int side = 1; side >= -1; side -= 2) {
        const double a = e * (hb - 0.5 * bw * fabs(bx) - 0.5 * bh * fabs(by) - k * 0.12 * hb);
        beside(xc + a * bx, yc + a * by, side * fx, side * fy, 4.0, bw, bh, &xs[nc], &ys[nc]);
        nc++;
      }
  static const double dir[8][2] = { { 1, 0 }, { -1, 0 }, { 0, 1 }, { 0.7071, 0.7071 }, { -0.7071, 0.7071 },
                                    { 0.7071, -0.7071 }, { -0.7071, -0.7071 }, { 0, -1 } };
  for (int k = 0; k < RINGS; k++) /* rings: along the bar, along the travel (dir[][1]) */
    for (int d = 0; d < 8; d++)
      beside(xc, yc, dir[d][0] * bx + dir[d][1] * fx, dir[d][0] * by + dir[d][1] * fy,
             (d < 2 ? hb : 0.0) + gap + (k + 1) * 1.2 * bh, bw, bh, &xs[nc], &ys[nc]), nc++;
  const int at = tsv_layout_place(&sc->layout, "stop label", xs, ys, nc, bw, bh);
  if (at < 0)
    return;
  tsv_rect(&sc->screen, xs[at], ys[at], xs[at] + bw, ys[at] + bh, TSV_PANEL_RGBA);
  tsv_text_add(sc, TSV_SCREEN, xs[at] + 0.25 * ls, ys[at] + 0.38 * ls, ls, TSV_LEFT, TSV_COLOR_STOP, "%s", txt);
}

/* the compare grid's frame after the panels: the tiles (labels, aircraft boxes), captions and cards,
 * then each case's trail and aircraft in the world layer, as its tile's part */
static int grid_build(tsv_frames *f, double t, double t_card, tsv_scene *sc, double fs)
{
  const tsv_view *v = &f->view;
  for (int j = 0; j < f->ntiles; j++) { /* the aircraft's boxes first: the cards keep clear of them */
    ts_sample sj;
    ts_trajectory_at(v->compare_traj[j], t, &sj);
    double b[4];
    tsv_aircraft_box(&f->tile_cam[j], v->compare_model[j], v->compare_outline[j], &sj, b);
    tsv_layout_reserve(&sc->layout, TSV_BOX_AIRCRAFT, "aircraft", b[0], b[1], b[2], b[3]);
    grid_outline(f, j, t, sc);
  }
  overlays(f, t, t_card, sc);
  for (int j = 0; j < f->ntiles; j++)
    grid_tile(f, j, t, sc, fs);
  for (int j = 0; j < f->ntiles; j++) {
    const ts_trajectory *tj = v->compare_traj[j];
    ts_sample sj;
    ts_trajectory_at(tj, t, &sj);
    const int ended = t > tj->s[tj->n - 1].s.t + 1e-9;
    const size_t w0 = sc->world.n;
    tsv_trail_draw_color(&sc->world, tj, &sj, compare_colors[j % TSV_CHART_CASES]);
    tsv_aircraft_draw_tinted(&sc->world, v->compare_model[j], v->compare_outline[j], &sj,
                             ended ? 0x8a919a90u : (compare_colors[j % TSV_CHART_CASES] & 0xffffff00u) | 0xa0u);
    const double *r = f->tile[j];
    sc->tile[j] = (tsv_tile){ f->tile_cam[j], (int)floor(r[0] + 0.5), (int)floor(r[1] + 0.5), (int)floor(r[2] + 0.5),
                              (int)floor(r[3] + 0.5), w0, sc->world.n };
  }
  sc->ntiles = f->ntiles;
  return tsv_scene_failed(sc) ? -1 : 0;
}

int tsv_frames_build(tsv_frames *f, double t, tsv_scene *sc)
{
  const double t_card = t; /* the cards go by the frame's own time; the scene may hold */
  if (f->view.hold && t < f->view.hold_until)
    t = f->view.hold_until;
  ts_sample s;
  ts_trajectory_at(f->traj, t, &s);
  sc->cam = tsv_frames_camera(f, &s);
  sc->clear = tsv_ground_clear(f->view.apron);
  if (sc->ground_version == 0)
    build_ground(f, sc);
  tsv_scene_clear_frame(sc);
  sc->world.unit_per_px = f->mpp;
  sc->screen.unit_per_px = 1.0;
  sc->world.line_scale = sc->screen.line_scale = tsv_hud_line_scale(f->view.width, f->view.height);

  tsv_ground_texts(sc, &f->runway);
  const double fs = tsv_hud_text_px(f->view.width, f->view.height);
  panels(f, t, &s, sc, fs, NULL);
  const tsv_view *v = &f->view;
  if (f->ntiles > 0)
    return grid_build(f, t, t_card, sc, fs);
  /* the aircraft's boxes first: the cards keep clear of them where the free area allows */
  for (int j = 0; j < (v->ncompare > 0 ? v->ncompare : 1); j++) {
    ts_sample sj = s;
    if (v->ncompare > 0)
      ts_trajectory_at(v->compare_traj[j], t, &sj);
    double b[4];
    tsv_aircraft_box(&sc->cam, v->ncompare > 0 ? v->compare_model[j] : f->model,
                     v->ncompare > 0 ? v->compare_outline[j] : f->outline, &sj, b);
    tsv_layout_reserve(&sc->layout, TSV_BOX_AIRCRAFT, "aircraft", b[0], b[1], b[2], b[3]);
  }
  overlays(f, t, t_card, sc);
  if (v->ncompare > 0) {
    for (int j = 0; j < v->ncompare; j++) {
      ts_sample sj;
      ts_trajectory_at(v->compare_traj[j], t, &sj);
      tsv_trail_draw_color(&sc->world, v->compare_traj[j], &sj, compare_colors[j % TSV_CHART_CASES]);
    }
    for (int j = 0; j < v->ncompare; j++) {
      ts_sample sj;
      ts_trajectory_at(v->compare_traj[j], t, &sj);
      const int ended = t > v->compare_traj[j]->s[v->compare_traj[j]->n - 1].s.t + 1e-9;
      tsv_aircraft_draw_tinted(&sc->world, v->compare_model[j], v->compare_outline[j], &sj,
                               ended ? 0x8a919a90u : (compare_colors[j % TSV_CHART_CASES] & 0xffffff00u) | 0xa0u);
    }
    return tsv_scene_failed(sc) ? -1 : 0;
  }
  double bar[4];
  if (v->stop)
    stop_bar(f, sc, bar);
  tsv_trail_draw(&sc->world, f->model, f->traj, &s);
  tsv_aircraft_draw(&sc->world, f->model, f->outline, &s);
  tsv_gear_vectors_draw(sc, &sc->world, f->model, &s, &f->scales, 0.9 * fs);
  tsv_excursion_min_draw(sc, f->model, f->traj, s.s.t, fs, f->view.aviation_units);   /* the least margin so far, on an [airport] */
  if (v->stop)
    stop_label(f, sc, bar, fs);
  tsv_excursion_draw(sc, f->model, f->traj, &s, fs);   /* a gear off the pavement */
  return tsv_scene_failed(sc) ? -1 : 0;
}
