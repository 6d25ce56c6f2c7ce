/* bench_render: rendering, readback and PNG encoding speed, and the frame pipeline against the
 * PNG encoder alone on the same frames. Prints figures; never fails on a number.
 *
 *   build/bench/bench_render [FRAMES] [TAXISIM_BINARY] [REPEATS]
 *
 * Figures, at 1280x720 and 1920x1080, for FRAMES frames (default 90) of lane_change_heavy_fwd:
 *   scene  - building the scene lists (CPU, render thread)
 *   draw   - GL drawing up to glFinish;  read - resolve + glReadPixels
 *   core-ms - CPU time of the whole process (all threads) a frame, wall-clock independent
 *   before - libpng's own zlib level 1 writer (taxisim's encoder before), 1 thread, and the
 *            frame default's CPU time and bytes against it
 *   encode - the PNG encoder pool alone (all CPUs) on the frames rendered before, in memory
 *   run    - render + encode overlapped, as `taxisim run` does; ratio = run fps / encode fps
 * "encode alone" and "run" alternate REPEATS times (default 3); their medians are printed, and
 * each repeat's ratio: the machine is shared, so a single pair of timings says little.
 * Then the peak RSS of `taxisim run` of the whole 30 s maneuver (child process, getrusage). */
#include <math.h>
#include <stdio.h>
#include <sys/resource.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>
#include <png.h>

#include "ts_sim.h"
#include "ts_trajectory.h"
#include "tsc_scenario.h"
#include "tso_frames.h"
#include "tso_png.h"
#include "tsp_render.h"
#include "tsr_renderer.h"
#include "tsv_frame.h"

/* the lowest level whose files are no larger than zlib's level 1 on the layout goldens (test_tso_png) */
#define SMALL_LEVEL 4

#ifndef BENCH_SOURCE_DIR
#define BENCH_SOURCE_DIR "."
#endif

static double now_s(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* CPU time of this process, all threads [s] */
static double cpu_s(void)
{
  struct rusage u;
  getrusage(RUSAGE_SELF, &u);
  return (double)u.ru_utime.tv_sec + (double)u.ru_stime.tv_sec + 1e-6 * (double)(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

static int cmp_double(const void *a, const void *b)
{
  const double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static double median(double *v, int n)
{
  qsort(v, (size_t)n, sizeof *v, cmp_double);
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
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

/* A tso_frames pool with one PNG folder sink (the one `taxisim run` uses) of `threads` workers. */
static tso_frames *png_pool(const tsc_scenario *sc, int w, int h, int threads, int level, const char *dir,
                            tso_sink **sink)
{
  char err[600];
  tso_frames_options fo = { .width = w, .height = h, .threads = threads, .nsinks = 1 };
  if (!(*sink = fo.sinks[0] = tso_sink_png_folder(dir, sc->name, w, h, level, err, sizeof err)))
    die("encoder", err);
  tso_frames *fp = tso_frames_start(&fo, err, sizeof err);
  if (!fp)
    die("encoder", err);
  return fp;
}

static void pool_finish(tso_frames *fp, tso_sink *sink, const char *what)
{
  char err[600];
  if (tso_frames_finish(fp, err, sizeof err, NULL) != 0 || sink->finish(sink, 1, err, sizeof err) != 0)
    die(what, err);
}

/* The encoder pool alone on the n frames held in `frames`; returns wall seconds, CPU in *cpu. */
static double encode_alone(const tsc_scenario *sc, int w, int h, int threads, int level, const uint8_t *frames,
                           int n, const char *dir, double *cpu)
{
  const size_t bytes = (size_t)w * h * 4;
  clean(dir);
  const double t0 = now_s(), c0 = cpu_s();
  tso_sink *sink;
  tso_frames *fp = png_pool(sc, w, h, threads, level, dir, &sink);
  for (int k = 0; k < n; k++) {
    uint8_t *buf = tso_frames_acquire(fp);
    memcpy(buf, frames + bytes * (size_t)k, bytes);
    tso_frames_submit(fp, buf, k, k / sc->render.fps);
  }
  pool_finish(fp, sink, "encoder");
  *cpu = cpu_s() - c0;
  return now_s() - t0;
}

/* The bytes of frame_000000.png .. frame_(n-1).png in dir */
static long frame_bytes(const char *dir, int n)
{
  long sum = 0;
  for (int k = 0; k < n; k++) {
    char path[600];
    struct stat st;
    snprintf(path, sizeof path, "%s/frame_%06d.png", dir, k);
    if (stat(path, &st) != 0)
      return -1;
    sum += (long)st.st_size;
  }
  return sum;
}

/* The PNG encoder taxisim had before (libpng's own writer: zlib level 1, unfiltered rows, the
 * alpha byte stripped by libpng) on the same frames, one thread; returns wall seconds, CPU in
 * *cpu and the bytes of all the files in *bytes. */
static double zlib_reference(int w, int h, const uint8_t *frames, int n, const char *dir, double *cpu, long *bytes)
{
  const size_t size = (size_t)w * h * 4;
  png_bytep *rows = malloc((size_t)h * sizeof *rows);
  if (!rows)
    die("memory", "rows");
  clean(dir);
  const double t0 = now_s(), c0 = cpu_s();
  for (int k = 0; k < n; k++) {
    char path[600];
    snprintf(path, sizeof path, "%s/frame_%06d.png", dir, k);
    FILE *f = fopen(path, "wb");
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!f || !info || setjmp(png_jmpbuf(png)))
      die("zlib reference", path);
    for (int y = 0; y < h; y++) /* bottom-up GL rows */
      rows[y] = (png_bytep)frames + size * (size_t)k + (size_t)(h - 1 - y) * (size_t)w * 4;
    png_init_io(png, f);
    png_set_IHDR(png, info, (png_uint_32)w, (png_uint_32)h, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_compression_level(png, 1);
    png_set_filter(png, 0, PNG_FILTER_NONE);
    png_write_info(png, info);
    png_set_filler(png, 0, PNG_FILLER_AFTER);
    png_write_image(png, rows);
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    fclose(f);
  }
  *cpu = cpu_s() - c0;
  const double t = now_s() - t0;
  *bytes = frame_bytes(dir, n);
  free(rows);
  return t;
}

static void bench_size(tsc_scenario *sc, const ts_trajectory *tr, int w, int h, int n, int reps, const char *dir)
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
  memset(frames, 1, bytes * (size_t)n); /* fault its pages in now (not 0: that would become calloc) */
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
  const double c_render0 = cpu_s();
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
  const double c_render = cpu_s() - c_render0;

  /* 2. one encoder thread, for the per-core figure */
  double c_encode1;
  const double t_encode1 = encode_alone(sc, w, h, 1, TSO_PNG_FRAME_LEVEL, frames, n, dir, &c_encode1);
  const long bytes1 = frame_bytes(dir, n);
  double c_level2;
  const double t_level2 = encode_alone(sc, w, h, 1, SMALL_LEVEL, frames, n, dir, &c_level2);
  const long bytes2 = frame_bytes(dir, n);
  double c_zlib;
  long bytes_zlib;
  const double t_zlib = zlib_reference(w, h, frames, n, dir, &c_zlib, &bytes_zlib);

  /* 3. the encoder pool alone (all CPUs) and 4. the pipeline `taxisim run` uses (tsp_render into
   * a PNG folder sink), rendering while the encoders run; alternated, so that both see the same
   * machine */
  enum { MAX_REPS = 15 };
  double te[MAX_REPS], tr_[MAX_REPS], ratio[MAX_REPS], ce[MAX_REPS], cr[MAX_REPS];
  if (reps > MAX_REPS)
    reps = MAX_REPS;
  for (int rep = 0; rep < reps; rep++) {
    te[rep] = encode_alone(sc, w, h, 0, TSO_PNG_FRAME_LEVEL, frames, n, dir, &ce[rep]);
    clean(dir);
    const double t0 = now_s(), c0 = cpu_s();
    tso_sink *png = tso_sink_png_folder(dir, sc->name, w, h, TSO_PNG_FRAME_LEVEL, err, sizeof err);
    const tsp_render_options o = { .backend = TSR_BACKEND_OSMESA };
    if (!png || tsp_render(&show, &o, &png, 1, err, sizeof err) != 0)
      die("pipeline", err);
    tr_[rep] = now_s() - t0;
    cr[rep] = cpu_s() - c0;
    ratio[rep] = te[rep] / tr_[rep];
  }
  char ratios[MAX_REPS * 8] = "";
  for (int rep = 0; rep < reps; rep++)
    snprintf(ratios + strlen(ratios), sizeof ratios - strlen(ratios), " %.2f", ratio[rep]);
  const double t_encode = median(te, reps), t_run = median(tr_, reps), c_enc = median(ce, reps),
               c_run = median(cr, reps), ratio_med = median(ratio, reps);

  printf("%dx%d, %d frames (%s)\n", w, h, n, tsr_renderer_info(r));
  printf("  scene build          %7.2f ms/frame  %7.1f frames/s\n", 1e3 * t_scene / n, n / t_scene);
  printf("  draw (to glFinish)   %7.2f ms/frame  %7.1f frames/s\n", 1e3 * t_draw / n, n / t_draw);
  printf("  readback             %7.2f ms/frame  %7.1f frames/s\n", 1e3 * t_read / n, n / t_read);
  printf("  scene+draw+readback  %7.2f ms/frame  %7.1f frames/s  %6.2f core-ms/frame\n",
         1e3 * (t_scene + t_draw + t_read) / n, n / (t_scene + t_draw + t_read), 1e3 * c_render / n);
  printf("  PNG before: zlib 1   %7.2f ms/frame  %7.1f frames/s  %6.2f core-ms/frame (%.0f bytes/frame)\n",
         1e3 * t_zlib / n, n / t_zlib, 1e3 * c_zlib / n, (double)bytes_zlib / n);
  printf("  PNG encode, 1 thread %7.2f ms/frame  %7.1f frames/s  %6.2f core-ms/frame (level %d, %.0f bytes/frame)\n",
         1e3 * t_encode1 / n, n / t_encode1, 1e3 * c_encode1 / n, TSO_PNG_FRAME_LEVEL, (double)bytes1 / n);
  printf("  PNG level %d, 1 thread%7.2f ms/frame  %7.1f frames/s  %6.2f core-ms/frame (%.0f bytes/frame)\n",
         SMALL_LEVEL, 1e3 * t_level2 / n, n / t_level2, 1e3 * c_level2 / n, (double)bytes2 / n);
  printf("  against before (target <= 0.5 of the CPU time, no larger files): level %d %.2f, files %+.1f %%;"
         " level %d %.2f, files %+.1f %%\n", TSO_PNG_FRAME_LEVEL, c_encode1 / c_zlib, 100.0 * bytes1 / bytes_zlib - 100,
         SMALL_LEVEL, c_level2 / c_zlib, 100.0 * bytes2 / bytes_zlib - 100);
  printf("  PNG encode alone     %7.2f ms/frame  %7.1f frames/s  %6.2f core-ms/frame (%ld threads)\n",
         1e3 * t_encode / n, n / t_encode, 1e3 * c_enc / n, sysconf(_SC_NPROCESSORS_ONLN));
  printf("  run (overlapped)     %7.2f ms/frame  %7.1f frames/s  %6.2f core-ms/frame\n", 1e3 * t_run / n,
         n / t_run, 1e3 * c_run / n);
  printf("  ratio run / encode alone: %.2f (target >= 0.80; each of %d repeats:%s)\n", ratio_med, reps, ratios);
  /* with both phases CPU-bound on the same cores, the ratio tends to encode / (encode + render) */
  printf("  CPU bound on %ld cores: encode / (encode + render) = %.2f\n", sysconf(_SC_NPROCESSORS_ONLN),
         c_enc / (c_enc + c_render));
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
  const int reps = argc > 3 && atoi(argv[3]) > 0 ? atoi(argv[3]) : 3;
  tsc_scenario *sc = malloc(sizeof *sc);
  tsc_error e;
  if (tsc_scenario_load(BENCH_SOURCE_DIR "/scenarios/lane_change_heavy_fwd.ini", NULL, sc, &e) != 0)
    die("scenario", e.msg);
  ts_trajectory tr = { 0 };
  if (ts_trajectory_simulate(&sc->model, &tr) != 0)
    die("simulation", "failed");
  const char *dir = scratch_dir();
  printf("bench_render: frames written to %s (%s)\n", dir, strncmp(dir, "/dev/shm", 8) == 0 ? "tmpfs" : "disk");
  bench_size(sc, &tr, 1280, 720, n, reps, dir);
  bench_size(sc, &tr, 1920, 1080, n, reps, dir);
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
