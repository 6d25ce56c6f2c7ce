#include "tt.h"

#include "ts_stats.h"

static void tracks_peaks_and_stop(void **st)
{
  (void)st;
  ts_stats s;
  ts_stats_init(&s);
  ts_sample a = { 0 }, b = { 0 }, c = { 0 };
  a.s.r = 0.1; a.s.vy = -0.3; a.s.psi = 0.2; a.alpha[1] = -0.05;
  b.s.t = 1; b.s.r = -0.2; b.s.vy = 0.1; b.s.psi = -0.5; b.alpha[0] = 0.04;
  c.s.t = 2; c.at_rest = 1;
  ts_stats_add(&s, &a);
  ts_stats_add(&s, &b);
  assert_true(s.t_stop < 0);
  ts_stats_add(&s, &c);
  assert_int_equal(s.samples, 3);
  assert_near(s.peak[TS_F_r], 0.2, 0.0);
  assert_near(s.peak[TS_F_vy], 0.3, 0.0);
  assert_near(s.peak[TS_F_psi], 0.5, 0.0);
  assert_near(s.peak[TS_F_alpha_n], 0.04, 0.0);
  assert_near(s.peak[TS_F_alpha_l], 0.05, 0.0);
  assert_near(s.peak[TS_F_vx], 0.0, 0.0);   /* no summary key: no peak kept */
  assert_near(s.t_stop, 2.0, 0.0);
  assert_near(s.last.s.t, 2.0, 0.0);
}

int main(void)
{
  const struct CMUnitTest tests[] = { cmocka_unit_test(tracks_peaks_and_stop) };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
