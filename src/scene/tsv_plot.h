/* tsv_plot.h: a line plot as a scene in pixels (for the renderer, then PNG): axes with 1-2-5 ticks
 * and their values, a grid, axis titles with units, one labelled line per series and a legend. */
#ifndef TSV_PLOT_H
#define TSV_PLOT_H

#include "tsv_scene.h"

#define TSV_PLOT_SERIES 6

typedef struct tsv_series {
  const double *x, *y;
  int n;
  tsv_rgba color;
  const char *label;
} tsv_series;

/* A shaded band between lo and hi over x (a spread: min to max, or percentiles), under the lines. */
typedef struct tsv_band {
  const double *x, *lo, *hi;
  int n;
  tsv_rgba color;            /* usually translucent */
  const char *label;         /* in the legend, or NULL */
} tsv_band;

#define TSV_PLOT_BANDS 2

typedef struct tsv_plot {
  const char *title, *xlabel, *ylabel;
  tsv_series s[TSV_PLOT_SERIES];
  int ns;
  int equal_aspect;          /* 1: one unit the same length on both axes (trajectories) */
  tsv_band b[TSV_PLOT_BANDS];
  int nb;
  int markers;               /* 1: a dot at each point of the lines (few points, as in a sweep) */
} tsv_plot;

/* Fills sc (cleared first) with the plot on a w x h white canvas. */
void tsv_plot_build(tsv_scene *sc, const tsv_plot *p, int w, int h);

/* Data range of all series, padded to whole ticks: lo, hi and the tick step. */
void tsv_plot_axis(double lo, double hi, double *a0, double *a1, double *step);

#endif
