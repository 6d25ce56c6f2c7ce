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

typedef struct tsv_plot {
  const char *title, *xlabel, *ylabel;
  tsv_series s[TSV_PLOT_SERIES];
  int ns;
  int equal_aspect;          /* 1: one unit the same length on both axes (trajectories) */
} tsv_plot;

/* Fills sc (cleared first) with the plot on a w x h white canvas. */
void tsv_plot_build(tsv_scene *sc, const tsv_plot *p, int w, int h);

/* Data range of all series, padded to whole ticks: lo, hi and the tick step. */
void tsv_plot_axis(double lo, double hi, double *a0, double *a1, double *step);

#endif
