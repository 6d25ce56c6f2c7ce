/* Runway condition: codes, friction against the published fits and tables (physics-notes-2 1.3,
 * 2.1-2.4, 10.5, 10.6), and stop distances ordered by condition in simulation (10.3). */
#include "tt.h"

#include <math.h>

#include <gsl/gsl_errno.h>

#include "ts_runway.h"
#include "ts_sim.h"
#include "ts_stats.h"

#define KT TS_KT
#define PSI TS_PSI
#define ISA 288.15

static void condition_codes(void **st)
{
  (void)st;
  const int code[TS_RWY_COUNT] = { 6, 5, 5, 2, 2, 3, 3, 1, 0 };
  for (int c = 0; c < TS_RWY_COUNT; c++)
    assert_int_equal(ts_runway_rwycc((ts_runway_condition)c, ISA), code[c]);
  /* compacted snow is code 4 at or below -15 C */
  assert_int_equal(ts_runway_rwycc(TS_RWY_COMPACTED_SNOW, 273.15 - 15.0), 4);
  assert_int_equal(ts_runway_rwycc(TS_RWY_COMPACTED_SNOW, 273.15 - 14.0), 3);
  assert_string_equal(ts_runway_names[TS_RWY_STANDING_WATER], "standing_water");
  assert_null(ts_runway_names[TS_RWY_COUNT]);
}

static void dry_friction_esdu(void **st)
{
  (void)st;
  /* physics-notes-2 1.3 at 200 psi: mu_B,max 0.711 / 0.680 / 0.648 / 0.617 at 0 / 40 / 80 / 120 kt,
   * with anti-skid 0.639 / 0.609 / 0.579 / 0.550; 175 psi is 0.025 higher */
  const double kt[4] = { 0, 40, 80, 120 };
  const double peak[4] = { 0.711, 0.680, 0.648, 0.617 }, eff[4] = { 0.639, 0.609, 0.579, 0.550 };
  for (int i = 0; i < 4; i++) {
    ts_surface s = ts_runway_surface(TS_RWY_DRY, 0, ISA, kt[i] * KT, 200 * PSI);
    assert_near(s.mu_peak, peak[i], 6e-4);
    assert_near(s.mu_brake, eff[i], 6e-4);
    assert_near(s.lateral, 1.0, 1e-12);
    assert_near(s.floor, 0.6, 0);
    assert_near(ts_runway_mu_dry(kt[i] * KT, 175 * PSI) - s.mu_peak, 0.025, 5e-4);
  }
  /* slide ratio 48.1 / (50.2 + V): 0.80 at 10 kt, 0.53 at 40, 0.32 at 100, 0.25 at 140 */
  assert_near(ts_runway_surface(TS_RWY_DRY, 0, ISA, 10 * KT, 200 * PSI).slide, 0.80, 2e-3);
  assert_near(ts_runway_surface(TS_RWY_DRY, 0, ISA, 40 * KT, 200 * PSI).slide, 0.533, 1e-3);
  assert_near(ts_runway_surface(TS_RWY_DRY, 0, ISA, 100 * KT, 200 * PSI).slide, 0.320, 1e-3);
  assert_near(ts_runway_surface(TS_RWY_DRY, 0, ISA, 140 * KT, 200 * PSI).slide, 0.25, 3e-3);   /* the notes round 0.253 */
}

static void wet_curve_25_109(void **st)
{
  (void)st;
  /* physics-notes-2 2.2 table, 200 psi, and x 0.8 for fully modulating anti-skid */
  const double kt[9] = { 0, 20, 40, 60, 80, 100, 120, 140, 160 };
  const double mu[9] = { 0.692, 0.570, 0.467, 0.381, 0.310, 0.253, 0.208, 0.174, 0.149 };
  const double eff[9] = { 0.554, 0.456, 0.374, 0.305, 0.248, 0.202, 0.166, 0.139, 0.119 };
  for (int i = 0; i < 9; i++) {
    assert_near(ts_runway_mu_wet(kt[i] * KT, 200 * PSI), mu[i], 6e-4);
    ts_surface s = ts_runway_surface(TS_RWY_WET, 0, ISA, kt[i] * KT, 200 * PSI);
    assert_near(s.mu_peak, mu[i], 6e-4);
    assert_near(s.mu_brake, eff[i], 6e-4);
    assert_near(s.lateral, mu[i] / ts_runway_mu_dry(kt[i] * KT, 200 * PSI), 1e-3);
  }
  /* 10.5: 0.2529 at 100 kt (x 0.8 = 0.2023), 0.692 at 0; 150 psi the mean of the 100 and 200 lines;
   * the 175 psi row (0.720 / 0.483 / 0.258 at 0 / 40 / 100 kt) */
  assert_near(ts_runway_mu_wet(100 * KT, 200 * PSI), 0.2529, 1e-4);
  assert_near(0.8 * ts_runway_mu_wet(100 * KT, 200 * PSI), 0.2023, 1e-4);
  assert_near(ts_runway_mu_wet(0, 200 * PSI), 0.692, 1e-12);
  for (double v = 0; v <= 160; v += 20)
    assert_near(ts_runway_mu_wet(v * KT, 150 * PSI),
                0.5 * (ts_runway_mu_wet(v * KT, 100 * PSI) + ts_runway_mu_wet(v * KT, 200 * PSI)), 1e-12);
  assert_near(ts_runway_mu_wet(0, 175 * PSI), 0.720, 6e-4);
  assert_near(ts_runway_mu_wet(40 * KT, 175 * PSI), 0.483, 6e-4);
  assert_near(ts_runway_mu_wet(100 * KT, 175 * PSI), 0.258, 6e-4);
  /* monotonic down to about 0.12 at 200 kt */
  for (double v = 0; v < 200; v += 5)
    assert_true(ts_runway_mu_wet((v + 5) * KT, 200 * PSI) < ts_runway_mu_wet(v * KT, 200 * PSI));
  assert_near(ts_runway_mu_wet(200 * KT, 200 * PSI), 0.12, 0.01);
}

static void grooved_and_contaminated(void **st)
{
  (void)st;
  /* 25.109(d)(1): 70 % of dry: 0.43 / 0.41 / 0.39 at 40 / 80 / 120 kt */
  const double kt[3] = { 40, 80, 120 }, eff[3] = { 0.43, 0.41, 0.39 };
  for (int i = 0; i < 3; i++)
    assert_near(ts_runway_surface(TS_RWY_WET_GROOVED, 0, ISA, kt[i] * KT, 200 * PSI).mu_brake, eff[i], 6e-3);
  /* AC 25-32 airplane braking coefficients (physics-notes-2 2.1), constant with speed */
  const struct { ts_runway_condition c; double oat, mu; } k[] = {
    { TS_RWY_STANDING_WATER, ISA, 0.13 }, { TS_RWY_SLUSH, ISA, 0.13 }, { TS_RWY_COMPACTED_SNOW, 253.15, 0.20 },
    { TS_RWY_COMPACTED_SNOW, ISA, 0.16 }, { TS_RWY_DRY_SNOW, ISA, 0.16 }, { TS_RWY_ICE, ISA, 0.08 },
    { TS_RWY_WET_ICE, ISA, 0.04 },
  };
  for (size_t i = 0; i < sizeof k / sizeof k[0]; i++)
    for (double v = 0; v <= 100; v += 25) {
      ts_surface s = ts_runway_surface(k[i].c, 0, k[i].oat, v * KT, 200 * PSI);
      assert_near(s.mu_brake, k[i].mu, 1e-12);
      assert_near(s.mu_brake / s.mu_peak, 0.8, 1e-12);
      assert_true(s.planing == 0.0);
    }
  /* ordering at every speed up to 100 kt: dry > wet > snow > ice > wet ice */
  for (double v = 0; v <= 100; v += 5) {
    const double d = ts_runway_surface(TS_RWY_DRY, 0, ISA, v * KT, 200 * PSI).mu_brake;
    const double w = ts_runway_surface(TS_RWY_WET, 0, ISA, v * KT, 200 * PSI).mu_brake;
    const double s = ts_runway_surface(TS_RWY_COMPACTED_SNOW, 0, ISA, v * KT, 200 * PSI).mu_brake;
    const double i = ts_runway_surface(TS_RWY_ICE, 0, ISA, v * KT, 200 * PSI).mu_brake;
    const double wi = ts_runway_surface(TS_RWY_WET_ICE, 0, ISA, v * KT, 200 * PSI).mu_brake;
    assert_true(d > w && w > s && s > i && i > wi);
  }
}

static void hydroplaning(void **st)
{
  (void)st;
  /* 10.6 / 2.3: 9 sqrt(p) spin-down, 7.7 sqrt(p) spin-up */
  assert_near(ts_runway_planing_speed(200 * PSI, 0) / KT, 127.3, 0.05);
  assert_near(ts_runway_planing_speed(200 * PSI, 1) / KT, 108.9, 0.05);
  assert_near(ts_runway_planing_speed(175 * PSI, 0) / KT, 119, 0.5);
  assert_near(ts_runway_planing_speed(210 * PSI, 1) / KT, 112, 0.5);
  const double vp = ts_runway_planing_speed(200 * PSI, 0);
  for (int c = TS_RWY_STANDING_WATER; c <= TS_RWY_SLUSH; c++) {
    const ts_runway_condition rc = (ts_runway_condition)c;
    ts_surface below = ts_runway_surface(rc, 0, ISA, vp - 5.01 * KT, 200 * PSI);
    ts_surface mid = ts_runway_surface(rc, 0, ISA, vp, 200 * PSI);
    ts_surface above = ts_runway_surface(rc, 0, ISA, vp + 5.01 * KT, 200 * PSI);
    assert_true(below.planing == 0.0 && above.planing == 1.0);
    assert_near(mid.planing, 0.5, 1e-9);
    assert_near(below.mu_brake, 0.13, 1e-12);
    assert_near(mid.mu_brake, 0.09, 1e-9);           /* the linear blend over +-5 kt */
    assert_near(above.mu_brake, 0.05, 1e-12);
    assert_near(above.lateral, 0.10, 1e-12);         /* lateral Fmax x 0.1 */
    /* continuous: 1 kt steps change mu_brake by at most 0.08 / 10 */
    for (double kt = 100; kt < 140; kt += 1)
      assert_true(fabs(ts_runway_surface(rc, 0, ISA, (kt + 1) * KT, 200 * PSI).mu_brake
                       - ts_runway_surface(rc, 0, ISA, kt * KT, 200 * PSI).mu_brake) <= 0.008 + 1e-12);
  }
  /* a wet runway does not hydroplane in this model (no standing water) */
  assert_true(ts_runway_surface(TS_RWY_WET, 0, ISA, 150 * KT, 200 * PSI).planing == 0.0);
}

static void contaminant_drag_table(void **st)
{
  (void)st;
  /* physics-notes-2 2.4: six tyres (4 main 0.43 m, 2 nose 0.224 m), water 6.3 mm: 2.2 / 8.7 / 13.6 kN
   * at 40 / 80 / 100 kt; slush 12.7 mm: 3.7 / 14.9 / 23.2 kN (no impingement in the table) */
  const double kt[3] = { 40, 80, 100 };
  const double water[3] = { 2.2e3, 8.7e3, 13.6e3 }, slush[3] = { 3.7e3, 14.9e3, 23.2e3 };
  for (int i = 0; i < 3; i++) {
    const double v = kt[i] * KT;
    double w = 4 * ts_runway_displacement_drag(TS_RWY_STANDING_WATER, 6.3e-3, v, 200 * PSI, 0.43)
             + 2 * ts_runway_displacement_drag(TS_RWY_STANDING_WATER, 6.3e-3, v, 180 * PSI, 0.224);
    double s = 4 * ts_runway_displacement_drag(TS_RWY_SLUSH, 12.7e-3, v, 200 * PSI, 0.43)
             + 2 * ts_runway_displacement_drag(TS_RWY_SLUSH, 12.7e-3, v, 180 * PSI, 0.224);
    assert_near(w, water[i], 50);
    assert_near(s, slush[i], 50);
  }
  /* above V_P times (V_P / V)^2: constant, continuous at V_P */
  const double vp = ts_runway_planing_speed(200 * PSI, 0);
  const double at = ts_runway_displacement_drag(TS_RWY_STANDING_WATER, 6.3e-3, vp, 200 * PSI, 0.43);
  assert_near(ts_runway_displacement_drag(TS_RWY_STANDING_WATER, 6.3e-3, 1.3 * vp, 200 * PSI, 0.43), at, 1e-9 * at);
  assert_near(ts_runway_displacement_drag(TS_RWY_STANDING_WATER, 6.3e-3, vp * (1 - 1e-9), 200 * PSI, 0.43), at, 1e-6 * at);
  /* none where there is no contaminant to displace */
  assert_near(ts_runway_displacement_drag(TS_RWY_WET, 6.3e-3, 50, 200 * PSI, 0.43), 0, 0);
  assert_near(ts_runway_displacement_drag(TS_RWY_ICE, 6.3e-3, 50, 200 * PSI, 0.43), 0, 0);
  /* the model's total adds spray impingement: 0.75 x the nose gear's displacement drag */
  ts_model m;
  tt_a319(&m, 62200, 21);
  m.env.runway = TS_RWY_SLUSH;
  m.env.contaminant_depth = 12.7e-3;
  const double v = 80 * KT;
  const double nose = 2 * ts_runway_displacement_drag(TS_RWY_SLUSH, 12.7e-3, v, m.ac.nose_pressure, 0.224);
  const double mains = 4 * ts_runway_displacement_drag(TS_RWY_SLUSH, 12.7e-3, v, m.ac.main_pressure, 0.43);
  assert_rel(ts_runway_contaminant_drag(&m, v), mains + 1.75 * nose, 1e-12);
  assert_near(ts_runway_default_depth(TS_RWY_STANDING_WATER), 6.3e-3, 1e-15);
}

static void friction_override(void **st)
{
  (void)st;
  for (double kt = 0; kt <= 150; kt += 30) {
    ts_surface w = ts_runway_surface(TS_RWY_WET, 0.5, ISA, kt * KT, 200 * PSI);
    assert_near(w.mu_peak, 0.5, 0);
    assert_near(w.mu_brake, 0.4, 1e-12);              /* wet keeps its 0.8 efficiency */
    assert_near(w.lateral, 0.5 / ts_runway_mu_dry(kt * KT, 200 * PSI), 1e-12);
    /* dry keeps the ESDU efficiency (0.94 mu - 0.03) / mu of its own peak at that speed */
    const double dry = ts_runway_mu_dry(kt * KT, 200 * PSI);
    ts_surface d = ts_runway_surface(TS_RWY_DRY, 0.5, ISA, kt * KT, 200 * PSI);
    assert_near(d.mu_brake, 0.5 * (0.94 * dry - 0.03) / dry, 1e-12);
    ts_surface s = ts_runway_surface(TS_RWY_STANDING_WATER, 0.3, ISA, kt * KT, 200 * PSI);
    assert_near(s.mu_peak, 0.3, 0);
    assert_true(s.planing == 0.0);                    /* the given friction holds at any speed */
  }
}

/* Full braking from 60 m/s, clean, no reverse, thrust 0: distance to rest, and the check that the
 * deceleration never exceeds what the surface allows (10.3). */
static double stop_distance(ts_runway_condition c)
{
  ts_model m;
  tt_a319(&m, 62200, 21);
  m.env.runway = c;
  m.initial.vx = 60;
  m.duration = 200;
  m.sample_rate = 10;
  ts_schedule_constant(&m.ctl.brake_left, 1.0);
  ts_schedule_constant(&m.ctl.brake_right, 1.0);
  ts_sim sim;
  assert_int_equal(ts_sim_init(&sim, &m), 0);
  ts_sample s;
  double x = -1;
  while (ts_sim_next(&sim, &s) == TS_SIM_SAMPLE) {
    if (s.at_rest && x < 0)
      x = s.s.x;
    if (c == TS_RWY_ICE && !s.at_rest) {
      /* braking <= 0.08 Fz_M (anti-skid on, or a locked wheel's 0.8 x 0.10), rolling on the nose */
      const double bound = 0.08 * (s.fz[1] + s.fz[2]) + 0.02 * s.fz[0] + s.drag;
      assert_true(m.mass * s.decel <= bound * (1 + 1e-9));
    }
  }
  ts_sim_free(&sim);
  assert_true(x > 0);
  return x;
}

static void stop_distances_ordered(void **st)
{
  (void)st;
  const double dry = stop_distance(TS_RWY_DRY), wet = stop_distance(TS_RWY_WET);
  const double snow = stop_distance(TS_RWY_COMPACTED_SNOW), ice = stop_distance(TS_RWY_ICE);
  print_message("  stop from 60 m/s, full brakes: dry %.0f m, wet %.0f m, compacted snow %.0f m, ice %.0f m\n", dry, wet,
                snow, ice);
  assert_true(dry < wet && wet < snow && snow < ice);
  /* ice: at most the 0.08 g deceleration plus drag, so at least 60^2 / (2 (0.08 + 0.02) g) */
  assert_true(ice > 3600 / (2 * 0.10 * TS_G0));
}

static void braking_while_hydroplaning(void **st)
{
  (void)st;
  /* standing water from 70 m/s (136 kt): above V_P = 127 kt the mains brake at 0.05 at most */
  static ts_model m;
  tt_a319(&m, 62200, 21);
  m.env.runway = TS_RWY_STANDING_WATER;
  m.env.contaminant_depth = 6.3e-3;
  m.initial.vx = 70;
  m.duration = 10;
  ts_schedule_constant(&m.ctl.brake_left, 1.0);
  ts_schedule_constant(&m.ctl.brake_right, 1.0);
  ts_sim sim;
  assert_int_equal(ts_sim_init(&sim, &m), 0);
  ts_stats stats;
  ts_stats_init(&stats);
  ts_sample s;
  int planing = 0;
  while (ts_sim_next(&sim, &s) == TS_SIM_SAMPLE) {
    ts_stats_add(&stats, &s);
    if (s.planing[TS_GEAR_LEFT] == 1.0) {
      planing++;
      const double bound = 0.05 * (s.fz[1] + s.fz[2]) + 0.02 * s.fz[0] + s.drag + s.drag_runway;
      assert_true(m.mass * s.decel <= bound * (1 + 1e-9));
      assert_near(s.mu_x[TS_GEAR_LEFT], 0.05 / 0.8, 1e-12);
    }
  }
  ts_sim_free(&sim);
  assert_true(planing > 10);
  int events = 0;
  for (int i = 0; i < stats.nevents; i++)
    if (stats.events[i].kind == TS_EVENT_HYDROPLANING) {
      assert_near(stats.events[i].t, 0.0, 0);
      events++;
    }
  assert_int_equal(events, 3);   /* nose (180 psi, V_P 121 kt) and both mains */
}

int main(void)
{
  gsl_set_error_handler_off();
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(condition_codes),
    cmocka_unit_test(dry_friction_esdu),
    cmocka_unit_test(wet_curve_25_109),
    cmocka_unit_test(grooved_and_contaminated),
    cmocka_unit_test(hydroplaning),
    cmocka_unit_test(contaminant_drag_table),
    cmocka_unit_test(friction_override),
    cmocka_unit_test(stop_distances_ordered),
    cmocka_unit_test(braking_while_hydroplaning),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
