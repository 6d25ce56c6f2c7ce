/* Golden frames: every paper scenario, and each camera mode, rendered at 320x180 and compared with
 * tests/golden/<scenario>/<tag>.png (or an accepted alternate <tag>_1.png, _2.png ...) by the
 * comparison of `taxisim diff` (tsd_compare: YIQ distance, threshold 0.1).
 *
 * Tolerance: a frame passes with at most 0.05 % of its pixels differing (28 of 57 600), i.e.
 * `taxisim diff GOLDEN ACTUAL --max-diff-ratio 0.0005`. On the machine that made the goldens the
 * count is 0; the margin is for the few edge pixels llvmpipe moves on a CPU with other vector
 * features (shared/reference/machine-baselines.md section 2).
 *
 * On failure the actual frame and a diff image (reference in grey, differing pixels red) are left
 * under the build tree and their paths printed. Regenerate on purpose with
 *   scripts/update-goldens.sh        (TAXISIM_UPDATE_GOLDENS=1 build-test/tests/test_render_golden)
 * and review the changed PNGs in the diff before committing them (README, "Golden frames"). */
#include "tt.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>

#include "ts_sim.h"
#include "ts_trajectory.h"
#include "tsc_scenario.h"
#include "tsd_diff.h"
#include "tso_file.h"
#include "tso_png.h"
#include "tsp_render.h"
#include "tsv_frame.h"

#ifndef TT_BINARY_DIR
#error "TT_BINARY_DIR must name the build tree"
#endif

enum { W = 320, H = 180 };
#define MAX_DIFF_FRACTION 0.0005

typedef void (*mutator)(tsc_scenario *sc);

typedef struct golden_case {
  const char *scenario;
  ts_camera_mode camera;
  double t;
  const char *tag;
  int charts;      /* 1: strip charts of vx, r and delta */
  mutator mutate;  /* NULL, or a change to the scenario */
} golden_case;

/* a caption in three scripts and with symbols: Latin with diacritics, Greek, Cyrillic, degree, arrow */
static void utf8_caption(tsc_scenario *s)
{
  s->ncaptions = 1;
  s->caption_t[0] = 2.0;
  snprintf(s->caption_text[0], sizeof s->caption_text[0], "%s",
           "D\xc3\xa9port lat\xc3\xa9ral: \xce\xb4 = 10\xc2\xb0 \xe2\x86\x92 \xd1\x81\xd0\xbc\xd1\x8f\xd0\xbd\xd0\xb0 \xd0\xbd\xd0\xb0 "
           "\xd0\xbb\xd0\xb5\xd0\xbd\xd1\x82\xd0\xb0\xd1\x82\xd0\xb0");
}

static const golden_case cases[] = {
  { "lane_change_heavy_fwd", TS_CAMERA_FOLLOW, 0.0, "follow_t00", 0, NULL },
  { "lane_change_heavy_fwd", TS_CAMERA_FOLLOW, 7.0, "follow_t07", 0, NULL },
  { "lane_change_heavy_fwd", TS_CAMERA_FOLLOW, 14.0, "follow_t14", 0, NULL },
  { "lane_change_heavy_fwd", TS_CAMERA_FOLLOW_NORTH, 7.0, "follow_north_t07", 0, NULL },
  { "lane_change_heavy_fwd", TS_CAMERA_OVERVIEW, 20.0, "overview_t20", 0, NULL },
  { "lane_change_heavy_fwd", TS_CAMERA_FOLLOW, 10.0, "caption_t10", 0, NULL },
  { "lane_change_heavy_fwd", TS_CAMERA_FOLLOW, 12.0, "charts_t12", 1, NULL },
  { "lane_change_light_fwd", TS_CAMERA_FOLLOW, 7.0, "follow_t07", 0, NULL },
  { "lane_change_light_rwd", TS_CAMERA_FOLLOW, 7.0, "follow_t07", 0, NULL },
  { "lane_change_heavy_rwd", TS_CAMERA_FOLLOW, 7.0, "follow_t07", 0, NULL },
  { "takeoff_validation", TS_CAMERA_FOLLOW, 15.0, "follow_t15", 0, NULL },
  { "takeoff_validation", TS_CAMERA_OVERVIEW, 30.0, "overview_t30", 0, NULL },
  { "lane_change_heavy_fwd", TS_CAMERA_FOLLOW, 3.0, "caption_utf8_t03", 0, utf8_caption },
};

static int updating(void) { return getenv("TAXISIM_UPDATE_GOLDENS") && strcmp(getenv("TAXISIM_UPDATE_GOLDENS"), "1") == 0; }

static void mkdirs(const char *path)
{
  char buf[1024];
  snprintf(buf, sizeof buf, "%s", path);
  for (char *p = buf + 1; *p; p++)
    if (*p == '/') {
      *p = '\0';
      mkdir(buf, 0755);
      *p = '/';
    }
  mkdir(buf, 0755);
}

static tsc_scenario sc;   /* the scenario of the last render_case */
static tsv_camera last_cam;
static ts_sample last_sample;

static char gl_info[256];
static void keep_info(void *user, const char *gl)
{
  (void)user;
  snprintf(gl_info, sizeof gl_info, "%s", gl);
}

static int keep_frame(void *user, const uint8_t *rgba, long index, double t)
{
  (void)index;
  (void)t;
  memcpy(user, rgba, (size_t)W * H * 4);
  return 0;
}

/* Renders one case into rgba (bottom-up) through the pipeline `taxisim run` uses (a show of one
 * frame at the case's time, into a sink that keeps it), after `mutate` (may be NULL) changed the
 * scenario; returns the renderer description. */
static const char *render_case_with(const golden_case *c, tsr_backend backend, uint8_t *rgba, mutator mutate)
{
  char rel[128], err[600];
  snprintf(rel, sizeof rel, "scenarios/%s.ini", c->scenario);
  tsc_error e;
  if (tsc_scenario_load(tt_source(rel), NULL, &sc, &e) != 0)
    fail_msg("%s", e.msg);
  if (mutate) {
    mutate(&sc);
    ts_model_derive(&sc.model);
  }
  sc.render.width = W;
  sc.render.height = H;
  sc.render.camera = c->camera;
  if (c->charts) {
    sc.render.ncharts = 3;
    sc.render.charts[0] = TS_F_vx;
    sc.render.charts[1] = TS_F_r;
    sc.render.charts[2] = TS_F_delta;
  }
  ts_trajectory tr = { 0 };
  assert_int_equal(ts_trajectory_simulate(&sc.model, &tr), 0);
  tsp_show show = tsp_show_one(&sc, &tr, NULL);
  show.timeline = (tsp_timeline){ c->t, c->t, sc.render.fps, 1.0, 0.0 };
  tso_sink *keep = tso_sink_callback(keep_frame, rgba);
  const tsp_render_options ro = { .backend = backend, .info = keep_info };
  if (tsp_render(&show, &ro, &keep, 1, err, sizeof err) != 0)
    fail_msg("%s", err);
  /* where the camera was, for the regression checks */
  tsp_view view;
  tsv_frames f;
  tsp_frames_init(&f, &show, &view);
  ts_trajectory_at(&tr, c->t, &last_sample);
  last_cam = tsv_frames_camera(&f, &last_sample);
  ts_trajectory_free(&tr);
  return gl_info;
}

static const char *render_case(const golden_case *c, tsr_backend backend, uint8_t *rgba)
{
  return render_case_with(c, backend, rgba, c->mutate);
}

/* Compares a bottom-up frame with a top-down reference as `taxisim diff` does; fills diff_img
 * (top-down) and returns the differing pixel count. */
static long compare(const uint8_t *frame, const uint8_t *ref, uint8_t *diff_img, tsd_result *r)
{
  static uint8_t top[W * H * 4];
  for (int y = 0; y < H; y++)
    memcpy(top + (size_t)y * W * 4, frame + (size_t)(H - 1 - y) * W * 4, (size_t)W * 4);
  const tsd_options o = tsd_options_defaults();
  tsd_compare(ref, top, W, H, &o, r, diff_img);
  return r->diff_pixels;
}

/* The golden tag.png of a case, read top-down. */
static uint8_t *golden(const golden_case *c)
{
  char path[1200], err[600];
  snprintf(path, sizeof path, "%s/tests/golden/%s/%s.png", TT_SOURCE_DIR, c->scenario, c->tag);
  uint8_t *ref;
  int w, h;
  if (tso_png_read(path, &ref, &w, &h, err, sizeof err) != 0)
    fail_msg("%s", err);
  return ref;
}

/* 1 when the PNG at path holds exactly this bottom-up frame */
static int same_pixels(const char *path, const uint8_t *frame)
{
  uint8_t *ref;
  int w, h, same = 0;
  char err[600];
  if (access(path, R_OK) != 0 || tso_png_read(path, &ref, &w, &h, err, sizeof err) != 0)
    return 0;
  if (w == W && h == H) {
    same = 1;
    for (int y = 0; y < H && same; y++)
      same = memcmp(ref + (size_t)y * W * 4, frame + (size_t)(H - 1 - y) * W * 4, (size_t)W * 4) == 0;
  }
  free(ref);
  return same;
}

static void golden_frames(void **st)
{
  (void)st;
  static uint8_t frame[W * H * 4], diff_img[W * H * 4];
  const char *info = NULL;
  int failures = 0;
  char err[600];
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    const golden_case *c = &cases[i];
    info = render_case(c, TSR_BACKEND_OSMESA, frame);
    char dir[1024], path[1200];
    snprintf(dir, sizeof dir, "%s/tests/golden/%s", TT_SOURCE_DIR, c->scenario);
    if (updating()) {
      mkdirs(dir);
      snprintf(path, sizeof path, "%s/%s.png", dir, c->tag);
      if (same_pixels(path, frame)) { /* rewriting it would only churn its bytes (another deflate) */
        printf("  kept  %s (same pixels)\n", path);
        continue;
      }
      if (tso_png_write(path, frame, W, H, 9, NULL, 0, err, sizeof err) != 0)
        fail_msg("%s", err);
      printf("  wrote %s\n", path);
      continue;
    }
    long best = -1;
    char used[1200] = "";
    for (int alt = 0; alt < 10; alt++) {
      if (alt == 0)
        snprintf(path, sizeof path, "%s/%s.png", dir, c->tag);
      else
        snprintf(path, sizeof path, "%s/%s_%d.png", dir, c->tag, alt);
      if (access(path, R_OK) != 0) {
        if (alt == 0)
          fail_msg("no golden %s; create it with scripts/update-goldens.sh", path);
        break;
      }
      uint8_t *ref;
      int w, h;
      if (tso_png_read(path, &ref, &w, &h, err, sizeof err) != 0)
        fail_msg("%s", err);
      if (w != W || h != H)
        fail_msg("%s is %dx%d, not %dx%d", path, w, h, W, H);
      tsd_result res;
      const long n = compare(frame, ref, diff_img, &res);
      free(ref);
      if (best < 0 || n < best) {
        best = n;
        snprintf(used, sizeof used, "%s", path);
      }
      if (n == 0)
        break;
    }
    const long allowed = (long)(MAX_DIFF_FRACTION * W * H);
    printf("  %-22s %-17s %4ld differing pixels (allowed %ld) against %s\n", c->scenario, c->tag, best, allowed,
           strrchr(used, '/') + 1);
    if (best > allowed) {
      char out[1024], a[1200], d[1200];
      snprintf(out, sizeof out, "%s/golden-actual/%s", TT_BINARY_DIR, c->scenario);
      mkdirs(out);
      snprintf(a, sizeof a, "%s/%s.png", out, c->tag);
      snprintf(d, sizeof d, "%s/%s-diff.png", out, c->tag);
      tso_png_write(a, frame, W, H, 6, NULL, 0, err, sizeof err);
      uint8_t *ref;
      int w, h;
      tso_png_read(used, &ref, &w, &h, err, sizeof err);
      tsd_result res;
      compare(frame, ref, diff_img, &res);
      free(ref);
      tso_png_write_topdown(d, diff_img, W, H, 6, err, sizeof err);
      printf("  FAILED: actual %s\n          diff   %s\n", a, d);
      failures++;
    }
  }
  if (updating()) {
    char path[1024];
    snprintf(path, sizeof path, "%s/tests/golden/metadata.json", TT_SOURCE_DIR);
    tso_file f;
    if (tso_file_open(&f, path, err, sizeof err) != 0)
      fail_msg("%s", err);
    fprintf(f.f, "{\n  \"renderer\": \"%s\",\n  \"backend\": \"osmesa\",\n  \"size\": \"%dx%d\",\n"
                 "  \"msaa\": 0,\n  \"font\": \"DejaVu Sans Mono (fonts-dejavu-core)\",\n"
                 "  \"png_level\": 9,\n  \"tolerance\": \"taxisim diff --threshold 0.1 --max-diff-ratio %g\"\n}\n",
            info, W, H, MAX_DIFF_FRACTION);
    if (tso_file_commit(&f, err, sizeof err) != 0)
      fail_msg("%s", err);
    printf("  wrote %s\n", path);
  }
  assert_int_equal(failures, 0);
}

static void steer_half_a_degree_more(tsc_scenario *s)
{
  for (int i = 0; i < s->model.ctl.steering.n; i++)
    s->model.ctl.steering.v[i] += 0.5 * TT_DEG;
}

static void move_the_cg(tsc_scenario *s) { s->model.cg += 0.04; } /* 21 % -> 25 % MAC */

/* A real change must fail against the goldens, with the difference box over the aircraft. */
static void regression_caught(mutator m, const char *what)
{
  static uint8_t frame[W * H * 4], diff_img[W * H * 4];
  const golden_case *c = &cases[4];   /* lane change, overview at 20 s */
  render_case_with(c, TSR_BACKEND_OSMESA, frame, m);
  uint8_t *ref = golden(c);
  tsd_result r;
  const long n = compare(frame, ref, diff_img, &r);
  free(ref);
  double px, py;   /* the aircraft in the changed frame, top-down pixel rows */
  tsv_camera_to_px(&last_cam, last_sample.s.x, last_sample.s.y, &px, &py);
  py = H - py;
  printf("  %s: %ld differing pixels, box x %d-%d y %d-%d, aircraft at (%.0f, %.0f)\n", what, n, r.x0, r.x1, r.y0, r.y1,
         px, py);
  assert_true(n > (long)(MAX_DIFF_FRACTION * W * H));
  assert_true(px >= r.x0 && px <= r.x1 && py >= r.y0 && py <= r.y1);
}

static void steering_change_is_caught(void **st) { (void)st; regression_caught(steer_half_a_degree_more, "steering +0.5 deg"); }
static void cg_change_is_caught(void **st) { (void)st; regression_caught(move_the_cg, "CG 21 -> 25 % MAC"); }

static void egl_renders_the_same_frame(void **st)
{
  (void)st;
  static uint8_t a[W * H * 4], b[W * H * 4];
  render_case(&cases[1], TSR_BACKEND_OSMESA, a);
  render_case(&cases[1], TSR_BACKEND_EGL, b);
  assert_memory_equal(a, b, sizeof a);
  render_case(&cases[1], TSR_BACKEND_OSMESA, b);   /* and the same again */
  assert_memory_equal(a, b, sizeof a);
}

int main(void)
{
  gsl_set_error_handler_off();
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(golden_frames),
    cmocka_unit_test(steering_change_is_caught),
    cmocka_unit_test(cg_change_is_caught),
    cmocka_unit_test(egl_renders_the_same_frame),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
