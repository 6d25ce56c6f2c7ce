#include "ts_tyre.h"

#include <math.h>

#define DEG_PER_RAD (180.0 / TS_PI)

static double fit_fmax(const ts_tyre_fit *f, double fz) { return (f->fmax_a2 * fz + f->fmax_a1) * fz; }
static double fit_aopt(const ts_tyre_fit *f, double fz) { return (f->aopt_a2 * fz + f->aopt_a1) * fz + f->aopt_a0; }

double ts_tyre_stiffness(const ts_tyre_fit *fit, double fz_tyre)
{
  if (fz_tyre <= 0.0)
    return 0.0;
  /* d/dalpha of 2 Fmax aopt a/(aopt^2 + a^2) at 0 is 2 Fmax/aopt, per degree */
  return 2.0 * fit_fmax(fit, fz_tyre) / fit_aopt(fit, fz_tyre) * DEG_PER_RAD;
}

double ts_tyre_peak(const ts_tyre_fit *fit, double fz_tyre) { return fz_tyre > 0.0 ? fit_fmax(fit, fz_tyre) : 0.0; }

double ts_tyre_lateral(const ts_tyre_fit *fit, int n, double fz_gear, double alpha)
{
  if (fz_gear <= 0.0 || n <= 0)
    return 0.0;
  return n * ts_tyre_stiffness(fit, fz_gear / n) * alpha;
}

double ts_tyre_lateral_saturating(const ts_tyre_fit *fit, int n, double fz_gear, double alpha, double scale,
                                  double floor)
{
  if (fz_gear <= 0.0 || n <= 0)
    return 0.0;
  const double fz = fz_gear / n;
  const double a = fabs(alpha) * DEG_PER_RAD;
  const double aopt = fit_aopt(fit, fz);
  const double fmax = scale * fit_fmax(fit, fz);
  double fy = 2.0 * fmax * aopt * a / (aopt * aopt + a * a);
  if (a > aopt && fy < floor * fmax)
    fy = floor * fmax;   /* scrubbing tyres keep a sliding force; the rational form decays too far */
  return alpha < 0.0 ? -n * fy : n * fy;
}

double ts_tyre_rolling(double mu_r, double fz_gear, double u, double eps)
{
  double s = u / eps;
  if (s > 1.0)
    s = 1.0;
  else if (s < -1.0)
    s = -1.0;
  return -mu_r * fz_gear * s;
}

ts_burckhardt ts_tyre_burckhardt(double slide, double s_peak)
{
  /* c2 against the slide ratio r at s_peak 0.12 (physics-notes-2 1.2 table), linear in r and
   * extended linearly below 0.3 */
  static const double r[4] = { 0.30, 0.50, 0.70, 0.80 };
  static const double c2[4] = { 31.27, 34.68, 39.85, 43.92 };
  int i = slide < r[1] ? 0 : slide < r[2] ? 1 : 2;
  const double x = slide > r[3] ? r[3] : slide;
  ts_burckhardt b;
  b.c2 = c2[i] + (x - r[i]) * (c2[i + 1] - c2[i]) / (r[i + 1] - r[i]);
  b.c3 = b.c2 * exp(-b.c2 * s_peak);
  b.k = 1.0 / (1.0 - exp(-b.c2 * s_peak) - b.c3 * s_peak);
  b.s_peak = s_peak;
  return b;
}

double ts_tyre_mu_slip(const ts_burckhardt *b, double s) { return b->k * (1.0 - exp(-b->c2 * s) - b->c3 * s); }

double ts_tyre_slip_for(const ts_burckhardt *b, double ratio)
{
  if (ratio <= 0.0)
    return 0.0;
  if (ratio >= 1.0)
    return b->s_peak;
  /* mu_x is increasing and concave on [0, s_peak]: Newton from the left converges monotonically */
  double s = 0.0;
  for (int i = 0; i < 60; i++) {
    const double e = exp(-b->c2 * s);
    const double f = b->k * (1.0 - e - b->c3 * s) - ratio;
    const double df = b->k * (b->c2 * e - b->c3);
    if (df <= 0.0)
      return b->s_peak;
    const double next = s - f / df;
    if (!(next > s) || next >= b->s_peak)
      return next >= b->s_peak ? b->s_peak : s;
    s = next;
  }
  return s;
}

void ts_tyre_wheel(const ts_wheel_in *in, ts_wheel_out *out)
{
  const double fz = in->fz > 0.0 ? in->fz : 0.0;
  const ts_surface *sf = &in->surf;
  const double fzt = in->n > 0 ? fz / in->n : 0.0;
  out->mu_x = sf->mu_peak;
  out->mu_y = sf->lateral * (fzt > 0.0 ? fit_fmax(in->fit, fzt) / fzt : in->fit->fmax_a1);
  out->capped = out->locked = out->limited = 0;

  /* longitudinal: brake demand plus rolling resistance, limited by the surface (T2) */
  const double roll = in->mu_roll * fz;
  double x;
  if (in->brake > 0.0) {
    const double demand = in->brake + roll;
    if (in->antiskid) {
      const double cap = sf->mu_brake * fz;
      out->capped = out->limited = demand > cap;
      x = out->capped ? cap : demand;
    } else if (in->brake + in->mu_roll * in->fz_lock > sf->mu_peak * in->fz_lock) {
      out->locked = out->limited = 1;
      x = sf->slide * sf->mu_peak * fz;
    } else {
      x = demand;
      if (x > sf->mu_peak * fz) {
        x = sf->mu_peak * fz;   /* rolling at the peak: its load fell below the lock test's */
        out->limited = 1;
      }
    }
  } else {
    x = roll;
  }
  double fade = in->u / in->eps;
  fade = fade > 1.0 ? 1.0 : fade < -1.0 ? -1.0 : fade;
  out->brake = (x > roll ? x - roll : 0.0) * fabs(fade);

  if (in->law == TS_TYRE_LINEAR) {
    /* the paper's law; braking still meets the surface's limit along the wheel */
    out->fx = in->brake > 0.0 ? -x * fade : ts_tyre_rolling(in->mu_roll, in->fz, in->u, in->eps);
    out->fy = ts_tyre_lateral(in->fit, in->n, in->fz, in->alpha);
    return;
  }
  if (x > sf->mu_peak * fz)
    x = sf->mu_peak * fz;   /* rolling resistance alone on a surface below muR */
  out->fx = -x * fade;
  double fy = ts_tyre_lateral_saturating(in->fit, in->n, fz, in->alpha, sf->lateral, sf->floor);
  /* friction ellipse with longitudinal priority (T3): the lateral force gets what braking leaves */
  const double ex = sf->mu_peak > 0.0 && fz > 0.0 ? out->fx / (sf->mu_peak * fz) : 0.0;
  const double room2 = out->mu_y * fz * out->mu_y * fz * (1.0 - ex * ex);
  if (fy * fy > room2) {
    const double room = room2 > 0.0 ? sqrt(room2) : 0.0;
    fy = fy < 0.0 ? -room : room;
    out->limited = 1;
  }
  out->fy = fy;
}

double ts_tyre_use(double fx, double fy, double fz, double mu_x, double mu_y, double *limit)
{
  if (fz <= 0.0 || mu_x <= 0.0 || mu_y <= 0.0) {
    *limit = 0.0;
    return 0.0;
  }
  const double ex = fx / (mu_x * fz), ey = fy / (mu_y * fz);
  const double use = sqrt(ex * ex + ey * ey);
  const double f = hypot(fx, fy);
  *limit = use > 0.0 ? f / use : mu_x * fz;
  return use;
}
