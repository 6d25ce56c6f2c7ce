/* tsv_charts.h: telemetry strip charts in the frame: one small chart per channel, the whole run
 * from start to end, with its axis, ticks, unit, the current value and a moving "now" cursor. */
#ifndef TSV_CHARTS_H
#define TSV_CHARTS_H

#include "ts_fields.h"
#include "ts_trajectory.h"
#include "tsv_scene.h"

/* A channel is a row of the sample's field table that has a chart name (ts_fields.h). */
typedef ts_field_id tsv_channel;

#define TSV_CHART_MAX 8
#define TSV_CHART_POINTS 240
#define TSV_CHART_CASES 6

/* Value of channel c at sample s in its display unit (deg, deg/s, m/s, forces in kN; aviation:
 * speeds in kt), and that unit's name. */
double tsv_channel_display(tsv_channel c, const ts_sample *s, int aviation_units);
const char *tsv_channel_unit(tsv_channel c, int aviation_units);

typedef struct tsv_charts {
  int n;                                  /* channels */
  tsv_channel ch[TSV_CHART_MAX];
  int ncases;                             /* trajectories drawn in each chart (compare mode: several) */
  int aviation_units;                     /* speeds in kt instead of m/s */
  tsv_rgba case_color[TSV_CHART_CASES];   /* line colours when ncases > 1 */
  int case_points[TSV_CHART_CASES];       /* points up to each trajectory's end (a case that ends early) */
  double t0, t1;                          /* [s] time axis */
  double w0, w1;                          /* [s] the rendered window, marked on the axis; w1 <= w0: none */
  double lo[TSV_CHART_MAX], hi[TSV_CHART_MAX];
  int npts;
  double pt[TSV_CHART_CASES][TSV_CHART_MAX][TSV_CHART_POINTS]; /* values at t0 + k (t1 - t0) / (npts - 1) */
} tsv_charts;

/* The smallest axis span of channel c in its display unit (so that noise never fills an axis). */
double tsv_channel_min_span(tsv_channel c, int aviation_units);

/* Samples the channels over [t0, t1] from each of ntr trajectories once per run (colors: one per
 * trajectory, used when ntr > 1; may be NULL for one). */
void tsv_charts_init(tsv_charts *c, const tsv_channel *ch, int n, const ts_trajectory *const *tr, int ntr,
                     const tsv_rgba *colors, double t0, double t1, int aviation_units);

/* The ticks of an axis from lo to hi (lo < hi): multiples of a 1-2-5 step (about a 3.5th of the
 * span, smaller when that leaves fewer than two inside the range) from lo to hi, at most
 * TSV_CHART_TICKS; their count (at least 2), the step in *step. */
#define TSV_CHART_TICKS 8
int tsv_chart_ticks(double lo, double hi, double *step, double *ticks);

/* Draws the charts into the screen box x0..x1, y0..y1 [px] with the cursor at time t; the current
 * value (of the first trajectory, when there is only one) is printed in each title. */
void tsv_charts_draw(tsv_scene *sc, const tsv_charts *c, const ts_trajectory *tr, double t, double x0, double y0,
                     double x1, double y1, double fs);

#endif
