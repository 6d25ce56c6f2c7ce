/* A run to its folder: exactly this run's outputs afterwards (an earlier run's frames, videos and
 * log removed, a user's own files kept), compare mode, scenarios in child processes. */
#include "tt.h"

#include <dirent.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "tsp_run.h"

static tsc_scenario sc[2];

static int setup(void **st)
{
  (void)st;
  const char *names[2] = { "scenarios/lane_change_heavy_fwd.ini", "scenarios/lane_change_light_rwd.ini" };
  for (int i = 0; i < 2; i++) {
    tsc_error e;
    if (tsc_scenario_load(tt_source(names[i]), NULL, &sc[i], &e) != 0)
      return -1;
    sc[i].render.width = 64;
    sc[i].render.height = 36;
    sc[i].render.fps = 5;
  }
  return 0;
}

static int entries(const char *dir)
{
  DIR *d = opendir(dir);
  if (!d)
    return -1;
  int n = 0;
  for (struct dirent *e; (e = readdir(d));)
    n += e->d_name[0] != '.';
  closedir(d);
  return n;
}

static void touch(const char *path)
{
  FILE *f = fopen(path, "w");
  if (f) {
    fputs("x", f);
    fclose(f);
  }
}

static int exists(const char *dir, const char *name)
{
  char path[1200];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  return access(path, F_OK) == 0;
}

static void one_run_replaces_the_last(void **st)
{
  (void)st;
  char out[600], dir[800], frames[900], err[4600];
  snprintf(out, sizeof out, "%s/one", tt_tmpdir());
  tsp_run_options o = tsp_run_defaults();
  o.out_dir = out;
  o.no_video = 1;
  o.end = 2;
  assert_int_equal(tsp_run_one(&sc[0], &o, err, sizeof err), 0);
  snprintf(dir, sizeof dir, "%s/lane_change_heavy_fwd", out);
  snprintf(frames, sizeof frames, "%s/frames", dir);
  assert_int_equal(entries(frames), 11);               /* 2 s at 5 frames/s + 1 */
  assert_true(exists(dir, "trajectory.csv") && exists(dir, "summary.json"));
  /* what an earlier run made, and a user's own notes */
  touch(strcat(strcpy(err, dir), "/lane_change_heavy_fwd.mp4"));
  touch(strcat(strcpy(err, dir), "/lane_change_heavy_fwd.webm"));
  touch(strcat(strcpy(err, dir), "/ffmpeg.log"));
  touch(strcat(strcpy(err, dir), "/notes.txt"));
  touch(strcat(strcpy(err, frames), "/frame_000099.png"));
  o.end = 1;
  assert_int_equal(tsp_run_one(&sc[0], &o, err, sizeof err), 0);
  assert_int_equal(entries(frames), 6);                /* no stale frame */
  assert_false(exists(dir, "lane_change_heavy_fwd.mp4") || exists(dir, "lane_change_heavy_fwd.webm")
               || exists(dir, "ffmpeg.log"));
  assert_true(exists(dir, "notes.txt"));               /* not ours: kept */
  o.no_frames = 1;                                      /* no frames at all: the old ones go */
  assert_int_equal(tsp_run_one(&sc[0], &o, err, sizeof err), 0);
  assert_false(exists(dir, "frames"));
}

/* first in this program: fork before any GL context exists here (llvmpipe's threads could hold a
 * lock at fork time), as `taxisim run -j` does */
static void parallel_in_child_processes(void **st)
{
  (void)st;
  char out[600], dir[800];
  snprintf(out, sizeof out, "%s/par", tt_tmpdir());
  tsp_run_options o = tsp_run_defaults();
  o.out_dir = out;
  o.no_video = 1;
  o.end = 1;
  assert_int_equal(tsp_run_parallel(sc, 2, 2, &o, NULL, NULL), 0);
  snprintf(dir, sizeof dir, "%s/lane_change_heavy_fwd/frames", out);
  assert_int_equal(entries(dir), 6);
  snprintf(dir, sizeof dir, "%s/lane_change_light_rwd/frames", out);
  assert_int_equal(entries(dir), 6);
  o.out_dir = "/proc/taxisim-no";                       /* one failure each */
  assert_int_equal(tsp_run_parallel(sc, 2, 2, &o, NULL, NULL), 2);
}

static void compare_mode(void **st)
{
  (void)st;
  char out[600], dir[800], err[4600];
  snprintf(out, sizeof out, "%s/two", tt_tmpdir());
  tsp_run_options o = tsp_run_defaults();
  o.out_dir = out;
  o.no_video = 1;
  o.end = 1;
  assert_int_equal(tsp_run_compare(sc, 2, &o, err, sizeof err), 0);
  snprintf(dir, sizeof dir, "%s/compare/frames", out);
  assert_int_equal(entries(dir), 6);
  snprintf(dir, sizeof dir, "%s/lane_change_light_rwd", out);
  assert_true(exists(dir, "trajectory.csv") && !exists(dir, "frames"));
  assert_int_equal(tsp_run_compare(sc, 1, &o, err, sizeof err), -1);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(parallel_in_child_processes),
    cmocka_unit_test(one_run_replaces_the_last),
    cmocka_unit_test(compare_mode),
  };
  return cmocka_run_group_tests(tests, setup, NULL);
}
