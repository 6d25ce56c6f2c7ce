/* tsv_heatmap.h: a heat map as a scene in pixels: a grid of cells over two axes, each cell
 * coloured by its value on a perceptual scale (viridis), the value printed where it fits, a
 * colour bar with ticks, axis titles and a title. Cells without a value are hatched grey. */
#ifndef TSV_HEATMAP_H
#define TSV_HEATMAP_H

#include "tsv_scene.h"

typedef struct tsv_heatmap {
  const char *title, *xlabel, *ylabel, *zlabel;
  const double *x, *y;         /* nx and ny axis values, increasing: the cells' centres */
  int nx, ny;
  const double *z;             /* nx * ny values, z[j * nx + i] at (x[i], y[j]); NAN = no value */
  double zmin, zmax;           /* the colour scale; zmin >= zmax: the values' own range */
  const char *zformat;         /* printf format of a cell's value, e.g. "%.3g" (NULL: "%.3g") */
  const char *const *xnames;   /* nx tick labels for an axis of texts (runway conditions), or NULL: x's values */
  const char *const *ynames;
} tsv_heatmap;

/* Fills sc (cleared first) with the heat map on a w x h white canvas. */
void tsv_heatmap_build(tsv_scene *sc, const tsv_heatmap *m, int w, int h);

/* The colour of t in [0, 1] on the viridis scale (clamped), opaque. */
tsv_rgba tsv_viridis(double t);

#endif
