/* tsp_sweep_plot.h: a sweep's results.csv as a figure. One axis: a line of the median over the
 * axis's values with the spread of the runs at each (min to max, and the 10th to 90th percentile
 * when every point has 10 runs or more). Two axes: a heat map of the median. A metric whose values
 * are all 0 or 1 is a flag (an excursion, say): its probability is plotted instead, in percent,
 * on a line with its 95 % Wilson score interval. Rows with an error are left out and counted. */
#ifndef TSP_SWEEP_PLOT_H
#define TSP_SWEEP_PLOT_H

#include <stddef.h>

#include "tsr_context.h"

/* The statistics of the runs at one point (one axis value, or one cell). */
typedef struct tsp_sweep_point {
  double x, y;                /* the axis values (y 0 with one axis) */
  int n;                      /* runs there */
  double min, p10, median, p90, max, mean;
  double lo95, hi95;          /* a flag's probability interval (Wilson score, 95 %), else NAN */
} tsp_sweep_point;

/* Groups n rows by (x, y) (y may be NULL) and summarises z at each point, in increasing x, then
 * y. flag: z is 0 or 1 everywhere. Percentiles interpolate linearly between order statistics
 * (Hyndman and Fan's type 7, as R's and NumPy's default). Returns the number of points written to
 * out (at most cap), or -1 when out of memory. */
int tsp_sweep_points(const double *x, const double *y, const double *z, int n, int flag, tsp_sweep_point *out,
                     int cap);

typedef struct tsp_sweep_plot_options {
  const char *results;        /* DIR/NAME/results.csv */
  const char *x, *y;          /* column names (the unit suffix may be left off: "aircraft.mass"); y may be NULL */
  const char *metric;         /* a column name */
  const char *out_dir;        /* NULL: the folder of results */
  int width, height;          /* pixels; 0: 1600 x 1000 */
  tsr_backend backend;
} tsp_sweep_plot_options;

typedef struct tsp_sweep_plot_counts {
  long plotted;               /* cases in the figure */
  long left_out;              /* cases with an error, or without a value of the metric */
} tsp_sweep_plot_counts;

/* Writes the figure as out_dir/METRIC_by_X[_and_Y].png and its path into path. Returns 0; -2 for
 * bad input (no such file or column, a value that is not a number, no rows left), with the reason
 * in err; -1 for a runtime failure. */
int tsp_sweep_plot(const tsp_sweep_plot_options *o, char *path, size_t pcap, tsp_sweep_plot_counts *counts, char *err,
                   size_t cap);

#endif
