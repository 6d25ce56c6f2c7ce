/* The shipped Physics III scenarios against the closed forms and reference figures they illustrate
 * (docs/validation.md, Physics III): the tiller's authority against ground speed, the crosswind
 * take-off's weathercocking, the engine failure with and without rudder, and the rudder-only
 * minimum control speed on the ground against physics-notes-2 5.2. */
#include "tt.h"

#include <math.h>
#include <stdio.h>

#include "ts_sim.h"
#include "tsc_scenario.h"

static const double kt = 0.514444;
static tsc_scenario sc;

static void load(const char *name)
{
  char rel[128];
  snprintf(rel, sizeof rel, "scenarios/%s.ini", name);
  tsc_error err;
  if (tsc_scenario_load(tt_source(rel), NULL, &sc, &err) != 0)
    fail_msg("%s", err.msg);
}

typedef void (*visit_fn)(const ts_sample *s, void *user);

static void run(const ts_model *m, visit_fn visit, void *user)
{
  ts_sim sim;
  assert_int_equal(ts_sim_init(&sim, m), 0);
  ts_sample s;
  ts_sim_status st;
  while ((st = ts_sim_next(&sim, &s)) == TS_SIM_SAMPLE)
    visit(&s, user);
  assert_int_equal(st, TS_SIM_DONE);
  ts_sim_free(&sim);
}

/* --- tiller against speed: delta = fT(V) 15 deg, fT = 1 to 20 kt, (70 - V)/50, 0 from 70 kt --- */
typedef struct tiller_probe {
  double targets[5];
  int next;
  double prev_delta, prev_t;
  double max_rate;
} tiller_probe;

static void tiller_visit(const ts_sample *s, void *user)
{
  tiller_probe *p = user;
  const double v = hypot(s->s.vx, s->s.vy) / kt;
  if (s->s.t > 0)
    p->max_rate = fmax(p->max_rate, fabs(s->delta - p->prev_delta) / (s->s.t - p->prev_t));
  p->prev_delta = s->delta;
  p->prev_t = s->s.t;
  if (p->next < 5 && v <= p->targets[p->next]) {
    const double f = v <= 20 ? 1.0 : v >= 70 ? 0.0 : (70 - v) / 50;
    printf("  tiller 40 deg at %5.1f kt: nose wheel %6.3f deg, the law %6.3f deg\n", v, s->delta / TT_DEG, f * 15);
    /* the servo's lag (0.05 s times the command's rate, under 1 deg/s here) is within 0.1 deg */
    assert_near(s->delta / TT_DEG, f * 15.0, 0.1);
    p->next++;
  }
}

static void tiller_authority_against_speed(void **st)
{
  (void)st;
  load("tiller_vs_speed");
  assert_int_equal(sc.model.ctl.steer_law, 1);
  tiller_probe p = { { 65, 50, 40, 30, 15 }, 0, 0, 0, 0 };
  run(&sc.model, tiller_visit, &p);
  assert_int_equal(p.next, 5);
  assert_true(p.max_rate <= 12 * TT_DEG * (1 + 1e-6));
}

/* --- crosswind take-off --- */
typedef struct xw_probe { double dev_peak, psi_end, beta5, n5, y5; } xw_probe;

static void xw_visit(const ts_sample *s, void *user)
{
  xw_probe *p = user;
  p->dev_peak = fmax(p->dev_peak, fabs(s->lateral_dev));
  p->psi_end = s->s.psi;
  if (fabs(s->s.t - 5.0) < 1e-9) {
    p->beta5 = s->beta;
    p->n5 = s->aero_mz;
    p->y5 = s->aero_side;
  }
}

static void crosswind_takeoff(void **st)
{
  (void)st;
  load("crosswind_takeoff_25kt");
  xw_probe p = { 0 };
  run(&sc.model, xw_visit, &p);
  /* wind from the right: beta > 0, nose-right (into wind) moment, side force to the left */
  assert_true(p.beta5 > 0 && p.n5 > 0 && p.y5 < 0);
  printf("  crosswind 25 kt, left pedal: peak deviation %.2f m, final heading %.2f deg\n", p.dev_peak,
         p.psi_end / TT_DEG);
  assert_true(p.dev_peak < 10.0);
  /* nobody on the pedals: the aircraft weathercocks into the wind (heading right) */
  ts_schedule_constant(&sc.model.ctl.pedals, 0.0);
  ts_schedule_constant(&sc.model.ctl.rudder, 0.0);
  xw_probe q = { 0 };
  run(&sc.model, xw_visit, &q);
  printf("  no pedals: peak deviation %.1f m, final heading %.1f deg\n", q.dev_peak, q.psi_end / TT_DEG);
  assert_true(q.psi_end > 10 * TT_DEG);
  assert_true(q.dev_peak > 5 * p.dev_peak);
}

/* --- engine failure: the deviation towards the dead engine until a parallel course --- */
typedef struct ef_probe {
  double tf;
  double dev_min;       /* [m] most negative (left, the dead engine's side) deviation */
  double chi_min;       /* [rad] track angle, psi + atan2(vy, vx) */
  int recovered;        /* the track back parallel to the initial one after swinging left */
  double r_after;       /* yaw rate 1 s after the failure */
} ef_probe;

static void ef_visit(const ts_sample *s, void *user)
{
  ef_probe *p = user;
  if (fabs(s->s.t - (p->tf + 1.0)) < 1e-9)
    p->r_after = s->s.r;
  if (p->recovered)
    return;
  p->dev_min = fmin(p->dev_min, s->lateral_dev);
  const double chi = s->s.psi + atan2(s->s.vy, s->s.vx);
  p->chi_min = fmin(p->chi_min, chi);
  if (p->chi_min < 0 && chi >= 0)
    p->recovered = 1;
}

static ef_probe engine_failure_at(ts_model *m, double v_ef_kt)
{
  m->initial.vx = v_ef_kt * kt;
  ef_probe p = { m->ctl.engine_failure[0], 0, 0, 0, 0 };
  run(m, ef_visit, &p);
  return p;
}

static void engine_failure_with_and_without_rudder(void **st)
{
  (void)st;
  load("engine_failure_takeoff_no_rudder");
  ef_probe no = engine_failure_at(&sc.model, 110);
  load("engine_failure_takeoff");
  ef_probe yes = engine_failure_at(&sc.model, 110);
  printf("  left engine out at 110 kt: deviation %.2f m with full rudder, %.2f m without\n", yes.dev_min, no.dev_min);
  /* the nose yaws left, towards the dead engine (notes-2 5.1) */
  assert_true(no.r_after < 0 && yes.r_after < 0);
  assert_true(no.dev_min < yes.dev_min && yes.dev_min < 0);
  assert_true(yes.recovered && !no.recovered);
}

static void vmcg_rudder_only(void **st)
{
  (void)st;
  load("engine_failure_takeoff");
  /* CS 25.149(e): rudder only, no nose-wheel steering, aft CG, maximum thrust; at most 9.1 m (30 ft)
   * from the centreline until a parallel course. The deviation falls as the failure speed rises. */
  double prev = -1e9;
  printf("  V_EF [kt]  deviation [m]\n");
  for (double v = 90; v <= 130; v += 5) {
    ef_probe p = engine_failure_at(&sc.model, v);
    printf("  %6.0f     %7.2f%s\n", v, -p.dev_min, p.recovered ? "" : " (not recovered in 10 s)");
    assert_true(p.dev_min > prev);
    prev = p.dev_min;
  }
  double lo = 90, hi = 130;
  for (int i = 0; i < 20; i++) {
    const double mid = 0.5 * (lo + hi);
    ef_probe p = engine_failure_at(&sc.model, mid);
    if (p.recovered && p.dev_min >= -9.144)
      hi = mid;
    else
      lo = mid;
  }
  printf("  VMCG (9.14 m, full rudder 1 s after the failure): %.1f kt TAS = CAS at sea level\n", hi);
  /* notes-2 10.10: the simulated VMCG lies in 100-120 kt CAS */
  assert_true(hi > 100 && hi < 120);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(tiller_authority_against_speed),
    cmocka_unit_test(crosswind_takeoff),
    cmocka_unit_test(engine_failure_with_and_without_rudder),
    cmocka_unit_test(vmcg_rudder_only),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
