#include "tsp_show.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ts_pilot.h"

tsp_show tsp_show_one(const tsc_scenario *sc, const ts_trajectory *tr, const ts_stats *st)
{
  tsp_show s = { .name = sc->name, .ncases = 1 };
  s.cases[0] = (tsp_case){ sc, tr, st };
  s.timeline = (tsp_timeline){ 0.0, sc->model.duration, sc->render.fps, 1.0, 0.0 };
  return s;
}

/* The title card: the scenario's set-up. */
static int title_lines(const tsc_scenario *sc, int aviation, char (*l)[TSV_TEXT_BYTES])
{
  const ts_model *m = &sc->model;
  int n = 0;
  tsv_text_fit(l[n++], TSV_TEXT_BYTES, sc->name, 60);
  if (sc->description[0]) /* the card cuts it further to its width, with an ellipsis */
    tsv_text_fit(l[n++], TSV_TEXT_BYTES, sc->description, 120);
  char craft[TSV_TEXT_BYTES], engine[TSV_TEXT_BYTES]; /* cut by characters: these are UTF-8 */
  snprintf(l[n++], TSV_TEXT_BYTES, "%s, %s", tsv_text_fit(craft, sizeof craft, sc->aircraft.name, 50),
           tsv_text_fit(engine, sizeof engine, sc->aircraft.engine, 40));
  snprintf(l[n++], TSV_TEXT_BYTES, "mass %.0f kg   CG %.1f %% MAC   flaps %s", m->mass, 100 * m->cg,
           m->flaps == TS_FLAPS_CONF1F ? "1+F" : "clean");
  if (m->pilot) { /* a [pilot] drives: its path and speeds, not the [controls] schedules it overrides */
    const ts_pilot *p = m->pilot;
    double vlo = INFINITY, vhi = 0;
    for (int i = 0; i < p->speed.n; i++) {
      vlo = fmin(vlo, p->speed.v[i]);
      vhi = fmax(vhi, p->speed.v[i]);
    }
    const double k = aviation ? 1.0 / TSV_KT : 1.0;
    const char *u = aviation ? "kt" : "m/s";
    if (p->speed.n > 0 && vhi - vlo > 1e-9)
      snprintf(l[n++], TSV_TEXT_BYTES, "pilot: a %.0f m path at %.1f to %.1f %s", p->s[p->n - 1], vlo * k, vhi * k, u);
    else if (p->speed.n > 0)
      snprintf(l[n++], TSV_TEXT_BYTES, "pilot: a %.0f m path at %.1f %s", p->s[p->n - 1], vlo * k, u);
    else
      snprintf(l[n++], TSV_TEXT_BYTES, "pilot: a %.0f m path", p->s[p->n - 1]);
    snprintf(l[n++], TSV_TEXT_BYTES, "steering with the %s, thrust up to %.0f %%",
             p->steer_with == TS_STEER_WITH_NOSE_WHEEL ? "nose wheel" : "tiller", 100 * p->throttle_max);
    if (aviation)
      snprintf(l[n++], TSV_TEXT_BYTES, "from %.1f kt, %g s", m->initial.vx / TSV_KT, m->duration);
    else
      snprintf(l[n++], TSV_TEXT_BYTES, "from %.1f m/s, %g s", m->initial.vx, m->duration);
    return n;
  }
  const ts_schedule *tl = &m->ctl.throttle_left, *trr = &m->ctl.throttle_right;
  if (tl->n == 1 && trr->n == 1)
    snprintf(l[n++], TSV_TEXT_BYTES, "thrust %.1f %% left, %.1f %% right (of maximum)", 100 * tl->v[0], 100 * trr->v[0]);
  else
    snprintf(l[n++], TSV_TEXT_BYTES, "thrust: a schedule (%d and %d points)", tl->n, trr->n);
  /* the schedule that steers: the tiller's when the command is the tiller law */
  const ts_schedule *sched = m->ctl.steer_tiller ? &m->ctl.tiller : &m->ctl.steering;
  char steer[96];
  snprintf(steer, sizeof steer, "%s (s:deg)", m->ctl.steer_tiller ? "tiller" : "steering");
  for (int i = 0; i < sched->n; i++) {
    char pt[32];
    snprintf(pt, sizeof pt, "%s %g:%g", i ? "," : "", sched->t[i], sched->v[i] * 180.0 / TS_PI);
    if (strlen(steer) + strlen(pt) + 4 >= sizeof steer) {
      strcat(steer, " ...");
      break;
    }
    strcat(steer, pt);
  }
  snprintf(l[n++], TSV_TEXT_BYTES, "%s", steer);
  if (aviation)
    snprintf(l[n++], TSV_TEXT_BYTES, "from %.1f kt, %g s", m->initial.vx / TSV_KT, m->duration);
  else
    snprintf(l[n++], TSV_TEXT_BYTES, "from %.1f m/s, %g s", m->initial.vx, m->duration);
  return n;
}

/* The end card: the run's key figures, speeds and distances in the display units; the final
 * heading true, as the telemetry shows it (x_true_bearing: the true bearing of the sim's X axis,
 * 0 without a [location]) [rad]. */
static int end_lines(const ts_stats *st, int aviation, double x_true_bearing, char (*l)[TSV_TEXT_BYTES])
{
  const double d = 180.0 / TS_PI;
  const ts_state *s = &st->last.s;
  const double v = aviation ? 1.0 / TSV_KT : 1.0, x = aviation ? 1.0 / TSV_FT : 1.0;
  const char *vu = aviation ? "kt" : "m/s", *xu = aviation ? "ft" : "m";
  int n = 0;
  snprintf(l[n++], TSV_TEXT_BYTES, "summary");
  snprintf(l[n++], TSV_TEXT_BYTES, "peak yaw rate %.2f deg/s   peak |Vy| %.3f %s", st->peak[TS_F_r] * d,
           st->peak[TS_F_vy] * v, vu);
  snprintf(l[n++], TSV_TEXT_BYTES, "peak heading change %.1f deg", st->peak[TS_F_psi] * d);
  snprintf(l[n++], TSV_TEXT_BYTES, "slip peaks: nose %.1f, left %.1f, right %.1f deg", st->peak[TS_F_alpha_n] * d,
           st->peak[TS_F_alpha_l] * d, st->peak[TS_F_alpha_r] * d);
  snprintf(l[n++], TSV_TEXT_BYTES, "at %.1f s: x %.1f %s, y %.1f %s, heading %.1f deg, Vx %.2f %s", s->t, s->x * x, xu,
           s->y * x, xu, fmod(fmod((s->psi + x_true_bearing) * d, 360.0) + 360.0, 360.0), s->vx * v, vu);
  if (st->t_stop >= 0)
    snprintf(l[n++], TSV_TEXT_BYTES, "came to rest at %.1f s, %.0f %s from the start", st->t_stop,
             st->stop_distance * x, xu);
  return n;
}

void tsp_view_of(tsp_view *pv, const tsp_show *show)
{
  memset(pv, 0, sizeof *pv);
  const tsc_scenario *sc = show->cases[0].sc;
  const tsc_render *r = &sc->render;
  const tsp_look *look = &show->look;
  tsv_view *v = &pv->view;
  v->width = r->width;
  v->height = r->height;
  v->camera = r->camera;
  v->view_width = r->view_width;
  v->apron = r->surroundings == TSC_SURROUND_APRON;
  v->runway_length = r->runway_length;
  v->runway_heading = r->runway_heading;
  v->x_true_bearing = sc->has_location ? sc->location_heading : 0.0; /* the north arrow points to true north */
  v->threshold_behind = r->threshold_behind;
  v->title = show->name;
  v->ncaptions = sc->ncaptions;
  v->caption_t = sc->caption_t;
  v->caption_text = sc->caption_text;
  v->caption_seconds = TSC_CAPTION_SECONDS;
  v->speed = tsp_timeline_speed(&show->timeline);
  v->aviation_units = look->aviation_units;
  v->ncharts = r->ncharts < TSV_CHART_MAX ? r->ncharts : TSV_CHART_MAX;
  for (int i = 0; i < v->ncharts; i++)
    v->charts[i] = r->charts[i];
  if (v->ncharts > 0) {
    v->chart_t0 = show->timeline.start;
    v->chart_t1 = show->timeline.end;
  }
  const double speed = tsp_timeline_speed(&show->timeline);
  const double title_s = look->title_card_s;
  if (show->ncases > 1) {
    v->ncompare = show->ncases;
    for (int j = 0; j < show->ncases; j++) {
      pv->traj[j] = show->cases[j].traj;
      pv->model[j] = &show->cases[j].sc->model;
      pv->outline[j] = &show->cases[j].sc->outline;
      pv->name[j] = show->cases[j].sc->name;
    }
    v->compare_traj = pv->traj;
    v->compare_model = pv->model;
    v->compare_outline = pv->outline;
    v->compare_name = pv->name;
    v->compare_grid = look->compare_grid;
    if (title_s > 0) {
      int n = 0;
      snprintf(pv->title[n++], TSV_TEXT_BYTES, "compare: %d cases", show->ncases);
      for (int j = 0; j < show->ncases && n < 8; j++) {
        char name[TSV_TEXT_BYTES];
        snprintf(pv->title[n++], TSV_TEXT_BYTES, "%s: %.0f kg, CG %.1f %% MAC",
                 tsv_text_fit(name, sizeof name, pv->name[j], 40), pv->model[j]->mass, 100 * pv->model[j]->cg);
      }
      v->ntitle = n;
    }
  } else if (title_s > 0) {
    v->ntitle = title_lines(sc, look->aviation_units, pv->title);
  }
  if (v->ntitle > 0) {
    v->title_lines = (const char (*)[TSV_TEXT_BYTES])pv->title;
    v->title_until = show->timeline.start + title_s * speed; /* video seconds -> simulated */
  }
  if (show->timeline.lead > 0) { /* frames of their own before the window: the card on them only */
    v->hold = 1;
    v->hold_until = show->timeline.start;
    if (v->ntitle > 0)
      v->title_until = show->timeline.start;
  }
  if (show->ncases == 1 && show->cases[0].stats && show->cases[0].stats->t_stop >= 0) {
    v->stop = 1; /* the stop point marked, as the summary has it */
    v->stop_t = show->cases[0].stats->t_stop;
    v->stop_distance = show->cases[0].stats->stop_distance;
  }
  if (look->end_card_s > 0 && show->ncases == 1 && show->cases[0].stats) {
    v->nend = end_lines(show->cases[0].stats, look->aviation_units, v->x_true_bearing, pv->ending);
    v->end_lines = (const char (*)[TSV_TEXT_BYTES])pv->ending;
    v->end_from = show->timeline.end - look->end_card_s * speed;
  }
}

void tsp_frames_init(tsv_frames *f, const tsp_show *show, tsp_view *v)
{
  tsp_view_of(v, show);
  const tsp_case *c = &show->cases[0];
  tsv_frames_init(f, &c->sc->model, &c->sc->outline, c->traj, &v->view);
}
