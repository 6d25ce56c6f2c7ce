/* taxisim run: scenario -> trajectory (CSV, summary) -> scenes -> GL frames -> PNG files. */
#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "cli.h"
#include "cli_view.h"
#include "ts_sim.h"
#include "ts_stats.h"
#include "ts_trajectory.h"
#include "tsc_assets.h"
#include "tsc_outline.h"
#include "tsc_scenario.h"
#include "tso_acmi.h"
#include "tso_csv.h"
#include "tso_file.h"
#include "tso_frames.h"
#include "tso_summary.h"
#include "tso_video.h"
#include "tsr_renderer.h"
#include "tsv_frame.h"

#define MAX_SCENARIOS 64

void cli_run_help(void)
{
  printf("usage: taxisim run SCENARIO... [options]\n"
         "\n"
         "Simulates each scenario, renders it to PNG frames and assembles them into a video:\n"
         "  DIR/NAME/trajectory.csv, DIR/NAME/summary.json, DIR/NAME/frames/frame_000000.png ...,\n"
         "  DIR/NAME/NAME.mp4 (H.264, yuv420p, BT.709, +faststart; made by the ffmpeg tool)\n"
         "\n"
         "  -o DIR            output folder (default out)\n"
         "  --width W         frame width in pixels, 16-7680 ([render] width, default 1280)\n"
         "  --height H        frame height in pixels, 16-7680 (default 720)\n"
         "  --fps F           frames per second, 1-240 (default 30)\n"
         "  --camera NAME     follow (heading up), follow_north or overview (default follow)\n"
         "  --view-width M    metres across the frame for the follow cameras (default 120)\n"
         "  --start T         first frame at T seconds (default 0)\n"
         "  --speed S         playback speed: 0.5 = slow motion, twice the frames (default 1)\n"
         "  --units NAME      display units: si (m/s, m; default) or aviation (kt, ft); the CSV stays SI\n"
         "  --charts LIST     strip charts, e.g. vx,vy,r,psi,delta,alpha_n (also alpha_l, alpha_r)\n"
         "  --title-card S    the scenario's set-up over the first S seconds of video (default 2, 0 = none)\n"
         "  --end-card S      the summary figures over the last S seconds of video (default 0 = none)\n"
         "  --end T           last frame at or before T seconds (default: the duration)\n"
         "  --png-level N     zlib level 0-9: 0-2 fastest, 9 smallest (default 1)\n"
         "  --msaa N          multisampling, 0 or up to the GL limit (default 0: shader anti-aliasing)\n"
         "  --backend NAME    osmesa or egl (default osmesa, or $TAXISIM_GL_BACKEND)\n"
         "  --threads N       PNG encoder threads (default: the number of CPUs)\n"
         "  --no-video        no video\n"
         "  --no-frames       no PNG files: frames go straight to ffmpeg (the fast path)\n"
         "  --codec NAME      h264 (MP4, default) or vp9 (WebM)\n"
         "  --crf N           quality, lower is better: h264 0-51 (default 20), vp9 0-63 (default 32)\n"
         "  --preset NAME     x264 preset, ultrafast ... veryslow (default veryfast)\n"
         "  -j N              render N scenarios in parallel (default 1)\n"
         "  --compare         all the scenarios in one video, DIR/compare/compare.mp4, each aircraft\n"
         "                    in its colour (2 to 6 scenarios; the first one's [render] settings)\n"
         "  --acmi            also write DIR/NAME/NAME.acmi for Tacview, at the frame times\n"
         "                    (needs the scenario's [location]: latitude, longitude, heading)\n"
         "  --assets DIR      look for aircraft files in DIR/aircraft/ first\n"
         "  --quiet           no progress line\n"
         "  --verbose         report the GL renderer and version\n"
         "\n"
         "Frames: (end - start) x fps + 1, the first at the start time. Command-line values\n"
         "override the scenario's [render] section. Settings are checked, and ffmpeg looked for\n"
         "($TAXISIM_FFMPEG, then PATH), before anything is written. Video needs even sizes.\n"
         "Exit status: 0 ok, 1 runtime failure (one scenario or more), 2 bad usage or bad\n"
         "input, 130/143 interrupted (the PNG frames written so far are kept, the video removed).\n");
}

typedef struct run_args {
  const char *scenario[MAX_SCENARIOS];
  int nscenarios;
  const char *out, *assets, *camera, *backend, *codec, *preset, *units, *charts;
  double width, height, fps, view_width, start, end, png_level, msaa, threads, crf, jobs, speed, title_card, end_card;
  int quiet, verbose, no_video, no_frames, acmi, compare;
  tso_codec video_codec;
  char ffmpeg[4096];
} run_args;

static int parse_number(const char *opt, const char *s, double *out)
{
  char *end = NULL;
  errno = 0;
  double v = strtod(s, &end);
  if (end == s || *end != '\0' || errno == ERANGE || !isfinite(v)) {
    fprintf(stderr, "taxisim run: %s %s: not a number\n", opt, s);
    return -1;
  }
  *out = v;
  return 0;
}

/* "vx,vy,r" -> channels; -1 with a message naming the bad one and the choices */
static int parse_charts(const char *list, tsv_channel *out, int *n)
{
  char buf[256];
  snprintf(buf, sizeof buf, "%s", list);
  int k = 0;
  for (char *save = NULL, *tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
    const int c = tsv_channel_from_name(tok);
    if (c < 0 || k == TSV_CHART_MAX) {
      fprintf(stderr, "taxisim run: --charts %s: %s '%s'; channels: %s (at most %d)\n", list,
              c < 0 ? "unknown channel" : "too many charts at", tok, tsv_channel_names(), TSV_CHART_MAX);
      return -1;
    }
    if (out)
      out[k] = (tsv_channel)c;
    k++;
  }
  if (k == 0) {
    fprintf(stderr, "taxisim run: --charts needs channels: %s\n", tsv_channel_names());
    return -1;
  }
  if (n)
    *n = k;
  return 0;
}

static int parse_args(int argc, char **argv, run_args *a)
{
  memset(a, 0, sizeof *a);
  a->out = "out";
  a->width = a->height = a->fps = a->view_width = a->start = a->end = a->png_level = a->msaa = a->threads = NAN;
  a->crf = a->jobs = a->speed = a->title_card = a->end_card = NAN;
  for (int i = 1; i < argc; i++) {
    const char *o = argv[i];
    const char **str = NULL;
    double *num = NULL;
    if (strcmp(o, "-o") == 0 || strcmp(o, "--output") == 0) str = &a->out;
    else if (strcmp(o, "--assets") == 0) str = &a->assets;
    else if (strcmp(o, "--camera") == 0) str = &a->camera;
    else if (strcmp(o, "--backend") == 0) str = &a->backend;
    else if (strcmp(o, "--codec") == 0) str = &a->codec;
    else if (strcmp(o, "--preset") == 0) str = &a->preset;
    else if (strcmp(o, "--units") == 0) str = &a->units;
    else if (strcmp(o, "--charts") == 0) str = &a->charts;
    else if (strcmp(o, "--crf") == 0) num = &a->crf;
    else if (strcmp(o, "--speed") == 0) num = &a->speed;
    else if (strcmp(o, "--title-card") == 0) num = &a->title_card;
    else if (strcmp(o, "--end-card") == 0) num = &a->end_card;
    else if (strcmp(o, "-j") == 0 || strcmp(o, "--jobs") == 0) num = &a->jobs;
    else if (strcmp(o, "--no-video") == 0) { a->no_video = 1; continue; }
    else if (strcmp(o, "--no-frames") == 0) { a->no_frames = 1; continue; }
    else if (strcmp(o, "--acmi") == 0) { a->acmi = 1; continue; }
    else if (strcmp(o, "--compare") == 0) { a->compare = 1; continue; }
    else if (strcmp(o, "--width") == 0) num = &a->width;
    else if (strcmp(o, "--height") == 0) num = &a->height;
    else if (strcmp(o, "--fps") == 0) num = &a->fps;
    else if (strcmp(o, "--view-width") == 0) num = &a->view_width;
    else if (strcmp(o, "--start") == 0) num = &a->start;
    else if (strcmp(o, "--end") == 0) num = &a->end;
    else if (strcmp(o, "--png-level") == 0) num = &a->png_level;
    else if (strcmp(o, "--msaa") == 0) num = &a->msaa;
    else if (strcmp(o, "--threads") == 0) num = &a->threads;
    else if (strcmp(o, "--quiet") == 0 || strcmp(o, "-q") == 0) { a->quiet = 1; continue; }
    else if (strcmp(o, "--verbose") == 0 || strcmp(o, "-v") == 0) { a->verbose = 1; continue; }
    else if (strcmp(o, "-h") == 0 || strcmp(o, "--help") == 0) { cli_run_help(); exit(CLI_OK); }
    else if (o[0] == '-' && o[1] != '\0') {
      fprintf(stderr, "taxisim run: unknown option '%s'; see 'taxisim help run'\n", o);
      return -1;
    } else {
      if (a->nscenarios == MAX_SCENARIOS) {
        fprintf(stderr, "taxisim run: at most %d scenarios at a time\n", MAX_SCENARIOS);
        return -1;
      }
      a->scenario[a->nscenarios++] = o;
      continue;
    }
    if (i + 1 >= argc) {
      fprintf(stderr, "taxisim run: option '%s' needs a value\n", o);
      return -1;
    }
    const char *v = argv[++i];
    if (str)
      *str = v;
    else if (parse_number(o, v, num) != 0)
      return -1;
  }
  if (a->nscenarios == 0) {
    fprintf(stderr, "usage: taxisim run SCENARIO... [-o DIR] [--width W --height H --fps F] [--camera NAME]\n");
    return -1;
  }
  if (a->units && strcmp(a->units, "si") != 0 && strcmp(a->units, "aviation") != 0) {
    fprintf(stderr, "taxisim run: --units %s: unknown units; use si (m/s, m) or aviation (kt, ft)\n", a->units);
    return -1;
  }
  if (a->charts && parse_charts(a->charts, NULL, NULL) != 0)
    return -1;
  if (a->compare && (a->nscenarios < 2 || a->nscenarios > TSV_CHART_CASES)) {
    fprintf(stderr, "taxisim run: --compare takes 2 to %d scenarios (%d given)\n", TSV_CHART_CASES, a->nscenarios);
    return -1;
  }
  if (a->compare && a->acmi) {
    fprintf(stderr, "taxisim run: --acmi writes one file per scenario: run it without --compare\n");
    return -1;
  }
  a->video_codec = TSO_CODEC_H264;
  if (a->codec) {
    if (strcmp(a->codec, "vp9") == 0)
      a->video_codec = TSO_CODEC_VP9;
    else if (strcmp(a->codec, "h264") != 0) {
      fprintf(stderr, "taxisim run: --codec %s: unknown codec; use h264 or vp9\n", a->codec);
      return -1;
    }
  }
  static const char *const presets[] = { "ultrafast", "superfast", "veryfast", "faster", "fast", "medium",
                                          "slow", "slower", "veryslow", NULL };
  if (a->preset) {
    int known = 0;
    for (int i = 0; presets[i]; i++)
      known |= strcmp(a->preset, presets[i]) == 0;
    if (!known) {
      fprintf(stderr, "taxisim run: --preset %s: unknown preset; use ultrafast, superfast, veryfast, faster, fast, "
                      "medium, slow, slower or veryslow\n", a->preset);
      return -1;
    }
  }
  const int crf_max = a->video_codec == TSO_CODEC_VP9 ? 63 : 51;
  if (!isnan(a->crf) && (a->crf != floor(a->crf) || a->crf < 0 || a->crf > crf_max)) {
    fprintf(stderr, "taxisim run: --crf %g: the %s quality must be a whole number from 0 to %d\n", a->crf,
            a->video_codec == TSO_CODEC_VP9 ? "vp9" : "h264", crf_max);
    return -1;
  }
  if ((!isnan(a->title_card) && (a->title_card < 0 || a->title_card > 60))
      || (!isnan(a->end_card) && (a->end_card < 0 || a->end_card > 60))) {
    fprintf(stderr, "taxisim run: --title-card and --end-card take 0 (none) to 60 seconds of video\n");
    return -1;
  }
  if (!isnan(a->speed) && (a->speed < 0.05 || a->speed > 20)) {
    fprintf(stderr, "taxisim run: --speed %g: the playback speed must be from 0.05 (slow motion) to 20\n", a->speed);
    return -1;
  }
  if (!isnan(a->jobs) && (a->jobs != floor(a->jobs) || a->jobs < 1 || a->jobs > 16)) {
    fprintf(stderr, "taxisim run: -j %g: the number of parallel scenarios must be from 1 to 16\n", a->jobs);
    return -1;
  }
  return 0;
}

/* Frames of a run: from start to end of simulated time, fps video frames per second of playback,
 * playback `speed` times the simulated time. Frame k shows t = start + k speed / fps. */
static double run_speed(const run_args *a) { return isnan(a->speed) ? 1.0 : a->speed; }
static double run_start(const run_args *a) { return isnan(a->start) ? 0.0 : a->start; }
static double run_end(const run_args *a, const tsc_scenario *sc) { return isnan(a->end) ? sc->model.duration : a->end; }
static double frame_count(const run_args *a, const tsc_scenario *sc)
{
  return floor((run_end(a, sc) - run_start(a)) / run_speed(a) * sc->render.fps + 1e-9) + 1;
}
static double frame_time(const run_args *a, const tsc_scenario *sc, long k)
{
  return run_start(a) + (double)k * run_speed(a) / sc->render.fps;
}

/* Applies command-line overrides and checks them with the same limits as the scenario file. */
static int check_int(const char *opt, double v, double lo, double hi, const char *what)
{
  if (isnan(v))
    return 0;
  if (v != floor(v) || v < lo || v > hi) {
    fprintf(stderr, "taxisim run: %s %g: %s must be a whole number from %g to %g\n", opt, v, what, lo, hi);
    return -1;
  }
  return 0;
}

static int apply_overrides(const run_args *a, const char *path, tsc_scenario *sc)
{
  tsc_render *r = &sc->render;
  if (check_int("--width", a->width, TSC_RENDER_MIN_SIZE, TSC_RENDER_MAX_SIZE, "the frame width in pixels") != 0
      || check_int("--height", a->height, TSC_RENDER_MIN_SIZE, TSC_RENDER_MAX_SIZE, "the frame height in pixels") != 0
      || check_int("--png-level", a->png_level, 0, 9, "the PNG level") != 0
      || check_int("--msaa", a->msaa, 0, 16, "the sample count") != 0
      || check_int("--threads", a->threads, 1, 64, "the encoder thread count") != 0)
    return -1;
  if (!isnan(a->width)) r->width = (int)a->width;
  if (!isnan(a->height)) r->height = (int)a->height;
  if (!isnan(a->fps)) {
    if (a->fps < TSC_RENDER_MIN_FPS || a->fps > TSC_RENDER_MAX_FPS) {
      fprintf(stderr, "taxisim run: --fps %g: frames per second must be from 1 to 240\n", a->fps);
      return -1;
    }
    r->fps = a->fps;
  }
  if (!isnan(a->view_width)) {
    if (a->view_width < 10 || a->view_width > 5000) {
      fprintf(stderr, "taxisim run: --view-width %g: the view width must be from 10 to 5000 m\n", a->view_width);
      return -1;
    }
    r->view_width = a->view_width;
  }
  if (a->camera) {
    int c = tsc_camera_from_name(a->camera);
    if (c < 0) {
      fprintf(stderr, "taxisim run: --camera %s: unknown camera; use follow, follow_north or overview\n", a->camera);
      return -1;
    }
    r->camera = (tsc_camera)c;
  }
  if ((long)r->width * r->height > TSC_RENDER_MAX_PIXELS) {
    fprintf(stderr, "taxisim run: %s: %dx%d: a frame may have at most %ld pixels (7680x4320)\n", sc->name, r->width,
            r->height, TSC_RENDER_MAX_PIXELS);
    return -1;
  }
  if (!a->charts && r->charts[0] && parse_charts(r->charts, NULL, NULL) != 0) {
    fprintf(stderr, "taxisim: %s:%d: [render] charts = %s: see the channels above\n", path, r->charts_line, r->charts);
    return -1;
  }
  if (!a->no_video && (r->width % 2 || r->height % 2)) {
    fprintf(stderr, "taxisim run: %s: %dx%d: the video needs an even width and height (yuv420p); choose an even "
                    "size or use --no-video\n", sc->name, r->width, r->height);
    return -1;
  }
  const double dur = sc->model.duration;
  const double start = isnan(a->start) ? 0.0 : a->start, end = isnan(a->end) ? dur : a->end;
  if (start < 0 || start > dur || end < start || end > dur) {
    fprintf(stderr, "taxisim run: %s: --start %g --end %g: need 0 <= start <= end <= %g s (the duration)\n",
            sc->name, start, end, dur);
    return -1;
  }
  if (a->acmi && !sc->has_location) {
    fprintf(stderr, "taxisim run: %s: --acmi needs a [location] section in the scenario (latitude, longitude, heading "
                    "of its X axis in degrees; docs/scenarios.md)\n", sc->name);
    return -1;
  }
  const double frames = frame_count(a, sc);
  if (frames > TSC_RENDER_MAX_FRAMES) {
    fprintf(stderr, "taxisim run: %s: %.0f frames (%g s at %g frames/s, speed %g); at most %ld: lower --fps or use "
                    "--start/--end\n", sc->name, frames, end - start, r->fps, run_speed(a), TSC_RENDER_MAX_FRAMES);
    return -1;
  }
  return 0;
}

/* mkdir -p for one or two levels under an existing root */
static int make_dir(const char *path, char *err, size_t cap)
{
  char buf[4096];
  snprintf(buf, sizeof buf, "%s", path);
  for (char *p = buf + 1; *p; p++)
    if (*p == '/') {
      *p = '\0';
      if (mkdir(buf, 0777) != 0 && errno != EEXIST) {
        snprintf(err, cap, "%s: cannot create the folder: %s", buf, strerror(errno));
        return -1;
      }
      *p = '/';
    }
  if (mkdir(buf, 0777) != 0 && errno != EEXIST) {
    snprintf(err, cap, "%s: cannot create the folder: %s", buf, strerror(errno));
    return -1;
  }
  return 0;
}

/* Frames of an earlier run would mix with this one's: remove frame_*.png first. */
static void remove_old_frames(const char *dir)
{
  DIR *d = opendir(dir);
  if (!d)
    return;
  struct dirent *e;
  char path[4608];
  while ((e = readdir(d)))
    if (strncmp(e->d_name, "frame_", 6) == 0 && strstr(e->d_name, ".png")) {
      snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
      unlink(path);
    }
  closedir(d);
}

/* dir/name into buf; -1 (with a message) when it does not fit */
static int join_path(char *buf, size_t cap, const char *dir, const char *name, char *err, size_t ecap)
{
  int n = snprintf(buf, cap, "%s/%s", dir, name);
  if (n < 0 || (size_t)n >= cap) {
    snprintf(err, ecap, "%.200s...: path too long", dir);
    return -1;
  }
  return 0;
}

static double now_s(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int write_text_file(const char *path, const char *text, char *err, size_t cap)
{
  tso_file f;
  if (tso_file_open(&f, path, err, cap) != 0)
    return -1;
  if (fputs(text, f.f) < 0) {
    const int saved = errno;
    tso_file_abort(&f);
    snprintf(err, cap, "%s: write failed: %s", path, strerror(saved));
    return -1;
  }
  return tso_file_commit(&f, err, cap);
}

/* Simulates into tr, writing the CSV and summary as it goes. */
static int simulate(const tsc_scenario *sc, const char *dir, ts_trajectory *tr, ts_stats *stats, char *err, size_t cap)
{
  char path[4200];
  ts_sim sim;
  if (ts_sim_init(&sim, &sc->model) != 0) {
    snprintf(err, cap, "cannot allocate the integrator");
    return -1;
  }
  tso_file csv;
  if (join_path(path, sizeof path, dir, "trajectory.csv", err, cap) != 0 || tso_file_open(&csv, path, err, cap) != 0) {
    ts_sim_free(&sim);
    return -1;
  }
  ts_stats st;
  ts_stats_init(&st);
  int io = tso_csv_header(csv.f), rc = 0, io_errno = io < 0 ? errno : 0;
  ts_sample smp;
  ts_sim_status s;
  while ((s = ts_sim_next(&sim, &smp)) == TS_SIM_SAMPLE && io >= 0) {
    ts_stats_add(&st, &smp);
    io = tso_csv_row(csv.f, &smp);
    if (io < 0)
      io_errno = errno;
    if (ts_trajectory_push(tr, &smp) != 0) {
      snprintf(err, cap, "out of memory holding the trajectory");
      rc = -1;
      break;
    }
  }
  if (rc == 0 && s == TS_SIM_ERROR) {
    snprintf(err, cap, "integration failed at t = %.3f s: %s", sim.state.t, ts_sim_error(&sim));
    rc = -1;
  }
  if (rc == 0 && io < 0) {
    snprintf(err, cap, "%s: write failed: %s", path, strerror(io_errno));
    rc = -1;
  }
  ts_sim_free(&sim);
  if (rc != 0) {
    tso_file_abort(&csv);
    return -1;
  }
  if (tso_file_commit(&csv, err, cap) != 0)
    return -1;
  *stats = st;
  char warning[512];
  if (tso_summary_warning(&st, warning, sizeof warning))
    fprintf(stderr, "taxisim: %s: warning: %s\n", sc->name, warning);
  char *json = tso_summary_json(sc, &st);
  if (!json) {
    snprintf(err, cap, "out of memory writing the summary");
    return -1;
  }
  rc = join_path(path, sizeof path, dir, "summary.json", err, cap);
  if (rc == 0)
    rc = write_text_file(path, json, err, cap);
  free(json);
  return rc;
}

/* rendered / total, then what each output has written; the slowest output sets the pace */
static void progress(const char *name, long rendered, long png, long video, long total, int with_png, int with_video,
                     double t0, int final)
{
  const long done = with_png && with_video ? (png < video ? png : video) : with_png ? png : with_video ? video : rendered;
  const double dt = now_s() - t0;
  const double fps = dt > 0 ? done / dt : 0.0;
  const double left = fps > 0 ? (total - done) / fps : 0.0;
  char outs[64] = "";
  if (with_png)
    snprintf(outs, sizeof outs, ", %ld PNG", png);
  if (with_video)
    snprintf(outs + strlen(outs), sizeof outs - strlen(outs), ", %ld video", video);
  fprintf(stderr, "\r%s: rendered %ld/%ld%s  %.1f frames/s  %.0f s left   %s", name, rendered, total, outs, fps, left,
          final ? "\n" : "");
  fflush(stderr);
}

/* The title card: the scenario's set-up. */
static int title_lines(const tsc_scenario *sc, char (*l)[96])
{
  const ts_model *m = &sc->model;
  int n = 0;
  snprintf(l[n++], 96, "%.60s", sc->name);
  if (sc->description[0])
    snprintf(l[n++], 96, "%.90s", sc->description);
  snprintf(l[n++], 96, "%.50s, %.40s", sc->aircraft.name, sc->aircraft.engine);
  snprintf(l[n++], 96, "mass %.0f kg   CG %.1f %% MAC   flaps %s", m->mass, 100 * m->cg,
           m->flaps == TS_FLAPS_CONF1F ? "1+F" : "clean");
  const ts_schedule *tl = &m->ctl.throttle_left, *trr = &m->ctl.throttle_right;
  if (tl->n == 1 && trr->n == 1)
    snprintf(l[n++], 96, "thrust %.1f %% left, %.1f %% right (of maximum)", 100 * tl->v[0], 100 * trr->v[0]);
  else
    snprintf(l[n++], 96, "thrust: a schedule (%d and %d points)", tl->n, trr->n);
  char steer[96] = "steering (s:deg)";
  for (int i = 0; i < m->ctl.steering.n; i++) {
    char pt[32];
    snprintf(pt, sizeof pt, "%s %g:%g", i ? "," : "", m->ctl.steering.t[i], m->ctl.steering.v[i] * 180.0 / TS_PI);
    if (strlen(steer) + strlen(pt) + 4 >= sizeof steer) {
      strcat(steer, " ...");
      break;
    }
    strcat(steer, pt);
  }
  snprintf(l[n++], 96, "%s", steer);
  snprintf(l[n++], 96, "from %.1f m/s, %g s", m->initial.vx, m->duration);
  return n;
}

/* The end card: the run's key figures. */
static int end_lines(const ts_stats *st, char (*l)[96])
{
  const double d = 180.0 / TS_PI;
  const ts_state *s = &st->last.s;
  int n = 0;
  snprintf(l[n++], 96, "summary");
  snprintf(l[n++], 96, "peak yaw rate %.2f deg/s   peak |Vy| %.3f m/s", st->peak_r * d, st->peak_vy);
  snprintf(l[n++], 96, "peak heading change %.1f deg", st->peak_psi * d);
  snprintf(l[n++], 96, "slip peaks: nose %.1f, left %.1f, right %.1f deg", st->peak_alpha[0] * d,
           st->peak_alpha[1] * d, st->peak_alpha[2] * d);
  snprintf(l[n++], 96, "at %.1f s: x %.1f m, y %.1f m, heading %.1f deg, Vx %.2f m/s", s->t, s->x, s->y, s->psi * d,
           s->vx);
  if (st->t_stop >= 0)
    snprintf(l[n++], 96, "came to rest at %.1f s", st->t_stop);
  return n;
}

/* The cases of a --compare run, for render(). */
typedef struct compare_set {
  int n;
  const ts_trajectory *traj[TSV_CHART_CASES];
  const ts_model *model[TSV_CHART_CASES];
  const char *name[TSV_CHART_CASES];
} compare_set;

static int render(const run_args *a, const tsc_scenario *sc, const ts_outline *outline, const ts_trajectory *tr,
                  const ts_stats *stats, const compare_set *cmp, const char *dir, tsr_backend backend, char *err,
                  size_t cap)
{
  const tsc_render *rs = &sc->render;
  char frames_dir[4200];
  const int with_png = !a->no_frames, with_video = !a->no_video;
  if (join_path(frames_dir, sizeof frames_dir, dir, "frames", err, cap) != 0)
    return -1;
  if (with_png) {
    if (make_dir(frames_dir, err, cap) != 0)
      return -1;
    remove_old_frames(frames_dir);
  }

  tsr_options ro = { rs->width, rs->height, backend, isnan(a->msaa) ? 0 : (int)a->msaa, 0 };
  tsr_renderer *r = tsr_renderer_create(&ro, err, cap);
  if (!r)
    return -1;
  if (a->verbose)
    fprintf(stderr, "taxisim: %s: OpenGL %s\n", sc->name, tsr_renderer_info(r));

  tsv_view view = cli_view_of(sc, rs->width, rs->height);
  view.speed = run_speed(a);
  view.aviation_units = a->units && strcmp(a->units, "aviation") == 0;
  const char *charts = a->charts ? a->charts : rs->charts[0] ? rs->charts : NULL;
  if (charts) {
    parse_charts(charts, view.charts, &view.ncharts);
    view.chart_t0 = run_start(a);
    view.chart_t1 = run_end(a, sc);
  }
  char title[8][96], ending[8][96];
  const double title_s = isnan(a->title_card) ? 2.0 : a->title_card, end_s = isnan(a->end_card) ? 0.0 : a->end_card;
  if (cmp) {
    view.ncompare = cmp->n;
    view.compare_traj = cmp->traj;
    view.compare_model = cmp->model;
    view.compare_name = cmp->name;
  }
  if (title_s > 0 && cmp) {
    view.ntitle = 0;
    snprintf(title[view.ntitle++], 96, "compare: %d cases", cmp->n);
    for (int j = 0; j < cmp->n && view.ntitle < 8; j++)
      snprintf(title[view.ntitle++], 96, "%.40s: %.0f kg, CG %.1f %% MAC", cmp->name[j], cmp->model[j]->mass,
               100 * cmp->model[j]->cg);
    view.title_lines = (const char (*)[96])title;
    view.title_until = run_start(a) + title_s * run_speed(a);
  } else if (title_s > 0) {
    view.ntitle = title_lines(sc, title);
    view.title_lines = (const char (*)[96])title;
    view.title_until = run_start(a) + title_s * run_speed(a);   /* video seconds -> simulated */
  }
  if (end_s > 0 && !cmp) {
    view.nend = end_lines(stats, ending);
    view.end_lines = (const char (*)[96])ending;
    view.end_from = run_end(a, sc) - end_s * run_speed(a);
  }
  tsv_frames fb;
  tsv_frames_init(&fb, &sc->model, outline, tr, &view);

  tso_video *video = NULL;
  if (with_video) {
    char vpath[4400], vname[128], lpath[4400];
    snprintf(vname, sizeof vname, "%s.%s", sc->name, a->video_codec == TSO_CODEC_VP9 ? "webm" : "mp4");
    if (join_path(vpath, sizeof vpath, dir, vname, err, cap) != 0 || join_path(lpath, sizeof lpath, dir, "ffmpeg.log", err, cap) != 0) {
      tsr_renderer_destroy(r);
      return -1;
    }
    tso_video_options vo = { a->ffmpeg, vpath, lpath, rs->width, rs->height, rs->fps, a->video_codec,
                             isnan(a->crf) ? -1 : (int)a->crf, a->preset, 0 };
    video = tso_video_start(&vo, err, cap);
    if (!video) {
      tsr_renderer_destroy(r);
      return -1;
    }
  }
  tso_frames_options fo = { with_png ? frames_dir : NULL, sc->name, rs->width, rs->height,
                            isnan(a->png_level) ? 1 : (int)a->png_level, isnan(a->threads) ? 0 : (int)a->threads, 0,
                            video };
  tso_frames *fp = tso_frames_start(&fo, err, cap);
  if (!fp) {
    if (video) {
      tso_video_kill(video);
      char verr[1200];
      tso_video_finish(video, verr, sizeof verr);
    }
    tsr_renderer_destroy(r);
    return -1;
  }
  err[0] = '\0';
  const long total = (long)frame_count(a, sc);
  const int show = !a->quiet && isatty(STDERR_FILENO);
  tsv_scene scene;
  tsv_scene_init(&scene);
  int rc = 0;
  const double t0 = now_s();
  double last_shown = 0;
  for (long k = 0; k < total && rc == 0; k++) {
    if (cli_interrupted()) {
      snprintf(err, cap, "interrupted after %ld frames", k);
      rc = -2;
      break;
    }
    const double t = frame_time(a, sc, k);
    uint8_t *buf = tso_frames_acquire(fp);
    if (!buf) {
      rc = -1; /* a consumer failed; its message comes below */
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
    if (show && now_s() - last_shown > 0.25) {
      long png, vid;
      last_shown = now_s();
      tso_frames_progress(fp, &png, &vid);
      progress(sc->name, k + 1, png, vid, total, with_png, with_video, t0, 0);
    }
  }
  /* the writers always drain (ffmpeg reads until it exits), so join them first */
  char ferr[600] = "";
  const int frc = tso_frames_finish(fp, ferr, sizeof ferr);
  if (frc != 0 && rc == 0)
    rc = -1;
  if (frc != 0 && !err[0])
    snprintf(err, cap, "%s", ferr);
  if (video) {
    if (rc != 0)
      tso_video_kill(video); /* a partial video is never kept */
    char verr[1200];
    const int vrc = tso_video_finish(video, verr, sizeof verr);
    if (vrc == -1 && rc != -2) { /* ffmpeg failed by itself: its own words beat ours */
      snprintf(err, cap, "%s", verr);
      rc = -1;
    }
  }
  if (show && rc == 0)
    progress(sc->name, total, total, total, total, with_png, with_video, t0, 1);
  tsv_scene_free(&scene);
  tsr_renderer_destroy(r);
  return rc;
}

/* The Tacview file, at the frame times of the video (start + k / fps). */
static int write_acmi(const run_args *a, const tsc_scenario *sc, const ts_trajectory *tr, const char *dir, char *err,
                      size_t cap)
{
  char name[128], path[4400];
  snprintf(name, sizeof name, "%s.acmi", sc->name);
  if (join_path(path, sizeof path, dir, name, err, cap) != 0)
    return -1;
  const long n = (long)frame_count(a, sc);
  const tso_acmi_place place = { sc->latitude, sc->longitude, sc->location_heading, sc->model.env.elevation };
  tso_file f;
  if (tso_file_open(&f, path, err, cap) != 0)
    return -1;
  /* one ACMI frame per video frame, stamped with the video's clock (so slow motion stays in step) */
  if (tso_acmi_write(f.f, &place, sc->name, sc->aircraft.name, tr, run_start(a), run_speed(a) / sc->render.fps,
                     1.0 / sc->render.fps, n) < 0) {
    const int saved = errno;
    tso_file_abort(&f);
    snprintf(err, cap, "%s: write failed: %s", path, strerror(saved));
    return -1;
  }
  return tso_file_commit(&f, err, cap);
}

/* One scenario: simulate, render, encode. 0 ok, -1 failed (message printed), -2 interrupted. */
static int run_one(const run_args *a, const tsc_scenario *sc, const ts_outline *outline, tsr_backend backend)
{
  char dir[4200], err[4600] = "";
  ts_trajectory tr = { 0 };
  ts_stats stats;
  int r = join_path(dir, sizeof dir, a->out, sc->name, err, sizeof err);
  if (r == 0)
    r = make_dir(dir, err, sizeof err);
  if (r == 0)
    r = simulate(sc, dir, &tr, &stats, err, sizeof err);
  if (r == 0)
    r = render(a, sc, outline, &tr, &stats, NULL, dir, backend, err, sizeof err);
  if (r == 0 && a->acmi)
    r = write_acmi(a, sc, &tr, dir, err, sizeof err);
  ts_trajectory_free(&tr);
  if (r == -2 || cli_interrupted()) {
    fprintf(stderr, "\ntaxisim: %s: %s; the PNG frames written so far are complete, the video was removed\n",
            sc->name, err[0] ? err : "interrupted");
    return -2;
  }
  if (r != 0) {
    fprintf(stderr, "taxisim: %s: %s\n", sc->name, err);
    return -1;
  }
  if (!a->quiet) {
    printf("%s: %s/ (trajectory.csv, summary.json%s", sc->name, dir, a->no_frames ? "" : ", frames/");
    if (!a->no_video)
      printf(", %s.%s", sc->name, a->video_codec == TSO_CODEC_VP9 ? "webm" : "mp4");
    if (a->acmi)
      printf(", %s.acmi", sc->name);
    printf(")\n");
    fflush(stdout);
  }
  return 0;
}

/* --compare: every case simulated into its own folder, then one rendering of them all. */
static int run_compare(const run_args *a, const tsc_scenario *sc, const ts_outline *outline, tsr_backend backend)
{
  static ts_trajectory tr[TSV_CHART_CASES];
  static tsc_scenario combined;
  compare_set cmp = { a->nscenarios, { 0 }, { 0 }, { 0 } };
  char dir[4200], err[4600] = "";
  int r = 0;
  combined = sc[0];
  for (int i = 0; i < a->nscenarios && r == 0; i++) {
    ts_stats stats;
    tr[i] = (ts_trajectory){ 0 };
    r = join_path(dir, sizeof dir, a->out, sc[i].name, err, sizeof err);
    if (r == 0)
      r = make_dir(dir, err, sizeof err);
    if (r == 0)
      r = simulate(&sc[i], dir, &tr[i], &stats, err, sizeof err);
    cmp.traj[i] = &tr[i];
    cmp.model[i] = &sc[i].model;
    cmp.name[i] = sc[i].name;
    if (sc[i].model.duration > combined.model.duration)
      combined.model.duration = sc[i].model.duration; /* the longest case sets the frame count */
  }
  snprintf(combined.name, sizeof combined.name, "compare");
  if (r == 0)
    r = join_path(dir, sizeof dir, a->out, "compare", err, sizeof err);
  if (r == 0)
    r = make_dir(dir, err, sizeof err);
  if (r == 0)
    r = render(a, &combined, &outline[0], &tr[0], NULL, &cmp, dir, backend, err, sizeof err);
  for (int i = 0; i < a->nscenarios; i++)
    ts_trajectory_free(&tr[i]);
  if (r == -2 || cli_interrupted()) {
    fprintf(stderr, "\ntaxisim: compare: %s\n", err[0] ? err : "interrupted");
    return 128 + (cli_interrupted() ? cli_interrupted() : 2);
  }
  if (r != 0) {
    fprintf(stderr, "taxisim: compare: %s\n", err);
    return CLI_RUNTIME;
  }
  if (!a->quiet)
    printf("compare: %s/ (frames/%s)\n", dir, a->no_video ? "" : ", compare.mp4");
  return CLI_OK;
}

/* Scenarios in up to `jobs` child processes at once (each with its own GL context). */
static int run_parallel(const run_args *a, const tsc_scenario *sc, const ts_outline *outline, tsr_backend backend,
                        int jobs, int *failures)
{
  pid_t pid[MAX_SCENARIOS];
  int next = 0, running = 0, interrupted = 0;
  run_args child_args = *a;
  child_args.quiet = 1; /* one progress line per child would garble the terminal */
  fflush(stdout);
  fflush(stderr);
  while (next < a->nscenarios || running > 0) {
    while (!interrupted && running < jobs && next < a->nscenarios) {
      const pid_t p = fork();
      if (p == 0) {
        const int r = run_one(&child_args, &sc[next], &outline[next], backend);
        if (r == 0 && !a->quiet)
          printf("%s: done\n", sc[next].name);
        fflush(stdout);
        _exit(r == 0 ? 0 : r == -2 ? 128 + (cli_interrupted() ? cli_interrupted() : 2) : 1);
      }
      if (p < 0) {
        fprintf(stderr, "taxisim: %s: cannot start a process: %s\n", sc[next].name, strerror(errno));
        (*failures)++;
      } else {
        pid[next] = p;
        running++;
      }
      next++;
    }
    if (cli_interrupted() && !interrupted) {
      interrupted = cli_interrupted();
      for (int i = 0; i < next; i++)
        if (pid[i] > 0)
          kill(pid[i], SIGTERM);
    }
    int status;
    const pid_t done = waitpid(-1, &status, WNOHANG);
    if (done > 0) {
      running--;
      for (int i = 0; i < next; i++)
        if (pid[i] == done)
          pid[i] = 0;
      if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        (*failures)++;
    } else {
      const struct timespec pause = { 0, 20 * 1000 * 1000 };
      nanosleep(&pause, NULL);
    }
  }
  return interrupted ? 128 + interrupted : CLI_OK;
}

int cli_run(int argc, char **argv)
{
  run_args a;
  if (parse_args(argc, argv, &a) != 0)
    return CLI_USAGE;
  char err[4600];
  tsr_backend backend;
  if (a.backend) {
    int b = tsr_backend_from_name(a.backend);
    if (b < 0) {
      fprintf(stderr, "taxisim run: --backend %s: unknown backend; use osmesa or egl\n", a.backend);
      return CLI_USAGE;
    }
    backend = (tsr_backend)b;
  } else if (tsr_backend_default(&backend, err, sizeof err) != 0) {
    fprintf(stderr, "taxisim run: %s\n", err);
    return CLI_USAGE;
  }

  /* every scenario and every setting is checked before anything is written */
  tsc_scenario *sc = calloc((size_t)a.nscenarios, sizeof *sc);
  ts_outline *outline = calloc((size_t)a.nscenarios, sizeof *outline);
  if (!sc || !outline) {
    fprintf(stderr, "taxisim: out of memory\n");
    free(sc);
    free(outline);
    return CLI_RUNTIME;
  }
  int rc = CLI_OK;
  for (int i = 0; i < a.nscenarios && rc == CLI_OK; i++) {
    tsc_error e;
    char name[64], path[1024];
    if (tsc_scenario_load(a.scenario[i], a.assets, &sc[i], &e) != 0) {
      fprintf(stderr, "taxisim: %s\n", e.msg);
      rc = CLI_USAGE;
    } else if (apply_overrides(&a, a.scenario[i], &sc[i]) != 0) {
      rc = CLI_USAGE;
    } else {
      snprintf(name, sizeof name, "%.40s_outline", sc[i].aircraft_type);
      if (tsc_assets_aircraft(a.assets, name, path, sizeof path, &e) != 0
          || tsc_outline_load(path, &outline[i], &e) != 0) {
        fprintf(stderr, "taxisim: %s: the aircraft's silhouette: %s\n", a.scenario[i], e.msg);
        rc = CLI_USAGE;
      }
    }
  }
  if (rc == CLI_OK && !a.no_video && tso_video_find_ffmpeg(a.ffmpeg, sizeof a.ffmpeg, err, sizeof err) != 0) {
    fprintf(stderr, "taxisim: %s\n", err);
    rc = CLI_RUNTIME;
  }
  cli_install_signals();
  int failures = 0;
  const int jobs = isnan(a.jobs) ? 1 : (int)a.jobs;
  if (rc == CLI_OK && a.compare) {
    rc = run_compare(&a, sc, outline, backend);
  } else if (rc == CLI_OK && jobs <= 1) {
    for (int i = 0; i < a.nscenarios; i++) {
      const int r = run_one(&a, &sc[i], &outline[i], backend);
      if (r == -2 || cli_interrupted()) {
        rc = 128 + (cli_interrupted() ? cli_interrupted() : 2);
        break;
      }
      failures += r != 0;
    }
  } else if (rc == CLI_OK) {
    rc = run_parallel(&a, sc, outline, backend, jobs, &failures);
  }
  if (rc == CLI_OK && failures)
    rc = CLI_RUNTIME;
  free(sc);
  free(outline);
  return rc;
}
