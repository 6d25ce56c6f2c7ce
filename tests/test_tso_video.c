/* The ffmpeg process: argument vector, lookup, a real encode, and the failure paths (a stand-in
 * that fails, a stop) leave no partial video, no zombie and no leaked descriptor. */
#include "tt.h"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "tso_video.h"

enum { W = 64, H = 36 };
static uint8_t frame[W * H * 4];

static const char *script(const char *name, const char *body)
{
  const char *p = tt_write(name, body);
  chmod(p, 0755);
  return p;
}

static int exists(const char *path) { return access(path, F_OK) == 0; }

static void no_children_left(void)
{
  errno = 0;
  assert_int_equal(waitpid(-1, NULL, WNOHANG), -1);   /* nothing to reap: no zombie */
  assert_int_equal(errno, ECHILD);
}

static void arguments(void **st)
{
  (void)st;
  tso_video_options o = { "/usr/bin/ffmpeg", "x.mp4", "x.log", 1280, 720, 30, TSO_CODEC_H264, -1, NULL, 0 };
  char buf[8192], *argv[64], joined[8192] = "";
  const int n = tso_video_args(&o, "out.partial", buf, sizeof buf, argv);
  assert_true(n > 20);
  for (int i = 0; i < n; i++)
    strcat(strcat(joined, argv[i]), " ");
  const char *want[] = { "-f rawvideo -pix_fmt rgba -s 1280x720 -framerate 30 -i -", "vflip", "out_color_matrix=bt709",
                         "flags=bitexact+accurate_rnd", "format=yuv420p", "-c:v libx264 -preset veryfast -crf 20",
                         "-threads 2", "-colorspace bt709", "-color_range tv", "-fflags +bitexact -flags:v +bitexact",
                         "-movflags +faststart -f mp4 out.partial" };
  for (size_t i = 0; i < sizeof want / sizeof want[0]; i++)
    if (!strstr(joined, want[i]))
      fail_msg("ffmpeg arguments lack '%s': %s", want[i], joined);
  o.codec = TSO_CODEC_VP9;
  o.crf = 40;
  tso_video_args(&o, "out.partial", buf, sizeof buf, argv);
  joined[0] = '\0';
  for (int i = 0; argv[i]; i++)
    strcat(strcat(joined, argv[i]), " ");
  assert_non_null(strstr(joined, "-c:v libvpx-vp9 -crf 40 -b:v 0"));
  assert_non_null(strstr(joined, "-f webm out.partial"));
}

static void lookup(void **st)
{
  (void)st;
  char path[4096], err[600];
  setenv("TAXISIM_FFMPEG", "/nonexistent/ffmpeg", 1);
  assert_int_equal(tso_video_find_ffmpeg(path, sizeof path, err, sizeof err), -1);
  assert_non_null(strstr(err, "TAXISIM_FFMPEG=/nonexistent/ffmpeg is not an executable file"));
  unsetenv("TAXISIM_FFMPEG");
  const char *old = getenv("PATH");
  char saved[4096];
  snprintf(saved, sizeof saved, "%s", old ? old : "");
  setenv("PATH", "/nonexistent", 1);
  assert_int_equal(tso_video_find_ffmpeg(path, sizeof path, err, sizeof err), -1);
  assert_non_null(strstr(err, "apt-get install ffmpeg"));
  setenv("PATH", saved, 1);
  assert_int_equal(tso_video_find_ffmpeg(path, sizeof path, err, sizeof err), 0);
}

static void encodes_and_renames(void **st)
{
  (void)st;
  char ffmpeg[4096], err[1200], out[600], log[600];
  assert_int_equal(tso_video_find_ffmpeg(ffmpeg, sizeof ffmpeg, err, sizeof err), 0);
  snprintf(out, sizeof out, "%s/ok.mp4", tt_tmpdir());
  snprintf(log, sizeof log, "%s/ok.log", tt_tmpdir());
  tso_video_options o = { ffmpeg, out, log, W, H, 10, TSO_CODEC_H264, -1, "ultrafast", 1 };
  tso_video *v = tso_video_start(&o, err, sizeof err);
  assert_non_null(v);
  char partial[700];
  snprintf(partial, sizeof partial, "%s/.ok.mp4.partial", tt_tmpdir());
  for (int k = 0; k < 10; k++) {
    memset(frame, k * 20, sizeof frame);
    assert_int_equal(tso_video_write(v, frame), 0);
  }
  assert_false(exists(out));                   /* only the temporary name while encoding */
  assert_int_equal(tso_video_finish(v, err, sizeof err), 0);
  assert_true(exists(out));
  assert_false(exists(partial));
  assert_false(exists(log));                   /* an empty log is not kept */
  no_children_left();
}

static void failing_encoder_leaves_nothing(void **st)
{
  (void)st;
  /* a descriptor this process holds without close-on-exec (as another thread's open file would
   * be): the child must not have it */
  const int canary = open(tt_write("canary", "x"), O_RDONLY);
  assert_true(canary > 2);
  char leaked[600];
  snprintf(leaked, sizeof leaked, "%s/leaked.txt", tt_tmpdir());
  /* reads a little, complains and fails, as a broken ffmpeg would */
  char body[1200];
  snprintf(body, sizeof body, "#!/bin/sh\nif [ -e /proc/$$/fd/%d ]; then echo leaked > '%s'; fi\nhead -c 5000 > /dev/null\n"
                              "echo 'stand-in: encoder exploded' >&2\nexit 1\n", canary, leaked);
  const char *fake = script("fake-ffmpeg", body);
  char err[1200], out[600], log[600];
  snprintf(out, sizeof out, "%s/bad.mp4", tt_tmpdir());
  snprintf(log, sizeof log, "%s/bad.log", tt_tmpdir());
  tso_video_options o = { fake, out, log, W, H, 10, TSO_CODEC_H264, -1, NULL, 0 };
  tso_video *v = tso_video_start(&o, err, sizeof err);
  assert_non_null(v);
  int rc = 0;
  for (int k = 0; k < 200 && rc == 0; k++)
    rc = tso_video_write(v, frame);
  assert_int_equal(rc, -1);                    /* EPIPE, not a SIGPIPE death */
  tso_video_kill(v);                           /* it failed first: kill must not hide that */
  assert_int_equal(tso_video_finish(v, err, sizeof err), -1);
  assert_non_null(strstr(err, "ffmpeg exited with status 1"));
  assert_non_null(strstr(err, "stand-in: encoder exploded"));
  assert_false(exists(out));
  assert_true(exists(log));                    /* kept for the user */
  assert_false(exists(leaked));                /* no descriptor leaked into the child */
  no_children_left();
  close(canary);
}

/* ffmpeg 5.1 exits 0 after "Error writing trailer ...: No space left on device", leaving a video
 * without its index: an error in the log (it runs with -loglevel error) is a failure whatever the
 * exit status. The stand-in writes its output (the last argument), logs that error, exits 0. */
static void error_logged_with_exit_status_0_is_a_failure(void **st)
{
  (void)st;
  const char *fake = script("trailer-ffmpeg", "#!/bin/sh\nfor a in \"$@\"; do last=$a; done\n"
                                              "cat > \"$last\"\n"
                                              "echo \"[mp4 @ 0x1] Error writing trailer of $last: No space left on device\" >&2\n"
                                              "exit 0\n");
  char err[1200], out[600], log[600];
  snprintf(out, sizeof out, "%s/trailer.mp4", tt_tmpdir());
  snprintf(log, sizeof log, "%s/trailer.log", tt_tmpdir());
  tso_video_options o = { fake, out, log, W, H, 10, TSO_CODEC_H264, -1, NULL, 0 };
  tso_video *v = tso_video_start(&o, err, sizeof err);
  assert_non_null(v);
  for (int k = 0; k < 5; k++)
    assert_int_equal(tso_video_write(v, frame), 0);
  assert_int_equal(tso_video_finish(v, err, sizeof err), -1);
  assert_non_null(strstr(err, "ffmpeg reported an error (though it exited with status 0); no video written"));
  assert_non_null(strstr(err, "No space left on device"));
  assert_false(exists(out));                   /* neither the video nor its partial file */
  char partial[700];
  snprintf(partial, sizeof partial, "%s/.trailer.mp4.partial", tt_tmpdir());
  assert_false(exists(partial));
  assert_true(exists(log));
  no_children_left();
  /* a log that cannot be written (the disk the video filled, here a missing folder): ffmpeg's
   * words are still in the message, and it says where the log could not go */
  snprintf(log, sizeof log, "%s/no/such/folder/trailer.log", tt_tmpdir());
  o.log_path = log;
  v = tso_video_start(&o, err, sizeof err);
  assert_non_null(v);
  assert_int_equal(tso_video_write(v, frame), 0);
  assert_int_equal(tso_video_finish(v, err, sizeof err), -1);
  assert_non_null(strstr(err, "No space left on device"));
  assert_non_null(strstr(err, "its log could not be written to"));
  assert_false(exists(out));
  no_children_left();
}

static void stopping_removes_the_partial_video(void **st)
{
  (void)st;
  char ffmpeg[4096], err[1200], out[600], log[600];
  assert_int_equal(tso_video_find_ffmpeg(ffmpeg, sizeof ffmpeg, err, sizeof err), 0);
  snprintf(out, sizeof out, "%s/stop.mp4", tt_tmpdir());
  snprintf(log, sizeof log, "%s/stop.log", tt_tmpdir());
  tso_video_options o = { ffmpeg, out, log, W, H, 10, TSO_CODEC_H264, -1, NULL, 1 };
  tso_video *v = tso_video_start(&o, err, sizeof err);
  for (int k = 0; k < 5; k++)
    tso_video_write(v, frame);
  tso_video_kill(v);
  assert_int_equal(tso_video_finish(v, err, sizeof err), -2);
  assert_false(exists(out));
  no_children_left();
}

int main(void)
{
  signal(SIGPIPE, SIG_IGN);
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(arguments),
    cmocka_unit_test(lookup),
    cmocka_unit_test(encodes_and_renames),
    cmocka_unit_test(failing_encoder_leaves_nothing),
    cmocka_unit_test(error_logged_with_exit_status_0_is_a_failure),
    cmocka_unit_test(stopping_removes_the_partial_video),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
