/* tsv_ground.h: the ground drawn to scale: a 45 m runway with ICAO Annex 14 markings (simplified:
 * threshold stripes, designation numbers, dashed centre line, edge lines, touchdown-zone and
 * aiming-point marks, at both ends), grass or apron around it, and a faint metre grid. */
#ifndef TSV_GROUND_H
#define TSV_GROUND_H

#include "ts_model.h"
#include "tsv_scene.h"

#define TSV_RUNWAY_WIDTH 45.0

typedef struct tsv_runway {
  double n0, e0;      /* [m] threshold centre, north and east */
  double bearing;     /* [rad] runway direction, clockwise from north */
  double length;      /* [m] */
  int number;         /* designation of this end, 1..36 */
} tsv_runway;

/* The runway through start, along heading, its threshold `behind` metres back. */
void tsv_runway_place(tsv_runway *rw, const ts_state *start, double heading, double behind, double length);

/* Earth position of a point `along` metres down the runway and `right` metres right of the centre line. */
void tsv_runway_point(const tsv_runway *rw, double along, double right, double *north, double *east);

/* Runway, markings and grid (spacing `grid` m over the box n0..n1, e0..e1) into layer l. */
void tsv_ground_build(tsv_layer *l, const tsv_runway *rw, int apron, double grid, double n0, double n1, double e0,
                      double e1);

/* The designation numbers (world text), added per frame. */
void tsv_ground_texts(tsv_scene *sc, const tsv_runway *rw);

/* Colour the frame is cleared to. */
tsv_rgba tsv_ground_clear(int apron);

#endif
