/* tsv_pavement.h: an [airport]'s pavement drawn into the ground layer from its geometry
 * (ts_pavement.h): every pavement area in asphalt (ear-clipped, so fillets and other concave
 * outlines fill correctly), taxiway centrelines and edge lines in yellow (0.15 m, ICAO Annex 14),
 * holding positions as pattern A (two solid and two dashed yellow lines), obstacles in dark red.
 * A 45 m runway drawn as a centreline gets today's runway and markings (tsv_ground) placed on it;
 * other runways a dashed white centre line and white edges. World x = east (sim Y), y = north (sim X). */
#ifndef TSV_PAVEMENT_H
#define TSV_PAVEMENT_H

#include "ts_pavement.h"
#include "tsv_ground.h"
#include "tsv_scene.h"

/* Places rw on the first runway centreline of pv that is 45 m wide (TSV_RUNWAY_WIDTH): returns 1.
 * With a pavement but no such runway, moves rw out of any view (the generated runway is not part of
 * the airport) and returns 1. pv NULL: leaves rw and returns 0. */
int tsv_pavement_runway(tsv_runway *rw, const ts_pavement *pv);

/* Draws pv into l (before tsv_ground_build, which adds the grid and the placed runway on top).
 * pv NULL: nothing. */
void tsv_pavement_build(tsv_layer *l, const ts_pavement *pv);

/* Triangulates the simple polygon (x, y)[n] by ear clipping into tri (3 (n - 2) vertex indices).
 * Returns the number of triangles, n - 2, or -1 when n > 4096 or it is not simple. */
int tsv_pavement_triangulate(const double *x, const double *y, int n, int *tri);

#endif
