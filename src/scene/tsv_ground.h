/* tsv_ground.h: the ground drawn to scale: a 45 m runway with ICAO Annex 14 markings at both ends,
 * grass or apron around it, and a faint metre grid. The markings follow Annex 14 Vol. I, 5.2, for
 * the runway's width and length (its length taken as the landing distance available):
 *   threshold stripes (5.2.4): 6 m in, 30 m long, 1.8 m wide and apart, 4 / 6 / 8 / 12 / 16 of them
 *     for a runway 18 / 23 / 30 / 45 / 60 m wide;
 *   aiming point (5.2.5, Table 5-2): from 150 / 250 / 300 / 400 m, 30 / 45 / 45 / 60 m long,
 *     4 / 6 / 6 / 10 m wide, inner sides 6 / 9 / 18 / 18 m apart, for a length under 800 m,
 *     800-1200, 1200-2400 and 2400 m and over;
 *   touchdown zone (5.2.6, Table 5-3): pairs of 22.5 x 3 m bars every 150 m from 150 m, 1 / 2 / 3 /
 *     4 / 6 pairs for a length under 900 m, 900-1200, 1200-1500, 1500-2400 and 2400 m and over
 *     (3, 2, 2, 2, 1, 1 bars a side), a pair within 50 m of the aiming point left out;
 *   and, simplified, nothing of one end's markings beyond the runway's middle, so that the two
 *   ends never overlap; designation numbers, dashed centre line (30 m stripes, 20 m gaps), edge
 *   lines. */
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

/* One painted rectangle of an end's markings: along a0..a1 from that end's threshold, across
 * r0..r1 right of the centre line as seen from it [m]. */
typedef struct tsv_mark {
  double a0, a1, r0, r1;
  int kind;           /* 0 threshold stripe, 1 aiming point, 2 touchdown zone */
} tsv_mark;

/* The markings of one end of a runway `width` x `length` m (Annex 14, above); at most cap of them
 * into out. Returns their number. */
int tsv_runway_marks(double width, double length, tsv_mark *out, int cap);

/* The runway through start, along heading, its threshold `behind` metres back. */
void tsv_runway_place(tsv_runway *rw, const ts_state *start, double heading, double behind, double length);

/* The designation painted on it: the runway's true bearing [rad] in tens of degrees (01-36). */
void tsv_runway_number(tsv_runway *rw, double true_bearing);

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
