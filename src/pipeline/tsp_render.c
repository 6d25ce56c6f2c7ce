#include "tsp_render.h"

#include <stdio.h>
#include <string.h>
#include <time.h>

#include "tso_frames.h"
#include "tsr_renderer.h"

static double now_s(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* Finishes every sink (normally when rc == 0, else abandoning it). A sink that failed by itself
 * (ffmpeg exiting with an error) gives err: its own words beat ours, unless we were interrupted. */
static int finish_sinks(tso_sink *const *sinks, int n, int rc, char *err, size_t cap)
{
  for (int i = 0; i < n; i++) {
    char why[1200] = "";
    if (sinks[i]->finish(sinks[i], rc == 0, why, sizeof why) == -1 && rc != -2) {
      snprintf(err, cap, "%s", why);
      rc = -1;
    }
  }
  return rc;
}

static void report(const tsp_render_options *o, tso_frames *fp, long rendered, long total, int nsinks,
                   const char *const *names, double t0, int final)
{
  tsp_progress p = { .rendered = rendered, .total = total, .nsinks = nsinks, .elapsed_s = now_s() - t0,
                     .final = final };
  if (fp)
    tso_frames_progress(fp, p.done);
  else
    for (int i = 0; i < nsinks; i++)
      p.done[i] = total;
  for (int i = 0; i < nsinks; i++)
    p.sink_name[i] = names[i];
  o->progress(o->user, &p);
}

int tsp_render(const tsp_show *show, const tsp_render_options *o, tso_sink *const *sinks, int nsinks, char *err,
               size_t cap)
{
  err[0] = '\0';
  if (nsinks > TSP_MAX_SINKS) {
    snprintf(err, cap, "at most %d sinks", TSP_MAX_SINKS);
    return finish_sinks(sinks, nsinks, -1, err, cap);
  }
  const char *names[TSP_MAX_SINKS]; /* the sinks are gone by the final report */
  for (int i = 0; i < nsinks; i++)
    names[i] = sinks[i]->name;
  const tsc_render *rs = &show->cases[0].sc->render;
  tsr_options ro = { rs->width, rs->height, o->backend, o->msaa, 0 };
  tsr_renderer *r = tsr_renderer_create(&ro, err, cap);
  if (!r)
    return finish_sinks(sinks, nsinks, -1, err, cap);
  if (o->info)
    o->info(o->user, tsr_renderer_info(r));
  tso_frames_options fo = { .width = rs->width, .height = rs->height, .threads = o->threads, .nsinks = nsinks };
  for (int i = 0; i < nsinks; i++)
    fo.sinks[i] = sinks[i];
  tso_frames *fp = tso_frames_start(&fo, err, cap);
  if (!fp) {
    tsr_renderer_destroy(r);
    return finish_sinks(sinks, nsinks, -1, err, cap);
  }
  tsp_view pv;
  tsv_frames fb;
  tsp_frames_init(&fb, show, &pv);
  tsv_scene scene;
  tsv_scene_init(&scene);
  const long total = tsp_timeline_frames(&show->timeline);
  const double t0 = now_s();
  double last_shown = t0;
  int rc = 0;
  for (long k = 0; k < total && rc == 0; k++) {
    if (o->interrupted && o->interrupted(o->user)) {
      snprintf(err, cap, "interrupted after %ld frames", k);
      rc = -2;
      break;
    }
    const double t = tsp_timeline_time(&show->timeline, k);
    uint8_t *buf = tso_frames_acquire(fp);
    if (!buf) {
      rc = -1; /* a sink failed; its message comes below */
      break;
    }
    if (tsv_frames_build(&fb, t, &scene) != 0) {
      snprintf(err, cap, "out of memory building frame %ld", k);
      rc = -1;
      break;
    }
    if (tsr_renderer_draw(r, &scene, buf, err, cap) != 0) {
      rc = -1;
      break;
    }
    tso_frames_submit(fp, buf, k, t);
    if (o->progress && now_s() - last_shown > 0.25) {
      last_shown = now_s();
      report(o, fp, k + 1, total, nsinks, names, t0, 0);
    }
  }
  /* the writers always drain (ffmpeg reads until it exits), so join them first */
  char ferr[600] = "";
  int failed_sink = -1;
  if (tso_frames_finish(fp, ferr, sizeof ferr, &failed_sink) != 0) {
    if (rc == 0)
      rc = -1;
    if (!err[0])
      snprintf(err, cap, "%s", ferr);
  }
  tsv_scene_free(&scene);
  tsr_renderer_destroy(r);
  rc = finish_sinks(sinks, nsinks, rc, err, cap);
  if (o->progress && rc == 0)
    report(o, NULL, total, total, nsinks, names, t0, 1);
  return rc;
}
