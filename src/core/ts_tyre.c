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

double ts_tyre_lateral(ts_tyre_law law, const ts_tyre_fit *fit, int n, double fz_gear, double alpha)
{
  if (fz_gear <= 0.0 || n <= 0)
    return 0.0;
  const double fz = fz_gear / n;
  if (law == TS_TYRE_LINEAR)
    return n * ts_tyre_stiffness(fit, fz) * alpha;
  const double a = alpha * DEG_PER_RAD;
  const double aopt = fit_aopt(fit, fz);
  return n * 2.0 * fit_fmax(fit, fz) * aopt * a / (aopt * aopt + a * a);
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
