/* taxisim plot: figures like the paper's Figs 2-6, each case a labelled line, as PNG files. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli.h"
#include "ts_trajectory.h"
#include "tsc_scenario.h"
#include "tso_png.h"
#include "tsr_renderer.h"
#include "tsv_charts.h"
#include "tsv_frame.h"
#include "tsv_plot.h"

void cli_plot_help(void)
{
  printf("usage: taxisim plot SCENARIO... -o DIR [--width W] [--height H] [--backend NAME] [--assets DIR]\n"
         "\n"
         "Simulates each scenario (up to 6) and writes figures like the paper's, one line per case:\n"
         "  DIR/vx.png (Fig. 2), vy.png (Fig. 3), r.png (Fig. 4), psi.png (Fig. 5), xy.png (Fig. 6),\n"
         "  delta.png, alpha_n.png, alpha_l.png, alpha_r.png (slip angle per gear)\n"
         "with axis titles and units, ticks, grid and a legend. Default size 1600x1000 px.\n"
         "Exit status: 0 ok, 1 runtime failure, 2 bad usage or input.\n");
}

typedef struct figure {
  const char *file, *title, *ylabel;
  int channel;          /* tsv_channel, or -1 for the X-Y trajectory */
} figure;

static const figure figures[] = {
  { "vx", "Longitudinal velocity (paper Fig. 2)", "Vx [m/s]", TSV_CH_VX },
  { "vy", "Lateral velocity (paper Fig. 3)", "Vy [m/s]", TSV_CH_VY },
  { "r", "Yaw rate (paper Fig. 4)", "r [deg/s]", TSV_CH_R },
  { "psi", "Heading (paper Fig. 5)", "psi [deg]", TSV_CH_PSI },
  { "xy", "Trajectory of the CG (paper Fig. 6)", "north X [m]", -1 },
  { "delta", "Nose-wheel steering angle", "delta [deg]", TSV_CH_DELTA },
  { "alpha_n", "Slip angle, nose gear", "alpha N [deg]", TSV_CH_ALPHA_N },
  { "alpha_l", "Slip angle, left main gear", "alpha L [deg]", TSV_CH_ALPHA_L },
  { "alpha_r", "Slip angle, right main gear", "alpha R [deg]", TSV_CH_ALPHA_R },
};

int cli_plot(int argc, char **argv)
{
  const char *out = NULL, *assets = NULL, *backend_name = NULL, *paths[TSV_PLOT_SERIES];
  int n = 0, w = 1600, h = 1000;
  for (int i = 1; i < argc; i++) {
    const char *o = argv[i];
    if (strcmp(o, "-h") == 0 || strcmp(o, "--help") == 0) {
      cli_plot_help();
      return CLI_OK;
    }
    if (strcmp(o, "-o") == 0 || strcmp(o, "--assets") == 0 || strcmp(o, "--backend") == 0 || strcmp(o, "--width") == 0
        || strcmp(o, "--height") == 0) {
      if (i + 1 >= argc) {
        fprintf(stderr, "taxisim plot: option '%s' needs a value\n", o);
        return CLI_USAGE;
      }
      const char *v = argv[++i];
      if (strcmp(o, "-o") == 0) out = v;
      else if (strcmp(o, "--assets") == 0) assets = v;
      else if (strcmp(o, "--backend") == 0) backend_name = v;
      else {
        char *end = NULL;
        const long x = strtol(v, &end, 10);
        if (end == v || *end || x < 160 || x > 7680) {
          fprintf(stderr, "taxisim plot: %s %s: a whole number of pixels from 160 to 7680\n", o, v);
          return CLI_USAGE;
        }
        if (strcmp(o, "--width") == 0) w = (int)x;
        else h = (int)x;
      }
    } else if (o[0] == '-' && o[1]) {
      fprintf(stderr, "taxisim plot: unknown option '%s'; see 'taxisim help plot'\n", o);
      return CLI_USAGE;
    } else if (n == TSV_PLOT_SERIES) {
      fprintf(stderr, "taxisim plot: at most %d scenarios\n", TSV_PLOT_SERIES);
      return CLI_USAGE;
    } else {
      paths[n++] = o;
    }
  }
  if (!out || n == 0) {
    fprintf(stderr, "usage: taxisim plot SCENARIO... -o DIR\n");
    return CLI_USAGE;
  }
  tsr_backend backend = TSR_BACKEND_OSMESA;
  char err[4600];
  if (backend_name) {
    const int b = tsr_backend_from_name(backend_name);
    if (b < 0) {
      fprintf(stderr, "taxisim plot: --backend %s: unknown backend; use osmesa or egl\n", backend_name);
      return CLI_USAGE;
    }
    backend = (tsr_backend)b;
  } else if (tsr_backend_default(&backend, err, sizeof err) != 0) {
    fprintf(stderr, "taxisim plot: %s\n", err);
    return CLI_USAGE;
  }
  static tsc_scenario sc[TSV_PLOT_SERIES];
  for (int i = 0; i < n; i++) {
    tsc_error e;
    if (tsc_scenario_load(paths[i], assets, &sc[i], &e) != 0) {
      fprintf(stderr, "taxisim: %s\n", e.msg);
      return CLI_USAGE;
    }
  }
  int rc = CLI_OK;
  ts_trajectory tr[TSV_PLOT_SERIES] = { { 0 } };
  double *xs[TSV_PLOT_SERIES] = { 0 }, *ys[TSV_PLOT_SERIES] = { 0 };
  uint8_t *rgba = malloc((size_t)w * h * 4);
  tsr_renderer *r = NULL;
  tsv_scene scene;
  tsv_scene_init(&scene);
  if (mkdir(out, 0777) != 0 && errno != EEXIST) {
    fprintf(stderr, "taxisim plot: %s: cannot create the folder: %s\n", out, strerror(errno));
    rc = CLI_RUNTIME;
    goto done;
  }
  for (int i = 0; i < n && rc == CLI_OK; i++) {
    if (ts_trajectory_simulate(&sc[i].model, &tr[i]) != 0) {
      fprintf(stderr, "taxisim: %s: the simulation failed\n", sc[i].name);
      rc = CLI_RUNTIME;
    }
    xs[i] = malloc(tr[i].n * sizeof(double));
    ys[i] = malloc(tr[i].n * sizeof(double));
    if (!xs[i] || !ys[i] || !rgba) {
      fprintf(stderr, "taxisim plot: out of memory\n");
      rc = CLI_RUNTIME;
    }
  }
  if (rc == CLI_OK) {
    tsr_options ro = { w, h, backend, 0, 0 };
    r = tsr_renderer_create(&ro, err, sizeof err);
    if (!r) {
      fprintf(stderr, "taxisim plot: %s\n", err);
      rc = CLI_RUNTIME;
    }
  }
  for (size_t f = 0; f < sizeof figures / sizeof figures[0] && rc == CLI_OK; f++) {
    const figure *fg = &figures[f];
    tsv_plot p = { fg->title, fg->channel < 0 ? "east Y [m]" : "t [s]", fg->ylabel, { { 0 } }, n, fg->channel < 0 };
    for (int i = 0; i < n; i++) {
      for (size_t k = 0; k < tr[i].n; k++) {
        const ts_sample *s = &tr[i].s[k];
        xs[i][k] = fg->channel < 0 ? s->s.y : s->s.t;
        ys[i][k] = fg->channel < 0 ? s->s.x : tsv_channel_value((tsv_channel)fg->channel, s);
      }
      p.s[i] = (tsv_series){ xs[i], ys[i], (int)tr[i].n, tsv_compare_color(i), sc[i].name };
    }
    tsv_plot_build(&scene, &p, w, h);
    char path[4400];
    snprintf(path, sizeof path, "%s/%s.png", out, fg->file);
    if (tsr_renderer_draw(r, &scene, rgba, err, sizeof err) != 0
        || tso_png_write(path, rgba, w, h, 9, NULL, 0, err, sizeof err) != 0) {
      fprintf(stderr, "taxisim plot: %s\n", err);
      rc = CLI_RUNTIME;
    }
  }
  if (rc == CLI_OK)
    printf("plot: %s/ (vx, vy, r, psi, xy, delta, alpha_n, alpha_l, alpha_r .png)\n", out);
done:
  tsv_scene_free(&scene);
  tsr_renderer_destroy(r);
  free(rgba);
  for (int i = 0; i < n; i++) {
    ts_trajectory_free(&tr[i]);
    free(xs[i]);
    free(ys[i]);
  }
  return rc;
}
