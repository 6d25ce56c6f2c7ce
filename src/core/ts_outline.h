/* ts_outline.h: an aircraft's plan-view silhouette, for drawing only: convex polygons in body
 * axes relative to the nose tip (x aft, y right, metres), each with a shading class. Loaded from
 * assets/aircraft/<type>_outline.ini by the scenario layer. */
#ifndef TS_OUTLINE_H
#define TS_OUTLINE_H

#define TS_OUTLINE_MAX_PARTS 16
#define TS_OUTLINE_MAX_POINTS 48

typedef enum ts_outline_shade {
  TS_SHADE_FUSELAGE = 0, TS_SHADE_WING = 1, TS_SHADE_TAIL = 2, TS_SHADE_ENGINE = 3, TS_SHADE_FIN = 4
} ts_outline_shade;

typedef struct ts_outline_part {
  char name[32];
  ts_outline_shade shade;
  int n;
  double x[TS_OUTLINE_MAX_POINTS];  /* [m] aft of the nose tip */
  double y[TS_OUTLINE_MAX_POINTS];  /* [m] right of the centre line */
} ts_outline_part;

typedef struct ts_outline {
  double lemac_from_nose;           /* [m] MAC leading edge aft of the nose tip: places the CG */
  int nparts;
  ts_outline_part part[TS_OUTLINE_MAX_PARTS];
} ts_outline;

/* Extent of the outline: overall length (x) and span (y) [m]. */
void ts_outline_extent(const ts_outline *o, double *length, double *span);

#endif
