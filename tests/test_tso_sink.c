/* Frame sinks: the PNG folder names and stamps its files; the callback sink passes every frame;
 * abandoning a sink that never ran is clean. */
#include "tt.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "tso_png.h"
#include "tso_sink.h"

enum { W = 8, H = 4 };

static void png_folder_writes_frame_files(void **st)
{
  (void)st;
  char dir[600], err[600];
  snprintf(dir, sizeof dir, "%s/frames", tt_tmpdir());
  mkdir(dir, 0755);
  tso_sink *s = tso_sink_png_folder(dir, "case", W, H, 1, err, sizeof err);
  assert_non_null(s);
  assert_int_equal(s->ordered, 0); /* PNG files can be written from several threads at once */
  uint8_t rgba[W * H * 4];
  for (int i = 0; i < W * H * 4; i++)
    rgba[i] = (uint8_t)i;
  assert_int_equal(s->write(s, rgba, 7, 0.25, err, sizeof err), 0);
  assert_int_equal(s->finish(s, 1, err, sizeof err), 0);
  char path[700];
  snprintf(path, sizeof path, "%s/frame_000007.png", dir);
  uint8_t *back;
  int w, h;
  assert_int_equal(tso_png_read(path, &back, &w, &h, err, sizeof err), 0);
  assert_int_equal(w, W);
  /* bottom-up in, top-down out: the last row of the buffer is the first of the image */
  assert_int_equal(back[0], rgba[(H - 1) * W * 4]);
  free(back);
  tso_sink *bad = tso_sink_png_folder("/nonexistent-dir", "case", W, H, 1, err, sizeof err);
  assert_int_equal(bad->write(bad, rgba, 0, 0, err, sizeof err), -1);
  assert_non_null(strstr(err, "/nonexistent-dir/frame_000000.png"));
  assert_int_equal(bad->finish(bad, 0, err, sizeof err), -2); /* abandoned */
}

static int count(void *user, const uint8_t *rgba, long index, double t)
{
  (void)rgba;
  (void)t;
  long *n = user;
  if (index != *n)
    return -1;
  (*n)++;
  return 0;
}

static void callback_sink_passes_frames(void **st)
{
  (void)st;
  long n = 0;
  char err[100];
  tso_sink *s = tso_sink_callback(count, &n);
  uint8_t px[4] = { 0 };
  assert_int_equal(s->ordered, 1);
  assert_int_equal(s->write(s, px, 0, 0, err, sizeof err), 0);
  assert_int_equal(s->write(s, px, 1, 0, err, sizeof err), 0);
  assert_int_equal(s->write(s, px, 5, 0, err, sizeof err), -1); /* refused by the callback */
  assert_non_null(strstr(err, "frame 5 was refused"));
  assert_int_equal(n, 2);
  assert_int_equal(s->finish(s, 1, err, sizeof err), 0);
  tso_sink_abandon(tso_sink_callback(count, &n));
  tso_sink_abandon(NULL);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(png_folder_writes_frame_files),
    cmocka_unit_test(callback_sink_passes_frames),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
