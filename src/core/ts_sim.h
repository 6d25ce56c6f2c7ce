/* ts_sim.h: time integration of a ts_model with GSL odeiv2 (embedded Runge-Kutta Prince-Dormand
 * 8(9), error-controlled), yielding samples at the model's fixed output rate.
 *
 * Integration is split at every control-schedule breakpoint so that kinks in delta(t) and
 * throttle(t) never fall inside a step; the samples therefore do not depend on the output rate
 * beyond the solver tolerance. A run that comes to a stop latches at rest (velocities exactly 0)
 * until the thrust exceeds the rolling breakaway force. With a [pilot] (m->pilot), the sim works on a copy
 * of the model whose steering, thrust and brake schedules the pilot sets, constant between its looks
 * (integration is split at each look).
 *
 *   ts_sim sim;
 *   if (ts_sim_init(&sim, &model) != 0) ...;   // allocates the GSL driver (and a piloted model copy), the only allocations
 *   ts_sample smp;
 *   while (ts_sim_next(&sim, &smp) == TS_SIM_SAMPLE) consume(&smp);
 *   ts_sim_free(&sim);
 */
#ifndef TS_SIM_H
#define TS_SIM_H

#include <stddef.h>

#include "ts_dynamics.h"
#include "ts_model.h"

typedef enum ts_sim_status {
  TS_SIM_SAMPLE = 0,   /* *out holds the next sample */
  TS_SIM_DONE = 1,     /* all samples up to the duration were produced */
  TS_SIM_ERROR = -1    /* the integrator failed; ts_sim_error() says why */
} ts_sim_status;

typedef struct ts_sim {
  const ts_model *m;
  void *driver;        /* gsl_odeiv2_driver *, opaque to keep GSL out of the public header */
  void *system;        /* gsl_odeiv2_system * */
  ts_state state;
  ts_extra x;          /* the slewed nose-wheel angle, pitch, flight-path angle, height */
  size_t index, count; /* next sample index, total samples (duration * rate + 1) */
  int at_rest;
  int gsl_status;
  void *piloted;       /* ts_model *, a copy whose controls a [pilot] sets at each look (ts_pilot.h) */
  double pilot_next;   /* [s] time of the pilot's next look */
  double pilot_mem[2]; /* ts_pilot_memory: progress [m], last nose-wheel command [rad] */
} ts_sim;

/* Returns 0, or -1 when the GSL driver cannot be allocated. */
int ts_sim_init(ts_sim *sim, const ts_model *m);
ts_sim_status ts_sim_next(ts_sim *sim, ts_sample *out);
void ts_sim_free(ts_sim *sim);

/* Number of samples the model produces: those at k / rate for k = 0 .. floor(duration * rate),
 * and one more at exactly `duration` when it is not on that grid (a shorter final step). */
size_t ts_sim_sample_count(const ts_model *m);

/* Time [s] of sample k (0 <= k < ts_sim_sample_count). */
double ts_sim_sample_time(const ts_model *m, size_t k);

/* Human-readable reason for TS_SIM_ERROR. */
const char *ts_sim_error(const ts_sim *sim);

/* The sample (state plus derived quantities) of model m at state s, with the nose wheel where it
 * is commanded and the aircraft unrotated on the ground (the extra states at zero). */
void ts_sim_sample_at(const ts_model *m, const ts_state *s, int at_rest, ts_sample *out);

/* The same with the integrator's extra states (the slewed nose wheel, pitch, path angle, height). */
void ts_sim_sample_x(const ts_model *m, const ts_state *s, const ts_extra *x, int at_rest, ts_sample *out);

#endif
