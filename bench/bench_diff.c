/* bench_diff: speed of the image comparison behind `taxisim diff`, on real 1920x1080 frames.
 * Prints figures; never fails on a number.
 *
 *   build/bench/bench_diff [TAXISIM]
 *
 * tsd_compare alone (median of 15) on an identical pair, on two consecutive frames (the aircraft
 * moved), with --ignore-aa and with the diff image; PNG decoding of a frame; then the whole command
 * `taxisim diff A.png B.png` (median of 7 runs) and a folder of 60 frame pairs on 1 and 2 threads. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>

#include "ts_trajectory.h"
#include "tsc_scenario.h"
#include "tsd_diff.h"
#include "tso_png.h"
#include "tso_sink.h"
#include "tsp_render.h"
#include "tsp_show.h"

#ifndef BENCH_SOURCE_DIR
#define BENCH_SOURCE_DIR "."
#endif

enum { W = 1920, H = 1080, REPS = 15 };

static double now_s(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int cmp_d(const void *a, const void *b)
{
  const double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

static double median(double *v, int n)
{
  qsort(v, (size_t)n, sizeof *v, cmp_d);
  return v[n / 2];
}

static double time_compare(const uint8_t *a, const uint8_t *b, int ignore_aa, uint8_t *diff, tsd_result *r)
{
  double t[REPS];
  tsd_options o = tsd_options_defaults();
  o.ignore_aa = ignore_aa;
  for (int i = 0; i < REPS; i++) {
    const double t0 = now_s();
    tsd_compare(a, b, W, H, &o, r, diff);
    t[i] = now_s() - t0;
  }
  return 1e3 * median(t, REPS);
}

static double time_command(const char *cmd, int reps)
{
  double t[16];
  for (int i = 0; i < reps; i++) {
    const double t0 = now_s();
    if (system(cmd) < 0)
      return -1;
    t[i] = now_s() - t0;
  }
  return 1e3 * median(t, reps);
}

int main(int argc, char **argv)
{
  gsl_set_error_handler_off();
  const char *taxisim = argc > 1 ? argv[1] : "build/taxisim";
  static tsc_scenario sc;
  tsc_error e;
  if (tsc_scenario_load(BENCH_SOURCE_DIR "/scenarios/lane_change_heavy_fwd.ini", NULL, &sc, &e) != 0) {
    fprintf(stderr, "bench_diff: %s\n", e.msg);
    return 1;
  }
  ts_trajectory tr = { 0 };
  ts_trajectory_simulate(&sc.model, &tr);
  char err[600];
  sc.render.width = W;
  sc.render.height = H;
  /* the frames come from the pipeline `taxisim run` uses: 61 frames from 7 s at 30 frames/s */
  tsp_show show = tsp_show_one(&sc, &tr, NULL);
  show.timeline = (tsp_timeline){ 7.0, 9.0, 30.0, 1.0, 0.0 };

  char dir[256];
  snprintf(dir, sizeof dir, "%s/taxisim-bench-diff-%d", access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp", (int)getpid());
  char da[300], db[300];
  snprintf(da, sizeof da, "%s/a", dir);
  snprintf(db, sizeof db, "%s/b", dir);
  mkdir(dir, 0755);
  mkdir(da, 0755);
  mkdir(db, 0755);
  tso_sink *png = tso_sink_png_folder(da, "bench_diff", W, H, 1, err, sizeof err);
  const tsp_render_options ro = { .backend = TSR_BACKEND_OSMESA };
  if (!png || tsp_render(&show, &ro, &png, 1, err, sizeof err) != 0) {
    fprintf(stderr, "bench_diff: %s\n", err);
    return 1;
  }
  /* folders: frame k of the run against frame k+1, 60 pairs (b's files are hard links to a's) */
  for (int k = 0; k < 60; k++) {
    char from[400], to[400];
    snprintf(from, sizeof from, "%s/frame_%06d.png", da, k + 1);
    snprintf(to, sizeof to, "%s/frame_%06d.png", db, k);
    if (link(from, to) != 0) {
      perror(to);
      return 1;
    }
  }
  char last[400];
  snprintf(last, sizeof last, "%s/frame_%06d.png", da, 60);
  unlink(last);
  uint8_t *diff = malloc((size_t)W * H * 4);
  char pa[400], pb[400];
  snprintf(pa, sizeof pa, "%s/frame_000000.png", da);
  snprintf(pb, sizeof pb, "%s/frame_000000.png", db);
  int w, h;
  uint8_t *ia, *ib;
  double t[REPS];
  for (int i = 0; i < REPS; i++) {
    const double t0 = now_s();
    tso_png_read(pa, &ia, &w, &h, err, sizeof err);
    t[i] = now_s() - t0;
    free(ia);
  }
  const double t_decode = 1e3 * median(t, REPS);
  tso_png_read(pa, &ia, &w, &h, err, sizeof err);
  tso_png_read(pb, &ib, &w, &h, err, sizeof err);
  tsd_result res;
  printf("bench_diff: 1920x1080 rendered frames, 1/30 s apart\n");
  printf("  compare, identical pair            %6.2f ms\n", time_compare(ia, ia, 0, NULL, &res));
  const double t_pair = time_compare(ia, ib, 0, NULL, &res);
  printf("  compare, consecutive frames        %6.2f ms  (%ld pixels differ, %.2f %%)\n", t_pair, res.diff_pixels,
         100 * res.diff_ratio);
  const double t_aa = time_compare(ia, ib, 1, NULL, &res); /* before reading res: argument order is unspecified */
  printf("  compare, with --ignore-aa          %6.2f ms  (%ld anti-aliasing, %ld left)\n", t_aa, res.aa_pixels,
         res.diff_pixels);
  printf("  compare, with the diff image       %6.2f ms\n", time_compare(ia, ib, 0, diff, &res));
  printf("  PNG decode of one frame            %6.2f ms\n", t_decode);
  if (access(taxisim, X_OK) == 0) {
    char cmd[1200];
    snprintf(cmd, sizeof cmd, "'%s' diff '%s' '%s' --quiet > /dev/null", taxisim, pa, pb);
    printf("  taxisim diff A.png B.png, whole     %6.2f ms  (process, 2 PNG decodes, compare)\n", time_command(cmd, 7));
    snprintf(cmd, sizeof cmd, "'%s' diff '%s' '%s' --quiet --threads 1 > /dev/null", taxisim, da, db);
    const double t1 = time_command(cmd, 3);
    snprintf(cmd, sizeof cmd, "'%s' diff '%s' '%s' --quiet --threads 2 > /dev/null", taxisim, da, db);
    const double t2 = time_command(cmd, 3);
    printf("  folders of 60 pairs, 1 thread      %6.0f ms  (%.1f ms a pair)\n", t1, t1 / 60);
    printf("  folders of 60 pairs, 2 threads     %6.0f ms  (%.1f ms a pair, %.2fx)\n", t2, t2 / 60, t1 / t2);
  }
  char cmd[400];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
  if (system(cmd) != 0)
    fprintf(stderr, "bench_diff: could not remove %s\n", dir);
  free(ia);
  free(ib);
  free(diff);
  ts_trajectory_free(&tr);
  return 0;
}
