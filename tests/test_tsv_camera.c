#include "tt.h"

#include <math.h>

#include "tsv_camera.h"

static void north_up_maps_east_right_north_up(void **st)
{
  (void)st;
  tsv_camera c = { 100.0, 50.0, 0.0, 0.5, 640, 360 };
  double px, py;
  tsv_camera_to_px(&c, 100.0, 50.0, &px, &py);
  assert_near(px, 320, 1e-12);
  assert_near(py, 180, 1e-12);
  tsv_camera_to_px(&c, 110.0, 55.0, &px, &py);   /* 10 m north, 5 m east */
  assert_near(px, 320 + 10, 1e-9);
  assert_near(py, 180 + 20, 1e-9);
}

static void heading_up_puts_the_heading_up(void **st)
{
  (void)st;
  tsv_camera c = { 0, 0, TS_PI / 2, 1.0, 100, 100 };  /* heading east */
  double px, py;
  tsv_camera_to_px(&c, 0.0, 10.0, &px, &py);          /* 10 m east = straight ahead */
  assert_near(px, 50, 1e-9);
  assert_near(py, 60, 1e-9);
  tsv_camera_to_px(&c, -10.0, 0.0, &px, &py);         /* 10 m south = to the right */
  assert_near(px, 60, 1e-9);
  assert_near(py, 50, 1e-9);
}

static void matrix_agrees_with_to_px(void **st)
{
  (void)st;
  tsv_camera c = { 1234.5, -321.0, 0.7, 0.09375, 1280, 720 };
  float m[9];
  tsv_camera_matrix(&c, m);
  const double pts[3][2] = { { 1234.5, -321.0 }, { 1250.0, -300.0 }, { 1200.0, -340.0 } };
  for (int i = 0; i < 3; i++) {
    const double n = pts[i][0], e = pts[i][1];
    double px, py;
    tsv_camera_to_px(&c, n, e, &px, &py);
    const double cx = m[0] * e + m[3] * n + m[6], cy = m[1] * e + m[4] * n + m[7];
    assert_near((cx + 1) * 0.5 * c.w, px, 0.05);   /* float matrix: a twentieth of a pixel */
    assert_near((cy + 1) * 0.5 * c.h, py, 0.05);
  }
}

static void nice_steps(void **st)
{
  (void)st;
  assert_near(tsv_nice_step(7.0), 10.0, 1e-12);
  assert_near(tsv_nice_step(1.5), 2.0, 1e-12);
  assert_near(tsv_nice_step(0.3), 0.5, 1e-12);
  assert_near(tsv_nice_step(20.0), 20.0, 1e-12);
  assert_near(tsv_nice_floor(7.0), 5.0, 1e-12);
  assert_near(tsv_nice_floor(24.0), 20.0, 1e-12);
  assert_near(tsv_nice_floor(0.13), 0.1, 1e-12);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(north_up_maps_east_right_north_up),
    cmocka_unit_test(heading_up_puts_the_heading_up),
    cmocka_unit_test(matrix_agrees_with_to_px),
    cmocka_unit_test(nice_steps),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
