/* The shipped Physics II scenarios against what their files say they show: the rejected take-offs,
 * the wet landing roll under autobrake MED, and the braking turn on ice (docs/validation.md,
 * section 4). */
#include "tt.h"

#include <math.h>
#include <stdio.h>

#include <gsl/gsl_errno.h>

#include "ts_runway.h"
#include "ts_sim.h"
#include "ts_stats.h"
#include "tsc_scenario.h"

static tsc_scenario sc;

typedef void (*visit_fn)(const ts_sample *s, void *user);

static ts_stats run(const char *name, visit_fn visit, void *user)
{
  char rel[128];
  snprintf(rel, sizeof rel, "scenarios/%s.ini", name);
  tsc_error err;
  if (tsc_scenario_load(tt_source(rel), NULL, &sc, &err) != 0)
    fail_msg("%s", err.msg);
  assert_int_equal(sc.model.tyres, TS_TYRE_SATURATING);
  assert_int_equal(sc.model.load_transfer, 1);
  ts_sim sim;
  assert_int_equal(ts_sim_init(&sim, &sc.model), 0);
  ts_stats st;
  ts_stats_init(&st);
  ts_sample s;
  while (ts_sim_next(&sim, &s) == TS_SIM_SAMPLE) {
    ts_stats_add(&st, &s);
    if (visit)
      visit(&s, user);
  }
  ts_sim_free(&sim);
  assert_true(!ts_stats_exceeded(&st));
  return st;
}

typedef struct rto_check {
  double v_reject, capped_use, min_use;
  int capped;
} rto_check;

static void rto_visit(const ts_sample *s, void *user)
{
  rto_check *c = user;
  if (fabs(s->s.t - 31.8) < 1e-9)
    c->v_reject = s->s.vx;
  if (s->s.t > 33 && !s->at_rest && hypot(s->s.vx, s->s.vy) > 11 && s->slip[TS_GEAR_LEFT] == 0.13) {
    c->capped++;
    c->min_use = fmin(c->min_use, s->use[TS_GEAR_LEFT]);
    c->capped_use = fmax(c->capped_use, s->use[TS_GEAR_LEFT]);
  }
}

static void rejected_takeoffs(void **st)
{
  (void)st;
  rto_check dry = { 0, 0, 1, 0 }, wet = { 0, 0, 1, 0 };
  ts_stats d = run("rto_dry", rto_visit, &dry);
  ts_stats w = run("rto_wet", rto_visit, &wet);
  print_message("  RTO at %.1f / %.1f kt: accelerate-stop %.0f m dry (stop at %.2f s), %.0f m wet (%.2f s); "
                "peak decel %.2f / %.2f m/s^2\n", dry.v_reject / TS_KT, wet.v_reject / TS_KT, d.stop_distance, d.t_stop,
                w.stop_distance, w.t_stop, d.peak_decel, w.peak_decel);
  /* reject at V1 = 130 kt, as the files say */
  assert_near(dry.v_reject / TS_KT, 130, 1.5);
  assert_near(wet.v_reject / TS_KT, 130, 1.5);
  /* both stop, the wet one further; the summary's stop is the accelerate-stop distance */
  assert_true(d.t_stop > 32 && w.t_stop > d.t_stop);
  assert_true(w.stop_distance > 1.1 * d.stop_distance);
  /* above 20 kt the anti-skid holds the mains at mu_B,eff / mu_B,max: 0.89-0.90 dry (0.94 - 0.03 /
   * mu), 0.8 wet */
  assert_true(dry.capped > 500 && wet.capped > 500);
  assert_true(dry.min_use > 0.885 && dry.capped_use < 0.905);
  assert_near(wet.min_use, 0.8, 1e-9);
  assert_near(wet.capped_use, 0.8, 1e-9);
  /* the autobrake engages when the thrust levers reach idle */
  int found = 0;
  for (int i = 0; i < d.nevents; i++)
    if (d.events[i].kind == TS_EVENT_AUTOBRAKE) {
      assert_near(d.events[i].t, 32.3, 1e-9);
      found = 1;
    }
  assert_true(found);
}

typedef struct landing_check {
  double max_decel;
  int limited_fast, target_slow;
} landing_check;

static void landing_visit(const ts_sample *s, void *user)
{
  landing_check *c = user;
  if (s->at_rest)
    return;
  c->max_decel = fmax(c->max_decel, s->decel);
  const double kt = hypot(s->s.vx, s->s.vy) / TS_KT;
  if (kt > 60 && s->s.t > 5)
    c->limited_fast += s->at_limit[TS_GEAR_LEFT] && s->decel < 2.9;
  if (kt < 25 && kt > 2)
    c->target_slow += fabs(s->decel - 3.0) < 1e-6;
}

static void wet_landing_under_med(void **st)
{
  (void)st;
  landing_check c = { 0, 0, 0 };
  ts_stats s = run("landing_roll_wet_med", landing_visit, &c);
  print_message("  wet landing, MED: stop %.0f m at %.2f s, peak decel %.3f m/s^2\n", s.stop_distance, s.t_stop,
                s.peak_decel);
  assert_true(s.t_stop > 0);
  /* never more than the MED target; friction-limited below it at high speed; the target when slow */
  assert_true(c.max_decel <= 3.0 + 1e-6);
  assert_true(c.limited_fast > 200);
  assert_true(c.target_slow > 50);
}

typedef struct ice_check {
  double r_before, r_kinematic, psi_end;
} ice_check;

static void ice_visit(const ts_sample *s, void *user)
{
  ice_check *c = user;
  if (s->s.t > 6 && s->s.t < 8) {
    c->r_before = fmax(c->r_before, s->s.r);
    c->r_kinematic = fmax(c->r_kinematic, s->s.vx * tan(s->delta) / (sc.model.lxn + sc.model.lxm));
  }
  c->psi_end = s->s.psi;
}

static void braking_turn_on_ice(void **st)
{
  (void)st;
  ice_check c = { 0, 0, 0 };
  ts_stats s = run("braking_turn_ice", ice_visit, &c);
  const ts_state *e = &s.last.s;
  print_message("  ice: yaw rate before braking %.2f deg/s (no-slip %.2f), heading at the end %.0f deg, "
                "path %.0f m, end (%.0f, %.0f) m\n", c.r_before / TT_DEG, c.r_kinematic / TT_DEG, c.psi_end / TT_DEG,
                s.distance, e->x, e->y);
  /* the nose skids: far below the rate of a turn without slip */
  assert_true(c.r_before < 0.4 * c.r_kinematic);
  /* braking takes the mains' grip: the aircraft turns through more than 90 deg ... */
  assert_true(c.psi_end > 90 * TT_DEG);
  /* ... while its path stays nearly straight */
  assert_true(fabs(e->y) < 0.25 * e->x);
}

int main(void)
{
  gsl_set_error_handler_off();
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(rejected_takeoffs),
    cmocka_unit_test(wet_landing_under_med),
    cmocka_unit_test(braking_turn_on_ice),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
