/* Allocation failure in the scenario loader and the core is reported, not a crash: each case runs
 * in a child process whose address space is capped just above what it already uses. (Skipped in
 * the sanitizer build: AddressSanitizer reserves terabytes of address space.) */
#include "tt.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "ts_trajectory.h"
#include "tsc_scenario.h"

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

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(loader_reports_out_of_memory),
    cmocka_unit_test(trajectory_reports_out_of_memory),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
