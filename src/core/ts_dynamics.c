#include "ts_dynamics.h"

#include <math.h>

#include "ts_brake.h"
#include "ts_gear.h"
#include "ts_loads.h"
#include "ts_runway.h"
#include "ts_steer.h"
#include "ts_thrust.h"
#include "ts_tyre.h"

/* What the tyre forces need besides the loads, fixed for one call. */
typedef struct gear_inputs {
  ts_wheel_in in[TS_GEAR_COUNT];
  double c[TS_GEAR_COUNT], sn[TS_GEAR_COUNT];  /* wheel angle cos, sin */
  double pedal[TS_GEAR_COUNT];                 /* [N] pedal brake demand */
  int ab_on;
  double ab_decel, ab_force;                   /* autobrake target [m/s^2] or pressure demand [N] */
  double fx_fixed;                             /* [N] body-x forces that do not depend on the loads */
  double rx, ry;                               /* [N] contaminant drag, body axes */
} gear_inputs;

static void wheel(gear_inputs *gi, int g, double fz, ts_forces *f, double bx[TS_GEAR_COUNT], double by[TS_GEAR_COUNT])
{
  ts_wheel_out out;
  gi->in[g].fz = fz;
  ts_tyre_wheel(&gi->in[g], &out);
  f->fx[g] = out.fx;
  f->fy[g] = out.fy;
  f->brake[g] = out.brake;
  f->brake_cmd[g] = gi->in[g].brake;
  f->mu_x[g] = out.mu_x;
  f->mu_y[g] = out.mu_y;
  f->capped[g] = out.capped;
  f->locked[g] = out.locked;
  f->limited[g] = out.limited;
  bx[g] = out.fx * gi->c[g] - out.fy * gi->sn[g];
  by[g] = out.fx * gi->sn[g] + out.fy * gi->c[g];
}

/* Tyre forces at loads fz; returns the ground forces (tyres and contaminant drag, body axes). */
static void gear_forces(const ts_model *m, gear_inputs *gi, const double fz[TS_GEAR_COUNT], ts_forces *f,
                        double bx[TS_GEAR_COUNT], double by[TS_GEAR_COUNT], double *gx, double *gy)
{
  wheel(gi, TS_GEAR_NOSE, fz[TS_GEAR_NOSE], f, bx, by);
  double demand = 0.0;
  if (gi->ab_on) {
    demand = gi->ab_force;
    if (gi->ab_decel > 0.0) {
      /* ideal regulator (B3): the brakes supply m a_target minus every other retarding force */
      double other = gi->fx_fixed + bx[TS_GEAR_NOSE];
      for (int k = TS_GEAR_LEFT; k <= TS_GEAR_RIGHT; k++)
        other += ts_tyre_rolling(gi->in[k].mu_roll, fz[k], gi->in[k].u, gi->in[k].eps);
      demand = 0.5 * (m->mass * gi->ab_decel + other);
      const double max = ts_brake_force_max(&m->ac);
      demand = demand < 0.0 ? 0.0 : demand > max ? max : demand;
    }
  }
  for (int g = TS_GEAR_LEFT; g <= TS_GEAR_RIGHT; g++) {
    gi->in[g].brake = gi->pedal[g] > demand ? gi->pedal[g] : demand;
    wheel(gi, g, fz[g], f, bx, by);
  }
  *gx = bx[TS_GEAR_NOSE] + (bx[TS_GEAR_LEFT] + bx[TS_GEAR_RIGHT]) + gi->rx;
  *gy = by[TS_GEAR_NOSE] + (by[TS_GEAR_LEFT] + by[TS_GEAR_RIGHT]) + gi->ry;
}

/* Iterates x0 = 0 -> x1 = g0 -> g1 of a fixed-point map; returns the fixed point of the line through
 * the two evaluations (exact when the map is linear, as it is wherever the tyres are in one regime). */
static double secant(double g0, double g1)
{
  if (g0 == 0.0)
    return g1;
  double s = (g1 - g0) / g0;   /* slope of the map; about -(mu - muR) h_cg / l when braking */
  s = s < -1.0 ? -1.0 : s > 0.5 ? 0.5 : s;
  return g0 + (g1 - g0) / (1.0 - s);
}

void ts_dynamics_forces(const ts_model *m, const ts_state *s, ts_forces *f)
{
  const ts_extra x = { ts_steer_command(m, s->t, hypot(s->vx, s->vy)), 0.0, 0.0, 0.0 };
  ts_dynamics_forces_x(m, s, &x, f);
}

/* Gear forces all zero (in the air). */
static void no_gear(ts_forces *f, double bx[TS_GEAR_COUNT], double by[TS_GEAR_COUNT])
{
  for (int g = 0; g < TS_GEAR_COUNT; g++) {
    f->fx[g] = f->fy[g] = f->fz[g] = f->brake[g] = f->brake_cmd[g] = 0.0;
    f->capped[g] = f->locked[g] = f->limited[g] = 0;
    bx[g] = by[g] = 0.0;
  }
}

/* Rotation: the nose wheel is off the ground, the mains carry its load. */
static void nose_up(double fz[TS_GEAR_COUNT])
{
  fz[TS_GEAR_LEFT] += 0.5 * fz[TS_GEAR_NOSE];
  fz[TS_GEAR_RIGHT] += 0.5 * fz[TS_GEAR_NOSE];
  fz[TS_GEAR_NOSE] = 0.0;
}

void ts_dynamics_forces_x(const ts_model *m, const ts_state *s, const ts_extra *x, ts_forces *f)
{
  const double delta = x->delta;
  const ts_aircraft *ac = &m->ac;
  const double v = hypot(s->vx, s->vy);
  f->delta = ts_steer_angle(m, s->t, delta);
  f->delta_cmd = m->ctl.steer_law ? ts_steer_command(m, s->t, v) : f->delta;
  f->air = ts_wind_air(m, s);
  f->theta = x->theta;
  f->gamma = x->gamma;
  f->h = x->h;
  const double aw = x->theta - x->gamma;                 /* pitch above the flight path */
  f->aero = ts_aero_pitched(m, &f->air, s->r, ts_schedule_eval(&m->ctl.rudder, s->t), aw);
  f->rotating = m->ctl.rotate_speed > 0.0 && x->theta < m->ac.pitch_max
             && (x->theta > 0.0 || f->air.speed >= m->ctl.rotate_speed);

  const double va = f->air.speed, q = 0.5 * m->rho * va * va;
  f->thrust_left = ts_thrust_failed(m, 0, s->t, ts_thrust_engine(m, ts_schedule_eval(&m->ctl.throttle_left, s->t), va), q);
  f->thrust_right = ts_thrust_failed(m, 1, s->t, ts_thrust_engine(m, ts_schedule_eval(&m->ctl.throttle_right, s->t), va), q);
  f->thrust_reverse = 2.0 * ts_thrust_reverse(m, ts_schedule_eval(&m->ctl.reverse, s->t), v);
  f->drag_runway = ts_runway_contaminant_drag(m, v);
  /* RC2: thrust along the body axis, pitched by aw above the path; its normal part unloads the gear */
  const double ca = aw == 0.0 ? 1.0 : cos(aw), sa = aw == 0.0 ? 0.0 : sin(aw);
  const double lift_g = f->aero.lift + (f->thrust_left + f->thrust_right) * sa;
  const double weight = m->mass * m->env.gravity;
  f->lift_excess = lift_g - weight * (x->gamma == 0.0 ? 1.0 : cos(x->gamma));
  f->airborne = x->h > 0.0 || (x->theta > 0.0 && f->lift_excess > 0.0);
  if (f->airborne)
    f->drag_runway = 0.0;                                /* no spray off the runway in the air */

  gear_inputs gi;
  gi.rx = v > 0.0 ? -f->drag_runway * s->vx / v : 0.0;
  gi.ry = v > 0.0 ? -f->drag_runway * s->vy / v : 0.0;
  gi.fx_fixed = (f->thrust_left + f->thrust_right) * ca - f->thrust_reverse + f->aero.fx + gi.rx;
  const ts_runway_condition rwy = m->env.runway;
  const ts_surface nose_sf = ts_runway_surface(rwy, m->env.friction, m->temperature, v, ac->nose_pressure);
  const ts_surface main_sf = ts_runway_surface(rwy, m->env.friction, m->temperature, v, ac->main_pressure);
  const int antiskid = v > ac->antiskid_speed_min;
  for (int g = 0; g < TS_GEAR_COUNT; g++) {
    const ts_gear_id id = (ts_gear_id)g;
    const int nose = id == TS_GEAR_NOSE;
    double u, vl, uw;
    ts_gear_velocity(m, id, s, &u, &vl);
    if (nose && m->ctl.nws_off)
      f->delta = u > 0.0 || vl != 0.0 ? atan2(vl, fabs(u)) : 0.0; /* castering: along the contact velocity (N5) */
    const double wheel = ts_gear_wheel_angle(id, f->delta);
    f->alpha[g] = ts_gear_slip(wheel, u, vl, m->solver.slip_speed_min, &uw);
    gi.c[g] = cos(wheel);
    gi.sn[g] = sin(wheel);
    ts_wheel_in *in = &gi.in[g];
    in->law = m->tyres;
    in->fit = nose ? &ac->nose_fit : &ac->main_fit;
    in->n = nose ? ac->nose_tyres : ac->main_tyres;
    in->alpha = f->alpha[g];
    in->u = uw;
    in->mu_roll = m->env.rolling_resistance;
    in->eps = m->solver.roll_speed_eps;
    in->antiskid = antiskid;
    in->surf = nose ? nose_sf : main_sf;
    in->brake = 0.0;
    f->slide[g] = in->surf.slide;
    f->planing[g] = in->surf.planing;
  }
  gi.pedal[TS_GEAR_NOSE] = 0.0;
  gi.pedal[TS_GEAR_LEFT] = ts_brake_pedal(ac, ts_schedule_eval(&m->ctl.brake_left, s->t));
  gi.pedal[TS_GEAR_RIGHT] = ts_brake_pedal(ac, ts_schedule_eval(&m->ctl.brake_right, s->t));
  double pressure;
  gi.ab_on = f->autobrake = ts_brake_autobrake(m, s->t, &gi.ab_decel, &pressure);
  gi.ab_force = pressure * ts_brake_force_max(ac);

  double bx[TS_GEAR_COUNT], by[TS_GEAR_COUNT]; /* gear forces in body axes */
  double gx, gy;
  if (f->airborne) {
    no_gear(f, bx, by);
    gx = gy = 0.0;
  } else if (!m->load_transfer) {
    ts_gear_loads(m, lift_g, f->fz);
    if (x->theta > 0.0)
      nose_up(f->fz);
    for (int g = 0; g < TS_GEAR_COUNT; g++)
      gi.in[g].fz_lock = f->fz[g];
    gear_forces(m, &gi, f->fz, f, bx, by, &gx, &gy);
  } else {
    /* L4: loads and tyre forces form an algebraic loop; two evaluations give a secant step, the
     * third the forces at the resolved loads */
    const double thrust = (f->thrust_left + f->thrust_right) * ca - f->thrust_reverse;
    double g0x, g0y, g1x, g1y;
    ts_loads_transfer(m, lift_g, thrust, 0.0, 0.0, f->fz);
    if (x->theta > 0.0)
      nose_up(f->fz);
    /* the lock test sees these loads, not those its own forces transfer: no on-off loop (T2) */
    for (int g = 0; g < TS_GEAR_COUNT; g++)
      gi.in[g].fz_lock = f->fz[g];
    gear_forces(m, &gi, f->fz, f, bx, by, &g0x, &g0y);
    ts_loads_transfer(m, lift_g, thrust, g0x, g0y, f->fz);
    if (x->theta > 0.0)
      nose_up(f->fz);
    gear_forces(m, &gi, f->fz, f, bx, by, &g1x, &g1y);
    ts_loads_transfer(m, lift_g, thrust, secant(g0x, g1x), secant(g0y, g1y), f->fz);
    if (x->theta > 0.0)
      nose_up(f->fz);
    gear_forces(m, &gi, f->fz, f, bx, by, &gx, &gy);
  }

  f->sum_fx = (f->thrust_left + f->thrust_right) * ca + f->aero.fx
            + bx[TS_GEAR_NOSE] + (bx[TS_GEAR_LEFT] + bx[TS_GEAR_RIGHT]) - f->thrust_reverse + gi.rx;
  if (x->gamma != 0.0)
    f->sum_fx -= weight * sin(x->gamma);                 /* RC3: climbing, along the path */
  f->sum_fy = f->aero.fy + by[TS_GEAR_NOSE] + (by[TS_GEAR_LEFT] + by[TS_GEAR_RIGHT]) + gi.ry;
  /* Mz = sum(x_i Fy_i - y_i Fx_i); engines at y = -lyE (left) and +lyE (right), reverse symmetric;
   * the contaminant drag acts along the velocity through the CG (no moment, docs/model.md R6) */
  f->sum_mz = m->lxn * by[TS_GEAR_NOSE]
            - m->lxm * (by[TS_GEAR_LEFT] + by[TS_GEAR_RIGHT])
            + m->lym * (bx[TS_GEAR_LEFT] - bx[TS_GEAR_RIGHT])
            + m->lye * (f->thrust_left - f->thrust_right);
  if (m->lateral_aero)
    f->sum_mz += f->aero.mz;
}

ts_state_rate ts_dynamics_rate(const ts_model *m, const ts_state *s, const ts_forces *f)
{
  const double c = cos(s->psi), sn = sin(s->psi);
  ts_state_rate d;
  const double vh = f->gamma == 0.0 ? s->vx : s->vx * cos(f->gamma);   /* horizontal part */
  d.x = vh * c - s->vy * sn;
  d.y = vh * sn + s->vy * c;
  d.psi = s->r;
  d.vx = f->sum_fx / m->mass + s->vy * s->r;
  d.vy = f->sum_fy / m->mass - s->vx * s->r;
  d.r = f->sum_mz / m->izz;
  d.delta = m->ctl.steer_law ? ts_steer_slew(m, f->delta_cmd, f->delta) : 0.0;
  /* RC1: pitch at the rotation rate to pitch_max; RC3-RC4: flight path and height once airborne */
  d.theta = f->rotating ? m->ctl.pitch_rate : 0.0;
  d.gamma = f->airborne && s->vx > 1.0 ? f->lift_excess / (m->mass * s->vx) : 0.0;
  d.h = f->airborne ? s->vx * sin(f->gamma) : 0.0;
  return d;
}
