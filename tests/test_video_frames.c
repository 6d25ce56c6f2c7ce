/* The video against the PNG frames: the decoded first and last frames match the PNG frames of the
 * same times to an RGB PSNR of at least 25 dB (yuv420p halves the colour resolution of thin
 * coloured lines and CRF 20 is lossy; measured 28 dB, against 15 dB for frames 3 s apart), and
 * each matches its own time better than the other end's by more than 3 dB.
 * Usage: test_video_frames TAXISIM */
#include "tt.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tso_png.h"

static const char *taxisim;

static double psnr(const char *a, const char *b)
{
  uint8_t *pa = NULL, *pb = NULL;
  int wa = 0, ha = 0, wb = 0, hb = 0;
  char err[600];
  if (tso_png_read(a, &pa, &wa, &ha, err, sizeof err) != 0 || tso_png_read(b, &pb, &wb, &hb, err, sizeof err) != 0)
    fail_msg("%s", err);
  assert_int_equal(wa, wb);
  assert_int_equal(ha, hb);
  double se = 0;
  for (size_t i = 0; i < (size_t)wa * ha; i++)
    for (int k = 0; k < 3; k++) {
      const double d = (double)pa[4 * i + k] - pb[4 * i + k];
      se += d * d;
    }
  free(pa);
  free(pb);
  const double mse = se / (3.0 * wa * ha);
  return mse > 0 ? 10 * log10(255.0 * 255.0 / mse) : 99.0;
}

static void run(const char *cmd)
{
  if (system(cmd) != 0)
    fail_msg("command failed: %s", cmd);
}

static void decoded_frames_match_the_pngs(void **st)
{
  (void)st;
  const char *d = tt_tmpdir();
  char cmd[2000];
  snprintf(cmd, sizeof cmd, "'%s' run '%s' -o '%s/v' --width 320 --height 180 --fps 10 --start 6 --end 9 --quiet", taxisim,
           tt_source("scenarios/lane_change_heavy_fwd.ini"), d);
  run(cmd);
  const char *dir = "v/lane_change_heavy_fwd";
  snprintf(cmd, sizeof cmd, "cd '%s' && ffmpeg -v error -y -i %s/lane_change_heavy_fwd.mp4 -vf 'select=eq(n\\,0)' -frames:v 1 first.png"
                            " && ffmpeg -v error -y -i %s/lane_change_heavy_fwd.mp4 -vf 'select=eq(n\\,30)' -frames:v 1 last.png",
           d, dir, dir);
  run(cmd);
  char first[600], last[600], png0[600], png30[600];
  snprintf(first, sizeof first, "%s/first.png", d);
  snprintf(last, sizeof last, "%s/last.png", d);
  snprintf(png0, sizeof png0, "%s/%s/frames/frame_000000.png", d, dir);
  snprintf(png30, sizeof png30, "%s/%s/frames/frame_000030.png", d, dir);
  const double p00 = psnr(first, png0), p11 = psnr(last, png30), p01 = psnr(first, png30), p10 = psnr(last, png0);
  printf("  PSNR first/frame 0 %.1f dB, last/frame 30 %.1f dB; crossed %.1f / %.1f dB\n", p00, p11, p01, p10);
  assert_true(p00 >= 25.0);
  assert_true(p11 >= 25.0);
  assert_true(p00 > p01 + 3.0);
  assert_true(p11 > p10 + 3.0);
}

int main(int argc, char **argv)
{
  if (argc < 2) {
    fprintf(stderr, "usage: test_video_frames TAXISIM\n");
    return 2;
  }
  taxisim = argv[1];
  const struct CMUnitTest tests[] = { cmocka_unit_test(decoded_frames_match_the_pngs) };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
