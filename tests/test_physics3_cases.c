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
  /* with the A320's 25 deg of rudder instead of 30: higher, as the static balance's x1.095 says */
  const double vmcg30 = hi;
  sc.model.ctl.rudder.v[sc.model.ctl.rudder.n - 1] = 25 * TT_DEG;
  lo = 90, hi = 140;
  for (int i = 0; i < 20; i++) {
    const double mid = 0.5 * (lo + hi);
    ef_probe p = engine_failure_at(&sc.model, mid);
    if (p.recovered && p.dev_min >= -9.144)
      hi = mid;
    else
      lo = mid;
  }
  printf("  VMCG with 25 deg of rudder: %.1f kt (x%.3f)\n", hi, hi / vmcg30);
  assert_true(hi > vmcg30 * 1.05 && hi < vmcg30 * 1.15);
}

/* --- take-off with rotation: Table II honestly (physics-notes-2 7.4, 9, 10.11) --- */
typedef struct to_probe {
  double v15, v30, h30, t_rot, t_lof, v_lof, x_lof, theta_lof;
  int air_gear_nonzero;
} to_probe;

static void to_visit(const ts_sample *s, void *user)
{
  to_probe *p = user;
  if (fabs(s->s.t - 15.0) < 1e-9) p->v15 = s->s.vx;
  if (fabs(s->s.t - 30.0) < 1e-9) { p->v30 = s->s.vx; p->h30 = s->height; }
  if (p->t_rot < 0 && s->pitch > 0) p->t_rot = s->s.t;
  if (p->t_lof < 0 && s->airborne) {
    p->t_lof = s->s.t;
    p->v_lof = s->s.vx;
    p->x_lof = s->s.x;
    p->theta_lof = s->pitch;
  }
  if (s->airborne && s->height > 0.0)
    for (int g = 0; g < TS_GEAR_COUNT; g++)
      p->air_gear_nonzero |= s->fz[g] != 0.0 || s->fy[g] != 0.0 || s->fx[g] != 0.0;
}

static to_probe takeoff(const ts_model *m)
{
  to_probe p = { 0, 0, 0, -1, -1, 0, 0, 0, 0 };
  run(m, to_visit, &p);
  return p;
}

static void takeoff_with_rotation(void **st)
{
  (void)st;
  load("takeoff_rotation");
  assert_near(sc.model.cd, 0.073, 1e-12);                /* the build-up, not the calibrated 0.120 */
  const double tas_per_cas = 1.0114;                    /* at 25 m, ISA+5.9 K (notes-2 7.4) */
  to_probe p = takeoff(&sc.model);
  const double cas30 = p.v30 / tas_per_cas;
  printf("  rotation at %.2f s, lift-off at %.2f s at %.2f m/s TAS, pitch %.2f deg, %.0f m from the start;"
         " at 30 s %.1f m up\n", p.t_rot, p.t_lof, p.v_lof, p.theta_lof / TT_DEG, p.x_lof, p.h30);
  printf("  Table II: V(15) = %.3f m/s (%+.2f %%, fitted); V(30) = %.2f m/s TAS, %.2f m/s CAS: %+.2f %% against"
         " 80.6 CAS (the paper's model +6.2 %%)\n", p.v15, 100 * (p.v15 / 58.7 - 1), p.v30, cas30,
         100 * (cas30 / 80.6 - 1));
  /* the one fitted point */
  assert_rel(p.v15, 58.7, 1e-3);
  /* the prediction: within 1 % of the flight data; the notes' regression V(30) = 80.31 m/s CAS
   * (81.23 TAS) within 0.1 % (notes-2 10.11); rotation 23.6 s, lift-off 26.0 s at 78.0 m/s, 7.1 deg */
  assert_rel(cas30, 80.6, 0.01);
  assert_rel(p.v30, 81.23, 1e-3);
  assert_near(p.t_rot, 23.6, 0.05);
  assert_near(p.t_lof, 26.0, 0.1);
  assert_rel(p.v_lof, 78.0, 2e-3);
  assert_near(p.theta_lof / TT_DEG, 7.1, 0.15);
  assert_true(p.h30 > 12.0 && p.h30 < 24.0);            /* notes: h 12-24 m by 30 s */
  assert_int_equal(p.air_gear_nonzero, 0);              /* no gear forces in the air */
  /* without rotation: V(30) = 84.32 m/s TAS (notes-2 10.11) */
  sc.model.ctl.rotate_speed = 0.0;
  to_probe q = takeoff(&sc.model);
  printf("  without rotation: V(30) = %.2f m/s TAS\n", q.v30);
  assert_rel(q.v30, 84.32, 1e-3);
  assert_true(q.t_lof < 0);
}

static void takeoff_from_rest_against_wrap(void **st)
{
  (void)st;
  load("takeoff_rotation");
  sc.model.initial.vx = 0.0;
  sc.model.duration = 60.0;
  to_probe p = takeoff(&sc.model);
  const double acc = p.v_lof / p.t_lof;
  printf("  from rest: lift-off at %.1f s, %.0f m, %.1f m/s; mean acceleration %.2f m/s^2\n", p.t_lof, p.x_lof,
         p.v_lof, acc);
  /* OpenAP WRAP A319 (notes-2 9): V_LOF 72.5-92.9 m/s, distance 1.06-2.41 km, acceleration 1.38-2.29;
   * the notes' own model between VR 140 and 145 kt: 1489-1593 m, 76.9-79.1 m/s, 2.13-2.15 m/s^2 */
  assert_true(p.v_lof > 72.5 && p.v_lof < 92.9);
  assert_true(p.x_lof > 1060 && p.x_lof < 2410);
  assert_true(acc > 1.38 && acc < 2.29);
  assert_true(p.x_lof > 1489 && p.x_lof < 1593);
  assert_true(p.v_lof > 76.9 && p.v_lof < 79.1);
  assert_true(acc > 2.12 && acc < 2.16);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(tiller_authority_against_speed),
    cmocka_unit_test(crosswind_takeoff),
    cmocka_unit_test(engine_failure_with_and_without_rudder),
    cmocka_unit_test(vmcg_rudder_only),
    cmocka_unit_test(takeoff_with_rotation),
    cmocka_unit_test(takeoff_from_rest_against_wrap),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
