#include "tt.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tso_png.h"

static uint8_t img[7 * 5 * 4];

static void fill(void)
{
  for (int y = 0; y < 5; y++)
    for (int x = 0; x < 7; x++) {
      uint8_t *p = img + (y * 7 + x) * 4;
      p[0] = (uint8_t)(x * 30);
      p[1] = (uint8_t)(y * 50);
      p[2] = (uint8_t)(x + y);
      p[3] = 0x80;  /* alpha is dropped */
    }
}

static const void *find(const char *hay, size_t n, const char *needle, size_t k)
{
  for (size_t i = 0; i + k <= n; i++)
    if (memcmp(hay + i, needle, k) == 0)
      return hay + i;
  return NULL;
}

static long file_size(const char *path, char *buf, size_t cap)
{
  FILE *f = fopen(path, "rb");
  long n = (long)fread(buf, 1, cap, f);
  fclose(f);
  return n;
}

static void round_trip_flips_rows_and_drops_alpha(void **st)
{
  (void)st;
  fill();
  char path[600], err[600];
  snprintf(path, sizeof path, "%s/a.png", tt_tmpdir());
  const tso_png_text text[] = { { "Scenario", "demo" }, { "Time_s", "1.500000" } };
  for (int level = 0; level <= 9; level += 3) {
    assert_int_equal(tso_png_write(path, img, 7, 5, level, text, 2, err, sizeof err), 0);
    uint8_t *back;
    int w, h;
    assert_int_equal(tso_png_read(path, &back, &w, &h, err, sizeof err), 0);
    assert_int_equal(w, 7);
    assert_int_equal(h, 5);
    for (int y = 0; y < 5; y++)        /* file row y = buffer row 4 - y (GL rows are bottom-up) */
      for (int x = 0; x < 7; x++) {
        const uint8_t *a = img + ((4 - y) * 7 + x) * 4, *b = back + (y * 7 + x) * 4;
        assert_memory_equal(a, b, 3);
        assert_int_equal(b[3], 255);
      }
    free(back);
  }
  static char bytes[4096];
  const long n = file_size(path, bytes, sizeof bytes);
  assert_non_null(find(bytes, (size_t)n, "tEXtScenario\0demo", 17));
  assert_null(find(bytes, (size_t)n, "tIME", 4));  /* nothing time-of-day dependent */
}

static void same_pixels_same_bytes(void **st)
{
  (void)st;
  fill();
  char a[600], b[600], err[600];
  snprintf(a, sizeof a, "%s/x.png", tt_tmpdir());
  snprintf(b, sizeof b, "%s/y.png", tt_tmpdir());
  assert_int_equal(tso_png_write(a, img, 7, 5, 1, NULL, 0, err, sizeof err), 0);
  assert_int_equal(tso_png_write(b, img, 7, 5, 1, NULL, 0, err, sizeof err), 0);
  static char ba[4096], bb[4096];
  const long na = file_size(a, ba, sizeof ba), nb = file_size(b, bb, sizeof bb);
  assert_int_equal(na, nb);
  assert_memory_equal(ba, bb, (size_t)na);
}

static void errors_name_the_file(void **st)
{
  (void)st;
  char err[600];
  uint8_t *p;
  int w, h;
  assert_int_equal(tso_png_write("/nonexistent/a.png", img, 7, 5, 1, NULL, 0, err, sizeof err), -1);
  assert_non_null(strstr(err, "/nonexistent/a.png: cannot create"));
  assert_int_equal(tso_png_read(tt_write("not.png", "hello"), &p, &w, &h, err, sizeof err), -1);
  assert_non_null(strstr(err, "not.png"));
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(round_trip_flips_rows_and_drops_alpha),
    cmocka_unit_test(same_pixels_same_bytes),
    cmocka_unit_test(errors_name_the_file),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
