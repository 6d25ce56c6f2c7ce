/* Atomic output files: complete or absent, never truncated under the final name. */
#include "tt.h"

#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "tso_file.h"

static int count_entries(const char *dir)
{
  char cmd[600];
  snprintf(cmd, sizeof cmd, "ls -A '%s' | wc -l", dir);
  FILE *p = popen(cmd, "r");
  int n = -1;
  if (p) {
    if (fscanf(p, "%d", &n) != 1)
      n = -1;
    pclose(p);
  }
  return n;
}

static void commit_renames_into_place(void **st)
{
  (void)st;
  char path[600], err[600];
  snprintf(path, sizeof path, "%s/sub", tt_tmpdir());
  mkdir(path, 0755);
  strcat(path, "/out.csv");
  tso_file o;
  assert_int_equal(tso_file_open(&o, path, err, sizeof err), 0);
  assert_int_not_equal(access(path, F_OK), 0);          /* nothing under the final name yet */
  fputs("a,b\n1,2\n", o.f);
  assert_int_equal(tso_file_commit(&o, err, sizeof err), 0);
  FILE *f = fopen(path, "r");
  char buf[32] = "";
  assert_true(fread(buf, 1, sizeof buf - 1, f) == 8);
  fclose(f);
  assert_string_equal(buf, "a,b\n1,2\n");
  struct stat sb;
  stat(path, &sb);
  assert_true((sb.st_mode & 0444) == 0444);               /* readable, not mkstemp's 0600 */
  *strrchr(path, '/') = '\0';
  assert_int_equal(count_entries(path), 1);               /* no temporary left */
}

static void abort_keeps_the_old_file(void **st)
{
  (void)st;
  char err[600];
  const char *path = tt_write("keep.csv", "old contents\n");
  tso_file o;
  assert_int_equal(tso_file_open(&o, path, err, sizeof err), 0);
  fputs("half a fi", o.f);
  tso_file_abort(&o);
  tso_file_abort(&o);
  FILE *f = fopen(path, "r");
  char buf[32] = "";
  assert_true(fread(buf, 1, sizeof buf - 1, f) > 0);
  fclose(f);
  assert_string_equal(buf, "old contents\n");
}

static void unwritable_directory_is_reported(void **st)
{
  (void)st;
  char err[600];
  tso_file o;
  assert_int_equal(tso_file_open(&o, "/nonexistent-dir/out.csv", err, sizeof err), -1);
  assert_non_null(strstr(err, "/nonexistent-dir/out.csv: cannot create: No such file or directory"));
}

static void full_disk_is_reported_and_cleaned(void **st)
{
  (void)st;
  if (access("/dev/full", W_OK) != 0)
    skip();
  /* a commit whose flush fails (ENOSPC) must report and remove the temporary: emulate by
   * pointing the stream at /dev/full after opening */
  char err[600];
  char path[600];
  snprintf(path, sizeof path, "%s/full.csv", tt_tmpdir());
  tso_file o;
  assert_int_equal(tso_file_open(&o, path, err, sizeof err), 0);
  char tmp[4096];
  strcpy(tmp, o.tmp);
  assert_non_null(freopen("/dev/full", "wb", o.f));
  for (int i = 0; i < 100000; i++)
    fputs("0123456789", o.f);
  assert_int_equal(tso_file_commit(&o, err, sizeof err), -1);
  assert_non_null(strstr(err, "No space left on device"));
  assert_int_not_equal(access(path, F_OK), 0);
  assert_int_not_equal(access(tmp, F_OK), 0);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(commit_renames_into_place),
    cmocka_unit_test(abort_keeps_the_old_file),
    cmocka_unit_test(unwritable_directory_is_reported),
    cmocka_unit_test(full_disk_is_reported_and_cleaned),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
