/* ts_schedule.h: piecewise-linear schedule of a control against time, held constant before the
 * first and after the last point. Fixed capacity so that a model needs no allocation. */
#ifndef TS_SCHEDULE_H
#define TS_SCHEDULE_H

#define TS_SCHEDULE_MAX_POINTS 256

typedef struct ts_schedule {
  int n;                               /* number of points, >= 1 for a valid schedule */
  double t[TS_SCHEDULE_MAX_POINTS];    /* [s], strictly increasing */
  double v[TS_SCHEDULE_MAX_POINTS];    /* value, in the unit of the schedule's user */
} ts_schedule;

/* A one-point schedule holding value v. */
void ts_schedule_constant(ts_schedule *s, double v);

/* Value at time t. */
double ts_schedule_eval(const ts_schedule *s, double t);

/* Largest |value| over the schedule (piecewise-linear, so attained at a point). */
double ts_schedule_max_abs(const ts_schedule *s);

/* The first breakpoint strictly after t, or t_end when none lies in (t, t_end). */
double ts_schedule_next_break(const ts_schedule *s, double t, double t_end);

#endif
