/* tsv_scene.h: an abstract frame as lists of coloured triangles and text, for any renderer.
 *
 * Three layers: `ground` (static, world), `world` (per frame, world) and `screen` (per frame,
 * pixels, origin bottom-left, y up). World coordinates are metres with x = east, y = north.
 * Strokes are triangles, never GL lines; each vertex carries its distance across the stroke
 * and the stroke's half width in pixels, so that a renderer can fade the edges (anti-aliasing
 * without multisampling). Fills carry a half width of TSV_FILL. */
#ifndef TSV_SCENE_H
#define TSV_SCENE_H

#include <stddef.h>
#include <stdint.h>

#include "tsv_camera.h"
#include "tsv_layout.h"

#define TSV_FILL 1.0e4f           /* half width marking a fill (no edge fade) */
#define TSV_MONO_ADVANCE 0.6021   /* advance of the monospace font, in ems (DejaVu Sans Mono) */
#define TSV_KT 0.514444444444     /* [m/s] per knot: display units only, the data stay SI */
#define TSV_FT 0.3048             /* [m] per foot */
/* The dark backing of every panel, card and label box: opaque enough (0.9) that runway markings
 * and lines behind a chart or the telemetry do not read as data (at 0.75 a chart showed the
 * runway's dashes through its plot) */
#define TSV_PANEL_RGBA 0x0d1117e6u
#define TSV_TEXT_BYTES 256        /* storage of one line of UTF-8 text (captions, card lines) */

typedef uint32_t tsv_rgba;        /* 0xRRGGBBAA */

typedef struct tsv_vertex {
  float x, y;                     /* world metres (east, north) or screen pixels */
  float u, v;                     /* glyph atlas coordinates; u < 0 for solid colour */
  float d, hw;                    /* distance across the stroke and its half width [px] */
  uint8_t rgba[4];
} tsv_vertex;

typedef struct tsv_layer {
  tsv_vertex *v;
  size_t n, cap;
  double unit_per_px;             /* metres per pixel (world layers) or 1 (screen) */
  double line_scale;              /* stroke widths times this (0: 1); the frame's
                                     size over 1280x720's, so a 4K frame is not drawn in hairlines */
  int failed;                     /* an allocation failed; the layer is incomplete */
} tsv_layer;

typedef enum tsv_align { TSV_LEFT = 0, TSV_CENTER = 1, TSV_RIGHT = 2 } tsv_align;
typedef enum tsv_space { TSV_SCREEN = 0, TSV_WORLD = 1 } tsv_space;

typedef struct tsv_text {
  tsv_space space;
  double x, y;                    /* anchor: baseline point, world (east, north) or pixels */
  double size;                    /* em size: pixels (screen) or metres (world) */
  double angle;                   /* [rad] world text: direction of the text's up, clockwise from north */
  tsv_align align;
  tsv_rgba color;
  int big;                        /* use the large glyph atlas (world text, titles) */
  char s[TSV_TEXT_BYTES];         /* UTF-8 */
} tsv_text;

/* A tile of the frame with a camera of its own (the compare grid): the renderer draws the ground,
 * the world texts and the world layer's vertices world0 .. world1 - 1 through `cam`, clipped to the
 * tile's rectangle; the screen layer and texts go over the whole frame as usual. */
typedef struct tsv_tile {
  tsv_camera cam;                 /* w, h: the whole frame's; the centre puts the tile's view in it */
  int x0, y0, x1, y1;             /* [px] the rectangle, origin bottom-left */
  size_t world0, world1;          /* the tile's vertices in `world` */
} tsv_tile;

typedef struct tsv_scene {
  tsv_camera cam;                 /* the camera of the frame; with tiles, that of the first tile */
  tsv_rgba clear;
  tsv_layer ground, world, screen;
  unsigned ground_version;        /* changes whenever `ground` is rebuilt, so renderers can cache it */
  tsv_text *texts;
  size_t ntexts, text_cap;
  int text_failed;
  tsv_layout layout;              /* the frame's reserved rectangles, emptied with each frame */
  int ntiles;                     /* 0: one camera for the frame; else tiles, emptied with each frame */
  tsv_tile tile[TSV_TILES_MAX];
} tsv_scene;

void tsv_scene_init(tsv_scene *sc);
void tsv_scene_free(tsv_scene *sc);
/* Empties the per-frame layers, texts and layout (keeps their memory and the ground). */
void tsv_scene_clear_frame(tsv_scene *sc);
/* 1 if any list ran out of memory. */
int tsv_scene_failed(const tsv_scene *sc);

/* --- primitives; points are (x, y) in the layer's units, widths in pixels ---------------------- */
void tsv_tri(tsv_layer *l, double x0, double y0, double x1, double y1, double x2, double y2, tsv_rgba c);
void tsv_convex(tsv_layer *l, const double *xs, const double *ys, int n, tsv_rgba c);
/* a convex polygon with a faded one-pixel rim, for smooth edges */
void tsv_convex_aa(tsv_layer *l, const double *xs, const double *ys, int n, tsv_rgba c);
void tsv_rect(tsv_layer *l, double x0, double y0, double x1, double y1, tsv_rgba c);
void tsv_stroke(tsv_layer *l, double x0, double y0, double x1, double y1, double width_px, tsv_rgba c);
void tsv_polyline(tsv_layer *l, const double *xs, const double *ys, int n, double width_px, tsv_rgba c);
void tsv_arrow(tsv_layer *l, double x0, double y0, double x1, double y1, double width_px, double head_px, tsv_rgba c);
/* arc of radius r about (cx, cy) from bearing a0 to a1 [rad, clockwise from +y] */
void tsv_arc(tsv_layer *l, double cx, double cy, double r, double a0, double a1, double width_px, tsv_rgba c);
void tsv_disc(tsv_layer *l, double cx, double cy, double r, tsv_rgba c);

tsv_text *tsv_text_add(tsv_scene *sc, tsv_space space, double x, double y, double size, tsv_align align,
                       tsv_rgba c, const char *fmt, ...)
#if defined(__GNUC__)
  __attribute__((format(printf, 8, 9)))
#endif
  ;

/* Width of a monospace text of n characters at em size `size`. */
double tsv_text_width(size_t n, double size);

/* --- UTF-8 text (decoded with ts_utf8) ------------------------------------------------------- */

/* Width of s in the monospace font at em size `size`: its characters, not its bytes. */
double tsv_text_width_of(const char *s, double size);

/* s cut to at most max_chars characters into buf (cap bytes), ending with an ellipsis when it was
 * cut; never in the middle of a character. Returns buf. */
const char *tsv_text_fit(char *buf, size_t cap, const char *s, size_t max_chars);

/* As tsv_text_fit, but cut in the middle ("engine_fa…no_rudder"): the start and the end stay, the
 * end with the odd character, so that names sharing a prefix still differ (scenario names in the
 * compare legend and tiles). Under 3 characters, or a buffer too small, the plain cut. */
const char *tsv_text_fit_middle(char *buf, size_t cap, const char *s, size_t max_chars);

#endif
