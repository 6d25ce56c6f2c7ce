/* Image comparison on synthetic pairs whose answers are known: identical, one pixel, a shifted
 * line, colour changes below and above the threshold, an anti-aliased edge. */
#include "tt.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "tsd_diff.h"

enum { W = 40, H = 30 };

static uint8_t *image(uint8_t r, uint8_t g, uint8_t b)
{
  uint8_t *p = malloc(W * H * 4);
  for (int i = 0; i < W * H; i++) {
    p[4 * i] = r;
    p[4 * i + 1] = g;
    p[4 * i + 2] = b;
    p[4 * i + 3] = 255;
  }
  return p;
}

static void set(uint8_t *p, int x, int y, uint8_t r, uint8_t g, uint8_t b)
{
  uint8_t *q = p + (y * W + x) * 4;
  q[0] = r;
  q[1] = g;
  q[2] = b;
}

static void identical_is_zero(void **st)
{
  (void)st;
  uint8_t *a = image(10, 120, 200);
  tsd_options o = tsd_options_defaults();
  tsd_result r;
  tsd_compare(a, a, W, H, &o, &r, NULL);
  assert_int_equal(r.diff_pixels, 0);
  assert_int_equal(r.x0, -1);
  assert_near(r.psnr_db, 99.0, 0);
  assert_near(r.max_distance, 0.0, 0);
  free(a);
}

static void one_pixel(void **st)
{
  (void)st;
  uint8_t *a = image(255, 255, 255), *b = image(255, 255, 255);
  set(b, 7, 11, 0, 0, 0);
  tsd_options o = tsd_options_defaults();
  tsd_result r;
  uint8_t *d = malloc(W * H * 4);
  tsd_compare(a, b, W, H, &o, &r, d);
  assert_int_equal(r.diff_pixels, 1);
  assert_int_equal(r.x0, 7);
  assert_int_equal(r.x1, 7);
  assert_int_equal(r.y0, 11);
  assert_int_equal(r.y1, 11);
  /* black on white differs in Y only: sqrt(0.5053 * 255^2 / 35215), 35215 being the largest YIQ
   * distance over all colour pairs */
  assert_near(r.max_distance, sqrt(0.5053 * 255.0 * 255.0 / 35215.0), 1e-6);
  /* PSNR: one pixel off by 255 in 3 channels out of W*H */
  assert_near(r.psnr_db, 10 * log10((double)W * H), 1e-9);
  const uint8_t red[4] = { 255, 0, 0, 255 };
  assert_memory_equal(d + (11 * W + 7) * 4, red, 4);
  /* elsewhere the reference faded to grey: white stays white */
  assert_int_equal(d[(2 * W + 30) * 4], 255);
  free(a);
  free(b);
  free(d);
}

static void shifted_line(void **st)
{
  (void)st;
  uint8_t *a = image(255, 255, 255), *b = image(255, 255, 255);
  for (int y = 5; y < 25; y++) {
    set(a, 10, y, 0, 0, 0);
    set(b, 12, y, 0, 0, 0);
  }
  tsd_options o = tsd_options_defaults();
  tsd_result r;
  tsd_compare(a, b, W, H, &o, &r, NULL);
  assert_int_equal(r.diff_pixels, 40);         /* the old and the new line */
  assert_int_equal(r.x0, 10);
  assert_int_equal(r.x1, 12);
  assert_int_equal(r.y0, 5);
  assert_int_equal(r.y1, 24);
  free(a);
  free(b);
}

static void colour_change_and_threshold(void **st)
{
  (void)st;
  uint8_t *a = image(100, 100, 100), *small = image(104, 100, 100), *big = image(160, 100, 100);
  tsd_options o = tsd_options_defaults();
  tsd_result r;
  tsd_compare(a, small, W, H, &o, &r, NULL);   /* a 4/255 shift in red: under 0.1 */
  assert_int_equal(r.diff_pixels, 0);
  assert_true(r.max_distance > 0 && r.max_distance < 0.1);
  tsd_compare(a, big, W, H, &o, &r, NULL);     /* 60/255: over */
  assert_int_equal(r.diff_pixels, W * H);
  assert_true(r.max_distance > 0.1);
  o.threshold = 0.5;
  tsd_compare(a, big, W, H, &o, &r, NULL);     /* a looser threshold accepts it */
  assert_int_equal(r.diff_pixels, 0);
  o.threshold = 0.0;
  tsd_compare(a, small, W, H, &o, &r, NULL);   /* threshold 0: any change counts */
  assert_int_equal(r.diff_pixels, W * H);
  free(a);
  free(small);
  free(big);
}

static void antialiased_edge(void **st)
{
  (void)st;
  /* a black square on white; in b its left edge column turns mid-grey, as anti-aliasing would */
  uint8_t *a = image(255, 255, 255), *b = image(255, 255, 255);
  for (int y = 10; y < 20; y++)
    for (int x = 15; x < 25; x++) {
      set(a, x, y, 0, 0, 0);
      set(b, x, y, 0, 0, 0);
    }
  for (int y = 10; y < 20; y++)
    set(b, 15, y, 128, 128, 128);
  tsd_options o = tsd_options_defaults();
  tsd_result r;
  tsd_compare(a, b, W, H, &o, &r, NULL);
  assert_int_equal(r.diff_pixels, 10);
  o.ignore_aa = 1;
  uint8_t *d = malloc(W * H * 4);
  tsd_compare(a, b, W, H, &o, &r, d);
  assert_true(r.aa_pixels >= 8);               /* the edge pixels, bar perhaps the corners */
  assert_int_equal(r.diff_pixels + r.aa_pixels, 10);
  const uint8_t yellow[4] = { 255, 255, 0, 255 };
  assert_memory_equal(d + (14 * W + 15) * 4, yellow, 4);
  free(a);
  free(b);
  free(d);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(identical_is_zero),
    cmocka_unit_test(one_pixel),
    cmocka_unit_test(shifted_line),
    cmocka_unit_test(colour_change_and_threshold),
    cmocka_unit_test(antialiased_edge),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
