/* Sets of images: pairing by name, missing and extra frames, errors that never pass, the report
 * in text and JSON. (Videos are covered end to end by tests/cli/test_diff.sh.) */
#include "tt.h"

#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <cjson/cJSON.h>

#include "tsd_set.h"
#include "tso_png.h"

enum { W = 16, H = 8 };

static void write_png(const char *dir, const char *name, uint8_t shade)
{
  uint8_t rgba[W * H * 4];
  for (int i = 0; i < W * H; i++) {
    rgba[4 * i] = rgba[4 * i + 1] = rgba[4 * i + 2] = shade;
    rgba[4 * i + 3] = 255;
  }
  char path[800], err[600];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  if (tso_png_write_topdown(path, rgba, W, H, 1, err, sizeof err) != 0)
    fail_msg("%s", err);
}

static const char *folder(const char *name)
{
  static char buf[4][600];
  static int k;
  k = (k + 1) % 4;
  snprintf(buf[k], sizeof buf[k], "%s/%s", tt_tmpdir(), name);
  mkdir(buf[k], 0755);
  return buf[k];
}

static void folders_pair_by_name(void **st)
{
  (void)st;
  const char *a = folder("a"), *b = folder("b");
  write_png(a, "frame_000000.png", 10);
  write_png(b, "frame_000000.png", 10);
  write_png(a, "frame_000001.png", 10);
  write_png(b, "frame_000001.png", 200);  /* differs */
  write_png(a, "frame_000002.png", 10);   /* missing in B */
  write_png(b, "frame_000003.png", 10);   /* extra in B */
  tsd_set_options o = tsd_set_defaults();
  o.threads = 2;
  tsd_report rep;
  assert_int_equal(tsd_set_compare(a, b, &o, &rep), 1);
  assert_string_equal(rep.kind, "folders");
  assert_int_equal(rep.n, 4);
  assert_int_equal(rep.different, 1);
  assert_int_equal(rep.missing, 1);
  assert_int_equal(rep.extra, 1);
  assert_int_equal(rep.pairs[0].status, TSD_COMPARED);
  assert_true(rep.pairs[0].pass);
  assert_int_equal(rep.pairs[1].r.diff_pixels, W * H);
  assert_int_equal(rep.pairs[2].status, TSD_MISSING);
  assert_int_equal(rep.pairs[3].status, TSD_EXTRA);
  char *json = tsd_report_json(&rep, 1);
  cJSON *j = cJSON_Parse(json);
  assert_non_null(j);
  cJSON *s = cJSON_GetObjectItem(j, "summary");
  assert_int_equal(cJSON_GetObjectItem(s, "different")->valueint, 1);
  assert_string_equal(cJSON_GetObjectItem(s, "result")->valuestring, "different");
  cJSON_Delete(j);
  free(json);
  char text[4096] = "";
  FILE *f = fmemopen(text, sizeof text, "w");
  tsd_report_print(&rep, &o, 0, f, f);
  fclose(f);
  assert_non_null(strstr(text, "frame_000002.png: missing in"));
  assert_non_null(strstr(text, "2 pairs compared: 1 differ, 1 missing in B, 1 extra in B, 0 errors: DIFFERENT"));
  tsd_report_free(&rep);
  /* a tolerance that covers the difference passes the pair, not the missing frame */
  o.max_pixels = -1;
  o.max_ratio = 1;
  assert_int_equal(tsd_set_compare(a, b, &o, &rep), 1);
  assert_int_equal(rep.different, 0);
  tsd_report_free(&rep);
}

static void errors_never_pass(void **st)
{
  (void)st;
  const char *empty = folder("empty"), *c = folder("c"), *d = folder("d");
  tsd_set_options o = tsd_set_defaults();
  tsd_report rep;
  write_png(c, "frame_000000.png", 1);
  assert_int_equal(tsd_set_compare(empty, c, &o, &rep), 2);
  assert_non_null(strstr(rep.failure, "no PNG files in the folder"));
  tsd_report_free(&rep);
  /* a file that is not a PNG among the frames: an error pair */
  char path[800];
  snprintf(path, sizeof path, "%s/frame_000000.png", d);
  FILE *f = fopen(path, "w");
  fputs("not a png", f);
  fclose(f);
  assert_int_equal(tsd_set_compare(c, d, &o, &rep), 2);
  assert_int_equal(rep.errors, 1);
  assert_non_null(strstr(rep.pairs[0].err, "frame_000000.png"));
  tsd_report_free(&rep);
  assert_int_equal(tsd_set_compare(c, path, &o, &rep), 2);
  assert_non_null(strstr(rep.failure, "compare two files or two folders"));
  tsd_report_free(&rep);
  snprintf(path, sizeof path, "%s/frame_000000.png", c);
  assert_int_equal(tsd_set_compare(path, "/nonexistent.png", &o, &rep), 2);
  assert_non_null(strstr(rep.failure, "/nonexistent.png: No such file or directory"));
  tsd_report_free(&rep);
}

static void two_files_with_a_diff_image(void **st)
{
  (void)st;
  const char *e = folder("e");
  write_png(e, "x.png", 0);
  write_png(e, "y.png", 255);
  char a[800], b[800], out[800];
  snprintf(a, sizeof a, "%s/x.png", e);
  snprintf(b, sizeof b, "%s/y.png", e);
  snprintf(out, sizeof out, "%s/diff.png", e);
  tsd_set_options o = tsd_set_defaults();
  o.diff_out = out;
  tsd_report rep;
  assert_int_equal(tsd_set_compare(a, b, &o, &rep), 1);
  assert_string_equal(rep.kind, "images");
  struct stat sb;
  assert_int_equal(stat(out, &sb), 0);
  tsd_report_free(&rep);
  assert_int_equal(tsd_set_compare(a, a, &o, &rep), 0);
  tsd_report_free(&rep);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(folders_pair_by_name),
    cmocka_unit_test(errors_never_pass),
    cmocka_unit_test(two_files_with_a_diff_image),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
