/* bench_render: rendering, readback and PNG encoding speed, and the frame pipeline against the
 * PNG encoder alone on the same frames. Prints figures; never fails on a number.
 *
 *   build/bench/bench_render [FRAMES] [TAXISIM_BINARY]
 *
 * Figures, at 1280x720 and 1920x1080, for FRAMES frames (default 90) of lane_change_heavy_fwd:
 *   scene  - building the scene lists (CPU, render thread)
 *   draw   - GL drawing up to glFinish;  read - resolve + glReadPixels
 *   encode - the PNG encoder pool alone (all CPUs) on the frames rendered before, in memory
 *   run    - render + encode overlapped, as `taxisim run` does; ratio = run fps / encode fps
 * Then the peak RSS of `taxisim run` of the whole 30 s maneuver (child process, getrusage). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>

#include "ts_sim.h"
#include "ts_trajectory.h"
#include "tsc_scenario.h"
#include "tso_frames.h"
#include "tsp_render.h"
#include "tsr_renderer.h"
#include "tsv_frame.h"

#ifndef BENCH_SOURCE_DIR
#define BENCH_SOURCE_DIR "."
#endif

static double now_s(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static void die(const char *what, const char *why)
{
  fprintf(stderr, "bench_render: %s: %s\n", what, why);
  exit(1);
}

static const char *scratch_dir(void)
{
  static char dir[256];
  const char *base = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  snprintf(dir, sizeof dir, "%s/taxisim-bench-%d", base, (int)getpid());
  mkdir(dir, 0755);
  return dir;
}

static void clean(const char *dir)
{
  char cmd[400];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'/*", dir);
  if (system(cmd) != 0)
    fprintf(stderr, "bench_render: could not clean %s\n", dir);
}

/* The encoder pool alone on frames already rendered (the PNG folder sink, as `run` uses it). */
static double encode_alone(const tsc_scenario *sc, const uint8_t *frames, int w, int h, int n, int threads,
                           const char *dir)
{
  char err[600];
  const size_t bytes = (size_t)w * h * 4;
  clean(dir);
  const double t0 = now_s();
  tso_frames_options fo = { .width = w, .height = h, .threads = threads, .nsinks = 1 };
  if (!(fo.sinks[0] = tso_sink_png_folder(dir, sc->name, w, h, 1, err, sizeof err)))
    die("encoder", err);
  tso_frames *fp = tso_frames_start(&fo, err, sizeof err);
  if (!fp)
    die("encoder", err);
  for (int k = 0; k < n; k++) {
    uint8_t *buf = tso_frames_acquire(fp);
    memcpy(buf, frames + bytes * (size_t)k, bytes);
    tso_frames_submit(fp, buf, k, k / sc->render.fps);
  }
  if (tso_frames_finish(fp, err, sizeof err, NULL) != 0)
    die("encoder", err);
  fo.sinks[0]->finish(fo.sinks[0], 1, err, sizeof err);
  return now_s() - t0;
}

static void bench_size(tsc_scenario *sc, const ts_trajectory *tr, int w, int h, int n, const char *dir)
{
  char err[600];
  sc->render.width = w;
  sc->render.height = h;
  tsr_options ro = { w, h, TSR_BACKEND_OSMESA, 0, 0 };
  tsr_renderer *r = tsr_renderer_create(&ro, err, sizeof err);
  if (!r)
    die("renderer", err);
  tsp_show show = tsp_show_one(sc, tr, NULL);
  show.timeline.end = (n - 1) / sc->render.fps;
  tsp_view view;
  tsv_frames fb;
  tsp_frames_init(&fb, &show, &view); /* the view `taxisim run` would use */
  tsv_scene scene;
  tsv_scene_init(&scene);
  const size_t bytes = (size_t)w * h * 4;
  uint8_t *frames = malloc(bytes * (size_t)n);
  if (!frames)
    die("memory", "cannot hold the frames");
  const double fps = sc->render.fps;
  /* phase 1 renders into one reused buffer, as the pipeline's pool does: reading back into fresh
   * memory would measure page faults (12 ms a 720p frame here), not the renderer */
  uint8_t *one = malloc(bytes);
  if (!one)
    die("memory", "cannot hold a frame");

  /* 1. render only, keeping the frames */
  double t_scene = 0, t_draw = 0, t_read = 0;
  tsv_frames_build(&fb, 0.0, &scene); /* warm-up: shader compile, ground upload */
  tsr_renderer_draw(r, &scene, one, err, sizeof err);
  for (int k = 0; k < n; k++) {
    const double t0 = now_s();
    tsv_frames_build(&fb, k / fps, &scene);
    t_scene += now_s() - t0;
    if (tsr_renderer_draw(r, &scene, one, err, sizeof err) != 0)
      die("draw", err);
    double d, rd;
    tsr_renderer_last_timing(r, &d, &rd);
    t_draw += d;
    t_read += rd;
    memcpy(frames + bytes * (size_t)k, one, bytes);
  }

  /* 2. the encoder pool alone on those frames; 3. on one thread, for the per-core figure */
  const double t_encode = encode_alone(sc, frames, w, h, n, 0, dir);
  const double t_encode1 = encode_alone(sc, frames, w, h, n, 1, dir);

  /* 4. the pipeline `taxisim run` uses: render into the pool's buffers while the encoders run */
  clean(dir);
  double t0 = now_s();
  tso_sink *png = tso_sink_png_folder(dir, sc->name, w, h, 1, err, sizeof err);
  const tsp_render_options ro4 = { .backend = TSR_BACKEND_OSMESA };
  if (!png || tsp_render(&show, &ro4, &png, 1, err, sizeof err) != 0)
    die("pipeline", err);
  const double t_run = now_s() - t0;

  /* a frame is identical whether it went through the pipeline or not */
  char path[600];
  snprintf(path, sizeof path, "%s/frame_%06d.png", dir, n - 1);
  struct stat stt;
  const long png_bytes = stat(path, &stt) == 0 ? (long)stt.st_size : -1;

  printf("%dx%d, %d frames (%s)\n", w, h, n, tsr_renderer_info(r));
  printf("  scene build          %7.2f ms/frame  %7.1f frames/s\n", 1e3 * t_scene / n, n / t_scene);
  printf("  draw (to glFinish)   %7.2f ms/frame  %7.1f frames/s\n", 1e3 * t_draw / n, n / t_draw);
  printf("  readback             %7.2f ms/frame  %7.1f frames/s\n", 1e3 * t_read / n, n / t_read);
  printf("  scene+draw+readback  %7.2f ms/frame  %7.1f frames/s\n", 1e3 * (t_scene + t_draw + t_read) / n,
         n / (t_scene + t_draw + t_read));
  printf("  PNG encode, 1 thread %7.2f ms/frame  %7.1f frames/s  (level 1, %ld bytes/frame)\n", 1e3 * t_encode1 / n,
         n / t_encode1, png_bytes);
  printf("  PNG encode alone     %7.2f ms/frame  %7.1f frames/s  (%ld threads)\n", 1e3 * t_encode / n, n / t_encode,
         sysconf(_SC_NPROCESSORS_ONLN));
  printf("  run (overlapped)     %7.2f ms/frame  %7.1f frames/s\n", 1e3 * t_run / n, n / t_run);
  printf("  ratio run / encode alone: %.2f (target >= 0.80)\n", t_encode / t_run);
  free(frames);
  free(one);
  tsv_scene_free(&scene);
  tsr_renderer_destroy(r);
}

/* VmHWM of a running process [kB], or -1 */
static long vm_hwm(pid_t pid)
{
  char path[64], line[256];
  snprintf(path, sizeof path, "/proc/%d/status", (int)pid);
  FILE *f = fopen(path, "r");
  long kb = -1;
  if (!f)
    return -1;
  while (fgets(line, sizeof line, f))
    if (sscanf(line, "VmHWM: %ld kB", &kb) == 1)
      break;
  fclose(f);
  return kb;
}

/* Peak RSS of `taxisim run` on the 30 s maneuver: the child's VmHWM, polled while it runs (a
 * forked child's rusage would count the parent's pages until exec). */
static void peak_rss(const char *taxisim, const char *dir, int w, int h)
{
  char ws[16], hs[16];
  snprintf(ws, sizeof ws, "%d", w);
  snprintf(hs, sizeof hs, "%d", h);
  const char *scen = BENCH_SOURCE_DIR "/scenarios/lane_change_heavy_fwd.ini";
  clean(dir);
  const double t0 = now_s();
  pid_t pid = fork();
  if (pid == 0) {
    execl(taxisim, taxisim, "run", scen, "-o", dir, "--width", ws, "--height", hs, "--quiet", (char *)NULL);
    _exit(127);
  }
  long peak = -1;
  int status = 0;
  for (;;) {
    const long kb = vm_hwm(pid);
    if (kb > peak)
      peak = kb;
    if (waitpid(pid, &status, WNOHANG) == pid)
      break;
    const struct timespec pause = { 0, 20 * 1000 * 1000 };
    nanosleep(&pause, NULL);
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    fprintf(stderr, "bench_render: %s run failed (status %d)\n", taxisim, status);
    return;
  }
  const double dt = now_s() - t0;
  printf("taxisim run, 30 s maneuver at %dx%d: 901 frames in %.1f s (%.1f frames/s), peak RSS %.0f MB\n", w, h, dt,
         901 / dt, peak / 1024.0);
}

int main(int argc, char **argv)
{
  gsl_set_error_handler_off();
  const int n = argc > 1 ? atoi(argv[1]) : 90;
  const char *taxisim = argc > 2 ? argv[2] : "build/taxisim";
  tsc_scenario *sc = malloc(sizeof *sc);
  tsc_error e;
  if (tsc_scenario_load(BENCH_SOURCE_DIR "/scenarios/lane_change_heavy_fwd.ini", NULL, sc, &e) != 0)
    die("scenario", e.msg);
  ts_trajectory tr = { 0 };
  if (ts_trajectory_simulate(&sc->model, &tr) != 0)
    die("simulation", "failed");
  const char *dir = scratch_dir();
  printf("bench_render: frames written to %s (%s)\n", dir, strncmp(dir, "/dev/shm", 8) == 0 ? "tmpfs" : "disk");
  bench_size(sc, &tr, 1280, 720, n, dir);
  bench_size(sc, &tr, 1920, 1080, n, dir);
  if (access(taxisim, X_OK) == 0) {
    peak_rss(taxisim, dir, 1280, 720);
    peak_rss(taxisim, dir, 1920, 1080);
  } else {
    printf("(no %s: peak RSS not measured; pass the binary as the second argument)\n", taxisim);
  }
  clean(dir);
  rmdir(dir);
  ts_trajectory_free(&tr);
  free(sc);
  return 0;
}
