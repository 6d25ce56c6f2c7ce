/* bench_sweep: 1,000 cases of the paper's 30 s lane change (mass and CG drawn), summary only,
 * through tsp_sweep_run on N threads of one process, as `taxisim sweep -j N` runs them. Prints
 * the wall time, cases per second and the CPU time of the process (on a loaded machine the wall
 * time is the CPU time over the cores it got). Never fails on a number.
 *
 *   build/bench/bench_sweep [CASES [THREADS]]     (default 1000 and 2) */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>

#include "tsp_sweep.h"

#ifndef BENCH_SOURCE_DIR
#define BENCH_SOURCE_DIR "."
#endif

static double cpu_s(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static double wall_s(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int main(int argc, char **argv)
{
  const long cases = argc > 1 ? atol(argv[1]) : 1000;
  const int threads = argc > 2 ? atoi(argv[2]) : 2;
  gsl_set_error_handler_off();
  char dir[] = "/tmp/taxisim-bench-sweep-XXXXXX";
  if (!mkdtemp(dir))
    return 1;
  char plan[4200];
  snprintf(plan, sizeof plan, "%s/bench.ini", dir);
  FILE *f = fopen(plan, "w");
  if (!f)
    return 1;
  fprintf(f, "[sweep]\nname = bench\nbase = %s/scenarios/lane_change_heavy_fwd.ini\nseed = 1\nruns = %ld\n"
             "[vary]\naircraft.mass = uniform(50000, 70000)\naircraft.cg = uniform(18, 36)\n", BENCH_SOURCE_DIR, cases);
  fclose(f);
  static tsp_sweep s;
  char err[1400];
  tsp_sweep_options o = { .out_dir = dir, .jobs = threads };
  if (tsp_sweep_open(&s, plan, &o, err, sizeof err) != 0 || tsp_sweep_prepare(&s, &o, err, sizeof err) != 0) {
    fprintf(stderr, "bench_sweep: %s\n", err);
    return 1;
  }
  tsp_sweep_counts c;
  const double t0 = wall_s(), c0 = cpu_s();
  const int rc = tsp_sweep_run(&s, 0, s.plan.ncases - 1, &o, &c, err, sizeof err);
  const double dt = wall_s() - t0, cpu = cpu_s() - c0;
  long rows = 0;
  char path[4400];
  snprintf(path, sizeof path, "%s/bench", dir);
  const double t1 = wall_s();
  const int mrc = rc == 0 ? tsp_sweep_merge(path, &rows, err, sizeof err) : -1;
  const double dm = wall_s() - t1;
  tsp_sweep_close(&s);
  printf("%ld cases of a 30 s lane change (50 Hz samples, summary only) on %d threads: %.2f s, %.0f cases/s "
         "(CPU %.2f s, %.2f ms a case); merge %.2f s (%ld ran, %ld failed)\n", cases, threads, dt, (double)cases / dt,
         cpu, 1e3 * cpu / (double)cases, dm, c.ran, c.failed);
  char cmd[4300];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
  if (system(cmd) != 0)
    fprintf(stderr, "bench_sweep: could not remove %s\n", dir);
  return rc != 0 || mrc != 0;
}
