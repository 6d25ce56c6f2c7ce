/* tsv_layout.h: the frame's screen layout. Every overlay reserves its rectangle here (pixels,
 * origin bottom-left, y up): panels (telemetry, legend, charts, scale bar, north arrow, captions,
 * cards), labels, and the marks they must not cover (the aircraft's box, gear arrows). A panel that
 * would overlap another panel is refused (the caller leaves it out), labels are placed at the first
 * candidate position that is inside the frame and clear of panels and other labels, and the free
 * area (the frame less the panel columns and bands) is where the cameras put the aircraft. */
#ifndef TSV_LAYOUT_H
#define TSV_LAYOUT_H

#define TSV_LAYOUT_MAX 96

typedef enum tsv_box_kind {
  TSV_BOX_PANEL = 1,     /* opaque overlay: nothing else may cover it */
  TSV_BOX_CARD = 2,      /* title and end cards: over the scene, never over a panel */
  TSV_BOX_LABEL = 4,     /* a text label placed in the scene */
  TSV_BOX_AIRCRAFT = 8,  /* the aircraft's screen box */
  TSV_BOX_MARK = 16,     /* a drawn mark (arrow) labels should avoid when they can */
  TSV_BOX_TILE = 32      /* a tile of the compare grid: its own camera; its panels sit inside it */
} tsv_box_kind;

typedef struct tsv_box {
  double x0, y0, x1, y1;  /* [px] */
  int kind;               /* tsv_box_kind */
  const char *what;       /* a static name, for messages and tests */
} tsv_box;

typedef struct tsv_layout {
  int w, h;               /* [px] frame */
  int n;
  tsv_box box[TSV_LAYOUT_MAX];
} tsv_layout;

void tsv_layout_reset(tsv_layout *l, int w, int h);

/* 1 if the two boxes share more than `slack` pixels in both directions. */
int tsv_box_overlap(const tsv_box *a, const tsv_box *b, double slack);

/* Index of the first box of a kind in `mask` that overlaps (x0, y0, x1, y1), or -1. */
int tsv_layout_hit(const tsv_layout *l, double x0, double y0, double x1, double y1, int mask);

/* Adds a box of `kind`. A panel or card that overlaps a panel, or leaves the frame, is refused:
 * returns 0 and adds nothing (the caller does not draw it). Otherwise returns 1. Marks and the
 * aircraft box are always added. */
int tsv_layout_reserve(tsv_layout *l, int kind, const char *what, double x0, double y0, double x1, double y1);

/* Places a w x h label at the first of n candidate lower-left corners (xs, ys) that lies inside the
 * frame and overlaps no panel, card or label: in a first pass also no mark and not the aircraft, in
 * a second no mark; reserves it and returns its index in 0..n-1, or -1 when none fits (the label
 * is not drawn). */
int tsv_layout_place(tsv_layout *l, const char *what, const double *xs, const double *ys, int n, double w, double h);

/* The free area: the frame less the panels that stand along its left and right edges (columns)
 * and its top and bottom (bands), as x0, y0, x1, y1 [px]. With no panels, the whole frame. */
void tsv_layout_free(const tsv_layout *l, double *x0, double *y0, double *x1, double *y1);

/* The area for the compare grid: between the panels that are columns (taller than half the frame:
 * the strip charts) and, in what lies between them, below the panels of the frame's upper half and
 * above those of its lower half (the small corner panels cut bands, never columns), as x0, y0, x1,
 * y1 [px]. With no panels, the whole frame. */
void tsv_layout_free_tiles(const tsv_layout *l, double *x0, double *y0, double *x1, double *y1);

/* The tiles of a near-square grid of n cases (1..TSV_TILES_MAX) inside the area x0, y0, x1, y1
 * [px]: cols = ceil(sqrt(n)) columns and ceil(n / cols) rows (2: side by side; 3-4: 2 x 2; 5-6:
 * 3 x 2), equal in size, `gap` pixels apart and from the area's edges, filled row by row from the
 * top left. tiles[i] = x0, y0, x1, y1 [px]. Returns the number of columns (rows in *rows), or 0
 * for n out of range or an area too small for the gaps (nothing written then). */
#define TSV_TILES_MAX 6
int tsv_layout_grid(double x0, double y0, double x1, double y1, int n, double gap, double tiles[][4], int *rows);

#endif
