#include "ts_sim.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include "ts_alloc.h"
#include "ts_brake.h"
#include "ts_dynamics.h"
#include "ts_excursion.h"
#include "ts_gear.h"
#include "ts_loads.h"
#include "ts_pilot.h"
#include "ts_runway.h"
#include "ts_steer.h"
#include "ts_thrust.h"
#include "ts_tyre.h"

enum { NY = 10 };

static void state_to_y(const ts_state *s, const ts_extra *x, double y[NY])
{
  y[0] = s->x; y[1] = s->y; y[2] = s->psi; y[3] = s->vx; y[4] = s->vy; y[5] = s->r;
  y[6] = x->delta; y[7] = x->theta; y[8] = x->gamma; y[9] = x->h;
}

static ts_extra y_to_extra(const double y[NY])
{
  ts_extra x = { y[6], y[7], y[8], y[9] };
  return x;
}

static ts_state y_to_state(double t, const double y[NY])
{
  ts_state s = { t, y[0], y[1], y[2], y[3], y[4], y[5] };
  return s;
}

static int rhs(double t, const double y[], double dydt[], void *params)
{
  const ts_model *m = params;
  const ts_state s = y_to_state(t, y);
  ts_forces f;
  const ts_extra x = y_to_extra(y);
  ts_dynamics_forces_x(m, &s, &x, &f);
  const ts_state_rate d = ts_dynamics_rate(m, &s, &f);
  dydt[0] = d.x; dydt[1] = d.y; dydt[2] = d.psi; dydt[3] = d.vx; dydt[4] = d.vy; dydt[5] = d.r;
  /* 0 unless the nose wheel slews, the aircraft rotates or flies: the step control sees no change */
  dydt[6] = d.delta; dydt[7] = d.theta; dydt[8] = d.gamma; dydt[9] = d.h;
  return GSL_SUCCESS;
}

/* Samples on the rate's grid k / rate up to the duration, plus one at the duration itself when it
 * falls between two grid points, so that the run always ends exactly at `duration`. */
static size_t grid_samples(const ts_model *m) { return (size_t)floor(m->duration * m->sample_rate + 1e-9) + 1; }

static int ends_off_grid(const ts_model *m)
{
  return m->duration * m->sample_rate - (double)(grid_samples(m) - 1) > 1e-9;
}

size_t ts_sim_sample_count(const ts_model *m) { return grid_samples(m) + (ends_off_grid(m) ? 1 : 0); }

double ts_sim_sample_time(const ts_model *m, size_t k)
{
  if (k + 1 >= ts_sim_sample_count(m) && ends_off_grid(m))
    return m->duration;
  return (double)k / m->sample_rate;
}

/* [N] what the brakes can hold at standstill at time t: each main gear's demand, up to the peak
 * friction at its static load (the anti-skid is off at rest). */
static double brake_hold(const ts_model *m, double t)
{
  double left, right;
  ts_brake_demand_at_rest(m, t, &left, &right);
  if (left <= 0.0 && right <= 0.0)
    return 0.0;
  double fz[TS_GEAR_COUNT];
  ts_gear_loads(m, 0.0, fz);
  const ts_surface sf = ts_runway_surface(m->env.runway, m->env.friction, m->temperature, 0.0, m->ac.main_pressure);
  return fmin(left, sf.mu_peak * fz[TS_GEAR_LEFT]) + fmin(right, sf.mu_peak * fz[TS_GEAR_RIGHT]);
}

/* Static thrust exceeds what rolling friction and the brakes can hold: the aircraft starts (or
 * keeps) moving. */
static int thrust_breaks_away(const ts_model *m, double t)
{
  const double thrust = ts_thrust_failed(m, 0, t, ts_thrust_engine(m, ts_schedule_eval(&m->ctl.throttle_left, t), 0.0), 0.0)
                      + ts_thrust_failed(m, 1, t, ts_thrust_engine(m, ts_schedule_eval(&m->ctl.throttle_right, t), 0.0), 0.0)
                      - 2.0 * ts_thrust_reverse(m, ts_schedule_eval(&m->ctl.reverse, t), 0.0);
  return fabs(thrust) > m->env.rolling_resistance * m->mass * m->env.gravity + brake_hold(m, t);
}

static int comes_to_rest(const ts_model *m, const ts_state *s)
{
  const double arm = fmax(m->lxn, fmax(m->lxm, m->lym));
  return hypot(s->vx, s->vy) < m->solver.rest_speed && fabs(s->r) * arm < m->solver.rest_speed
      && !thrust_breaks_away(m, s->t);
}

/* The pilot's look at state s: its commands become the copy's constant control schedules. */
static void pilot_look(ts_sim *sim, const ts_state *s)
{
  ts_model *pm = sim->piloted;
  ts_pilot_memory mem = { sim->pilot_mem[0], sim->pilot_mem[1] };
  const double dt = s->t > 0.0 ? 1.0 / pm->pilot->rate : 0.0;
  ts_pilot_cmd cmd;
  ts_pilot_look(pm, pm->pilot, s, dt, &mem, &cmd);
  sim->pilot_mem[0] = mem.progress;
  sim->pilot_mem[1] = mem.delta;
  if (pm->pilot->steer_with == TS_STEER_WITH_TILLER)
    ts_schedule_constant(&pm->ctl.tiller, cmd.tiller);
  else
    ts_schedule_constant(&pm->ctl.steering, cmd.delta);
  ts_schedule_constant(&pm->ctl.throttle_left, cmd.throttle);
  ts_schedule_constant(&pm->ctl.throttle_right, cmd.throttle);
  ts_schedule_constant(&pm->ctl.brake_left, cmd.brake);
  ts_schedule_constant(&pm->ctl.brake_right, cmd.brake);
  sim->pilot_next = s->t + 1.0 / pm->pilot->rate;
}

int ts_sim_init(ts_sim *sim, const ts_model *m)
{
  memset(sim, 0, sizeof *sim);
  if (m->pilot) {
    ts_model *pm = ts_malloc(sizeof *pm);
    if (!pm)
      return -1;
    *pm = *m;
    if (m->pilot->steer_with == TS_STEER_WITH_TILLER && !m->ctl.nws_off) {
      pm->ctl.steer_law = 1;     /* the pilot's handwheel goes through N1-N3 (P6) */
      pm->ctl.steer_tiller = 1;
    }
    sim->piloted = pm;
    m = pm;
  }
  sim->m = m;
  gsl_odeiv2_system *sys = ts_malloc(sizeof *sys);
  if (!sys)
    return -1;
  sys->function = rhs;
  sys->jacobian = NULL;
  sys->dimension = NY;
  sys->params = (void *)m;
  gsl_odeiv2_driver *d = gsl_odeiv2_driver_alloc_y_new(sys, gsl_odeiv2_step_rk8pd, 1e-3,
                                                       m->solver.abs_tol, m->solver.rel_tol);
  if (!d) {
    ts_free(sys);
    ts_free(sim->piloted);
    sim->piloted = NULL;
    return -1;
  }
  sim->system = sys;
  sim->driver = d;
  sim->state = m->initial;
  sim->state.t = 0.0;
  if (sim->piloted)
    pilot_look(sim, &sim->state);   /* first, so that the wheel starts at the pilot's first command */
  sim->x.delta = m->ctl.steer_law ? ts_steer_command(m, 0.0, hypot(m->initial.vx, m->initial.vy)) : 0.0;
  sim->count = ts_sim_sample_count(m);
  return 0;
}

void ts_sim_free(ts_sim *sim)
{
  if (sim->driver)
    gsl_odeiv2_driver_free(sim->driver);
  ts_free(sim->system);
  ts_free(sim->piloted);
  sim->piloted = NULL;
  sim->driver = NULL;
  sim->system = NULL;
}

const char *ts_sim_error(const ts_sim *sim)
{
  if (sim->gsl_status == GSL_SUCCESS)
    return "state became non-finite";
  return gsl_strerror(sim->gsl_status);
}

/* Integrates from sim->state.t to t_end, stopping at every schedule breakpoint on the way. */
static int advance(ts_sim *sim, double t_end)
{
  const ts_model *m = sim->m;
  double y[NY];
  state_to_y(&sim->state, &sim->x, y);
  double t = sim->state.t;
  while (t < t_end) {
    if (sim->piloted && t >= sim->pilot_next - 1e-9) {
      const ts_state now = y_to_state(t, y);
      pilot_look(sim, &now);
    }
    double stop = ts_schedule_next_break(&m->ctl.steering, t, t_end);
    if (sim->piloted)
      stop = fmin(stop, sim->pilot_next);
    stop = fmin(stop, ts_schedule_next_break(&m->ctl.throttle_left, t, t_end));
    stop = fmin(stop, ts_schedule_next_break(&m->ctl.throttle_right, t, t_end));
    stop = fmin(stop, ts_schedule_next_break(&m->ctl.brake_left, t, t_end));
    stop = fmin(stop, ts_schedule_next_break(&m->ctl.brake_right, t, t_end));
    stop = fmin(stop, ts_schedule_next_break(&m->ctl.reverse, t, t_end));
    stop = fmin(stop, ts_brake_next_break(m, t, t_end));
    stop = fmin(stop, ts_schedule_next_break(&m->ctl.rudder, t, t_end));
    stop = fmin(stop, ts_schedule_next_break(&m->ctl.tiller, t, t_end));
    stop = fmin(stop, ts_schedule_next_break(&m->ctl.pedals, t, t_end));
    stop = fmin(stop, ts_schedule_next_break(&m->env.gust, t, t_end));
    for (int e = 0; e < 2; e++)
      if (m->ctl.engine_failure[e] > t && m->ctl.engine_failure[e] < stop)
        stop = m->ctl.engine_failure[e];
    int st = gsl_odeiv2_driver_apply(sim->driver, &t, stop, y);
    if (st != GSL_SUCCESS) {
      sim->gsl_status = st;
      return -1;
    }
    t = stop; /* the driver lands on stop exactly; keep the breakpoint bit-exact */
  }
  sim->state = y_to_state(t_end, y);
  sim->x = y_to_extra(y);
  for (int i = 0; i < NY; i++)
    if (!isfinite(y[i]))
      return -1;
  return 0;
}

ts_sim_status ts_sim_next(ts_sim *sim, ts_sample *out)
{
  const ts_model *m = sim->m;
  if (sim->index >= sim->count)
    return TS_SIM_DONE;
  const double t = ts_sim_sample_time(m, sim->index);

  if (sim->index > 0) {
    if (sim->at_rest && sim->piloted) {
      sim->state.t = t;
      pilot_look(sim, &sim->state);
    }
    if (sim->at_rest && thrust_breaks_away(m, sim->state.t)) {
      sim->at_rest = 0;
      gsl_odeiv2_driver_reset(sim->driver);
    }
    if (sim->at_rest)
      sim->state.t = t;
    else if (advance(sim, t) != 0)
      return TS_SIM_ERROR;
  }
  if (!sim->at_rest && comes_to_rest(m, &sim->state)) {
    sim->at_rest = 1;
    sim->state.vx = sim->state.vy = sim->state.r = 0.0;
  }
  ts_sim_sample_x(m, &sim->state, &sim->x, sim->at_rest, out);
  sim->index++;
  return TS_SIM_SAMPLE;
}

/* At rest the brakes (static friction) hold the net thrust: the mains carry it equally, and the
 * loads are those of the held aircraft. Static friction is not otherwise resolved. */
static void hold_at_rest(const ts_model *m, ts_forces *f)
{
  const double net = f->thrust_left + f->thrust_right - f->thrust_reverse;
  if (net == 0.0)
    return;
  for (int g = TS_GEAR_LEFT; g <= TS_GEAR_RIGHT; g++) {
    f->fx[g] = -0.5 * net;
    f->brake[g] = fmin(0.5 * fabs(net), f->brake_cmd[g]);   /* static rolling friction holds the rest */
  }
  if (m->load_transfer)
    ts_loads_transfer(m, f->aero.lift, net, -net, 0.0, f->fz);
}

void ts_sim_sample_at(const ts_model *m, const ts_state *s, int at_rest, ts_sample *out)
{
  const ts_extra x = { ts_steer_command(m, s->t, hypot(s->vx, s->vy)), 0.0, 0.0, 0.0 };
  ts_sim_sample_x(m, s, &x, at_rest, out);
}

void ts_sim_sample_x(const ts_model *m, const ts_state *s, const ts_extra *x, int at_rest, ts_sample *out)
{
  ts_forces f;
  ts_dynamics_forces_x(m, s, x, &f);
  if (at_rest)
    hold_at_rest(m, &f);
  out->s = *s;
  out->delta = f.delta;
  for (int g = 0; g < TS_GEAR_COUNT; g++) {
    out->alpha[g] = f.alpha[g];
    out->fx[g] = f.fx[g];
    out->fy[g] = f.fy[g];
    out->fz[g] = f.fz[g];
    ts_gear_velocity(m, (ts_gear_id)g, s, &out->gear_u[g], &out->gear_v[g]);
    out->brake[g] = f.brake[g];
    out->brake_cmd[g] = f.brake_cmd[g];
    out->mu_x[g] = f.mu_x[g];
    out->mu_y[g] = f.mu_y[g];
    out->use[g] = ts_tyre_use(f.fx[g], f.fy[g], f.fz[g], f.mu_x[g], f.mu_y[g], &out->flim[g]);
    out->at_limit[g] = f.limited[g] || out->use[g] >= 1.0 - 1e-9;
    out->planing[g] = f.planing[g];
    /* quasi-static slip (T4): locked 1, anti-skid-limited its target, else where mu_x(s) gives the
     * force transmitted */
    if (at_rest || f.fz[g] <= 0.0)
      out->slip[g] = 0.0;
    else if (f.locked[g])
      out->slip[g] = 1.0;
    else if (f.brake[g] <= 0.0)
      out->slip[g] = 0.0;
    else if (f.capped[g])
      out->slip[g] = m->ac.antiskid_slip;
    else {
      const ts_burckhardt b = ts_tyre_burckhardt(f.slide[g], TS_TYRE_SLIP_PEAK);
      out->slip[g] = ts_tyre_slip_for(&b, f.brake[g] / (f.mu_x[g] * f.fz[g]));
    }
  }
  out->drag = f.aero.drag;
  out->lift = f.aero.lift;
  out->thrust_left = f.thrust_left;
  out->thrust_right = f.thrust_right;
  out->throttle_left = ts_schedule_eval(&m->ctl.throttle_left, s->t);
  out->throttle_right = ts_schedule_eval(&m->ctl.throttle_right, s->t);
  out->thrust_reverse = f.thrust_reverse;
  out->drag_runway = f.drag_runway;
  /* along the path: -dV/dt = -(vx dvx/dt + vy dvy/dt) / V (the transport terms cancel) */
  const ts_state_rate d = ts_dynamics_rate(m, s, &f);
  const double v = hypot(s->vx, s->vy);
  out->decel = at_rest ? 0.0 : v > 1e-9 ? -(s->vx * d.vx + s->vy * d.vy) / v : -d.vx;
  out->autobrake = f.autobrake ? 1.0 : 0.0;
  out->rudder = f.aero.rudder;
  out->beta = f.air.beta;
  out->airspeed = f.air.speed;
  out->delta_cmd = f.delta_cmd;
  out->headwind = f.air.headwind;
  out->crosswind = f.air.crosswind;
  out->aero_side = f.aero.side;
  out->aero_mz = f.aero.mz;
  out->tiller = ts_schedule_eval(&m->ctl.tiller, s->t);
  out->pedals = ts_schedule_eval(&m->ctl.pedals, s->t);
  out->engine_out_left = ts_thrust_engine_out(m, 0, s->t) ? 1.0 : 0.0;
  out->engine_out_right = ts_thrust_engine_out(m, 1, s->t) ? 1.0 : 0.0;
  out->height = f.h;
  out->pitch = f.theta;
  out->gamma = f.gamma;
  out->airborne = f.airborne ? 1.0 : 0.0;
  /* from the initial track: the line through the start along the initial ground velocity */
  const ts_state *s0 = &m->initial;
  const double chi = s0->psi + (hypot(s0->vx, s0->vy) > 0.0 ? atan2(s0->vy, s0->vx) : 0.0);
  out->lateral_dev = -(s->x - s0->x) * sin(chi) + (s->y - s0->y) * cos(chi);
  out->at_rest = at_rest;
  ts_excursion_sample(m, s, out);
}
