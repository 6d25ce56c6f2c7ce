/* ts_tyre.h: tyre forces of one gear (all its tyres together), in wheel axes.
 * Slip angle alpha [rad] is positive when the wheel's velocity points left of its heading, so a
 * positive alpha gives a force to the wheel's right (Fy = +C alpha): a restoring, understeering
 * sign (docs/model.md, correction of the paper's eq. 4). Longitudinal force Fx is + forward; rolling
 * resistance and braking oppose the rolling speed u. */
#ifndef TS_TYRE_H
#define TS_TYRE_H

#include "ts_model.h"
#include "ts_runway.h"

/* Cornering stiffness dFy/dalpha at alpha = 0 [N/rad] of one tyre carrying fz_tyre [N]. */
double ts_tyre_stiffness(const ts_tyre_fit *fit, double fz_tyre);

/* Peak lateral force Fmax [N] of one tyre carrying fz_tyre [N] on a dry runway (the Rankin fit). */
double ts_tyre_peak(const ts_tyre_fit *fit, double fz_tyre);

/* Lateral force [N] of a gear with n tyres carrying fz_gear [N] in total, at slip alpha [rad], with
 * the paper's linear law: n C(fz_gear / n) alpha. */
double ts_tyre_lateral(const ts_tyre_fit *fit, int n, double fz_gear, double alpha);

/* The same with the saturating law: the Rankin curve with Fmax scaled by `scale` (the runway's
 * lateral factor) and, past alpha_opt, never below floor * Fmax. */
double ts_tyre_lateral_saturating(const ts_tyre_fit *fit, int n, double fz_gear, double alpha, double scale,
                                  double floor);

/* Rolling resistance [N] along the wheel heading for rolling speed u [m/s] and gear load fz_gear [N]:
 * -muR Fz sign(u), faded linearly to zero inside |u| < eps [m/s] so that a stopping aircraft does
 * not chatter. */
double ts_tyre_rolling(double mu_r, double fz_gear, double u, double eps);

/* Normalised Burckhardt curve mu_x(s) = mu_peak K (1 - exp(-c2 s) - c3 s), peak mu_peak at s_peak
 * and mu_x(1) ~ slide * mu_peak (physics-notes-2 1.2; c2 interpolated linearly in the slide ratio). */
typedef struct ts_burckhardt {
  double c2, c3, k, s_peak;
} ts_burckhardt;

#define TS_TYRE_SLIP_PEAK 0.12

ts_burckhardt ts_tyre_burckhardt(double slide, double s_peak);
double ts_tyre_mu_slip(const ts_burckhardt *b, double s);           /* mu_x(s) / mu_peak */
/* The slip ratio in 0..s_peak at which mu_x(s) / mu_peak = ratio (s_peak when ratio >= 1). */
double ts_tyre_slip_for(const ts_burckhardt *b, double ratio);

/* One gear's force under the quasi-static brake model (docs/model.md, T2-T4). */
typedef struct ts_wheel_in {
  ts_tyre_law law;
  const ts_tyre_fit *fit;
  int n;                  /* tyres on the gear */
  double fz;              /* [N] gear load */
  double fz_lock;         /* [N] the load the lock test uses: the gear's share before this instant's
                             load transfer (docs/model.md, T2) */
  double alpha;           /* [rad] slip angle */
  double u;               /* [m/s] rolling speed along the wheel */
  double brake;           /* [N] brake demand: torque / rolling radius, all the gear's wheels, >= 0 */
  double mu_roll;         /* rolling resistance coefficient */
  double eps;             /* [m/s] fade speed of rolling and braking forces */
  int antiskid;           /* 1: the anti-skid limits braking to mu_brake; 0: a wheel may lock */
  ts_surface surf;
} ts_wheel_in;

typedef struct ts_wheel_out {
  double fx, fy;          /* [N] wheel axes */
  double brake;           /* [N] brake force transmitted, >= 0 */
  double mu_x, mu_y;      /* friction-ellipse axes: peak braking and peak lateral coefficients */
  int capped;             /* the anti-skid holds the wheel at its slip target (demand above mu_brake) */
  int locked;             /* the brake demand exceeded the peak with the anti-skid off */
  int limited;            /* friction-limited: anti-skid cap, locked wheel or the ellipse */
} ts_wheel_out;

void ts_tyre_wheel(const ts_wheel_in *in, ts_wheel_out *out);

/* Friction use: the ellipse norm sqrt((fx / (mu_x fz))^2 + (fy / (mu_y fz))^2); *limit gets the
 * friction limit along the force's direction, |F| / use (mu_x fz for a zero force). 0 when fz <= 0. */
double ts_tyre_use(double fx, double fy, double fz, double mu_x, double mu_y, double *limit);

#endif
