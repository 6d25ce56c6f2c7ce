/* Pavement margins, clearances, cross-track errors and the excursion summary, against closed forms. */
#include "tt.h"

#include <math.h>
#include <string.h>

#include "ts_excursion.h"
#include "ts_pavement.h"
#include "ts_pilot.h"
#include "ts_sim.h"

static ts_pavement pv;
static ts_pilot pilot;

/* The A319 on a 45 m runway along X (Y = 0 its centre line), 0 <= X <= 3000 */
static void a319_on_runway(ts_model *m)
{
  tt_a319(m, 60000, 30);
  ts_pavement_init(&pv);
  const double x[] = { 0, 3000 }, y[] = { 0, 0 };
  assert_int_equal(ts_pavement_add_strip(&pv, x, y, 2, 45.0, TS_AREA_RUNWAY, "09", 1), 0);
  assert_int_equal(ts_pavement_finish(&pv), 0);
  m->pavement = &pv;
}

/* On the centre line: margin = half-width - gear offset - half the gear's outer wheel span */
static void straight_run_margins_are_half_width_minus_offsets(void **st)
{
  (void)st;
  ts_model m;
  a319_on_runway(&m);
  ts_sample smp;
  memset(&smp, 0, sizeof smp);
  const double hw = 22.5;
  for (double off = -3; off <= 3; off += 1.5) {  /* the outer edges stay nearest their own side */
    const ts_state s = { 0, 1000, off, 0, 10, 0, 0 };
    ts_excursion_sample(&m, &s, &smp);
    /* physics-notes-2 8.1: nose tyres +/-0.5 m, main outer tyre edges +/-4.475 m */
    assert_near(smp.margin[TS_GEAR_NOSE], hw - fabs(off) - 0.5, 1e-9);
    assert_near(smp.margin[TS_GEAR_LEFT], hw + off - 4.475, 1e-9);
    assert_near(smp.margin[TS_GEAR_RIGHT], hw - off - 4.475, 1e-9);
  }
  /* psi = 90 deg on the same runway, crossing it: the edges are now the gears' fore-aft positions */
  const ts_state s = { 0, 1000, 0, TS_PI / 2, 0, 0, 0 };
  ts_excursion_sample(&m, &s, &smp);
  assert_near(smp.margin[TS_GEAR_NOSE], hw - m.lxn, 1e-9);
  assert_near(smp.margin[TS_GEAR_LEFT], hw - m.lxm, 1e-9);
  /* no obstacles: far; no pilot: NaN cross-track */
  assert_near(smp.clear_wl, TS_CLEARANCE_FAR, 0);
  assert_true(isnan(smp.xtrack_nose) && isnan(smp.xtrack_main));
  /* no pavement at all: NaN margins */
  m.pavement = NULL;
  ts_excursion_sample(&m, &s, &smp);
  assert_true(isnan(smp.margin[0]) && isnan(smp.clear_nose));
}

/* Wing tip, nose and tail clearances to a wall beside the runway (closed form from notes-2 8.1) */
static void clearances_to_a_wall(void **st)
{
  (void)st;
  ts_model m;
  a319_on_runway(&m);
  const double ox[] = { 0, 3000, 3000, 0 }, oy[] = { 40, 40, 60, 60 };
  assert_int_equal(ts_pavement_add_ring(&pv, ox, oy, 4, TS_AREA_OBSTACLE, 2), 0);
  assert_int_equal(ts_pavement_finish(&pv), 0);
  ts_sample smp;
  const ts_state s = { 0, 1000, 0, 0, 0, 0, 0 };
  ts_excursion_sample(&m, &s, &smp);
  assert_near(smp.clear_wr, 40 - 17.05, 1e-9);
  assert_near(smp.clear_wl, 40 + 17.05, 1e-9);
  assert_near(smp.clear_nose, 40, 1e-9);
  /* heading 90 deg (towards the wall), CG at Y = 10: nose tip at 10 + lxn + 5.0, tail at 10 - lxm - 17.8 */
  const ts_state t = { 0, 1000, 10, TS_PI / 2, 0, 0, 0 };
  ts_excursion_sample(&m, &t, &smp);
  assert_near(smp.clear_nose, 40 - (10 + m.lxn + 5.0), 1e-9);
  assert_near(smp.clear_tail, 40 - (10 - m.lxm - 17.8), 1e-9);
}

/* Drift off the edge at 5 deg: the summary's excursion is the first sample whose CSV margin is negative,
 * within one sample of the interpolated crossing */
static void drive_off_the_edge(void **st)
{
  (void)st;
  ts_model m;
  a319_on_runway(&m);
  m.initial = (ts_state){ 0, 100, 0, 5 * TT_DEG, 10, 0, 0 };
  m.duration = 40;
  m.sample_rate = 10;
  ts_sim sim;
  assert_int_equal(ts_sim_init(&sim, &m), 0);
  ts_excursion ex;
  ts_excursion_init(&ex, &m);
  ts_sample smp, prev = { 0 };
  double t_cross = -1, t_first = -1;
  while (ts_sim_next(&sim, &smp) == TS_SIM_SAMPLE) {
    ts_excursion_add(&ex, &smp);
    if (t_first < 0 && smp.margin[TS_GEAR_RIGHT] < 0) {
      t_first = smp.s.t;
      const double a = prev.margin[TS_GEAR_RIGHT], b = smp.margin[TS_GEAR_RIGHT];
      t_cross = prev.s.t + (smp.s.t - prev.s.t) * a / (a - b);
    }
    prev = smp;
  }
  ts_sim_free(&sim);
  assert_true(t_first > 0);
  /* the right main gear leaves first (heading right), then the nose */
  assert_true(ex.nevents >= 1);
  assert_int_equal(ex.events[0].gear, TS_GEAR_RIGHT);
  assert_near(ex.events[0].t, t_first, 1e-12);
  assert_true(ex.events[0].t - t_cross >= 0 && ex.events[0].t - t_cross <= 0.1 + 1e-12);
  assert_true(ex.min_margin[TS_GEAR_RIGHT] < 0);
  /* closed form of the crossing: the outer tyre edge y = s sin(5) + 4.475 cos(5) - lxm sin(5) reaches
   * 22.5 with s the CG's path length, s = (22.5 - 4.475 cos 5 + lxm sin 5) / sin 5 */
  const double s_cross = (22.5 - 4.475 * cos(5 * TT_DEG) + m.lxm * sin(5 * TT_DEG)) / sin(5 * TT_DEG);
  const double s_event = (ex.events[0].x - 100 + m.lxm * cos(5 * TT_DEG) + 3.795 * sin(5 * TT_DEG)) / cos(5 * TT_DEG);
  assert_true(s_event >= s_cross - 1e-6 && s_event <= s_cross + 10 * 0.1);   /* at most one sample's travel on */
}

static void cross_track_is_signed_right_of_the_path(void **st)
{
  (void)st;
  ts_model m;
  a319_on_runway(&m);
  ts_pilot_defaults(&pilot);
  pilot.n = 2;
  pilot.x[0] = 0; pilot.y[0] = 0;
  pilot.x[1] = 3000; pilot.y[1] = 0;
  assert_int_equal(ts_pilot_finish(&pilot), 0);
  m.pilot = &pilot;
  ts_sample smp;
  const ts_state s = { 0, 1000, 2.0, 0, 0, 0, 0 };
  ts_excursion_sample(&m, &s, &smp);
  assert_near(smp.xtrack_nose, 2.0, 1e-12);
  assert_near(smp.xtrack_main, 2.0, 1e-12);
  const ts_state t = { 0, 1000, 0, 10 * TT_DEG, 0, 0, 0 };
  ts_excursion_sample(&m, &t, &smp);
  assert_near(smp.xtrack_nose, m.lxn * sin(10 * TT_DEG), 1e-9);
  assert_near(smp.xtrack_main, -m.lxm * sin(10 * TT_DEG), 1e-9);
}


/* A shipped scenario run to its end through the summary's fold (the model points into the scenario
 * tt_scenario_model keeps until its next call) */
static void run_shipped(const char *rel, ts_excursion *ex)
{
  ts_model m;
  tt_scenario_model(rel, &m);
  ts_sim sim;
  assert_int_equal(ts_sim_init(&sim, &m), 0);
  ts_excursion_init(ex, &m);
  ts_sample smp;
  ts_sim_status st;
  while ((st = ts_sim_next(&sim, &smp)) == TS_SIM_SAMPLE)
    ts_excursion_add(ex, &smp);
  assert_int_equal(st, TS_SIM_DONE);
  ts_sim_free(&sim);
}

/* The procedures shipped as scenarios do what their files say: the 180 deg turn at 6 kt keeps every
 * tyre on the 45 m runway (pass criterion of notes-2 8.3), the same inputs at 19 kt leave it, the
 * nose gear first; oversteering in the 90 deg fillet turn keeps the main gear nearer the centre line */
static void shipped_procedures(void **st)
{
  (void)st;
  ts_excursion ex;
  run_shipped("scenarios/turn_180_runway45.ini", &ex);
  assert_int_equal(ex.nevents, 0);
  for (int g = 0; g < TS_GEAR_COUNT; g++)
    assert_true(ex.min_margin[g] > 2.9);   /* the outer main gear starts 3 m from the edge */
  run_shipped("scenarios/turn_180_runway45_fast.ini", &ex);
  assert_true(ex.nevents >= 2);
  assert_int_equal(ex.events[0].gear, TS_GEAR_NOSE);
  run_shipped("scenarios/taxiway_90_fillet.ini", &ex);
  const double cockpit = ex.max_cross_track_main;
  assert_int_equal(ex.nevents, 0);
  run_shipped("scenarios/taxiway_90_fillet_oversteer.ini", &ex);
  assert_int_equal(ex.nevents, 0);
  assert_true(ex.max_cross_track_main < 0.6 * cockpit);
  run_shipped("scenarios/rapid_exit_wet.ini", &ex);
  assert_int_equal(ex.nevents, 0);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(straight_run_margins_are_half_width_minus_offsets),
    cmocka_unit_test(clearances_to_a_wall),
    cmocka_unit_test(drive_off_the_edge),
    cmocka_unit_test(cross_track_is_signed_right_of_the_path),
    cmocka_unit_test(shipped_procedures),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
