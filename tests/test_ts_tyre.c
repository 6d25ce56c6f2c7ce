/* Tyre forces against the Rankin-fit tables of physics-notes 1.1 and physics-notes-2 1.1-1.4:
 * the saturating law with its floor, the normalised Burckhardt curve, the quasi-static brake model
 * and the friction ellipse, then the friction bound at every sample of harsh runs on every runway
 * condition (10.3) and the linear law's excess over it. */
#include "tt.h"

#include <math.h>

#include <gsl/gsl_errno.h>

#include "ts_sim.h"
#include "ts_stats.h"
#include "ts_tyre.h"

static ts_tyre_fit nose_fit(void) { return (ts_tyre_fit){ -3.53e-6, 0.883, 3.52e-9, 2.8e-5, 13.8 }; }
static ts_tyre_fit main_fit(void) { return (ts_tyre_fit){ -7.39e-7, 0.511, 1.34e-10, 1.06e-5, 6.72 }; }

static void stiffness_matches_published_table(void **st)
{
  (void)st;
  ts_tyre_fit n = nose_fit(), m = main_fit();
  /* physics-notes 1.1 per-tyre table, C [N/rad] (three significant digits) */
  assert_rel(ts_tyre_stiffness(&n, 20e3), 1.18e5, 5e-3);
  assert_rel(ts_tyre_stiffness(&n, 30e3), 1.50e5, 5e-3);
  assert_rel(ts_tyre_stiffness(&n, 50e3), 1.69e5, 5e-3);
  assert_rel(ts_tyre_stiffness(&m, 80e3), 4.92e5, 5e-3);
  assert_rel(ts_tyre_stiffness(&m, 100e3), 5.49e5, 5e-3);
  assert_rel(ts_tyre_stiffness(&m, 160e3), 6.08e5, 5e-3);
  assert_near(ts_tyre_stiffness(&m, 0.0), 0.0, 0.0);
}

static void linear_law_is_stiffness_times_slip(void **st)
{
  (void)st;
  ts_tyre_fit m = main_fit();
  const double a = 1.5 * TT_DEG;
  assert_rel(ts_tyre_lateral(&m, 2, 200e3, a), 2 * ts_tyre_stiffness(&m, 100e3) * a, 1e-12);
  assert_rel(ts_tyre_lateral(&m, 2, 200e3, -a), -2 * ts_tyre_stiffness(&m, 100e3) * a, 1e-12);
}

static void rankin_peaks_at_alpha_opt(void **st)
{
  (void)st;
  ts_tyre_fit n = nose_fit();
  const double fz = 30e3;                         /* per tyre: mu_pk 0.777 at 17.8 deg */
  const double aopt = (3.52e-9 * fz + 2.8e-5) * fz + 13.8;
  const double peak = ts_tyre_lateral_saturating(&n, 2, 2 * fz, aopt * TT_DEG, 1.0, 0.0);
  assert_rel(peak / (2 * fz), 0.777, 1e-3);
  assert_true(ts_tyre_lateral_saturating(&n, 2, 2 * fz, (aopt - 1) * TT_DEG, 1.0, 0.0) < peak);
  assert_true(ts_tyre_lateral_saturating(&n, 2, 2 * fz, (aopt + 1) * TT_DEG, 1.0, 0.0) < peak);
  /* same initial slope as the linear law */
  const double small = 1e-4 * TT_DEG;
  assert_rel(ts_tyre_lateral_saturating(&n, 2, 2 * fz, small, 1.0, 0.6),
             ts_tyre_lateral(&n, 2, 2 * fz, small), 1e-6);
}

static void unloaded_tyre_gives_no_force(void **st)
{
  (void)st;
  ts_tyre_fit n = nose_fit();
  assert_near(ts_tyre_lateral(&n, 2, 0.0, 0.1), 0.0, 0.0);
  assert_near(ts_tyre_lateral_saturating(&n, 2, -5.0, 0.1, 1.0, 0.6), 0.0, 0.0);
}

static void rolling_resistance_opposes_motion(void **st)
{
  (void)st;
  assert_near(ts_tyre_rolling(0.02, 100e3, 10.0, 0.05), -2000.0, 1e-9);
  assert_near(ts_tyre_rolling(0.02, 100e3, -10.0, 0.05), 2000.0, 1e-9);
  assert_near(ts_tyre_rolling(0.02, 100e3, 0.025, 0.05), -1000.0, 1e-9); /* faded inside eps */
  assert_near(ts_tyre_rolling(0.02, 100e3, 0.0, 0.05), 0.0, 0.0);
}

static void saturating_table_and_floor(void **st)
{
  (void)st;
  ts_tyre_fit n = nose_fit(), m = main_fit();
  /* physics-notes-2 1.1 per tyre at 62.2 t: nose 45.2 kN, main 130 kN; Fy at 2 / 5 / 10 / 20 deg */
  const double a[4] = { 2, 5, 10, 20 };
  const double fn[4] = { 5.8e3, 14.0e3, 24.4e3, 32.5e3 }, fm[4] = { 20.1e3, 42.2e3, 53.9e3, 44.1e3 };
  for (int i = 0; i < 4; i++) {
    assert_near(ts_tyre_lateral_saturating(&n, 1, 45.2e3, a[i] * TT_DEG, 1.0, 0.6), fn[i], 60);
    assert_near(ts_tyre_lateral_saturating(&m, 1, 130e3, a[i] * TT_DEG, 1.0, 0.6), fm[i], 60);
  }
  assert_near(ts_tyre_peak(&n, 45.2e3) / 45.2e3, 0.723, 1e-3);
  assert_near(ts_tyre_peak(&m, 130e3) / 130e3, 0.415, 1e-3);
  /* past alpha_opt the force never drops below 0.6 Fmax (the rational form gives 0.23 at 90 deg) */
  const double fmax = ts_tyre_peak(&m, 130e3);
  assert_near(ts_tyre_lateral_saturating(&m, 1, 130e3, 89 * TT_DEG, 1.0, 0.6), 0.6 * fmax, 1e-9);
  assert_true(ts_tyre_lateral_saturating(&m, 1, 130e3, 89 * TT_DEG, 1.0, 0.0) < 0.25 * fmax);
  assert_near(ts_tyre_lateral_saturating(&m, 2, 260e3, -60 * TT_DEG, 1.0, 0.6), -2 * 0.6 * fmax, 1e-6);
  /* the surface scales Fmax, not alpha_opt: same shape, scaled */
  assert_rel(ts_tyre_lateral_saturating(&m, 1, 130e3, 7 * TT_DEG, 0.25, 0.6),
             0.25 * ts_tyre_lateral_saturating(&m, 1, 130e3, 7 * TT_DEG, 1.0, 0.6), 1e-12);
  /* continuous everywhere: small steps in alpha make small steps in Fy */
  for (double d = -89; d < 89; d += 0.01)
    assert_true(fabs(ts_tyre_lateral_saturating(&m, 1, 130e3, (d + 0.01) * TT_DEG, 1.0, 0.6)
                     - ts_tyre_lateral_saturating(&m, 1, 130e3, d * TT_DEG, 1.0, 0.6)) < 0.002 * fmax);
}

static void burckhardt_normalised(void **st)
{
  (void)st;
  /* physics-notes-2 1.2 table: r -> c2, c3, K, initial slope / mu_peak */
  const double r[4] = { 0.30, 0.50, 0.70, 0.80 }, c3[4] = { 0.7334, 0.5402, 0.3339, 0.2258 };
  const double k[4] = { 1.1254, 1.0874, 1.0509, 1.0333 }, slope[4] = { 34.4, 37.1, 41.5, 45.2 };
  for (int i = 0; i < 4; i++) {
    ts_burckhardt b = ts_tyre_burckhardt(r[i], TS_TYRE_SLIP_PEAK);
    assert_near(b.c3, c3[i], 5e-4);   /* the table rounds c2 to 4 digits */
    assert_near(b.k, k[i], 2e-4);
    assert_near(b.k * (b.c2 - b.c3), slope[i], 0.06);
    assert_near(ts_tyre_mu_slip(&b, TS_TYRE_SLIP_PEAK), 1.0, 1e-12);     /* the peak is mu_peak at 0.12 */
    assert_true(ts_tyre_mu_slip(&b, 0.11) < 1.0 && ts_tyre_mu_slip(&b, 0.13) < 1.0);
    assert_near(ts_tyre_mu_slip(&b, 1.0), r[i], 2e-3);                   /* locked: the slide ratio */
    /* the inverse on the rising branch */
    for (double s = 0.0; s < 0.119; s += 0.01)
      assert_near(ts_tyre_slip_for(&b, ts_tyre_mu_slip(&b, s)), s, 1e-9);
  }
  ts_burckhardt b = ts_tyre_burckhardt(0.5, TS_TYRE_SLIP_PEAK);
  assert_near(ts_tyre_slip_for(&b, 0.0), 0.0, 0);
  assert_near(ts_tyre_slip_for(&b, 1.0), TS_TYRE_SLIP_PEAK, 0);
  assert_near(ts_tyre_slip_for(&b, 1.2), TS_TYRE_SLIP_PEAK, 0);
}

/* A main gear on `c` at speed v [m/s], load fz, braking demand, anti-skid on or off. */
static ts_wheel_in main_wheel(ts_runway_condition c, double v, double fz, double alpha, double brake, int antiskid)
{
  static ts_tyre_fit fit;
  fit = main_fit();
  ts_wheel_in in = { TS_TYRE_SATURATING, &fit, 2, fz, fz, alpha, v, brake, 0.02, 0.05, antiskid,
                     ts_runway_surface(c, 0, 288.15, v, 200 * TS_PSI) };
  return in;
}

static void brake_model(void **st)
{
  (void)st;
  ts_wheel_out o;
  const double fz = 260e3, v = 60 * TS_KT;
  ts_wheel_in in = main_wheel(TS_RWY_WET, v, fz, 0.0, 30e3, 1);
  ts_tyre_wheel(&in, &o);
  /* below the limit: demand plus rolling resistance, all of it */
  assert_near(o.fx, -(30e3 + 0.02 * fz), 1e-6);
  assert_near(o.brake, 30e3, 1e-6);
  assert_true(!o.capped && !o.locked && !o.limited);
  /* above it, with anti-skid: held at mu_B,eff Fz, rolling resistance included */
  in.brake = 200e3;
  ts_tyre_wheel(&in, &o);
  assert_near(o.fx, -0.8 * ts_runway_mu_wet(v, 200 * TS_PSI) * fz, 1e-6);
  assert_true(o.capped && o.limited && !o.locked);
  /* anti-skid off: a demand above the peak locks the wheel, sliding at r mu_peak */
  in.antiskid = 0;
  ts_tyre_wheel(&in, &o);
  assert_true(o.locked && o.limited);
  assert_near(o.fx, -in.surf.slide * in.surf.mu_peak * fz, 1e-6);
  /* ... a demand below it does not */
  in.brake = 0.5 * in.surf.mu_peak * fz;
  ts_tyre_wheel(&in, &o);
  assert_true(!o.locked);
  assert_near(o.fx, -(in.brake + 0.02 * fz), 1e-6);
  /* rolling backwards: the force reverses; at rest it fades to zero */
  in = main_wheel(TS_RWY_DRY, -3.0, fz, 0.0, 50e3, 0);
  ts_tyre_wheel(&in, &o);
  assert_true(o.fx > 0.0);
  in.u = 0.0;
  ts_tyre_wheel(&in, &o);
  assert_near(o.fx, 0.0, 0.0);
  assert_near(o.brake, 0.0, 0.0);
}

static void braking_priority_on_wet(void **st)
{
  (void)st;
  /* physics-notes-2 10.15: wet, 60 kt, full anti-skid braking: lateral <= mu_y sqrt(1 - (eff/peak)^2) Fz;
   * released, the same slip angle gives the full Rankin force */
  ts_wheel_out o;
  const double fz = 260e3, v = 60 * TS_KT, alpha = 8 * TT_DEG;
  ts_wheel_in in = main_wheel(TS_RWY_WET, v, fz, alpha, 200e3, 1);
  ts_tyre_wheel(&in, &o);
  const double room = o.mu_y * sqrt(1 - 0.8 * 0.8) * fz;
  assert_near(o.fy, room, 1e-6 * room);
  assert_true(o.limited);
  in.brake = 0.0;
  ts_tyre_wheel(&in, &o);
  ts_tyre_fit m = main_fit();
  assert_rel(o.fy, ts_tyre_lateral_saturating(&m, 2, fz, alpha, in.surf.lateral, in.surf.floor), 1e-12);
  assert_true(o.fy > 1.5 * room);
}

static void ellipse_bound_for_any_input(void **st)
{
  (void)st;
  int n = 0;
  for (int c = 0; c < TS_RWY_COUNT; c++)
    for (double v = 0.5; v < 80; v += 9.5)
      for (double a = -80; a <= 80; a += 7)
        for (double b = 0; b <= 400e3; b += 50e3)
          for (int as = 0; as < 2; as++) {
            ts_wheel_out o;
            ts_wheel_in in = main_wheel((ts_runway_condition)c, v, 240e3, a * TT_DEG, b, as);
            ts_tyre_wheel(&in, &o);
            double lim;
            const double use = ts_tyre_use(o.fx, o.fy, 240e3, o.mu_x, o.mu_y, &lim);
            assert_true(use <= 1 + 1e-9);
            assert_true(hypot(o.fx, o.fy) <= fmax(o.mu_x, o.mu_y) * 240e3 * (1 + 1e-9));
            assert_near(hypot(o.fx, o.fy), use * lim, 1e-6);
            n++;
          }
  assert_true(n > 10000);
}

static void linear_law_ignores_the_bound(void **st)
{
  (void)st;
  ts_wheel_out o;
  ts_wheel_in in = main_wheel(TS_RWY_ICE, 20, 240e3, 10 * TT_DEG, 0.0, 1);
  in.law = TS_TYRE_LINEAR;
  ts_tyre_wheel(&in, &o);
  ts_tyre_fit m = main_fit();
  assert_near(o.fy, ts_tyre_lateral(&m, 2, 240e3, 10 * TT_DEG), 0);          /* the paper's force... */
  assert_near(o.fx, ts_tyre_rolling(0.02, 240e3, 20, 0.05), 0);
  double lim;
  assert_true(ts_tyre_use(o.fx, o.fy, 240e3, o.mu_x, o.mu_y, &lim) > 5.0);   /* ...far past ice's limit */
}

/* A harsh run: 25 m/s, a 40 deg steering step, unequal full braking and full reverse. */
static void harsh_model(ts_model *m, ts_tyre_law law, ts_runway_condition c, double friction)
{
  tt_a319(m, 62400, 30);
  m->tyres = law;
  m->env.runway = c;
  m->env.friction = friction;
  m->env.contaminant_depth = ts_runway_default_depth(c);
  m->initial.vx = 25;
  m->duration = 15;
  ts_schedule *d = &m->ctl.steering;
  d->n = 2;
  d->t[0] = 1.0; d->v[0] = 0.0;
  d->t[1] = 1.2; d->v[1] = 40 * TT_DEG;
  ts_schedule *l = &m->ctl.brake_left, *r = &m->ctl.brake_right;
  l->n = r->n = 2;
  l->t[0] = r->t[0] = 2.0;
  l->v[0] = r->v[0] = 0.0;
  l->t[1] = r->t[1] = 2.5;
  l->v[1] = 1.0;
  r->v[1] = 0.6;
  ts_schedule_constant(&m->ctl.reverse, 1.0);
}

static void friction_bound_every_sample(void **st)
{
  (void)st;
  static ts_model m;
  for (int c = 0; c <= TS_RWY_COUNT; c++) {
    /* every condition, then a what-if friction of 1.0 */
    harsh_model(&m, TS_TYRE_SATURATING, c < TS_RWY_COUNT ? (ts_runway_condition)c : TS_RWY_DRY,
                c < TS_RWY_COUNT ? 0.0 : 1.0);
    ts_sim sim;
    assert_int_equal(ts_sim_init(&sim, &m), 0);
    ts_sample s;
    double worst = 0;
    int limited = 0;
    while (ts_sim_next(&sim, &s) == TS_SIM_SAMPLE)
      for (int g = 0; g < TS_GEAR_COUNT; g++) {
        /* the axes recomputed from the runway and the Rankin fit, not taken from the sample */
        const int nose = g == TS_GEAR_NOSE;
        const ts_surface sf = ts_runway_surface(m.env.runway, m.env.friction, m.temperature, hypot(s.s.vx, s.s.vy),
                                                nose ? m.ac.nose_pressure : m.ac.main_pressure);
        const ts_tyre_fit *fit = nose ? &m.ac.nose_fit : &m.ac.main_fit;
        const int n = nose ? m.ac.nose_tyres : m.ac.main_tyres;
        const double mu_y = sf.lateral * ts_tyre_peak(fit, s.fz[g] / n) / (s.fz[g] / n);
        const double ex = s.fx[g] / (sf.mu_peak * s.fz[g]), ey = s.fy[g] / (mu_y * s.fz[g]);
        assert_true(s.fz[g] > 0.0);
        assert_true(ex * ex + ey * ey <= 1 + 1e-9);
        assert_true(hypot(s.fx[g], s.fy[g]) <= fmax(sf.mu_peak, mu_y) * s.fz[g] * (1 + 1e-9));
        worst = fmax(worst, sqrt(ex * ex + ey * ey));
        limited += s.at_limit[g];
      }
    ts_sim_free(&sim);
    assert_true(worst > 0.99);   /* the case is harsh enough to reach the limit */
    assert_true(limited > 0);
  }
}

static void linear_law_exceedance_is_recorded(void **st)
{
  (void)st;
  /* issue 12: a 75 deg steering step at 30 m/s gives the linear nose tyres several times their load */
  static ts_model m;
  tt_a319(&m, 62400, 21);
  m.tyres = TS_TYRE_LINEAR;
  m.load_transfer = 0;
  m.initial.vx = 30;
  m.duration = 3;
  ts_schedule *d = &m.ctl.steering;
  d->n = 2;
  d->t[0] = 1.0; d->v[0] = 0.0;
  d->t[1] = 1.02; d->v[1] = 75 * TT_DEG;
  ts_sim sim;
  assert_int_equal(ts_sim_init(&sim, &m), 0);
  ts_stats stats;
  ts_stats_init(&stats);
  ts_sample s;
  double ratio = 0;
  while (ts_sim_next(&sim, &s) == TS_SIM_SAMPLE) {
    ts_stats_add(&stats, &s);
    ratio = fmax(ratio, fabs(s.fy[TS_GEAR_NOSE]) / s.fz[TS_GEAR_NOSE]);
  }
  ts_sim_free(&sim);
  print_message("  linear law, 75 deg step at 30 m/s: nose |Fy| / Fz up to %.2f\n", ratio);
  assert_true(ratio > 4.0);
  assert_true(ts_stats_exceeded(&stats));
  assert_near(stats.exceed_t[TS_GEAR_NOSE], 1.02, 1e-9);   /* the first sample after the step */
  assert_true(stats.peak_use[TS_GEAR_NOSE] > 4.0);
  /* the saturating law keeps the same input within mu_y: the nose's Rankin peak, 0.72-0.81 */
  m.tyres = TS_TYRE_SATURATING;
  assert_int_equal(ts_sim_init(&sim, &m), 0);
  ts_stats_init(&stats);
  ratio = 0;
  while (ts_sim_next(&sim, &s) == TS_SIM_SAMPLE) {
    ts_stats_add(&stats, &s);
    ratio = fmax(ratio, fabs(s.fy[TS_GEAR_NOSE]) / s.fz[TS_GEAR_NOSE]);
  }
  ts_sim_free(&sim);
  assert_true(!ts_stats_exceeded(&stats));
  assert_true(ratio < 0.82);
}

int main(void)
{
  gsl_set_error_handler_off();
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(saturating_table_and_floor),
    cmocka_unit_test(burckhardt_normalised),
    cmocka_unit_test(brake_model),
    cmocka_unit_test(braking_priority_on_wet),
    cmocka_unit_test(ellipse_bound_for_any_input),
    cmocka_unit_test(linear_law_ignores_the_bound),
    cmocka_unit_test(friction_bound_every_sample),
    cmocka_unit_test(linear_law_exceedance_is_recorded),
    cmocka_unit_test(stiffness_matches_published_table),
    cmocka_unit_test(linear_law_is_stiffness_times_slip),
    cmocka_unit_test(rankin_peaks_at_alpha_opt),
    cmocka_unit_test(unloaded_tyre_gives_no_force),
    cmocka_unit_test(rolling_resistance_opposes_motion),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
