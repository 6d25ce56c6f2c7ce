/* bench_physics: simulation speed of the ground model, without any output: the paper's lane change
 * (linear tyres, no load transfer), the same with the default saturating tyres and load transfer,
 * and the Physics II scenarios. Prints figures; never fails on a number.
 *
 *   build/bench/bench_physics [REPS]
 *
 * Each line is the median of REPS runs (default 21) of ts_sim from start to end, CPU time of this
 * process, and what 1000 such runs cost on 2 cores. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <gsl/gsl_errno.h>

#include "ts_sim.h"
#include "tsc_scenario.h"

#ifndef BENCH_SOURCE_DIR
#define BENCH_SOURCE_DIR "."
#endif

static double cpu_s(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
  const double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

static double run_once(const ts_model *m, size_t *samples)
{
  ts_sim sim;
  if (ts_sim_init(&sim, m) != 0)
    exit(1);
  ts_sample s;
  size_t n = 0;
  const double t0 = cpu_s();
  while (ts_sim_next(&sim, &s) == TS_SIM_SAMPLE)
    n++;
  const double dt = cpu_s() - t0;
  ts_sim_free(&sim);
  *samples = n;
  return dt;
}

static void bench(const char *label, const ts_model *m, int reps)
{
  double *t = malloc((size_t)reps * sizeof *t);
  size_t n = 0;
  for (int i = 0; i < reps; i++)
    t[i] = run_once(m, &n);
  qsort(t, (size_t)reps, sizeof *t, cmp);
  const double med = t[reps / 2];
  printf("%-44s %6.1f s simulated  %7.2f ms a run  1000 runs on 2 cores: %5.1f s\n", label, m->duration, 1e3 * med,
         1000 * med / 2);
  free(t);
}

int main(int argc, char **argv)
{
  gsl_set_error_handler_off();
  const int reps = argc > 1 ? atoi(argv[1]) : 21;
  static tsc_scenario sc;
  tsc_error err;
  const char *names[] = { "lane_change_heavy_fwd", "rto_dry", "rto_wet", "landing_roll_wet_med", "braking_turn_ice" };
  for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
    char path[1024];
    snprintf(path, sizeof path, "%s/scenarios/%s.ini", BENCH_SOURCE_DIR, names[i]);
    if (tsc_scenario_load(path, NULL, &sc, &err) != 0) {
      fprintf(stderr, "%s\n", err.msg);
      return 1;
    }
    char label[128];
    snprintf(label, sizeof label, "%s (%s%s)", names[i], sc.model.tyres == TS_TYRE_LINEAR ? "linear" : "saturating",
             sc.model.load_transfer ? ", transfer" : "");
    bench(label, &sc.model, reps);
    if (i == 0) {
      /* the same lane change under the new defaults, then each change alone */
      ts_model m = sc.model;
      m.tyres = TS_TYRE_SATURATING;
      m.load_transfer = 1;
      bench("lane_change_heavy_fwd (saturating, transfer)", &m, reps);
      m.load_transfer = 0;
      bench("lane_change_heavy_fwd (saturating)", &m, reps);
      m.tyres = TS_TYRE_LINEAR;
      m.load_transfer = 1;
      bench("lane_change_heavy_fwd (linear, transfer)", &m, reps);
    }
  }
  return 0;
}
