/* Allocation failure is reported, never a crash, a leak or a half-written output.
 *
 * 1. Fault injection (ts_alloc.h): for every N, the Nth allocation of scenario loading, of scene
 *    building and of the frame pipeline (renderer, frame pool, PNG files) fails; each must return
 *    a clean error that says so. The sanitizer build runs this too, and LeakSanitizer checks that
 *    no error path leaks.
 * 2. Allocations outside our hook (GSL, libc): each case in a child process whose address space
 *    is capped just above what it already uses. (Skipped under AddressSanitizer, which reserves
 *    terabytes of address space.) */
#include "tt.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "ts_alloc.h"
#include "ts_trajectory.h"
#include "tsc_scenario.h"
#include "tsp_render.h"

#if defined(__SANITIZE_ADDRESS__)
#define UNDER_ASAN 1
#else
#define UNDER_ASAN 0
#endif

static long vm_size_kb(void)
{
  FILE *f = fopen("/proc/self/status", "r");
  char line[256];
  long kb = -1;
  while (f && fgets(line, sizeof line, f))
    if (sscanf(line, "VmSize: %ld kB", &kb) == 1)
      break;
  if (f)
    fclose(f);
  return kb;
}

static void cap_address_space(long extra_kb)
{
  struct rlimit rl;
  rl.rlim_cur = rl.rlim_max = (rlim_t)(vm_size_kb() + extra_kb) * 1024;
  setrlimit(RLIMIT_AS, &rl);
}

/* Runs body in a child with the cap; the child exits 0 when body returns 1. */
static void in_capped_child(int (*body)(void), long extra_kb)
{
  fflush(stdout);
  const pid_t pid = fork();
  if (pid == 0) {
    cap_address_space(extra_kb);
    _exit(body() ? 0 : 3);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status))
    fail_msg("the child crashed (signal %d)", WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  assert_int_equal(WEXITSTATUS(status), 0);
}

static int loader_body(void)
{
  static tsc_scenario sc;
  tsc_error err;
  const int rc = tsc_scenario_load(tt_source("scenarios/lane_change_heavy_fwd.ini"), NULL, &sc, &err);
  if (!(rc == -1 && strstr(err.msg, "out of memory") != NULL))
    fprintf(stderr, "loader under a capped address space: rc %d: %s\n", rc, err.msg);
  return rc == -1 && strstr(err.msg, "out of memory") != NULL;
}

static int trajectory_body(void)
{
  ts_model m;
  tt_a319(&m, 60000, 25);
  tt_throttle(&m, 0.2);
  m.duration = 3600;
  m.sample_rate = 100;   /* 360 001 samples, 86 MB: more than the cap allows */
  ts_trajectory tr = { 0 };
  const int rc = ts_trajectory_simulate(&m, &tr);
  const int ok = rc == -1 && tr.n > 0;  /* stopped cleanly with what fitted */
  ts_trajectory_free(&tr);
  return ok;
}

static void loader_reports_out_of_memory(void **st)
{
  (void)st;
  if (UNDER_ASAN)
    skip();
  in_capped_child(loader_body, 256);   /* the 1 MiB read buffer does not fit */
}

static void trajectory_reports_out_of_memory(void **st)
{
  (void)st;
  if (UNDER_ASAN)
    skip();
  in_capped_child(trajectory_body, 8192);
}

/* Runs op with the Nth allocation failing, for N = 1, 2, ... until op no longer reaches the
 * fault; each failure must be reported (op returns nonzero with a message about memory). */
/* "memory" in msg, any case ("Out of memory" from libpng, "out of memory" from ours) */
static int says_memory(const char *msg)
{
  for (const char *p = msg; *p; p++)
    if (strncmp(p, "memory", 6) == 0 || strncmp(p, "Memory", 6) == 0)
      return 1;
  return 0;
}

static long every_allocation_fails_in_turn(int (*op)(char *err, size_t cap), const char *what)
{
  char err[4600];
  for (long n = 1;; n++) {
    err[0] = '\0';
    ts_alloc_fail_at(n);
    const int rc = op(err, sizeof err);
    const int reached = ts_alloc_failed();
    ts_alloc_fail_at(0);
    if (!reached) {
      if (rc != 0)
        fail_msg("%s: failed without a fault (allocation %ld): %s", what, n, err);
      printf("  %s: %ld allocations, each failure reported\n", what, n - 1);
      return n - 1;
    }
    if (rc == 0)
      fail_msg("%s: allocation %ld failed, yet it reported success", what, n);
    if (!says_memory(err) && !strstr(err, "cannot start the frame encoders"))
      fail_msg("%s: allocation %ld failed with '%s', which does not say so", what, n, err);
  }
}

static tsc_scenario loaded;
static ts_trajectory traj;

static int load_op(char *err, size_t cap)
{
  tsc_error e;
  const int rc = tsc_scenario_load(tt_source("scenarios/lane_change_heavy_fwd.ini"), NULL, &loaded, &e);
  if (rc != 0)
    snprintf(err, cap, "%s", e.msg);
  return rc;
}

static void scenario_loading_every_allocation(void **st)
{
  (void)st;
  assert_true(every_allocation_fails_in_turn(load_op, "scenario loading") > 5);
}

static int scene_op(char *err, size_t cap)
{
  tsp_show show = tsp_show_one(&loaded, &traj, NULL);
  tsp_view v;
  tsv_frames f;
  tsp_frames_init(&f, &show, &v);
  tsv_scene sc;
  tsv_scene_init(&sc);
  int rc = 0;
  for (double t = 0; t <= 12 && rc == 0; t += 6)
    if (tsv_frames_build(&f, t, &sc) != 0) {
      snprintf(err, cap, "out of memory building the scene at %g s", t);
      rc = -1;
    }
  tsv_scene_free(&sc);
  return rc;
}

static int pipeline_op(char *err, size_t cap)
{
  tsp_show show = tsp_show_one(&loaded, &traj, NULL);
  show.timeline = (tsp_timeline){ 6, 6.4, 5, 1, 0 }; /* 3 frames */
  char dir[600];
  snprintf(dir, sizeof dir, "%s/frames", tt_tmpdir());
  mkdir(dir, 0755);
  tso_sink *png = tso_sink_png_folder(dir, "faults", loaded.render.width, loaded.render.height, 1, err, cap);
  if (!png)
    return -1;
  const tsp_render_options o = { .threads = 2 };
  return tsp_render(&show, &o, &png, 1, err, cap);
}

static void scene_and_pipeline_every_allocation(void **st)
{
  (void)st;
  char err[1100];
  assert_int_equal(load_op(err, sizeof err), 0);
  loaded.render.width = 64;
  loaded.render.height = 36;
  traj = (ts_trajectory){ 0 };
  assert_int_equal(ts_trajectory_simulate(&loaded.model, &traj), 0);
  assert_true(every_allocation_fails_in_turn(scene_op, "scene building") > 2);
  assert_true(every_allocation_fails_in_turn(pipeline_op, "frame pipeline") > 10);
  ts_trajectory_free(&traj);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    /* the capped address space first: the heap of the tests below would leave room in it */
    cmocka_unit_test(loader_reports_out_of_memory),
    cmocka_unit_test(trajectory_reports_out_of_memory),
    cmocka_unit_test(scenario_loading_every_allocation),
    cmocka_unit_test(scene_and_pipeline_every_allocation),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
