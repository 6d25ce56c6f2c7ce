/* ts_pavement.h: airport pavement and obstacles as plane geometry in sim axes (X, Y in metres,
 * the axes of ts_state), with the queries the excursion and clearance analysis needs.
 *
 * Pavement is a union of simple polygons (rings). A centreline with a width (an OpenStreetMap
 * LineString with `width`) becomes one rectangle per segment and a 16-gon of the same half-width
 * at each interior vertex (round joins, flat ends). ts_pavement_finish computes the boundary of the
 * union once (every ring edge split where other rings' edges cross it, the pieces with pavement
 * on one side only kept), so the margin of a point is its exact signed distance to the union's edge.
 * Pieces closer than 1 cm (drawing and rounding gaps, as OpenStreetMap files have) count as joined.
 * Obstacles are rings too, kept apart. Fixed capacity: a model needs no allocation. */
#ifndef TS_PAVEMENT_H
#define TS_PAVEMENT_H

#define TS_PAVE_MAX_POINTS 4096   /* ring and centreline vertices, all features together */
#define TS_PAVE_MAX_RINGS 512
#define TS_PAVE_MAX_EDGES 8192    /* pieces of the union's boundary */
#define TS_PAVE_MAX_LINES 64      /* named centrelines kept for a pilot's path */
#define TS_PAVE_REF_BYTES 24
#define TS_CLEARANCE_FAR 1000.0   /* [m] a clearance reported when no obstacle is nearer */

typedef enum ts_area_kind {
  TS_AREA_RUNWAY = 0, TS_AREA_TAXIWAY, TS_AREA_APRON, TS_AREA_HOLDING, TS_AREA_OBSTACLE, TS_AREA_KINDS
} ts_area_kind;

typedef struct ts_ring {
  int first, n;                   /* its vertices px/py[first .. first + n - 1], not closed twice */
  ts_area_kind kind;
  int feature;                    /* index of the feature it came from, for messages */
} ts_ring;

typedef struct ts_centreline {
  int first, n;                   /* vertices in px/py */
  double width;                   /* [m] 0 for a holding position */
  ts_area_kind kind;
  char ref[TS_PAVE_REF_BYTES];    /* OSM ref ("A", "09/27"), "" when none */
} ts_centreline;

typedef struct ts_pavement {
  int npoints;
  double px[TS_PAVE_MAX_POINTS], py[TS_PAVE_MAX_POINTS];
  int nrings;
  ts_ring rings[TS_PAVE_MAX_RINGS];
  int nlines;
  ts_centreline lines[TS_PAVE_MAX_LINES];
  int nedges;                     /* the pavement union's boundary, from ts_pavement_finish */
  double ex0[TS_PAVE_MAX_EDGES], ey0[TS_PAVE_MAX_EDGES], ex1[TS_PAVE_MAX_EDGES], ey1[TS_PAVE_MAX_EDGES];
  int nobstacles;                 /* rings of kind TS_AREA_OBSTACLE */
} ts_pavement;

void ts_pavement_init(ts_pavement *pv);

/* A polygon of n >= 3 vertices (a repeated closing vertex is dropped). Returns 0; -1 when it does
 * not fit; -2 when it has no area (fewer than 3 distinct vertices, or zero area). */
int ts_pavement_add_ring(ts_pavement *pv, const double *x, const double *y, int n, ts_area_kind kind, int feature);

/* A centreline of n >= 2 vertices and width w > 0 [m] as pavement; ref may be NULL. Returns 0;
 * -1 when it does not fit; -2 when a segment has zero length. With w = 0 (holding position) only
 * the line is kept. */
int ts_pavement_add_strip(ts_pavement *pv, const double *x, const double *y, int n, double w, ts_area_kind kind,
                          const char *ref, int feature);

/* Computes the union's boundary. Returns 0, or -1 when it has more than TS_PAVE_MAX_EDGES pieces. */
int ts_pavement_finish(ts_pavement *pv);

/* 1 when (x, y) is inside ring r (even-odd rule), else 0. */
int ts_ring_contains(const ts_pavement *pv, int r, double x, double y);

/* 1 when (x, y) is on some pavement ring. */
int ts_pavement_contains(const ts_pavement *pv, double x, double y);

/* [m] signed distance from (x, y) to the pavement's edge: + on the pavement, - off it. */
double ts_pavement_margin(const ts_pavement *pv, double x, double y);

/* [m] distance from (x, y) to the nearest obstacle, negative inside one; TS_CLEARANCE_FAR when
 * there is none nearer. */
double ts_pavement_clearance(const ts_pavement *pv, double x, double y);

/* [m] distance from (x, y) to the segment (x0, y0)-(x1, y1); *u (may be NULL) the parameter 0..1
 * of the nearest point. */
double ts_segment_distance(double x0, double y0, double x1, double y1, double x, double y, double *u);

/* The centreline with this kind and ref, or -1. */
int ts_pavement_find_line(const ts_pavement *pv, ts_area_kind kind, const char *ref);

#endif
