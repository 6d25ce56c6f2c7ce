/* Tacview ACMI export: the projection against WGS-84 figures, the file against the format's
 * rules, and its positions round-tripped to the CSV's within 1e-6 degrees. */
#include "tt.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ts_trajectory.h"
#include "tso_acmi.h"
#include "tso_csv.h"

static void projection(void **st)
{
  (void)st;
  /* at 52 deg N one degree of latitude is 111 257 m and one of longitude 68 677 m (WGS-84) */
  tso_acmi_place p = { 52.0, 4.7, 0.0, 0.0 };
  double dlat, dlon;
  tso_acmi_offsets(&p, 1000.0, 0.0, &dlat, &dlon);
  assert_rel(dlat, 1000.0 / 111257.0, 1e-4);
  assert_near(dlon, 0.0, 1e-15);
  tso_acmi_offsets(&p, 0.0, 1000.0, &dlat, &dlon);   /* Y is east when X is north */
  assert_rel(dlon, 1000.0 / 68677.0, 1e-4);
  p.heading = TS_PI / 2;                               /* X along a runway heading east */
  tso_acmi_offsets(&p, 1000.0, 0.0, &dlat, &dlon);
  assert_near(dlat, 0.0, 1e-15);
  assert_rel(dlon, 1000.0 / 68677.0, 1e-4);
}

static void file_follows_the_format_and_round_trips(void **st)
{
  (void)st;
  /* 60 t, CG 25 %, 15 % thrust, a lane change from 10 m/s: 12 s at 10 samples/s */
  ts_model m;
  tt_a319(&m, 60000, 25);
  tt_throttle(&m, 0.15);
  m.duration = 12;
  m.sample_rate = 10;
  m.initial.vx = 10;
  m.ctl.steering = (ts_schedule){ 5, { 0, 2, 6, 8, 10 }, { 0, 10 * TT_DEG, 10 * TT_DEG, -10 * TT_DEG, 0 } };
  ts_trajectory tr = { 0 };
  assert_int_equal(ts_trajectory_simulate(&m, &tr), 0);
  const tso_acmi_place place = { 52.3, 4.7, 183 * TT_DEG, 25.0 };

  char *acmi = NULL, *csv = NULL;
  size_t acmi_len = 0, csv_len = 0;
  FILE *f = open_memstream(&acmi, &acmi_len);
  const long n = 121; /* 12 s at 10 frames/s */
  assert_true(tso_acmi_write(f, &place, "acmi_test", "Airbus A319-100", &tr, 0.0, 0.1, 0.1, n, 0) >= 0);
  fclose(f);
  f = open_memstream(&csv, &csv_len);
  tso_csv_header(f);
  for (size_t i = 0; i < tr.n; i++)
    tso_csv_row(f, &tr.s[i]);
  fclose(f);

  /* the CSV's own x_m, y_m (printed to 10 digits) for each sample */
  double xs[200], ys[200];
  int rows = 0;
  char *save = NULL;
  strtok_r(csv, "\n", &save);   /* header */
  for (char *line = strtok_r(NULL, "\n", &save); line && rows < 200; line = strtok_r(NULL, "\n", &save)) {
    double t;
    if (sscanf(line, "%lf,%lf,%lf", &t, &xs[rows], &ys[rows]) != 3)
      fail_msg("bad CSV row %s", line);
    rows++;
  }
  assert_int_equal(rows, 121);

  /* the ACMI, line by line */
  int line_no = 0, frames = 0, objects = 0, have_ref_lon = 0, have_ref_lat = 0;
  double last_t = -1;
  for (char *line = strtok_r(acmi, "\n", &save); line; line = strtok_r(NULL, "\n", &save)) {
    line_no++;
    if (line_no == 1) {
      assert_string_equal(line, "FileType=text/acmi/tacview");
      continue;
    }
    if (line_no == 2) {
      assert_string_equal(line, "FileVersion=2.2");
      continue;
    }
    if (line[0] == '#') {          /* a time frame: seconds, increasing */
      const double t = atof(line + 1);
      assert_true(t > last_t);
      last_t = t;
      frames++;
      continue;
    }
    if (strncmp(line, "0,", 2) == 0) {   /* global properties */
      double v;
      if (sscanf(line, "0,ReferenceLongitude=%lf", &v) == 1) {
        assert_near(v, 4.7, 1e-12);
        have_ref_lon = 1;
      }
      if (sscanf(line, "0,ReferenceLatitude=%lf", &v) == 1) {
        assert_near(v, 52.3, 1e-12);
        have_ref_lat = 1;
      }
      assert_non_null(strchr(line, '='));
      continue;
    }
    /* an object line: id,T=lon|lat|alt|roll|pitch|yaw[,more properties] */
    double lon, lat, alt, roll, pitch, yaw;
    if (sscanf(line, "101,T=%lf|%lf|%lf|%lf|%lf|%lf", &lon, &lat, &alt, &roll, &pitch, &yaw) != 6)
      fail_msg("line %d is not an object line: %s", line_no, line);
    assert_true(frames >= 1);
    double dlat, dlon;
    tso_acmi_offsets(&place, xs[objects], ys[objects], &dlat, &dlon);
    assert_near(lat, dlat, 1e-6);
    assert_near(lon, dlon, 1e-6);
    assert_near(alt, 25.0, 1e-9);
    assert_true(yaw >= 0 && yaw < 360);
    objects++;
  }
  assert_true(have_ref_lon && have_ref_lat);
  assert_int_equal(frames, n);
  assert_int_equal(objects, n);
  assert_near(last_t, 12.0, 1e-9);   /* the video's time base: frame k at k / fps */
  free(acmi);
  free(csv);
  ts_trajectory_free(&tr);
}

/* a title card before the window: its frames hold the window's first instant, as the video does */
static void held_frames_hold_the_first_instant(void **st)
{
  (void)st;
  ts_model m;
  tt_a319(&m, 60000, 25);
  tt_throttle(&m, 0.15);
  m.duration = 6;
  m.sample_rate = 10;
  m.initial.vx = 10; /* moving: 1 m a frame */
  ts_trajectory tr = { 0 };
  assert_int_equal(ts_trajectory_simulate(&m, &tr), 0);
  const tso_acmi_place place = { 52.3, 4.7, 0.0, 0.0 };
  char *acmi = NULL;
  size_t len = 0;
  FILE *f = open_memstream(&acmi, &len);
  /* the window starts at 3 s; 5 held frames come before it on the video's clock */
  assert_true(tso_acmi_write(f, &place, "hold", "A319", &tr, 3.0 - 0.5, 0.1, 0.1, 11, 5) >= 0);
  fclose(f);
  char pos[16][64];
  int k = 0;
  char *save = NULL;
  for (char *line = strtok_r(acmi, "\n", &save); line && k < 16; line = strtok_r(NULL, "\n", &save))
    if (strncmp(line, "101,T=", 6) == 0) {
      snprintf(pos[k], sizeof pos[k], "%.*s", (int)strcspn(line + 6, ","), line + 6);
      k++;
    }
  assert_int_equal(k, 11);
  for (int i = 0; i < 5; i++)
    assert_string_equal(pos[i], pos[5]); /* held at t = 3 s */
  assert_string_not_equal(pos[6], pos[5]); /* then moving again */
  free(acmi);
  ts_trajectory_free(&tr);
}

/* after lift-off Tacview gets the climb: the height above the runway and the pitch attitude */
static void height_and_pitch_in_the_air(void **st)
{
  (void)st;
  ts_trajectory tr = { 0 };
  ts_sample a = { 0 }, b = { 0 };
  b.s.t = 1.0;
  b.height = 10.0;
  b.pitch = 5.0 * TT_DEG;
  assert_int_equal(ts_trajectory_push(&tr, &a), 0);
  assert_int_equal(ts_trajectory_push(&tr, &b), 0);
  const tso_acmi_place place = { 52.3, 4.7, 0.0, 25.0 };
  char *acmi = NULL;
  size_t len = 0;
  FILE *f = open_memstream(&acmi, &len);
  assert_true(tso_acmi_write(f, &place, "air", "A319", &tr, 0.0, 1.0, 1.0, 2, 0) >= 0);
  fclose(f);
  /* roll 0, pitch 5 deg, yaw 0; 25 m of ground elevation plus 10 m */
  assert_non_null(strstr(acmi, "|25.00|0|0.000|0.000,Name="));
  assert_non_null(strstr(acmi, "|35.00|0|5.000|0.000\n"));
  free(acmi);
  ts_trajectory_free(&tr);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(projection),
    cmocka_unit_test(file_follows_the_format_and_round_trips),
    cmocka_unit_test(held_frames_hold_the_first_instant),
    cmocka_unit_test(height_and_pitch_in_the_air),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
