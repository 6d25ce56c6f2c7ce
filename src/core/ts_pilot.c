#include "ts_pilot.h"

#include <math.h>

#include "ts_brake.h"
#include "ts_steer.h"
#include "ts_thrust.h"

#define DEG (TS_PI / 180.0)

void ts_pilot_defaults(ts_pilot *p)
{
  p->n = 0;
  ts_schedule_constant(&p->speed, 0.0);
  p->technique = TS_TECH_COCKPIT;
  p->steer_with = TS_STEER_WITH_TILLER;
  p->lookahead_time = 1.5;
  p->lookahead_min = 6.0;
  p->rate = 10.0;
  p->steer_rate = 12.0 * DEG;   /* NWS slew limit, physics-notes-2 section 6 */
  p->speed_gain = 0.5;
  p->accel_max = 1.0;
  p->throttle_max = 0.4;
}

int ts_pilot_finish(ts_pilot *p)
{
  if (p->n < 2)
    return -1;
  p->s[0] = 0.0;
  for (int i = 1; i < p->n; i++) {
    const double l = hypot(p->x[i] - p->x[i - 1], p->y[i] - p->y[i - 1]);
    if (l < 1e-6)
      return -1;
    p->s[i] = p->s[i - 1] + l;
  }
  return 0;
}

void ts_pilot_point(const ts_pilot *p, double s, double *x, double *y)
{
  int i = 0;
  while (i + 2 < p->n && s > p->s[i + 1])
    i++;
  const double l = p->s[i + 1] - p->s[i], u = (s - p->s[i]) / l;
  *x = p->x[i] + u * (p->x[i + 1] - p->x[i]);
  *y = p->y[i] + u * (p->y[i + 1] - p->y[i]);
}

double ts_pilot_project(const ts_pilot *p, double x, double y, double s_lo, double s_hi, double *offset)
{
  double best = INFINITY, best_s = s_lo, best_off = 0.0;
  for (int i = 0; i + 1 < p->n; i++) {
    if (p->s[i + 1] < s_lo || p->s[i] > s_hi)
      continue;
    const double dx = p->x[i + 1] - p->x[i], dy = p->y[i + 1] - p->y[i], l = p->s[i + 1] - p->s[i];
    double u = ((x - p->x[i]) * dx + (y - p->y[i]) * dy) / (l * l);
    const double ulo = i == 0 ? -INFINITY : 0.0, uhi = i + 2 == p->n ? INFINITY : 1.0;  /* ends extend */
    u = u < ulo ? ulo : u > uhi ? uhi : u;
    double s = p->s[i] + u * l;
    s = s < s_lo ? s_lo : s > s_hi ? s_hi : s;
    u = (s - p->s[i]) / l;
    const double qx = p->x[i] + u * dx, qy = p->y[i] + u * dy;
    const double d = hypot(x - qx, y - qy);
    if (d < best) {
      best = d;
      best_s = s;
      /* + right of the path: cross product of the direction with (q -> point), X north Y east */
      best_off = ((y - qy) * dx - (x - qx) * dy) >= 0.0 ? d : -d;
    }
  }
  if (offset)
    *offset = best_off;
  return best_s;
}

void ts_body_point(const ts_state *s, double bx, double by, double *x, double *y)
{
  const double c = cos(s->psi), sn = sin(s->psi);
  *x = s->x + bx * c - by * sn;
  *y = s->y + bx * sn + by * c;
}

/* Angle of (gx, gy) seen from (x, y) in body axes, + to the right of the heading. */
static double bearing_off(const ts_state *s, double x, double y, double gx, double gy, double *dist)
{
  const double dx = gx - x, dy = gy - y, c = cos(s->psi), sn = sin(s->psi);
  const double fwd = dx * c + dy * sn, right = -dx * sn + dy * c;
  *dist = hypot(dx, dy);
  return atan2(right, fwd);
}

void ts_pilot_look(const ts_model *m, const ts_pilot *p, const ts_state *s, double dt, ts_pilot_memory *mem,
                   ts_pilot_cmd *out)
{
  const ts_aircraft *ac = &m->ac;
  const double l = m->lxn + m->lxm;
  const int over = p->technique == TS_TECH_OVERSTEER;
  double rx, ry;   /* reference point: nose gear, or main-gear midpoint */
  ts_body_point(s, over ? -m->lxm : m->lxn, 0.0, &rx, &ry);
  const double end = p->s[p->n - 1];
  /* P1: progress moves forward along the path only, looked for a little behind and ahead */
  const double lo = dt > 0.0 ? mem->progress - 2.0 : -1e9, hi = dt > 0.0 ? mem->progress + 30.0 : 1e9;
  const double sp = ts_pilot_project(p, rx, ry, lo, hi, NULL);   /* the first look searches the whole path */
  mem->progress = dt > 0.0 ? fmax(mem->progress, sp) : fmax(0.0, sp);
  const double v = hypot(s->vx, s->vy);
  /* the pilot looks Ld ahead of the cockpit (nose gear) in both techniques: from the main gear, l + Ld */
  const double ld = fmax(p->lookahead_min, p->lookahead_time * v) + (over ? l : 0.0);
  ts_pilot_point(p, mem->progress + ld, &out->goal_x, &out->goal_y);
  double dist;
  const double eta = bearing_off(s, rx, ry, out->goal_x, out->goal_y, &dist);
  /* P2 (cockpit): the nose wheel points at the goal; P3 (oversteer): pure pursuit of the main gear */
  double delta = over ? atan2(2.0 * l * sin(eta), fmax(dist, 1e-6)) : eta;
  const double lim = ac->steer_max;
  delta = delta < -lim ? -lim : delta > lim ? lim : delta;
  if (dt > 0.0) {
    const double step = p->steer_rate * dt;
    delta = delta < mem->delta - step ? mem->delta - step : delta > mem->delta + step ? mem->delta + step : delta;
  }
  mem->delta = delta;
  out->delta = delta;
  /* P6: the handwheel angle whose mapped angle, faded by the authority fT(V), is delta; the pilot
   * turns further as the authority fades, up to the full handwheel (fT = 0: full, towards delta) */
  const double ft = ts_steer_tiller_authority(ac, v);
  const double want = ft > 1e-6 ? delta / ft : (delta > 0.0 ? lim : delta < 0.0 ? -lim : 0.0);
  out->tiller = ts_steer_tiller_inverse(ac, want < -lim ? -lim : want > lim ? lim : want);

  /* P4: speed hold, a_cmd = k (V_t - V) limited; thrust for a_cmd plus rolling resistance, brakes
   * for the rest; at the end of the path the target is 0 and the brakes hold */
  /* P5: the path's end is a stop bar: no faster than a stop at accel_max / 2 from there allows */
  const double left = end - mem->progress;
  double vt = left <= 0.0 ? 0.0 : fmax(0.0, ts_schedule_eval(&p->speed, mem->progress));
  vt = fmin(vt, sqrt(fmax(0.0, p->accel_max * left)));
  out->target_speed = vt;
  double a = p->speed_gain * (vt - v);
  a = a < -p->accel_max ? -p->accel_max : a > p->accel_max ? p->accel_max : a;
  const double force = m->mass * a + m->env.rolling_resistance * m->mass * m->env.gravity;
  const double tmax = ts_thrust_engine(m, 1.0, v);
  const double bmax = ts_brake_force_max(ac);
  out->throttle = 0.0;
  out->brake = 0.0;
  if (vt <= 0.0 && v < 0.5) {
    out->brake = 1.0;
  } else if (force >= 0.0) {
    out->throttle = tmax > 0.0 ? fmin(force / (2.0 * tmax), p->throttle_max) : 0.0;
  } else if (bmax > 0.0) {
    const double db = ac->brake_deadband;
    out->brake = fmin(1.0, db + (1.0 - db) * (-0.5 * force) / bmax);
  }
}
