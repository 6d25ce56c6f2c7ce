/* The timeline: frame count and times, with slow motion. */
#include "tt.h"

#include "tsp_timeline.h"

static void frames_and_times(void **st)
{
  (void)st;
  tsp_timeline t = { 0, 30, 30, 0, 0 };
  assert_int_equal(tsp_timeline_frames(&t), 901);             /* 30 s x 30 frames/s + 1 */
  assert_true(tsp_timeline_time(&t, 900) == 30.0);
  t = (tsp_timeline){ 6, 8, 10, 1, 0 };
  assert_int_equal(tsp_timeline_frames(&t), 21);
  assert_near(tsp_timeline_time(&t, 20), 8.0, 1e-12);
  t.speed = 0.5;                                              /* slow motion: twice the frames */
  assert_int_equal(tsp_timeline_frames(&t), 41);
  assert_near(tsp_timeline_time(&t, 1), 6.05, 1e-12);
  t = (tsp_timeline){ 2, 2, 30, 1, 0 };                           /* one frame */
  assert_int_equal(tsp_timeline_frames(&t), 1);
  t = (tsp_timeline){ 0, 10.019, 30, 1, 0 };                      /* the last frame at or before the end */
  assert_int_equal(tsp_timeline_frames(&t), 301);
  /* 2 s of title card before a window from 6 s at 10 frames/s: 20 frames before 6 s, then 6 .. 8 */
  t = (tsp_timeline){ 6, 8, 10, 1, 2 };
  assert_int_equal(tsp_timeline_lead_frames(&t), 20);
  assert_int_equal(tsp_timeline_frames(&t), 20 + 21);
  assert_near(tsp_timeline_time(&t, 0), 4.0, 1e-12);
  assert_true(tsp_timeline_time(&t, 19) < 6.0);
  assert_near(tsp_timeline_time(&t, 20), 6.0, 1e-12);
  assert_near(tsp_timeline_time(&t, 40), 8.0, 1e-12);
}

int main(void)
{
  const struct CMUnitTest tests[] = { cmocka_unit_test(frames_and_times) };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
