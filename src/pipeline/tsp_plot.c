#include "tsp_plot.h"

#include <stdio.h>
#include <stdlib.h>

#include "ts_alloc.h"
#include "ts_trajectory.h"
#include "tso_file.h"
#include "tso_png.h"
#include "tsp_run.h"
#include "tsr_renderer.h"
#include "tsv_charts.h"
#include "tsv_frame.h"
#include "tsv_swept.h"

/* A figure: a channel of the field table against time, or the X-Y trajectory (channel NULL). */
typedef struct figure {
  const char *file, *title, *ylabel;
  const char *channel;
} figure;

static const figure figures[] = {
  { "vx", "Longitudinal velocity (paper Fig. 2)", "Vx [m/s]", "vx" },
  { "vy", "Lateral velocity (paper Fig. 3)", "Vy [m/s]", "vy" },
  { "r", "Yaw rate (paper Fig. 4)", "r [deg/s]", "r" },
  { "psi", "Heading (paper Fig. 5)", "psi [deg]", "psi" },
  { "xy", "Trajectory of the CG (paper Fig. 6)", "north X [m]", NULL },
  { "delta", "Nose-wheel steering angle", "delta [deg]", "delta" },
  { "alpha_n", "Slip angle, nose gear", "alpha N [deg]", "alpha_n" },
  { "alpha_l", "Slip angle, left main gear", "alpha L [deg]", "alpha_l" },
  { "alpha_r", "Slip angle, right main gear", "alpha R [deg]", "alpha_r" },
};

void tsp_plot_names(const tsc_scenario *sc, char *buf, size_t cap)
{
  size_t len = 0;
  if (cap == 0)
    return;
  buf[0] = 0;
  const size_t nf = sizeof figures / sizeof figures[0];
  for (size_t f = 0; f <= nf && len < cap; f++) {
    const char *name = f < nf ? figures[f].file : sc->model.pavement ? "swept" : NULL;
    if (name) {
      const int k = snprintf(buf + len, cap - len, "%s%s.png", f ? ", " : "", name);
      len += k > 0 ? (size_t)k : 0;
    }
  }
}

/* One figure drawn and written to its temporary (files[*nfiles]), renamed later with the others. */
static int write_figure(tsr_renderer *r, const tsv_scene *scene, uint8_t *rgba, int w, int h, const char *path,
                        tso_file *files, tso_file **open_files, int *nfiles, char *err, size_t cap)
{
  if (tsr_renderer_draw(r, scene, rgba, err, cap) != 0)
    return -1;
  tso_file *f = &files[*nfiles];
  if (tso_file_open(f, path, err, cap) != 0)
    return -1;
  open_files[(*nfiles)++] = f;
  return tso_png_write_to(f, rgba, w, h, 9, err, cap);
}

int tsp_plot_figures(const tsc_scenario *sc, int n, const char *dir, int w, int h, tsr_backend backend, char *err,
                     size_t cap)
{
  int rc = 0;
  ts_trajectory tr[TSV_PLOT_SERIES] = { { 0 } };
  double *xs[TSV_PLOT_SERIES] = { 0 }, *ys[TSV_PLOT_SERIES] = { 0 };
  uint8_t *rgba = ts_malloc((size_t)w * h * 4);
  tsr_renderer *r = NULL;
  tsv_scene scene;
  tsv_scene_init(&scene);
  /* the figures appear together or not at all: each under its temporary until every one is whole */
  enum { NFILES = sizeof figures / sizeof figures[0] + 1 };
  tso_file *files = ts_calloc(NFILES, sizeof *files), *open_files[NFILES];
  int nfiles = 0;
  if (n < 1 || n > TSV_PLOT_SERIES) {
    snprintf(err, cap, "plot takes 1 to %d scenarios", TSV_PLOT_SERIES);
    rc = -1;
  }
  if (rc == 0 && (!rgba || !files)) {
    snprintf(err, cap, "out of memory for a %dx%d figure", w, h);
    rc = -1;
  }
  if (rc == 0)
    rc = tsp_make_dir(dir, err, cap);
  for (int i = 0; i < n && rc == 0; i++) {
    const int s = ts_trajectory_simulate(&sc[i].model, &tr[i]);
    if (s != 0) {
      snprintf(err, cap, "%s: %s", sc[i].name, s == -1 ? "out of memory holding the trajectory" : "the integration failed");
      rc = -1;
      break;
    }
    xs[i] = ts_malloc(tr[i].n * sizeof(double));
    ys[i] = ts_malloc(tr[i].n * sizeof(double));
    if (!xs[i] || !ys[i]) {
      snprintf(err, cap, "out of memory");
      rc = -1;
    }
  }
  if (rc == 0) {
    tsr_options ro = { w, h, backend, 0, 0 };
    if (!(r = tsr_renderer_create(&ro, err, cap)))
      rc = -1;
  }
  for (size_t f = 0; f < sizeof figures / sizeof figures[0] && rc == 0; f++) {
    const figure *fg = &figures[f];
    const int ch = fg->channel ? ts_field_by_chart(fg->channel) : -1;
    tsv_plot p = { .title = fg->title, .xlabel = ch < 0 ? "east Y [m]" : "t [s]", .ylabel = fg->ylabel, .ns = n,
                   .equal_aspect = ch < 0 };
    for (int i = 0; i < n; i++) {
      for (size_t k = 0; k < tr[i].n; k++) {
        const ts_sample *s = &tr[i].s[k];
        xs[i][k] = ch < 0 ? s->s.y : s->s.t;
        ys[i][k] = ch < 0 ? s->s.x : tsv_channel_display((tsv_channel)ch, s, 0);
      }
      p.s[i] = (tsv_series){ xs[i], ys[i], (int)tr[i].n, tsv_compare_color(i), sc[i].name };
    }
    tsv_plot_build(&scene, &p, w, h);
    char path[4400];
    snprintf(path, sizeof path, "%s/%s.png", dir, fg->file);
    rc = write_figure(r, &scene, rgba, w, h, path, files, open_files, &nfiles, err, cap);
  }
  if (rc == 0 && sc[0].model.pavement) { /* an [airport]: the swept-path plan of every run */
    tsv_swept_run runs[TSV_PLOT_SERIES];
    for (int i = 0; i < n; i++)
      runs[i] = (tsv_swept_run){ &sc[i].model, &sc[i].outline, &tr[i], tsv_compare_color(i), sc[i].name };
    tsv_swept_build(&scene, runs, n, w, h, 1.0);
    char path[4400];
    snprintf(path, sizeof path, "%s/swept.png", dir);
    rc = write_figure(r, &scene, rgba, w, h, path, files, open_files, &nfiles, err, cap);
  }
  if (rc == 0)
    rc = tso_file_commit_all(open_files, nfiles, err, cap); /* it closes every file, either way */
  else
    for (int i = 0; i < nfiles; i++)
      tso_file_abort(open_files[i]); /* no temporary left, no figure replaced */
  ts_free(files);
  tsv_scene_free(&scene);
  tsr_renderer_destroy(r);
  ts_free(rgba);
  for (int i = 0; i < n; i++) {
    ts_trajectory_free(&tr[i]);
    ts_free(xs[i]);
    ts_free(ys[i]);
  }
  return rc;
}
