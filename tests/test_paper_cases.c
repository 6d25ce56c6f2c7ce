/* The paper's cases from the shipped scenario files, against the paper's published numbers:
 * Table II flight data for the take-off run, and the lane-change claims of section III.B.
 * docs/validation.md tabulates the same figures. */
#include "tt.h"

#include <math.h>
#include <stdio.h>

#include <gsl/gsl_errno.h>

#include "ts_aero.h"
#include "ts_gear.h"
#include "ts_sim.h"
#include "ts_tyre.h"
#include "tsc_scenario.h"

typedef struct run_result {
  double v15, v30;
  double r_peak_pos, r_peak_neg;   /* [deg/s] */
  double psi_peak, psi_end;        /* [deg] */
  double vy_right_turn;            /* [m/s] CG lateral velocity at t = 8.9 s (steady +10 deg) */
  double r_right_turn, u_right_turn;
  double x_end, y_end;
} run_result;

static tsc_scenario sc;

static run_result run(const char *name)
{
  char rel[128];
  snprintf(rel, sizeof rel, "scenarios/%s.ini", name);
  tsc_error err;
  if (tsc_scenario_load(tt_source(rel), NULL, &sc, &err) != 0)
    fail_msg("%s", err.msg);
  /* the paper's model, pinned by each file: linear tyres and the paper's load split */
  assert_int_equal(sc.model.tyres, TS_TYRE_LINEAR);
  assert_int_equal(sc.model.load_transfer, 0);
  assert_int_equal(sc.model.lateral_aero, 0);
  ts_sim sim;
  assert_int_equal(ts_sim_init(&sim, &sc.model), 0);
  run_result r = { 0 };
  ts_sample s;
  const double d = 180 / TS_PI;
  while (ts_sim_next(&sim, &s) == TS_SIM_SAMPLE) {
    const double t = s.s.t;
    if (fabs(t - 15.0) < 1e-9) r.v15 = s.s.vx;
    if (fabs(t - 30.0) < 1e-9) r.v30 = s.s.vx;
    if (fabs(t - 8.9) < 1e-9) {
      r.vy_right_turn = s.s.vy;
      r.r_right_turn = s.s.r;
      r.u_right_turn = s.s.vx;
    }
    r.r_peak_pos = fmax(r.r_peak_pos, s.s.r * d);
    r.r_peak_neg = fmin(r.r_peak_neg, s.s.r * d);
    r.psi_peak = fmax(r.psi_peak, s.s.psi * d);
    r.psi_end = s.s.psi * d;
    r.x_end = s.s.x;
    r.y_end = s.s.y;
  }
  ts_sim_free(&sim);
  printf("  %-24s r+ %6.2f r- %6.2f deg/s  psi peak %5.1f end %5.2f deg  vy(8.9 s) %+.3f m/s  "
         "end (%.1f, %.1f) m\n", name, r.r_peak_pos, r.r_peak_neg, r.psi_peak, r.psi_end, r.vy_right_turn,
         r.x_end, r.y_end);
  return r;
}

static void takeoff_run_against_flight_data(void **st)
{
  (void)st;
  run_result r = run("takeoff_validation");
  const double e15 = (r.v15 - 58.7) / 58.7, e30 = (r.v30 - 80.6) / 80.6;
  printf("  Table II: V(15) = %.2f m/s (%+.2f %%), V(30) = %.2f m/s (%+.2f %%)\n", r.v15, 100 * e15, r.v30, 100 * e30);
  /* within 2 %: better than the paper's own model (-2.81 % and +6.2 %) at both points */
  assert_true(fabs(e15) < 0.02);
  assert_true(fabs(e30) < 0.02);
}

/* Steady yaw rate of the linear single-track model at the run's own speed and stiffnesses. */
static double single_track_r(const ts_model *m, double u, double delta)
{
  double fz[TS_GEAR_COUNT];
  ts_gear_loads(m, ts_aero_eval(m, u, 0.0).lift, fz);
  const double cn = m->ac.nose_tyres * ts_tyre_stiffness(&m->ac.nose_fit, fz[0] / m->ac.nose_tyres);
  const double cm = 2 * m->ac.main_tyres * ts_tyre_stiffness(&m->ac.main_fit, fz[1] / m->ac.main_tyres);
  const double a = m->lxn, b = m->lxm, l = a + b;
  const double k = m->mass / l * (b / cn - a / cm);
  return u / (l + k * u * u) * delta;
}

/* K = (m/l)(lxM/C_N - lxN/C_M) [rad s^2/m] of the linear single-track model at the static loads */
static double understeer_gradient(double mass, double cg_pct)
{
  ts_model m;
  tt_a319(&m, mass, cg_pct);
  const double cn = m.ac.nose_tyres * ts_tyre_stiffness(&m.ac.nose_fit, m.static_load[0] / m.ac.nose_tyres);
  const double cm = 2 * m.ac.main_tyres * ts_tyre_stiffness(&m.ac.main_fit, m.static_load[1] / m.ac.main_tyres);
  const double l = m.lxn + m.lxm;
  return mass / l * (m.lxm / cn - m.lxn / cm);
}

static void lane_changes(void **st)
{
  (void)st;
  const char *names[] = { "lane_change_light_fwd", "lane_change_light_rwd", "lane_change_heavy_fwd",
                          "lane_change_heavy_rwd" };
  run_result r[4];
  for (int i = 0; i < 4; i++) {
    r[i] = run(names[i]);
    /* a real lane change: heading back to the initial course, the aircraft displaced sideways */
    assert_true(fabs(r[i].psi_end) < 2.0);
    assert_true(r[i].y_end > 50.0);
    /* the paper: peak yaw rate "about 9 deg/s" during the +10 deg phase */
    assert_true(r[i].r_peak_pos > 8.0 && r[i].r_peak_pos < 12.0);
    /* the paper: heading change "around 62 deg" */
    assert_true(r[i].psi_peak > 55.0 && r[i].psi_peak < 70.0);
    /* the +10 deg turn near the linear single-track steady state at the run's own speed. Not
     * closer than 6 %: the speed rises 0.33 m/s^2, so r lags the steady value (about 3 %), and at
     * 10 deg the nose force loses cos(delta) (1.5 %); test_ts_sim holds the steady state to 1 % */
    const double expect = single_track_r(&sc.model, r[i].u_right_turn, 10 * TT_DEG);
    assert_rel(r[i].r_right_turn, expect, 0.06);
  }
  /* the paper's "lateral velocity higher for the forward CG" holds only for the signed values (both
   * negative: the tail swings out less than pure rolling); in magnitude it is reversed: the rear CG
   * has the larger |Vy|, as its main gear (closer behind the CG) needs more slip (physics-notes 7.2) */
  assert_true(fabs(r[1].vy_right_turn) > fabs(r[0].vy_right_turn) + 0.05);
  assert_true(fabs(r[3].vy_right_turn) > fabs(r[2].vy_right_turn) + 0.05);
  /* ...and the forward CG turns less: lower yaw rate than the rear CG at the same mass */
  assert_true(r[0].r_peak_pos < r[1].r_peak_pos);
  assert_true(r[2].r_peak_pos < r[3].r_peak_pos);
  /* the understeer gradient K = (m/l)(lxM/C_N - lxN/C_M), closed form at the static loads:
   * positive (understeer) at 21 % MAC, negative (oversteer) at 36 %, at both masses */
  const double masses[] = { 49920, 62400 };
  for (int i = 0; i < 2; i++) {
    const double k21 = understeer_gradient(masses[i], 21), k36 = understeer_gradient(masses[i], 36);
    printf("  understeer gradient at %.0f kg: %+.3e (21 %% MAC), %+.3e (36 %% MAC) rad s^2/m\n", masses[i], k21, k36);
    assert_true(k21 > 0.0);
    assert_true(k36 < 0.0);
  }
}

int main(void)
{
  gsl_set_error_handler_off();
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(takeoff_run_against_flight_data),
    cmocka_unit_test(lane_changes),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
