/* The [render] settings: one validator per key, the same words for a file and a command line. */
#include "tt.h"

#include <string.h>

#include "tsc_render.h"

#define EXPECT_FAIL(key, text, needle)                                                    \
  do {                                                                                    \
    char why_[512];                                                                       \
    tsc_render before_ = r;                                                               \
    assert_int_equal(tsc_render_set(&r, key, text, why_, sizeof why_), -1);               \
    if (!strstr(why_, needle))                                                            \
      fail_msg("'%s' for %s = %s lacks '%s'", why_, tsc_render_keys[key], text, needle);  \
    assert_memory_equal(&before_, &r, sizeof r); /* unchanged on failure */               \
  } while (0)

static void defaults_and_values(void **st)
{
  (void)st;
  tsc_render r;
  tsc_render_defaults(&r, 0.5);
  assert_int_equal(r.width, 1280);
  assert_int_equal(r.height, 720);
  assert_true(r.fps == 30 && r.view_width == 120 && r.runway_length == 3000 && r.threshold_behind == 100);
  assert_true(r.runway_heading == 0.5);
  assert_int_equal(r.camera, TS_CAMERA_FOLLOW);
  assert_int_equal(r.ncharts, 0);
  char why[256];
  assert_int_equal(tsc_render_set(&r, TSC_R_WIDTH, "1920", why, sizeof why), 0);
  assert_int_equal(tsc_render_set(&r, TSC_R_CAMERA, "overview", why, sizeof why), 0);
  assert_int_equal(tsc_render_set(&r, TSC_R_RUNWAY_HEADING, "90", why, sizeof why), 0);
  assert_int_equal(tsc_render_set(&r, TSC_R_SURROUNDINGS, "apron", why, sizeof why), 0);
  assert_int_equal(r.width, 1920);
  assert_int_equal(r.camera, TS_CAMERA_OVERVIEW);
  assert_near(r.runway_heading, TS_PI / 2, 1e-15);
  assert_int_equal(r.surroundings, TSC_SURROUND_APRON);
  assert_int_equal(tsc_render_key_from_name("view_width"), TSC_R_VIEW_WIDTH);
  assert_int_equal(tsc_render_key_from_name("depth"), -1);
}

static void limits_are_enforced(void **st)
{
  (void)st;
  tsc_render r;
  tsc_render_defaults(&r, 0);
  EXPECT_FAIL(TSC_R_WIDTH, "15", "frame size out of range; allowed 16 to 7680 px");
  EXPECT_FAIL(TSC_R_HEIGHT, "7681", "allowed 16 to 7680 px");
  EXPECT_FAIL(TSC_R_WIDTH, "1280.5", "frame width must be a whole number of pixels");
  EXPECT_FAIL(TSC_R_FPS, "0", "frame rate out of range; allowed 1 to 240 frames/s");
  EXPECT_FAIL(TSC_R_FPS, "fast", "'fast' is not a number");
  EXPECT_FAIL(TSC_R_VIEW_WIDTH, "3", "view width out of range; allowed 10 to 5000 m");
  EXPECT_FAIL(TSC_R_CAMERA, "sideways", "unknown camera; allowed: follow | follow_north | overview");
  EXPECT_FAIL(TSC_R_SURROUNDINGS, "sea", "unknown surroundings; allowed: grass | apron");
  EXPECT_FAIL(TSC_R_RUNWAY_LENGTH, "100", "runway length out of range; allowed 500 to 6000 m");
}

static void charts_are_checked_against_the_field_table(void **st)
{
  (void)st;
  tsc_render r;
  tsc_render_defaults(&r, 0);
  char why[512];
  assert_int_equal(tsc_render_set(&r, TSC_R_CHARTS, "vx, r,alpha_l", why, sizeof why), 0);
  assert_int_equal(r.ncharts, 3);
  assert_int_equal(r.charts[0], TS_F_vx);
  assert_int_equal(r.charts[1], TS_F_r);
  assert_int_equal(r.charts[2], TS_F_alpha_l);
  EXPECT_FAIL(TSC_R_CHARTS, "vx,speed", "unknown channel 'speed'; channels: psi, vx, vy, r, delta, alpha_n");
  EXPECT_FAIL(TSC_R_CHARTS, "vx,vx", "channel 'vx' is given twice");
  EXPECT_FAIL(TSC_R_CHARTS, "vx,,r", "chart 2 is empty");
  EXPECT_FAIL(TSC_R_CHARTS, "", "chart 1 is empty");
  EXPECT_FAIL(TSC_R_CHARTS, "psi,vx,vy,r,delta,alpha_n,alpha_l,alpha_r,psi", "given twice");
}

static void checks_between_settings(void **st)
{
  (void)st;
  tsc_render r;
  tsc_render_defaults(&r, 0);
  char why[256];
  tsc_render_key k;
  assert_int_equal(tsc_render_check(&r, 901, why, sizeof why, &k), 0);
  r.width = r.height = 7680;
  r.line[TSC_R_HEIGHT] = 9; /* given in the file: the height is blamed */
  assert_int_equal(tsc_render_check(&r, 901, why, sizeof why, &k), -1);
  assert_non_null(strstr(why, "a 7680x7680 frame has more than 33177600 pixels"));
  assert_int_equal(k, TSC_R_HEIGHT);
  r.width = r.height = 100;
  assert_int_equal(tsc_render_check(&r, TSC_RENDER_MAX_FRAMES + 1, why, sizeof why, &k), -1);
  assert_int_equal(k, TSC_R_FPS);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(defaults_and_values),
    cmocka_unit_test(limits_are_enforced),
    cmocka_unit_test(charts_are_checked_against_the_field_table),
    cmocka_unit_test(checks_between_settings),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
