#include "ts_runway.h"

#include <math.h>
#include <stddef.h>

const char *const ts_runway_names[] = { "dry", "wet", "wet_grooved", "standing_water", "slush", "compacted_snow",
                                        "dry_snow", "ice", "wet_ice", NULL };

/* Fully modulating anti-skid efficiency, 14 CFR 25.109(c)(2) [S]: the ratio of the airplane
 * braking coefficient to the peak wherever a condition gives only the former. */
#define ANTISKID_EFFICIENCY 0.80
#define PLANING_BLEND_KT 5.0      /* blend half-width around V_P [E] */
#define PLANED_MU_BRAKE 0.05      /* airplane braking coefficient above V_P [E] */
#define PLANED_LATERAL 0.10       /* lateral Fmax factor above V_P [E] */
#define DRY_FLOOR 0.6             /* post-peak lateral floor on a dry runway [E] */
#define DISPLACEMENT_CD 0.75      /* [M] */
#define SPRAY_FACTOR 0.75         /* impingement drag / nose-gear displacement drag, 0.5..1.0 [E] */

/* Airplane braking coefficients of the contaminated conditions (FAA AC 25-32 / EASA AMC 25.1591
 * per RWYCC [M]; wet ice [E]); 0 where a formula applies instead. */
static const double k_mu_brake[TS_RWY_COUNT] = { 0, 0, 0, 0.13, 0.13, 0.20, 0.16, 0.08, 0.04 };
static const double k_density[TS_RWY_COUNT] = { 0, 0, 0, 1000, 850, 0, 200, 0, 0 };       /* [kg/m^3] [M] */
static const double k_depth[TS_RWY_COUNT] = { 0, 0, 0, 6.3e-3, 12.7e-3, 0, 10e-3, 0, 0 }; /* [m] [E] */
static const int k_code[TS_RWY_COUNT] = { 6, 5, 5, 2, 2, 4, 3, 1, 0 };

static double clamp(double x, double lo, double hi) { return x < lo ? lo : x > hi ? hi : x; }

static int planes(ts_runway_condition c) { return c == TS_RWY_STANDING_WATER || c == TS_RWY_SLUSH; }

/* water on the surface: the wet locked-wheel law applies */
static int watery(ts_runway_condition c)
{
  return c == TS_RWY_WET || c == TS_RWY_WET_GROOVED || c == TS_RWY_STANDING_WATER || c == TS_RWY_SLUSH
      || c == TS_RWY_WET_ICE;
}

static int cold_snow(double oat) { return oat <= 273.15 - 15.0; }

int ts_runway_rwycc(ts_runway_condition c, double oat)
{
  if (c == TS_RWY_COMPACTED_SNOW)
    return cold_snow(oat) ? 4 : 3;
  return c >= 0 && c < TS_RWY_COUNT ? k_code[c] : -1;
}

double ts_runway_mu_dry(double v, double p)
{
  return fmax(0.01, 0.912 * (1.0 - 0.0011 * p / TS_PSI) - 0.00079 * v / TS_KT);
}

double ts_runway_mu_wet(double v, double p)
{
  /* 14 CFR 25.109(c) table, mu = c3 x^3 + c2 x^2 + c1 x + c0, x = V_kt / 100 [S form, coefficients M] */
  static const double psi[4] = { 50, 100, 200, 300 };
  static const double c[4][4] = { { -0.0350, 0.306, -0.851, 0.883 },
                                  { -0.0437, 0.320, -0.805, 0.804 },
                                  { -0.0331, 0.252, -0.658, 0.692 },
                                  { -0.0401, 0.263, -0.611, 0.614 } };
  const double x = clamp(v / TS_KT, 0.0, 200.0) / 100.0;
  const double pp = clamp(p / TS_PSI, psi[0], psi[3]);
  int i = pp < psi[1] ? 0 : pp < psi[2] ? 1 : 2;
  const double w = (pp - psi[i]) / (psi[i + 1] - psi[i]);
  const double lo = ((c[i][0] * x + c[i][1]) * x + c[i][2]) * x + c[i][3];
  const double hi = ((c[i + 1][0] * x + c[i + 1][1]) * x + c[i + 1][2]) * x + c[i + 1][3];
  return lo + w * (hi - lo);
}

double ts_runway_planing_speed(double p, int spin_up)
{
  return (spin_up ? 7.7 : 9.0) * sqrt(fmax(p, 0.0) / TS_PSI) * TS_KT;
}

/* ESDU-type locked-wheel ratios [S form, src:7]: dry mu_skid / mu_B,max = 48.1 / (50.2 + V_kt);
 * wet mu_skid = (23.2 - 0.031 p_psi) / (26.5 + V_kt). Clipped to 0.25..0.8 [E]. */
static double slide_ratio(ts_runway_condition c, double v, double p, double mu_peak)
{
  const double kt = v / TS_KT;
  const double r = watery(c) ? (23.2 - 0.031 * p / TS_PSI) / (26.5 + kt) / mu_peak : 48.1 / (50.2 + kt);
  return clamp(r, 0.25, 0.8);
}

ts_surface ts_runway_surface(ts_runway_condition c, double friction, double oat, double v, double p)
{
  const double dry_peak = ts_runway_mu_dry(v, p);
  ts_surface s;
  switch (c) {
  case TS_RWY_DRY:
    s.mu_peak = dry_peak;
    s.mu_brake = fmax(0.0, 0.94 * dry_peak - 0.03);   /* ESDU-type anti-skid efficiency [S form] */
    break;
  case TS_RWY_WET:
    s.mu_peak = ts_runway_mu_wet(v, p);
    s.mu_brake = ANTISKID_EFFICIENCY * s.mu_peak;
    break;
  case TS_RWY_WET_GROOVED:                            /* 25.109(d)(1): 70 % of the dry values [S] */
    s.mu_peak = 0.7 * dry_peak;
    s.mu_brake = 0.7 * fmax(0.0, 0.94 * dry_peak - 0.03);
    break;
  default:
    s.mu_brake = c == TS_RWY_COMPACTED_SNOW && !cold_snow(oat) ? 0.16 : k_mu_brake[c];
    s.mu_peak = s.mu_brake / ANTISKID_EFFICIENCY;
    break;
  }
  s.lateral = s.mu_peak / dry_peak;
  s.planing = 0.0;
  if (planes(c)) {
    const double kt = v / TS_KT, vp = ts_runway_planing_speed(p, 0) / TS_KT;
    s.planing = clamp((kt - (vp - PLANING_BLEND_KT)) / (2.0 * PLANING_BLEND_KT), 0.0, 1.0);
    s.mu_brake += s.planing * (PLANED_MU_BRAKE - s.mu_brake);
    s.mu_peak = s.mu_brake / ANTISKID_EFFICIENCY;
    s.lateral += s.planing * (PLANED_LATERAL - s.lateral);
  }
  s.slide = slide_ratio(c, v, p, s.mu_peak);
  s.floor = c == TS_RWY_DRY ? DRY_FLOOR : s.slide;
  if (friction > 0.0) {
    /* what-if friction: the peak is given; the condition keeps its efficiency, slide and floor */
    const double eff = s.mu_peak > 0.0 ? s.mu_brake / s.mu_peak : ANTISKID_EFFICIENCY;
    s.mu_peak = friction;
    s.mu_brake = eff * friction;
    s.lateral = friction / dry_peak;
    s.planing = 0.0;
  }
  return s;
}

double ts_runway_density(ts_runway_condition c) { return c >= 0 && c < TS_RWY_COUNT ? k_density[c] : 0.0; }

double ts_runway_default_depth(ts_runway_condition c) { return c >= 0 && c < TS_RWY_COUNT ? k_depth[c] : 0.0; }

double ts_runway_displacement_drag(ts_runway_condition c, double d, double v, double p, double b)
{
  const double rho = ts_runway_density(c);
  if (rho <= 0.0 || d <= 0.0)
    return 0.0;
  double v2 = v * v;
  if (planes(c)) {
    const double vp = ts_runway_planing_speed(p, 0);
    if (v > vp)
      v2 = vp * vp;   /* V^2 (V_P / V)^2: the tyre planes and stops ploughing */
  }
  return DISPLACEMENT_CD * 0.5 * rho * v2 * b * d;
}

double ts_runway_contaminant_drag(const ts_model *m, double v)
{
  const ts_aircraft *ac = &m->ac;
  const ts_runway_condition c = m->env.runway;
  const double d = m->env.contaminant_depth;
  if (ts_runway_density(c) <= 0.0 || d <= 0.0)
    return 0.0;
  const double nose = ac->nose_tyres * ts_runway_displacement_drag(c, d, v, ac->nose_pressure, ac->nose_tyre_width);
  const double mains = 2 * ac->main_tyres * ts_runway_displacement_drag(c, d, v, ac->main_pressure, ac->main_tyre_width);
  return (1.0 + SPRAY_FACTOR) * nose + mains;
}
