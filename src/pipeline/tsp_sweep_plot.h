/* tsp_sweep_plot.h: figures of a sweep's results.csv (tsp_sweep_merge): a metric against one
 * varied value, with its spread over the cases at each value (min, median, max, and the 5th and
 * 95th percentiles where a value has 20 cases or more: Monte Carlo), or over two
 * values as a heat map of the median. A metric whose values are all 0 or 1 (a flag, such as
 * final.at_rest) is shown as the probability that it is 1 (the mean). Failed cases (an error)
 * and empty cells are left out. */
#ifndef TSP_SWEEP_PLOT_H
#define TSP_SWEEP_PLOT_H

#include <stddef.h>

#include "tsr_context.h"

/* A results.csv read whole. */
typedef struct tsp_table {
  int ncols;
  long nrows;
  char **cell;        /* nrows x ncols, row-major, after the header */
  char **head;        /* ncols names */
  char *text;         /* storage */
} tsp_table;

/* Reads path (RFC 4180 fields). Returns 0, or -1 with the reason. Free with tsp_table_free. */
int tsp_table_load(const char *path, tsp_table *t, char *err, size_t cap);
void tsp_table_free(tsp_table *t);

/* The column named key, or key followed by '_' and a unit ("aircraft.mass" finds
 * "aircraft.mass_kg"). -1 when there is none. */
int tsp_table_column(const tsp_table *t, const char *key);

/* The spread of the metric over the distinct values of column xc (increasing), for rows without
 * an error: n values into x, lo (min), mid (median), hi (max), and when p05 and p95 are given
 * the 5th and 95th percentiles (linear between order statistics: h = (k - 1) p); a flag metric
 * gives its mean in all. *count gets the most cases at one value. Returns the count of distinct
 * values (at most cap), or -1 when the metric column holds text that is not a number. *flag
 * tells whether it was a flag. */
int tsp_sweep_spread(const tsp_table *t, int xc, int mc, double *x, double *lo, double *mid, double *hi, double *p05,
                     double *p95, int cap, int *flag, long *count);

typedef struct tsp_sweep_plot_options {
  const char *x, *y, *metric;   /* column keys; y NULL: a line plot */
  const char *dir;              /* made (mkdir -p) once the input is checked; may be NULL */
  const char *png;              /* output file */
  int w, h;
  tsr_backend backend;
} tsp_sweep_plot_options;

/* The figure of o from the table into o->png. Returns 0, -1 runtime failure, -2 bad input (an
 * unknown column, nothing to plot), with the reason in err. */
int tsp_sweep_plot(const tsp_table *t, const tsp_sweep_plot_options *o, char *err, size_t cap);

#endif
