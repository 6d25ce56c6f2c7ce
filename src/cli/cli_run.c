/* taxisim run: the options and their checks; the work is the pipeline's (tsp_run). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"
#include "cli_progress.h"
#include "ts_alloc.h"
#include "tsp_run.h"

#define MAX_SCENARIOS 64

typedef struct run_values {
  const char *out, *assets;
  const char *set[TSC_R_COUNT];  /* [render] settings given on the command line, as text */
  double start, end, speed, png_level, msaa, threads, crf, jobs, title_card, end_card;
  int units, codec, backend, preset, layout;
  int no_video, no_frames, acmi, compare, quiet, verbose;
} run_values;

#define V(m) offsetof(run_values, m)
static const char *const units[] = { "si", "aviation", NULL };
static const char *const layouts[] = { "overlay", "grid", NULL };
static const char *const codecs[] = { "h264", "vp9", NULL };
static const char *const presets[] = { "ultrafast", "superfast", "veryfast", "faster", "fast", "medium",
                                       "slow", "slower", "veryslow", NULL };

static const cli_option options[] = {
  { "--output", 'o', CLI_PATH, "DIR", V(out), 0, 0, NULL, NULL, "output folder (default out)" },
  { "--width", 0, CLI_TEXT, "W", V(set[TSC_R_WIDTH]), 0, 0, NULL, NULL, "frame width in pixels, 16-7680 ([render] width, default 1280)" },
  { "--height", 0, CLI_TEXT, "H", V(set[TSC_R_HEIGHT]), 0, 0, NULL, NULL, "frame height in pixels, 16-7680 (default 720)" },
  { "--fps", 0, CLI_TEXT, "F", V(set[TSC_R_FPS]), 0, 0, NULL, NULL, "frames per second, 1-240 (default 30)" },
  { "--camera", 0, CLI_TEXT, "NAME", V(set[TSC_R_CAMERA]), 0, 0, NULL, NULL, "follow (heading up), follow_north or overview (default follow)" },
  { "--view-width", 0, CLI_TEXT, "M", V(set[TSC_R_VIEW_WIDTH]), 0, 0, NULL, NULL, "metres across the frame for the follow cameras, 10-5000 (default 120)" },
  { "--charts", 0, CLI_TEXT, "LIST", V(set[TSC_R_CHARTS]), 0, 0, NULL, NULL, "strip charts, e.g. vx,vy,r,psi,delta,alpha_n (also alpha_l, alpha_r)" },
  { "--start", 0, CLI_NUMBER, "T", V(start), 0, 1e9, NULL, "the start time", "first frame at T seconds (default 0)" },
  { "--end", 0, CLI_NUMBER, "T", V(end), 0, 1e9, NULL, "the end time", "last frame at or before T seconds (default: the duration)" },
  { "--speed", 0, CLI_NUMBER, "S", V(speed), 0.05, 20, NULL, "the playback speed (0.05 is slow motion)", "playback speed: 0.5 = slow motion, twice the frames (default 1)" },
  { "--units", 0, CLI_CHOICE, "NAME", V(units), 0, 0, units, "units", "display units: si (m/s, m; default) or aviation (kt, ft); the CSV stays SI" },
  { "--title-card", 0, CLI_NUMBER, "S", V(title_card), 0, 60, NULL, "the title card (seconds of video)", "the scenario's set-up over the first S seconds of video (default 2, 0 = none); with --start T > 0, S seconds of frames of its own before the window (default none there)" },
  { "--end-card", 0, CLI_NUMBER, "S", V(end_card), 0, 60, NULL, "the end card (seconds of video)", "the summary figures over the last S seconds of video (default 0 = none)" },
  { "--png-level", 0, CLI_WHOLE, "N", V(png_level), 0, 9, NULL, "the PNG level", "PNG compression 0-9: 0 stored, 1 fastest (default), 2-5 smaller (from 4:\nfiles no larger than zlib's level 1), 6-9 smallest (slow)" },
  { "--msaa", 0, CLI_WHOLE, "N", V(msaa), 0, 16, NULL, "the sample count", "multisampling, 0 or up to the GL limit (default 0: shader anti-aliasing)" },
  { "--backend", 0, CLI_CHOICE, "NAME", V(backend), 0, 0, tsr_backend_names, "backend", "osmesa or egl (default osmesa, or $TAXISIM_GL_BACKEND)" },
  { "--threads", 0, CLI_WHOLE, "N", V(threads), 1, 64, NULL, "the encoder thread count", "PNG encoder threads (default: the number of CPUs)" },
  { "--no-video", 0, CLI_FLAG, NULL, V(no_video), 0, 0, NULL, NULL, "no video" },
  { "--no-frames", 0, CLI_FLAG, NULL, V(no_frames), 0, 0, NULL, NULL, "no PNG files: frames go straight to ffmpeg (the fast path)" },
  { "--codec", 0, CLI_CHOICE, "NAME", V(codec), 0, 0, codecs, "codec", "h264 (MP4, default) or vp9 (WebM)" },
  { "--crf", 0, CLI_WHOLE, "N", V(crf), 0, 63, NULL, "the quality", "quality, lower is better: h264 0-51 (default 20), vp9 0-63 (default 32)" },
  { "--preset", 0, CLI_CHOICE, "NAME", V(preset), 0, 0, presets, "preset", "x264 preset, ultrafast ... veryslow (default veryfast; h264 only)" },
  { "--jobs", 'j', CLI_WHOLE, "N", V(jobs), 1, 16, NULL, "the number of parallel scenarios", "render N scenarios in parallel (default 1)" },
  { "--compare", 0, CLI_FLAG, NULL, V(compare), 0, 0, NULL, NULL, "all the scenarios in one video, DIR/compare/compare.mp4, each aircraft\nin its colour (2 to 6 scenarios; the first one's [render] settings)" },
  { "--layout", 0, CLI_CHOICE, "NAME", V(layout), 0, 0, layouts, "layout", "with --compare: overlay (every case in one view, default) or grid (each case\nin its own tile, one clock and one scale; for cases that overlap)" },
  { "--acmi", 0, CLI_FLAG, NULL, V(acmi), 0, 0, NULL, NULL, "also write DIR/NAME/NAME.acmi for Tacview, at the frame times\n(needs the scenario's [location]: latitude, longitude, heading)" },
  { "--assets", 0, CLI_PATH, "DIR", V(assets), 0, 0, NULL, NULL, "look for aircraft files in DIR/aircraft/ first" },
  { "--quiet", 'q', CLI_FLAG, NULL, V(quiet), 0, 0, NULL, NULL, "no progress line" },
  { "--verbose", 'v', CLI_FLAG, NULL, V(verbose), 0, 0, NULL, NULL, "report the GL renderer and version" },
};
#undef V

const cli_command cli_run_command = {
  "run", "SCENARIO...", 1, MAX_SCENARIOS,
  "Simulates each scenario, renders it to PNG frames and assembles them into a video:\n"
  "  DIR/NAME/trajectory.csv, DIR/NAME/summary.json, DIR/NAME/frames/frame_000000.png ...,\n"
  "  DIR/NAME/NAME.mp4 (H.264, yuv420p, BT.709, +faststart; made by the ffmpeg tool)",
  options, (int)(sizeof options / sizeof options[0]),
  "Frames: (end - start) x fps + 1, the first at the start time. Command-line values override the\n"
  "scenario's [render] section, through the same checks. Everything, and whether ffmpeg is there\n"
  "($TAXISIM_FFMPEG, then PATH), is checked before anything is written. A run first removes what\n"
  "an earlier run made in DIR/NAME/. Video needs an even width and height.\n"
  "Exit status: 0 ok, 1 runtime failure (one scenario or more), 2 bad usage or bad input,\n"
  "130/143 interrupted (the PNG frames written so far are kept, the video removed)."
};

static int usage_error(const char *fmt, const char *a, const char *b)
{
  fprintf(stderr, "taxisim run: ");
  fprintf(stderr, fmt, a, b);
  fprintf(stderr, "\n");
  return -1;
}

/* --compare draws one ground, the first case's: its [airport] (or generated runway) where its
 * [location] puts it. A case on another airport, at another place, or starting from another runway
 * would be drawn on the wrong pavement (found: a 90 deg fillet turn on the grass beside the lane
 * change's runway), so such cases are refused. Returns 0, or -1 after a message. */
static int compare_one_ground(const tsc_scenario *sc, const char *const *paths, int n)
{
  const tsc_scenario *a = &sc[0];
  for (int i = 1; i < n; i++) {
    const tsc_scenario *b = &sc[i];
    const char *why = NULL;
    char buf[2400];
    if (strcmp(a->airport_path, b->airport_path) != 0) {
      snprintf(buf, sizeof buf, "[airport] file = %s against %s", a->airport_path[0] ? a->airport_path : "(none)",
               b->airport_path[0] ? b->airport_path : "(none)");
      why = buf;
    } else if ((a->airport_path[0] && a->has_location != b->has_location) /* [location] places the airport */
               || (a->has_location && b->has_location
                   && (fabs(a->latitude - b->latitude) > 1e-9 || fabs(a->longitude - b->longitude) > 1e-9
                       || fabs(a->location_heading - b->location_heading) > 1e-9))) {
      why = "their [location] differs"; /* a case without one is drawn under the first one's north */
    } else if (!a->airport_path[0]
               && (fabs(a->render.runway_length - b->render.runway_length) > 1e-9
                   || fabs(a->render.runway_heading - b->render.runway_heading) > 1e-9
                   || fabs(a->render.threshold_behind - b->render.threshold_behind) > 1e-9
                   || fabs(a->model.initial.x - b->model.initial.x) > 1e-6
                   || fabs(a->model.initial.y - b->model.initial.y) > 1e-6)) {
      why = "they start on different runways (the runway's length, heading or threshold, or the start position)";
    }
    if (why) {
      fprintf(stderr, "taxisim run: --compare draws every case on one ground, the first one's: %s and %s are not on "
                      "the same pavement (%s); compare cases of one airport and runway, or run them apart\n",
              paths[0], paths[i], why);
      return -1;
    }
  }
  return 0;
}

/* Options that cannot apply together: refused, never silently ignored. */
static int check_combinations(const run_values *v, int nscenarios)
{
  if (v->compare && (nscenarios < 2 || nscenarios > TSP_MAX_CASES)) {
    fprintf(stderr, "taxisim run: --compare takes 2 to %d scenarios (%d given)\n", TSP_MAX_CASES, nscenarios);
    return -1;
  }
  if (!v->compare && v->layout >= 0)
    return usage_error("--layout %s arranges the cases of --compare; add --compare%s", layouts[v->layout], "");
  if (v->compare && v->acmi)
    return usage_error("--acmi writes one file per scenario: run it without --compare%s%s", "", "");
  if (v->compare && v->set[TSC_R_CAMERA])
    return usage_error("--camera %s: --compare frames every case with the overview camera%s", v->set[TSC_R_CAMERA], "");
  if (v->compare && v->set[TSC_R_VIEW_WIDTH])
    return usage_error("--view-width %s: --compare frames every case with the overview camera%s",
                       v->set[TSC_R_VIEW_WIDTH], "");
  if (v->compare && !isnan(v->jobs))
    return usage_error("-j: --compare renders one video of all the scenarios; drop -j%s%s", "", "");
  if (v->compare && !isnan(v->end_card) && v->end_card > 0)
    return usage_error("--end-card: the end card shows one run's figures; --compare has none%s%s", "", "");
  const char *video_opt = v->codec >= 0 ? "--codec" : !isnan(v->crf) ? "--crf" : v->preset >= 0 ? "--preset" : NULL;
  if (v->no_video && video_opt)
    return usage_error("%s applies to the video, and --no-video makes none%s", video_opt, "");
  if (v->no_frames && (!isnan(v->png_level) || !isnan(v->threads)))
    return usage_error("%s applies to the PNG frames, and --no-frames makes none%s",
                       !isnan(v->png_level) ? "--png-level" : "--threads", "");
  if (v->preset >= 0 && v->codec == TSO_CODEC_VP9)
    return usage_error("--preset %s is an x264 preset; the vp9 encoder has none%s", presets[v->preset], "");
  const int crf_max = v->codec == TSO_CODEC_VP9 ? 63 : 51;
  if (!isnan(v->crf) && v->crf > crf_max) {
    fprintf(stderr, "taxisim run: --crf %g: the %s quality must be a whole number from 0 to %d\n", v->crf,
            v->codec == TSO_CODEC_VP9 ? "vp9" : "h264", crf_max);
    return -1;
  }
  struct stat st;
  if (v->assets && (stat(v->assets, &st) != 0 || !S_ISDIR(st.st_mode))) {
    fprintf(stderr, "taxisim run: --assets %s: %s\n", v->assets,
            errno == ENOENT ? "no such folder" : "not a folder");
    return -1;
  }
  return 0;
}

/* Where a [render] setting came from, for messages: "FILE:LINE: [render] key" or "--option". */
static void origin(const tsc_scenario *sc, const char *path, tsc_render_key k, char *buf, size_t cap)
{
  static const char *const flag[TSC_R_COUNT] = { "--width", "--height", "--fps", "--camera", "--view-width", NULL,
                                                 NULL, NULL, NULL, "--charts" };
  const int line = sc->render.line[k];
  if (line < 0)
    snprintf(buf, cap, "%s", flag[k] ? flag[k] : tsc_render_keys[k]);
  else if (line > 0)
    snprintf(buf, cap, "%s:%d: [render] %s", path, line, tsc_render_keys[k]);
  else
    snprintf(buf, cap, "the default %s", tsc_render_keys[k]);
}

/* The command line's settings applied to one scenario, through the scenario's own validators;
 * then what must hold for this run. */
static int apply_overrides(const run_values *v, const tsp_run_options *o, const char *path, tsc_scenario *sc)
{
  tsc_render *r = &sc->render;
  static const char *const flag[TSC_R_COUNT] = { "--width", "--height", "--fps", "--camera", "--view-width", NULL,
                                                 NULL, NULL, NULL, "--charts" };
  char why[600], where[1200];
  for (int k = 0; k < TSC_R_COUNT; k++) {
    if (!v->set[k])
      continue;
    if (tsc_render_set(r, (tsc_render_key)k, v->set[k], why, sizeof why) != 0) {
      fprintf(stderr, "taxisim run: %s %s: %s\n", flag[k], v->set[k], why);
      return -1;
    }
    r->line[k] = -1;
  }
  if (v->compare)
    r->camera = TS_CAMERA_OVERVIEW;
  if (v->set[TSC_R_VIEW_WIDTH] && r->camera == TS_CAMERA_OVERVIEW) {
    origin(sc, path, TSC_R_CAMERA, where, sizeof where);
    fprintf(stderr, "taxisim run: --view-width %s: the overview camera (%s) frames the whole run; the view width "
                    "applies to the follow cameras\n", v->set[TSC_R_VIEW_WIDTH], where);
    return -1;
  }
  const tsp_timeline tl = tsp_run_timeline(sc, o);
  const double dur = sc->model.duration;
  if (tl.start < 0 || tl.start > dur || tl.end < tl.start || tl.end > dur) {
    fprintf(stderr, "taxisim run: %s: --start %g --end %g: need 0 <= start <= end <= %g s (the duration)\n", path,
            tl.start, tl.end, dur);
    return -1;
  }
  tsc_render_key blame;
  if (tsc_render_check(r, (double)tsp_timeline_frames(&tl), why, sizeof why, &blame) != 0) {
    origin(sc, path, blame, where, sizeof where);
    fprintf(stderr, "taxisim run: %s: %s (%s)\n", path, why, where);
    return -1;
  }
  if (!v->no_video && (r->width % 2 || r->height % 2)) {
    origin(sc, path, r->width % 2 ? TSC_R_WIDTH : TSC_R_HEIGHT, where, sizeof where);
    fprintf(stderr, "taxisim run: %s: %dx%d (%s): the video needs an even width and height (yuv420p); choose an "
                    "even size or use --no-video\n", path, r->width, r->height, where);
    return -1;
  }
  if (v->acmi && !sc->has_location) {
    fprintf(stderr, "taxisim run: %s: --acmi needs a [location] section in the scenario (latitude, longitude, heading "
                    "of its X axis in degrees; docs/scenarios.md)\n", path);
    return -1;
  }
  return 0;
}

typedef struct progress_state {
  const char *name;
  int show, verbose;
  const char *const *names; /* -j: each scenario's name */
} progress_state;

/* rendered / total, then what each output has written; the slowest output sets the pace */
static void show_progress(void *user, const tsp_progress *p)
{
  progress_state *ps = user;
  if (!ps->show)
    return;
  char line[512];
  cli_progress_run(line, sizeof line, ps->name, p);
  cli_progress_line(line, p->final);
}

/* -j: one line for all the scenarios; the children's own lines are off */
static void show_cases(void *user, const tsp_case_progress *c, int n, int final)
{
  progress_state *ps = user;
  if (!ps->names)
    return;
  char line[1024];
  cli_progress_cases(line, sizeof line, c, ps->names, n);
  if (final)
    fprintf(stderr, "\r\033[K"); /* the output paths, printed by each case, say the rest */
  else
    cli_progress_line(line, 0);
}

static void show_info(void *user, const char *gl)
{
  progress_state *ps = user;
  if (ps->verbose)
    fprintf(stderr, "taxisim: %s%sOpenGL %s\n", ps->name ? ps->name : "", ps->name ? ": " : "", gl);
}

static void show_warning(void *user, const char *scenario, const char *warning)
{
  (void)user;
  fprintf(stderr, "taxisim: %s: warning: %s\n", scenario, warning);
}

static int interrupted(void *user)
{
  (void)user;
  return cli_interrupted();
}

static void say_done(const tsp_run_options *o, const run_values *v, const tsc_scenario *sc)
{
  char dir[4400], err[300];
  if (v->quiet || tsp_run_folder(o, sc->name, dir, sizeof dir, err, sizeof err) != 0)
    return;
  printf("%s: %s/ (trajectory.csv, summary.json%s", sc->name, dir, v->no_frames ? "" : ", frames/");
  if (!v->no_video)
    printf(", %s.%s", sc->name, v->codec == TSO_CODEC_VP9 ? "webm" : "mp4");
  if (v->acmi)
    printf(", %s.acmi", sc->name);
  printf(")\n");
  fflush(stdout);
}

typedef struct parallel_ctx {
  const tsc_scenario *sc;
  const tsp_run_options *o;
  const run_values *v;
} parallel_ctx;

/* in a child of tsp_run_parallel, after its scenario ran */
static void child_done(void *user, int i, int rc, const char *err)
{
  const parallel_ctx *c = user;
  if (rc == 0 && !c->v->quiet) {
    if (isatty(STDERR_FILENO) && isatty(STDOUT_FILENO))
      fprintf(stderr, "\r\033[K"); /* over the parent's progress line */
    say_done(c->o, c->v, &c->sc[i]);
  }
  else if (rc == -2)
    fprintf(stderr, "taxisim: %s: interrupted\n", c->sc[i].name);
  else if (rc != 0)
    fprintf(stderr, "taxisim: %s: %s\n", c->sc[i].name, err);
}

static int report_failure(const char *name, int r, const char *err)
{
  if (r == -2 || cli_interrupted()) {
    fprintf(stderr, "\ntaxisim: %s: %s; the PNG frames written so far are complete, the video was removed\n", name,
            err[0] ? err : "interrupted");
    return 128 + (cli_interrupted() ? cli_interrupted() : 2);
  }
  fprintf(stderr, "taxisim: %s: %s\n", name, err);
  return CLI_RUNTIME;
}

int cli_run(int argc, char **argv)
{
  run_values v = { .start = NAN, .end = NAN, .speed = NAN, .png_level = NAN, .msaa = NAN, .threads = NAN,
                   .crf = NAN, .jobs = NAN, .title_card = NAN, .end_card = NAN, .units = -1, .layout = -1, .codec = -1,
                   .backend = -1, .preset = -1 };
  const char *paths[MAX_SCENARIOS];
  int n = 0;
  const int pr = cli_parse(&cli_run_command, argc, argv, &v, paths, &n);
  if (pr != 0)
    return pr > 0 ? CLI_OK : CLI_USAGE;
  if (check_combinations(&v, n) != 0)
    return CLI_USAGE;
  char err[4600];
  tsr_backend backend = (tsr_backend)v.backend;
  if (v.backend < 0 && tsr_backend_default(&backend, err, sizeof err) != 0) {
    fprintf(stderr, "taxisim run: %s\n", err);
    return CLI_USAGE;
  }
  progress_state ps = { .show = !v.quiet && isatty(STDERR_FILENO), .verbose = v.verbose };
  tsp_run_options o = tsp_run_defaults();
  if (v.out)
    o.out_dir = v.out;
  o.no_frames = v.no_frames;
  o.no_video = v.no_video;
  o.acmi = v.acmi;
  if (!isnan(v.png_level))
    o.png_level = (int)v.png_level;
  if (!isnan(v.start))
    o.start = v.start;
  o.end = v.end;
  if (!isnan(v.speed))
    o.speed = v.speed;
  o.look.aviation_units = v.units == 1;
  o.look.compare_grid = v.layout == 1;
  if (!isnan(v.title_card))
    o.look.title_card_s = v.title_card;
  else if (o.start > 0)
    o.look.title_card_s = 0; /* a window from --start has no card unless asked: it would need frames of its own */
  if (!isnan(v.end_card))
    o.look.end_card_s = v.end_card;
  if (v.codec == 1)
    o.codec = TSO_CODEC_VP9;
  if (!isnan(v.crf))
    o.crf = (int)v.crf;
  if (v.preset >= 0)
    o.preset = presets[v.preset];
  o.render = (tsp_render_options){ .backend = backend, .msaa = isnan(v.msaa) ? 0 : (int)v.msaa,
                                   .threads = isnan(v.threads) ? 0 : (int)v.threads, .progress = show_progress,
                                   .interrupted = interrupted, .info = show_info, .user = &ps };
  o.warn = show_warning;

  /* every scenario and every setting is checked before anything is written */
  tsc_scenario *sc = ts_calloc((size_t)n, sizeof *sc);
  if (!sc) {
    fprintf(stderr, "taxisim: out of memory\n");
    return CLI_RUNTIME;
  }
  int rc = CLI_OK;
  for (int i = 0; i < n && rc == CLI_OK; i++) {
    tsc_error e;
    if (tsc_scenario_load(paths[i], v.assets, &sc[i], &e) != 0) {
      fprintf(stderr, "taxisim: %s\n", e.msg);
      rc = CLI_USAGE;
    } else if (apply_overrides(&v, &o, paths[i], &sc[i]) != 0) {
      rc = CLI_USAGE;
    }
  }
  /* two runs into one folder would mix their frames and clobber each other's files */
  for (int i = 0; i < n && rc == CLI_OK; i++) {
    for (int j = 0; j < i && rc == CLI_OK; j++)
      if (strcmp(sc[i].name, sc[j].name) == 0) {
        fprintf(stderr, "taxisim run: %s:%d and %s:%d: both scenarios are named '%s', so both would write to %s/%s/; "
                        "give each its own [scenario] name\n", paths[j], sc[j].name_line, paths[i],
                sc[i].name_line, sc[i].name, o.out_dir, sc[i].name);
        rc = CLI_USAGE;
      }
    if (rc == CLI_OK && v.compare && strcmp(sc[i].name, "compare") == 0) {
      fprintf(stderr, "taxisim run: %s:%d: [scenario] name = compare: --compare writes the combined video to %s/compare/; "
                      "rename the scenario\n", paths[i], sc[i].name_line, o.out_dir);
      rc = CLI_USAGE;
    }
  }
  if (rc == CLI_OK && v.compare && compare_one_ground(sc, paths, n) != 0)
    rc = CLI_USAGE;
  static char ffmpeg[4096];
  if (rc == CLI_OK && !v.no_video) {
    if (tso_video_find_ffmpeg(ffmpeg, sizeof ffmpeg, err, sizeof err) != 0) {
      fprintf(stderr, "taxisim: %s\n", err);
      rc = CLI_RUNTIME;
    }
    o.ffmpeg = ffmpeg;
  }
  cli_install_signals();
  const int jobs = isnan(v.jobs) ? 1 : (int)v.jobs;
  if (rc == CLI_OK && v.compare) {
    ps.name = "compare";
    err[0] = '\0';
    const int r = tsp_run_compare(sc, n, &o, err, sizeof err);
    if (r != 0) {
      rc = report_failure("compare", r, err);
    } else if (!v.quiet) {
      char dir[4400];
      if (tsp_run_folder(&o, "compare", dir, sizeof dir, err, sizeof err) == 0)
        printf("compare: %s/ (%s%s)\n", dir, v.no_frames ? "" : "frames/", v.no_video ? "" : ", compare.mp4");
    }
  } else if (rc == CLI_OK && jobs <= 1) {
    int failures = 0;
    for (int i = 0; i < n; i++) {
      ps.name = sc[i].name;
      err[0] = '\0';
      const int r = tsp_run_one(&sc[i], &o, err, sizeof err);
      if (r == 0) {
        say_done(&o, &v, &sc[i]);
        continue;
      }
      const int status = report_failure(sc[i].name, r, err);
      if (status != CLI_RUNTIME) {
        rc = status;
        break;
      }
      failures++;
    }
    if (rc == CLI_OK && failures)
      rc = CLI_RUNTIME;
  } else if (rc == CLI_OK) {
    ps.show = 0; /* one progress line per child would garble the terminal: the parent draws one */
    const char *names[MAX_SCENARIOS];
    for (int i = 0; i < n; i++)
      names[i] = sc[i].name;
    if (!v.quiet && isatty(STDERR_FILENO)) {
      ps.names = names;
      o.cases_progress = show_cases;
    }
    const parallel_ctx ctx = { sc, &o, &v };
    const int failures = tsp_run_parallel(sc, n, jobs, &o, child_done, (void *)&ctx);
    if (failures < 0)
      rc = 128 + (cli_interrupted() ? cli_interrupted() : 2);
    else if (failures > 0)
      rc = CLI_RUNTIME;
  }
  ts_free(sc);
  return rc;
}
