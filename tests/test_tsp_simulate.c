/* A scenario to its files: CSV and summary whole, the samples kept, an interrupt leaving nothing. */
#include "tt.h"

#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "tsp_simulate.h"

static tsc_scenario sc;

static int setup(void **st)
{
  (void)st;
  tsc_error e;
  return tsc_scenario_load(tt_source("scenarios/lane_change_heavy_fwd.ini"), NULL, &sc, &e);
}

static long lines(const char *path)
{
  FILE *f = fopen(path, "r");
  if (!f)
    return -1;
  long n = 0;
  for (int c; (c = fgetc(f)) != EOF;)
    n += c == '\n';
  fclose(f);
  return n;
}

static void files_and_samples(void **st)
{
  (void)st;
  char csv[600], sum[600], err[600];
  snprintf(csv, sizeof csv, "%s/t.csv", tt_tmpdir());
  snprintf(sum, sizeof sum, "%s/s.json", tt_tmpdir());
  const tsp_sim_files files = { csv, sum };
  ts_trajectory tr = { 0 };
  ts_stats stats;
  assert_int_equal(tsp_simulate(&sc, &files, &tr, &stats, NULL, NULL, err, sizeof err), 0);
  assert_int_equal(lines(csv), 1502);          /* header + 30 s x 50 Hz + 1 */
  assert_int_equal(tr.n, 1501);
  assert_int_equal(stats.samples, 1501);
  assert_true(stats.last.s.t == 30.0);
  assert_true(access(sum, R_OK) == 0);
  ts_trajectory_free(&tr);
  const tso_summary_meta meta = tsp_summary_meta(&sc);
  assert_string_equal(meta.scenario, "lane_change_heavy_fwd");
  assert_string_equal(meta.engine, "CFM56-5B5/P");
}

static int stop_now(void *user)
{
  int *calls = user;
  return ++*calls > 100; /* interrupted after 100 samples */
}

static void interrupt_writes_nothing(void **st)
{
  (void)st;
  char csv[600], sum[600], err[600];
  snprintf(csv, sizeof csv, "%s/i.csv", tt_tmpdir());
  snprintf(sum, sizeof sum, "%s/i.json", tt_tmpdir());
  const tsp_sim_files files = { csv, sum };
  int calls = 0;
  assert_int_equal(tsp_simulate(&sc, &files, NULL, NULL, stop_now, &calls, err, sizeof err), -2);
  assert_non_null(strstr(err, "interrupted"));
  assert_true(access(csv, F_OK) != 0 && access(sum, F_OK) != 0);
  const tsp_sim_files bad = { "/nonexistent-dir/x.csv", NULL };
  assert_int_equal(tsp_simulate(&sc, &bad, NULL, NULL, NULL, NULL, err, sizeof err), -1);
  assert_non_null(strstr(err, "/nonexistent-dir/x.csv: cannot create"));
}

static void slurp(const char *path, char *buf, size_t cap)
{
  buf[0] = '\0';
  FILE *f = fopen(path, "r");
  if (!f)
    return;
  buf[fread(buf, 1, cap - 1, f)] = '\0';
  fclose(f);
}

/* the CSV and the summary together or neither: a summary that cannot be written (/dev/full,
 * written through) leaves the old CSV as it was, and the other way round */
static void one_failing_output_changes_no_file(void **st)
{
  (void)st;
  char err[600], buf[64];
  const char *csv = tt_write("keep.csv", "old csv\n");
  const tsp_sim_files to_full = { csv, "/dev/full" };
  assert_int_equal(tsp_simulate(&sc, &to_full, NULL, NULL, NULL, NULL, err, sizeof err), -1);
  assert_non_null(strstr(err, "/dev/full: write failed: No space left on device"));
  slurp(csv, buf, sizeof buf);
  assert_string_equal(buf, "old csv\n");
  const char *sum = tt_write("keep.json", "old json\n");
  const tsp_sim_files csv_full = { "/dev/full", sum };
  assert_int_equal(tsp_simulate(&sc, &csv_full, NULL, NULL, NULL, NULL, err, sizeof err), -1);
  slurp(sum, buf, sizeof buf);
  assert_string_equal(buf, "old json\n");
  char cmd[700];
  snprintf(cmd, sizeof cmd, "ls -A '%s' | grep -c '\\.tmp\\.'", tt_tmpdir());
  FILE *p = popen(cmd, "r");
  int temporaries = -1;
  assert_int_equal(fscanf(p, "%d", &temporaries), 1);
  pclose(p);
  assert_int_equal(temporaries, 0);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(files_and_samples),
    cmocka_unit_test(interrupt_writes_nothing),
    cmocka_unit_test(one_failing_output_changes_no_file),
  };
  return cmocka_run_group_tests(tests, setup, NULL);
}
