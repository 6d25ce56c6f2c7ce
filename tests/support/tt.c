#include "tt.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "tsc_aircraft.h"
#include "tsc_outline.h"
#include "tsc_scenario.h"

#ifndef TT_SOURCE_DIR
#error "TT_SOURCE_DIR must name the source tree"
#endif

void tt_assert_rel(double a, double b, double rel, const char *expr, const char *file, int line)
{
  if (!(fabs(a - b) <= rel * fabs(b))) {
    print_error("%s = %.10g, expected %.10g within %.3g %% (off by %.4g %%)\n", expr, a, b, rel * 100,
                100 * (a - b) / b);
    _fail(file, line);
  }
}

void tt_assert_near(double a, double b, double tol, const char *expr, const char *file, int line)
{
  if (!(fabs(a - b) <= tol)) {
    print_error("%s = %.12g, expected %.12g within %.3g\n", expr, a, b, tol);
    _fail(file, line);
  }
}

const char *tt_source(const char *rel)
{
  static char buf[4][1024];
  static int k;
  k = (k + 1) % 4;
  snprintf(buf[k], sizeof buf[k], "%s/%s", TT_SOURCE_DIR, rel);
  return buf[k];
}

void tt_a319(ts_model *m, double mass, double cg_pct)
{
  ts_model_defaults(m);
  tsc_aircraft_info info;
  tsc_error err;
  if (tsc_aircraft_load(tt_source("assets/aircraft/a319.ini"), &m->ac, &info, &err) != 0)
    fail_msg("%s", err.msg);
  m->mass = mass;
  m->cg = cg_pct / 100.0;
  m->duration = 10.0;
  if (ts_model_derive(m) != 0)
    fail_msg("model derive failed");
}

void tt_scenario_model(const char *rel, ts_model *m)
{
  static tsc_scenario sc;
  tsc_error err;
  if (tsc_scenario_load(tt_source(rel), NULL, &sc, &err) != 0)
    fail_msg("%s", err.msg);
  *m = sc.model;
}

void tt_outline(ts_outline *o)
{
  tsc_error err;
  if (tsc_outline_load(tt_source("assets/aircraft/a319_outline.ini"), o, &err) != 0)
    fail_msg("%s", err.msg);
}

void tt_throttle(ts_model *m, double throttle)
{
  ts_schedule_constant(&m->ctl.throttle_left, throttle);
  ts_schedule_constant(&m->ctl.throttle_right, throttle);
}

static char tmpdir[256];

static void remove_tmpdir(void)
{
  char cmd[300];
  if (tmpdir[0]) {
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmpdir);
    if (system(cmd) != 0)
      fprintf(stderr, "could not remove %s\n", tmpdir);
  }
}

const char *tt_tmpdir(void)
{
  if (!tmpdir[0]) {
    const char *base = getenv("TMPDIR");
    snprintf(tmpdir, sizeof tmpdir, "%s/taxisim-test-XXXXXX", base && base[0] ? base : "/tmp");
    if (!mkdtemp(tmpdir))
      fail_msg("mkdtemp failed");
    atexit(remove_tmpdir);
  }
  return tmpdir;
}

const char *tt_write(const char *name, const char *content)
{
  static char path[8][512];
  static int k;
  k = (k + 1) % 8;
  snprintf(path[k], sizeof path[k], "%s/%s", tt_tmpdir(), name);
  FILE *f = fopen(path[k], "wb");
  if (!f)
    fail_msg("cannot write %s", path[k]);
  fputs(content, f);
  fclose(f);
  return path[k];
}
