/* ts_trajectory.h: the samples of a run kept in memory, for consumers that need the whole path
 * (cameras that frame it, trails) or values between samples (video frames at their own rate). */
#ifndef TS_TRAJECTORY_H
#define TS_TRAJECTORY_H

#include <stddef.h>

#include "ts_model.h"

typedef struct ts_trajectory {
  ts_sample *s;
  size_t n, cap;
} ts_trajectory;

/* Runs model m to its end into tr (emptied first). Returns 0, -1 when out of memory, or -2 when
 * the integrator fails. */
int ts_trajectory_simulate(const ts_model *m, ts_trajectory *tr);

/* Appends a sample; returns 0, or -1 when out of memory (the trajectory is unchanged). */
int ts_trajectory_push(ts_trajectory *tr, const ts_sample *smp);
void ts_trajectory_free(ts_trajectory *tr);

/* The sample at time t [s], interpolated linearly between the two neighbouring samples (every real
 * field, heading included: psi is continuous, never wrapped; flags come from the earlier sample,
 * at_rest only when both are). Clamped to the first and last sample. */
void ts_trajectory_at(const ts_trajectory *tr, double t, ts_sample *out);

/* Index of the last sample with time <= t (0 if t is before the first). */
size_t ts_trajectory_index(const ts_trajectory *tr, double t);

/* Bounding box of the CG path [m], earth axes. */
void ts_trajectory_bounds(const ts_trajectory *tr, double *xmin, double *xmax, double *ymin, double *ymax);

#endif
