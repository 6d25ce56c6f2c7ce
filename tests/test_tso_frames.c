/* The frame pipeline: every frame written once, under its index, with its own pixels, whatever
 * the number of threads; an encoder failure is reported. */
#include "tt.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "tso_frames.h"
#include "tso_png.h"

enum { W = 33, H = 17, N = 25 };

static void run(int threads, const char *sub)
{
  char dir[600], err[600];
  snprintf(dir, sizeof dir, "%s/%s", tt_tmpdir(), sub);
  mkdir(dir, 0755);
  tso_frames_options o = { .width = W, .height = H, .threads = threads, .nsinks = 1 };
  o.sinks[0] = tso_sink_png_folder(dir, "test", W, H, 1, err, sizeof err);
  assert_non_null(o.sinks[0]);
  tso_frames *fp = tso_frames_start(&o, err, sizeof err);
  assert_non_null(fp);
  for (long k = 0; k < N; k++) {
    uint8_t *buf = tso_frames_acquire(fp);
    assert_non_null(buf);
    for (int i = 0; i < W * H; i++) {   /* frame k is filled with colour (k, 2k, 3k) */
      buf[4 * i] = (uint8_t)k;
      buf[4 * i + 1] = (uint8_t)(2 * k);
      buf[4 * i + 2] = (uint8_t)(3 * k);
      buf[4 * i + 3] = 255;
    }
    tso_frames_submit(fp, buf, k, k / 30.0);
  }
  assert_int_equal(tso_frames_finish(fp, err, sizeof err, NULL), 0);
  assert_int_equal(o.sinks[0]->finish(o.sinks[0], 1, err, sizeof err), 0);
  for (long k = 0; k < N; k++) {
    char path[700];
    snprintf(path, sizeof path, "%s/frame_%06ld.png", dir, k);
    uint8_t *p;
    int w, h;
    if (tso_png_read(path, &p, &w, &h, err, sizeof err) != 0)
      fail_msg("%s", err);
    assert_int_equal(w, W);
    assert_int_equal(p[0], k);
    assert_int_equal(p[1], 2 * k);
    assert_int_equal(p[(W * H - 1) * 4 + 2], 3 * k);
    free(p);
  }
}

static void one_thread(void **st) { (void)st; run(1, "t1"); }
static void three_threads(void **st) { (void)st; run(3, "t3"); }

static void encoder_failure_is_reported(void **st)
{
  (void)st;
  char err[600];
  tso_frames_options o = { .width = W, .height = H, .threads = 2, .nsinks = 1 };
  o.sinks[0] = tso_sink_png_folder("/nonexistent-dir", "test", W, H, 1, err, sizeof err);
  tso_frames *fp = tso_frames_start(&o, err, sizeof err);
  assert_non_null(fp);
  int acquired = 0;
  for (long k = 0; k < 50; k++) {
    uint8_t *buf = tso_frames_acquire(fp);
    if (!buf)
      break;  /* the pipeline stops handing out buffers once an encoder failed */
    acquired++;
    memset(buf, 0, W * H * 4);
    tso_frames_submit(fp, buf, k, 0.0);
  }
  int failed = -1;
  assert_int_equal(tso_frames_finish(fp, err, sizeof err, &failed), -1);
  assert_int_equal(failed, 0);
  assert_non_null(strstr(err, "/nonexistent-dir/frame_"));
  tso_sink_abandon(o.sinks[0]);
  assert_true(acquired <= 4); /* no more than the pool (threads + 2) before the failure stops it */
}

/* Every sink sees every frame: an ordered sink in index order, a parallel one in any order. */
typedef struct seen {
  long order[64];
  int n;
} seen;

static int record(void *user, const uint8_t *rgba, long index, double t)
{
  seen *s = user;
  (void)t;
  if (rgba[0] != (uint8_t)index || s->n >= 64)
    return -1; /* the buffer must hold this frame's pixels */
  s->order[s->n++] = index;
  return 0;
}

static void every_sink_sees_every_frame(void **st)
{
  (void)st;
  char err[600], dir[600];
  snprintf(dir, sizeof dir, "%s/both", tt_tmpdir());
  mkdir(dir, 0755);
  seen a = { { 0 }, 0 }, b = { { 0 }, 0 };
  tso_frames_options o = { .width = W, .height = H, .threads = 3, .nsinks = 3 };
  o.sinks[0] = tso_sink_callback(record, &a);
  o.sinks[1] = tso_sink_png_folder(dir, "test", W, H, 1, err, sizeof err);
  o.sinks[2] = tso_sink_callback(record, &b);
  tso_frames *fp = tso_frames_start(&o, err, sizeof err);
  assert_non_null(fp);
  for (long k = 0; k < 40; k++) {
    uint8_t *buf = tso_frames_acquire(fp);
    memset(buf, (int)k, W * H * 4);
    tso_frames_submit(fp, buf, k, 0.0);
  }
  long done[TSO_FRAMES_MAX_SINKS];
  assert_int_equal(tso_frames_finish(fp, err, sizeof err, NULL), 0);
  for (int i = 0; i < 3; i++)
    assert_int_equal(o.sinks[i]->finish(o.sinks[i], 1, err, sizeof err), 0);
  (void)done;
  assert_int_equal(a.n, 40);
  assert_int_equal(b.n, 40);
  for (int k = 0; k < 40; k++) {
    assert_int_equal(a.order[k], k);
    assert_int_equal(b.order[k], k);
  }
  char path[700];
  snprintf(path, sizeof path, "%s/frame_000039.png", dir);
  struct stat sb;
  assert_int_equal(stat(path, &sb), 0);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(one_thread),
    cmocka_unit_test(three_threads),
    cmocka_unit_test(encoder_failure_is_reported),
    cmocka_unit_test(every_sink_sees_every_frame),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
