/* The timeline: frame count and times, with slow motion. */
#include "tt.h"

#include "tsp_timeline.h"

static void frames_and_times(void **st)
{
  (void)st;
  tsp_timeline t = { 0, 30, 30, 0 };
  assert_int_equal(tsp_timeline_frames(&t), 901);             /* 30 s x 30 frames/s + 1 */
  assert_true(tsp_timeline_time(&t, 900) == 30.0);
  t = (tsp_timeline){ 6, 8, 10, 1 };
  assert_int_equal(tsp_timeline_frames(&t), 21);
  assert_near(tsp_timeline_time(&t, 20), 8.0, 1e-12);
  t.speed = 0.5;                                              /* slow motion: twice the frames */
  assert_int_equal(tsp_timeline_frames(&t), 41);
  assert_near(tsp_timeline_time(&t, 1), 6.05, 1e-12);
  t = (tsp_timeline){ 2, 2, 30, 1 };                           /* one frame */
  assert_int_equal(tsp_timeline_frames(&t), 1);
  t = (tsp_timeline){ 0, 10.019, 30, 1 };                      /* the last frame at or before the end */
  assert_int_equal(tsp_timeline_frames(&t), 301);
}

int main(void)
{
  const struct CMUnitTest tests[] = { cmocka_unit_test(frames_and_times) };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
