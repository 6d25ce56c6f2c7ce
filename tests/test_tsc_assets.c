#include "tt.h"

#include <stdio.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <string.h>

#include "tsc_assets.h"

static void explicit_dir_first_then_env(void **st)
{
  (void)st;
  char path[1024];
  tsc_error err;
  const char *dir = tt_tmpdir();
  char sub[600];
  snprintf(sub, sizeof sub, "%s/aircraft", dir);
  assert_int_equal(mkdir(sub, 0755), 0);
  char file[700];
  snprintf(file, sizeof file, "%s/aircraft/test1.ini", dir);
  FILE *f = fopen(file, "w");
  fputs("[aircraft]\n", f);
  fclose(f);
  assert_int_equal(tsc_assets_aircraft(dir, "test1", path, sizeof path, &err), 0);
  assert_string_equal(path, file);
  setenv("TAXISIM_ASSETS", dir, 1);
  assert_int_equal(tsc_assets_aircraft(NULL, "test1", path, sizeof path, &err), 0);
  assert_string_equal(path, file);
  unsetenv("TAXISIM_ASSETS");
  /* the source tree is always searched last */
  assert_int_equal(tsc_assets_aircraft(NULL, "a319", path, sizeof path, &err), 0);
  assert_non_null(strstr(path, "/aircraft/a319.ini"));
}

static void unknown_type_lists_places(void **st)
{
  (void)st;
  char path[1024];
  tsc_error err;
  assert_int_equal(tsc_assets_aircraft("/nowhere", "b747", path, sizeof path, &err), -1);
  assert_non_null(strstr(err.msg, "unknown aircraft type 'b747'"));
  assert_non_null(strstr(err.msg, "/nowhere/aircraft/b747.ini"));
}

static void rejects_paths_as_types(void **st)
{
  (void)st;
  char path[1024];
  tsc_error err;
  assert_int_equal(tsc_assets_aircraft(NULL, "../../etc/passwd", path, sizeof path, &err), -1);
  assert_non_null(strstr(err.msg, "not a valid name"));
  assert_int_equal(tsc_assets_aircraft(NULL, "", path, sizeof path, &err), -1);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(explicit_dir_first_then_env),
    cmocka_unit_test(unknown_type_lists_places),
    cmocka_unit_test(rejects_paths_as_types),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
