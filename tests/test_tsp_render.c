/* Rendering a show through sinks: every frame once, in order, with its own pixels; a failing sink
 * stops the run with its words; an interrupt abandons every sink. */
#include "tt.h"

#include <string.h>

#include "tsp_render.h"

static tsc_scenario sc;
static ts_trajectory tr;

static int setup(void **st)
{
  (void)st;
  tsc_error e;
  if (tsc_scenario_load(tt_source("scenarios/lane_change_heavy_fwd.ini"), NULL, &sc, &e) != 0)
    return -1;
  sc.render.width = 64;
  sc.render.height = 36;
  tr = (ts_trajectory){ 0 };
  return ts_trajectory_simulate(&sc.model, &tr);
}

static int teardown(void **st)
{
  (void)st;
  ts_trajectory_free(&tr);
  return 0;
}

typedef struct seen {
  long n;
  double t[64];
  unsigned sum[64];
  long fail_at;
} seen;

static int record(void *user, const uint8_t *rgba, long index, double t)
{
  seen *s = user;
  if (index != s->n || index >= 64 || index == s->fail_at)
    return -1;
  unsigned sum = 0;
  for (int i = 0; i < 64 * 36 * 4; i++)
    sum += rgba[i];
  s->t[index] = t;
  s->sum[index] = sum;
  s->n++;
  return 0;
}

static void every_frame_in_order(void **st)
{
  (void)st;
  tsp_show show = tsp_show_one(&sc, &tr, NULL);
  show.timeline = (tsp_timeline){ 6, 8, 10, 1, 0 };   /* 21 frames */
  seen a = { .fail_at = -1 }, b = { .fail_at = -1 };
  tso_sink *sinks[2] = { tso_sink_callback(record, &a), tso_sink_callback(record, &b) };
  char err[600];
  const tsp_render_options o = { .threads = 2 };
  assert_int_equal(tsp_render(&show, &o, sinks, 2, err, sizeof err), 0);
  assert_int_equal(a.n, 21);
  assert_int_equal(b.n, 21);
  for (int k = 0; k < 21; k++) {
    assert_near(a.t[k], 6.0 + k * 0.1, 1e-12);
    assert_int_equal(a.sum[k], b.sum[k]);        /* both saw the same pixels */
  }
  assert_true(a.sum[0] != a.sum[20]);            /* and the aircraft moved */
}

static void a_failing_sink_stops_the_run(void **st)
{
  (void)st;
  tsp_show show = tsp_show_one(&sc, &tr, NULL);
  show.timeline = (tsp_timeline){ 0, 30, 10, 1, 0 };  /* 301 frames; the sink fails at 5 */
  seen a = { .fail_at = 5 };
  tso_sink *sink = tso_sink_callback(record, &a);
  char err[600];
  const tsp_render_options o = { 0 };
  assert_int_equal(tsp_render(&show, &o, &sink, 1, err, sizeof err), -1);
  assert_non_null(strstr(err, "frame 5 was refused"));
  assert_int_equal(a.n, 5);
}

static int after_three(void *user)
{
  int *calls = user;
  return ++*calls > 3;
}

static void an_interrupt_abandons_the_sinks(void **st)
{
  (void)st;
  tsp_show show = tsp_show_one(&sc, &tr, NULL);
  show.timeline = (tsp_timeline){ 0, 30, 10, 1, 0 };
  seen a = { .fail_at = -1 };
  tso_sink *sink = tso_sink_callback(record, &a);
  int calls = 0;
  char err[600];
  const tsp_render_options o = { .interrupted = after_three, .user = &calls };
  assert_int_equal(tsp_render(&show, &o, &sink, 1, err, sizeof err), -2);
  assert_non_null(strstr(err, "interrupted after 3 frames"));
  assert_int_equal(a.n, 3);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(every_frame_in_order),
    cmocka_unit_test(a_failing_sink_stops_the_run),
    cmocka_unit_test(an_interrupt_abandons_the_sinks),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
