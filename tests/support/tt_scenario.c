#include "tt_scenario.h"

#include <string.h>

#include "tt.h"

const char tt_base_scenario[] =
  "[scenario]\n"                    /* 1 */
  "name = test_case\n"              /* 2 */
  "duration = 20\n"                 /* 3 */
  "sample_rate = 25\n"              /* 4 */
  "[aircraft]\n"                    /* 5 */
  "type = a319\n"                   /* 6 */
  "mass = 62400\n"                  /* 7 */
  "cg = 21\n"                       /* 8 */
  "flaps = clean\n"                 /* 9 */
  "[initial]\n"                     /* 10 */
  "vx = 10\n"                       /* 11 */
  "heading = 90\n"                  /* 12 */
  "yaw_rate = 1\n"                  /* 13 */
  "[controls]\n"                    /* 14 */
  "thrust = 18.2\n"                 /* 15 */
  "steering = 0:0, 2:0, 4:10, 9:10\n" /* 16 */
  "[environment]\n"                 /* 17 */
  "elevation = 25\n"                /* 18 */
  "isa_deviation = 5.9\n"           /* 19 */
  "rolling_resistance = 0.02\n";    /* 20 */

static tsc_scenario failed; /* the scenario of a load that is to fail */

/* base with the line starting with `key =` replaced by `line` (or removed when line is "") */
const char *tt_variant(const char *key, const char *line)
{
  static char out[4096];
  out[0] = '\0';
  char copy[sizeof tt_base_scenario];
  strcpy(copy, tt_base_scenario);
  size_t klen = strlen(key);
  int replaced = 0;
  for (char *l = strtok(copy, "\n"); l; l = strtok(NULL, "\n")) {
    if (!replaced && strncmp(l, key, klen) == 0 && l[klen] == ' ') {
      replaced = 1;
      if (line[0])
        strcat(strcat(out, line), "\n");
      continue;
    }
    strcat(strcat(out, l), "\n");
  }
  if (!replaced)
    fail_msg("no key %s in base", key);
  return tt_write("bad.ini", out);
}

void tt_expect_error(const char *path, const char *const *needles)
{
  tsc_error err;
  assert_int_equal(tsc_scenario_load(path, NULL, &failed, &err), -1);
  for (; *needles; needles++)
    if (!strstr(err.msg, *needles))
      fail_msg("message\n  %s\nlacks\n  %s", err.msg, *needles);
}
