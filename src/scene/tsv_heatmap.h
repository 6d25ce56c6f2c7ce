/* tsv_heatmap.h: a heat map as a scene in pixels: nx x ny cells coloured by value on a
 * perceptually ordered scale (dark blue low, yellow high; viridis' end points and three stops
 * between), the grid values as tick labels, a colour bar with the range, and a title. A cell
 * without a value (NAN: no case, or every case failed) is light grey. */
#ifndef TSV_HEATMAP_H
#define TSV_HEATMAP_H

#include "tsv_scene.h"

typedef struct tsv_heatmap {
  const char *title, *xlabel, *ylabel, *zlabel;
  int nx, ny;
  const double *x, *y;       /* the grid values, increasing: nx and ny of them */
  const double *z;           /* z[j * nx + i] at (x[i], y[j]); NAN: none */
} tsv_heatmap;

#define TSV_HEATMAP_NONE 0xe4e6e8ffu

/* The colour of t in [0, 1] (clamped) on the scale. */
tsv_rgba tsv_heatmap_color(double t);

/* Fills sc (cleared first) with the map on a w x h white canvas. */
void tsv_heatmap_build(tsv_scene *sc, const tsv_heatmap *hm, int w, int h);

#endif
