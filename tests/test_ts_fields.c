/* The field table: every quantity of a sample once; names, units and offsets that the CSV, the
 * charts and the summary rely on. */
#include "tt.h"

#include <string.h>

#include "ts_fields.h"

/* The CSV layout published in the README and docs/model.md: the first 24 columns never move. */
static void csv_columns_are_the_published_ones(void **st)
{
  (void)st;
  static const char *const published[] = { "t_s", "x_m", "y_m", "psi_deg", "vx_mps", "vy_mps", "r_degps",
                                           "delta_deg", "alpha_n_deg", "alpha_l_deg", "alpha_r_deg", "fx_n_N",
                                           "fx_l_N", "fx_r_N", "fy_n_N", "fy_l_N", "fy_r_N", "fz_n_N", "fz_l_N",
                                           "fz_r_N", "drag_N", "lift_N", "thrust_l_N", "thrust_r_N" };
  int col = 0;
  char name[64];
  for (int f = 0; f < TS_FIELD_COUNT; f++)
    if (ts_fields[f].csv) {
      if (col < 24)
        assert_string_equal(ts_field_csv_name(f, name, sizeof name), published[col]);
      col++;
    }
  assert_true(col >= 24);
  /* no two columns share a name */
  for (int a = 0; a < TS_FIELD_COUNT; a++)
    for (int b = a + 1; b < TS_FIELD_COUNT; b++)
      if (ts_fields[a].csv && ts_fields[b].csv) {
        char na[64], nb[64];
        assert_true(strcmp(ts_field_csv_name(a, na, sizeof na), ts_field_csv_name(b, nb, sizeof nb)) != 0);
      }
}

/* Each row reads its own member: set one member, only its row sees it. */
static void offsets_reach_their_members(void **st)
{
  (void)st;
  ts_sample s;
  memset(&s, 0, sizeof s);
  s.s.psi = 1.5;
  s.alpha[TS_GEAR_LEFT] = 2.5;
  s.gear_v[TS_GEAR_RIGHT] = 3.5;
  s.throttle_right = 0.25;
  for (int f = 0; f < TS_FIELD_COUNT; f++) {
    const double want = f == TS_F_psi ? 1.5 : f == TS_F_alpha_l ? 2.5 : f == TS_F_gear_v_r ? 3.5
                        : f == TS_F_throttle_right ? 0.25 : 0.0;
    assert_true(TS_FIELD_VALUE(&s, f) == want);
  }
  assert_int_equal(ts_fields[TS_F_alpha_l].gear, TS_GEAR_LEFT);
  assert_int_equal(ts_fields[TS_F_delta].gear, -1);
}

static void channels_and_units(void **st)
{
  (void)st;
  assert_int_equal(ts_field_by_chart("alpha_l"), TS_F_alpha_l);
  assert_int_equal(ts_field_by_chart("vx"), TS_F_vx);
  assert_int_equal(ts_field_by_chart("speed"), -1);
  assert_int_equal(ts_field_by_chart("fz_n"), -1); /* a CSV column, not a channel */
  char list[256];
  /* the paper's channels first, then the brakes' and the friction's */
  assert_true(strncmp(ts_field_chart_list(list, sizeof list), "psi, vx, vy, r, delta, alpha_n, alpha_l, alpha_r, ", 50) == 0);
  assert_non_null(strstr(list, "brake_l, brake_r"));      /* MAIN fields: the two main gears only */
  assert_null(strstr(list, "brake_n"));
  assert_true(ts_fields[TS_F_psi].scale == 180.0 / TS_PI);
  assert_string_equal(ts_fields[TS_F_r].unit, "deg/s");
  assert_true(ts_fields[TS_F_vx].speed && !ts_fields[TS_F_r].speed);
  /* the summary's peaks: yaw rate, lateral speed, heading and the slip of each gear */
  assert_string_equal(ts_fields[TS_F_r].peak, "abs_yaw_rate_degps");
  assert_string_equal(ts_fields[TS_F_alpha_r].peak, "abs_slip_deg");
  assert_null(ts_fields[TS_F_x].peak);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(csv_columns_are_the_published_ones),
    cmocka_unit_test(offsets_reach_their_members),
    cmocka_unit_test(channels_and_units),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
